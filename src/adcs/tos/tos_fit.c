/* INTERBALL TS estimator: the gamma sample (eqs 6-9), unwrapping (s1(c) step 4), the weighted
 * least-squares window fit of eq (10) with optional harmonics, and the TS instants of eq (11).
 * Equation numbers: Eismont, Klas & Shimonek 1994 (seeds/002 L1155), corrected per
 * research/seed002-digest.md s1(i). */
#include <math.h>
#include <string.h>
#include "tos_int.h"

/* Time unit of the regression: kiloseconds (as the PROGNOZ ground program counted), so that the
 * constant and the slope columns have similar norms over a 10-20 min window. */
#define TS_TOS_TAU_SCALE_S 1000.0

static ts_status_t gamma_of(const double v1_b[3], const double v2_b[3], const double v1_r[3],
                            const double v2_r[3], const double n_r[3], double *gamma_rad,
                            double *sin_out, ts_m3_t *A_b_r, bool own_atan2)
{
    double cr[3], n_b[3];
    ts_m3_t M;
    /* eq (8) corrected: M = W_m W_0^T maps absolute -> body (digest s1(i) 2) */
    ts_status_t st = ts_triad(&M, v1_b, v2_b, v1_r, v2_r);
    if (st != TS_OK) {
        return st;
    }
    ts_m3_mul_v3(n_b, &M, n_r);
    /* the pole's YZ projection must exist: |N_yz| >= 1e-6 */
    if (n_b[1] * n_b[1] + n_b[2] * n_b[2] < 1e-12) {
        return TS_ERR_SINGULAR;
    }
    ts_v3_cross(cr, v1_b, v2_b);
    *sin_out = ts_v3_norm(cr) / (ts_v3_norm(v1_b) * ts_v3_norm(v2_b));
    /* eq (9) corrected: atan2(N_cz, N_cy) */
    *gamma_rad = own_atan2 ? ts_tos_datan2(n_b[2], n_b[1]) : atan2(n_b[2], n_b[1]);
    if (A_b_r != NULL) {
        *A_b_r = M;
    }
    return TS_OK;
}

ts_status_t ts_tos_gamma(const double v1_b[3], const double v2_b[3], const double v1_r[3],
                         const double v2_r[3], const double n_r[3], double *gamma_rad,
                         double *sin_out, ts_m3_t *A_b_r)
{
    return gamma_of(v1_b, v2_b, v1_r, v2_r, n_r, gamma_rad, sin_out, A_b_r, false);
}

/* The same with the estimator's own atan2 (the Algorithm II gamma points: PIL == SIL). */
ts_status_t ts_tos_gamma_det(const double v1_b[3], const double v2_b[3], const double v1_r[3],
                             const double v2_r[3], const double n_r[3], double *gamma_rad,
                             double *sin_out)
{
    return gamma_of(v1_b, v2_b, v1_r, v2_r, n_r, gamma_rad, sin_out, NULL, true);
}

double ts_tos_unwrap_eps(double gamma_prev, double gamma_new, double eps)
{
    /* the paper: while (g_i - g_{i+1} - eps) < 0: g_{i+1} -= 2 pi, i.e. the decrement is moved
     * into [eps, eps + 2 pi) (digest s1(c) [reading]) */
    double d = eps + ts_wrap_two_pi(gamma_prev - gamma_new - eps);
    return gamma_prev - d;
}

static uint8_t npar_of(unsigned harm)
{
    return (uint8_t)(2u + ((harm & TS_TOS_HARM_SPIN) ? 2u : 0u) +
                     ((harm & TS_TOS_HARM_NUT) ? 4u : 0u));
}

/* Regressors f(tau) of the gamma model and, when df != NULL, their derivatives d/dtau (1/s). */
static void regressors(unsigned harm, double w, double c_ratio, double tau_s, double f[],
                       double df[])
{
    size_t k = 0;
    f[k] = 1.0;
    if (df != NULL) {
        df[k] = 0.0;
    }
    k++;
    f[k] = tau_s / TS_TOS_TAU_SCALE_S;
    if (df != NULL) {
        df[k] = 1.0 / TS_TOS_TAU_SCALE_S;
    }
    k++;
    double freqs[3];
    size_t nf = 0;
    if ((harm & TS_TOS_HARM_SPIN) != 0u) {
        freqs[nf++] = w;
    }
    if ((harm & TS_TOS_HARM_NUT) != 0u) {
        /* issue 21: the truth pole phase carries the nutation at w2 = c w1 (eq 3) and at
         * w1 + w2 (measured spectrum, docs/tos.md); w1 (1 - c) of the first version is absent */
        freqs[nf++] = w * (1.0 + c_ratio);
        freqs[nf++] = w * c_ratio;
    }
    for (size_t i = 0; i < nf; i++) {
        double s = sin(freqs[i] * tau_s), co = cos(freqs[i] * tau_s);
        f[k] = s;
        f[k + 1u] = co;
        if (df != NULL) {
            df[k] = freqs[i] * co;
            df[k + 1u] = -freqs[i] * s;
        }
        k += 2u;
    }
}

void ts_tos_accum_open(ts_tos_accum_t *a, ts_time_us_t t0_us, unsigned harm, double w_harm,
                       double c_ratio)
{
    (void)c_ratio;
    bool locked = a->rate_locked;
    double prior = a->omega_prior;
    (void)memset(a, 0, sizeof *a);
    a->open = true;
    a->t0_us = t0_us;
    a->harm = (w_harm > 0.0) ? harm : 0u; /* harmonics need a known omega1 */
    a->w_harm = w_harm;
    a->npar = npar_of(a->harm);
    a->rate_locked = locked;
    a->omega_prior = prior;
}

void ts_tos_accum_add(ts_tos_accum_t *a, ts_time_us_t t_us, double gamma_unwrapped, double w,
                      double c_ratio)
{
    double f[TS_TOS_NPAR_MAX] = {0};
    double tau = (double)(t_us - a->t0_us) * 1e-6;
    regressors(a->harm, a->w_harm, c_ratio, tau, f, NULL);
    for (size_t i = 0; i < a->npar; i++) {
        for (size_t j = 0; j <= i; j++) {
            a->N[i * a->npar + j] += w * f[i] * f[j];
        }
        a->b[i] += w * f[i] * gamma_unwrapped;
    }
    a->yy += w * gamma_unwrapped * gamma_unwrapped;
    a->wsum += w;
    if (a->n == 0u) {
        a->t_first_us = t_us;
    }
    a->n++;
    a->have_prev = true;
    a->t_prev_us = t_us;
    a->gamma_prev = gamma_unwrapped;
}

/* Formal uncertainties of the line part from the real sample times and weights: covariance
 * s0^2 N^-1 with s0^2 = r^2 sum(w) / (n - p) (weights |S x H|^2 are relative); the phase is
 * referenced where its variance is smallest (the weighted centroid of the data, with harmonics
 * the marginal one), so it is never extrapolated into an empty part of the window. */
static void line_uncertainty(const ts_tos_accum_t *a, const double *nm, uint8_t npar,
                             const ts_tos_config_t *c, ts_tos_solution_t *sol)
{
    double e[TS_TOS_NPAR_MAX] = {0}, c0[TS_TOS_NPAR_MAX] = {0}, c1[TS_TOS_NPAR_MAX] = {0}, cond;
    e[0] = 1.0;
    ts_status_t s0 = ts_cholesky_solve(npar, nm, e, c0, c->cond_limit * 1e4, &cond);
    e[0] = 0.0;
    e[1] = 1.0;
    ts_status_t s1 = ts_cholesky_solve(npar, nm, e, c1, c->cond_limit * 1e4, &cond);
    double dof = (double)a->n - (double)npar;
    double v0 = sol->resid_rms_rad * sol->resid_rms_rad * a->wsum / fmax(dof, 1.0);
    double c00 = c0[0], c01 = c0[1], c11 = c1[1];
    double u = (c11 > 0.0) ? -c01 / c11 : 0.0; /* kiloseconds from the window start */
    double tau = (double)(a->t_first_us - a->t0_us) * 1e-6;
    double tau_last = (double)(a->t_prev_us - a->t0_us) * 1e-6;
    if ((s0 != TS_OK && s0 != TS_ERR_ILLCOND) || (s1 != TS_OK && s1 != TS_ERR_ILLCOND) ||
        !(c11 > 0.0)) {
        u = 0.5 * (tau + tau_last) / TS_TOS_TAU_SCALE_S;
        c00 = c11 = c01 = 0.0;
    }
    u = fmin(fmax(u * TS_TOS_TAU_SCALE_S, tau), tau_last); /* inside the data */
    sol->t_mid_us = a->t0_us + (ts_time_us_t)llround(u * 1e6);
    u /= TS_TOS_TAU_SCALE_S;
    sol->sigma_phase_rad = sqrt(fmax(v0 * (c00 + 2.0 * u * c01 + u * u * c11), 0.0));
    sol->sigma_rate_radps = sqrt(fmax(v0 * c11, 0.0)) / TS_TOS_TAU_SCALE_S;
}

/* The harmonics are fitted only over HARM_MIN_CYCLES cycles of their slowest term (c w1: 208 s
 * at c = 0.577 and a 120 s spin); a shorter window takes the line alone, whose normal equations
 * are the leading 2 x 2 block (the line's regressors come first). */
#define HARM_MIN_CYCLES 2.0

static bool harm_span_ok(const ts_tos_accum_t *a, double c_ratio)
{
    ts_time_us_t span_us = a->t_prev_us - a->t_first_us;
    double span = (double)span_us * 1e-6;
    double w_min = a->w_harm;
    if ((a->harm & TS_TOS_HARM_NUT) != 0u) {
        w_min *= fmin(c_ratio, 1.0);
    }
    return (w_min > 0.0) && ((span * w_min) >= (HARM_MIN_CYCLES * TS_TWO_PI));
}

ts_status_t ts_tos_accum_solve(const ts_tos_accum_t *a, const ts_tos_config_t *c,
                               ts_time_us_t t_end_us, ts_tos_solution_t *sol)
{
    double x[TS_TOS_NPAR_MAX] = {0}, cond = 0.0, n2[4];
    if (a->n < a->npar + 1u || a->wsum <= 0.0) {
        return TS_ERR_RANK;
    }
    const double *nm = a->N;
    uint8_t npar = a->npar;
    unsigned harm = a->harm;
    if ((npar > 2u) && !harm_span_ok(a, c->c_ratio)) { /* too short for the harmonics */
        n2[0] = a->N[0];
        n2[1] = 0.0;
        n2[2] = a->N[npar];
        n2[3] = a->N[npar + 1u];
        nm = n2;
        npar = 2u;
        harm = 0u;
    }
    ts_status_t st = ts_cholesky_solve(npar, nm, a->b, x, c->cond_limit, &cond);
    if (st != TS_OK && st != TS_ERR_ILLCOND) {
        return st;
    }
    double r2 = (a->yy - (x[0] * a->b[0] + x[1] * a->b[1])) / a->wsum;
    for (size_t i = 2; i < npar; i++) {
        r2 -= x[i] * a->b[i] / a->wsum;
    }
    (void)memset(sol, 0, sizeof *sol);
    sol->valid = true;
    sol->t_ref_us = a->t0_us;
    sol->t_end_us = t_end_us;
    sol->npar = npar;
    sol->harm = harm;
    sol->w_harm = a->w_harm;
    sol->c_ratio = c->c_ratio;
    for (size_t i = 0; i < npar; i++) {
        sol->x[i] = x[i];
    }
    sol->x[1] = x[1] / TS_TOS_TAU_SCALE_S; /* c2 in rad/s */
    sol->resid_rms_rad = sqrt(fmax(r2, 0.0));
    sol->cond = cond;
    sol->n = a->n;
    sol->span_s = (double)(a->t_prev_us - a->t_first_us) * 1e-6;
    line_uncertainty(a, nm, npar, c, sol);
    return st;
}

double ts_tos_model_gamma(const ts_tos_solution_t *sol, ts_time_us_t t_us, double *rate_out)
{
    double f[TS_TOS_NPAR_MAX] = {0}, df[TS_TOS_NPAR_MAX] = {0};
    double tau = (double)(t_us - sol->t_ref_us) * 1e-6;
    regressors(sol->harm, sol->w_harm, sol->c_ratio, tau, f, df);
    double g = sol->x[0] + sol->x[1] * tau, r = sol->x[1];
    /* the nutation terms are fitted on one window at frequencies known to ~1e-3 (c from the
     * inertia, principal axes off the body axes): never carried further than one window length
     * past the data, e.g. across an eclipse (issue 21) */
    size_t npar = (t_us - sol->t_end_us <= sol->t_end_us - sol->t_ref_us) ? sol->npar : 2u;
    for (size_t i = 2; i < npar; i++) {
        g += sol->x[i] * f[i];
        r += sol->x[i] * df[i];
    }
    if (rate_out != NULL) {
        *rate_out = r;
    }
    return g;
}

ts_status_t ts_tos_next_ts(const ts_tos_solution_t *sol, ts_time_us_t t_after_us,
                           ts_time_us_t *t_ts_us)
{
    double rate;
    if (!sol->valid || !(sol->x[1] < 0.0)) {
        return TS_ERR_STATE;
    }
    double g = ts_tos_model_gamma(sol, t_after_us, &rate);
    double target = TS_TWO_PI * floor(g / TS_TWO_PI);
    if (g - target < 1e-12) {
        target -= TS_TWO_PI;
    }
    /* eq (11) for the linear part, then Newton on the harmonics (small: a few iterations) */
    double tau = (double)(t_after_us - sol->t_ref_us) * 1e-6 + (g - target) / (-sol->x[1]);
    for (int it = 0; it < 4; it++) {
        ts_time_us_t t = sol->t_ref_us + (ts_time_us_t)llround(tau * 1e6);
        double gi = ts_tos_model_gamma(sol, t, &rate);
        if (!(rate < 0.0)) {
            return TS_ERR_NOT_CONVERGED;
        }
        tau -= (gi - target) / rate;
    }
    ts_time_us_t t = sol->t_ref_us + (ts_time_us_t)llround(tau * 1e6);
    if (t <= t_after_us) {
        t = t_after_us + 1;
    }
    *t_ts_us = t;
    return TS_OK;
}
