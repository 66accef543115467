/* ROSAT strapdown attitude, drift estimation and sun/magnetometer updates: eqs (A1)-(A2) of
 * include/topspin/rosat_att.h. */
#include <math.h>
#include <string.h>
#include "topspin/codec.h"
#include "topspin/math.h"
#include "topspin/rosat_att.h"

ts_status_t ts_rosat_att_init(ts_rosat_att_state_t *s, const ts_rosat_att_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    if (!(c->update_limit_rad >= 0.0) || !(c->gain > 0.0) || !(c->gain <= 1.0) ||
        !(c->drift_gain >= 0.0) || !(c->drift_gain <= 1.0) || !(c->drift_max_radps >= 0.0) ||
        c->drift_window_us <= 0 || !(c->sigma_sun_rad > 0.0) || !(c->sigma_mag_rad > 0.0) ||
        !(c->sigma_prior_rad >= 0.0)) {
        return TS_ERR_RANGE;
    }
    ts_rosat_att_reset(s);
    return TS_OK;
}

void ts_rosat_att_reset(ts_rosat_att_state_t *s)
{
    if (!s) {
        return;
    }
    (void)memset(s, 0, sizeof *s);
    ts_quat_identity(s->q_body_eci);
}

ts_status_t ts_rosat_att_set(ts_rosat_att_state_t *s, ts_time_us_t t_us, const double q[4])
{
    if (!s || !q) {
        return TS_ERR_ARG;
    }
    double qn[4];
    if (ts_quat_normalize(qn, q) != TS_OK) {
        return TS_ERR_INVALID_INPUT;
    }
    (void)memcpy(s->q_body_eci, qn, sizeof qn);
    s->t_us = t_us;
    s->t_last_update_us = t_us;
    s->t_window_us = t_us;
    ts_v3_set(s->drift_sum_rad, 0, 0, 0);
    s->started = true;
    s->gyros_used_mask = 0xFFu;
    return TS_OK;
}

ts_status_t ts_rosat_att_error(double d_body[3], const double *p, const double *m, const double *wt,
                               size_t n, double wt_prior)
{
    if (n == 0u) {
        return TS_ERR_SINGULAR;
    }
    double N[9] = {0}, b[3] = {0};
    for (size_t k = 0; k < n; k++) {
        const double *pk = &p[3u * k];
        double mxp[3];
        ts_v3_cross(mxp, &m[3u * k], pk);
        double p2 = ts_v3_dot(pk, pk);
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                N[i * 3 + j] += wt[k] * ((i == j ? p2 : 0.0) - pk[i] * pk[j]);
            }
            b[i] += wt[k] * mxp[i];
        }
    }
    /* prior (the current estimate, weight wt_prior), at least 1e-9 of the largest weight so that
     * unobserved directions get d ~ 0 */
    double wmax = 0.0;
    for (size_t k = 0; k < n; k++) {
        wmax = fmax(wmax, wt[k]);
    }
    for (int i = 0; i < 3; i++) {
        N[i * 3 + i] += fmax(wt_prior, 1e-9 * wmax);
    }
    return ts_cholesky_solve(3, N, b, d_body, 1e30, NULL);
}

/* Collect the valid unit directions (predicted, measured) and their weights. */
static size_t collect(const ts_rosat_att_state_t *s, const ts_rosat_att_config_t *c,
                      const ts_rosat_att_input_t *in, double p[2][3], double m[2][3], double wt[2],
                      ts_rosat_att_output_t *out)
{
    size_t n = 0;
    if (in->sun_valid && ts_v3_unit(m[n], in->sun_body) == TS_OK) {
        double r[3];
        if (ts_v3_unit(r, in->sun_eci) == TS_OK) {
            ts_quat_rotate_frame(p[n], s->q_body_eci, r);
            wt[n] = 1.0 / (c->sigma_sun_rad * c->sigma_sun_rad);
            out->sun_used = true;
            n++;
        }
    }
    if (in->mag_valid && ts_v3_unit(m[n], in->b_body_nT) == TS_OK) {
        double r[3];
        if (ts_v3_unit(r, in->b_eci_nT) == TS_OK) {
            ts_quat_rotate_frame(p[n], s->q_body_eci, r);
            wt[n] = 1.0 / (c->sigma_mag_rad * c->sigma_mag_rad);
            out->mag_used = true;
            n++;
        }
    }
    return n;
}

/* Drift from the corrections summed over a window (a long baseline: the ~1 deg field-model error
 * of a single magnetometer correction divided by a short interval would swamp the drift). */
static void update_drift(ts_rosat_att_state_t *s, const ts_rosat_att_config_t *c,
                         const ts_rosat_att_input_t *in, ts_time_us_t t_us)
{
    ts_time_us_t dt_us = t_us - s->t_window_us;
    if (in->drift_hold) { /* the window restarts: no drift from corrections made meanwhile */
        ts_v3_set(s->drift_sum_rad, 0, 0, 0);
        s->t_window_us = t_us;
        s->gyros_used_mask = in->gyros_used_mask;
        return;
    }
    if (dt_us < c->drift_window_us) {
        return;
    }
    double dt_s = (double)dt_us * 1e-6;
    for (uint8_t i = 0; i < in->n_gyro && i < TS_MAX_GYROS; i++) {
        if (((unsigned)s->gyros_used_mask & (1u << i)) == 0u) {
            continue;
        }
        double b = s->drift_radps[i] -
                   c->drift_gain * ts_v3_dot(in->gyro_axis_body[i], s->drift_sum_rad) / dt_s;
        s->drift_radps[i] = fmax(-c->drift_max_radps, fmin(c->drift_max_radps, b));
    }
    ts_v3_set(s->drift_sum_rad, 0, 0, 0);
    s->t_window_us = t_us;
    s->gyros_used_mask = in->gyros_used_mask;
}

static void apply(ts_rosat_att_state_t *s, const ts_rosat_att_config_t *c,
                  const ts_rosat_att_input_t *in, const double d[3], ts_time_us_t t_us)
{
    double dk[3], axis[3];
    ts_v3_scale(dk, c->gain, d);
    if (ts_v3_unit(axis, dk) == TS_OK) {
        /* A_new = (I - [dk x]) A_est: the passive DCM of the rotation by |dk| about dk */
        double dq[4];
        ts_quat_from_axis_angle(dq, axis, ts_v3_norm(dk));
        ts_quat_compose(s->q_body_eci, dq, s->q_body_eci);
    }
    ts_v3_add(s->drift_sum_rad, s->drift_sum_rad, dk);
    update_drift(s, c, in, t_us);
    s->t_last_update_us = t_us;
    s->updates++;
}

ts_status_t ts_rosat_att_step(ts_rosat_att_state_t *s, const ts_rosat_att_config_t *c,
                              ts_time_us_t t_us, const ts_rosat_att_input_t *in,
                              ts_rosat_att_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    (void)memset(out, 0, sizeof *out);
    (void)memcpy(out->q_body_eci, s->q_body_eci, sizeof out->q_body_eci);
    if (!s->started || t_us <= s->t_us) {
        return TS_ERR_TIME;
    }
    if (!ts_v3_is_finite(in->w_body_radps) || ts_v3_norm(in->w_body_radps) > 1.0) {
        return TS_ERR_INVALID_INPUT; /* > 57 deg/s is no rate this spacecraft can have */
    }
    ts_quat_propagate(s->q_body_eci, s->q_body_eci, in->w_body_radps,
                      (double)(t_us - s->t_us) * 1e-6);
    s->t_us = t_us;
    s->gyros_used_mask &= in->gyros_used_mask;
    double p[2][3], m[2][3], wt[2];
    size_t n = collect(s, c, in, p, m, wt, out);
    if (n > 0u &&
        ts_rosat_att_error(out->d_body_rad, &p[0][0], &m[0][0], wt, n,
                           c->sigma_prior_rad > 0.0
                               ? 1.0 / (c->sigma_prior_rad * c->sigma_prior_rad)
                               : 0.0) == TS_OK &&
        ts_v3_is_finite(out->d_body_rad)) {
        out->measured = true;
        s->last_residual_rad = ts_v3_norm(out->d_body_rad);
        if (s->last_residual_rad > c->update_limit_rad) {
            apply(s, c, in, out->d_body_rad, t_us);
            out->applied = true;
        }
    }
    (void)memcpy(out->q_body_eci, s->q_body_eci, sizeof out->q_body_eci);
    return TS_OK;
}

/* ---- telecommands ---- */
static ts_status_t tc_quat(const uint8_t *data, double q[4])
{
    double v[4];
    for (size_t i = 0; i < 4u; i++) {
        v[i] = ts_get_f64(&data[8u * i]);
    }
    return ts_quat_normalize(q, v) == TS_OK ? TS_OK : TS_ERR_RANGE;
}

ts_status_t ts_rosat_att_tc_check(uint16_t opcode, const uint8_t *data, size_t len)
{
    double q[4], v;
    switch (opcode) {
    case TS_TC_ROSAT_SET_ATT:
        if (len != 32u || data == NULL) {
            return TS_ERR_ARG;
        }
        return tc_quat(data, q);
    case TS_TC_ROSAT_UPDATE_LIMIT:
        if (len != 8u || data == NULL) {
            return TS_ERR_ARG;
        }
        v = ts_get_f64(data);
        return v >= 0.0 && v <= 0.2 ? TS_OK : TS_ERR_RANGE;
    default:
        return TS_ERR_UNKNOWN_OPCODE;
    }
}

ts_status_t ts_rosat_att_tc(ts_rosat_att_state_t *s, ts_rosat_att_config_t *c, ts_time_us_t t_us,
                            uint16_t opcode, const uint8_t *data, size_t len)
{
    if (s == NULL || c == NULL) {
        return TS_ERR_ARG;
    }
    const ts_status_t st = ts_rosat_att_tc_check(opcode, data, len);
    if (st != TS_OK) {
        return st;
    }
    if (opcode == TS_TC_ROSAT_UPDATE_LIMIT) {
        c->update_limit_rad = ts_get_f64(data);
        return TS_OK;
    }
    double q[4];
    (void)tc_quat(data, q);
    return ts_rosat_att_set(s, t_us, q);
}
