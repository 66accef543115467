/* INTERBALL TS estimator: window management (the grid, opening, closing, acceptance checks),
 * window results into the rate/phase history, the Algorithm II gamma points, re-acquisition. */
#include <math.h>
#include <string.h>
#include "tos_int.h"

static double rate_prior(const ts_tos_state_t *s)
{
    return s->acc.rate_locked ? s->acc.omega_prior : 0.0;
}

void ts_tos_open_windows(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us)
{
    double w = rate_prior(s);
    /* the first window may be shortened, which shifts the whole grid (tos.window_offset_s) */
    double len =
        (t_us == s->t_first_us && c->window_offset_s > 0.0) ? c->window_offset_s : c->window_s;
    s->t_win_end_us = t_us + (ts_time_us_t)llround(len * 1e6);
    ts_tos_accum_open(&s->acc, t_us, c->harmonics, w, c->c_ratio);
    double seed = (s->omega_seed > 0.0) ? s->omega_seed : w;
    s->a2.open = false;
    /* trial spacing: alg2_trial_rel x 2 pi / window while acquiring; a tenth of it once the rate
     * is locked (a window's or an uplinked rate): the three-point parabola of E(omega1) is biased
     * by 3-5e-6 rad/s over the wide bracket (issue 21, second external stream: 0.26 deg after
     * 600 s), 100 times less over the narrow one; a seed off by more than 3 spacings gets the best
     * trial and re-centres the next window (TS_TOS_F_OMEGA_CLAMPED) */
    double step = c->alg2_trial_rel * TS_TWO_PI / c->window_s;
    if (s->acc.rate_locked) {
        step *= ALG2_LOCKED_TRIAL;
    }
    if (seed > 0.0) {
        ts_tos_alg2_open(&s->a2, t_us, c->alg2_step_s, seed, step, c->c_ratio);
        s->a2.want_sigma = (s->active_alg == ALG_2);
    }
}

void ts_tos_commit_pending(ts_tos_accum_t *a, const ts_tos_config_t *c)
{
    if (!a->have_pending) {
        return;
    }
    ts_tos_accum_add(a, a->t_pend_us, a->g_pend, a->w_pend, c->c_ratio);
    a->have_pending = false;
}

void ts_tos_set_pending(ts_tos_accum_t *a, ts_time_us_t t_us, double g, double w)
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
    if (s->omega_seed <= 0.0 || s->active_alg != ALG_2) {
        s->omega_seed = omega;
    }
}

static void accept_solution(ts_tos_state_t *s, const ts_tos_config_t *c,
                            const ts_tos_solution_t *sol_in, ts_time_us_t t_us)
{
    ts_tos_solution_t sol_v = *sol_in;
    ts_tos_solution_t *sol = &sol_v;
    s->flags &= ~(uint32_t)WINDOW_FLAGS;
    s->gg_turn_rad = s->gg_drift_rad = 0.0; /* the torque bound restarts with the solution */
    ts_tos_hist_connect(s, c, sol);         /* may set TS_TOS_F_HIST_REJECT for this window */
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
    if (a->n < c->min_samples) {
        return false; /* no data (shadow, gap): not a quality problem */
    }
    uint32_t f = 0;
    if (st == TS_OK || st == TS_ERR_ILLCOND) {
        if (sol->span_s < c->min_span_s) { /* cut short: kept out of the rate/phase history */
            s->flags |= TS_TOS_F_SHORT;
            s->windows_short++;
            return false;
        }
    }
    if (a->wsum / (double)a->n < c->min_mean_weight) {
        f |= TS_TOS_F_POOR_GEOM;
    }
    if (st != TS_OK) { /* ill-conditioned or rank deficient */
        f |= TS_TOS_F_ILLCOND;
    }
    if (st == TS_OK || st == TS_ERR_ILLCOND) {
        if (sol->resid_rms_rad > c->max_resid_rad) {
            f |= TS_TOS_F_RESIDUAL;
        }
        double w = -sol->x[1];
        if (!(w >= c->omega_min_radps && w <= c->omega_max_radps)) {
            f |= TS_TOS_F_RESIDUAL;
        }
    }
    s->flags |= f;
    return f == 0u;
}

void ts_tos_close_gamma_window(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us)
{
    ts_tos_solution_t sol;
    ts_tos_commit_pending(&s->acc, c);
    if (!s->acc.open || s->acc.n == 0u) {
        return;
    }
    ts_status_t st = ts_tos_accum_solve(&s->acc, c, t_us, &sol);
    s->win_sigma_rad = -1.0; /* no usable window: its attitudes stay out of L0 */
    if (s->acc.n_ferr > 0u && (st == TS_OK || st == TS_ERR_ILLCOND)) {
        /* field-model error of the window, through sin(S, B) */
        double fe = c->field_err_rad * s->acc.ferr_sum / (double)s->acc.n_ferr /
                    sqrt(fmax(s->acc.wsum / (double)s->acc.n, 1e-6));
        sol.sigma_phase_rad = sqrt(sol.sigma_phase_rad * sol.sigma_phase_rad + fe * fe);
    }
    if (st == TS_OK && s->acc.n >= c->min_samples) { /* for L0 (tos_l0.c), poor geometry too: */
        s->win_sigma_rad = hypot(sol.sigma_phase_rad, c->phase_floor_rad); /* its phase sigma */
        for (size_t i = 0; i < s->a2.n_att; i++) { /* and each attitude's phase residual */
            s->a2.g_att[i] = (float)ts_wrap_pi((double)s->a2.g_att[i] -
                                               ts_tos_model_gamma(&sol, s->a2.t_att_us[i], NULL));
        }
    }
    if (window_usable(s, c, &s->acc, st, &sol)) {
        sol.from_alg2 = false;
        accept_solution(s, c, &sol, t_us);
    } else if (s->acc.n >= c->min_samples) {
        s->windows_refused++;
    } else {
        /* no other case: nothing to do */
    }
    s->window_done = true;
}

/* Algorithm II gamma points: TRIAD of the fitted S_m(t) and L_m(t) with S0, L0 (eqs 6-11). */
static void alg2_gamma_fit(ts_tos_state_t *s, const ts_tos_config_t *c,
                           const ts_tos_alg2_fit_t *fit, ts_time_us_t t_end_us)
{
    /* the gamma points go into the Algorithm I accumulator, idle above the Algorithm II gate
     * (open, no samples): a local copy was 640 B of the 4 KiB stack (PIL, issue 21); opening
     * keeps its rate prior, which the solve does not read, and the next window reopens it */
    ts_tos_accum_t *a = &s->acc;
    ts_tos_solution_t sol;
    ts_tos_accum_open(a, fit->t0_us, 0u, 0.0, c->c_ratio);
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
        ts_tos_alg2_sl_body(fit, t, sb, lb);
        if (ts_tos_gamma_det(sb, lb, s->a2.s_ref, s->l0_ref, s->a2.n_ref, &g, &sn) != TS_OK) {
            continue;
        }
        if (a->have_prev) {
            double dt = (double)(t - a->t_prev_us) * 1e-6;
            g = ts_tos_unwrap_eps(a->gamma_prev, g, fit->omega1 * dt - TS_PI);
        }
        ts_tos_accum_add(a, t, g, sn * sn, c->c_ratio);
    }
    ts_status_t st = ts_tos_accum_solve(a, c, t_end_us, &sol);
    if ((st == TS_OK) && a->wsum / (double)(a->n ? a->n : 1u) >= c->min_mean_weight * 0.01) {
        sol.from_alg2 = true;
        /* the model points carry no noise: the window's phase and rate uncertainty is the Sun
         * circle's (issue 21: with 0.05 deg sun noise 3 deg from L, 0.1 deg per window), the rate
         * that of a line through uniformly spread phases, sqrt(12) sigma / span */
        double sr = (sqrt(12.0) * fit->sigma_phase_rad) / span_s;
        sol.sigma_phase_rad = hypot(sol.sigma_phase_rad, fit->sigma_phase_rad);
        sol.sigma_rate_radps = hypot(sol.sigma_rate_radps, sr);
        /* L0's error normal to the S-L plane turns the TRIAD about S: phase = it / sin(S, L0)
         * (docs/tos.md); common to all windows, so added after the history (phase_sigma) */
        double sxl[3];
        ts_v3_cross(sxl, s->a2.s_ref, s->l0_ref);
        double sn = ts_v3_norm(sxl);
        sol.sigma_l0_rad = (sn > 0.0) ? s->l0_sigma_rad / sn : 0.0;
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
    if (!s->a2.open || s->a2.n < 2u * 5u) {
        return;
    }
    bool search = (alg == ALG_2) && in->alt_km >= c->search_alt_min_km;
    ts_status_t st = ts_tos_alg2_solve(&s->a2, c->c_ratio, search, c->cond_limit, &fit);
    if (st != TS_OK || !(fit.omega1 >= c->omega_min_radps && fit.omega1 <= c->omega_max_radps)) {
        s->flags |= TS_TOS_F_ILLCOND;
        return;
    }
    if (fit.clamped) {
        s->flags |= TS_TOS_F_OMEGA_CLAMPED;
    }
    s->fit2 = fit;
    s->fit2_fresh = true;
    ts_tos_alg2_l_body(&fit, t_us, s->l_body);
    if (alg == ALG_1 && in->alt_km >= c->l0_alt_min_km) {
        ts_tos_update_l0(s, c, &fit, t_us, in);
    }
    if (alg == ALG_2) {
        s->omega_seed = fit.omega1;
        if (s->l0_known) {
            alg2_gamma_fit(s, c, &fit, t_us);
        }
        s->window_done = true;
    }
}

void ts_tos_close_windows(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                          const ts_tos_input_t *in)
{
    unsigned alg = s->active_alg;
    if (alg == ALG_2) {
        close_alg2_window(s, c, t_us, in, alg);
    } else {
        ts_tos_close_gamma_window(s, c, t_us);
        if (alg == ALG_1) {
            close_alg2_window(s, c, t_us, in, alg);
        }
    }
}

void ts_tos_reacquire(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us)
{
    s->flags |= TS_TOS_F_REACQ;
    s->n_hist = 0;
    s->reacq++;
    s->acc.rate_locked = false;
    ts_tos_open_windows(s, c, t_us);
}
