/* Checksums used by telemetry packets, telecommand segments and uplinked tables. */
#ifndef TOPSPIN_CRC_H
#define TOPSPIN_CRC_H

#include <stddef.h>
#include <stdint.h>

/* CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, no final xor ("123456789" ->
 * 0x29B1). Pass the previous value as crc to continue a running CRC; start with 0xFFFF. */
uint16_t ts_crc16_ccitt(uint16_t crc, const void *data, size_t len);
/* CRC-32 (IEEE 802.3, reflected, init/xorout 0xFFFFFFFF; "123456789" -> 0xCBF43926).
 * Running form: start with crc = 0 and pass the previous result. */
uint32_t ts_crc32(uint32_t crc, const void *data, size_t len);

#endif
