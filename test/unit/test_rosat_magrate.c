/* ROSAT magnetometer rate: hand-derived cases, a rotating-body oracle (Rodrigues' formula written
 * here independently of the math core), the sampling schedule and the unobservable geometry. */
#include <string.h>
#include "topspin/math.h"
#include "topspin/rosat_magrate.h"
#include "ts_test.h"

static const double D2R = 3.14159265358979323846 / 180.0;

/* v_b = R(-phi about e) v_a: frame rotated by phi about unit e (Rodrigues, passive form). */
static void rotate_frame(double out[3], const double e[3], double phi, const double v[3])
{
    double c = cos(phi), s = sin(phi), ed = e[0] * v[0] + e[1] * v[1] + e[2] * v[2];
    double exv[3] = {e[1] * v[2] - e[2] * v[1], e[2] * v[0] - e[0] * v[2],
                     e[0] * v[1] - e[1] * v[0]};
    for (int i = 0; i < 3; i++)
        out[i] = v[i] * c - exv[i] * s + e[i] * ed * (1.0 - c);
}

static ts_rosat_magrate_config_t cfg(void)
{
    ts_rosat_magrate_config_t c = {10 * TS_US_PER_S, 2 * TS_US_PER_S, 300 * TS_US_PER_S,
                                   1000.0,           100000.0,        10.0 * D2R};
    return c;
}

static void test_hand_case(void)
{
    /* B = 30000 nT along z, w = a along x: dB_b/dt = -w x B = a B y; fixed inertial field.
     * By hand: w_perp = B z x (-a B y) / B^2 = a x. */
    double a = 0.01, B = 30000.0, dt = 2.0;
    double v1[3] = {0, -0.5 * a * B * dt, B}, v2[3] = {0, 0.5 * a * B * dt, B}, dref[3] = {0, 0, 0};
    double w[3];
    CU_ASSERT_EQUAL(ts_rosat_magrate_vector_rate(w, v1, v2, dref, dt), TS_OK);
    TS_ASSERT_NEAR(w[0], a, 1e-12);
    TS_ASSERT_NEAR(w[1], 0.0, 1e-12);
    TS_ASSERT_NEAR(w[2], 0.0, 1e-12);
    CU_ASSERT_EQUAL(ts_rosat_magrate_vector_rate(w, v1, v2, dref, 0.0), TS_ERR_ARG);
    double z[3] = {0, 0, 0};
    CU_ASSERT_EQUAL(ts_rosat_magrate_vector_rate(w, z, z, dref, dt), TS_ERR_SINGULAR);
}

/* Body rotating at constant w in a field that itself turns (model term) -> w_perp. */
static void run_rotating(const double w[3], double field_rate_radps, double *err_out)
{
    ts_rosat_magrate_config_t c = cfg();
    ts_rosat_magrate_state_t s;
    ts_rosat_magrate_output_t o;
    CU_ASSERT_EQUAL_FATAL(ts_rosat_magrate_init(&s, &c), TS_OK);
    double wn = ts_v3_norm(w), e[3];
    ts_v3_scale(e, 1.0 / wn, w);
    double emax = 0.0;
    int nrates = 0;
    for (int k = 0; k <= 60; k++) {
        double t = k * 1.0;
        /* inertial field turning about the inertial y axis (orbit-like), B ~ 30000 nT */
        double br[3] = {30000.0 * cos(field_rate_radps * t), 0.0,
                        30000.0 * sin(field_rate_radps * t) + 8000.0};
        ts_rosat_magrate_input_t in;
        memset(&in, 0, sizeof in);
        in.mag_valid = in.ref_valid = true;
        rotate_frame(in.b_body_nT, e, wn * t, br);
        memcpy(in.b_ref_nT, br, sizeof br);
        ts_quat_from_axis_angle(in.q_body_ref, e, wn * t); /* perfect attitude knowledge */
        CU_ASSERT_EQUAL(ts_rosat_magrate_step(&s, &c, (ts_time_us_t)(t * 1e6), &in, &o), TS_OK);
        if (o.new_rate) {
            /* truth: w minus its component along B at the midpoint */
            double tm = (double)o.t_rate_us * 1e-6, brm[3], bm[3], u[3], wp[3];
            ts_v3_set(brm, 30000.0 * cos(field_rate_radps * tm), 0.0,
                      30000.0 * sin(field_rate_radps * tm) + 8000.0);
            rotate_frame(bm, e, wn * tm, brm);
            (void)ts_v3_unit(u, bm);
            ts_v3_axpy(wp, -ts_v3_dot(u, w), u, w);
            double d[3];
            ts_v3_sub(d, o.w_perp_body_radps, wp);
            emax = fmax(emax, ts_v3_norm(d));
            nrates++;
        }
    }
    CU_ASSERT_EQUAL(nrates, 6); /* samples at 0,10,...,60 s -> 6 differences */
    *err_out = emax;
}

static void test_rotating_body(void)
{
    double w[3] = {0.05 * D2R, -0.02 * D2R, 0.03 * D2R}, err;
    run_rotating(w, 0.0, &err);
    CU_ASSERT(err < 1e-4 * ts_v3_norm(w)); /* second-order discrete error at 0.6 deg per step */
    /* field turning at twice the orbital rate: the model term must cancel it */
    run_rotating(w, 2.0 * TS_TWO_PI / 5760.0, &err);
    CU_ASSERT(err < 1e-4 * ts_v3_norm(w));
}

static void test_schedule_and_coils(void)
{
    ts_rosat_magrate_config_t c = cfg();
    ts_rosat_magrate_state_t s;
    ts_rosat_magrate_output_t o;
    CU_ASSERT_EQUAL_FATAL(ts_rosat_magrate_init(&s, &c), TS_OK);
    ts_rosat_magrate_input_t in;
    memset(&in, 0, sizeof in);
    in.mag_valid = in.ref_valid = true;
    ts_v3_set(in.b_body_nT, 20000, 0, 0);
    ts_v3_set(in.b_ref_nT, 20000, 0, 0);
    ts_quat_identity(in.q_body_ref);
    int samples = 0;
    /* 60 s at 10 Hz with coils on except in [25, 40) s: samples at 0 s (coils off since ever is
     * false: on from the start), then only after 27 s (2 s settle) */
    for (int k = 0; k < 600; k++) {
        ts_time_us_t t = (ts_time_us_t)k * 100000;
        in.coils_on = !(t >= 25 * TS_US_PER_S && t < 40 * TS_US_PER_S);
        CU_ASSERT_EQUAL(ts_rosat_magrate_step(&s, &c, t, &in, &o), TS_OK);
        if (o.sampled) {
            samples++;
            CU_ASSERT(!in.coils_on);
            CU_ASSERT(t >= 27 * TS_US_PER_S);
        }
    }
    CU_ASSERT_EQUAL(samples, 2); /* 27 s and 37 s */
    CU_ASSERT_EQUAL(s.rates, 1);
}

static void test_unobservable_geometry(void)
{
    ts_rosat_magrate_config_t c = cfg();
    ts_rosat_magrate_state_t s;
    ts_rosat_magrate_output_t o;
    ts_rosat_magrate_input_t in;
    memset(&in, 0, sizeof in);
    in.mag_valid = in.ref_valid = true;
    ts_quat_identity(in.q_body_ref);
    /* ROSAT two-gyro case: x gyro and the skewed s gyro (equal components on x, y, z) */
    in.n_gyro = 2;
    ts_v3_set(in.gyro_axis_body[0], 1, 0, 0);
    double k = 1.0 / sqrt(3.0);
    ts_v3_set(in.gyro_axis_body[1], k, k, k);
    double u[3]; /* the axis no gyro covers: x cross s */
    ts_v3_cross(u, in.gyro_axis_body[0], in.gyro_axis_body[1]);
    (void)ts_v3_unit(u, u);
    struct {
        double tilt_deg; /* B tilted from u towards x by this angle */
        bool flagged;
    } cases[] = {{0.0, true},   {5.0, true},   {9.5, true},
                 {10.5, false}, {45.0, false}, {90.0, false}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        CU_ASSERT_EQUAL_FATAL(ts_rosat_magrate_init(&s, &c), TS_OK);
        double t = cases[i].tilt_deg * D2R;
        for (int j = 0; j < 3; j++)
            in.b_body_nT[j] = 30000.0 * (cos(t) * u[j] + sin(t) * in.gyro_axis_body[0][j]);
        memcpy(in.b_ref_nT, in.b_body_nT, sizeof in.b_ref_nT);
        CU_ASSERT_EQUAL(ts_rosat_magrate_step(&s, &c, 0, &in, &o), TS_OK);
        CU_ASSERT(o.sampled);
        CU_ASSERT_EQUAL(o.unobservable, cases[i].flagged);
        /* metric = |B^.x| = sin(tilt) for this geometry (B^.s = sin(tilt)/sqrt3 is smaller) */
        TS_ASSERT_NEAR(o.obs_metric, sin(t), 1e-12);
    }
    /* three orthogonal gyros: never unobservable; no gyro: always */
    in.n_gyro = 3;
    ts_v3_set(in.gyro_axis_body[1], 0, 1, 0);
    ts_v3_set(in.gyro_axis_body[2], 0, 0, 1);
    ts_v3_copy(in.b_body_nT, u);
    ts_v3_scale(in.b_body_nT, 30000.0, u);
    CU_ASSERT_EQUAL_FATAL(ts_rosat_magrate_init(&s, &c), TS_OK);
    CU_ASSERT_EQUAL(ts_rosat_magrate_step(&s, &c, 0, &in, &o), TS_OK);
    CU_ASSERT(!o.unobservable);
    CU_ASSERT(o.obs_metric >= 1.0 / sqrt(3.0) - 1e-12);
    in.n_gyro = 0;
    CU_ASSERT_EQUAL_FATAL(ts_rosat_magrate_init(&s, &c), TS_OK);
    CU_ASSERT_EQUAL(ts_rosat_magrate_step(&s, &c, 0, &in, &o), TS_OK);
    CU_ASSERT(o.unobservable);
}

static void test_bad_input_keeps_state(void)
{
    ts_rosat_magrate_config_t c = cfg();
    ts_rosat_magrate_state_t s;
    ts_rosat_magrate_output_t o;
    CU_ASSERT_EQUAL_FATAL(ts_rosat_magrate_init(&s, &c), TS_OK);
    ts_rosat_magrate_input_t in;
    memset(&in, 0, sizeof in);
    in.mag_valid = in.ref_valid = true;
    ts_quat_identity(in.q_body_ref);
    ts_v3_set(in.b_body_nT, 0, 0, 30000);
    ts_v3_set(in.b_ref_nT, 0, 0, 30000);
    CU_ASSERT_EQUAL(ts_rosat_magrate_step(&s, &c, 0, &in, &o), TS_OK);
    ts_rosat_magrate_state_t saved = s;
    in.b_body_nT[1] = NAN;
    CU_ASSERT_EQUAL(ts_rosat_magrate_step(&s, &c, 10 * TS_US_PER_S, &in, &o), TS_ERR_INVALID_INPUT);
    CU_ASSERT(!o.new_rate);
    CU_ASSERT(s.t_prev_us == saved.t_prev_us && s.samples == saved.samples);
    ts_v3_set(in.b_body_nT, 0, 0, 200000); /* saturated / coil field: refused */
    CU_ASSERT_EQUAL(ts_rosat_magrate_step(&s, &c, 11 * TS_US_PER_S, &in, &o), TS_ERR_INVALID_INPUT);
    /* the body turned about x at a = 1e-3 rad/s over 12 s: first-order field change a B t y */
    ts_v3_set(in.b_body_nT, 0, 1e-3 * 30000 * 12.0, 30000);
    CU_ASSERT_EQUAL(ts_rosat_magrate_step(&s, &c, 12 * TS_US_PER_S, &in, &o), TS_OK);
    CU_ASSERT(o.new_rate);
    TS_ASSERT_NEAR(o.w_perp_body_radps[0], 1e-3, 1e-5);
    CU_ASSERT(ts_v3_is_finite(o.w_perp_body_radps));
    ts_rosat_magrate_config_t bad = c;
    bad.min_field_nT = 0.0;
    CU_ASSERT_EQUAL(ts_rosat_magrate_init(&s, &bad), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_rosat_magrate_step(NULL, &c, 0, &in, &o), TS_ERR_ARG);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"hand case w_perp = a x", test_hand_case},
        {"rotating body, turning field (model term)", test_rotating_body},
        {"sampling schedule and coil blanking", test_schedule_and_coils},
        {"unobservable geometry (x and s gyro)", test_unobservable_geometry},
        {"bad input keeps state", test_bad_input_keeps_state},
    };
    return TS_RUN_SUITE("rosat_magrate", cases);
}
