/* GGACS monitors: magnetometer filters (magnetic-mode detection), model pole angle, libration
 * lower bound and its sliding-window maximum. Pure functions of the inputs and of ts_ggacs_state_t.
 */
#include <math.h>
#include "ggacs_internal.h"
#include "topspin/math.h"

double ts_ggacs_pole_angle(const double b_model_eci_nT[3], const double r_eci_km[3], double sign)
{
    double h[3], nadir[3];
    ts_v3_scale(h, sign, b_model_eci_nT);
    ts_v3_scale(nadir, -1.0, r_eci_km);
    return ts_v3_angle(h, nadir);
}

/* With the boom axis z, nadir n and field b: angle(z, n) >= |angle(z, b) - angle(b, n)|
 * (triangle inequality on the unit sphere). angle(z, b) comes from the magnetometer in body
 * axes, angle(b, n) from the model in eci: no attitude is needed. As the field turns through
 * the orbit plane during a revolution, the maximum of the bound approaches the true amplitude. */
double ts_ggacs_lib_bound(const double b_body_nT[3], const double boom_axis_body[3],
                          const double b_model_eci_nT[3], const double r_eci_km[3])
{
    double a_zb = ts_v3_angle(boom_axis_body, b_body_nT);
    double a_bn = ts_ggacs_pole_angle(b_model_eci_nT, r_eci_km, 1.0);
    return fabs(a_zb - a_bn);
}

static bool v3_ok(const double v[3])
{
    return ts_v3_is_finite(v) && ts_v3_norm(v) > 1e-6;
}

bool ts_ggacs_mag_ok(const ts_ggacs_input_t *in)
{
    return in->mag_valid && v3_ok(in->b_body_nT);
}

bool ts_ggacs_model_ok(const ts_ggacs_input_t *in)
{
    return in->model_valid && v3_ok(in->b_model_eci_nT) && v3_ok(in->r_eci_km);
}

void ts_ggacs_filters_reset(ts_ggacs_state_t *s)
{
    s->mag_prev_valid = false;
    s->filt_init = false;
    s->rate_f_radps = 0.0;
    s->angle_f_rad = 0.0;
}

/* First-order low pass of the apparent rotation rate of b in body axes (= the body rate
 * relative to the field, across b) and of the angle between b and the spring axis. */
void ts_ggacs_filters_update(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                             const double b_body_nT[3])
{
    double u[3], axis[3];
    (void)ts_v3_unit(u, b_body_nT); /* finite and non-zero: checked by ts_ggacs_mag_ok */
    ts_v3_scale(axis, c->spring_sign, c->boom_axis_body);
    double angle = ts_v3_angle(u, axis);
    double dt_s = (double)(t_us - s->t_mag_prev_us) * 1e-6;
    if (s->mag_prev_valid && dt_s > c->mag_max_gap_s) {
        ts_ggacs_filters_reset(s);
    }
    if (s->mag_prev_valid && dt_s > 0.0) {
        double rate = ts_v3_angle(s->b_prev_unit, u) / dt_s;
        double k = dt_s / (c->mag_filter_tau_s + dt_s);
        if (!s->filt_init) {
            s->rate_f_radps = rate;
            s->angle_f_rad = angle;
            s->filt_init = true;
        } else {
            s->rate_f_radps += k * (rate - s->rate_f_radps);
            s->angle_f_rad += k * (angle - s->angle_f_rad);
        }
    }
    ts_v3_copy(s->b_prev_unit, u);
    s->t_mag_prev_us = t_us;
    s->mag_prev_valid = true;
}

void ts_ggacs_window_reset(ts_ggacs_state_t *s)
{
    for (int i = 0; i < TS_GGACS_WIN_BINS; i++) {
        s->win_max_rad[i] = -1.0;
    }
    s->win_bin = -1;
    s->win_filled = 0;
}

static int64_t bin_of(const ts_ggacs_config_t *c, ts_time_us_t t_us)
{
    double bin_us = c->gg_window_s * 1e6 / TS_GGACS_WIN_BINS;
    return (int64_t)floor((double)t_us / bin_us);
}

/* Add one sample of the bound at t_us to the sliding window of TS_GGACS_WIN_BINS bins. */
void ts_ggacs_window_add(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                         double v)
{
    int64_t b = bin_of(c, t_us);
    if (s->win_bin < 0 || b - s->win_bin >= TS_GGACS_WIN_BINS) {
        ts_ggacs_window_reset(s); /* first sample, or a gap longer than the window */
        s->win_bin = b;
        s->win_filled = 1;
    }
    while (s->win_bin < b) { /* open the bins passed since the last sample */
        s->win_bin++;
        s->win_max_rad[s->win_bin % TS_GGACS_WIN_BINS] = -1.0;
        if (s->win_filled < TS_GGACS_WIN_BINS) {
            s->win_filled++;
        }
    }
    double *m = &s->win_max_rad[b % TS_GGACS_WIN_BINS];
    if (v > *m) {
        *m = v;
    }
}

/* Maximum over the window; -1 when the window has not covered its full length yet. */
double ts_ggacs_window_max(const ts_ggacs_state_t *s)
{
    if (s->win_filled < TS_GGACS_WIN_BINS) {
        return -1.0;
    }
    double m = -1.0;
    for (int i = 0; i < TS_GGACS_WIN_BINS; i++) {
        if (s->win_max_rad[i] > m) {
            m = s->win_max_rad[i];
        }
    }
    return m;
}
