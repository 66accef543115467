/* "Magnetometer gyro" (Lopes et al., PROBLEM 8): spin rate from the sign changes of the two
 * spin-plane magnetometer axes, both signs, each crossing time interpolated on the in-plane field
 * angle between the two consecutive samples. An axis bias makes the two half periods of an axis
 * unequal: the window fit gives each of the four quarter angles its own phase offset, so it does
 * not bias the rate. Checks against a wrong (sub-harmonic) rate: include/topspin/spincoil.h and
 * docs/spincoil.md s2 (issue 19).
 *
 * Sampling at period dt folds the spin rate w into the apparent rate seen by the crossings,
 * w_app = |wrap_pi(w dt)| / dt in [0, pi/dt]. Near w dt = 0 (mod 2 pi) the crossings become
 * indeterminate (SCD1: 120 rpm at 2 Hz, PROBLEM 9) and near pi (mod 2 pi) the sense of the
 * apparent rotation is lost, so the gyro refuses to report within alias_margin of either. */
#include <math.h>
#include <string.h>
#include "topspin/math.h"
#include "topspin/spincoil.h"

bool ts_spincoil_alias_risk(double rate_radps, ts_time_us_t sample_us, double margin_rad)
{
    double per_sample = fabs(rate_radps) * (double)sample_us * 1e-6;
    if (per_sample < TS_PI - margin_rad) {
        return false; /* below the Nyquist band: the apparent rate is the rate */
    }
    double phase = fabs(ts_wrap_pi(per_sample)); /* [0, pi] */
    return phase < margin_rad || phase > TS_PI - margin_rad;
}

double ts_spincoil_unfold_rate(double apparent_radps, double ref_radps, ts_time_us_t sample_us)
{
    double ws = TS_TWO_PI / ((double)sample_us * 1e-6);
    double n = floor(ref_radps / ws + 0.5);
    double best = apparent_radps, best_err = INFINITY;
    for (int k = -1; k <= 1; k++) {
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            double cand = (n + (double)k) * ws + ((double)sgn * apparent_radps);
            double err = fabs(cand - ref_radps);
            if (cand >= 0.0 && err < best_err) {
                best_err = err;
                best = cand;
            }
        }
    }
    return best;
}

static bool config_ok(const ts_spincoil_maggyro_config_t *c)
{
    return c && c->sample_us > 0 && c->max_gap_us > 0 && c->b_min_nT >= 0.0 &&
           c->min_perp_ratio >= 0.0 && c->min_perp_ratio < 1.0 && c->alias_margin_rad > 0.0 &&
           c->alias_margin_rad < TS_PI / 2 && c->ref_tol > 0.0 && c->axis_x <= 2u &&
           c->axis_y <= 2u && c->axis_x != c->axis_y && c->window >= 8u &&
           c->window <= TS_SPINCOIL_MAGGYRO_MAX_CROSS && c->slot_tol > 0.0 && c->slot_tol < 0.5 &&
           c->resid_tol > 0.0 && c->resid_tol < 0.5 && c->axis_rate_tol > 0.0 &&
           c->axis_phase_tol_rad > 0.0 && c->axis_phase_tol_rad < TS_PI / 4 &&
           c->max_accel_radps2 >= 0.0 && c->step_margin_radps > 0.0;
}

void ts_spincoil_maggyro_reset(ts_spincoil_maggyro_state_t *s)
{
    (void)memset(s, 0, sizeof *s);
    s->reason = TS_SPINCOIL_MAG_NO_DATA;
}

ts_status_t ts_spincoil_maggyro_init(ts_spincoil_maggyro_state_t *s,
                                     const ts_spincoil_maggyro_config_t *c)
{
    if (!s || !config_ok(c)) {
        return TS_ERR_ARG;
    }
    ts_spincoil_maggyro_reset(s);
    return TS_OK;
}

/* Fraction in (0, 1] of the sample interval at which the in-plane field angle passes target,
 * when the angle moves by dphi (|dphi| < pi) from phi0: exact for a uniformly rotating field.
 * Returns a negative value when target is not passed. */
static double angle_fraction(double phi0, double dphi, double target)
{
    if (fabs(dphi) < 1e-12) {
        return -1.0;
    }
    double frac = ts_wrap_pi(target - phi0) / dphi;
    return (frac > 0.0 && frac <= 1.0) ? frac : -1.0;
}

/* ---- crossing window ---- */
static uint8_t idx(const ts_spincoil_maggyro_state_t *s, uint8_t i) /* i-th oldest crossing */
{
    return (uint8_t)((s->head + TS_SPINCOIL_MAGGYRO_MAX_CROSS - s->n + i) %
                     TS_SPINCOIL_MAGGYRO_MAX_CROSS);
}

static void window_break(ts_spincoil_maggyro_state_t *s, uint8_t reason)
{
    if (s->n > 0u || s->window_ok) {
        s->breaks++;
    }
    s->n = 0;
    s->head = 0;
    s->dir = 0;
    s->window_ok = false;
    s->reason = reason;
}

static void push_crossing(ts_spincoil_maggyro_state_t *s, const ts_spincoil_maggyro_config_t *c,
                          ts_time_us_t t, uint8_t quarter)
{
    if (s->n == c->window) {
        s->n--; /* the oldest leaves */
    }
    s->t_us[s->head] = t;
    s->quarter[s->head] = quarter;
    s->head = (uint8_t)((s->head + 1u) % TS_SPINCOIL_MAGGYRO_MAX_CROSS);
    s->n++;
}

/* P0: median interval between crossings of the same quarter angle (s). */
static double base_period_s(const ts_spincoil_maggyro_state_t *s)
{
    double d[TS_SPINCOIL_MAGGYRO_MAX_CROSS];
    uint8_t m = 0;
    for (uint8_t i = 1; i < s->n; i++) {
        uint8_t a = idx(s, i);
        for (uint8_t jj = i; jj > 0u; jj--) { /* j = i-1 down to 0 */
            const uint8_t j = (uint8_t)(jj - 1u);
            uint8_t b = idx(s, j);
            if (s->quarter[b] == s->quarter[a]) {
                double v = (double)(s->t_us[a] - s->t_us[b]) * 1e-6;
                uint8_t k = m++;
                while (k > 0u && d[k - 1u] > v) { /* insertion sort */
                    d[k] = d[k - 1u];
                    k--;
                }
                d[k] = v;
                break;
            }
        }
    }
    return m > 0u ? d[m / 2u] : 0.0;
}

/* Does "period = p0 / k" explain every crossing as the next quarter turn? */
static bool hypothesis_explains(const ts_spincoil_maggyro_state_t *s,
                                const ts_spincoil_maggyro_config_t *c, double period_s)
{
    for (uint8_t i = 1; i < s->n; i++) {
        uint8_t a = idx(s, i), b = idx(s, (uint8_t)(i - 1u));
        double x = 4.0 * (double)(s->t_us[a] - s->t_us[b]) * 1e-6 / period_s;
        const uint32_t r_q = (s->quarter[a] + 4u - s->quarter[b]) % 4u;
        double r = (double)r_q;
        double adv = r + 4.0 * floor((x - r) / 4.0 + 0.5); /* nearest advance of that residue */
        if (fabs(x - adv) > c->slot_tol || adv != 1.0) {
            return false; /* an unexplained crossing or an unexplained gap */
        }
    }
    return true;
}

/* Uniform-rotation fit of quarter index against time with one phase offset per quarter angle:
 * slope in quarter turns per second over the quarters in mask, largest residual, offsets. */
typedef struct {
    double slope, resid_max, offset[4];
    bool ok;
} fit_t;

static fit_t fit_quarters(const ts_spincoil_maggyro_state_t *s, unsigned mask)
{
    fit_t f = {0.0, 0.0, {0, 0, 0, 0}, false};
    double mt[4] = {0}, mn[4] = {0}, cnt[4] = {0};
    const ts_time_us_t t0 = s->t_us[idx(s, 0)];
    for (uint8_t i = 0; i < s->n; i++) {
        uint8_t a = idx(s, i), q = s->quarter[a];
        if (!(mask & (1u << q))) {
            continue;
        }
        mt[q] += (double)(s->t_us[a] - t0) * 1e-6;
        mn[q] += (double)i;
        cnt[q] += 1.0;
    }
    for (unsigned q = 0; q < 4u; q++) {
        if ((mask & (1u << q)) && cnt[q] < 2.0) {
            return f;
        }
        if (cnt[q] > 0.0) {
            mt[q] /= cnt[q];
            mn[q] /= cnt[q];
        }
    }
    double sxy = 0.0, sxx = 0.0;
    for (uint8_t i = 0; i < s->n; i++) {
        uint8_t a = idx(s, i), q = s->quarter[a];
        if (!(mask & (1u << q))) {
            continue;
        }
        double dt = (double)(s->t_us[a] - t0) * 1e-6 - mt[q];
        sxy += dt * ((double)i - mn[q]);
        sxx += dt * dt;
    }
    if (!(sxx > 0.0) || !(sxy > 0.0)) {
        return f;
    }
    f.slope = sxy / sxx;
    for (unsigned q = 0; q < 4u; q++) {
        f.offset[q] = mn[q] - f.slope * mt[q]; /* quarter index at t0 */
    }
    for (uint8_t i = 0; i < s->n; i++) {
        uint8_t a = idx(s, i), q = s->quarter[a];
        if (!(mask & (1u << q))) {
            continue;
        }
        double e = (double)i - f.offset[q] - f.slope * (double)(s->t_us[a] - t0) * 1e-6;
        f.resid_max = fmax(f.resid_max, fabs(e));
    }
    f.ok = true;
    return f;
}

/* Sub-harmonic hypotheses, uniform rotation, two-axis agreement: the apparent rate (rad/s) of a
 * full window, or the reason it has none. */
static uint8_t window_apparent(ts_spincoil_maggyro_state_t *s,
                               const ts_spincoil_maggyro_config_t *c, double *w_app)
{
    double p0 = base_period_s(s);
    if (!(p0 > 0.0)) {
        return TS_SPINCOIL_MAG_AMBIGUOUS;
    }
    s->hypotheses = 0;
    for (int k = 1; k <= 3; k++) {
        s->hypotheses =
            (uint8_t)(s->hypotheses + (hypothesis_explains(s, c, p0 / (double)k) ? 1u : 0u));
    }
    if (s->hypotheses != 1u) {
        return TS_SPINCOIL_MAG_AMBIGUOUS;
    }
    fit_t all = fit_quarters(s, 0xFu);
    if (!all.ok || all.resid_max > c->resid_tol) {
        return TS_SPINCOIL_MAG_NONUNIFORM;
    }
    /* x = 0 at quarters 1, 3; y = 0 at 0, 2 (apparent-rotation quarters: the same split) */
    fit_t fx = fit_quarters(s, 0xAu), fy = fit_quarters(s, 0x5u);
    if (!fx.ok || !fy.ok || fabs(fx.slope - fy.slope) > c->axis_rate_tol * all.slope) {
        return TS_SPINCOIL_MAG_AXES;
    }
    double phase_x = 0.5 * (all.offset[1] + all.offset[3]);
    double phase_y = 0.5 * (all.offset[0] + all.offset[2]);
    if (fabs(phase_x - phase_y) * (TS_PI / 2) > c->axis_phase_tol_rad) {
        return TS_SPINCOIL_MAG_AXES;
    }
    *w_app = all.slope * (TS_PI / 2);
    s->overdue_us = s->t_us[idx(s, (uint8_t)(s->n - 1u))] + (ts_time_us_t)(3.0e6 / all.slope);
    return TS_SPINCOIL_MAG_OK;
}

static bool ref_ok(bool valid, double w)
{
    return valid && isfinite(w) && w > 0.0;
}

/* Unfold, aliasing, reference and physics bounds: the rate of a fitted window, or why not. */
static uint8_t window_rate(ts_spincoil_maggyro_state_t *s, const ts_spincoil_maggyro_config_t *c,
                           ts_time_us_t t_us, const ts_spincoil_maggyro_cross_input_t *in,
                           double w_app, double *w)
{
    const double nyquist = TS_PI / ((double)c->sample_us * 1e-6);
    if (ref_ok(in->ref_valid, in->ref_rate_radps)) {
        if (ts_spincoil_alias_risk(in->ref_rate_radps, c->sample_us, c->alias_margin_rad)) {
            return TS_SPINCOIL_MAG_ALIASING;
        }
        *w = ts_spincoil_unfold_rate(w_app, in->ref_rate_radps, c->sample_us);
        if (fabs(*w - in->ref_rate_radps) > c->ref_tol * in->ref_rate_radps) {
            return TS_SPINCOIL_MAG_REF_MISMATCH;
        }
    } else {
        if (c->require_ref) {
            return TS_SPINCOIL_MAG_NO_REF;
        }
        if (ts_spincoil_alias_risk(w_app, c->sample_us, c->alias_margin_rad) ||
            !(w_app < nyquist)) {
            return TS_SPINCOIL_MAG_ALIASING;
        }
        *w = w_app;
    }
    if (!ref_ok(in->ref_valid, in->ref_rate_radps) && s->have_held_ref) {
        /* eclipse: the last reference rate, held, bounds the rate */
        double age_s = (double)(t_us - s->held_ref_us) * 1e-6;
        if (fabs(*w - s->held_ref_radps) > c->max_accel_radps2 * age_s + c->step_margin_radps) {
            return TS_SPINCOIL_MAG_REF_BOUND;
        }
    }
    if (s->have_last) {
        double age_s = (double)(t_us - s->last_us) * 1e-6;
        if (fabs(*w - s->last_radps) > c->max_accel_radps2 * age_s + c->step_margin_radps) {
            return TS_SPINCOIL_MAG_RATE_STEP;
        }
    }
    return TS_SPINCOIL_MAG_OK;
}

static void evaluate(ts_spincoil_maggyro_state_t *s, const ts_spincoil_maggyro_config_t *c,
                     ts_time_us_t t_us, const ts_spincoil_maggyro_cross_input_t *in)
{
    s->window_ok = false;
    s->apparent_radps = 0.0;
    if (s->n < c->window) {
        s->reason = TS_SPINCOIL_MAG_FILLING;
        return;
    }
    double w_app = 0.0, w = 0.0;
    uint8_t r = window_apparent(s, c, &w_app);
    if (r == TS_SPINCOIL_MAG_OK) {
        s->apparent_radps = w_app;
        r = window_rate(s, c, t_us, in, w_app, &w);
    }
    s->reason = r;
    if (r != TS_SPINCOIL_MAG_OK) {
        s->refused[r]++;
        return;
    }
    s->window_ok = true;
    s->window_radps = w;
    s->have_last = true;
    s->last_radps = w;
    s->last_us = t_us;
}

ts_status_t ts_spincoil_maggyro_cross_step(ts_spincoil_maggyro_state_t *s,
                                           const ts_spincoil_maggyro_config_t *c, ts_time_us_t t_us,
                                           const ts_spincoil_maggyro_cross_input_t *in,
                                           ts_spincoil_maggyro_output_t *out)
{
    if (!s || !config_ok(c) || !in || !out) {
        return TS_ERR_ARG;
    }
    ts_status_t st = TS_OK;
    if (ref_ok(in->ref_valid, in->ref_rate_radps)) {
        s->have_held_ref = true;
        s->held_ref_radps = in->ref_rate_radps;
        s->held_ref_us = t_us;
    }
    bool bad = in->n > 2u || (in->dir != 1 && in->dir != -1 && in->n > 0u);
    for (uint8_t i = 0; !bad && i < in->n; i++) {
        ts_time_us_t prev = s->n > 0u ? s->t_us[idx(s, (uint8_t)(s->n - 1u))] : INT64_MIN;
        bad = in->angle_quarter[i] > 3u || (i > 0u && in->t_cross_us[i] <= in->t_cross_us[0]) ||
              in->t_cross_us[i] <= prev;
    }
    if (bad) {
        st = TS_ERR_INVALID_INPUT;
        window_break(s, TS_SPINCOIL_MAG_NO_DATA);
    } else if (!in->field_ok) {
        window_break(s, in->reason != TS_SPINCOIL_MAG_OK ? in->reason : TS_SPINCOIL_MAG_LOW_FIELD);
    } else {
        if (in->n > 0u && s->n > 0u && in->dir != s->dir) {
            window_break(s, TS_SPINCOIL_MAG_FILLING); /* the apparent rotation reversed */
        }
        if (s->n > 0u && s->n >= c->window && s->window_ok && in->n == 0u && t_us > s->overdue_us) {
            window_break(s,
                         TS_SPINCOIL_MAG_FILLING); /* a crossing is overdue: an unexplained gap */
        }
        for (uint8_t i = 0; i < in->n; i++) {
            s->dir = in->dir;
            uint8_t q =
                in->dir > 0 ? in->angle_quarter[i] : (uint8_t)((4u - in->angle_quarter[i]) % 4u);
            push_crossing(s, c, in->t_cross_us[i], q);
            evaluate(s, c, in->t_cross_us[i], in);
        }
        if (in->n == 0u && s->n < c->window) {
            s->reason = TS_SPINCOIL_MAG_FILLING;
        }
    }
    (void)memset(out, 0, sizeof *out);
    out->valid = s->window_ok;
    out->reason = s->window_ok ? (uint8_t)TS_SPINCOIL_MAG_OK : s->reason;
    out->aliasing = out->reason == TS_SPINCOIL_MAG_ALIASING;
    if (!s->window_ok && ref_ok(in->ref_valid, in->ref_rate_radps)) {
        out->aliasing =
            ts_spincoil_alias_risk(in->ref_rate_radps, c->sample_us, c->alias_margin_rad);
    }
    out->apparent_valid = s->apparent_radps > 0.0 && s->n >= c->window;
    out->apparent_radps = out->apparent_valid ? s->apparent_radps : 0.0;
    out->rate_radps = s->window_ok ? s->window_radps : 0.0;
    out->hypotheses = s->hypotheses;
    out->n_cross = s->n;
    out->status = st;
    return st;
}

/* Crossings of the quarter angles between the previous sample and this one. */
static void detect(const ts_spincoil_maggyro_state_t *s, const ts_spincoil_maggyro_config_t *c,
                   const ts_spincoil_maggyro_input_t *in, ts_spincoil_maggyro_cross_input_t *ci)
{
    const double *b0 = s->prev_b_nT, *b1 = in->b_body_nT;
    double x0 = b0[c->axis_x], y0 = b0[c->axis_y], x1 = b1[c->axis_x], y1 = b1[c->axis_y];
    ci->field_ok = false;
    if (!s->have_prev || in->t_us - s->prev_us > c->max_gap_us) {
        ci->reason = TS_SPINCOIL_MAG_NO_DATA;
        return;
    }
    double lim0 = fmax(c->b_min_nT, c->min_perp_ratio * ts_v3_norm(b0));
    double lim1 = fmax(c->b_min_nT, c->min_perp_ratio * ts_v3_norm(b1));
    if (hypot(x0, y0) < lim0 || hypot(x1, y1) < lim1) {
        ci->reason = TS_SPINCOIL_MAG_LOW_FIELD;
        return;
    }
    double phi0 = atan2(y0, x0), dphi = ts_wrap_pi(atan2(y1, x1) - phi0);
    int8_t dir = dphi >= 0.0 ? 1 : -1;
    if (fabs(dphi) >= TS_PI - c->alias_margin_rad && dir != s->dir) {
        /* near pi per sample the sense of the step is lost: only a step in the sense of the
         * window is taken (the window's fit checks it) */
        ci->reason = TS_SPINCOIL_MAG_ALIASING;
        return;
    }
    ci->field_ok = true;
    ci->dir = dir;
    double frac[2] = {0, 0};
    for (uint8_t q = 0; q < 4u; q++) {
        double f = angle_fraction(phi0, dphi, (double)q * (TS_PI / 2));
        if (f > 0.0 && ci->n < 2u) {
            uint8_t k = ci->n++;
            if (k == 1u && f < frac[0]) { /* time order */
                frac[1] = frac[0];
                ci->angle_quarter[1] = ci->angle_quarter[0];
                k = 0;
            }
            frac[k] = f;
            ci->angle_quarter[k] = q;
        }
    }
    for (uint8_t i = 0; i < ci->n; i++) {
        ts_time_us_t t =
            s->prev_us + (ts_time_us_t)llround(frac[i] * (double)(in->t_us - s->prev_us));
        ci->t_cross_us[i] = t > s->prev_us ? t : s->prev_us + 1;
    }
    if (ci->n == 2u && ci->t_cross_us[1] <= ci->t_cross_us[0]) {
        ci->t_cross_us[1] = ci->t_cross_us[0] + 1;
    }
}

ts_status_t ts_spincoil_maggyro_step(ts_spincoil_maggyro_state_t *s,
                                     const ts_spincoil_maggyro_config_t *c, ts_time_us_t t_us,
                                     const ts_spincoil_maggyro_input_t *in,
                                     ts_spincoil_maggyro_output_t *out)
{
    if (!s || !config_ok(c) || !in || !out) {
        return TS_ERR_ARG;
    }
    ts_spincoil_maggyro_cross_input_t ci;
    (void)memset(&ci, 0, sizeof ci);
    ci.ref_valid = in->ref_valid;
    ci.ref_rate_radps = in->ref_rate_radps;
    bool good =
        in->valid && ts_v3_is_finite(in->b_body_nT) && (!s->have_prev || in->t_us > s->prev_us);
    if (good) {
        detect(s, c, in, &ci);
        (void)memcpy(s->prev_b_nT, in->b_body_nT, sizeof s->prev_b_nT);
        s->prev_us = in->t_us;
        s->have_prev = true;
    } else {
        ci.reason = TS_SPINCOIL_MAG_NO_DATA;
    }
    ts_status_t st = ts_spincoil_maggyro_cross_step(s, c, t_us, &ci, out);
    if (!good && in->valid) {
        st = TS_ERR_INVALID_INPUT;
        out->status = st;
    }
    return st;
}
