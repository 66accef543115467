/* CRC-16/CCITT-FALSE and CRC-32 (ISO-HDLC), one byte per step with no big lookup table:
 * - CRC-16: the table-free byte step for the polynomial 0x1021 (x = (crc >> 8) ^ byte,
 *   x ^= x >> 4, crc = (crc << 8) ^ (x << 12) ^ (x << 5) ^ x): no table at all;
 * - CRC-32: the byte table T[i] of the reflected polynomial 0xEDB88320 is linear in i over
 *   GF(2), so T[i] = T[i & 15] ^ T[i & 240]: two 16-entry tables (128 bytes) instead of 1 KB.
 * Both replace the nibble-at-a-time loops (two dependent lookups per byte) with one step per byte;
 * the results are the same CRCs (check values in test/unit/test_codec.c). */
#include "topspin/codec.h"

uint16_t ts_crc16_ccitt(uint16_t crc, const void *data, size_t len)
{
    const uint8_t *p = (const uint8_t *)data;
    for (size_t i = 0; i < len; i++) {
        uint16_t x = (uint16_t)(((uint16_t)(crc >> 8) ^ (uint16_t)p[i]) & 0xFFu);
        x = (uint16_t)(x ^ (uint16_t)(x >> 4));
        crc = (uint16_t)((uint16_t)(crc << 8) ^ (uint16_t)(x << 12) ^ (uint16_t)(x << 5) ^ x);
    }
    return crc;
}

uint32_t ts_crc32(uint32_t crc, const void *data, size_t len)
{
    /* T[i] for i = 0..15 and for i = 16 * (0..15) */
    static const uint32_t lo[16] = {0x00000000u, 0x77073096u, 0xee0e612cu, 0x990951bau,
                                    0x076dc419u, 0x706af48fu, 0xe963a535u, 0x9e6495a3u,
                                    0x0edb8832u, 0x79dcb8a4u, 0xe0d5e91eu, 0x97d2d988u,
                                    0x09b64c2bu, 0x7eb17cbdu, 0xe7b82d07u, 0x90bf1d91u};
    static const uint32_t hi[16] = {0x00000000u, 0x1db71064u, 0x3b6e20c8u, 0x26d930acu,
                                    0x76dc4190u, 0x6b6b51f4u, 0x4db26158u, 0x5005713cu,
                                    0xedb88320u, 0xf00f9344u, 0xd6d6a3e8u, 0xcb61b38cu,
                                    0x9b64c2b0u, 0x86d3d2d4u, 0xa00ae278u, 0xbdbdf21cu};
    const uint8_t *p = (const uint8_t *)data;
    crc = ~crc;
    for (size_t i = 0; i < len; i++) {
        const uint32_t x = (crc ^ (uint32_t)p[i]) & 0xFFu;
        crc = (crc >> 8) ^ lo[x & 0xFu] ^ hi[x >> 4];
    }
    return ~crc;
}
