/* Unit tests of the SCD spin-axis attitude module (issue 18), part 1: Shuster's direction-and-
 * angle attitude. Expected values come from the digest's independently derived test vector
 * (seed002-digest s7(d): A_true = R(unit(0.3,-0.5,0.8), 40 deg) by eq (3), theta = -30.2188 deg
 * and the false solution -284.9465 deg, 105.27 deg away) and from direct construction of the
 * truth, never from the code under test. */
#include <math.h>
#include <string.h>
#include "topspin/scdad.h"
#include "ts_test.h"

#define DEG (TS_PI / 180.0)

static const double V1[3] = {0.240772, 0.842701, -0.481543};
static const double V2[3] = {0.501104, -0.200441, 0.841854};
static const double S2[3] = {0.0, 0.0, 1.0};
static const double A_TRUE[3][3] = {{0.787530, 0.483641, 0.381952},
                                    {-0.555260, 0.825727, 0.099302},
                                    {-0.267362, -0.290286, 0.918832}};

static void unit3(double out[3], const double in[3])
{
    CU_ASSERT_EQUAL_FATAL(ts_v3_unit(out, in), TS_OK);
}

/* The digest's inputs re-normalised (printed to 6 digits), W1 = A V1 and d = S2 . A V2 from the
 * truth built here by eq (3) written out by hand (not with ts_scdad_rot). */
static void digest_inputs(double v1[3], double v2[3], double w1[3], double *d, ts_m3_t *A)
{
    const double n0[3] = {0.3, -0.5, 0.8};
    double n[3];
    unit3(n, n0);
    const double c = cos(40.0 * DEG), s = sin(40.0 * DEG);
    /* passive rotation: A = c I + (1 - c) n n^T - s [n x] */
    const double nx[3][3] = {{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            A->m[i][j] = (i == j ? c : 0.0) + (1.0 - c) * n[i] * n[j] - s * nx[i][j];
    unit3(v1, V1);
    unit3(v2, V2);
    double w2[3];
    ts_m3_mul_v3(w1, A, v1);
    ts_m3_mul_v3(w2, A, v2);
    *d = w2[2];
}

static double dcm_angle(const ts_m3_t *A, const ts_m3_t *B)
{
    ts_m3_t E;
    ts_m3_mul_bt(&E, A, B);
    const double tr = E.m[0][0] + E.m[1][1] + E.m[2][2];
    return acos(fmax(-1.0, fmin(1.0, 0.5 * (tr - 1.0))));
}

static void test_truth_matches_digest(void)
{
    double v1[3], v2[3], w1[3], d;
    ts_m3_t A;
    digest_inputs(v1, v2, w1, &d, &A);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            TS_ASSERT_NEAR(A.m[i][j], A_TRUE[i][j], 2e-6);
    TS_ASSERT_NEAR(w1[0], 0.413254, 2e-6);
    TS_ASSERT_NEAR(w1[1], 0.514332, 2e-6);
    TS_ASSERT_NEAR(w1[2], -0.751455, 2e-6);
    TS_ASSERT_NEAR(d, 0.697732, 2e-6);
}

/* The sign trap: Shuster's [[v]] x = -v x x, and eq (3) with it is the transpose of the rotation
 * built with the usual [v x]; with [v x] the true attitude is NOT recovered. */
static void test_sign_trap(void)
{
    const double v[3] = {0.3, -1.2, 2.0}, x[3] = {-0.7, 0.4, 1.1};
    ts_m3_t K;
    ts_scdad_skew(&K, v);
    double kx[3], vx[3];
    ts_m3_mul_v3(kx, &K, x);
    ts_v3_cross(vx, v, x);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(kx[i], -vx[i], 1e-15);
    /* eq (3) about z by +30 deg is the passive matrix: the frame turns, vectors appear at -30 */
    const double z[3] = {0, 0, 1}, ex[3] = {1, 0, 0};
    ts_m3_t R;
    ts_scdad_rot(&R, z, 30.0 * DEG);
    double r[3];
    ts_m3_mul_v3(r, &R, ex);
    TS_ASSERT_NEAR(r[0], cos(30.0 * DEG), 1e-15);
    TS_ASSERT_NEAR(r[1], -sin(30.0 * DEG), 1e-15);
    /* the trap itself: eq (3) with the usual [v x] is R^T; the solution theta of (36) composed
     * with it violates S2 . A V2 = d */
    double v1[3], v2[3], w1[3], d, th[2];
    ts_m3_t At, As[2], A0, Rw, Awrong;
    digest_inputs(v1, v2, w1, &d, &At);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_shuster(w1, v1, v2, S2, d, th, As, NULL), TS_OK);
    ts_scdad_a0(&A0, w1, v1);
    ts_scdad_rot(&Rw, w1, th[0]);
    ts_m3_transpose(&Rw, &Rw); /* = cos I + (1 - cos) n n^T + sin [n x] */
    ts_m3_mul(&Awrong, &Rw, &A0);
    double w2[3];
    ts_m3_mul_v3(w2, &Awrong, v2);
    const double err0 = fabs(w2[2] - d);
    ts_scdad_rot(&Rw, w1, th[1]);
    ts_m3_transpose(&Rw, &Rw);
    ts_m3_mul(&Awrong, &Rw, &A0);
    ts_m3_mul_v3(w2, &Awrong, v2);
    CU_ASSERT(err0 > 0.05 && fabs(w2[2] - d) > 0.05);
}

static void test_digest_vector(void)
{
    double v1[3], v2[3], w1[3], d, th[2], B = 0.0;
    ts_m3_t At, A[2], A0;
    digest_inputs(v1, v2, w1, &d, &At);
    ts_scdad_a0(&A0, w1, v1);
    double a0v1[3];
    ts_m3_mul_v3(a0v1, &A0, v1);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(a0v1[i], w1[i], 1e-15);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_shuster(w1, v1, v2, S2, d, th, A, &B), TS_OK);
    TS_ASSERT_NEAR(B, 0.587987, 2e-6);
    const double t_true = -30.2188 * DEG, t_false = ts_wrap_pi(-284.9465 * DEG);
    const int kt = fabs(ts_wrap_pi(th[0] - t_true)) < fabs(ts_wrap_pi(th[1] - t_true)) ? 0 : 1;
    TS_ASSERT_NEAR(ts_wrap_pi(th[kt] - t_true), 0.0, 1e-4 * DEG);
    TS_ASSERT_NEAR(ts_wrap_pi(th[1 - kt] - t_false), 0.0, 1e-4 * DEG);
    TS_ASSERT_NEAR(dcm_angle(&A[kt], &At), 0.0, 1e-7);
    TS_ASSERT_NEAR(dcm_angle(&A[1 - kt], &At) / DEG, 105.27, 0.005);
    for (int k = 0; k < 2; k++) { /* both satisfy eq (1) exactly */
        double w[3], w2[3];
        ts_m3_mul_v3(w, &A[k], v1);
        ts_m3_mul_v3(w2, &A[k], v2);
        for (int i = 0; i < 3; i++)
            TS_ASSERT_NEAR(w[i], w1[i], 1e-12);
        TS_ASSERT_NEAR(w2[2], d, 1e-12);
    }
}

static void test_direct_method_against_36(void)
{
    double v1[3], v2[3], w1[3], d, th[2], w2d[2][3];
    ts_m3_t At, A[2];
    digest_inputs(v1, v2, w1, &d, &At);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_direct(w1, v1, v2, S2, d, w2d), TS_OK);
    /* digest: c = + gives the true A V2 = (0.619240, -0.360155, 0.697732) */
    TS_ASSERT_NEAR(w2d[0][0], 0.619240, 3e-6);
    TS_ASSERT_NEAR(w2d[0][1], -0.360155, 3e-6);
    TS_ASSERT_NEAR(w2d[0][2], 0.697732, 3e-6);
    TS_ASSERT_NEAR(w2d[1][0], -0.485075, 3e-6);
    TS_ASSERT_NEAR(w2d[1][1], 0.527136, 3e-6);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_shuster(w1, v1, v2, S2, d, th, A, NULL), TS_OK);
    for (int k = 0; k < 2; k++) { /* each eq (36) solution's A V2 is one of the direct roots */
        double w2[3];
        ts_m3_mul_v3(w2, &A[k], v2);
        double e0 = 0.0, e1 = 0.0;
        for (int i = 0; i < 3; i++) {
            e0 = fmax(e0, fabs(w2[i] - w2d[0][i]));
            e1 = fmax(e1, fabs(w2[i] - w2d[1][i]));
        }
        CU_ASSERT(fmin(e0, e1) < 1e-12);
        CU_ASSERT(fmax(e0, e1) > 0.1);
        /* TRIAD on (V1, V2) <-> (W1, W2) reproduces the same attitude */
        ts_m3_t At2;
        CU_ASSERT_EQUAL(ts_triad(&At2, w1, e0 < e1 ? w2d[0] : w2d[1], v1, v2), TS_OK);
        TS_ASSERT_NEAR(dcm_angle(&At2, &A[k]), 0.0, 1e-7);
    }
}

static void test_refusals(void)
{
    double v1[3], v2[3], w1[3], d, th[2] = {7, 7}, w2d[2][3];
    ts_m3_t At, A[2];
    digest_inputs(v1, v2, w1, &d, &At);
    /* (35) fails: an angle no attitude can produce. S2.W1 = -0.751, so cos(S2, W2) is confined
     * to cos(a +- b) with a = angle(S2, W1), b = angle(V1, V2); d = 1 is outside */
    CU_ASSERT_EQUAL(ts_scdad_shuster(w1, v1, v2, S2, 1.0, th, A, NULL), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(th[0], 7.0);
    CU_ASSERT_EQUAL(ts_scdad_direct(w1, v1, v2, S2, 1.0, w2d), TS_ERR_RANGE);
    /* singular: S2 along W1 */
    CU_ASSERT_EQUAL(ts_scdad_shuster(w1, v1, v2, w1, d, th, A, NULL), TS_ERR_SINGULAR);
    CU_ASSERT_EQUAL(ts_scdad_direct(w1, v1, v2, w1, d, w2d), TS_ERR_SINGULAR);
    /* singular: V2 along V1 (W3 = W1) */
    CU_ASSERT_EQUAL(ts_scdad_shuster(w1, v1, v1, S2, d, th, A, NULL), TS_ERR_SINGULAR);
    const double bad[3] = {1, 1, 0};
    CU_ASSERT_EQUAL(ts_scdad_shuster(w1, bad, v2, S2, d, th, A, NULL), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_scdad_shuster(w1, v1, v2, S2, 1.5, th, A, NULL), TS_ERR_ARG);
    /* W1 = -V1 branch of A0 */
    double m[3] = {-v1[0], -v1[1], -v1[2]}, a0v[3];
    ts_m3_t A0;
    ts_scdad_a0(&A0, m, v1);
    ts_m3_mul_v3(a0v, &A0, v1);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(a0v[i], m[i], 1e-12);
    TS_ASSERT_NEAR(ts_m3_det(&A0), 1.0, 1e-12);
}

/* Eq (42) against an independent route: the inverse Fisher information of the measurement model
 * of eq (37), linearised here by finite differences, and eq (54) with P_W1 = s1^2 (I - W1 W1^T). */
static void test_covariance(void)
{
    double v1[3], v2[3], w1[3], d;
    ts_m3_t At, P, Pg, Pw;
    digest_inputs(v1, v2, w1, &d, &At);
    const double s1 = 0.01, sd = 0.005;
    CU_ASSERT_EQUAL_FATAL(ts_scdad_shuster_cov(&P, &At, w1, v2, S2, s1, sd), TS_OK);
    /* information by finite differences of the measurement residuals of eq (37):
     * A(xi) = (I - [xi x]) A; W1 residual and the cosine residual */
    double H[4][3];
    for (int j = 0; j < 3; j++) {
        double xi[3] = {0, 0, 0};
        xi[j] = 1e-7;
        ts_m3_t E = {{{1, xi[2], -xi[1]}, {-xi[2], 1, xi[0]}, {xi[1], -xi[0], 1}}}, Ap;
        ts_m3_mul(&Ap, &E, &At);
        double a1[3], a2[3];
        ts_m3_mul_v3(a1, &Ap, v1);
        ts_m3_mul_v3(a2, &Ap, v2);
        for (int i = 0; i < 3; i++)
            H[i][j] = (a1[i] - w1[i]) / 1e-7 / s1;
        H[3][j] = (a2[2] - d) / 1e-7 / sd;
    }
    ts_m3_t F, Fi;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            F.m[i][j] = 0.0;
            for (int k = 0; k < 4; k++)
                F.m[i][j] += H[k][i] * H[k][j];
        }
    CU_ASSERT_EQUAL_FATAL(ts_m3_inverse(&Fi, &F), TS_OK);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            TS_ASSERT_NEAR(P.m[i][j], Fi.m[i][j], 1e-6 * fabs(Fi.m[i][i]) + 1e-12);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            Pw.m[i][j] = s1 * s1 * ((i == j) - w1[i] * w1[j]);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_shuster_cov_general(&Pg, &At, w1, &Pw, v2, S2, sd), TS_OK);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            TS_ASSERT_NEAR(Pg.m[i][j], P.m[i][j], 1e-9 * fabs(P.m[i][i]));
    /* (45) fails: V2 chosen so that W2 lies in the plane of W1 and S2 */
    double w2p[3], v2p[3];
    for (int i = 0; i < 3; i++)
        w2p[i] = 0.6 * w1[i] + 0.8 * S2[i];
    unit3(w2p, w2p);
    ts_m3_tmul_v3(v2p, &At, w2p);
    CU_ASSERT_EQUAL(ts_scdad_shuster_cov(&P, &At, w1, v2p, S2, s1, sd), TS_ERR_SINGULAR);
}

/* The att part: continuity picks the true solution, refusal on the Sun-B guard, coplanarity, no
 * prior; a refused step keeps the previous good axis. */
static void test_att_part(void)
{
    double v1[3], v2[3], w1[3], d;
    ts_m3_t At;
    digest_inputs(v1, v2, w1, &d, &At);
    double axis_true[3];
    ts_m3_tmul_v3(axis_true, &At, S2);
    ts_scdad_att_config_t c;
    ts_scdad_att_config_default(&c);
    ts_scdad_att_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_scdad_att_init(&s, &c), TS_OK);
    ts_scdad_att_input_t in;
    memset(&in, 0, sizeof in);
    memcpy(in.w1_b, w1, sizeof w1);
    memcpy(in.v1_r, v1, sizeof v1);
    memcpy(in.v2_r, v2, sizeof v2);
    memcpy(in.s2_b, S2, sizeof S2);
    in.d = d;
    ts_scdad_att_output_t out;
    CU_ASSERT_EQUAL(ts_scdad_att_step(&s, &c, 0, &in, &out), TS_ERR_STATE); /* no prior */
    CU_ASSERT_EQUAL(out.n_solutions, 2);
    CU_ASSERT_EQUAL(out.chosen, -1);
    CU_ASSERT(!s.have_axis);
    /* prior 10 deg off the truth, towards nothing in particular */
    double pr[3] = {axis_true[0] + 0.17, axis_true[1] - 0.05, axis_true[2]};
    unit3(in.prior_axis_r, pr);
    in.have_prior = true;
    CU_ASSERT_EQUAL_FATAL(ts_scdad_att_step(&s, &c, 1000, &in, &out), TS_OK);
    CU_ASSERT(out.chosen >= 0);
    const int k = out.chosen;
    TS_ASSERT_NEAR(ts_v3_angle(out.axis_r[k], axis_true), 0.0, 1e-7);
    CU_ASSERT(out.sep_rad > 10.0 * DEG);
    CU_ASSERT(out.sigma_axis_rad > 0.0 && out.sigma_axis_rad < 5.0 * DEG);
    CU_ASSERT(s.have_axis);
    /* continuity with the previous solution, no prior given */
    in.have_prior = false;
    CU_ASSERT_EQUAL(ts_scdad_att_step(&s, &c, 2000, &in, &out), TS_OK);
    TS_ASSERT_NEAR(ts_v3_angle(out.axis_r[out.chosen], axis_true), 0.0, 1e-7);
    /* Sun-B guard: the vector's Sun-B angle is 117 deg (63 deg from anti-parallel): a 64 deg
     * guard refuses, the default 20 deg does not */
    const double sb = ts_v3_angle(v1, v2) / DEG;
    TS_ASSERT_NEAR(sb, 116.97, 0.01);
    ts_scdad_att_config_t g = c;
    g.sun_b_guard_rad = (180.0 - sb + 1.0) * DEG;
    ts_scdad_att_state_t copy = s;
    CU_ASSERT_EQUAL(ts_scdad_att_step(&s, &g, 3000, &in, &out), TS_ERR_SINGULAR);
    CU_ASSERT(memcmp(&s, &copy, sizeof s) == 0);
    g = c;
    g.coplanar_min = 0.99;
    CU_ASSERT_EQUAL(ts_scdad_att_step(&s, &g, 3000, &in, &out), TS_ERR_SINGULAR);
    CU_ASSERT(memcmp(&s, &copy, sizeof s) == 0);
    in.d = 1.0; /* (35) fails */
    CU_ASSERT_EQUAL(ts_scdad_att_step(&s, &c, 3000, &in, &out), TS_ERR_RANGE);
    in.d = NAN;
    CU_ASSERT_EQUAL(ts_scdad_att_step(&s, &c, 3000, &in, &out), TS_ERR_INVALID_INPUT);
    CU_ASSERT(memcmp(&s, &copy, sizeof s) == 0);
    g = c;
    g.sun_b_guard_rad = 2.0;
    CU_ASSERT_EQUAL(ts_scdad_att_init(&s, &g), TS_ERR_RANGE);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"digest s7(d) truth reproduced by hand", test_truth_matches_digest},
        {"sign trap: [[v]] = -[v x], eq (3) passive, [v x] fails", test_sign_trap},
        {"Shuster test vector: true and false (105.27 deg) solutions", test_digest_vector},
        {"direct method (65)-(68) against eq (36) and TRIAD", test_direct_method_against_36},
        {"refusals: (35), singular geometry, bad input", test_refusals},
        {"covariance eq (42) = inverse information; eq (54); (45)", test_covariance},
        {"att part: continuity, guards, state kept", test_att_part},
    };
    return TS_RUN_SUITE("scdad", cases);
}
