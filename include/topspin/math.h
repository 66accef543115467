/* Topspin math core: 3-vectors, 3x3 matrices, quaternions, TRIAD, angles, small least squares.
 *
 * Conventions (documented once, used everywhere):
 * - Vectors are double[3]; 3x3 matrices are ts_m3_t (a struct, so that const works in C11),
 *   row-major: a.m[row][col].
 * - A DCM named A_b_a maps components of a vector from frame a to frame b:  v_b = A_b_a v_a
 *   (passive / frame transformation). Composition: A_c_a = A_c_b A_b_a.
 * - Quaternions are double[4], SCALAR FIRST: q = [q0 q1 q2 q3] = [cos(phi/2), e sin(phi/2)],
 *   Hamilton product (i*j = k). q_b_a is the attitude of frame b relative to frame a: the active
 *   rotation by phi about e (in a) that carries the a-axes onto the b-axes. Its DCM is the
 *   passive matrix A_b_a = ts_quat_to_dcm(q_b_a), v_b = A_b_a v_a.
 *   Compose with ts_quat_compose(q_c_b, q_b_a) -> q_c_a (so that A_c_a = A_c_b A_b_a); the
 *   Hamilton product order inside is q_b_a (x) q_c_b and callers never need to know it.
 *   Kinematics: dq_b_a/dt = 0.5 q_b_a (x) [0, w_b], w_b = rate of b relative to a in b axes.
 *   Quaternions returned by this module have q0 >= 0.
 * - Angles are radians.
 * All functions are pure: no state, no heap, no recursion. Outputs may alias inputs unless noted.
 */
#ifndef TOPSPIN_MATH_H
#define TOPSPIN_MATH_H

#include <stdbool.h>
#include <stddef.h>
#include "topspin/status.h"

#define TS_PI 3.14159265358979323846
#define TS_TWO_PI 6.28318530717958647692
#define TS_DEG2RAD (TS_PI / 180.0)
#define TS_RAD2DEG (180.0 / TS_PI)

typedef struct {
    double m[3][3];
} ts_m3_t;

/* ---- 3-vectors ---- */
void ts_v3_set(double out[3], double x, double y, double z);
void ts_v3_copy(double out[3], const double a[3]);
void ts_v3_add(double out[3], const double a[3], const double b[3]);
void ts_v3_sub(double out[3], const double a[3], const double b[3]);
void ts_v3_scale(double out[3], double k, const double a[3]);
void ts_v3_axpy(double out[3], double k, const double x[3], const double y[3]); /* k*x + y */
double ts_v3_dot(const double a[3], const double b[3]);
void ts_v3_cross(double out[3], const double a[3], const double b[3]); /* out may alias */
double ts_v3_norm(const double a[3]);
/* Unit vector of a; TS_ERR_SINGULAR (out untouched) when |a| <= tiny or not finite. */
ts_status_t ts_v3_unit(double out[3], const double a[3]);
bool ts_v3_is_finite(const double a[3]);
/* Angle between a and b in [0, pi], robust near 0 and pi (atan2 of |axb|, a.b). */
double ts_v3_angle(const double a[3], const double b[3]);

/* ---- 3x3 matrices ---- */
void ts_m3_identity(ts_m3_t *m);
void ts_m3_copy(ts_m3_t *out, const ts_m3_t *a);
void ts_m3_transpose(ts_m3_t *out, const ts_m3_t *a);                /* out may alias */
void ts_m3_mul(ts_m3_t *out, const ts_m3_t *a, const ts_m3_t *b);    /* out may alias */
void ts_m3_mul_bt(ts_m3_t *out, const ts_m3_t *a, const ts_m3_t *b); /* a b^T */
void ts_m3_mul_v3(double out[3], const ts_m3_t *m, const double v[3]);
void ts_m3_tmul_v3(double out[3], const ts_m3_t *m, const double v[3]); /* m^T v */
double ts_m3_det(const ts_m3_t *m);
/* Inverse; TS_ERR_SINGULAR when |det| <= 1e-300 relative to the norm cubed. */
ts_status_t ts_m3_inverse(ts_m3_t *out, const ts_m3_t *m);
/* Columns of the matrix built from three column vectors. */
void ts_m3_from_cols(ts_m3_t *out, const double c0[3], const double c1[3], const double c2[3]);
/* Re-orthonormalise a nearly orthogonal matrix (one Newton step of the polar decomposition). */
void ts_m3_orthonormalize(ts_m3_t *out, const ts_m3_t *a);

/* ---- quaternions ---- */
void ts_quat_identity(double q[4]);
void ts_quat_mul_hamilton(double out[4], const double p[4], const double q[4]);
void ts_quat_compose(double q_c_a[4], const double q_c_b[4], const double q_b_a[4]);
void ts_quat_conj(double out[4], const double q[4]); /* inverse of a unit quaternion */
/* Normalise and make q0 >= 0; TS_ERR_SINGULAR when |q| is ~0 or not finite. */
ts_status_t ts_quat_normalize(double out[4], const double q[4]);
void ts_quat_to_dcm(ts_m3_t *A_b_a, const double q_b_a[4]);
/* Shepperd's method: robust for every rotation. The input should be orthonormal. */
void ts_dcm_to_quat(double q_b_a[4], const ts_m3_t *A_b_a);
void ts_quat_from_axis_angle(double q[4], const double axis_unit[3], double angle_rad);
/* Rotation angle of q in [0, pi]. */
double ts_quat_angle(const double q[4]);
/* Angle between two attitudes, [0, pi]. */
double ts_quat_angle_between(const double q1[4], const double q2[4]);
/* Exact propagation over dt for a constant body rate w_b (rad/s): q(t+dt) = q (x) exp(w dt / 2). */
void ts_quat_propagate(double out[4], const double q_b_a[4], const double w_b_radps[3],
                       double dt_s);
/* Vector transform v_b = A(q_b_a) v_a without forming the matrix. */
void ts_quat_rotate_frame(double v_b[3], const double q_b_a[4], const double v_a[3]);

/* ---- TRIAD ---- */
/* Attitude A_b_r from two non-parallel directions measured in body (v1_b, v2_b) and known in the
 * reference frame (v1_r, v2_r). v1 is the more accurate one: it is matched exactly.
 * TS_ERR_SINGULAR when either pair is (nearly) parallel: sin(angle) < 1e-9. */
ts_status_t ts_triad(ts_m3_t *A_b_r, const double v1_b[3], const double v2_b[3],
                     const double v1_r[3], const double v2_r[3]);
/* The orthonormal TRIAD frame W = [t1 t2 t3] (columns) of two directions: t1 = v1,
 * t2 = (v1 x v2)/|v1 x v2|, t3 = t1 x t2. Then A_b_r = W_b W_r^T. */
ts_status_t ts_triad_frame(ts_m3_t *W, const double v1[3], const double v2[3]);

/* ---- angles ---- */
double ts_wrap_pi(double a);     /* to (-pi, pi] */
double ts_wrap_two_pi(double a); /* to [0, 2 pi) */
/* Continuation of an angle sequence: the value congruent to a_new (mod 2 pi) nearest to a_prev. */
double ts_unwrap(double a_prev_unwrapped, double a_new);

/* ---- parabola vertex through three points ---- */
/* Vertex (x_v, y_v) of the parabola through (x0,y0),(x1,y1),(x2,y2). TS_ERR_SINGULAR when the
 * points are collinear or two abscissae coincide. curvature_out (may be NULL) = 2nd derivative. */
ts_status_t ts_parabola_vertex(double x0, double y0, double x1, double y1, double x2, double y2,
                               double *x_v, double *y_v, double *curvature_out);

/* ---- recursive sin/cos generator ---- */
/* Generates sin(theta0 + k dtheta), cos(theta0 + k dtheta) for k = 0,1,2,... by the rotation
 * recursion (two multiplies and adds per step, no libm in the loop). Renormalised every step
 * (first-order correction of the radius) so that the amplitude error stays below 1e-15 per step. */
typedef struct {
    double s, c;   /* current sin, cos */
    double ds, dc; /* sin(dtheta), cos(dtheta) */
} ts_sincos_gen_t;
void ts_sincos_gen_init(ts_sincos_gen_t *g, double theta0, double dtheta);
void ts_sincos_gen_next(ts_sincos_gen_t *g);

/* ---- small dense least squares ---- */
#define TS_LSQ_MAX_N 8
/* Solve the SPD system N x = b (n <= 8) by Cholesky. N is packed row-major n x n (only the lower
 * triangle is read). cond_est (may be NULL) receives (max L_ii / min L_ii)^2, a cheap lower bound
 * of the 2-norm condition number. TS_ERR_RANK when a pivot is <= eps * max diagonal
 * (x left zero); TS_ERR_ILLCOND when cond_est > cond_limit (x still solved). */
ts_status_t ts_cholesky_solve(size_t n, const double *N, const double *b, double *x,
                              double cond_limit, double *cond_est);
/* Least squares min |A x - y| for A m x n (row-major, m >= n, n <= 8) by Householder QR.
 * work must hold m*n + m doubles (caller-owned). Status as ts_cholesky_solve, with the estimate
 * max|R_ii| / min|R_ii|. residual_rms (may be NULL) = |A x - y| / sqrt(m). */
ts_status_t ts_qr_lstsq(size_t m, size_t n, const double *A, const double *y, double *x,
                        double *work, double cond_limit, double *cond_est, double *residual_rms);

#endif
