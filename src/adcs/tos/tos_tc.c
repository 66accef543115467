/* INTERBALL TS estimator: telecommands (paper's list: initial L, c, initial phase and rate, initial
 * TS and period, the two mode commands) and the 10-min telemetry set. Every parameter is checked
 * before anything changes. */
#include <math.h>
#include <string.h>
#include "topspin/codec.h"
#include "topspin/tos.h"

/* A linear gamma model from an uplinked phase and rate: pulses start at once. Its predicted phase
 * sigma is the window floor (issue 21, honest gate: an uplink is taken as good as one window, no
 * better; its rate as exact, so the gate keeps it until the shadow limit). */
static void seed_solution(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                          double gamma_rad, double omega)
{
    (void)memset(&s->sol, 0, sizeof s->sol);
    s->sol.valid = true;
    s->sol.t_ref_us = t_us;
    s->sol.t_end_us = t_us;
    s->sol.t_mid_us = t_us;
    s->sol.npar = 2;
    s->sol.x[0] = gamma_rad;
    s->sol.x[1] = -omega;
    s->sol.sigma_phase_rad = c->phase_floor_rad;
    s->acc.rate_locked = true;
    s->acc.omega_prior = omega;
    s->omega_seed = omega;
}

static ts_status_t tc_set_l0(ts_tos_state_t *s, const uint8_t *d, size_t len)
{
    if (len != 24u) {
        return TS_ERR_ARG;
    }
    double v[3] = {ts_get_f64(d), ts_get_f64(d + 8), ts_get_f64(d + 16)};
    double n = ts_v3_norm(v);
    if (!ts_v3_is_finite(v) || !(fabs(n - 1.0) <= 1e-3)) {
        return TS_ERR_RANGE;
    }
    ts_v3_scale(s->l0_ref, 1.0 / n, v);
    s->l0_known = true;
    s->l0_weight = 1e30;   /* the ground's L: counts L0_WEIGHT_CAP in-flight windows (update_l0) */
    s->l0_sigma_rad = 0.0; /* its error is the ground's (docs/tos.md) */
    return TS_OK;
}

static ts_status_t tc_set_phase_rate(ts_tos_state_t *s, const ts_tos_config_t *c, const uint8_t *d,
                                     size_t len)
{
    if (len != 24u) {
        return TS_ERR_ARG;
    }
    ts_time_us_t t = ts_get_i64(d);
    double g = ts_get_f64(d + 8), w = ts_get_f64(d + 16);
    if (!isfinite(g) || fabs(g) > 100.0 || !(w >= c->omega_min_radps && w <= c->omega_max_radps)) {
        return TS_ERR_RANGE;
    }
    seed_solution(s, c, t, g, w);
    return TS_OK;
}

static ts_status_t tc_set_ts(ts_tos_state_t *s, const ts_tos_config_t *c, const uint8_t *d,
                             size_t len)
{
    if (len != 16u) {
        return TS_ERR_ARG;
    }
    ts_time_us_t t = ts_get_i64(d);
    double p = ts_get_f64(d + 8);
    if (!isfinite(p) || !(p > 0.0)) {
        return TS_ERR_RANGE;
    }
    double w = TS_TWO_PI / p;
    if (!(w >= c->omega_min_radps && w <= c->omega_max_radps)) {
        return TS_ERR_RANGE;
    }
    seed_solution(s, c, t, 0.0, w); /* gamma = 0 at the TS instant (eq 11) */
    return TS_OK;
}

static ts_status_t tc_set_f64(double *dst, const uint8_t *d, size_t len, double lo, double hi)
{
    if (len != 8u) {
        return TS_ERR_ARG;
    }
    double v = ts_get_f64(d);
    if (!isfinite(v) || v <= lo || v > hi) {
        return TS_ERR_RANGE;
    }
    *dst = v;
    return TS_OK;
}

ts_status_t ts_tos_tc(ts_tos_state_t *s, ts_tos_config_t *c, ts_time_us_t t_us, uint16_t opcode,
                      const uint8_t *data, size_t len)
{
    (void)t_us;
    if (!s || !c || (len && !data)) {
        return TS_ERR_ARG;
    }
    switch (opcode) {
    case TS_TOS_TC_SET_L0:
        return tc_set_l0(s, data, len);
    case TS_TOS_TC_SET_C:
        return tc_set_f64(&c->c_ratio, data, len, 0.0, 2.0);
    case TS_TOS_TC_SET_PHASE_RATE:
        return tc_set_phase_rate(s, c, data, len);
    case TS_TOS_TC_SET_TS:
        return tc_set_ts(s, c, data, len);
    case TS_TOS_TC_SET_MODE:
        if (len != 1u) {
            return TS_ERR_ARG;
        }
        if (data[0] >= TS_TOS_MODE_COUNT) {
            return TS_ERR_RANGE;
        }
        s->mode = data[0];
        return TS_OK;
    case TS_TOS_TC_SET_STEP:
        return tc_set_f64(&c->sample_step_s, data, len, 0.199999, 60.0);
    default:
        return TS_ERR_UNKNOWN_OPCODE;
    }
}

size_t ts_tos_tm_payload(const ts_tos_state_t *s, uint8_t *buf, size_t cap)
{
    if (!s || !buf || cap < TS_TOS_TM_PAYLOAD_BYTES) {
        return 0;
    }
    size_t n = 0;
    const ts_tos_alg2_fit_t *f = &s->fit2;
    double w1 = s->sol.valid ? -s->sol.x[1] : 0.0;
    n += ts_put_i64(&buf[n], s->sol.valid ? s->sol.t_ref_us : f->t0_us);
    for (size_t i = 0; i < 5u; i++) {
        n += ts_put_f64(&buf[n], f->A[i]);
    }
    for (size_t i = 0; i < 5u; i++) {
        n += ts_put_f64(&buf[n], f->B[i]);
    }
    n += ts_put_f64(&buf[n], w1);
    n += ts_put_f64(&buf[n], s->sol.c_ratio * w1);
    for (size_t i = 0; i < 3u; i++) {
        n += ts_put_f64(&buf[n], s->l_body[i]);
    }
    for (size_t i = 0; i < 3u; i++) {
        n += ts_put_f64(&buf[n], s->l0_ref[i]);
    }
    ts_time_us_t t = (s->sol.valid && s->pulse.armed) ? s->pulse.next_us : 0;
    for (size_t k = 0; k < 3u; k++) { /* the next three TS instants */
        ts_time_us_t tn = 0;
        n += ts_put_i64(&buf[n], t);
        t = (t != 0 && ts_tos_next_ts(&s->sol, t, &tn) == TS_OK) ? tn : 0;
    }
    n += ts_put_f64(&buf[n], s->sol.x[0]);
    n += ts_put_f64(&buf[n], s->sol.x[1]);
    n += ts_put_f32(&buf[n], (float)s->sol.resid_rms_rad);
    n += ts_put_f32(&buf[n], (float)s->sol.cond);
    n += ts_put_u16(&buf[n], s->sol.n);
    n += ts_put_u32(&buf[n], s->flags);
    buf[n++] = s->active_alg;
    buf[n++] = s->mode;
    return n;
}
