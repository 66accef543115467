/* Target benchmark of the SCD spin-axis attitude module (issue 18, QEMU -icount): instructions
 * per 15.5 s set (32-sample x/y sinusoid fit with one spike to reject, Newton-Raphson magnetic
 * aspect, sun aspect, Shuster's solution with covariance) and per EKF step (propagation over
 * 62 s plus three scalar updates). Inputs: a hand-built 90 rpm set with SCD1's biases. */
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "topspin/port.h"
#include "topspin/scdad.h"

static ts_scdad_state_t g_s;
static ts_scdad_config_t g_c;

static void build_set(ts_scdad_mag_input_t *mi, ts_scdad_sun_input_t *si, double phase0)
{
    const double w = 90.0 * TS_TWO_PI / 60.0;
    memset(mi, 0, sizeof *mi);
    memset(si, 0, sizeof *si);
    for (int k = 0; k < TS_SCDAD_SET_N; k++) {
        const double a = w * 0.5 * k + phase0;
        mi->x[k] = 250.0 * cos(a) - 16.0 + 0.3 * sin(7.0 * k);
        mi->y[k] = -250.0 * sin(a) + 55.0 + 0.3 * cos(5.0 * k);
        mi->z[k] = -120.0;
        si->word[k] = (uint8_t)(k < 20 ? 62 : 63);
    }
    mi->x[17] += 40.0;
    mi->valid_mask = si->valid_mask = 0xffffffffu;
    mi->omega_seed_radps = w * 1.002;
    si->n = TS_SCDAD_SET_N;
}

int main(void)
{
    ts_scdad_config_default(&g_c);
    if (ts_scdad_init(&g_s, &g_c) != TS_OK)
        return 2;
    const double a0[3] = {0.4, 0.5, 0.7681146};
    if (ts_scdad_est_seed(&g_s.est, &g_c.est, 0, a0, 9.42) != TS_OK)
        return 2;
    tsp_icount_start();
    uint64_t sum_set = 0, sum_est = 0;
    uint32_t max_set = 0, max_est = 0, n = 0, ok = 0;
    ts_scdad_mag_input_t mi;
    ts_scdad_sun_input_t si;
    for (uint32_t k = 1; k <= 8; k++) {
        build_set(&mi, &si, 0.3 * k);
        si.new_pass = (k % 4u) == 1u;
        const ts_time_us_t t = (ts_time_us_t)k * 62000000;
        uint32_t i0 = tsp_icount_read();
        ts_scdad_mag_output_t mo;
        ts_scdad_sun_output_t so;
        ts_status_t st = ts_scdad_mag_step(&g_s.mag, &g_c.mag, t, &mi, &mo);
        (void)ts_scdad_sun_step(&g_s.sun, &g_c.sun, t, &si, &so);
        double th = 0.0, sth = 0.0;
        const double bp[2] = {mo.amp[0], mo.amp[1]}, sp[2] = {0.2, 0.2};
        if (st == TS_OK)
            st = ts_scdad_mag_aspect(bp, sp, mo.z_mean, 0.0, 300.0, 3.0, 0.5, 20u, 1e-9, &th, &sth,
                                     NULL);
        ts_scdad_att_input_t ai;
        memset(&ai, 0, sizeof ai);
        ts_v3_set(ai.w1_b, sin(th), 0.0, cos(th));
        ts_v3_set(ai.v1_r, 0.6, 0.0, -0.8);
        ts_v3_set(ai.v2_r, 0.0, 1.0, 0.0);
        ts_v3_set(ai.s2_b, 0.0, 0.0, 1.0);
        ai.d = cos(so.aspect_rad);
        ai.have_prior = true;
        memcpy(ai.prior_axis_r, a0, sizeof a0);
        ts_scdad_att_output_t ao;
        (void)ts_scdad_att_step(&g_s.att, &g_c.att, t, &ai, &ao);
        uint32_t di = tsp_icount_read() - i0;
        sum_set += di;
        max_set = di > max_set ? di : max_set;
        ok += st == TS_OK ? 1u : 0u;
        ts_scdad_est_input_t ei;
        memset(&ei, 0, sizeof ei);
        ts_v3_set(ei.b_ref_t, 1.8e-5, 0.0, -2.4e-5);
        ts_v3_set(ei.b_dot_tps, 0.0, 2e-8, 0.0);
        ts_v3_set(ei.sun_r, 0.0, 1.0, 0.0);
        ei.have_sun = ei.have_mag = ei.have_rate = true;
        ei.sun_aspect_rad = so.aspect_rad;
        ei.sigma_sun_rad = 0.005;
        ei.mag_aspect_rad = th;
        ei.sigma_mag_rad = 0.005;
        ei.rate_radps = mo.omega_radps;
        ei.sigma_rate_radps = 2e-4;
        ts_scdad_est_output_t eo;
        i0 = tsp_icount_read();
        (void)ts_scdad_est_step(&g_s.est, &g_c.est, t, &ei, &eo);
        di = tsp_icount_read() - i0;
        sum_est += di;
        max_est = di > max_est ? di : max_est;
        n++;
    }
    tsp_put_kv_u32("set_mean", (uint32_t)(sum_set / n));
    tsp_put_kv_u32("set_max", max_set);
    tsp_put_kv_u32("est_mean", (uint32_t)(sum_est / n));
    tsp_put_kv_u32("est_max", max_est);
    tsp_put_kv_u32("sets_ok", ok);
    tsp_put_kv_u32("state_bytes", (uint32_t)sizeof(ts_scdad_state_t));
    tsp_put_kv_u32("stack_bytes", tsp_stack_used_bytes());
    return ok == n ? 0 : 3;
}
