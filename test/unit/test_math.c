/* Unit tests of the math core against hand-derived values and independent identities. */
#include <stdlib.h>
#include "topspin/math.h"
#include "ts_test.h"

static double urand(void)
{
    return 2.0 * rand() / (double)RAND_MAX - 1.0;
}

static void random_quat(double q[4])
{
    double t[4] = {urand(), urand(), urand(), urand()};
    CU_ASSERT_EQUAL_FATAL(ts_quat_normalize(q, t), TS_OK);
}

static void test_vectors(void)
{
    double a[3] = {1, 2, 3}, b[3] = {4, -5, 6}, c[3];
    ts_v3_cross(c, a, b); /* by hand: (2*6-3*-5, 3*4-1*6, 1*-5-2*4) */
    TS_ASSERT_NEAR(c[0], 27, 0);
    TS_ASSERT_NEAR(c[1], 6, 0);
    TS_ASSERT_NEAR(c[2], -13, 0);
    TS_ASSERT_NEAR(ts_v3_dot(a, b), 12, 0);
    ts_v3_cross(a, a, b); /* aliasing */
    TS_ASSERT_NEAR(a[0], 27, 0);
    double z[3] = {0, 0, 0}, u[3] = {9, 9, 9};
    CU_ASSERT_EQUAL(ts_v3_unit(u, z), TS_ERR_SINGULAR);
    TS_ASSERT_NEAR(u[0], 9, 0); /* untouched */
    double x[3] = {1, 0, 0}, y[3] = {1e-9, 1, 0}, mx[3] = {-1, 1e-12, 0};
    TS_ASSERT_NEAR(ts_v3_angle(x, y), TS_PI / 2 - 1e-9, 1e-15);
    TS_ASSERT_NEAR(ts_v3_angle(x, mx), TS_PI - 1e-12, 1e-15); /* acos would lose this */
}

static void test_matrices(void)
{
    ts_m3_t m = {{{2, 0, 1}, {1, 3, 2}, {1, 1, 1}}}, inv, p;
    /* m[2][2] = 2: det = 2(3*2 - 2*1) - 0 + 1(1*1 - 3*1) = 8 - 2 = 6 by cofactors of row 0 */
    m.m[2][2] = 2;
    TS_ASSERT_NEAR(ts_m3_det(&m), 6.0, 1e-15);
    CU_ASSERT_EQUAL(ts_m3_inverse(&inv, &m), TS_OK);
    ts_m3_mul(&p, &m, &inv);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            TS_ASSERT_NEAR(p.m[i][j], i == j, 1e-14);
    ts_m3_t s = {{{1, 2, 3}, {2, 4, 6}, {0, 1, 1}}};
    CU_ASSERT_EQUAL(ts_m3_inverse(&inv, &s), TS_ERR_SINGULAR);
}

static void test_quat_dcm_hand(void)
{
    /* frame b = frame a turned +90 deg about z: a's x axis is -y in b */
    double z[3] = {0, 0, 1}, q[4], xa[3] = {1, 0, 0}, xb[3];
    ts_quat_from_axis_angle(q, z, TS_PI / 2);
    TS_ASSERT_NEAR(q[0], sqrt(0.5), 1e-15);
    TS_ASSERT_NEAR(q[3], sqrt(0.5), 1e-15);
    ts_quat_rotate_frame(xb, q, xa);
    TS_ASSERT_NEAR(xb[0], 0, 1e-15);
    TS_ASSERT_NEAR(xb[1], -1, 1e-15);
    TS_ASSERT_NEAR(xb[2], 0, 1e-15);
    /* 120 deg about (1,1,1)/sqrt3 permutes axes: x_a -> z_b components... a's x is b's y? */
    double e[3] = {1 / sqrt(3.0), 1 / sqrt(3.0), 1 / sqrt(3.0)};
    ts_m3_t A;
    ts_quat_from_axis_angle(q, e, 2 * TS_PI / 3);
    ts_quat_to_dcm(&A, q);
    /* active rotation maps x->y->z->x, so b's x axis = a's y: row 0 of A_b_a is (0,1,0) */
    TS_ASSERT_NEAR(A.m[0][1], 1, 1e-15);
    TS_ASSERT_NEAR(A.m[1][2], 1, 1e-15);
    TS_ASSERT_NEAR(A.m[2][0], 1, 1e-15);
}

static void test_quat_roundtrip_compose(void)
{
    srand(1);
    for (int k = 0; k < 2000; k++) {
        double q1[4], q2[4], q3[4], back[4];
        random_quat(q1);
        random_quat(q2);
        if (k % 100 == 0) { /* rotations near 180 deg: q0 ~ 0 */
            q1[0] = 1e-9;
            ts_quat_normalize(q1, q1);
        }
        ts_m3_t A1, A2, A3, P;
        ts_quat_to_dcm(&A1, q1);
        ts_dcm_to_quat(back, &A1);
        CU_ASSERT(ts_quat_angle_between(q1, back) < 1e-7);
        /* compose: A(q_c_a) = A(q_c_b) A(q_b_a) with q2 = q_c_b, q1 = q_b_a */
        ts_quat_compose(q3, q2, q1);
        ts_quat_to_dcm(&A2, q2);
        ts_quat_to_dcm(&A3, q3);
        ts_m3_mul(&P, &A2, &A1);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                TS_ASSERT_NEAR(A3.m[i][j], P.m[i][j], 1e-14);
    }
}

static void test_quat_propagate(void)
{
    /* constant rate about an arbitrary axis: equals axis-angle after t */
    double e[3] = {0.48, -0.6, 0.64}, w[3], q[4], qref[4];
    ts_v3_scale(w, 0.3, e);
    ts_quat_identity(q);
    for (int k = 0; k < 1000; k++)
        ts_quat_propagate(q, q, w, 0.01);
    ts_quat_from_axis_angle(qref, e, 0.3 * 10.0);
    CU_ASSERT(ts_quat_angle_between(q, qref) < 1e-12);
    /* kinematics sign: body rate about z makes inertial x drift to -y in body axes */
    double z[3] = {0, 0, 1}, xb[3], xi[3] = {1, 0, 0};
    ts_v3_scale(w, 0.1, z);
    ts_quat_identity(q);
    ts_quat_propagate(q, q, w, 1.0);
    ts_quat_rotate_frame(xb, q, xi);
    TS_ASSERT_NEAR(xb[1], -sin(0.1), 1e-15);
}

static void test_triad(void)
{
    srand(7);
    for (int k = 0; k < 200; k++) {
        double q[4], v1[3] = {urand(), urand(), urand()}, v2[3] = {urand(), urand(), urand()};
        double b1[3], b2[3];
        ts_m3_t A, Aest;
        random_quat(q);
        ts_quat_to_dcm(&A, q);
        ts_m3_mul_v3(b1, &A, v1);
        ts_m3_mul_v3(b2, &A, v2);
        CU_ASSERT_EQUAL(ts_triad(&Aest, b1, b2, v1, v2), TS_OK);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                TS_ASSERT_NEAR(Aest.m[i][j], A.m[i][j], 1e-12);
    }
    double a[3] = {1, 2, 3}, b[3] = {2, 4, 6};
    ts_m3_t A;
    CU_ASSERT_EQUAL(ts_triad(&A, a, b, a, b), TS_ERR_SINGULAR);
}

static void test_angles(void)
{
    TS_ASSERT_NEAR(ts_wrap_pi(3 * TS_PI / 2), -TS_PI / 2, 1e-15);
    TS_ASSERT_NEAR(ts_wrap_pi(-TS_PI), TS_PI, 1e-15);
    TS_ASSERT_NEAR(ts_wrap_two_pi(-0.5), TS_TWO_PI - 0.5, 1e-15);
    TS_ASSERT_NEAR(ts_wrap_two_pi(-1e-300), 0.0, 0);
    /* unwrap a spin at 0.9 rad per sample: recovers the ramp */
    double u = 0.0;
    for (int k = 1; k <= 100; k++) {
        u = ts_unwrap(u, ts_wrap_pi(0.9 * k));
        TS_ASSERT_NEAR(u, 0.9 * k, 1e-12);
    }
}

static void test_parabola(void)
{
    double xv, yv, c;
    /* y = 3 (x - 2)^2 + 5 sampled at 0, 1.5, 4 */
    CU_ASSERT_EQUAL(ts_parabola_vertex(0, 17, 1.5, 5.75, 4, 17, &xv, &yv, &c), TS_OK);
    TS_ASSERT_NEAR(xv, 2, 1e-14);
    TS_ASSERT_NEAR(yv, 5, 1e-13);
    TS_ASSERT_NEAR(c, 6, 1e-13);
    CU_ASSERT_EQUAL(ts_parabola_vertex(0, 0, 1, 1, 2, 2, &xv, &yv, NULL), TS_ERR_SINGULAR);
    CU_ASSERT_EQUAL(ts_parabola_vertex(1, 0, 1, 1, 2, 2, &xv, &yv, NULL), TS_ERR_SINGULAR);
}

static void test_sincos_gen(void)
{
    ts_sincos_gen_t g;
    double th0 = 0.3, d = 2 * TS_PI / 120.0 * 5.0; /* 120 s spin sampled every 5 s */
    ts_sincos_gen_init(&g, th0, d);
    double err = 0.0;
    for (int k = 0; k < 100000; k++) {
        err = fmax(err, fabs(g.s - sin(th0 + k * d)) + fabs(g.c - cos(th0 + k * d)));
        ts_sincos_gen_next(&g);
    }
    CU_ASSERT(err < 1e-9);
}

static void test_cholesky(void)
{
    /* N = Hilbert(4) + I (SPD); b = N * [1 -2 3 0.5] */
    double N[16], b[4], x[4], xt[4] = {1, -2, 3, 0.5}, cond;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            N[i * 4 + j] = 1.0 / (i + j + 1) + (i == j);
    for (int i = 0; i < 4; i++) {
        b[i] = 0;
        for (int j = 0; j < 4; j++)
            b[i] += N[i * 4 + j] * xt[j];
    }
    CU_ASSERT_EQUAL(ts_cholesky_solve(4, N, b, x, 1e6, &cond), TS_OK);
    for (int i = 0; i < 4; i++)
        TS_ASSERT_NEAR(x[i], xt[i], 1e-13);
    CU_ASSERT(cond >= 1.0 && cond < 10.0);
    /* rank deficient: two equal rows/cols */
    double S[9] = {1, 1, 0, 1, 1, 0, 0, 0, 1}, bs[3] = {1, 1, 1};
    CU_ASSERT_EQUAL(ts_cholesky_solve(3, S, bs, x, 0, NULL), TS_ERR_RANK);
    CU_ASSERT(isfinite(x[0]) && x[0] == 0.0);
    /* ill-conditioned but solvable */
    double I2[4] = {1, 0, 0, 1e-8}, b2[2] = {1, 1e-8};
    CU_ASSERT_EQUAL(ts_cholesky_solve(2, I2, b2, x, 1e6, &cond), TS_ERR_ILLCOND);
    TS_ASSERT_NEAR(x[1], 1.0, 1e-12);
    CU_ASSERT_EQUAL(ts_cholesky_solve(9, N, b, x, 0, NULL), TS_ERR_ARG);
}

static void test_qr(void)
{
    /* fit y = 2 - 3 t + 0.5 t^2 exactly from 20 samples */
    enum { M = 20, NN = 3 };
    double A[M * NN], y[M], x[NN], work[M * NN + M], cond, rms;
    for (int i = 0; i < M; i++) {
        double t = -1.0 + 0.1 * i;
        A[i * NN + 0] = 1;
        A[i * NN + 1] = t;
        A[i * NN + 2] = t * t;
        y[i] = 2 - 3 * t + 0.5 * t * t;
    }
    CU_ASSERT_EQUAL(ts_qr_lstsq(M, NN, A, y, x, work, 1e8, &cond, &rms), TS_OK);
    TS_ASSERT_NEAR(x[0], 2, 1e-13);
    TS_ASSERT_NEAR(x[1], -3, 1e-13);
    TS_ASSERT_NEAR(x[2], 0.5, 1e-13);
    TS_ASSERT_NEAR(rms, 0, 1e-13);
    /* residual: alternating +/-0.1 on a constant fit gives mean 2, rms 0.1 */
    double A1[M], y1[M], x1, w1[2 * M];
    for (int i = 0; i < M; i++) {
        A1[i] = 1;
        y1[i] = 2 + ((i % 2) ? 0.1 : -0.1);
    }
    CU_ASSERT_EQUAL(ts_qr_lstsq(M, 1, A1, y1, &x1, w1, 0, NULL, &rms), TS_OK);
    TS_ASSERT_NEAR(x1, 2, 1e-14);
    TS_ASSERT_NEAR(rms, 0.1, 1e-14);
    /* dependent columns */
    for (int i = 0; i < M; i++)
        A[i * NN + 2] = 2 * A[i * NN + 1];
    CU_ASSERT_EQUAL(ts_qr_lstsq(M, NN, A, y, x, work, 0, NULL, NULL), TS_ERR_RANK);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"vectors", test_vectors},
        {"matrices", test_matrices},
        {"quaternion and DCM by hand", test_quat_dcm_hand},
        {"quaternion round trip and composition", test_quat_roundtrip_compose},
        {"quaternion propagation", test_quat_propagate},
        {"TRIAD", test_triad},
        {"angle wrap and unwrap", test_angles},
        {"parabola vertex", test_parabola},
        {"recursive sin/cos", test_sincos_gen},
        {"Cholesky", test_cholesky},
        {"Householder QR", test_qr},
    };
    return TS_RUN_SUITE("math", cases);
}
