/* INTERBALL TS estimator: sampling (the vector pair of the active algorithm, eqs 6-9), the
 * unwrapping with the ambiguity guard (s1(c) step 4), outlier handling, the Algorithm II sun
 * samples and the attitudes kept for L0. */
#include <math.h>
#include <string.h>
#include "tos_int.h"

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
    if (lo * dt < eps || hi * dt >= eps + TS_TWO_PI) {
        return UNWRAP_AMBIGUOUS;
    }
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
        ts_tos_reacquire(s, c, t_us);
        ts_tos_set_pending(&s->acc, t_us, g_raw, w);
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
        ts_tos_set_pending(a, t_us, g_raw, w);
        return;
    }
    int r = a->have_pending ? unwrap_against(a, c, a->t_pend_us, a->g_pend, t_us, g_raw, &g)
                            : unwrap_against(a, c, a->t_prev_us, a->gamma_prev, t_us, g_raw, &g);
    if (r == UNWRAP_OK) {
        ts_tos_commit_pending(a, c);
    } else if (r == UNWRAP_OUTLIER && a->have_pending && a->have_prev &&
               unwrap_against(a, c, a->t_prev_us, a->gamma_prev, t_us, g_raw, &g) == UNWRAP_OK) {
        a->have_pending = false; /* the pending one was the spike */
        a->n_outliers++;
    } else if (r == UNWRAP_AMBIGUOUS) {
        s->flags |= TS_TOS_F_AMBIGUOUS;
        ts_tos_close_gamma_window(s, c, t_us);
        ts_tos_open_windows(s, c, t_us);
        g = g_raw;
    } else {
        count_outlier(s, c, t_us, g_raw, w);
        return;
    }
    a->consecutive_outliers = 0;
    ts_tos_set_pending(&s->acc, t_us, g, w);
}

/* Vector pair of the active algorithm; false when this step has none. */
static bool vector_pair(const ts_tos_state_t *s, const ts_tos_input_t *in, unsigned alg,
                        double v1b[3], double v2b[3], double v1r[3], double v2r[3])
{
    static const double x_axis[3] = {1.0, 0.0, 0.0};
    if (!in->ref_valid) {
        return false;
    }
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
                          const ts_m3_t *M, double g)
{
    ts_tos_alg2_acc_t *a = &s->a2;
    if (!a->open || a->n_att >= TS_TOS_L0_ATT_SAMPLES || t_us < a->t_att_next_us) {
        return;
    }
    ts_dcm_to_quat(a->q_att[a->n_att], M);
    a->t_att_us[a->n_att] = t_us;
    a->g_att[a->n_att] = (float)g;
    a->n_att++;
    a->t_att_next_us = t_us + (ts_time_us_t)(c->window_s * 1e6 / TS_TOS_L0_ATT_SAMPLES);
}

void ts_tos_gamma_sample(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                         const ts_tos_input_t *in, unsigned alg)
{
    double v1b[3], v2b[3], v1r[3], v2r[3], g, sn;
    ts_m3_t M;
    ts_tos_accum_t *a = &s->acc;
    if (!vector_pair(s, in, alg, v1b, v2b, v1r, v2r)) {
        return;
    }
    if (ts_tos_gamma(v1b, v2b, v1r, v2r, in->n_ref, &g, &sn, &M) != TS_OK || sn < c->min_sin_sv) {
        a->n_geom_skipped++;
        return;
    }
    ts_time_us_t t_last = a->have_pending ? a->t_pend_us : a->t_prev_us;
    if ((a->have_pending || a->have_prev) &&
        (double)(t_us - t_last) < (c->sample_step_s - 0.05) * 1e6) {
        return;
    }
    take_gamma(s, c, t_us, g, sn * sn);
    if (alg != ALG_SUN_L && c->field_err_rad > 0.0) { /* the field model is in the pair */
        s->acc.ferr_sum +=
            pow(TS_TOS_R_EARTH_KM / (TS_TOS_R_EARTH_KM + fmax(in->alt_km, 0.0)), c->field_err_pow);
        s->acc.n_ferr++;
    }
    if (alg == ALG_1 && in->alt_km >= c->l0_alt_min_km) { /* where L_m is fitted (sun_sample) */
        keep_attitude(s, c, t_us, &M, g);
    }
}

void ts_tos_sun_sample(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                       const ts_tos_input_t *in)
{
    if (!s->a2.open || !in->sun_valid || !(in->s_body[0] > 0.0)) {
        return;
    }
    if (s->a2.n == 0u) {
        /* the grid starts at the first sun sample, so that the sensor's own sampling (0.2 s
         * multiples) hits every grid point exactly: eq (16) needs t_i = t_0 + i dt */
        s->a2.t0_us = t_us;
        if (in->ref_valid) {
            ts_v3_copy(s->a2.s_ref, in->s_ref);
            ts_v3_copy(s->a2.n_ref, in->n_ref);
        }
    }
    (void)ts_tos_alg2_add(&s->a2, t_us, ts_tos_datan2(in->s_body[1], in->s_body[0]),
                          ts_tos_datan2(in->s_body[2], in->s_body[0]), c->c_ratio);
}
