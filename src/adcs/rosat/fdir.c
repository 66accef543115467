/* ROSAT sensor FDIR: magnetometer liveness and range, sun-sensor liveness, gyro consistency
 * (F1) with the magnetometer rate (include/topspin/rosat_fdir.h). */
#include <math.h>
#include <string.h>
#include "topspin/math.h"
#include "topspin/rosat_fdir.h"

ts_status_t ts_rosat_fdir_init(ts_rosat_fdir_state_t *s, const ts_rosat_fdir_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    if (c->mag_dead_us <= 0 || c->frozen_n < 2u || !(c->mag_range_nT > 0.0) ||
        !(c->clamp_margin_nT >= 0.0) || !(c->clamp_margin_nT < c->mag_range_nT) ||
        !(c->pin_min_nT > 0.0) || !(c->norm_tol_nT > 0.0) || c->sun_dead_us <= 0 ||
        !(c->gyro_tol_radps > 0.0) || c->gyro_n == 0u || !(c->min_perp >= 0.0) ||
        !(c->min_perp <= 1.0) || !isfinite(c->mag_range_nT) || !isfinite(c->pin_min_nT) ||
        !isfinite(c->norm_tol_nT) || !isfinite(c->gyro_tol_radps)) {
        return TS_ERR_RANGE;
    }
    ts_rosat_fdir_reset(s, c);
    return TS_OK;
}

static void restart_acc(ts_rosat_fdir_state_t *s)
{
    (void)memset(s->gyro_sum, 0, sizeof s->gyro_sum);
    ts_v3_set(s->w_sum, 0, 0, 0);
    s->n_acc = 0;
    s->acc_mask = 0xFFu;
}

void ts_rosat_fdir_reset(ts_rosat_fdir_state_t *s, const ts_rosat_fdir_config_t *c)
{
    if (!s) {
        return;
    }
    (void)memset(s, 0, sizeof *s);
    s->clamp_nT = c ? c->mag_range_nT : INFINITY;
    restart_acc(s);
}

void ts_rosat_fdir_clear_gyros(ts_rosat_fdir_state_t *s)
{
    if (!s) {
        return;
    }
    s->gyro_failed_mask = 0;
    (void)memset(s->bad, 0, sizeof s->bad);
    (void)memset(s->gyro_same, 0, sizeof s->gyro_same);
}

/* Set or clear one flag; a rising edge is an event. */
static void set_flag(ts_rosat_fdir_state_t *s, unsigned bit, bool on)
{
    const unsigned was = (unsigned)s->flags & bit;
    if (on) {
        if (was == 0u) {
            unsigned k = 0;
            while (k < (unsigned)TS_ROSAT_FDIR_FLAG_COUNT && (bit >> k) != 1u) {
                k++;
            }
            if (k < (unsigned)TS_ROSAT_FDIR_FLAG_COUNT && s->events[k] < UINT32_MAX) {
                s->events[k]++;
            }
        }
        s->flags = (uint8_t)(s->flags | bit);
    } else {
        s->flags = (uint8_t)(s->flags & ~bit);
    }
}

static uint8_t inc8(uint8_t v)
{
    return v < UINT8_MAX ? (uint8_t)(v + 1u) : v;
}

bool ts_rosat_fdir_mag(ts_rosat_fdir_state_t *s, const ts_rosat_fdir_config_t *c, ts_time_us_t t_us,
                       const ts_rosat_fdir_mag_input_t *in)
{
    if (!s || !c || !in) {
        return false;
    }
    if (!in->valid || !ts_v3_is_finite(in->b_body_nT)) {
        if (!s->mag_seen) { /* the timer runs from the first frame */
            s->mag_seen = true;
            s->t_mag_seen_us = t_us;
        }
        set_flag(s, TS_ROSAT_FDIR_MAG_DEAD,
                 ts_time_diff_us(t_us, s->t_mag_seen_us) > c->mag_dead_us);
        return false;
    }
    s->mag_seen = true;
    s->t_mag_seen_us = t_us;
    set_flag(s, TS_ROSAT_FDIR_MAG_DEAD, false);
    /* repeats: per axis and on all three */
    const double *b = in->b_body_nT;
    bool all = s->have_prev;
    for (int i = 0; i < 3; i++) {
        bool same = s->have_prev && b[i] == s->b_prev_nT[i];
        s->same_axis[i] = same ? inc8(s->same_axis[i]) : 0u;
        all = all && same;
    }
    s->same_all = all ? inc8(s->same_all) : 0u;
    const uint8_t rep = (uint8_t)(c->frozen_n - 1u); /* frozen_n equal samples = rep repeats */
    const bool stuck = s->same_all >= rep;
    set_flag(s, TS_ROSAT_FDIR_MAG_STUCK, stuck);
    /* clamp: the configured range, or a lower one learned from an axis pinned alone */
    bool clamp = false;
    for (int i = 0; i < 3; i++) {
        const double a = fabs(b[i]);
        if (!stuck && s->same_axis[i] >= rep && a >= c->pin_min_nT && a < s->clamp_nT) {
            s->clamp_nT = a;
        }
        clamp = clamp || a >= s->clamp_nT - c->clamp_margin_nT;
    }
    set_flag(s, TS_ROSAT_FDIR_MAG_CLAMP, clamp);
    s->have_prev = true;
    ts_v3_copy(s->b_prev_nT, b);
    bool norm_bad = false; /* judged only with a reference (else the flag is kept) */
    if (in->ref_valid && ts_v3_is_finite(in->b_ref_nT)) {
        norm_bad = fabs(ts_v3_norm(b) - ts_v3_norm(in->b_ref_nT)) > c->norm_tol_nT;
        set_flag(s, TS_ROSAT_FDIR_MAG_NORM, norm_bad);
    }
    const bool ok = !stuck && !clamp && !norm_bad;
    if (!ok && s->mag_refused < UINT32_MAX) {
        s->mag_refused++;
    }
    return ok;
}

static void sun_liveness(ts_rosat_fdir_state_t *s, const ts_rosat_fdir_config_t *c,
                         ts_time_us_t t_us, const ts_rosat_fdir_input_t *in)
{
    if (in->sun_sample) {
        s->t_sun_seen_us = t_us;
        set_flag(s, TS_ROSAT_FDIR_SUN_DEAD, false);
    }
    if (in->sun_expected && !s->sun_expected) {
        s->t_expect_us = t_us; /* the timer starts when the sun should come into view */
    }
    s->sun_expected = in->sun_expected;
    if (!in->sun_expected || in->sun_sample) {
        return;
    }
    const ts_time_us_t since =
        ts_time_diff_us(s->t_sun_seen_us, s->t_expect_us) > 0 ? s->t_sun_seen_us : s->t_expect_us;
    if (ts_time_diff_us(t_us, since) > c->sun_dead_us) {
        set_flag(s, TS_ROSAT_FDIR_SUN_DEAD, true);
    }
}

/* (F1) for every gyro usable over the interval of the magnetometer rate. */
static void gyro_check(ts_rosat_fdir_state_t *s, const ts_rosat_fdir_config_t *c,
                       const ts_rosat_fdir_input_t *in)
{
    const double n = (double)s->n_acc;
    double w_mean[3];
    ts_v3_scale(w_mean, 1.0 / n, s->w_sum);
    const double *bu = in->b_unit_body;
    for (uint8_t i = 0; i < in->n_gyro; i++) {
        s->resid_radps[i] = 0.0;
        unsigned bit = 1u;
        bit <<= i;
        if (((unsigned)s->acc_mask & bit) == 0u) {
            continue;
        }
        const double *g = in->gyro_axis_body[i];
        const double gb = ts_v3_dot(g, bu);
        double gxb[3];
        ts_v3_cross(gxb, g, bu);
        if (!(ts_v3_norm(gxb) >= c->min_perp)) {
            continue;
        }
        const double r =
            s->gyro_sum[i] / n - ts_v3_dot(g, in->w_perp_body_radps) - gb * ts_v3_dot(bu, w_mean);
        s->resid_radps[i] = r;
        s->bad[i] = fabs(r) > c->gyro_tol_radps ? inc8(s->bad[i]) : 0u;
        if (s->bad[i] >= c->gyro_n) {
            s->gyro_failed_mask = (uint8_t)(s->gyro_failed_mask | bit);
        }
    }
    if (s->checks < UINT32_MAX) {
        s->checks++;
    }
}

ts_status_t ts_rosat_fdir_step(ts_rosat_fdir_state_t *s, const ts_rosat_fdir_config_t *c,
                               ts_time_us_t t_us, const ts_rosat_fdir_input_t *in,
                               ts_rosat_fdir_output_t *out)
{
    if (!s || !c || !in || !out || (unsigned)in->n_gyro > (unsigned)TS_MAX_GYROS) {
        return TS_ERR_ARG;
    }
    sun_liveness(s, c, t_us, in);
    bool lost = false;
    for (uint8_t i = 0; i < in->n_gyro; i++) {
        lost = lost || !in->gyro_valid[i];
    }
    set_flag(s, TS_ROSAT_FDIR_GYRO_LOST, lost);
    const uint8_t rep = (uint8_t)(c->frozen_n - 1u);
    for (uint8_t i = 0; i < in->n_gyro; i++) { /* frozen output */
        const double r = in->gyro_raw_radps[i];
        const bool same = in->gyro_valid[i] && r == s->gyro_prev[i];
        s->gyro_same[i] = same ? inc8(s->gyro_same[i]) : 0u;
        s->gyro_prev[i] = r;
        if (s->gyro_same[i] >= rep) {
            s->gyro_failed_mask = (uint8_t)(s->gyro_failed_mask | (1u << i));
        }
    }
    /* accumulate this frame (the readings belong to the interval ending at the next sample) */
    const uint8_t use = (uint8_t)(in->gyro_used_mask & (uint8_t)~s->gyro_failed_mask);
    if (ts_v3_is_finite(in->w_body_radps)) {
        for (uint8_t i = 0; i < in->n_gyro; i++) {
            if (((unsigned)use & (1u << i)) != 0u && isfinite(in->gyro_rate_radps[i])) {
                s->gyro_sum[i] += in->gyro_rate_radps[i];
            } else {
                s->acc_mask = (uint8_t)(s->acc_mask & ~(1u << i));
            }
        }
        ts_v3_add(s->w_sum, s->w_sum, in->w_body_radps);
        s->n_acc++;
    } else {
        s->acc_mask = 0;
    }
    if (in->mag_sampled) {
        /* (F1) needs the attitude in its model term, which only the sun bounds: not without it */
        if (in->mag_new_rate && s->n_acc > 0u &&
            ((unsigned)s->flags & TS_ROSAT_FDIR_SUN_DEAD) == 0u &&
            ts_v3_is_finite(in->w_perp_body_radps) && ts_v3_is_finite(in->b_unit_body)) {
            gyro_check(s, c, in);
        }
        restart_acc(s);
    }
    set_flag(s, TS_ROSAT_FDIR_GYRO_FAIL, s->gyro_failed_mask != 0u);
    out->flags = s->flags;
    out->gyro_failed_mask = s->gyro_failed_mask;
    return TS_OK;
}
