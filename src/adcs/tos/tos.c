/* INTERBALL TS estimator: module contract, algorithm selection by the altitude gates (paper:
 * Algorithm I where the field model holds, L0 = M^T L_m above 7,000 km, omega1 search above
 * 20,000 km), sampling, unwrapping guard, window management, shadow extrapolation, re-acquisition
 * and the pulse output. */
#include <math.h>
#include <string.h>
#include "topspin/tos.h"

#define ALG_NONE 0u
#define ALG_1 1u     /* Sun + field */
#define ALG_2 2u     /* Sun + fitted L */
#define ALG_SUN_L 3u /* Sun + given L (L_m = +X) */
#define ALG_FLD_L 4u /* given L (L_m = +X) + field */
#define L0_WEIGHT_CAP 10.0
#define WINDOW_FLAGS                                                                               \
    (TS_TOS_F_POOR_GEOM | TS_TOS_F_AMBIGUOUS | TS_TOS_F_ILLCOND | TS_TOS_F_RESIDUAL |              \
     TS_TOS_F_OMEGA_CLAMPED | TS_TOS_F_SHORT | TS_TOS_F_HIST_REJECT)

void ts_tos_config_default(ts_tos_config_t *c)
{
    memset(c, 0, sizeof *c);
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
}

static bool in_range(double v, double lo, double hi)
{
    return isfinite(v) && v >= lo && v <= hi;
}

ts_status_t ts_tos_config_check(const ts_tos_config_t *c)
{
    if (!c)
        return TS_ERR_ARG;
    bool ok =
        in_range(c->sample_step_s, 0.2, 60.0) && in_range(c->window_s, 60.0, 1200.0) &&
        in_range(c->extrap_s, 0.0, 7200.0) && in_range(c->shadow_extrap_s, 0.0, 7200.0) &&
        in_range(c->eps_rad, 0.0, TS_TWO_PI) && in_range(c->omega_min_radps, 1e-3, 10.0) &&
        in_range(c->omega_max_radps, c->omega_min_radps, 10.0) &&
        in_range(c->lock_rate_tol, 1e-6, 0.5) && in_range(c->c_ratio, 1e-6, 2.0) &&
        c->harmonics <= (TS_TOS_HARM_SPIN | TS_TOS_HARM_NUT) && in_range(c->min_sin_sv, 0.0, 1.0) &&
        in_range(c->min_mean_weight, 0.0, 1.0) && c->min_samples >= 10 &&
        in_range(c->max_resid_rad, 0.0, 1.0) && in_range(c->cond_limit, 1.0, 1e15) &&
        in_range(c->outlier_rad, 1e-4, TS_PI) && c->reacq_outliers >= 1 &&
        in_range(c->alg1_alt_max_km, 0.0, 1e7) && in_range(c->l0_alt_min_km, 0.0, 1e7) &&
        in_range(c->search_alt_min_km, 0.0, 1e7) && in_range(c->alg2_step_s, 0.2, 60.0) &&
        c->window_s / c->alg2_step_s < (double)(TS_TOS_ALG2_MAX_SAMPLES - 1) &&
        in_range(c->alg2_trial_rel, 1e-3, 1.0) && in_range(c->pulse_jump_rad, 0.0, TS_PI) &&
        in_range(c->max_phase_unc_rad, 1e-6, TS_PI) && in_range(c->gg_ratio, -1.0, 1.0) &&
        in_range(c->min_span_s, 0.0, c->window_s) && in_range(c->phase_floor_rad, 0.0, 0.1) &&
        in_range(c->reject_sigma, 1.0, 100.0) && in_range(c->window_offset_s, 0.0, c->window_s);
    return ok ? TS_OK : TS_ERR_RANGE;
}

void ts_tos_reset(ts_tos_state_t *s)
{
    uint8_t mode = s->mode;
    memset(s, 0, sizeof *s);
    s->mode = mode;
}

ts_status_t ts_tos_init(ts_tos_state_t *s, const ts_tos_config_t *c)
{
    if (!s)
        return TS_ERR_ARG;
    ts_status_t st = ts_tos_config_check(c);
    if (st != TS_OK)
        return st;
    memset(s, 0, sizeof *s);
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
    if (in->ref_valid && in->field_ok && in->alt_km <= c->alg1_alt_max_km)
        return ALG_1;
    return s->l0_known ? ALG_2 : ALG_NONE;
}

static double rate_prior(const ts_tos_state_t *s)
{
    return s->acc.rate_locked ? s->acc.omega_prior : 0.0;
}

static void open_windows(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us)
{
    double w = rate_prior(s);
    /* the first window may be shortened, which shifts the whole grid (tos.window_offset_s) */
    double len =
        (t_us == s->t_first_us && c->window_offset_s > 0.0) ? c->window_offset_s : c->window_s;
    s->t_win_end_us = t_us + (ts_time_us_t)llround(len * 1e6);
    ts_tos_accum_open(&s->acc, t_us, c->harmonics, w, c->c_ratio);
    double seed = (s->omega_seed > 0.0) ? s->omega_seed : w;
    s->a2.open = false;
    if (seed > 0.0)
        ts_tos_alg2_open(&s->a2, t_us, c->alg2_step_s, seed,
                         c->alg2_trial_rel * TS_TWO_PI / c->window_s, c->c_ratio);
}

static void commit_pending(ts_tos_accum_t *a, const ts_tos_config_t *c)
{
    if (!a->have_pending)
        return;
    ts_tos_accum_add(a, a->t_pend_us, a->g_pend, a->w_pend, c->c_ratio);
    a->have_pending = false;
}

static void set_pending(ts_tos_accum_t *a, ts_time_us_t t_us, double g, double w)
{
    a->have_pending = true;
    a->t_pend_us = t_us;
    a->g_pend = g;
    a->w_pend = w;
}

/* ---------------------------------------------------------------- window results ---- */
static void lock_rate(ts_tos_state_t *s, double omega)
{
    s->acc.rate_locked = true;
    s->acc.omega_prior = omega;
    if (s->omega_seed <= 0.0 || s->active_alg != ALG_2)
        s->omega_seed = omega;
}

static void accept_solution(ts_tos_state_t *s, const ts_tos_config_t *c,
                            const ts_tos_solution_t *sol_in, ts_time_us_t t_us)
{
    ts_tos_solution_t sol_v = *sol_in;
    ts_tos_solution_t *sol = &sol_v;
    s->flags &= ~(uint32_t)WINDOW_FLAGS;
    ts_tos_hist_connect(s, c, sol); /* may set TS_TOS_F_HIST_REJECT for this window */
    s->sol = *sol;
    s->windows_ok++;
    if (!s->ever_locked) {
        s->ever_locked = true;
        s->t_lock_us = t_us;
    }
    lock_rate(s, -sol->x[1]);
}

/* Checks of a closed gamma window; sets the refusal flags. */
static bool window_usable(ts_tos_state_t *s, const ts_tos_config_t *c, const ts_tos_accum_t *a,
                          ts_status_t st, const ts_tos_solution_t *sol)
{
    if (a->n < c->min_samples)
        return false; /* no data (shadow, gap): not a quality problem */
    uint32_t f = 0;
    if (st == TS_OK || st == TS_ERR_ILLCOND) {
        if (sol->span_s < c->min_span_s) { /* cut short: kept out of the rate/phase history */
            s->flags |= TS_TOS_F_SHORT;
            s->windows_short++;
            return false;
        }
    }
    if (a->wsum / (double)a->n < c->min_mean_weight)
        f |= TS_TOS_F_POOR_GEOM;
    if (st != TS_OK) /* ill-conditioned or rank deficient */
        f |= TS_TOS_F_ILLCOND;
    if (st == TS_OK || st == TS_ERR_ILLCOND) {
        if (sol->resid_rms_rad > c->max_resid_rad)
            f |= TS_TOS_F_RESIDUAL;
        double w = -sol->x[1];
        if (!(w >= c->omega_min_radps && w <= c->omega_max_radps))
            f |= TS_TOS_F_RESIDUAL;
    }
    s->flags |= f;
    return f == 0;
}

static void close_gamma_window(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us)
{
    ts_tos_solution_t sol;
    commit_pending(&s->acc, c);
    if (!s->acc.open || s->acc.n == 0)
        return;
    ts_status_t st = ts_tos_accum_solve(&s->acc, c, t_us, &sol);
    if (window_usable(s, c, &s->acc, st, &sol)) {
        sol.from_alg2 = false;
        accept_solution(s, c, &sol, t_us);
    } else if (s->acc.n >= c->min_samples) {
        s->windows_refused++;
    }
    s->window_done = true;
}

/* ---------------------------------------------------------------- L0 precession ---- */
#define TS_TOS_MU_KM3S2 398600.4418 /* Earth GM */
#define TS_TOS_GG_STEP_US 1000000

ts_status_t ts_tos_l0_precess(double l[3], const double r_eci_km[3], double k, double omega1_radps,
                              double dt_s)
{
    double u[3], ul[3];
    if (!(omega1_radps > 0.0) || !isfinite(k) || !isfinite(dt_s) ||
        ts_v3_unit(u, r_eci_km) != TS_OK)
        return TS_ERR_ARG;
    double r = ts_v3_norm(r_eci_km);
    double d = ts_v3_dot(l, u);
    double phi = 3.0 * TS_TOS_MU_KM3S2 / (r * r * r) * (k / omega1_radps) * d * dt_s;
    double cp = cos(phi), sp = sin(phi);
    ts_v3_cross(ul, u, l);
    for (size_t i = 0; i < 3; i++) /* Rodrigues: rotation about u by phi */
        l[i] = l[i] * cp + ul[i] * sp + u[i] * d * (1.0 - cp);
    return TS_OK;
}

/* L0 follows the gravity-gradient torque between its estimates: with S and L 3 deg apart, the
 * 0.03 deg that H turns after perigee would cost 0.5 deg of Algorithm II phase (docs/tos.md). */
static double gg_k(const ts_tos_config_t *c)
{
    return c->gg_ratio < 0.0 ? c->c_ratio / (1.0 + c->c_ratio) : c->gg_ratio;
}

static double spin_rate(const ts_tos_state_t *s)
{
    return s->sol.valid ? -s->sol.x[1] : s->omega_seed;
}

static void propagate_l0(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                         const ts_tos_input_t *in)
{
    if (s->have_t_gg && t_us >= s->t_gg_us && t_us - s->t_gg_us < TS_TOS_GG_STEP_US)
        return; /* 1 s steps: ~1e-7 rad each; exact for the position of the step */
    double k = gg_k(c), w = spin_rate(s);
    if (s->l0_known && s->have_t_gg && in->pos_valid && k != 0.0 && t_us > s->t_gg_us &&
        ts_tos_l0_precess(s->l0_ref, in->r_eci_km, k, w, (double)(t_us - s->t_gg_us) * 1e-6) ==
            TS_OK) {
        double l[3];
        if (ts_v3_unit(l, s->l0_ref) == TS_OK)
            ts_v3_copy(s->l0_ref, l);
    }
    s->have_t_gg = true;
    s->t_gg_us = t_us;
}

/* L0 = M^T L_m (paper, Algorithm II) from the attitudes kept during an Algorithm I window. */
static void update_l0(ts_tos_state_t *s, const ts_tos_config_t *c, const ts_tos_alg2_fit_t *fit,
                      ts_time_us_t t_us, const ts_tos_input_t *in)
{
    double sum[3] = {0, 0, 0}, l_b[3], l_r[3], l0[3];
    ts_m3_t M;
    for (size_t i = 0; i < s->a2.n_att; i++) {
        ts_tos_alg2_l_body(fit, s->a2.t_att_us[i], l_b);
        ts_quat_to_dcm(&M, s->a2.q_att[i]);
        ts_m3_tmul_v3(l_r, &M, l_b);
        /* brought to now along the precession (rate at the current position) */
        if (in->pos_valid && gg_k(c) != 0.0)
            (void)ts_tos_l0_precess(l_r, in->r_eci_km, gg_k(c), spin_rate(s),
                                    (double)(t_us - s->a2.t_att_us[i]) * 1e-6);
        ts_v3_add(sum, sum, l_r);
    }
    if (s->a2.n_att == 0 || ts_v3_unit(l0, sum) != TS_OK)
        return;
    double w = s->l0_known ? s->l0_weight : 0.0;
    for (size_t k = 0; k < 3; k++)
        sum[k] = w * s->l0_ref[k] + l0[k];
    if (ts_v3_unit(l0, sum) != TS_OK)
        return;
    ts_v3_copy(s->l0_ref, l0);
    s->l0_weight = fmin(w + 1.0, L0_WEIGHT_CAP);
    s->l0_known = true;
}

/* Algorithm II gamma points: TRIAD of the fitted S_m(t) and L_m(t) with S0, L0 (eqs 6-11). */
static void alg2_gamma_fit(ts_tos_state_t *s, const ts_tos_config_t *c,
                           const ts_tos_alg2_fit_t *fit, ts_time_us_t t_end_us)
{
    ts_tos_accum_t a;
    ts_tos_solution_t sol;
    memset(&a, 0, sizeof a);
    ts_tos_accum_open(&a, fit->t0_us, 0u, 0.0, c->c_ratio);
    /* model points where the sun samples are (first to last), never in an empty part */
    double span_s = (double)(s->a2.n_grid - 1u) * s->a2.dt_s;
    if (span_s < c->min_span_s) {
        s->flags |= TS_TOS_F_SHORT;
        s->windows_short++;
        return;
    }
    for (size_t i = 0; i < TS_TOS_ALG2_GAMMA_POINTS; i++) {
        ts_time_us_t t = fit->t0_us + (ts_time_us_t)(span_s * 1e6 * ((double)i + 0.5) /
                                                     (double)TS_TOS_ALG2_GAMMA_POINTS);
        double sb[3], lb[3], g, sn;
        ts_tos_alg2_s_body(fit, t, sb);
        ts_tos_alg2_l_body(fit, t, lb);
        if (ts_tos_gamma(sb, lb, s->a2.s_ref, s->l0_ref, s->a2.n_ref, &g, &sn, NULL) != TS_OK)
            continue;
        if (a.have_prev) {
            double dt = (double)(t - a.t_prev_us) * 1e-6;
            g = ts_tos_unwrap_eps(a.gamma_prev, g, fit->omega1 * dt - TS_PI);
        }
        ts_tos_accum_add(&a, t, g, sn * sn, c->c_ratio);
    }
    ts_status_t st = ts_tos_accum_solve(&a, c, t_end_us, &sol);
    if ((st == TS_OK) && a.wsum / (double)(a.n ? a.n : 1u) >= c->min_mean_weight * 0.01) {
        sol.from_alg2 = true;
        accept_solution(s, c, &sol, t_end_us);
    } else {
        s->flags |= TS_TOS_F_POOR_GEOM;
        s->windows_refused++;
    }
}

static void close_alg2_window(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                              const ts_tos_input_t *in, unsigned alg)
{
    ts_tos_alg2_fit_t fit;
    if (!s->a2.open || s->a2.n < 2u * 5u)
        return;
    bool search = (alg == ALG_2) && in->alt_km >= c->search_alt_min_km;
    ts_status_t st = ts_tos_alg2_solve(&s->a2, c->c_ratio, search, c->cond_limit, &fit);
    if (st != TS_OK || !(fit.omega1 >= c->omega_min_radps && fit.omega1 <= c->omega_max_radps)) {
        s->flags |= TS_TOS_F_ILLCOND;
        return;
    }
    if (fit.clamped)
        s->flags |= TS_TOS_F_OMEGA_CLAMPED;
    s->fit2 = fit;
    s->fit2_fresh = true;
    ts_tos_alg2_l_body(&fit, t_us, s->l_body);
    if (alg == ALG_1 && in->alt_km >= c->l0_alt_min_km)
        update_l0(s, c, &fit, t_us, in);
    if (alg == ALG_2) {
        s->omega_seed = fit.omega1;
        if (s->l0_known)
            alg2_gamma_fit(s, c, &fit, t_us);
        s->window_done = true;
    }
}

static void close_windows(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                          const ts_tos_input_t *in)
{
    unsigned alg = s->active_alg;
    if (alg == ALG_2) {
        close_alg2_window(s, c, t_us, in, alg);
    } else {
        close_gamma_window(s, c, t_us);
        if (alg == ALG_1)
            close_alg2_window(s, c, t_us, in, alg);
    }
}

static void reacquire(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us)
{
    s->flags |= TS_TOS_F_REACQ;
    s->n_hist = 0;
    s->reacq++;
    s->acc.rate_locked = false;
    open_windows(s, c, t_us);
}

/* ---------------------------------------------------------------- sampling ---- */
enum { UNWRAP_OK, UNWRAP_OUTLIER, UNWRAP_AMBIGUOUS };

/* Unwrap a raw gamma against a reference sample (generalised epsilon rule) with the ambiguity
 * guard: the decrement must be decidable modulo 2 pi from the rate prior, never guessed. */
static int unwrap_against(const ts_tos_accum_t *a, const ts_tos_config_t *c, ts_time_us_t t_ref,
                          double g_ref, ts_time_us_t t_us, double g_raw, double *g_out)
{
    double dt = (double)(t_us - t_ref) * 1e-6;
    double lo = c->omega_min_radps, hi = c->omega_max_radps;
    if (a->rate_locked) {
        lo = a->omega_prior * (1.0 - c->lock_rate_tol);
        hi = a->omega_prior * (1.0 + c->lock_rate_tol);
    }
    double eps = (!a->rate_locked && c->eps_rad > 0.0) ? c->eps_rad : 0.5 * (lo + hi) * dt - TS_PI;
    if (lo * dt < eps || hi * dt >= eps + TS_TWO_PI)
        return UNWRAP_AMBIGUOUS;
    double g = ts_tos_unwrap_eps(g_ref, g_raw, eps);
    double d = g_ref - g;
    *g_out = g;
    return (d < lo * dt - c->outlier_rad || d > hi * dt + c->outlier_rad) ? UNWRAP_OUTLIER
                                                                          : UNWRAP_OK;
}

static void count_outlier(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                          double g_raw, double w)
{
    ts_tos_accum_t *a = &s->acc;
    a->n_outliers++;
    if (++a->consecutive_outliers >= c->reacq_outliers) {
        reacquire(s, c, t_us);
        set_pending(&s->acc, t_us, g_raw, w);
    }
}

/* One raw gamma: a spike is caught because each sample waits for the next to confirm it
 * (against the pending sample or, if that one was the spike, against the last committed). */
static void take_gamma(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us, double g_raw,
                       double w)
{
    ts_tos_accum_t *a = &s->acc;
    double g;
    if (s->sol.valid && a->rate_locked &&
        fabs(ts_wrap_pi(g_raw - ts_tos_model_gamma(&s->sol, t_us, NULL))) > c->outlier_rad) {
        count_outlier(s, c, t_us, g_raw, w);
        return;
    }
    if (!a->have_pending && !a->have_prev) {
        set_pending(a, t_us, g_raw, w);
        return;
    }
    int r = a->have_pending ? unwrap_against(a, c, a->t_pend_us, a->g_pend, t_us, g_raw, &g)
                            : unwrap_against(a, c, a->t_prev_us, a->gamma_prev, t_us, g_raw, &g);
    if (r == UNWRAP_OK) {
        commit_pending(a, c);
    } else if (r == UNWRAP_OUTLIER && a->have_pending && a->have_prev &&
               unwrap_against(a, c, a->t_prev_us, a->gamma_prev, t_us, g_raw, &g) == UNWRAP_OK) {
        a->have_pending = false; /* the pending one was the spike */
        a->n_outliers++;
    } else if (r == UNWRAP_AMBIGUOUS) {
        s->flags |= TS_TOS_F_AMBIGUOUS;
        close_gamma_window(s, c, t_us);
        open_windows(s, c, t_us);
        g = g_raw;
    } else {
        count_outlier(s, c, t_us, g_raw, w);
        return;
    }
    a->consecutive_outliers = 0;
    set_pending(&s->acc, t_us, g, w);
}

/* Vector pair of the active algorithm; false when this step has none. */
static bool vector_pair(const ts_tos_state_t *s, const ts_tos_input_t *in, unsigned alg,
                        double v1b[3], double v2b[3], double v1r[3], double v2r[3])
{
    static const double x_axis[3] = {1.0, 0.0, 0.0};
    if (!in->ref_valid)
        return false;
    if (alg == ALG_1 && in->sun_valid && in->mag_valid) {
        ts_v3_copy(v1b, in->s_body);
        ts_v3_copy(v2b, in->b_body_nT);
        ts_v3_copy(v1r, in->s_ref);
        ts_v3_copy(v2r, in->b_ref_nT);
        return true;
    }
    if (alg == ALG_SUN_L && in->sun_valid && s->l0_known) {
        ts_v3_copy(v1b, in->s_body);
        ts_v3_copy(v2b, x_axis);
        ts_v3_copy(v1r, in->s_ref);
        ts_v3_copy(v2r, s->l0_ref);
        return true;
    }
    if (alg == ALG_FLD_L && in->mag_valid && s->l0_known) {
        ts_v3_copy(v1b, x_axis);
        ts_v3_copy(v2b, in->b_body_nT);
        ts_v3_copy(v1r, s->l0_ref);
        ts_v3_copy(v2r, in->b_ref_nT);
        return true;
    }
    return false;
}

static void keep_attitude(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                          const ts_m3_t *M)
{
    ts_tos_alg2_acc_t *a = &s->a2;
    if (!a->open || a->n_att >= TS_TOS_L0_ATT_SAMPLES || t_us < a->t_att_next_us)
        return;
    ts_dcm_to_quat(a->q_att[a->n_att], M);
    a->t_att_us[a->n_att] = t_us;
    a->n_att++;
    a->t_att_next_us = t_us + (ts_time_us_t)(c->window_s * 1e6 / TS_TOS_L0_ATT_SAMPLES);
}

static void gamma_sample(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                         const ts_tos_input_t *in, unsigned alg)
{
    double v1b[3], v2b[3], v1r[3], v2r[3], g, sn;
    ts_m3_t M;
    ts_tos_accum_t *a = &s->acc;
    if (!vector_pair(s, in, alg, v1b, v2b, v1r, v2r))
        return;
    if (ts_tos_gamma(v1b, v2b, v1r, v2r, in->n_ref, &g, &sn, &M) != TS_OK || sn < c->min_sin_sv) {
        a->n_geom_skipped++;
        return;
    }
    ts_time_us_t t_last = a->have_pending ? a->t_pend_us : a->t_prev_us;
    if ((a->have_pending || a->have_prev) &&
        (double)(t_us - t_last) < (c->sample_step_s - 0.05) * 1e6)
        return;
    take_gamma(s, c, t_us, g, sn * sn);
    if (alg == ALG_1 && in->alt_km >= c->l0_alt_min_km) /* where L_m is fitted (sun_sample) */
        keep_attitude(s, c, t_us, &M);
}

static void sun_sample(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                       const ts_tos_input_t *in)
{
    if (!s->a2.open || !in->sun_valid || !(in->s_body[0] > 0.0))
        return;
    if (s->a2.n == 0) {
        /* the grid starts at the first sun sample, so that the sensor's own sampling (0.2 s
         * multiples) hits every grid point exactly: eq (16) needs t_i = t_0 + i dt */
        s->a2.t0_us = t_us;
        if (in->ref_valid) {
            ts_v3_copy(s->a2.s_ref, in->s_ref);
            ts_v3_copy(s->a2.n_ref, in->n_ref);
        }
    }
    (void)ts_tos_alg2_add(&s->a2, t_us, atan2(in->s_body[1], in->s_body[0]),
                          atan2(in->s_body[2], in->s_body[0]), c->c_ratio);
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
        close_windows(s, c, t_us, in);
        s->active_alg = (uint8_t)alg;
        open_windows(s, c, t_us);
    } else if (t_us >= s->t_win_end_us) {
        close_windows(s, c, t_us, in);
        open_windows(s, c, t_us);
    }
    if (alg == ALG_NONE)
        return;
    if (alg != ALG_2)
        gamma_sample(s, c, t_us, in, alg);
    bool want_sun = (alg == ALG_2) || (alg == ALG_1 && in->alt_km >= c->l0_alt_min_km);
    if (want_sun)
        sun_sample(s, c, t_us, in);
}

static void fill_output(const ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                        bool usable, ts_tos_output_t *out)
{
    memset(out, 0, sizeof *out);
    out->flags = s->flags;
    if (usable)
        out->flags |= TS_TOS_F_LOCKED;
    bool extrap = s->sol.valid && (double)(t_us - s->sol.t_end_us) > c->extrap_s * 1e6;
    if (extrap)
        out->flags |= TS_TOS_F_EXTRAP;
    if (s->sol.from_alg2)
        out->flags |= TS_TOS_F_ALG2;
    if (s->l0_known)
        out->flags |= TS_TOS_F_L_KNOWN;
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
static double phase_sigma(const ts_tos_solution_t *sol, ts_time_us_t t_us)
{
    double dt = (double)(t_us - sol->t_mid_us) * 1e-6;
    double sr = sol->sigma_rate_radps * dt;
    return sqrt(sol->sigma_phase_rad * sol->sigma_phase_rad + sr * sr);
}

ts_status_t ts_tos_step(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                        const ts_tos_input_t *in, ts_tos_output_t *out)
{
    if (!s || !c || !in || !out)
        return TS_ERR_ARG;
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
        if (!s->in_manoeuvre)
            reacquire(s, c, t_us);
        s->in_manoeuvre = true;
    } else {
        s->in_manoeuvre = false;
        propagate_l0(s, c, t_us, in);
        run_estimation(s, c, t_us, in);
    }
    double sig = s->sol.valid ? phase_sigma(&s->sol, t_us) : 0.0;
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
