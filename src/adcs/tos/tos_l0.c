/* INTERBALL TS estimator: L0 = M^T L_m from the Algorithm I attitudes (paper, Algorithm II) and
 * its gravity-gradient precession between estimates (not in the paper, docs/tos.md). */
#include <math.h>
#include <string.h>
#include "tos_int.h"

/* ---------------------------------------------------------------- L0 precession ---- */
#define TS_TOS_MU_KM3S2 398600.4418 /* Earth GM */
#define TS_TOS_GG_STEP_US 1000000

ts_status_t ts_tos_l0_precess(double l[3], const double r_eci_km[3], double k, double omega1_radps,
                              double dt_s)
{
    double u[3], ul[3];
    if (!(omega1_radps > 0.0) || !isfinite(k) || !isfinite(dt_s) ||
        ts_v3_unit(u, r_eci_km) != TS_OK) {
        return TS_ERR_ARG;
    }
    double r = ts_v3_norm(r_eci_km);
    double d = ts_v3_dot(l, u);
    double phi = 3.0 * TS_TOS_MU_KM3S2 / (r * r * r) * (k / omega1_radps) * d * dt_s;
    double cp, sp;
    ts_tos_dsincos(phi, &sp, &cp);
    ts_v3_cross(ul, u, l);
    for (size_t i = 0; i < 3u; i++) { /* Rodrigues: rotation about u by phi */
        l[i] = l[i] * cp + ul[i] * sp + u[i] * d * (1.0 - cp);
    }
    return TS_OK;
}

/* L0 follows the gravity-gradient torque between its estimates: with S and L 3 deg apart, the
 * 0.03 deg that H turns after perigee would cost 0.5 deg of Algorithm II phase (docs/tos.md). */
double ts_tos_gg_k(const ts_tos_config_t *c)
{
    return c->gg_ratio < 0.0 ? c->c_ratio / (1.0 + c->c_ratio) : c->gg_ratio;
}

double ts_tos_spin_rate(const ts_tos_state_t *s)
{
    return s->sol.valid ? -s->sol.x[1] : s->omega_seed;
}

void ts_tos_propagate_l0(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                         const ts_tos_input_t *in)
{
    if (s->have_t_gg && t_us >= s->t_gg_us && t_us - s->t_gg_us < TS_TOS_GG_STEP_US) {
        return; /* 1 s steps: ~1e-7 rad each; exact for the position of the step */
    }
    double k = ts_tos_gg_k(c), w = ts_tos_spin_rate(s);
    if (s->have_t_gg && in->pos_valid && k != 0.0 && w > 0.0 && t_us > s->t_gg_us) {
        /* honest gate: |L.r^||r^ x L| <= 1/2 bounds the turn rate of H and of the nutation */
        double r = ts_v3_norm(in->r_eci_km), dt = (double)(t_us - s->t_gg_us) * 1e-6;
        if (r > 0.0) {
            s->gg_turn_rad += 1.5 * TS_TOS_MU_KM3S2 / (r * r * r) * (k / w) * dt;
            s->gg_drift_rad += w * (1.0 + c->c_ratio) * c->nut_bound_rad * s->gg_turn_rad * dt;
        }
    }
    if (s->l0_known && s->have_t_gg && in->pos_valid && k != 0.0 && t_us > s->t_gg_us &&
        ts_tos_l0_precess(s->l0_ref, in->r_eci_km, k, w, (double)(t_us - s->t_gg_us) * 1e-6) ==
            TS_OK) {
        double l[3];
        if (ts_v3_unit(l, s->l0_ref) == TS_OK) {
            ts_v3_copy(s->l0_ref, l);
        }
    }
    s->have_t_gg = true;
    s->t_gg_us = t_us;
}

/* l turned about the unit vector u by phi (Rodrigues). */
static void rot_about(double l[3], const double u[3], double phi)
{
    double ul[3], d = ts_v3_dot(l, u), cp, sp;
    ts_tos_dsincos(phi, &sp, &cp);
    ts_v3_cross(ul, u, l);
    for (size_t i = 0; i < 3u; i++) {
        l[i] = l[i] * cp + ul[i] * sp + u[i] * d * (1.0 - cp);
    }
}

/* Variance (rad^2, per axis) of the mean of the n unit vectors l[] about their mean m: the
 * attitude noise that the fit's formal sigma does not hold. */
static double scatter_var(const double (*l)[4], size_t n, const double m[3])
{
    double ss = 0.0;
    for (size_t i = 0; i < n; i++) {
        double d[3];
        ts_v3_sub(d, l[i], m);
        ss += ts_v3_dot(d, d);
    }
    size_t nm1 = (n > 1u) ? (n - 1u) : 1u;
    return (n > 1u) ? (ss / (2.0 * (double)nm1 * (double)n)) : 0.0;
}

/* L0 = M^T L_m (paper, Algorithm II) from the attitudes kept during an Algorithm I window,
 * weighted by its uncertainty (issue 21, the Tail eclipse season): each attitude turned about S
 * by its phase residual against the window's fit (8 single-sample TRIADs carry the sun noise and,
 * when the 75 s spacing is near a multiple of the spin period, a magnetometer bias at one spin
 * phase), then the fit's formal L_m sigma at the attitude times, the scatter of the attitudes'
 * M^T L_m and the window's phase sigma x sin(S, L). Windows are combined by information (l0_weight,
 * rad^-2); the old estimate counts at most L0_WEIGHT_CAP times the new window (fading memory, as
 * before). A window whose sun data span less than min_span_s, or with fewer than L0_MIN_ATT
 * attitudes, is not used (an eclipse or a gap cut it). */
void ts_tos_update_l0(ts_tos_state_t *s, const ts_tos_config_t *c, const ts_tos_alg2_fit_t *fit,
                      ts_time_us_t t_us, const ts_tos_input_t *in)
{
    double sum[3] = {0, 0, 0}, l_b[3], l0[3];
    /* each attitude's M^T L_m overwrites its quaternion (read just before, not needed after:
     * the window is closing): a local [8][3] was 192 B of the 4 KiB stack (PIL, Tail scenario) */
    double(*l_r)[4] = s->a2.q_att;
    ts_m3_t M;
    size_t n = s->a2.n_att;
    double span_s = (s->a2.n_grid > 0u) ? (((double)s->a2.n_grid - 1.0) * s->a2.dt_s) : 0.0;
    if (n == 0u) {
        return;
    }
    if (n < L0_MIN_ATT || span_s < c->min_span_s || !(s->win_sigma_rad > 0.0) || !in->ref_valid) {
        s->l0_refused++; /* cut short, or too few attitudes to measure their scatter */
        return;
    }
    for (size_t i = 0; i < n; i++) {
        ts_tos_alg2_l_body(fit, s->a2.t_att_us[i], l_b);
        ts_quat_to_dcm(&M, s->a2.q_att[i]);
        ts_m3_tmul_v3(l_r[i], &M, l_b);
        /* the attitude's own phase error (noise, a magnetometer bias at the spin phase of the
         * sample) turned out about S: the window's fitted phase instead */
        rot_about(l_r[i], in->s_ref, (double)s->a2.g_att[i]);
        /* brought to now along the precession (rate at the current position) */
        if (in->pos_valid && (ts_tos_gg_k(c) != 0.0)) {
            ts_time_us_t age_us = t_us - s->a2.t_att_us[i];
            (void)ts_tos_l0_precess(l_r[i], in->r_eci_km, ts_tos_gg_k(c), ts_tos_spin_rate(s),
                                    (double)age_us * 1e-6);
        }
        ts_v3_add(sum, sum, l_r[i]);
    }
    double sl = ts_tos_alg2_l_sigma(&s->a2, fit, s->a2.t_att_us, n, c->cond_limit);
    if (ts_v3_unit(l0, sum) != TS_OK || !(sl > 0.0)) {
        s->l0_refused++;
        return;
    }
    /* the window's own phase error turns its attitudes about S, which moves L0 normal to the
     * S-L plane by it x sin(S, L): back in Algorithm II that is the same phase error again */
    double sxl[3];
    ts_v3_cross(sxl, in->s_ref, l0);
    double pe = s->win_sigma_rad * ts_v3_norm(sxl);
    double var = sl * sl + scatter_var((const double(*)[4])l_r, n, l0) + pe * pe;
    double w_new = 1.0 / var;
    double w = s->l0_known ? fmin(s->l0_weight, L0_WEIGHT_CAP * w_new) : 0.0;
    for (size_t k = 0; k < 3u; k++) {
        sum[k] = (w * s->l0_ref[k]) + (w_new * l0[k]);
    }
    if (ts_v3_unit(l0, sum) != TS_OK) {
        return;
    }
    ts_v3_copy(s->l0_ref, l0);
    s->l0_weight = w + w_new;
    s->l0_sigma_rad = sqrt((1.0 / s->l0_weight) + (L0_FLOOR_RAD * L0_FLOOR_RAD));
    s->l0_known = true;
}
