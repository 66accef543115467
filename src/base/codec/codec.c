/* Big-endian field codec for telemetry/telecommand payloads (byte order independent of host). */
#include <string.h>
#include "topspin/codec.h"

size_t ts_put_u16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v >> 8);
    p[1] = (uint8_t)v;
    return 2;
}

size_t ts_put_u32(uint8_t *p, uint32_t v)
{
    for (unsigned i = 0u; i < 4u; i++) {
        p[i] = (uint8_t)(v >> (24u - (8u * i)));
    }
    return 4;
}

size_t ts_put_i64(uint8_t *p, int64_t v)
{
    uint64_t u = (uint64_t)v;
    for (unsigned i = 0u; i < 8u; i++) {
        const unsigned sh = 56u - (8u * i);
        p[i] = (uint8_t)(u >> sh);
    }
    return 8;
}

size_t ts_put_f64(uint8_t *p, double v)
{
    int64_t u;
    (void)memcpy(&u, &v, sizeof u);
    return ts_put_i64(p, u);
}

size_t ts_put_f32(uint8_t *p, float v)
{
    uint32_t u;
    (void)memcpy(&u, &v, sizeof u);
    return ts_put_u32(p, u);
}

uint16_t ts_get_u16(const uint8_t *p)
{
    return (uint16_t)((p[0] << 8) | p[1]);
}

uint32_t ts_get_u32(const uint8_t *p)
{
    return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | p[3];
}

int64_t ts_get_i64(const uint8_t *p)
{
    uint64_t u = 0;
    for (int i = 0; i < 8; i++) {
        u = (u << 8) | p[i];
    }
    return (int64_t)u;
}

double ts_get_f64(const uint8_t *p)
{
    int64_t u = ts_get_i64(p);
    double v;
    (void)memcpy(&v, &u, sizeof v);
    return v;
}

float ts_get_f32(const uint8_t *p)
{
    uint32_t u = ts_get_u32(p);
    float v;
    (void)memcpy(&v, &u, sizeof v);
    return v;
}
