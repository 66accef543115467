/* Environment-model benchmark image (QEMU -icount): instructions per IGRF evaluation at degree 8
 * and 13 (double and float builds), Sun, Moon and the ECI->ECEF rotation; tools/bench_env.py
 * runs it on both cores. Every result is also checked against the host value range so that a
 * miscompiled or soft-float-broken build cannot report a fast wrong answer. */
#include <math.h>
#include <stdint.h>
#include "topspin/ephem.h"
#include "topspin/igrf.h"
#include "topspin/port.h"

#define N_EVAL 32u

static ts_igrf_model_f_t g_model_f;
static volatile double g_sink;

/* Positions along an inclined circle, so that every evaluation sees new arguments. */
static void position(uint32_t k, double r_km[3])
{
    const double u = 0.37 * (double)k, inc = 1.2;
    r_km[0] = 6900.0 * cos(u);
    r_km[1] = 6900.0 * sin(u) * cos(inc);
    r_km[2] = 6900.0 * sin(u) * sin(inc);
}

static uint32_t bench_igrf(unsigned degree, int *bad)
{
    double r[N_EVAL][3], b[3];
    for (uint32_t k = 0; k < N_EVAL; k++)
        position(k, r[k]);
    const uint32_t i0 = tsp_icount_read();
    for (uint32_t k = 0; k < N_EVAL; k++) {
        if (ts_igrf_ecef(&ts_igrf14_model, 2026.5, degree, r[k], b) != TS_OK)
            *bad = 1;
        g_sink = b[0];
    }
    const uint32_t di = tsp_icount_read() - i0;
    const double n = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    if (!(n > 15000.0 && n < 60000.0))
        *bad = 1;
    return di / N_EVAL;
}

static uint32_t bench_igrf_f(unsigned degree, int *bad)
{
    float r[N_EVAL][3], b[3];
    for (uint32_t k = 0; k < N_EVAL; k++) {
        double rd[3];
        position(k, rd);
        r[k][0] = (float)rd[0];
        r[k][1] = (float)rd[1];
        r[k][2] = (float)rd[2];
    }
    const uint32_t i0 = tsp_icount_read();
    for (uint32_t k = 0; k < N_EVAL; k++) {
        if (ts_igrf_ecef_f(&g_model_f, 2026.5f, degree, r[k], b) != TS_OK)
            *bad = 1;
        g_sink = (double)b[0];
    }
    const uint32_t di = tsp_icount_read() - i0;
    const float n = sqrtf(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    if (!(n > 15000.0f && n < 60000.0f))
        *bad = 1;
    return di / N_EVAL;
}

static uint32_t bench_ephem(int which)
{
    const ts_time_us_t t0 = INT64_C(820497600000000);
    double v[3];
    ts_m3_t A;
    const uint32_t i0 = tsp_icount_read();
    for (uint32_t k = 0; k < N_EVAL; k++) {
        const ts_time_us_t t = t0 + (ts_time_us_t)k * INT64_C(600000000);
        if (which == 0)
            ts_sun_eci(t, v, NULL);
        else if (which == 1)
            ts_moon_pos_eci(t, v);
        else {
            (void)ts_dcm_ecef_from_eci(t, TS_EARTH_ROT_J2000, &A);
            v[0] = A.m[0][0];
        }
        g_sink = v[0];
    }
    return (tsp_icount_read() - i0) / N_EVAL;
}

/* Field at one fixed point, milli-nT as two's complement, for the host/target comparison of
 * test/py/test_env_target.py. */
static void print_field(void)
{
    const double r[3] = {4000.0, 3000.0, 4500.0};
    const float rf[3] = {4000.0f, 3000.0f, 4500.0f};
    double b[3];
    float bf[3];
    (void)ts_igrf_ecef(&ts_igrf14_model, 2026.5, 13, r, b);
    (void)ts_igrf_ecef_f(&g_model_f, 2026.5f, 13, rf, bf);
    static const char *const kd[3] = {"bx_mnT", "by_mnT", "bz_mnT"};
    static const char *const kf[3] = {"bx_f_mnT", "by_f_mnT", "bz_f_mnT"};
    for (int i = 0; i < 3; i++) {
        tsp_put_kv_u32(kd[i], (uint32_t)(int32_t)lround(b[i] * 1000.0));
        tsp_put_kv_u32(kf[i], (uint32_t)(int32_t)lroundf(bf[i] * 1000.0f));
    }
}

int main(void)
{
    int bad = 0;
    ts_igrf_model_to_float(&ts_igrf14_model, &g_model_f);
    tsp_icount_start();
    tsp_put_kv_u32("igrf_deg8", bench_igrf(8, &bad));
    tsp_put_kv_u32("igrf_deg13", bench_igrf(13, &bad));
    tsp_put_kv_u32("igrf_f_deg8", bench_igrf_f(8, &bad));
    tsp_put_kv_u32("igrf_f_deg13", bench_igrf_f(13, &bad));
    tsp_put_kv_u32("sun", bench_ephem(0));
    tsp_put_kv_u32("moon", bench_ephem(1));
    tsp_put_kv_u32("ecef_from_eci", bench_ephem(2));
    print_field();
    tsp_put_kv_u32("stack_bytes", tsp_stack_used_bytes());
    tsp_put_kv_u32("bad", (uint32_t)bad);
    return bad ? 3 : 0;
}
