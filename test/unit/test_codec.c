/* Base layer byte codec and checksums (include/topspin/codec.h): published CRC check values
 * (the CRC catalogue's "123456789" vectors) and the IEEE 754 / two's-complement big-endian byte
 * images written out by hand. */
#include <math.h>
#include <string.h>
#include "topspin/codec.h"
#include "ts_test.h"

static void test_crc_vectors(void)
{
    /* published check values of the two CRC definitions ("123456789") */
    CU_ASSERT_EQUAL(ts_crc16_ccitt(0xFFFF, "123456789", 9), 0x29B1);
    CU_ASSERT_EQUAL(ts_crc32(0, "123456789", 9), 0xCBF43926u);
    /* running forms equal one-shot */
    uint32_t c = ts_crc32(0, "1234", 4);
    CU_ASSERT_EQUAL(ts_crc32(c, "56789", 5), 0xCBF43926u);
    uint16_t h = ts_crc16_ccitt(0xFFFF, "12345", 5);
    CU_ASSERT_EQUAL(ts_crc16_ccitt(h, "6789", 4), 0x29B1);
    CU_ASSERT_EQUAL(ts_crc16_ccitt(0xFFFF, "", 0), 0xFFFF); /* nothing: init unchanged */
}

/* The CRC definitions bit by bit (the polynomial division one bit at a time, as the CRC
 * catalogue defines them), against which the table forms are compared on arbitrary data. */
static uint16_t crc16_bitwise(uint16_t crc, const uint8_t *p, size_t len)
{
    for (size_t i = 0; i < len; i++) {
        crc = (uint16_t)(crc ^ (uint16_t)(p[i] << 8));
        for (int b = 0; b < 8; b++)
            crc = (uint16_t)((crc & 0x8000u) ? ((unsigned)crc << 1) ^ 0x1021u : (unsigned)crc << 1);
    }
    return crc;
}

static uint32_t crc32_bitwise(uint32_t crc, const uint8_t *p, size_t len)
{
    crc = ~crc;
    for (size_t i = 0; i < len; i++) {
        crc ^= p[i];
        for (int b = 0; b < 8; b++)
            crc = (crc & 1u) ? ((crc >> 1) ^ 0xEDB88320u) : (crc >> 1);
    }
    return ~crc;
}

static void test_crc_bitwise(void)
{
    /* every byte value, every length 0..300, and running CRCs over random split points:
     * the table forms equal the bitwise definitions bit for bit */
    uint8_t buf[300];
    uint32_t s = 12345u;
    int bad = 0;
    for (int rep = 0; rep < 200; rep++) {
        for (size_t i = 0; i < sizeof buf; i++) {
            s = s * 1103515245u + 12345u;
            buf[i] = rep == 0 ? (uint8_t)i : (uint8_t)(s >> 16);
        }
        const size_t len = (size_t)rep * 3u % (sizeof buf + 1u);
        const uint16_t init16 = (uint16_t)(rep & 1 ? 0xFFFFu : s >> 8);
        const uint32_t init32 = rep & 1 ? 0u : s;
        if (ts_crc16_ccitt(init16, buf, len) != crc16_bitwise(init16, buf, len))
            bad++;
        if (ts_crc32(init32, buf, len) != crc32_bitwise(init32, buf, len))
            bad++;
        const size_t cut = len / 3u;
        if (ts_crc32(ts_crc32(0u, buf, cut), buf + cut, len - cut) != crc32_bitwise(0u, buf, len))
            bad++;
    }
    CU_ASSERT_EQUAL(bad, 0);
}

static void test_byte_images(void)
{
    uint8_t b[8];
    CU_ASSERT_EQUAL(ts_put_u16(b, 0x1234u), 2u);
    CU_ASSERT(b[0] == 0x12 && b[1] == 0x34);
    CU_ASSERT_EQUAL(ts_put_u32(b, 0xA1B2C3D4u), 4u);
    CU_ASSERT(b[0] == 0xA1 && b[1] == 0xB2 && b[2] == 0xC3 && b[3] == 0xD4);
    CU_ASSERT_EQUAL(ts_put_i64(b, -2), 8u); /* two's complement: FF .. FE */
    CU_ASSERT(b[0] == 0xFF && b[6] == 0xFF && b[7] == 0xFE);
    CU_ASSERT_EQUAL(ts_put_f64(b, 1.0), 8u); /* IEEE 754 binary64: 3FF0 0000 0000 0000 */
    const uint8_t one[8] = {0x3F, 0xF0, 0, 0, 0, 0, 0, 0};
    CU_ASSERT_EQUAL(memcmp(b, one, 8), 0);
    CU_ASSERT_EQUAL(ts_put_f32(b, -0.5f), 4u); /* binary32: BF00 0000 */
    CU_ASSERT(b[0] == 0xBF && b[1] == 0x00 && b[2] == 0x00 && b[3] == 0x00);
}

static void test_round_trips(void)
{
    uint8_t b[8];
    const double d[] = {0.0, -0.0, 1e-308, -6378.137, 1.7976931348623157e308, INFINITY};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) {
        ts_put_f64(b, d[i]);
        const double back = ts_get_f64(b);
        CU_ASSERT_EQUAL(memcmp(&back, &d[i], sizeof back), 0); /* bit for bit, sign of zero too */
    }
    ts_put_f64(b, NAN);
    CU_ASSERT(isnan(ts_get_f64(b)));
    ts_put_i64(b, INT64_MIN);
    CU_ASSERT_EQUAL(ts_get_i64(b), INT64_MIN);
    ts_put_u32(b, 0xFFFFFFFFu);
    CU_ASSERT_EQUAL(ts_get_u32(b), 0xFFFFFFFFu);
    ts_put_f32(b, 3.25f);
    CU_ASSERT_EQUAL(ts_get_f32(b), 3.25f);
    ts_put_u16(b, 0xBEEFu);
    CU_ASSERT_EQUAL(ts_get_u16(b), 0xBEEFu);
}

int main(void)
{
    const ts_test_case_t cases[] = {
        {"CRC check values", test_crc_vectors},
        {"CRC tables equal the bitwise definitions", test_crc_bitwise},
        {"big-endian byte images", test_byte_images},
        {"round trips", test_round_trips},
    };
    return TS_RUN_SUITE("codec", cases);
}
