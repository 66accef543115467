/* Shuster's direction-and-angle attitude (seed 002 L650, digest s7) and the att part (issue 18).
 * Every equation number below is Shuster's; his skew matrix [[v]] is -[v x] (see scdad.h). */
#include <math.h>
#include <string.h>
#include "topspin/scdad.h"

static bool unit_ok(const double v[3])
{
    return ts_v3_is_finite(v) && fabs(ts_v3_norm(v) - 1.0) <= 1e-6;
}

void ts_scdad_skew(ts_m3_t *out, const double v[3])
{
    ts_m3_t m = {{{0.0, v[2], -v[1]}, {-v[2], 0.0, v[0]}, {v[1], -v[0], 0.0}}}; /* eq (4) */
    *out = m;
}

void ts_scdad_rot(ts_m3_t *R, const double n[3], double theta)
{
    const double c = cos(theta), s = sin(theta);
    ts_m3_t k;
    ts_scdad_skew(&k, n);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            R->m[i][j] = (i == j ? c : 0.0) + (1.0 - c) * n[i] * n[j] + s * k.m[i][j]; /* eq (3) */
        }
    }
}

void ts_scdad_a0(ts_m3_t *A0, const double w1[3], const double v1[3])
{
    double u[3];
    const double c = ts_v3_dot(w1, v1);
    ts_v3_cross(u, w1, v1);
    if (1.0 + c < 1e-9) { /* W1 = -V1: any axis normal to W1, theta0 = pi (after eq 27) */
        const double e[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        int k = 0;
        for (int i = 1; i < 3; i++) {
            if (fabs(w1[i]) < fabs(w1[k])) {
                k = i;
            }
        }
        double n[3];
        ts_v3_cross(n, w1, e[k]);
        (void)ts_v3_unit(n, n);
        ts_scdad_rot(A0, n, TS_PI);
        return;
    }
    ts_m3_t k;
    ts_scdad_skew(&k, u);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) { /* eq (27) */
            A0->m[i][j] = (i == j ? c : 0.0) + u[i] * u[j] / (1.0 + c) + k.m[i][j];
        }
    }
}

ts_status_t ts_scdad_shuster(const double w1[3], const double v1[3], const double v2[3],
                             const double s2[3], double d, double theta[2], ts_m3_t A[2],
                             double *B_out)
{
    if (!w1 || !v1 || !v2 || !s2 || !theta || !A || !unit_ok(w1) || !unit_ok(v1) || !unit_ok(v2) ||
        !unit_ok(s2) || !isfinite(d) || fabs(d) > 1.0) {
        return TS_ERR_ARG;
    }
    ts_m3_t A0;
    ts_scdad_a0(&A0, w1, v1);
    double w3[3], u1[3], u2[3], sx[3];
    ts_m3_mul_v3(w3, &A0, v2); /* W3 = A0 V2 */
    ts_v3_cross(u1, w1, w3);
    ts_v3_cross(u2, w1, u1);
    ts_v3_cross(sx, s2, w1);
    const double C = ts_v3_dot(s2, u2), S = ts_v3_dot(s2, u1);    /* eq (31) */
    const double B = ts_v3_norm(sx) * ts_v3_norm(u1);             /* eq (32) */
    const double rhs = ts_v3_dot(s2, w1) * ts_v3_dot(w1, w3) - d; /* eq (34) */
    if (B_out != NULL) {
        *B_out = B;
    }
    if (B < 1e-9) {
        return TS_ERR_SINGULAR;
    }
    double ratio = rhs / B;
    if (fabs(ratio) > 1.0 + 1e-12) { /* eq (35) fails */
        return TS_ERR_RANGE;
    }
    ratio = ratio > 1.0 ? 1.0 : (ratio < -1.0 ? -1.0 : ratio);
    const double beta = atan2(S, C), alpha = acos(ratio); /* eqs (33), (36) */
    theta[0] = ts_wrap_pi(beta + alpha);
    theta[1] = ts_wrap_pi(beta - alpha);
    for (int k = 0; k < 2; k++) {
        ts_m3_t R;
        ts_scdad_rot(&R, w1, theta[k]);
        ts_m3_mul(&A[k], &R, &A0); /* eq (9) */
    }
    return TS_OK;
}

/* (45): W1 . (W2 x S2); g = W2 x S2. */
static double cov_g(double g[3], const ts_m3_t *A, const double w1[3], const double v2[3],
                    const double s2[3])
{
    double w2[3];
    ts_m3_mul_v3(w2, A, v2);
    ts_v3_cross(g, w2, s2);
    return ts_v3_dot(w1, g);
}

static ts_status_t cov_finish(ts_m3_t *P, ts_m3_t *M, const double g[3], double sigma_d)
{
    const double wd = 1.0 / (sigma_d * sigma_d);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            M->m[i][j] += g[i] * g[j] * wd;
        }
    }
    return ts_m3_inverse(P, M) == TS_OK ? TS_OK : TS_ERR_SINGULAR;
}

ts_status_t ts_scdad_shuster_cov(ts_m3_t *P, const ts_m3_t *A, const double w1[3],
                                 const double v2[3], const double s2[3], double sigma1_rad,
                                 double sigma_d)
{
    if (!P || !A || !w1 || !v2 || !s2 || !(sigma1_rad > 0.0) || !(sigma_d > 0.0)) {
        return TS_ERR_ARG;
    }
    double g[3];
    if (fabs(cov_g(g, A, w1, v2, s2)) < 1e-9) {
        return TS_ERR_SINGULAR;
    }
    ts_m3_t M;
    const double w = 1.0 / (sigma1_rad * sigma1_rad);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            M.m[i][j] = ((i == j ? 1.0 : 0.0) - w1[i] * w1[j]) * w; /* eq (42) */
        }
    }
    return cov_finish(P, &M, g, sigma_d);
}

ts_status_t ts_scdad_shuster_cov_general(ts_m3_t *P, const ts_m3_t *A, const double w1[3],
                                         const ts_m3_t *P_w1, const double v2[3],
                                         const double s2[3], double sigma_d)
{
    if (!P || !A || !w1 || !P_w1 || !v2 || !s2 || !(sigma_d > 0.0)) {
        return TS_ERR_ARG;
    }
    double g[3];
    if (fabs(cov_g(g, A, w1, v2, s2)) < 1e-9) {
        return TS_ERR_SINGULAR;
    }
    /* P# = (P_w1 + W1 W1^T)^-1 - W1 W1^T: the pseudo-inverse when P_w1 W1 = 0 */
    ts_m3_t Q, Qi, K, T, M;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            Q.m[i][j] = P_w1->m[i][j] + w1[i] * w1[j];
        }
    }
    if (ts_m3_inverse(&Qi, &Q) != TS_OK) {
        return TS_ERR_SINGULAR;
    }
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            Qi.m[i][j] -= w1[i] * w1[j];
        }
    }
    ts_scdad_skew(&K, w1);
    ts_m3_mul(&T, &Qi, &K);
    ts_m3_t Kt;
    ts_m3_transpose(&Kt, &K);
    ts_m3_mul(&M, &Kt, &T); /* eq (54) */
    return cov_finish(P, &M, g, sigma_d);
}

ts_status_t ts_scdad_direct(const double w1[3], const double v1[3], const double v2[3],
                            const double s2[3], double d, double w2[2][3])
{
    if (!w1 || !v1 || !v2 || !s2 || !w2 || !unit_ok(w1) || !unit_ok(v1) || !unit_ok(v2) ||
        !unit_ok(s2) || !isfinite(d) || fabs(d) > 1.0) {
        return TS_ERR_ARG;
    }
    double x[3];
    ts_v3_cross(x, w1, s2);
    const double n2 = ts_v3_dot(x, x);
    if (n2 < 1e-12) {
        return TS_ERR_SINGULAR;
    }
    const double k = ts_v3_dot(w1, s2), vv = ts_v3_dot(v1, v2);
    const double a = (vv - k * d) / n2, b = (d - k * vv) / n2;  /* eqs (65), (66) */
    const double q = (d * d - 2.0 * d * vv * k + vv * vv) / n2; /* eq (68) */
    if (1.0 - q < -1e-12) {
        return TS_ERR_RANGE;
    }
    const double c = sqrt(fmax(0.0, 1.0 - q)), xn = sqrt(n2); /* eq (67) */
    for (int r = 0; r < 2; r++) {
        for (int i = 0; i < 3; i++) {
            w2[r][i] = a * w1[i] + b * s2[i] + (r == 0 ? c : -c) * x[i] / xn;
        }
    }
    return TS_OK;
}

void ts_scdad_att_config_default(ts_scdad_att_config_t *c)
{
    if (!c) {
        return;
    }
    c->sun_b_guard_rad = 20.0 * TS_DEG2RAD;
    c->coplanar_min = 0.05;
    c->sigma_dir_rad = 0.5 * TS_DEG2RAD;
    c->sigma_cos = 0.3 * TS_DEG2RAD;
    c->ambig_margin_rad = 2.0 * TS_DEG2RAD;
}

static bool att_config_ok(const ts_scdad_att_config_t *c)
{
    return c && c->sun_b_guard_rad >= 0.0 && c->sun_b_guard_rad < 0.5 * TS_PI &&
           c->coplanar_min >= 0.0 && c->coplanar_min < 1.0 && c->sigma_dir_rad > 0.0 &&
           c->sigma_cos > 0.0 && c->ambig_margin_rad >= 0.0 && isfinite(c->ambig_margin_rad);
}

ts_status_t ts_scdad_att_init(ts_scdad_att_state_t *s, const ts_scdad_att_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    if (!att_config_ok(c)) {
        return TS_ERR_RANGE;
    }
    ts_scdad_att_reset(s);
    return TS_OK;
}

void ts_scdad_att_reset(ts_scdad_att_state_t *s)
{
    if (s != NULL) {
        (void)memset(s, 0, sizeof *s);
    }
}

ts_status_t ts_scdad_att_step(ts_scdad_att_state_t *s, const ts_scdad_att_config_t *c,
                              ts_time_us_t t_us, const ts_scdad_att_input_t *in,
                              ts_scdad_att_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    (void)memset(out, 0, sizeof *out);
    out->chosen = -1;
    if (!att_config_ok(c)) {
        return out->status = TS_ERR_RANGE;
    }
    if (!unit_ok(in->w1_b) || !unit_ok(in->v1_r) || !unit_ok(in->v2_r) || !unit_ok(in->s2_b) ||
        !isfinite(in->d) || fabs(in->d) > 1.0 || (in->have_prior && !unit_ok(in->prior_axis_r))) {
        return out->status = TS_ERR_INVALID_INPUT;
    }
    out->sun_b_angle_rad = ts_v3_angle(in->v1_r, in->v2_r);
    if (out->sun_b_angle_rad < c->sun_b_guard_rad ||
        out->sun_b_angle_rad > TS_PI - c->sun_b_guard_rad) {
        return out->status = TS_ERR_SINGULAR;
    }
    ts_status_t st =
        ts_scdad_shuster(in->w1_b, in->v1_r, in->v2_r, in->s2_b, in->d, out->theta_rad, out->A, 0);
    if (st != TS_OK) {
        return out->status = st;
    }
    out->n_solutions = 2;
    for (int k = 0; k < 2; k++) {
        ts_m3_tmul_v3(out->axis_r[k], &out->A[k], in->s2_b);
    }
    out->sep_rad = ts_v3_angle(out->axis_r[0], out->axis_r[1]);
    double g[3];
    out->coplanarity = fabs(cov_g(g, &out->A[0], in->w1_b, in->v2_r, in->s2_b));
    if (out->coplanarity < c->coplanar_min) {
        return out->status = TS_ERR_SINGULAR; /* Sun, field and spin axis nearly coplanar */
    }
    const double *prior = in->have_prior ? in->prior_axis_r : (s->have_axis ? s->axis_r : NULL);
    if (!prior) {
        return out->status = TS_ERR_STATE;
    }
    const double d0 = ts_v3_angle(out->axis_r[0], prior), d1 = ts_v3_angle(out->axis_r[1], prior);
    if (fabs(d0 - d1) < c->ambig_margin_rad) {
        return out->status = TS_ERR_STATE;
    }
    int k = 1;
    if (d0 <= d1) {
        k = 0;
    }
    st = ts_scdad_shuster_cov(&out->P, &out->A[k], in->w1_b, in->v2_r, in->s2_b, c->sigma_dir_rad,
                              c->sigma_cos);
    if (st != TS_OK) {
        return out->status = st;
    }
    out->chosen = (int8_t)k;
    ts_m3_t Sx, T, Pa;
    ts_scdad_skew(&Sx, in->s2_b);
    ts_m3_mul(&T, &Sx, &out->P);
    ts_m3_mul_bt(&Pa, &T, &Sx); /* covariance of xi x S2 */
    out->sigma_axis_rad = sqrt(fmax(0.0, Pa.m[0][0] + Pa.m[1][1] + Pa.m[2][2]));
    ts_v3_copy(s->axis_r, out->axis_r[k]);
    s->have_axis = true;
    s->t_axis_us = t_us;
    return out->status = TS_OK;
}
