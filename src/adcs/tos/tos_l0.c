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
    double cp = cos(phi), sp = sin(phi);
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

/* L0 = M^T L_m (paper, Algorithm II) from the attitudes kept during an Algorithm I window. */
void ts_tos_update_l0(ts_tos_state_t *s, const ts_tos_config_t *c, const ts_tos_alg2_fit_t *fit,
                      ts_time_us_t t_us, const ts_tos_input_t *in)
{
    double sum[3] = {0, 0, 0}, l_b[3], l_r[3], l0[3];
    ts_m3_t M;
    for (size_t i = 0; i < s->a2.n_att; i++) {
        ts_tos_alg2_l_body(fit, s->a2.t_att_us[i], l_b);
        ts_quat_to_dcm(&M, s->a2.q_att[i]);
        ts_m3_tmul_v3(l_r, &M, l_b);
        /* brought to now along the precession (rate at the current position) */
        if (in->pos_valid && ts_tos_gg_k(c) != 0.0) {
            (void)ts_tos_l0_precess(l_r, in->r_eci_km, ts_tos_gg_k(c), ts_tos_spin_rate(s),
                                    (double)(t_us - s->a2.t_att_us[i]) * 1e-6);
        }
        ts_v3_add(sum, sum, l_r);
    }
    if (s->a2.n_att == 0u || ts_v3_unit(l0, sum) != TS_OK) {
        return;
    }
    double w = s->l0_known ? s->l0_weight : 0.0;
    for (size_t k = 0; k < 3u; k++) {
        sum[k] = w * s->l0_ref[k] + l0[k];
    }
    if (ts_v3_unit(l0, sum) != TS_OK) {
        return;
    }
    ts_v3_copy(s->l0_ref, l0);
    s->l0_weight = fmin(w + 1.0, L0_WEIGHT_CAP);
    s->l0_known = true;
}
