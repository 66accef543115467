/* CRC-16/CCITT-FALSE and CRC-32, nibble-table implementations (64 bytes of tables, no big LUT). */
#include "topspin/codec.h"

uint16_t ts_crc16_ccitt(uint16_t crc, const void *data, size_t len)
{
    static const uint16_t t[16] = {0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50a5, 0x60c6, 0x70e7,
                                   0x8108, 0x9129, 0xa14a, 0xb16b, 0xc18c, 0xd1ad, 0xe1ce, 0xf1ef};
    const uint8_t *p = (const uint8_t *)data;
    for (size_t i = 0; i < len; i++) {
        crc = (uint16_t)((crc << 4) ^ t[((crc >> 12) ^ (p[i] >> 4)) & 0xFu]);
        crc = (uint16_t)((crc << 4) ^ t[((crc >> 12) ^ (p[i] & 0xFu)) & 0xFu]);
    }
    return crc;
}

uint32_t ts_crc32(uint32_t crc, const void *data, size_t len)
{
    static const uint32_t t[16] = {0x00000000u, 0x1db71064u, 0x3b6e20c8u, 0x26d930acu,
                                   0x76dc4190u, 0x6b6b51f4u, 0x4db26158u, 0x5005713cu,
                                   0xedb88320u, 0xf00f9344u, 0xd6d6a3e8u, 0xcb61b38cu,
                                   0x9b64c2b0u, 0x86d3d2d4u, 0xa00ae278u, 0xbdbdf21cu};
    const uint8_t *p = (const uint8_t *)data;
    crc = ~crc;
    for (size_t i = 0; i < len; i++) {
        crc = (crc >> 4) ^ t[(crc ^ p[i]) & 0xFu];
        crc = (crc >> 4) ^ t[(crc ^ (uint32_t)(p[i] >> 4)) & 0xFu];
    }
    return ~crc;
}
