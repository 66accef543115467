/* Base layer: the big-endian byte codec of every payload (telemetry, telecommands, bus messages,
 * uplinked tables) and the checksums that protect them. Below every other layer: algorithms use
 * it without depending on the executive. */
#ifndef TOPSPIN_CODEC_H
#define TOPSPIN_CODEC_H

#include <stddef.h>
#include <stdint.h>

/* Big-endian field writers (return the bytes written) and readers. */
size_t ts_put_u16(uint8_t *p, uint16_t v);
size_t ts_put_u32(uint8_t *p, uint32_t v);
size_t ts_put_i64(uint8_t *p, int64_t v);
size_t ts_put_f64(uint8_t *p, double v);
size_t ts_put_f32(uint8_t *p, float v);
uint16_t ts_get_u16(const uint8_t *p);
uint32_t ts_get_u32(const uint8_t *p);
int64_t ts_get_i64(const uint8_t *p);
double ts_get_f64(const uint8_t *p);
float ts_get_f32(const uint8_t *p);

/* CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, no final xor ("123456789" ->
 * 0x29B1). Pass the previous value as crc to continue a running CRC; start with 0xFFFF. */
uint16_t ts_crc16_ccitt(uint16_t crc, const void *data, size_t len);
/* CRC-32 (IEEE 802.3, reflected, init/xorout 0xFFFFFFFF; "123456789" -> 0xCBF43926).
 * Running form: start with crc = 0 and pass the previous result. */
uint32_t ts_crc32(uint32_t crc, const void *data, size_t len);

#endif
