/* Shared pieces of the libFuzzer targets (fuzz_common.h). */
#include "fuzz_common.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool fz_more(const fz_in_t *in)
{
    return in->k < in->n;
}

uint8_t fz_u8(fz_in_t *in)
{
    return in->k < in->n ? in->p[in->k++] : 0u;
}

uint16_t fz_u16(fz_in_t *in)
{
    uint16_t lo = fz_u8(in);
    return (uint16_t)(lo | (uint16_t)(fz_u8(in) << 8));
}

uint32_t fz_u32(fz_in_t *in)
{
    uint32_t lo = fz_u16(in);
    return lo | ((uint32_t)fz_u16(in) << 16);
}

uint64_t fz_u64(fz_in_t *in)
{
    uint64_t lo = fz_u32(in);
    return lo | ((uint64_t)fz_u32(in) << 32);
}

double fz_f64(fz_in_t *in)
{
    uint64_t u = fz_u64(in);
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

void fz_bytes(fz_in_t *in, uint8_t *dst, size_t n)
{
    for (size_t i = 0; i < n; i++)
        dst[i] = fz_u8(in);
}

void fz_fail(const char *what, const char *file, int line)
{
    fprintf(stderr, "fuzz property failed: %s (%s:%d)\n", what, file, line);
    abort();
}

static _Alignas(max_align_t) unsigned char g_mem[FZ_APP_MEM];
unsigned char *const fz_app_mem = g_mem;

const ts_app_ops_t *fz_pick_app(fz_in_t *in)
{
    size_t n = 0;
    while (ts_app_registry[n])
        n++;
    const ts_app_ops_t *app = ts_app_registry[fz_u8(in) % n];
    FZ_CHECK(app->mem_bytes <= FZ_APP_MEM);
    return app;
}

void fz_sensor_frame(fz_in_t *in, ts_can_frame_t *f)
{
    /* the sensor messages are the table entries 0x04xxxxxx */
    const ts_can_msg_t *sens[TS_BUS_MAX_SENSOR_FRAMES * 2];
    size_t n = 0;
    for (size_t i = 0; i < ts_can_n_msgs && n < sizeof sens / sizeof sens[0]; i++)
        if ((ts_can_msgs[i].id >> 24) == 0x04u)
            sens[n++] = &ts_can_msgs[i];
    const ts_can_msg_t *m = sens[fz_u8(in) % n];
    int64_t raw[TS_CAN_MAX_SIGNALS];
    for (size_t i = 0; i < TS_CAN_MAX_SIGNALS; i++)
        raw[i] = (int64_t)fz_u64(in);
    FZ_CHECK(ts_can_pack_raw(m, raw, f) == TS_OK);
}

void fz_check_actuators(const ts_app_ops_t *app, const void *mem)
{
    const ts_actuators_t *a = app->actuators(mem);
    for (size_t i = 0; i < TS_MAX_COILS; i++)
        FZ_CHECK(isfinite(a->coil_dipole_Am2[i]));
    for (size_t i = 0; i < TS_MAX_WHEELS; i++)
        FZ_CHECK(isfinite(a->wheel_torque_Nm[i]));
}

size_t fz_params(fz_in_t *in, ts_app_param_t *p, size_t max, char *text, size_t text_cap,
                 size_t key_mod)
{
    size_t n = fz_u8(in) % (max + 1u), used = 0, k = 0;
    for (; k < n; k++) {
        size_t len = 1u + fz_u8(in) % key_mod;
        if (used + len + 1u > text_cap)
            break;
        for (size_t i = 0; i < len; i++) {
            uint8_t c = fz_u8(in);
            text[used + i] = (char)(c == 0u ? 'x' : c);
        }
        text[used + len] = '\0';
        p[k].key = &text[used];
        p[k].value = fz_f64(in);
        used += len + 1u;
    }
    return k;
}

void fz_tc(fz_in_t *in, ts_tc_t *tc)
{
    static const uint16_t bases[] = {0x0000, 0x0100, 0x0200, 0x0300, 0x0400, 0x0500, 0x0600};
    memset(tc, 0, sizeof *tc);
    uint8_t sel = fz_u8(in);
    tc->opcode = sel < 7u * 32u ? (uint16_t)(bases[sel % 7u] + fz_u8(in) % 16u) : fz_u16(in);
    tc->len = (uint8_t)(fz_u8(in) % (TS_TC_MAX_DATA + 1u));
    fz_bytes(in, tc->data, tc->len);
}
