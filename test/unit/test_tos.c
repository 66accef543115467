/* Unit tests of the INTERBALL TS estimator (issue 6): the digest's worked vector (seed002-digest
 * s1(h)), hand-derived unwrapping cases, closed runs of Algorithm I on a rigid spin whose TS
 * instants are known in closed form, Algorithm II on a numerically integrated Euler-Poinsot motion
 * (eqs 3-5 checked against the inertia), telecommands and bad input. */
#include <math.h>
#include <string.h>
#include "topspin/exec.h"
#include "topspin/tos.h"
#include "ts_test.h"

#define DEG (TS_PI / 180.0)

/* Rx(a) of the digest (passive): [[1,0,0],[0,c,s],[0,-s,c]]. */
static void rot_x(ts_m3_t *R, double a)
{
    ts_m3_t m = {{{1, 0, 0}, {0, cos(a), sin(a)}, {0, -sin(a), cos(a)}}};
    *R = m;
}

static void unit3(double out[3], double x, double y, double z)
{
    double v[3] = {x, y, z};
    CU_ASSERT_EQUAL_FATAL(ts_v3_unit(out, v), TS_OK);
}

/* Body frame of the digest: X = x_r, Y = unit(N x X), Z = X x Y, rows of A0 (A_body_abs). */
static void digest_frame(ts_m3_t *A0, const double x_r[3], const double n_r[3])
{
    double y[3], z[3];
    ts_v3_cross(y, n_r, x_r);
    CU_ASSERT_EQUAL_FATAL(ts_v3_unit(y, y), TS_OK);
    ts_v3_cross(z, x_r, y);
    for (int k = 0; k < 3; k++) {
        A0->m[0][k] = x_r[k];
        A0->m[1][k] = y[k];
        A0->m[2][k] = z[k];
    }
}

static void test_digest_vector(void)
{
    const double w1 = TS_TWO_PI / 120.0;
    double n[3] = {0, -sin(23.44 * DEG), cos(23.44 * DEG)}, s0[3], h0[3];
    unit3(s0, 0.3, 0.9, 0.39);
    unit3(h0, -0.2, 0.5, -0.84);
    ts_m3_t A0, R, A;
    digest_frame(&A0, s0, n);
    ts_tos_config_t c;
    ts_tos_config_default(&c);
    ts_tos_accum_t acc;
    memset(&acc, 0, sizeof acc);
    ts_tos_accum_open(&acc, 0, 0u, 0.0, c.c_ratio);
    for (int i = 0; i <= 20; i++) { /* every 30 s over 0..600 s */
        double t = 30.0 * i, sm[3], hm[3], g, sn;
        rot_x(&R, w1 * t);
        ts_m3_mul(&A, &R, &A0);
        ts_m3_mul_v3(sm, &A, s0);
        ts_m3_mul_v3(hm, &A, h0);
        CU_ASSERT_EQUAL(ts_tos_gamma(sm, hm, s0, h0, n, &g, &sn, NULL), TS_OK);
        if (i == 0)
            TS_ASSERT_NEAR(g, TS_PI / 2, 1e-12); /* N along +Z at t = 0 by construction */
        if (acc.have_prev)
            g = ts_tos_unwrap_eps(acc.gamma_prev, g, TS_PI / 4); /* the paper's epsilon rule */
        ts_tos_accum_add(&acc, (int64_t)(t * 1e6), g, 1.0, c.c_ratio);
    }
    ts_tos_solution_t sol;
    CU_ASSERT_EQUAL_FATAL(ts_tos_accum_solve(&acc, &c, 600000000, &sol), TS_OK);
    TS_ASSERT_NEAR(sol.x[1], -0.0523599, 1e-7); /* digest: c2 = -w1 */
    TS_ASSERT_NEAR(sol.x[0], TS_PI / 2, 1e-10); /* digest: c1 = pi/2 */
    TS_ASSERT_NEAR(sol.resid_rms_rad, 0.0, 1e-9);
    int64_t t1, t2, t3;
    CU_ASSERT_EQUAL(ts_tos_next_ts(&sol, 0, &t1), TS_OK);
    CU_ASSERT_EQUAL(ts_tos_next_ts(&sol, t1, &t2), TS_OK);
    CU_ASSERT_EQUAL(ts_tos_next_ts(&sol, t2, &t3), TS_OK);
    TS_ASSERT_NEAR((double)t1 * 1e-6, 30.0, 1e-6); /* digest: TS at 30, 150, 270 s */
    TS_ASSERT_NEAR((double)t2 * 1e-6, 150.0, 1e-6);
    TS_ASSERT_NEAR((double)t3 * 1e-6, 270.0, 1e-6);
    /* at t1 the pole in body is (~0, 1, 0) */
    double nb[3];
    rot_x(&R, w1 * 30.0);
    ts_m3_mul(&A, &R, &A0);
    ts_m3_mul_v3(nb, &A, n);
    TS_ASSERT_NEAR(atan2(nb[2], nb[1]), 0.0, 1e-12);
    TS_ASSERT_NEAR(nb[1], sqrt(1 - nb[0] * nb[0]), 1e-12);
}

static void test_literal_eq8_fails(void)
{
    /* the digest: using M = W0 Wm^T (eq 8 as printed) on N gives the wrong slope */
    const double w1 = TS_TWO_PI / 120.0;
    double n[3] = {0, -sin(23.44 * DEG), cos(23.44 * DEG)}, s0[3], h0[3];
    unit3(s0, 0.3, 0.9, 0.39);
    unit3(h0, -0.2, 0.5, -0.84);
    ts_m3_t A0, R, A, M;
    digest_frame(&A0, s0, n);
    double gprev = 0, sum_t = 0, sum_g = 0, sum_tt = 0, sum_tg = 0;
    for (int i = 0; i <= 20; i++) {
        double t = 30.0 * i, sm[3], hm[3], g, sn, nb[3];
        rot_x(&R, w1 * t);
        ts_m3_mul(&A, &R, &A0);
        ts_m3_mul_v3(sm, &A, s0);
        ts_m3_mul_v3(hm, &A, h0);
        CU_ASSERT_EQUAL(ts_tos_gamma(sm, hm, s0, h0, n, &g, &sn, &M), TS_OK);
        ts_m3_tmul_v3(nb, &M, n); /* M^T = W0 Wm^T: the printed eq (8) */
        g = atan2(nb[2], nb[1]);
        if (i > 0)
            g = ts_tos_unwrap_eps(gprev, g, TS_PI / 4);
        gprev = g;
        sum_t += t;
        sum_g += g;
        sum_tt += t * t;
        sum_tg += t * g;
    }
    double slope = (21 * sum_tg - sum_t * sum_g) / (21 * sum_tt - sum_t * sum_t);
    CU_ASSERT(fabs(slope + w1) > 0.05); /* digest: -0.157, not -0.0524 */
}

static void test_unwrap_eps_hand(void)
{
    /* decrement moved into [eps, eps + 2 pi): hand cases with eps = pi/4 */
    TS_ASSERT_NEAR(ts_tos_unwrap_eps(0.0, -1.0, TS_PI / 4), -1.0, 1e-15);
    TS_ASSERT_NEAR(ts_tos_unwrap_eps(0.0, -0.5, TS_PI / 4), -0.5 - TS_TWO_PI, 1e-15);
    TS_ASSERT_NEAR(ts_tos_unwrap_eps(0.0, 3.0, TS_PI / 4), 3.0 - TS_TWO_PI, 1e-15);
    /* -10 -> 2: decrement -12 + 2 pi m in [pi/4, pi/4 + 2 pi) for m = 3 (6.85 rad) */
    TS_ASSERT_NEAR(ts_tos_unwrap_eps(-10.0, 2.0, TS_PI / 4), 2.0 - 6 * TS_PI, 1e-12);
}

/* ---------------------------------------------------------------- closed Algorithm I ---- */
typedef struct {
    double w1, x_r[3], n_r[3], s_r[3], h_r[3];
    ts_m3_t A0;
} rig_t;

static void rig_init(rig_t *r, double period_s, double sun_h_angle_deg)
{
    r->w1 = TS_TWO_PI / period_s;
    ts_v3_set(r->n_r, 0, -sin(23.44 * DEG), cos(23.44 * DEG));
    unit3(r->x_r, 1.0, 0.2, 0.1);
    digest_frame(&r->A0, r->x_r, r->n_r);
    /* Sun 5 deg off the spin axis, field sun_h_angle_deg from the Sun, both built in body(0) */
    double sb[3] = {cos(5 * DEG), sin(5 * DEG), 0}, a = sun_h_angle_deg * DEG;
    double hb[3] = {cos(5 * DEG + a), sin(5 * DEG + a) * 0.6, sin(5 * DEG + a) * 0.8};
    ts_m3_tmul_v3(r->s_r, &r->A0, sb);
    ts_m3_tmul_v3(r->h_r, &r->A0, hb);
}

static void rig_input(const rig_t *r, double t_s, ts_tos_input_t *in)
{
    ts_m3_t R, A;
    memset(in, 0, sizeof *in);
    rot_x(&R, r->w1 * t_s);
    ts_m3_mul(&A, &R, &r->A0);
    in->sun_valid = in->mag_valid = in->ref_valid = in->field_ok = true;
    ts_m3_mul_v3(in->s_body, &A, r->s_r);
    ts_m3_mul_v3(in->b_body_nT, &A, r->h_r);
    ts_v3_scale(in->b_body_nT, 2000.0, in->b_body_nT);
    ts_v3_copy(in->s_ref, r->s_r);
    ts_v3_scale(in->b_ref_nT, 2000.0, r->h_r);
    ts_v3_copy(in->n_ref, r->n_r);
    in->alt_km = 3000.0;
}

/* TS truth of the rig: gamma = pi/2 - w1 t = 0 (mod 2 pi). */
static double rig_phase_err(const rig_t *r, int64_t t_us)
{
    return ts_wrap_pi(TS_PI / 2 - r->w1 * (double)t_us * 1e-6);
}

typedef struct {
    unsigned pulses, doubles;
    double max_err, first_lock_s;
    uint32_t flags_or;
} run_stats_t;

static void run_rig(const rig_t *r, ts_tos_config_t *c, ts_tos_state_t *s, double t0_s, double t1_s,
                    run_stats_t *st, void (*perturb)(double, ts_tos_input_t *))
{
    ts_tos_input_t in;
    ts_tos_output_t out;
    int64_t last_pulse = -1, armed_t = 0;
    bool armed = false;
    for (int64_t t = (int64_t)(t0_s * 1e6); t < (int64_t)(t1_s * 1e6); t += 100000) {
        if (armed && t >= armed_t) { /* the platform timer fired in the last frame */
            st->pulses++;
            if (last_pulse >= 0 && (double)(armed_t - last_pulse) < 0.6e6 * TS_TWO_PI / r->w1)
                st->doubles++;
            st->max_err = fmax(st->max_err, fabs(rig_phase_err(r, armed_t)));
            last_pulse = armed_t;
        }
        rig_input(r, (double)t * 1e-6, &in);
        if (perturb)
            perturb((double)t * 1e-6, &in);
        CU_ASSERT_EQUAL(ts_tos_step(s, c, t, &in, &out), TS_OK);
        st->flags_or |= out.flags;
        if ((out.flags & TS_TOS_F_LOCKED) && st->first_lock_s < 0)
            st->first_lock_s = (double)t * 1e-6;
        armed = out.pulse_armed;
        armed_t = out.pulse_t_us;
        CU_ASSERT(isfinite(out.gamma_rad) && isfinite(out.omega1_radps));
    }
}

static void test_alg1_rigid_spin(void)
{
    rig_t r;
    rig_init(&r, 120.0, 60.0);
    ts_tos_config_t c;
    ts_tos_config_default(&c);
    static ts_tos_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    run_stats_t st = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 0.0, 3600.0, &st, NULL);
    TS_ASSERT_NEAR(st.first_lock_s, 600.0, 0.2); /* the first window closes at 600 s */
    /* pulses from 600 s to 3600 s: one per 120 s spin, none doubled, phase exact */
    CU_ASSERT(st.pulses >= 24 && st.pulses <= 26);
    CU_ASSERT_EQUAL(st.doubles, 0);
    CU_ASSERT(st.max_err < 1e-4);
    TS_ASSERT_NEAR(-s.sol.x[1], r.w1, 1e-9);
    CU_ASSERT_EQUAL(st.flags_or & (TS_TOS_F_AMBIGUOUS | TS_TOS_F_POOR_GEOM | TS_TOS_F_REACQ), 0u);
}

static void test_alg1_paper_30s_and_periods(void)
{
    /* the paper's 30 s step with eps = pi/4 works for periods 30..200 s of the issue, and the
     * ambiguity guard refuses a 60 s step while the rate is only bounded a priori */
    const double periods[] = {30.0, 75.0, 200.0};
    for (size_t k = 0; k < 3; k++) {
        rig_t r;
        rig_init(&r, periods[k], 70.0);
        ts_tos_config_t c;
        ts_tos_config_default(&c);
        c.sample_step_s = 30.0;
        c.eps_rad = TS_PI / 4;
        c.min_samples = 15;
        c.harmonics = 0;
        /* a priori bounds that the 30 s step can resolve: [eps, eps + 2 pi) / 30 s */
        c.omega_min_radps = TS_PI / 4 / 30.0 + 1e-4;
        c.omega_max_radps = (TS_PI / 4 + TS_TWO_PI) / 30.0 - 1e-4;
        static ts_tos_state_t s;
        CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
        run_stats_t st = {0, 0, 0.0, -1.0, 0};
        run_rig(&r, &c, &s, 0.0, 1800.0, &st, NULL);
        CU_ASSERT(s.ever_locked);
        TS_ASSERT_NEAR(-s.sol.x[1], r.w1, 1e-9 * r.w1 + 1e-12);
        CU_ASSERT(st.max_err < 1e-4);
        CU_ASSERT_EQUAL(st.doubles, 0);
    }
    rig_t r;
    rig_init(&r, 120.0, 70.0);
    ts_tos_config_t c;
    ts_tos_config_default(&c);
    c.sample_step_s = 60.0;
    c.min_samples = 10;
    c.window_s = 1200.0;
    static ts_tos_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    run_stats_t st = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 0.0, 2400.0, &st, NULL);
    CU_ASSERT(st.flags_or & TS_TOS_F_AMBIGUOUS);
    CU_ASSERT(!s.ever_locked); /* never a mis-unwrapped (aliased) rate */
    CU_ASSERT_EQUAL(st.pulses, 0);
}

static void dropouts(double t, ts_tos_input_t *in)
{
    long k = lround(t * 10.0);
    if (t > 1500.0 && t < 1500.0 + 3600.0) /* 1 h shadow: no sun */
        in->sun_valid = false;
    if (k % 37 == 0) /* random-ish single invalid samples */
        in->mag_valid = false;
}

static void spikes(double t, ts_tos_input_t *in)
{
    long k = lround(t * 10.0);
    if (k % 53 == 0) { /* a wrong sun vector flagged valid, in 19% of the 1 s samples */
        double bad[3] = {0.6, 0.8, 0.0};
        ts_v3_copy(in->s_body, bad);
    }
}

/* Issue 21: the eclipse ends 76 s before a window boundary and those 76 s carry a rate error of
 * 9.3e-4 (the external stream's); the short window must stay out of the rate/phase history. */
static void rotate_body_x(ts_tos_input_t *in, double angle)
{
    ts_m3_t R;
    double v[3];
    rot_x(&R, angle);
    ts_m3_mul_v3(v, &R, in->s_body);
    ts_v3_copy(in->s_body, v);
    ts_m3_mul_v3(v, &R, in->b_body_nT);
    ts_v3_copy(in->b_body_nT, v);
}

static void short_after_shadow(double t, ts_tos_input_t *in)
{
    if (t > 1500.0 && t < 2324.0)
        in->sun_valid = false;
    else if (t >= 2324.0 && t < 2400.0) /* gamma off by -9.3e-4 w1 (t - 2324 s) */
        rotate_body_x(in, 9.3e-4 * (TS_TWO_PI / 120.0) * (t - 2324.0));
}

static void test_alg1_short_window_kept_out(void)
{
    rig_t r;
    rig_init(&r, 120.0, 60.0);
    ts_tos_config_t c;
    ts_tos_config_default(&c);
    c.phase_floor_rad = 0.0; /* noise-free rig */
    static ts_tos_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    run_stats_t st = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 0.0, 2400.5, &st, short_after_shadow);
    CU_ASSERT(st.flags_or & TS_TOS_F_SHORT);
    CU_ASSERT_EQUAL(s.windows_short, 1u);
    run_stats_t st2 = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 2400.5, 3600.0, &st2, NULL);
    /* drawn through, the short window's rate would carry 4.9e-5 rad/s over ~600 s: 0.03 rad */
    CU_ASSERT(st2.pulses >= 9);
    CU_ASSERT(st2.max_err < 1e-4);
    /* the pre-shadow window (data 1200..1500 s) is referenced at its data, not at 1500 s */
    CU_ASSERT(s.hist_t_us[1] - s.hist_t_us[0] > 0);
}

/* A window whose phase is 0.3 deg off (e.g. a field-model error) is voted out of the line. */
static void bad_window(double t, ts_tos_input_t *in)
{
    if (t >= 3000.0 && t < 3600.0)
        rotate_body_x(in, 0.3 * DEG);
}

static void test_alg1_bad_window_voted_out(void)
{
    rig_t r;
    rig_init(&r, 120.0, 60.0);
    ts_tos_config_t c;
    ts_tos_config_default(&c); /* default 0.02 deg floor: 0.3 deg is 15 sigma */
    static ts_tos_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    run_stats_t st = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 0.0, 3600.5, &st, bad_window);
    CU_ASSERT(s.hist_rejects >= 1u);
    CU_ASSERT(st.flags_or & TS_TOS_F_HIST_REJECT);
    run_stats_t st2 = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 3600.5, 4200.0, &st2, NULL);
    CU_ASSERT(st2.pulses >= 4);
    /* drawn through, the line would carry about half of the 5.2e-3 rad to the newest window */
    CU_ASSERT(st2.max_err < 5e-4);
}

static void test_alg1_shadow_and_bad_samples(void)
{
    rig_t r;
    rig_init(&r, 100.0, 50.0);
    ts_tos_config_t c;
    ts_tos_config_default(&c);
    /* the rig is noise-free and nutation-free: no per-window phase floor, so the 3-sigma gate
     * (formal uncertainties only) lets the whole hour through; its field model is exact */
    c.phase_floor_rad = 0.0;
    c.field_err_rad = 0.0;
    static ts_tos_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    run_stats_t st = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 0.0, 1500.0 + 3600.0 + 1200.0, &st, dropouts);
    CU_ASSERT_EQUAL(st.doubles, 0);
    CU_ASSERT(st.max_err < 1e-4); /* the 1 h shadow bridged by the long-baseline rate */
    CU_ASSERT(st.flags_or & TS_TOS_F_EXTRAP);
    /* 0..1500 s: lock at 600; pulses on from 600 to the end (shadow < shadow_extrap_s) */
    CU_ASSERT(st.pulses >= 56 && st.pulses <= 58);
    /* spikes: a wrong sun vector (1 frame in 53) that lands in a 1 s sample. Spikes whose gamma
     * falls inside the 10 deg outlier gate are accepted and bias the fit: measured 2.6e-3 rad
     * (0.15 deg) worst pulse; the bound below is the measured value rounded up, not derived */
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    run_stats_t st2 = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 0.0, 3000.0, &st2, spikes);
    CU_ASSERT(st2.max_err < 5e-3);
    CU_ASSERT_EQUAL(st2.doubles, 0);
}

static void test_alg1_poor_geometry(void)
{
    rig_t r;
    rig_init(&r, 120.0, 3.0); /* Sun and field 3 deg apart: below the 10 deg gate */
    ts_tos_config_t c;
    ts_tos_config_default(&c);
    static ts_tos_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    run_stats_t st = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 0.0, 1300.0, &st, NULL);
    CU_ASSERT(!s.ever_locked);
    CU_ASSERT(s.acc.n_geom_skipped > 500);
    /* with the gate at 2 deg the samples pass, but the window mean weight sin^2(3 deg) fails */
    c.min_sin_sv = sin(2 * DEG);
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    run_rig(&r, &c, &s, 0.0, 1300.0, &st, NULL);
    CU_ASSERT(!s.ever_locked);
    CU_ASSERT(st.flags_or & TS_TOS_F_POOR_GEOM);
}

static void test_alg1_retarget_reacquires(void)
{
    rig_t r;
    rig_init(&r, 120.0, 60.0);
    ts_tos_config_t c;
    ts_tos_config_default(&c);
    static ts_tos_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    run_stats_t st = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 0.0, 1300.0, &st, NULL);
    CU_ASSERT(s.ever_locked);
    /* the spin axis is re-pointed by 10 deg about inertial Y without stopping the spin: the
     * phase of the pole jumps; the module must re-acquire, and its pulses must follow the new
     * motion (no pulse from the stale model after re-lock) */
    rig_t r2 = r;
    double ax[3] = {0, 1, 0}, q[4];
    ts_m3_t Rq, A1;
    ts_quat_from_axis_angle(q, ax, 10 * DEG);
    ts_quat_to_dcm(&Rq, q);
    ts_m3_mul(&A1, &r.A0, &Rq); /* body(0) rotated: new attitude law A(t) = Rx A0 Rq */
    r2.A0 = A1;
    ts_tos_input_t in;
    ts_tos_output_t out;
    in.manoeuvre = true;
    rig_input(&r2, 1300.0, &in);
    in.manoeuvre = true;
    CU_ASSERT_EQUAL(ts_tos_step(&s, &c, 1300000000, &in, &out), TS_OK);
    CU_ASSERT(out.flags & TS_TOS_F_REACQ);
    run_stats_t st2 = {0, 0, 0.0, -1.0, 0};
    run_rig(&r2, &c, &s, 1300.1, 1300.0 + 600.0 + 0.2, &st2, NULL); /* re-lock window */
    run_stats_t st3 = {0, 0, 0.0, -1.0, 0};
    run_rig(&r2, &c, &s, 1900.3, 3000.0, &st3, NULL);
    /* truth for r2: gamma(t) = atan2 of the pole in the new body frame */
    ts_m3_t R, A;
    double nb[3], tp = (double)s.pulse.last_us * 1e-6;
    rot_x(&R, r2.w1 * tp);
    ts_m3_mul(&A, &R, &r2.A0);
    ts_m3_mul_v3(nb, &A, r2.n_r);
    TS_ASSERT_NEAR(atan2(nb[2], nb[1]), 0.0, 1e-3);
    CU_ASSERT_EQUAL(st3.doubles, 0);
}

/* ---------------------------------------------------------------- Euler-Poinsot ---- */
typedef struct {
    double J[3], w[3], q[4];
} rb_t;

static void rb_deriv(const rb_t *b, const double w[3], const double q[4], double dw[3],
                     double dq[4])
{
    /* Euler's equations, torque free: J dw = (J w) x w */
    dw[0] = (b->J[1] - b->J[2]) * w[1] * w[2] / b->J[0];
    dw[1] = (b->J[2] - b->J[0]) * w[2] * w[0] / b->J[1];
    dw[2] = (b->J[0] - b->J[1]) * w[0] * w[1] / b->J[2];
    double wq[4] = {0, w[0], w[1], w[2]};
    ts_quat_mul_hamilton(dq, q, wq);
    for (int i = 0; i < 4; i++)
        dq[i] *= 0.5;
}

static void rb_rk4(rb_t *b, double h)
{
    double k1w[3], k2w[3], k3w[3], k4w[3], k1q[4], k2q[4], k3q[4], k4q[4], w[3], q[4];
    rb_deriv(b, b->w, b->q, k1w, k1q);
    for (int i = 0; i < 4; i++) {
        if (i < 3)
            w[i] = b->w[i] + 0.5 * h * k1w[i];
        q[i] = b->q[i] + 0.5 * h * k1q[i];
    }
    rb_deriv(b, w, q, k2w, k2q);
    for (int i = 0; i < 4; i++) {
        if (i < 3)
            w[i] = b->w[i] + 0.5 * h * k2w[i];
        q[i] = b->q[i] + 0.5 * h * k2q[i];
    }
    rb_deriv(b, w, q, k3w, k3q);
    for (int i = 0; i < 4; i++) {
        if (i < 3)
            w[i] = b->w[i] + h * k3w[i];
        q[i] = b->q[i] + h * k3q[i];
    }
    rb_deriv(b, w, q, k4w, k4q);
    for (int i = 0; i < 4; i++) {
        if (i < 3)
            b->w[i] += h / 6 * (k1w[i] + 2 * k2w[i] + 2 * k3w[i] + k4w[i]);
        b->q[i] += h / 6 * (k1q[i] + 2 * k2q[i] + 2 * k3q[i] + k4q[i]);
    }
}

static void test_alg2_euler_poinsot(void)
{
    rb_t b = {{100.0, 80.0, 70.0}, {TS_TWO_PI / 120.0, 0, 0}, {1, 0, 0, 0}};
    /* 1 deg nutation: L tilted from X by J_y w_y / (J_x w_x) */
    b.w[1] = tan(1.0 * DEG) * b.J[0] * b.w[0] / b.J[1];
    const double c = sqrt((b.J[0] - b.J[1]) * (b.J[0] - b.J[2]) / (b.J[1] * b.J[2])); /* eq 3 */
    const double d = sqrt(b.J[2] * (b.J[0] - b.J[1]) / (b.J[1] * (b.J[0] - b.J[2]))); /* eq 5 */
    double l_r[3], s_r[3], ax[3];
    double lb[3] = {b.J[0] * b.w[0], b.J[1] * b.w[1], b.J[2] * b.w[2]};
    CU_ASSERT_EQUAL_FATAL(ts_v3_unit(l_r, lb), TS_OK); /* q = identity: inertial = body(0) */
    /* the Sun 5 deg from L, about an axis orthogonal to L */
    double tmp[3] = {0, 0.6, 0.8}, q5[4];
    ts_v3_cross(ax, l_r, tmp);
    CU_ASSERT_EQUAL_FATAL(ts_v3_unit(ax, ax), TS_OK);
    ts_quat_from_axis_angle(q5, ax, 5.0 * DEG);
    ts_quat_rotate_frame(s_r, q5, l_r);
    TS_ASSERT_NEAR(ts_v3_angle(s_r, l_r), 5.0 * DEG, 1e-12);
    ts_tos_alg2_acc_t a;
    const double w1_mean = b.w[0]; /* w_x varies at second order only */
    ts_tos_alg2_open(&a, 0, 5.0, w1_mean * 1.01, 0.1 * TS_TWO_PI / 600.0, c);
    double h = 0.01, wx_sum = 0;
    long nwx = 0;
    for (long k = 0; k <= 60000; k++) { /* 600 s at 0.01 s */
        double t = k * h;
        if (k % 500 == 0) {
            double sb[3];
            ts_quat_rotate_frame(sb, b.q, s_r);
            CU_ASSERT_EQUAL(ts_tos_alg2_add(&a, (int64_t)llround(t * 1e6), atan2(sb[1], sb[0]),
                                            atan2(sb[2], sb[0]), c),
                            TS_OK);
        }
        wx_sum += b.w[0];
        nwx++;
        if (k < 60000)
            rb_rk4(&b, h);
    }
    /* a doubled sample is refused */
    CU_ASSERT_EQUAL(ts_tos_alg2_add(&a, 600000000, 0.01, 0.01, c), TS_ERR_DUPLICATE);
    ts_tos_alg2_fit_t fit;
    CU_ASSERT_EQUAL_FATAL(ts_tos_alg2_solve(&a, c, true, 1e12, &fit), TS_OK);
    double wx = wx_sum / (double)nwx;
    TS_ASSERT_NEAR(fit.omega1 / wx, 1.0, 2e-4); /* the parabola finds w1 from a 1% seed */
    TS_ASSERT_NEAR(fit.omega2, c * fit.omega1, 1e-15);
    /* the model (1)-(2) holds to first order in the 5 deg and 1 deg amplitudes: rms < 1e-4 rad */
    TS_ASSERT_NEAR(sqrt(fit.J / (2.0 * fit.n)), 0.0, 1e-4);
    double a23 = hypot(fit.A[1], fit.A[2]), b23 = hypot(fit.B[1], fit.B[2]);
    double a45 = hypot(fit.A[3], fit.A[4]), b45 = hypot(fit.B[3], fit.B[4]);
    TS_ASSERT_NEAR(a23, 5.0 * DEG, 0.03 * 5.0 * DEG); /* = angle(Sun, L) */
    TS_ASSERT_NEAR(b23, a23, 0.01 * a23);
    TS_ASSERT_NEAR(b45 / a45, d, 0.03 * d); /* eq (4)-(5) */
    /* 90 deg lag of beta behind alpha for a +X spin: B2 = -A3, B3 = A2 (digest s1(i) 9) */
    TS_ASSERT_NEAR(fit.B[1], -fit.A[2], 0.02 * a23);
    TS_ASSERT_NEAR(fit.B[2], fit.A[1], 0.02 * a23);
    /* L_m against the truth L in body at the end */
    double l_fit[3], l_true[3];
    ts_tos_alg2_l_body(&fit, 600000000, l_fit);
    ts_quat_rotate_frame(l_true, b.q, l_r);
    CU_ASSERT(ts_v3_angle(l_fit, l_true) < 0.01 * DEG);
    /* Algorithm II TS: gamma from TRIAD(fitted S_m, fitted L_m; S0, L0) matches the truth pole
     * phase at the window end (both at 5 deg Sun-L separation) */
    {
        double n_r[3] = {0, -sin(23.44 * DEG), cos(23.44 * DEG)}, sm[3], nb[3], g, sn;
        ts_tos_alg2_s_body(&fit, 600000000, sm);
        CU_ASSERT_EQUAL(ts_tos_gamma(sm, l_fit, s_r, l_r, n_r, &g, &sn, NULL), TS_OK);
        ts_quat_rotate_frame(nb, b.q, n_r);
        TS_ASSERT_NEAR(ts_wrap_pi(g - atan2(nb[2], nb[1])), 0.0, 0.05 * DEG);
    }
    /* without the search the seed (1% off) is kept and the fit is visibly worse */
    ts_tos_alg2_fit_t fit0;
    CU_ASSERT_EQUAL(ts_tos_alg2_solve(&a, c, false, 1e12, &fit0), TS_OK);
    CU_ASSERT(fit0.J > 100.0 * fit.J);
}

/* ---------------------------------------------------------------- commands, bad input ---- */
static size_t put_f64s(uint8_t *p, const double *v, size_t n)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        k += ts_put_f64(&p[k], v[i]);
    return k;
}

static void test_telecommands(void)
{
    ts_tos_config_t c;
    ts_tos_config_default(&c);
    static ts_tos_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    uint8_t d[32];
    double bad_l[3] = {1.0, 0.1, 0.0}, good_l[3] = {0.0, 0.6, 0.8};
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_L0, d, put_f64s(d, bad_l, 3)), TS_ERR_RANGE);
    CU_ASSERT(!s.l0_known);
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_L0, d, put_f64s(d, good_l, 3)), TS_OK);
    CU_ASSERT(s.l0_known);
    TS_ASSERT_NEAR(s.l0_ref[2], 0.8, 1e-15);
    double cval = 2.5;
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_C, d, put_f64s(d, &cval, 1)), TS_ERR_RANGE);
    cval = NAN;
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_C, d, put_f64s(d, &cval, 1)), TS_ERR_RANGE);
    cval = 0.33;
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_C, d, put_f64s(d, &cval, 1)), TS_OK);
    TS_ASSERT_NEAR(c.c_ratio, 0.33, 0);
    uint8_t m = TS_TOS_MODE_COUNT;
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_MODE, &m, 1), TS_ERR_RANGE);
    m = TS_TOS_MODE_SUN_L;
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_MODE, &m, 1), TS_OK);
    CU_ASSERT_EQUAL(s.mode, TS_TOS_MODE_SUN_L);
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, 0x03ff, d, 0), TS_ERR_UNKNOWN_OPCODE);
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_TS, d, 3), TS_ERR_ARG);
    /* period 10 s is outside 30..200 s: refused */
    size_t n = ts_put_i64(d, 5000000);
    double per = 10.0;
    n += put_f64s(&d[n], &per, 1);
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_TS, d, n), TS_ERR_RANGE);
    CU_ASSERT(!s.sol.valid);
    /* TS at 5 s, period 90 s: the pulse train is 5 + 90 k s */
    n = ts_put_i64(d, 5000000);
    per = 90.0;
    n += put_f64s(&d[n], &per, 1);
    CU_ASSERT_EQUAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_TS, d, n), TS_OK);
    int64_t t;
    CU_ASSERT_EQUAL(ts_tos_next_ts(&s.sol, 6000000, &t), TS_OK);
    TS_ASSERT_NEAR((double)t, 95e6, 1.0);
    /* the telemetry set has its documented size */
    uint8_t tm[TS_TOS_TM_PAYLOAD_BYTES];
    CU_ASSERT_EQUAL(ts_tos_tm_payload(&s, tm, sizeof tm), TS_TOS_TM_PAYLOAD_BYTES);
    CU_ASSERT_EQUAL(ts_tos_tm_payload(&s, tm, sizeof tm - 1), 0);
    TS_ASSERT_NEAR(ts_get_f64(&tm[8 + 80]), TS_TWO_PI / 90.0, 1e-15); /* omega1 */
}

static void test_bad_input_keeps_state(void)
{
    rig_t r;
    rig_init(&r, 120.0, 60.0);
    ts_tos_config_t c;
    ts_tos_config_default(&c);
    static ts_tos_state_t s, copy;
    CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
    run_stats_t st = {0, 0, 0.0, -1.0, 0};
    run_rig(&r, &c, &s, 0.0, 700.0, &st, NULL);
    copy = s;
    ts_tos_input_t in;
    ts_tos_output_t out;
    rig_input(&r, 700.0, &in);
    in.b_body_nT[1] = NAN;
    CU_ASSERT_EQUAL(ts_tos_step(&s, &c, 700000000, &in, &out), TS_ERR_INVALID_INPUT);
    CU_ASSERT(isfinite(out.gamma_rad) && isfinite(out.omega1_radps));
    CU_ASSERT(memcmp(&s.acc, &copy.acc, sizeof s.acc) == 0);
    CU_ASSERT(memcmp(&s.sol, &copy.sol, sizeof s.sol) == 0);
    CU_ASSERT(out.pulse_armed);
    ts_tos_config_t bad = c;
    bad.window_s = 5000.0;
    CU_ASSERT_EQUAL(ts_tos_init(&s, &bad), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_tos_step(NULL, &c, 0, &in, &out), TS_ERR_ARG);
}

/* Gravity-gradient precession of L0 against the torque itself: T = 3 mu / r^5 r x (J r) with the
 * spin-averaged inertia J = J_t 1 + (J_s - J_t) l l^T, dl = T dt / (J_s omega1) over 0.01 s. */
static void test_l0_precess_torque(void)
{
    const double mu = 398600.4418, js = 500.0, jt = 375.0, w = TS_TWO_PI / 120.0;
    const double r[3] = {7000.0, 3000.0, -2000.0};
    double l[3], jr[3], trq[3], lnew[3];
    unit3(l, 1.0, 2.0, 0.5);
    double rn = ts_v3_norm(r), lr = ts_v3_dot(l, r);
    for (int i = 0; i < 3; i++)
        jr[i] = jt * r[i] + (js - jt) * lr * l[i];
    ts_v3_cross(trq, r, jr);
    ts_v3_copy(lnew, l);
    CU_ASSERT_EQUAL_FATAL(ts_tos_l0_precess(lnew, r, (js - jt) / js, w, 0.01), TS_OK);
    for (int i = 0; i < 3; i++) {
        double want = 3.0 * mu / pow(rn, 5.0) * trq[i] / (js * w) * 0.01;
        TS_ASSERT_NEAR(lnew[i] - l[i], want, 1e-6 * fabs(want) + 1e-18);
    }
    /* exact rotation about r at a fixed position: 100 x 10 s = 1 x 1000 s, |l| and l.r kept */
    double a[3], b[3];
    ts_v3_copy(a, l);
    ts_v3_copy(b, l);
    for (int k = 0; k < 100; k++)
        CU_ASSERT_EQUAL(ts_tos_l0_precess(a, r, 0.25, w, 10.0), TS_OK);
    CU_ASSERT_EQUAL(ts_tos_l0_precess(b, r, 0.25, w, 1000.0), TS_OK);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(a[i], b[i], 1e-13);
    TS_ASSERT_NEAR(ts_v3_norm(a), 1.0, 1e-14);
    TS_ASSERT_NEAR(ts_v3_dot(a, r), lr, 1e-9);
    CU_ASSERT(fabs(a[0] - l[0]) > 1e-5); /* it did move: ~0.3 deg at 7,900 km in 1000 s */
    const double zero[3] = {0, 0, 0};
    CU_ASSERT_EQUAL(ts_tos_l0_precess(a, zero, 0.25, w, 1.0), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_tos_l0_precess(a, r, 0.25, 0.0, 1.0), TS_ERR_ARG);
}

/* In ts_tos_step, a known L0 follows the precession at the input position (closed form for a fixed
 * position: rotation about r by 3 mu / r^3 (k / omega1) (l.r^) t); gg_ratio = 0 holds it. */
static void test_l0_follows_precession(void)
{
    const double mu = 398600.4418, w = TS_TWO_PI / 120.0, r[3] = {0.0, 9000.0, 4000.0};
    for (int variant = 0; variant < 2; variant++) {
        ts_tos_config_t c;
        ts_tos_config_default(&c);
        c.gg_ratio = variant ? 0.0 : 0.25;
        static ts_tos_state_t s;
        CU_ASSERT_EQUAL_FATAL(ts_tos_init(&s, &c), TS_OK);
        uint8_t d[32];
        double l[3];
        unit3(l, 0.6, 0.0, 0.8);
        CU_ASSERT_EQUAL_FATAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_L0, d, put_f64s(d, l, 3)), TS_OK);
        size_t n = ts_put_i64(d, 0);
        double gw[2] = {0.0, w};
        n += put_f64s(&d[n], gw, 2);
        CU_ASSERT_EQUAL_FATAL(ts_tos_tc(&s, &c, 0, TS_TOS_TC_SET_PHASE_RATE, d, n), TS_OK);
        ts_tos_input_t in;
        ts_tos_output_t out;
        memset(&in, 0, sizeof in);
        in.pos_valid = true;
        ts_v3_copy(in.r_eci_km, r);
        for (int k = 0; k <= 20000; k++) /* 2000 s at 10 Hz */
            (void)ts_tos_step(&s, &c, (int64_t)k * 100000, &in, &out);
        double u[3], ul[3], want[3];
        CU_ASSERT_EQUAL_FATAL(ts_v3_unit(u, r), TS_OK);
        double rn = ts_v3_norm(r), lu = ts_v3_dot(l, u);
        double phi = 3.0 * mu / (rn * rn * rn) * (c.gg_ratio / w) * lu * 2000.0;
        ts_v3_cross(ul, u, l);
        for (int i = 0; i < 3; i++)
            want[i] = l[i] * cos(phi) + ul[i] * sin(phi) + u[i] * lu * (1.0 - cos(phi));
        for (int i = 0; i < 3; i++)
            TS_ASSERT_NEAR(s.l0_ref[i], want[i], 1e-9);
        if (!variant)
            CU_ASSERT(fabs(phi) > 1e-3); /* ~0.1 deg: the test can see a missing propagation */
    }
}

/* Issue 21, honest gate: the Algorithm II spin-phase sigma of the Sun circle (fit.sigma_phase_rad)
 * against the scatter of the fitted phase over noisy windows (Sun 2.9 deg from L, 0.05 deg noise,
 * 120 samples at 5 s, 300 windows); only formed when asked (want_sigma), 0 otherwise. */
static double gauss(uint64_t *st)
{
    double u[2];
    for (int i = 0; i < 2; i++) {
        *st = *st * 6364136223846793005ull + 1442695040888963407ull;
        u[i] = ((double)(*st >> 11) + 0.5) / 9007199254740992.0;
    }
    return sqrt(-2.0 * log(u[0])) * cos(TS_TWO_PI * u[1]);
}

static void test_alg2_phase_sigma_calibrated(void)
{
    const double w = TS_TWO_PI / 120.0, c = 0.577, r = 2.9 * DEG, sn = 0.05 * DEG;
    uint64_t st = 12345u;
    double sum2 = 0.0, pred2 = 0.0;
    const int nw = 300;
    for (int k = 0; k < nw; k++) {
        double ph = 0.37 * k;
        ts_tos_alg2_acc_t a;
        ts_tos_alg2_open(&a, 0, 5.0, w, 0.01 * TS_TWO_PI / 600.0, c);
        a.want_sigma = (k > 0);
        for (int i = 0; i < 120; i++) {
            double t = 5.0 * i;
            double al = 0.01 + r * sin(w * t + ph) + 0.002 * sin(c * w * t) + sn * gauss(&st);
            double be = -0.02 + r * cos(w * t + ph) + 0.001 * cos(c * w * t) + sn * gauss(&st);
            CU_ASSERT_EQUAL(ts_tos_alg2_add(&a, (int64_t)i * 5000000, al, be, c), TS_OK);
        }
        ts_tos_alg2_fit_t fit;
        CU_ASSERT_EQUAL_FATAL(ts_tos_alg2_solve(&a, c, false, 1e12, &fit), TS_OK);
        if (k == 0) {
            CU_ASSERT_EQUAL(fit.sigma_phase_rad, 0.0); /* not asked: not formed */
            continue;
        }
        /* alpha = r sin(wt + ph): A2 = r cos ph, A3 = r sin ph; beta: B2 = -r sin ph, B3 = r cos ph
         */
        double pa = ts_wrap_pi(atan2(fit.A[2], fit.A[1]) - ph);
        double pb = ts_wrap_pi(atan2(-fit.B[1], fit.B[2]) - ph);
        double e = 0.5 * (pa + pb);
        sum2 += e * e;
        pred2 += fit.sigma_phase_rad * fit.sigma_phase_rad;
    }
    double meas = sqrt(sum2 / (nw - 1)), pred = sqrt(pred2 / (nw - 1));
    /* by hand: (sn / r) / sqrt(n) = 0.090 deg (each channel 2 sn^2 / (n r^2), two channels) */
    TS_ASSERT_NEAR(pred, sn / r / sqrt(120.0), 0.1 * sn / r / sqrt(120.0));
    CU_ASSERT(meas / pred > 0.85 && meas / pred < 1.15);
}

/* Issue 21, L0 in the eclipse season: the formal L_m sigma (ts_tos_alg2_l_sigma, mean over eight
 * attitude times) against the scatter of the fitted L_m over 300 noisy windows, for a full window
 * (120 samples at 5 s) and one cut by an eclipse after 70 s (15 samples, less than a spin: the
 * circle and the nutation terms trade, the case that put an L_m 0.9 deg off into L0). The
 * prediction must follow the scatter in both (0.8-1.25: 300 windows give the sigma to ~4 %). */
static void lm_sigma_case(int n_samp, double *meas, double *pred)
{
    const double w = TS_TWO_PI / 120.0, c = 0.577, r = 2.9 * DEG, sn = 0.05 * DEG;
    uint64_t st = 777u;
    double sum2 = 0.0, pred2 = 0.0;
    const int nw = 300;
    int used = 0;
    for (int k = 0; k < nw; k++) {
        double ph = 0.37 * k, pn = 0.11 * k;
        ts_tos_alg2_acc_t a;
        ts_tos_alg2_open(&a, 0, 5.0, w, 0.01 * TS_TWO_PI / 600.0, c);
        for (int i = 0; i < n_samp; i++) {
            double t = 5.0 * i;
            double al = 0.01 + r * sin(w * t + ph) + 0.004 * sin(c * w * t + pn) + sn * gauss(&st);
            double be = -0.02 + r * cos(w * t + ph) + 0.004 * cos(c * w * t + pn) + sn * gauss(&st);
            CU_ASSERT_EQUAL(ts_tos_alg2_add(&a, (int64_t)i * 5000000, al, be, c), TS_OK);
        }
        ts_tos_alg2_fit_t fit;
        ts_status_t rs = ts_tos_alg2_solve(&a, c, false, 1e15, &fit);
        CU_ASSERT_FATAL(rs == TS_OK || rs == TS_ERR_ILLCOND);
        ts_time_us_t ta[8];
        double e = 0.0;
        for (int i = 0; i < 8; i++) { /* attitudes spread over the data */
            ta[i] = (ts_time_us_t)((5.0 * (n_samp - 1) * (i + 0.5) / 8.0) * 1e6);
            double t = (double)ta[i] * 1e-6;
            double lb[3];
            ts_tos_alg2_l_body(&fit, ta[i], lb);
            e += (atan2(lb[1], lb[0]) - (0.01 + 0.004 * sin(c * w * t + pn))) / 8.0;
        }
        double sg = ts_tos_alg2_l_sigma(&a, &fit, ta, 8, 1e15);
        CU_ASSERT_FATAL(sg > 0.0);
        sum2 += e * e;
        pred2 += sg * sg;
        used++;
    }
    *meas = sqrt(sum2 / used);
    *pred = sqrt(pred2 / used);
}

static void test_alg2_lm_sigma_calibrated(void)
{
    double m_full, p_full, m_cut, p_cut;
    lm_sigma_case(120, &m_full, &p_full);
    lm_sigma_case(15, &m_cut, &p_cut);
    CU_ASSERT(m_full / p_full > 0.8 && m_full / p_full < 1.25);
    CU_ASSERT(m_cut / p_cut > 0.8 && m_cut / p_cut < 1.25);
    /* by hand, full window: the mean of 120 samples, sn / sqrt(120) = 0.0046 deg, within 2x (the
     * nutation terms share the constant); the cut window is far worse */
    CU_ASSERT(p_full > 0.05 * DEG / sqrt(120.0) && p_full < 2.0 * 0.05 * DEG / sqrt(120.0));
    CU_ASSERT(p_cut > 5.0 * p_full);
    ts_tos_alg2_acc_t a;
    ts_tos_alg2_fit_t fit;
    memset(&fit, 0, sizeof fit);
    memset(&a, 0, sizeof a);
    ts_time_us_t t0 = 0;
    CU_ASSERT(ts_tos_alg2_l_sigma(&a, &fit, &t0, 0, 1e15) < 0.0); /* nothing: refused */
}

/* internal to src/adcs/tos/ (tos_int.h): the estimator's own sin/cos and atan2 */
void ts_tos_dsincos(double x, double *s_out, double *c_out);
double ts_tos_datan2(double y, double x);

static double ulps(double a, double b)
{
    double m = fmax(fabs(b), 1e-300);
    return fabs(a - b) / (nextafter(m, INFINITY) - m);
}

/* against libm (an independent oracle, correctly rounded in almost every case): sin/cos within
 * 1 ulp over +-200 rad, atan2 within 8 ulp in all quadrants, and the edges (0, 0), +-pi/2, pi. */
static void test_own_sincos_atan2(void)
{
    double ws = 0.0, wc = 0.0, wa = 0.0;
    uint32_t r = 12345u;
    for (int i = 0; i < 200000; i++) {
        r = r * 1664525u + 1013904223u;
        double u = (double)r / 4294967296.0;
        r = r * 1664525u + 1013904223u;
        double v = (double)r / 4294967296.0;
        double x = (u - 0.5) * 400.0, s, c;
        ts_tos_dsincos(x, &s, &c);
        if (fabs(sin(x)) > 1e-3)
            ws = fmax(ws, ulps(s, sin(x)));
        if (fabs(cos(x)) > 1e-3)
            wc = fmax(wc, ulps(c, cos(x)));
        double ay = (u - 0.5) * ((i % 3) ? 2.0 : 1e-3), ax = (v - 0.5) * 2.0;
        if (fabs(atan2(ay, ax)) > 1e-300)
            wa = fmax(wa, ulps(ts_tos_datan2(ay, ax), atan2(ay, ax)));
    }
    CU_ASSERT(ws <= 1.0);
    CU_ASSERT(wc <= 1.0);
    CU_ASSERT(wa <= 8.0);
    CU_ASSERT_EQUAL(ts_tos_datan2(0.0, 0.0), 0.0);
    CU_ASSERT(ulps(ts_tos_datan2(1.0, 0.0), TS_PI / 2.0) <= 1.0);
    CU_ASSERT(ulps(ts_tos_datan2(-1.0, 0.0), -TS_PI / 2.0) <= 1.0);
    CU_ASSERT(ulps(ts_tos_datan2(0.0, -1.0), TS_PI) <= 1.0);
    CU_ASSERT(ulps(ts_tos_datan2(1e-200, 1.0), 1e-200) <= 1.0);
    double s0, c0;
    ts_tos_dsincos(0.0, &s0, &c0);
    CU_ASSERT(s0 == 0.0 && c0 == 1.0);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"digest worked vector (c1, c2, TS at 30/150/270 s)", test_digest_vector},
        {"printed eq (8) gives the wrong slope", test_literal_eq8_fails},
        {"epsilon unwrapping, hand cases", test_unwrap_eps_hand},
        {"Algorithm I, rigid spin: lock, pulses", test_alg1_rigid_spin},
        {"Algorithm I, paper 30 s step; ambiguity guard", test_alg1_paper_30s_and_periods},
        {"Algorithm I, shadow 1 h, invalid and spiked samples", test_alg1_shadow_and_bad_samples},
        {"Algorithm I, a window cut short stays out of the history",
         test_alg1_short_window_kept_out},
        {"Algorithm I, one bad window voted out of the rate line", test_alg1_bad_window_voted_out},
        {"Algorithm I, poor Sun-field geometry flagged", test_alg1_poor_geometry},
        {"Algorithm I, re-targeting re-acquires", test_alg1_retarget_reacquires},
        {"Algorithm II on Euler-Poinsot motion (eqs 3-5)", test_alg2_euler_poinsot},
        {"telecommands validated", test_telecommands},
        {"bad input keeps the state", test_bad_input_keeps_state},
        {"L0 gravity-gradient precession = torque / |H|", test_l0_precess_torque},
        {"L0 follows the precession in ts_tos_step (gg_ratio 0: fixed)",
         test_l0_follows_precession},
        {"Algorithm II phase sigma calibrated on noisy windows", test_alg2_phase_sigma_calibrated},
        {"Algorithm II L_m sigma calibrated, full and eclipse-cut windows",
         test_alg2_lm_sigma_calibrated},
        {"own sin/cos and atan2 against libm (PIL == SIL)", test_own_sincos_atan2},
    };
    return TS_RUN_SUITE("tos", cases);
}
