/* "Magnetometer gyro" (Lopes et al., PROBLEM 8): spin rate from the sign changes of the two
 * spin-plane magnetometer axes, each crossing time interpolated linearly between the two
 * consecutive samples of opposite sign. Only rising crossings are used, one per apparent
 * revolution and axis, so that an axis bias (which makes the two half periods unequal) does not
 * bias the rate.
 *
 * Sampling at period dt folds the spin rate w into the apparent rate seen by the crossings,
 * w_app = |wrap_pi(w dt)| / dt in [0, pi/dt]. Near w dt = 0 (mod 2 pi) the crossings become
 * indeterminate (SCD1: 120 rpm at 2 Hz, PROBLEM 9) and near pi (mod 2 pi) the sense of the
 * apparent rotation is lost, so the gyro refuses to report within alias_margin of either. */
#include <math.h>
#include <string.h>
#include "topspin/math.h"
#include "topspin/spinrate.h"

bool sc_alias_risk(double rate_radps, ts_time_us_t sample_us, double margin_rad)
{
    double per_sample = fabs(rate_radps) * (double)sample_us * 1e-6;
    if (per_sample < TS_PI - margin_rad)
        return false; /* below the Nyquist band: the apparent rate is the rate */
    double phase = fabs(ts_wrap_pi(per_sample)); /* [0, pi] */
    return phase < margin_rad || phase > TS_PI - margin_rad;
}

double sc_unfold_rate(double apparent_radps, double ref_radps, ts_time_us_t sample_us)
{
    double ws = TS_TWO_PI / ((double)sample_us * 1e-6);
    double n = floor(ref_radps / ws + 0.5);
    double best = apparent_radps, best_err = INFINITY;
    for (int k = -1; k <= 1; k++) {
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            double cand = (n + k) * ws + sgn * apparent_radps;
            double err = fabs(cand - ref_radps);
            if (cand >= 0.0 && err < best_err) {
                best_err = err;
                best = cand;
            }
        }
    }
    return best;
}

static bool config_ok(const sc_maggyro_config_t *c)
{
    return c && c->sample_us > 0 && c->max_gap_us > 0 && c->b_min_nT >= 0.0 &&
           c->alias_margin_rad > 0.0 && c->alias_margin_rad < TS_PI / 2 && c->ref_tol > 0.0 &&
           c->axis_x <= 2 && c->axis_y <= 2 && c->axis_x != c->axis_y;
}

void sc_maggyro_reset(sc_maggyro_state_t *s)
{
    memset(s, 0, sizeof *s);
}

ts_status_t sc_maggyro_init(sc_maggyro_state_t *s, const sc_maggyro_config_t *c)
{
    if (!s || !config_ok(c))
        return TS_ERR_ARG;
    sc_maggyro_reset(s);
    ts_status_t st = sc_pulse_init(&s->px, &c->pulse);
    return st == TS_OK ? sc_pulse_init(&s->py, &c->pulse) : st;
}

/* Fraction in (0, 1] of the sample interval at which the in-plane field angle passes target,
 * when the angle moves by dphi (|dphi| < pi) from phi0: exact for a uniformly rotating field,
 * where the linear interpolation of one axis errs by up to a few percent of the interval at
 * large phase steps. Returns a negative value when target is not passed. */
static double angle_fraction(double phi0, double dphi, double target)
{
    if (fabs(dphi) < 1e-9)
        return -1.0;
    double frac = ts_wrap_pi(target - phi0) / dphi;
    return (frac > 0.0 && frac <= 1.0) ? frac : -1.0;
}

/* Rising zero crossing of one axis between (t0, b0) and (t1, b1). The time is interpolated on
 * the in-plane field angle when both samples resolve it (dphi below pi - margin), else linearly
 * on the axis itself (Lopes PROBLEM 8). */
static sc_pulse_input_t rising(ts_time_us_t t0, double b0, ts_time_us_t t1, double b1,
                               double frac_angle)
{
    sc_pulse_input_t ev = {false, t1};
    if (b0 < 0.0 && b1 >= 0.0) {
        double frac = frac_angle > 0.0 ? frac_angle : -b0 / (b1 - b0); /* in (0, 1] */
        ev.event = true;
        ev.t_event_us = t0 + (ts_time_us_t)llround(frac * (double)(t1 - t0));
        if (ev.t_event_us <= t0)
            ev.t_event_us = t0 + 1;
    }
    return ev;
}

/* With a reference rate, narrow the fixed gates to +/- 20 % of the apparent interval it
 * predicts: after a gap (field too small in the spin plane) or a re-initialisation the window
 * refills with intervals that the adaptive gate could not yet check (a missed crossing would
 * otherwise enter as a double interval). */
static void ref_gate(const sc_maggyro_config_t *c, const sc_maggyro_input_t *in,
                     sc_pulse_config_t *pc)
{
    if (!in->ref_valid || !isfinite(in->ref_rate_radps) || !(in->ref_rate_radps > 0.0))
        return;
    double dt = (double)c->sample_us * 1e-6;
    double w_app = fabs(ts_wrap_pi(in->ref_rate_radps * dt)) / dt;
    if (!(w_app > 0.0))
        return;
    double period_us = TS_TWO_PI / w_app * 1e6;
    ts_time_us_t lo = (ts_time_us_t)(0.8 * period_us), hi = (ts_time_us_t)(1.2 * period_us);
    if (lo > pc->dt_min_us && lo < pc->dt_max_us)
        pc->dt_min_us = lo;
    if (hi < pc->dt_max_us && hi > pc->dt_min_us)
        pc->dt_max_us = hi;
}

/* Feed the crossings of the interval (prev, now) to both axis estimators. */
static void feed(sc_maggyro_state_t *s, const sc_maggyro_config_t *c, ts_time_us_t t_us,
                 const sc_maggyro_input_t *in, sc_pulse_output_t *ox, sc_pulse_output_t *oy)
{
    sc_pulse_input_t ex = {false, t_us}, ey = {false, t_us};
    const double *b0 = s->prev_b_nT, *b1 = in->b_body_nT;
    double amp0 = hypot(b0[c->axis_x], b0[c->axis_y]);
    double amp1 = hypot(b1[c->axis_x], b1[c->axis_y]);
    bool usable = s->have_prev && in->t_us - s->prev_us <= c->max_gap_us && amp0 >= c->b_min_nT &&
                  amp1 >= c->b_min_nT;
    if (usable) {
        double x0 = b0[c->axis_x], y0 = b0[c->axis_y], x1 = b1[c->axis_x], y1 = b1[c->axis_y];
        double phi0 = atan2(y0, x0), dphi = ts_wrap_pi(atan2(y1, x1) - phi0);
        double fx = -1.0, fy = -1.0;
        if (fabs(dphi) < TS_PI - c->alias_margin_rad) {
            /* x = 0 at angle +/- pi/2, y = 0 at 0 or pi: the one passed in this interval */
            fx =
                fmax(angle_fraction(phi0, dphi, TS_PI / 2), angle_fraction(phi0, dphi, -TS_PI / 2));
            fy = fmax(angle_fraction(phi0, dphi, 0.0), angle_fraction(phi0, dphi, TS_PI));
        }
        ex = rising(s->prev_us, x0, in->t_us, x1, fx);
        ey = rising(s->prev_us, y0, in->t_us, y1, fy);
    }
    sc_pulse_config_t pc = c->pulse;
    ref_gate(c, in, &pc);
    (void)sc_pulse_step(&s->px, &pc, t_us, &ex, ox);
    (void)sc_pulse_step(&s->py, &pc, t_us, &ey, oy);
}

/* Combine the two axes: mean of the valid ones. */
static bool apparent(const sc_pulse_output_t *ox, const sc_pulse_output_t *oy, double *w)
{
    if (ox->valid && oy->valid)
        *w = 0.5 * (ox->rate_radps + oy->rate_radps);
    else if (ox->valid)
        *w = ox->rate_radps;
    else if (oy->valid)
        *w = oy->rate_radps;
    else
        return false;
    return true;
}

static void unfold(const sc_maggyro_config_t *c, const sc_maggyro_input_t *in,
                   sc_maggyro_output_t *out)
{
    double w_app = out->apparent_radps;
    double nyquist = TS_PI / ((double)c->sample_us * 1e-6);
    bool have_ref = in->ref_valid && isfinite(in->ref_rate_radps) && in->ref_rate_radps > 0.0;
    if (have_ref) {
        out->aliasing = sc_alias_risk(in->ref_rate_radps, c->sample_us, c->alias_margin_rad);
        double w = sc_unfold_rate(w_app, in->ref_rate_radps, c->sample_us);
        bool agrees = fabs(w - in->ref_rate_radps) <= c->ref_tol * in->ref_rate_radps;
        out->valid = !out->aliasing && agrees;
        if (out->valid)
            out->rate_radps = w;
        return;
    }
    /* no reference: the apparent rate itself tells how close the fold is */
    out->aliasing = sc_alias_risk(w_app, c->sample_us, c->alias_margin_rad);
    out->valid = !c->require_ref && !out->aliasing && w_app < nyquist;
    if (out->valid)
        out->rate_radps = w_app;
}

ts_status_t sc_maggyro_step(sc_maggyro_state_t *s, const sc_maggyro_config_t *c, ts_time_us_t t_us,
                            const sc_maggyro_input_t *in, sc_maggyro_output_t *out)
{
    if (!s || !config_ok(c) || !in || !out)
        return TS_ERR_ARG;
    ts_status_t st = TS_OK;
    sc_pulse_output_t ox, oy;
    bool good =
        in->valid && ts_v3_is_finite(in->b_body_nT) && (!s->have_prev || in->t_us > s->prev_us);
    if (good) {
        feed(s, c, t_us, in, &ox, &oy);
        memcpy(s->prev_b_nT, in->b_body_nT, sizeof s->prev_b_nT);
        s->prev_us = in->t_us;
        s->have_prev = true;
    } else {
        if (in->valid)
            st = TS_ERR_INVALID_INPUT;
        sc_pulse_input_t none = {false, t_us};
        (void)sc_pulse_step(&s->px, &c->pulse, t_us, &none, &ox);
        (void)sc_pulse_step(&s->py, &c->pulse, t_us, &none, &oy);
    }
    out->valid = false;
    out->aliasing = false;
    out->apparent_radps = 0.0;
    out->rate_radps = s->rate_radps;
    out->apparent_valid = apparent(&ox, &oy, &out->apparent_radps);
    if (out->apparent_valid)
        unfold(c, in, out);
    else if (in->ref_valid && isfinite(in->ref_rate_radps))
        out->aliasing = sc_alias_risk(in->ref_rate_radps, c->sample_us, c->alias_margin_rad);
    if (out->valid)
        s->rate_radps = out->rate_radps;
    out->status = st;
    return st;
}
