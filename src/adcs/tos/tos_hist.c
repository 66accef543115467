/* INTERBALL TS estimator: the rate/phase history (issue 21, not in the paper). Each accepted
 * window gives its phase where its data are (the weighted centroid) with an uncertainty; the
 * phases are connected (2 pi resolved by the model in use) and a weighted line through them gives
 * the long-baseline rate that carries the pulses through the 1 h shadow (paper s1(c)). A phase
 * more than reject_sigma off the line through the others is voted out rather than drawn through;
 * the line's scatter inflates its uncertainty (never deflates it). */
#include <math.h>
#include <string.h>
#include "topspin/tos.h"

#define MAX_REJECT 2u /* phases voted out per fit */

typedef struct {
    double a, b;   /* phase at t_ref (relative to hist_gamma[0]) and rate, rad and rad/s */
    double va, vb; /* their variances (uncorrelated at t_ref) */
    double tm_s;   /* t_ref - hist_t_us[0], s */
    double chi2;
    unsigned n;
} line_t;

static double lin_gamma(const ts_tos_solution_t *sol, ts_time_us_t t_us)
{
    return sol->x[0] + sol->x[1] * (double)(t_us - sol->t_ref_us) * 1e-6;
}

static double hist_t(const ts_tos_state_t *s, size_t i)
{
    return (double)(s->hist_t_us[i] - s->hist_t_us[0]) * 1e-6;
}

static double hist_w(const ts_tos_state_t *s, size_t i)
{
    double sg = (double)s->hist_sigma[i];
    return 1.0 / fmax(sg * sg, 1e-18);
}

/* Weighted line through the history phases selected by mask. */
static bool fit_line(const ts_tos_state_t *s, unsigned mask, line_t *L)
{
    double sw = 0.0, st = 0.0, sg = 0.0, stt = 0.0, stg = 0.0;
    unsigned n = 0;
    for (size_t i = 0; i < s->n_hist; i++) {
        if (!(mask & (1u << i))) {
            continue;
        }
        double w = hist_w(s, i);
        sw += w;
        st += w * hist_t(s, i);
        sg += w * (s->hist_gamma[i] - s->hist_gamma[0]);
        n++;
    }
    if (n < 2u) {
        return false;
    }
    double tm = st / sw, gm = sg / sw;
    for (size_t i = 0; i < s->n_hist; i++) {
        if (!(mask & (1u << i))) {
            continue;
        }
        double w = hist_w(s, i), dt = hist_t(s, i) - tm;
        stt += w * dt * dt;
        stg += w * dt * (s->hist_gamma[i] - s->hist_gamma[0] - gm);
    }
    if (!(stt > 0.0)) {
        return false;
    }
    L->a = gm;
    L->b = stg / stt;
    L->va = 1.0 / sw;
    L->vb = 1.0 / stt;
    L->tm_s = tm;
    L->n = n;
    L->chi2 = 0.0;
    for (size_t i = 0; i < s->n_hist; i++) {
        if (!(mask & (1u << i))) {
            continue;
        }
        double r = s->hist_gamma[i] - s->hist_gamma[0] - L->a - L->b * (hist_t(s, i) - tm);
        L->chi2 += hist_w(s, i) * r * r;
    }
    return true;
}

/* Leave-one-out: the phase worst predicted by the line through the others, when it is more than
 * reject_sigma off; -1 when none (needs four phases: three to vote). */
static int worst_phase(const ts_tos_state_t *s, const ts_tos_config_t *c, unsigned mask)
{
    int worst = -1;
    double zmax = c->reject_sigma;
    for (size_t i = 0; i < s->n_hist; i++) {
        line_t L;
        if (!(mask & (1u << i)) || !fit_line(s, mask & ~(1u << i), &L) || L.n < 3u) {
            continue;
        }
        double dt = hist_t(s, i) - L.tm_s;
        double r = s->hist_gamma[i] - s->hist_gamma[0] - L.a - L.b * dt;
        double sg = (double)s->hist_sigma[i];
        double z = fabs(r) / sqrt(sg * sg + L.va + L.vb * dt * dt);
        if (z > zmax) {
            zmax = z;
            worst = (int)i;
        }
    }
    return worst;
}

static void push(ts_tos_state_t *s, ts_time_us_t t_us, double g, double sigma)
{
    if (s->n_hist == TS_TOS_HIST) {
        (void)memmove(&s->hist_t_us[0], &s->hist_t_us[1], (TS_TOS_HIST - 1) * sizeof(ts_time_us_t));
        (void)memmove(&s->hist_gamma[0], &s->hist_gamma[1], (TS_TOS_HIST - 1) * sizeof(double));
        (void)memmove(&s->hist_sigma[0], &s->hist_sigma[1], (TS_TOS_HIST - 1) * sizeof(float));
        s->n_hist--;
    }
    s->hist_t_us[s->n_hist] = t_us;
    s->hist_gamma[s->n_hist] = g;
    s->hist_sigma[s->n_hist] = (float)sigma;
    s->n_hist++;
}

void ts_tos_hist_connect(ts_tos_state_t *s, const ts_tos_config_t *c, ts_tos_solution_t *sol)
{
    ts_time_us_t t_c = sol->t_mid_us;
    double g_c = lin_gamma(sol, t_c);
    double sig =
        sqrt(sol->sigma_phase_rad * sol->sigma_phase_rad + c->phase_floor_rad * c->phase_floor_rad);
    sol->sigma_phase_rad = sig;
    if (s->n_hist > 0u) {
        /* connected through the model in use (the previous line), not this window's slope */
        double dt = (double)(t_c - s->hist_t_us[s->n_hist - 1u]) * 1e-6;
        double pred = s->sol.valid ? lin_gamma(&s->sol, t_c) : g_c;
        double r = ts_wrap_pi(g_c - pred);
        if (fabs(r) > c->pulse_jump_rad || !(dt > 0.0) || dt > c->shadow_extrap_s + c->window_s) {
            s->n_hist = 0; /* discontinuity: restart the history */
        } else {
            g_c = pred + r;
        }
    }
    push(s, t_c, g_c, sig);
    s->omega_long = 0.0;
    unsigned mask = (1u << s->n_hist) - 1u;
    for (unsigned k = 0; k < MAX_REJECT; k++) {
        int w = worst_phase(s, c, mask);
        if (w < 0) {
            break;
        }
        mask &= ~(1u << (unsigned)w);
        s->hist_rejects++;
        s->flags |= TS_TOS_F_HIST_REJECT;
    }
    line_t L;
    if (!fit_line(s, mask, &L) || !(-L.b >= c->omega_min_radps && -L.b <= c->omega_max_radps)) {
        return; /* one phase (or an implausible line): the window's own solution */
    }
    double k2 = (L.n >= 3u) ? fmax(1.0, L.chi2 / (double)(L.n - 2u)) : 1.0;
    ts_time_us_t t_ref = s->hist_t_us[0] + (ts_time_us_t)llround(L.tm_s * 1e6);
    s->omega_long = -L.b;
    sol->x[1] = L.b;
    sol->x[0] = s->hist_gamma[0] + L.a - L.b * (double)(t_ref - sol->t_ref_us) * 1e-6;
    sol->t_mid_us = t_ref;
    sol->sigma_phase_rad = sqrt(L.va * k2);
    sol->sigma_rate_radps = sqrt(L.vb * k2);
}
