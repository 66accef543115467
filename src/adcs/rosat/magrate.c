/* ROSAT magnetometer-derived body rate: eq (R1)-(R2) of include/topspin/rosat_magrate.h. */
#include <math.h>
#include <string.h>
#include "topspin/math.h"
#include "topspin/rosat_magrate.h"

ts_status_t ts_rosat_magrate_init(ts_rosat_magrate_state_t *s, const ts_rosat_magrate_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    if (c->period_us < 0 || c->settle_us < 0 || c->max_gap_us <= 0 || !(c->min_field_nT > 0.0) ||
        !(c->max_field_nT > c->min_field_nT) || !(c->unobs_angle_rad >= 0.0) ||
        !(c->unobs_angle_rad < 0.5 * TS_PI)) {
        return TS_ERR_RANGE;
    }
    ts_rosat_magrate_reset(s);
    return TS_OK;
}

void ts_rosat_magrate_reset(ts_rosat_magrate_state_t *s)
{
    if (!s) {
        return;
    }
    (void)memset(s, 0, sizeof *s);
    s->t_coils_off_us = INT64_MIN / 4; /* coils off "since ever" */
}

ts_status_t ts_rosat_magrate_vector_rate(double w_perp_b[3], const double v1_b[3],
                                         const double v2_b[3], const double dvref_b[3], double dt_s)
{
    if (!(dt_s > 0.0)) {
        return TS_ERR_ARG;
    }
    double v_mid[3], dv_b[3], d[3];
    ts_v3_add(v_mid, v1_b, v2_b);
    ts_v3_scale(v_mid, 0.5, v_mid);
    double n2 = ts_v3_dot(v_mid, v_mid);
    if (!(n2 > 1e-24) || !isfinite(n2)) {
        return TS_ERR_SINGULAR;
    }
    /* d = A dB_r/dt - dB_b/dt (eq R1), then w_perp = B x d / |B|^2 (eq R2) */
    ts_v3_sub(dv_b, v2_b, v1_b);
    ts_v3_sub(d, dvref_b, dv_b);
    ts_v3_scale(d, 1.0 / dt_s, d);
    ts_v3_cross(w_perp_b, v_mid, d);
    ts_v3_scale(w_perp_b, 1.0 / n2, w_perp_b);
    return TS_OK;
}

double ts_rosat_magrate_obs_metric(const double v_unit_b[3], const double axes_b[][3], uint8_t n)
{
    double m = 0.0;
    for (uint8_t i = 0; i < n; i++) {
        m = fmax(m, fabs(ts_v3_dot(v_unit_b, axes_b[i])));
    }
    return m;
}

/* Coil blanking: remember when the coils last went off; a sample is usable after settle_us. */
static bool coils_settled(ts_rosat_magrate_state_t *s, const ts_rosat_magrate_config_t *c,
                          ts_time_us_t t_us, bool coils_on)
{
    if (coils_on) {
        s->coils_were_on = true;
        return false;
    }
    if (s->coils_were_on) {
        s->coils_were_on = false;
        s->t_coils_off_us = t_us;
    }
    return ts_time_diff_us(t_us, s->t_coils_off_us) >= c->settle_us; /* any TIME: saturated */
}

static bool sample_ok(const ts_rosat_magrate_config_t *c, const ts_rosat_magrate_input_t *in)
{
    if (!in->mag_valid || !in->ref_valid || !ts_v3_is_finite(in->b_body_nT) ||
        !ts_v3_is_finite(in->b_ref_nT)) {
        return false;
    }
    double n = ts_v3_norm(in->b_body_nT);
    return n >= c->min_field_nT && n <= c->max_field_nT;
}

static void make_rate(ts_rosat_magrate_state_t *s, const ts_rosat_magrate_input_t *in,
                      ts_time_us_t t_us, ts_rosat_magrate_output_t *out)
{
    /* model term (A_1 + A_2)/2 (B_r2 - B_r1), rotated with both attitude estimates */
    double dref[3], d1[3], d2[3], dvref_b[3];
    ts_v3_sub(dref, in->b_ref_nT, s->b_prev_ref_nT);
    ts_quat_rotate_frame(d1, s->q_prev_body_ref, dref);
    ts_quat_rotate_frame(d2, in->q_body_ref, dref);
    ts_v3_add(dvref_b, d1, d2);
    ts_v3_scale(dvref_b, 0.5, dvref_b);
    double dt_s = (double)(t_us - s->t_prev_us) * 1e-6;
    if (ts_rosat_magrate_vector_rate(out->w_perp_body_radps, s->b_prev_body_nT, in->b_body_nT,
                                     dvref_b, dt_s) == TS_OK) {
        out->new_rate = true;
        out->t_rate_us = s->t_prev_us + (t_us - s->t_prev_us) / 2;
        s->rates++;
    }
}

ts_status_t ts_rosat_magrate_step(ts_rosat_magrate_state_t *s, const ts_rosat_magrate_config_t *c,
                                  ts_time_us_t t_us, const ts_rosat_magrate_input_t *in,
                                  ts_rosat_magrate_output_t *out)
{
    if (!s || !c || !in || !out || in->n_gyro > TS_MAX_GYROS) {
        return TS_ERR_ARG;
    }
    (void)memset(out, 0, sizeof *out);
    /* the observability of the last usable sample holds until the next one */
    out->unobservable = s->unobservable;
    out->obs_metric = s->obs_metric;
    ts_v3_copy(out->b_unit_body, s->b_unit_body);
    bool settled = coils_settled(s, c, t_us, in->coils_on);
    if (!settled || (s->have_prev && ts_time_diff_us(t_us, s->t_prev_us) < c->period_us)) {
        return TS_OK; /* outside the sampling schedule: nothing to do */
    }
    if (!sample_ok(c, in)) {
        if (in->mag_valid) {
            s->refused++;
        }
        return in->mag_valid ? TS_ERR_INVALID_INPUT : TS_OK;
    }
    out->sampled = true;
    s->samples++;
    (void)ts_v3_unit(out->b_unit_body, in->b_body_nT);
    out->obs_metric = ts_rosat_magrate_obs_metric(out->b_unit_body, in->gyro_axis_body, in->n_gyro);
    out->unobservable = out->obs_metric < sin(c->unobs_angle_rad);
    s->unobservable = out->unobservable;
    s->obs_metric = out->obs_metric;
    ts_v3_copy(s->b_unit_body, out->b_unit_body);
    if (s->have_prev && ts_time_diff_us(t_us, s->t_prev_us) <= c->max_gap_us) {
        make_rate(s, in, t_us, out);
    }
    s->have_prev = true;
    s->t_prev_us = t_us;
    ts_v3_copy(s->b_prev_body_nT, in->b_body_nT);
    ts_v3_copy(s->b_prev_ref_nT, in->b_ref_nT);
    (void)memcpy(s->q_prev_body_ref, in->q_body_ref, sizeof s->q_prev_body_ref);
    return TS_OK;
}
