/* scdad set driver (ts_scdad_drv_*, issue 18): decimation of a 10 Hz magnetometer to the 2 Hz
 * set, the chain spread over three calls, the 2 Hz / 120 rpm resonance refused with its status
 * and no valid estimate, the commanded axial dipole in the estimator's propagation. */
#include <math.h>
#include <string.h>
#include "topspin/app_scd.h"
#include "topspin/codec.h"
#include "topspin/scdad.h"
#include "ts_test.h"

#define RPM (TS_TWO_PI / 60.0)

static ts_scdad_drv_state_t S;
static ts_scdad_drv_config_t C;

/* Spin axis +z inertial = body z, field fixed in inertial axes (30 uT, 60 deg from the axis),
 * Sun along inertial x (aspect 90 deg): the body field turns at the spin rate. */
static void frame(ts_scdad_drv_input_t *in, ts_time_us_t t_us, double w, int mag_every)
{
    static const double B[3] = {25981.0, 0.0, 15000.0}; /* nT */
    memset(in, 0, sizeof *in);
    const int64_t k = t_us / 100000;
    const double psi = w * (double)t_us * 1e-6;
    in->mag_valid = (k % mag_every) == 0;
    in->mag_t_us = t_us;
    in->b_body_nT[0] = cos(psi) * B[0] + 1600.0; /* SCD1-like spin-plane bias */
    in->b_body_nT[1] = -sin(psi) * B[0] - 5500.0;
    in->b_body_nT[2] = B[2];
    in->ref_valid = true;
    memcpy(in->b_ref_nT, B, sizeof B);
    ts_v3_set(in->sun_r, 1.0, 0.0, 0.0);
    in->dss_crossing = (k % 20) == 0;
    in->dss_word = 89u;
    in->rate_valid = true;
    in->rate_radps = w;
}

static ts_scdad_drv_output_t OUT;

static void seed(double w)
{
    ts_scdad_drv_config_default(&C);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_drv_init(&S, &C), TS_OK);
    uint8_t d[24];
    ts_put_f64(d, 0.1);
    ts_put_f64(d + 8, 1.45); /* 6.9 deg off +z */
    ts_put_f64(d + 16, w);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_tc(&S.m, &C.m, 0, TS_SCDAD_TC_SEED_AXIS, d, sizeof d), TS_OK);
}

static void run(double w, int mag_every, double seconds)
{
    ts_scdad_drv_input_t in;
    for (ts_time_us_t t = 0; t <= (ts_time_us_t)(seconds * 1e6); t += 100000) {
        frame(&in, t, w, mag_every);
        CU_ASSERT_EQUAL(ts_scdad_drv_step(&S, &C, t, &in, &OUT), TS_OK);
    }
}

static void test_decimated_set_and_stages(void)
{
    const double w = 30.0 * RPM;
    seed(w);
    run(w, 1, 15.5); /* 10 Hz magnetometer: 32 slots of 0.5 s from 156 samples */
    CU_ASSERT_EQUAL(S.n_sets, 1u);
    CU_ASSERT_EQUAL(S.set.valid_mask, 0xffffffffu);
    CU_ASSERT_EQUAL(S.stage, 1u); /* the chain has not run in the collecting frame */
    CU_ASSERT_EQUAL(S.n_fitted, 0u);
    ts_scdad_drv_input_t in;
    frame(&in, 15600000, w, 1);
    (void)ts_scdad_drv_step(&S, &C, 15600000, &in, &OUT);
    CU_ASSERT_EQUAL(S.n_fitted, 1u); /* stage 1: the fit */
    CU_ASSERT_EQUAL(S.set_status, TS_OK);
    CU_ASSERT_DOUBLE_EQUAL(S.m.mag.last_good.b_perp, 259.81, 0.5); /* mG: 25981 nT */
    CU_ASSERT_DOUBLE_EQUAL(S.m.mag.last_good.bias[0], 16.0, 0.3);
    CU_ASSERT_EQUAL(S.n_aspect, 0u);
    (void)ts_scdad_drv_step(&S, &C, 15700000, &in, &OUT);
    CU_ASSERT_EQUAL(S.n_aspect, 1u); /* stage 2: the magnetic aspect (60 deg) and Shuster */
    CU_ASSERT_DOUBLE_EQUAL(S.m.mag_aspect_rad * TS_RAD2DEG, 60.0, 0.5);
    CU_ASSERT_FALSE(ts_scdad_drv_valid(&S, &C, 15700000));
    CU_ASSERT_FALSE(OUT.valid);
    (void)ts_scdad_drv_step(&S, &C, 15800000, &in, &OUT);
    CU_ASSERT_EQUAL(S.n_est_ok, 1u); /* stage 3: the estimator, now valid */
    CU_ASSERT_TRUE(ts_scdad_drv_valid(&S, &C, 15800000));
    /* the step's output (issue 20: the module contract) is that estimate */
    CU_ASSERT_TRUE(OUT.valid);
    CU_ASSERT_EQUAL(memcmp(OUT.axis_r, S.m.est_out.axis_r, sizeof OUT.axis_r), 0);
    CU_ASSERT_EQUAL(OUT.omega_radps, S.m.est_out.x[2]);
    CU_ASSERT_EQUAL(ts_scdad_drv_step(&S, &C, 15900000, &in, NULL), TS_ERR_ARG);
    CU_ASSERT_FALSE(ts_scdad_drv_valid(&S, &C, 15800000 + INT64_C(1801000000)));
    /* a sample off its slot by more than dt/8 is not taken */
    const double x0 = S.set.x[3];
    S.collecting = true;
    S.t_set0_us = 100000000;
    frame(&in, 101500000 + 70000, w, 1);
    S.stage = 0u;
    (void)ts_scdad_drv_step(&S, &C, 101570000, &in, &OUT);
    CU_ASSERT_EQUAL(S.set.x[3], x0);
}

static void test_resonance_refused(void)
{
    const double w = 120.0 * RPM; /* a full turn per 0.5 s sample */
    seed(w);
    run(w, 5, 200.0); /* 2 Hz magnetometer, 4 sets */
    CU_ASSERT(S.n_sets >= 3u);
    CU_ASSERT(S.n_resonance >= 3u && S.n_resonance + 1u >= S.n_sets); /* every set that ran */
    CU_ASSERT_EQUAL(S.n_fitted, 0u);
    CU_ASSERT_EQUAL(S.set_status, TS_ERR_SINGULAR);
    CU_ASSERT_FALSE(ts_scdad_drv_valid(&S, &C, 200000000)); /* the seed is not an estimate */
}

/* The commanded axial dipole moves the estimator's axis as a residual moment of the same size. */
static void test_commanded_dipole_is_a_drift(void)
{
    ts_scdad_est_config_t c;
    ts_scdad_est_config_default(&c);
    ts_scdad_est_state_t a, b;
    const double ax[3] = {0.6, 0.0, 0.8};
    CU_ASSERT_EQUAL_FATAL(ts_scdad_est_seed(&a, &c, 0, ax, 3.0), TS_OK);
    b = a;
    a.x[3] = 12.0 / 13.4; /* 12 A m^2 coil as a residual moment */
    ts_scdad_est_input_t in;
    memset(&in, 0, sizeof in);
    ts_v3_set(in.b_ref_t, 0.0, 3e-5, 0.0);
    ts_scdad_est_output_t oa, ob, o0;
    CU_ASSERT_EQUAL(ts_scdad_est_step(&a, &c, 300000000, &in, &oa), TS_OK);
    in.p_cmd = 12.0 / 13.4;
    ts_scdad_est_state_t z = b;
    CU_ASSERT_EQUAL(ts_scdad_est_step(&b, &c, 300000000, &in, &ob), TS_OK);
    for (int i = 0; i < 3; i++)
        CU_ASSERT_DOUBLE_EQUAL(oa.axis_r[i], ob.axis_r[i], 1e-12);
    in.p_cmd = 0.0;
    CU_ASSERT_EQUAL(ts_scdad_est_step(&z, &c, 300000000, &in, &o0), TS_OK);
    CU_ASSERT(ts_v3_angle(o0.axis_r, ob.axis_r) > 1e-4); /* it did move the axis */
    in.p_cmd = NAN;
    CU_ASSERT_EQUAL(ts_scdad_est_step(&z, &c, 400000000, &in, &o0), TS_ERR_INVALID_INPUT);
}

extern const ts_app_ops_t ts_app_scd_ops;

/* The SCD app's hooks: off by default (no scdad fields), partial orbit / seed sets and a closed
 * manoeuvre without the estimator refused, a complete set accepted with its fields. */
static void test_app_hooks(void)
{
    static ts_scd_app_t app;
    ts_tm_field_t f[96];
    CU_ASSERT_EQUAL_FATAL(ts_scd_app_init(&app, 0, NULL, 0), TS_OK);
    const size_t n0 = ts_app_scd_ops.tm_fields(&app, f, 96);
    const ts_app_param_t part_orbit[] = {{"scdad.enabled", 1}, {"scdad.orbit_sma_km", 7115}};
    CU_ASSERT_EQUAL(ts_scd_app_init(&app, 0, part_orbit, 2), TS_ERR_ARG);
    const ts_app_param_t part_seed[] = {{"scdad.enabled", 1}, {"scdad.seed_ra_deg", 10}};
    CU_ASSERT_EQUAL(ts_scd_app_init(&app, 0, part_seed, 2), TS_ERR_ARG);
    const ts_app_param_t mnv_alone[] = {{"scdad.mnv_closed", 1}};
    CU_ASSERT_EQUAL(ts_scd_app_init(&app, 0, mnv_alone, 1), TS_ERR_ARG);
    const ts_app_param_t bad[] = {{"scdad.enabled", 1}, {"scdad.mnv_saa_max_deg", 200}};
    CU_ASSERT_EQUAL(ts_scd_app_init(&app, 0, bad, 2), TS_ERR_ARG);
    const ts_app_param_t ok[] = {
        {"scdad.enabled", 1},          {"scdad.orbit_sma_km", 7115}, {"scdad.orbit_inc_deg", 25},
        {"scdad.orbit_raan_deg", 186}, {"scdad.orbit_u0_deg", 116},  {"scdad.seed_ra_deg", 330},
        {"scdad.seed_dec_deg", 60},    {"scdad.seed_rpm", 69.5},     {"scdad.mnv_closed", 1}};
    CU_ASSERT_EQUAL_FATAL(ts_scd_app_init(&app, 0, ok, sizeof ok / sizeof ok[0]), TS_OK);
    const size_t n1 = ts_app_scd_ops.tm_fields(&app, f, 96);
    CU_ASSERT_EQUAL(n1, n0 + 28u);
    CU_ASSERT_STRING_EQUAL(f[n0].name, "scdad.est_valid");
    CU_ASSERT_EQUAL(f[n0].value, 0.0); /* seeded, no magnetic aspect yet: not an estimate */
    CU_ASSERT_TRUE(app.ad.drv.m.est.seeded);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"10 Hz decimated to the 2 Hz set; one stage per call", test_decimated_set_and_stages},
        {"2 Hz / 120 rpm resonance: refused, no estimate", test_resonance_refused},
        {"commanded axial dipole = residual moment in the propagation",
         test_commanded_dipole_is_a_drift},
        {"SCD app hooks: parameters checked, fields added only when enabled", test_app_hooks},
    };
    return TS_RUN_SUITE("scdad_drv", cases);
}
