/* ROSAT rate-source selection with hysteresis and rate composition
 * (include/topspin/rosat_ratesel.h; Bollner et al. 1994, seed 002 L3198). */
#include <math.h>
#include <string.h>
#include "topspin/rosat_ratesel.h"

static const char *const src_names[TS_ROSAT_RATE_COUNT] = {"gyro", "star", "sun", "mag", "euler"};

const char *ts_rosat_ratesel_src_name(ts_rosat_ratesel_src_t s)
{
    return (unsigned)s < TS_ROSAT_RATE_COUNT ? src_names[s] : "?";
}

ts_status_t ts_rosat_ratesel_init(ts_rosat_ratesel_state_t *s, const ts_rosat_ratesel_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    if (!(c->q_exit >= 0.0) || !(c->q_enter > c->q_exit) || !(c->q_enter <= 1.0) ||
        c->n_confirm == 0u || c->n_lose == 0u || !(c->sigma_gyro_radps > 0.0) ||
        !(c->sigma_star_radps > 0.0) || !(c->sigma_sun_radps > 0.0) ||
        !(c->sigma_mag_radps > 0.0) || !(c->sigma_prior_radps > 0.0)) {
        return TS_ERR_RANGE;
    }
    ts_m3_t J_inv;
    if (ts_m3_inverse(&J_inv, &c->inertia_kgm2) != TS_OK) {
        return TS_ERR_RANGE;
    }
    ts_rosat_ratesel_reset(s);
    return TS_OK;
}

void ts_rosat_ratesel_reset(ts_rosat_ratesel_state_t *s)
{
    if (!s) {
        return;
    }
    (void)memset(s, 0, sizeof *s);
    s->src = TS_ROSAT_RATE_EULER;
}

ts_status_t ts_rosat_ratesel_log_get(const ts_rosat_ratesel_state_t *s, uint32_t i,
                                     ts_rosat_ratesel_switch_t *out)
{
    if (!s || !out) {
        return TS_ERR_ARG;
    }
    if (i >= s->n_switches || i >= TS_ROSAT_RATESEL_LOG) {
        return TS_ERR_EMPTY;
    }
    *out = s->log[(s->n_switches - 1u - i) % TS_ROSAT_RATESEL_LOG];
    return TS_OK;
}

void ts_rosat_ratesel_euler_step(double w_out[3], const ts_m3_t *J, const ts_m3_t *J_inv,
                                 const double w[3], const double torque_Nm[3], const double h_w[3],
                                 double dt_s)
{
    /* J dw/dt = T - w x (J w + h_w): rigid body with wheel momentum h_w (body axes) */
    double wk[3], wm[3];
    ts_v3_copy(wk, w);
    for (int pass = 0; pass < 2; pass++) {
        double H[3], gyro[3], rhs[3], wdot[3];
        ts_m3_mul_v3(H, J, wk);
        ts_v3_add(H, H, h_w);
        ts_v3_cross(gyro, wk, H);
        ts_v3_sub(rhs, torque_Nm, gyro);
        ts_m3_mul_v3(wdot, J_inv, rhs);
        if (pass == 0) {
            ts_v3_axpy(wm, 0.5 * dt_s, wdot, w); /* midpoint */
            ts_v3_copy(wk, wm);
        } else {
            ts_v3_axpy(w_out, dt_s, wdot, w);
        }
    }
}

static uint8_t usable_gyros(const ts_rosat_ratesel_config_t *c, const ts_rosat_ratesel_input_t *in,
                            bool use[TS_MAX_GYROS])
{
    uint8_t n = 0;
    for (uint8_t i = 0; i < in->n_gyro; i++) {
        use[i] = in->gyro_valid[i] && ((unsigned)c->gyro_enable_mask & (1u << i)) != 0u &&
                 isfinite(in->gyro_rate_radps[i]) && ts_v3_is_finite(in->gyro_axis_body[i]);
        n = (uint8_t)(n + (use[i] ? 1u : 0u));
    }
    return n;
}

static bool meas_ok(const ts_rosat_ratesel_meas_t *m, double qmin)
{
    return m->available && isfinite(m->quality) && m->quality >= qmin &&
           ts_v3_is_finite(m->w_body_radps) && ts_v3_is_finite(m->dir_b);
}

/* Is source k acceptable at quality level qmin? */
static bool src_ok(int k, uint8_t n_used, const ts_rosat_ratesel_input_t *in, double qmin)
{
    if (k == TS_ROSAT_RATE_GYRO) {
        return n_used >= 3u;
    }
    if (k == TS_ROSAT_RATE_EULER) {
        return true;
    }
    return meas_ok(&in->src[k], qmin);
}

static void log_switch(ts_rosat_ratesel_state_t *s, ts_time_us_t t_us, int to, uint8_t reason)
{
    ts_rosat_ratesel_switch_t *e = &s->log[s->n_switches % TS_ROSAT_RATESEL_LOG];
    e->t_us = t_us;
    e->from = (uint8_t)s->src;
    e->to = (uint8_t)to;
    e->reason = reason;
    s->n_switches++;
    s->src = (ts_rosat_ratesel_src_t)to;
    s->bad_count = 0;
}

static int best_ok(uint8_t n_used, const ts_rosat_ratesel_input_t *in, double qmin)
{
    for (int k = 0; k < TS_ROSAT_RATE_COUNT; k++) {
        if (src_ok(k, n_used, in, qmin)) {
            return k;
        }
    }
    return TS_ROSAT_RATE_EULER;
}

static bool select_source(ts_rosat_ratesel_state_t *s, const ts_rosat_ratesel_config_t *c,
                          ts_time_us_t t_us, const ts_rosat_ratesel_input_t *in, uint8_t n_used)
{
    for (int k = 0; k < TS_ROSAT_RATE_COUNT; k++) {
        bool good = src_ok(k, n_used, in, c->q_enter);
        s->good_count[k] =
            good ? (uint16_t)(s->good_count[k] < UINT16_MAX ? s->good_count[k] + 1u : UINT16_MAX)
                 : 0u;
    }
    if (!s->started) {
        s->started = true;
        log_switch(s, t_us, best_ok(n_used, in, c->q_exit), TS_ROSAT_SW_INIT);
        return true;
    }
    int cur = (int)s->src;
    if (cur == TS_ROSAT_RATE_GYRO && n_used < 3u) { /* a gyro lost: no waiting */
        log_switch(s, t_us, best_ok(n_used, in, c->q_exit), TS_ROSAT_SW_GYROS);
        return true;
    }
    if (!src_ok(cur, n_used, in, c->q_exit)) {
        if (++s->bad_count < c->n_lose) {
            return false;
        }
        log_switch(s, t_us, best_ok(n_used, in, c->q_exit), TS_ROSAT_SW_LOST);
        return true;
    }
    s->bad_count = 0;
    for (int k = 0; k < cur; k++) {
        if (s->good_count[k] >= c->n_confirm) {
            log_switch(s, t_us, k,
                       k == TS_ROSAT_RATE_GYRO ? TS_ROSAT_SW_GYROS : TS_ROSAT_SW_BETTER);
            return true;
        }
    }
    return false;
}

static void add_info(double N[9], double b[3], const ts_m3_t *P, const double w[3], double wt)
{
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            N[i * 3 + j] += wt * P->m[i][j];
            b[i] += wt * P->m[i][j] * w[j];
        }
    }
}

static double src_sigma(const ts_rosat_ratesel_config_t *c, int k)
{
    return k == TS_ROSAT_RATE_STAR  ? c->sigma_star_radps
           : k == TS_ROSAT_RATE_SUN ? c->sigma_sun_radps
                                    : c->sigma_mag_radps;
}

/* Weighted least-squares composition (header, "Composition"). */
static ts_status_t compose(const ts_rosat_ratesel_state_t *s, const ts_rosat_ratesel_config_t *c,
                           const ts_rosat_ratesel_input_t *in, const bool use[TS_MAX_GYROS],
                           const double w_prior[3], double w_out[3], double *cond)
{
    double N[9] = {0}, b[3] = {0};
    ts_m3_t P;
    /* random walk: the prior uncertainty grows with the steps since the last complementary
     * measurement (sigma_prior per sqrt(step)) */
    const double n = s->steps_since_fresh > 1u ? (double)s->steps_since_fresh : 1.0;
    const double k = in->prior_scale > 1.0 && isfinite(in->prior_scale) ? in->prior_scale : 1.0;
    const double sp =
        s->have_rate ? k * c->sigma_prior_radps * sqrt(n) : 1e3 * c->sigma_prior_radps;
    ts_m3_identity(&P);
    add_info(N, b, &P, w_prior, 1.0 / (sp * sp));
    for (uint8_t i = 0; i < in->n_gyro; i++) {
        if (!use[i]) {
            continue;
        }
        const double *g = in->gyro_axis_body[i];
        double gw[3];
        for (int r = 0; r < 3; r++) {
            for (int q = 0; q < 3; q++) {
                P.m[r][q] = g[r] * g[q];
            }
        }
        /* P w = g m for any w with g.w = m: use w = g m / |g|^2 */
        ts_v3_scale(gw, in->gyro_rate_radps[i] / ts_v3_dot(g, g), g);
        add_info(N, b, &P, gw, 1.0 / (c->sigma_gyro_radps * c->sigma_gyro_radps));
    }
    int src = (int)s->src;
    if (src != TS_ROSAT_RATE_GYRO && src != TS_ROSAT_RATE_EULER && in->src[src].fresh) {
        const ts_rosat_ratesel_meas_t *m = &in->src[src];
        double sig = src_sigma(c, src);
        for (int r = 0; r < 3; r++) {
            for (int q = 0; q < 3; q++) {
                P.m[r][q] = (r == q ? 1.0 : 0.0) -
                            (src == TS_ROSAT_RATE_STAR ? 0.0 : m->dir_b[r] * m->dir_b[q]);
            }
        }
        add_info(N, b, &P, m->w_body_radps, 1.0 / (sig * sig));
    }
    return ts_cholesky_solve(3, N, b, w_out, 1e30, cond);
}

ts_status_t ts_rosat_ratesel_step(ts_rosat_ratesel_state_t *s, const ts_rosat_ratesel_config_t *c,
                                  ts_time_us_t t_us, const ts_rosat_ratesel_input_t *in,
                                  ts_rosat_ratesel_output_t *out)
{
    if (!s || !c || !in || !out || in->n_gyro > TS_MAX_GYROS) {
        return TS_ERR_ARG;
    }
    if (s->have_rate && t_us <= s->t_us) {
        return TS_ERR_TIME;
    }
    bool use[TS_MAX_GYROS] = {false};
    uint8_t n_used = usable_gyros(c, in, use);
    out->switched = select_source(s, c, t_us, in, n_used);
    double w_prior[3] = {0, 0, 0};
    if (s->have_rate) {
        double h[3] = {0, 0, 0}, T[3] = {0, 0, 0};
        if (ts_v3_is_finite(in->h_wheels_body_Nms) && ts_v3_is_finite(in->torque_body_Nm)) {
            ts_v3_copy(h, in->h_wheels_body_Nms);
            ts_v3_copy(T, in->torque_body_Nm);
        }
        ts_m3_t J_inv;
        if (ts_m3_inverse(&J_inv, &c->inertia_kgm2) != TS_OK) {
            return TS_ERR_RANGE; /* config changed to a singular inertia: state kept */
        }
        ts_rosat_ratesel_euler_step(w_prior, &c->inertia_kgm2, &J_inv, s->w_body_radps, T, h,
                                    (double)(t_us - s->t_us) * 1e-6);
    }
    double w[3];
    ts_status_t st = compose(s, c, in, use, w_prior, w, &out->cond);
    if (st != TS_OK || !ts_v3_is_finite(w)) {
        return TS_ERR_SINGULAR; /* cannot happen with the prior term; state kept */
    }
    ts_v3_copy(s->w_body_radps, w);
    int k = (int)s->src;
    bool fresh = k == TS_ROSAT_RATE_GYRO || (k != TS_ROSAT_RATE_EULER && in->src[k].fresh);
    s->steps_since_fresh = fresh                            ? 0u
                           : s->steps_since_fresh < 100000u ? s->steps_since_fresh + 1u
                                                            : s->steps_since_fresh;
    s->have_rate = true;
    s->t_us = t_us;
    ts_v3_copy(out->w_body_radps, w);
    out->src = s->src;
    out->n_gyro_used = n_used;
    return TS_OK;
}

/* ---- telecommand ---- */
ts_status_t ts_rosat_ratesel_tc_check(uint16_t opcode, const uint8_t *data, size_t len)
{
    if (opcode != TS_TC_ROSAT_GYRO_MASK) {
        return TS_ERR_UNKNOWN_OPCODE;
    }
    if (len != 1u || data == NULL) {
        return TS_ERR_ARG;
    }
    return data[0] != 0u && data[0] < (1u << TS_MAX_GYROS) ? TS_OK : TS_ERR_RANGE;
}

ts_status_t ts_rosat_ratesel_tc(const ts_rosat_ratesel_state_t *s, ts_rosat_ratesel_config_t *c,
                                ts_time_us_t t_us, uint16_t opcode, const uint8_t *data, size_t len)
{
    (void)t_us;
    const ts_status_t st = ts_rosat_ratesel_tc_check(opcode, data, len);
    if (s == NULL || c == NULL || st != TS_OK) {
        return s == NULL || c == NULL ? TS_ERR_ARG : st;
    }
    c->gyro_enable_mask = data[0];
    return TS_OK;
}
