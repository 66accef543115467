/* INTERBALL TS estimator: module contract (config, init, reset, step), algorithm selection by the
 * altitude gates (paper: Algorithm I where the field model holds, L0 = M^T L_m above 7,000 km,
 * omega1 search above 20,000 km), shadow extrapolation, the lock gate and the pulse output. */
#include <math.h>
#include <string.h>
#include "tos_int.h"

void ts_tos_config_default(ts_tos_config_t *c)
{
    (void)memset(c, 0, sizeof *c);
    c->sample_step_s = 1.0;
    c->window_s = 600.0;
    c->extrap_s = 600.0;
    c->shadow_extrap_s = 3600.0;
    c->eps_rad = 0.0;
    c->omega_min_radps = TS_TWO_PI / 250.0; /* periods 30..200 s with margin */
    c->omega_max_radps = TS_TWO_PI / 25.0;
    c->lock_rate_tol = 0.02;
    c->c_ratio = 0.2;
    c->harmonics = 0u; /* measured: harmonics do not pay on the simulated Auroral run (docs) */
    c->min_sin_sv = sin(10.0 * TS_DEG2RAD);
    c->min_mean_weight = 0.1;
    c->min_samples = 20;
    c->max_resid_rad = 2.0 * TS_DEG2RAD;
    c->cond_limit = 1e8;
    c->outlier_rad = 10.0 * TS_DEG2RAD;
    c->reacq_outliers = 5;
    c->alg1_alt_max_km = 25000.0;
    c->l0_alt_min_km = 7000.0;
    c->search_alt_min_km = 20000.0;
    c->alg2_step_s = 5.0;
    c->alg2_trial_rel = 0.1;
    c->pulse_jump_rad = 5.0 * TS_DEG2RAD;
    c->max_phase_unc_rad = 0.25 * TS_DEG2RAD;
    c->gg_ratio = -1.0;    /* from c_ratio */
    c->min_span_s = 240.0; /* two spins at the slowest nominal rate; issue 21: 76 s failed */
    c->phase_floor_rad = 0.02 * TS_DEG2RAD;
    c->reject_sigma = 4.0;
    c->window_offset_s = 0.0;
    c->nut_bound_rad = 1.5 * TS_DEG2RAD;
    c->field_err_rad = 0.3 * TS_DEG2RAD;
    c->field_err_pow = 8.0;
}

static bool in_range(double v, double lo, double hi)
{
    return isfinite(v) && v >= lo && v <= hi;
}

ts_status_t ts_tos_config_check(const ts_tos_config_t *c)
{
    if (!c) {
        return TS_ERR_ARG;
    }
    bool ok =
        in_range(c->sample_step_s, 0.2, 60.0) && in_range(c->window_s, 60.0, 1200.0) &&
        in_range(c->extrap_s, 0.0, 7200.0) && in_range(c->shadow_extrap_s, 0.0, 7200.0) &&
        in_range(c->eps_rad, 0.0, TS_TWO_PI) && in_range(c->omega_min_radps, 1e-3, 10.0) &&
        in_range(c->omega_max_radps, c->omega_min_radps, 10.0) &&
        in_range(c->lock_rate_tol, 1e-6, 0.5) && in_range(c->c_ratio, 1e-6, 2.0) &&
        c->harmonics <= (TS_TOS_HARM_SPIN | TS_TOS_HARM_NUT) && in_range(c->min_sin_sv, 0.0, 1.0) &&
        in_range(c->min_mean_weight, 0.0, 1.0) && c->min_samples >= 10u &&
        in_range(c->max_resid_rad, 0.0, 1.0) && in_range(c->cond_limit, 1.0, 1e15) &&
        in_range(c->outlier_rad, 1e-4, TS_PI) && c->reacq_outliers >= 1u &&
        in_range(c->alg1_alt_max_km, 0.0, 1e7) && in_range(c->l0_alt_min_km, 0.0, 1e7) &&
        in_range(c->search_alt_min_km, 0.0, 1e7) && in_range(c->alg2_step_s, 0.2, 60.0) &&
        c->window_s / c->alg2_step_s < (double)(TS_TOS_ALG2_MAX_SAMPLES - 1) &&
        in_range(c->alg2_trial_rel, 1e-3, 1.0) && in_range(c->pulse_jump_rad, 0.0, TS_PI) &&
        in_range(c->max_phase_unc_rad, 1e-6, TS_PI) && in_range(c->gg_ratio, -1.0, 1.0) &&
        in_range(c->min_span_s, 0.0, c->window_s) && in_range(c->phase_floor_rad, 0.0, 0.1) &&
        in_range(c->reject_sigma, 1.0, 100.0) && in_range(c->window_offset_s, 0.0, c->window_s) &&
        in_range(c->nut_bound_rad, 0.0, 0.2) && in_range(c->field_err_rad, 0.0, 0.2) &&
        in_range(c->field_err_pow, 0.0, 20.0);
    return ok ? TS_OK : TS_ERR_RANGE;
}

void ts_tos_reset(ts_tos_state_t *s)
{
    uint8_t mode = s->mode;
    (void)memset(s, 0, sizeof *s);
    s->mode = mode;
}

ts_status_t ts_tos_init(ts_tos_state_t *s, const ts_tos_config_t *c)
{
    if (!s) {
        return TS_ERR_ARG;
    }
    ts_status_t st = ts_tos_config_check(c);
    if (st != TS_OK) {
        return st;
    }
    (void)memset(s, 0, sizeof *s);
    s->mode = TS_TOS_MODE_AUTO;
    s->omega_seed = 0.0;
    return TS_OK;
}

/* ---------------------------------------------------------------- algorithm selection ---- */
static unsigned select_alg(const ts_tos_state_t *s, const ts_tos_config_t *c,
                           const ts_tos_input_t *in)
{
    switch (s->mode) {
    case TS_TOS_MODE_ALG1:
        return ALG_1;
    case TS_TOS_MODE_ALG2:
        return ALG_2;
    case TS_TOS_MODE_SUN_L:
        return ALG_SUN_L;
    case TS_TOS_MODE_FIELD_L:
        return ALG_FLD_L;
    default:
        break;
    }
    if (in->ref_valid && in->field_ok && in->alt_km <= c->alg1_alt_max_km) {
        return ALG_1;
    }
    return s->l0_known ? ALG_2 : ALG_NONE;
}

/* ---------------------------------------------------------------- step ---- */
static bool input_finite(const ts_tos_input_t *in)
{
    return (!in->sun_valid || ts_v3_is_finite(in->s_body)) &&
           (!in->mag_valid || ts_v3_is_finite(in->b_body_nT)) &&
           (!in->ref_valid || (ts_v3_is_finite(in->s_ref) && ts_v3_is_finite(in->b_ref_nT) &&
                               ts_v3_is_finite(in->n_ref) && isfinite(in->alt_km)));
}

static void run_estimation(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                           const ts_tos_input_t *in)
{
    unsigned alg = select_alg(s, c, in);
    if (alg != s->active_alg || !s->acc.open) {
        ts_tos_close_windows(s, c, t_us, in);
        s->active_alg = (uint8_t)alg;
        ts_tos_open_windows(s, c, t_us);
    } else if (t_us >= s->t_win_end_us) {
        ts_tos_close_windows(s, c, t_us, in);
        ts_tos_open_windows(s, c, t_us);
    } else {
        /* no other case: nothing to do */
    }
    if (alg == ALG_NONE) {
        return;
    }
    if (alg != ALG_2) {
        ts_tos_gamma_sample(s, c, t_us, in, alg);
    }
    bool want_sun = (alg == ALG_2) || (alg == ALG_1 && in->alt_km >= c->l0_alt_min_km);
    if (want_sun) {
        ts_tos_sun_sample(s, c, t_us, in);
    }
}

static void fill_output(const ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                        bool usable, ts_tos_output_t *out)
{
    (void)memset(out, 0, sizeof *out);
    out->flags = s->flags;
    if (usable) {
        out->flags |= TS_TOS_F_LOCKED;
    }
    bool extrap = s->sol.valid && (double)(t_us - s->sol.t_end_us) > c->extrap_s * 1e6;
    if (extrap) {
        out->flags |= TS_TOS_F_EXTRAP;
    }
    if (s->sol.from_alg2) {
        out->flags |= TS_TOS_F_ALG2;
    }
    if (s->l0_known) {
        out->flags |= TS_TOS_F_L_KNOWN;
    }
    out->pulse_armed = s->pulse.armed;
    out->pulse_t_us = s->pulse.next_us;
    out->pulse_extrapolating = extrap;
    if (s->sol.valid) {
        out->gamma_rad = ts_wrap_pi(ts_tos_model_gamma(&s->sol, t_us, NULL));
        out->omega1_radps = -s->sol.x[1];
    }
    out->window_done = s->window_done;
    out->active_alg = s->active_alg;
}

/* Predicted 1-sigma phase of the (extrapolated) solution at t. */
static double phase_sigma(const ts_tos_state_t *s, ts_time_us_t t_us)
{
    const ts_tos_solution_t *sol = &s->sol;
    double dt = (double)(t_us - sol->t_mid_us) * 1e-6;
    double sr = sol->sigma_rate_radps * dt;
    return sqrt(sol->sigma_phase_rad * sol->sigma_phase_rad + sr * sr +
                s->gg_drift_rad * s->gg_drift_rad + sol->sigma_l0_rad * sol->sigma_l0_rad);
}

ts_status_t ts_tos_step(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                        const ts_tos_input_t *in, ts_tos_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    ts_status_t st = TS_OK;
    s->window_done = false;
    s->fit2_fresh = false;
    if (!s->have_t_first) {
        s->have_t_first = true;
        s->t_first_us = t_us;
    }
    if (!input_finite(in)) {
        st = TS_ERR_INVALID_INPUT; /* previous state kept; pulses continue from the model */
    } else if (in->manoeuvre) {
        if (!s->in_manoeuvre) {
            ts_tos_reacquire(s, c, t_us);
        }
        s->in_manoeuvre = true;
    } else {
        s->in_manoeuvre = false;
        ts_tos_propagate_l0(s, c, t_us, in);
        run_estimation(s, c, t_us, in);
    }
    double sig = s->sol.valid ? phase_sigma(s, t_us) : 0.0;
    bool usable = s->sol.valid && (double)(t_us - s->sol.t_end_us) <= c->shadow_extrap_s * 1e6 &&
                  3.0 * sig <= c->max_phase_unc_rad;
    bool jumped;
    ts_tos_pulse_update(&s->pulse, &s->sol, t_us, usable, c->pulse_jump_rad, &jumped);
    if (jumped) {
        s->flags |= TS_TOS_F_REACQ;
        s->reacq++;
    }
    fill_output(s, c, t_us, usable, out);
    out->phase_sigma_rad = sig;
    return st;
}
