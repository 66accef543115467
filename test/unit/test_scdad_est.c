/* Unit tests of the SCD spin-axis EKF and the module's telecommands/telemetry (issue 18 part 3):
 * propagation against the closed form for a constant field (the axis cones about B at
 * p_drift |B| / omega, the rate decays as exp(-p_decay |a x B|^2 t)), the apparent rate for a
 * field turning about the axis, gating, bad input keeping the state, telecommand validation. */
#include <math.h>
#include <string.h>
#include "topspin/codec.h"
#include "topspin/scdad.h"
#include "ts_test.h"

#define DEG (TS_PI / 180.0)

static void rodrigues(double out[3], const double v[3], const double k[3], double ang)
{
    double kxv[3];
    ts_v3_cross(kxv, k, v);
    const double kv = ts_v3_dot(k, v);
    for (int i = 0; i < 3; i++)
        out[i] = v[i] * cos(ang) + kxv[i] * sin(ang) + k[i] * kv * (1.0 - cos(ang));
}

static void test_propagation_closed_form(void)
{
    ts_scdad_est_config_t c;
    ts_scdad_est_config_default(&c);
    ts_scdad_est_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_scdad_est_init(&s, &c), TS_OK);
    const double a0[3] = {0.6, 0.0, 0.8}, w0 = 9.0;
    CU_ASSERT_EQUAL_FATAL(ts_scdad_est_seed(&s, &c, 0, a0, w0), TS_OK);
    s.x[3] = 0.06;  /* drift */
    s.x[4] = 200.0; /* decay */
    ts_scdad_est_input_t in;
    memset(&in, 0, sizeof in);
    ts_v3_set(in.b_ref_t, 1e-5, 2e-5, -2.5e-5);
    ts_scdad_est_output_t out;
    const double T = 86400.0;
    for (int i = 1; i <= 24; i++)
        CU_ASSERT_EQUAL_FATAL(
            ts_scdad_est_step(&s, &c, (ts_time_us_t)i * 3600 * TS_US_PER_S, &in, &out), TS_OK);
    double bu[3], axb[3], want[3];
    const double bn = ts_v3_norm(in.b_ref_t);
    (void)ts_v3_unit(bu, in.b_ref_t);
    ts_v3_cross(axb, a0, in.b_ref_t);
    const double lam = 200.0 * ts_v3_dot(axb, axb);
    const double wT = w0 * exp(-lam * T);
    /* precession angle: integral of p |B| / omega(t) dt, omega(t) = w0 exp(-lam t) */
    const double ang = -0.06 * bn * expm1(lam * T) / (lam * w0);
    rodrigues(want, a0, bu, ang);
    CU_ASSERT(fabs(ang) > 1.0 * DEG); /* 1.1 deg: the test sees a missing propagation */
    TS_ASSERT_NEAR(ts_v3_angle(out.axis_r, want), 0.0, 1e-4 * DEG);
    TS_ASSERT_NEAR(out.x[2], wT, 1e-9 * w0);
    CU_ASSERT(out.x[2] < w0 * 0.999);
    CU_ASSERT(out.sigma_axis_rad > 0.0 && isfinite(out.sigma_axis_rad));
}

static void test_apparent_rate(void)
{
    const double a[3] = {0, 0, 1}, r = 1e-3, t = 0.7;
    const double b[3] = {3e-5 * cos(r * t), 3e-5 * sin(r * t), 1e-5};
    const double bd[3] = {-3e-5 * r * sin(r * t), 3e-5 * r * cos(r * t), 0.0};
    TS_ASSERT_NEAR(ts_scdad_apparent_rate(a, b, bd, 9.0), 9.0 - r, 1e-15);
}

static void test_updates_gating_bad_input(void)
{
    ts_scdad_est_config_t c;
    ts_scdad_est_config_default(&c);
    ts_scdad_est_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_scdad_est_init(&s, &c), TS_OK);
    ts_scdad_est_input_t in;
    memset(&in, 0, sizeof in);
    ts_scdad_est_output_t out;
    CU_ASSERT_EQUAL(ts_scdad_est_step(&s, &c, 0, &in, &out), TS_ERR_STATE);
    const double a_true[3] = {0.0, 0.6, 0.8}, a_seed[3] = {0.05, 0.62, 0.78};
    CU_ASSERT_EQUAL_FATAL(ts_scdad_est_seed(&s, &c, 0, a_seed, 9.0), TS_OK);
    ts_v3_set(in.b_ref_t, 2e-5, 0.0, -2e-5);
    ts_v3_set(in.sun_r, 1.0, 0.0, 0.0);
    double bu[3];
    (void)ts_v3_unit(bu, in.b_ref_t);
    in.have_sun = in.have_mag = true;
    in.sun_aspect_rad = ts_v3_angle(a_true, in.sun_r);
    in.mag_aspect_rad = ts_v3_angle(a_true, bu);
    in.sigma_sun_rad = in.sigma_mag_rad = 0.3 * DEG;
    for (int i = 1; i <= 20; i++) /* two exact angles: the axis converges to a_true */
        CU_ASSERT_EQUAL(ts_scdad_est_step(&s, &c, i * 1000000, &in, &out), TS_OK);
    TS_ASSERT_NEAR(ts_v3_angle(out.axis_r, a_true), 0.0, 0.05 * DEG);
    CU_ASSERT(out.sigma_axis_rad < 1.0 * DEG);
    /* a gross outlier is gated, the state otherwise propagated */
    in.sun_aspect_rad += 30.0 * DEG;
    in.have_mag = false;
    CU_ASSERT_EQUAL(ts_scdad_est_step(&s, &c, 21000000, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(out.gated, 1u);
    CU_ASSERT_EQUAL(out.accepted, 0u);
    TS_ASSERT_NEAR(ts_v3_angle(out.axis_r, a_true), 0.0, 0.05 * DEG);
    /* bad input keeps the state */
    const ts_scdad_est_state_t copy = s;
    in.sun_aspect_rad = NAN;
    CU_ASSERT_EQUAL(ts_scdad_est_step(&s, &c, 22000000, &in, &out), TS_ERR_INVALID_INPUT);
    CU_ASSERT(memcmp(&s, &copy, sizeof s) == 0);
    in.sun_aspect_rad = 1.0;
    CU_ASSERT_EQUAL(ts_scdad_est_step(&s, &c, 1000, &in, &out), TS_ERR_INVALID_INPUT); /* past */
    CU_ASSERT(memcmp(&s, &copy, sizeof s) == 0);
    in.b_ref_t[0] = INFINITY;
    CU_ASSERT_EQUAL(ts_scdad_est_step(&s, &c, 22000000, &in, &out), TS_ERR_INVALID_INPUT);
    CU_ASSERT(memcmp(&s, &copy, sizeof s) == 0);
    const double zero[3] = {0, 0, 0};
    CU_ASSERT_EQUAL(ts_scdad_est_seed(&s, &c, 0, zero, 9.0), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_scdad_est_seed(&s, &c, 0, a_true, -1.0), TS_ERR_RANGE);
    ts_scdad_est_config_t b = c;
    b.p0[2] = 0.0;
    CU_ASSERT_EQUAL(ts_scdad_est_init(&s, &b), TS_ERR_RANGE);
}

static void test_telecommands_telemetry(void)
{
    ts_scdad_config_t c;
    ts_scdad_config_default(&c);
    ts_scdad_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_scdad_init(&s, &c), TS_OK);
    uint8_t d[24];
    ts_put_f64(d, 30.0 * DEG);
    ts_put_f64(d + 8, 100.0 * DEG); /* Dec beyond 90 */
    ts_put_f64(d + 16, 9.0);
    CU_ASSERT_EQUAL(ts_scdad_tc(&s, &c, 0, TS_SCDAD_TC_SEED_AXIS, d, 24), TS_ERR_RANGE);
    CU_ASSERT(!s.est.seeded);
    CU_ASSERT_EQUAL(ts_scdad_tc(&s, &c, 0, TS_SCDAD_TC_SEED_AXIS, d, 23), TS_ERR_ARG);
    ts_put_f64(d + 8, -20.0 * DEG);
    CU_ASSERT_EQUAL(ts_scdad_tc(&s, &c, 5, TS_SCDAD_TC_SEED_AXIS, d, 24), TS_OK);
    CU_ASSERT(s.est.seeded && s.att.have_axis);
    TS_ASSERT_NEAR(s.est.x[0], 30.0 * DEG, 1e-12);
    TS_ASSERT_NEAR(s.est.x[1], -20.0 * DEG, 1e-12);
    TS_ASSERT_NEAR(asin(s.att.axis_r[2]), -20.0 * DEG, 1e-12);
    uint8_t g[16];
    ts_put_f64(g, 25.0 * DEG);
    ts_put_f64(g + 8, 0.1);
    CU_ASSERT_EQUAL(ts_scdad_tc(&s, &c, 5, TS_SCDAD_TC_SET_GUARDS, g, 16), TS_OK);
    TS_ASSERT_NEAR(c.att.sun_b_guard_rad, 25.0 * DEG, 1e-15);
    TS_ASSERT_NEAR(c.att.coplanar_min, 0.1, 1e-15);
    ts_put_f64(g, 95.0 * DEG);
    CU_ASSERT_EQUAL(ts_scdad_tc(&s, &c, 5, TS_SCDAD_TC_SET_GUARDS, g, 16), TS_ERR_RANGE);
    TS_ASSERT_NEAR(c.att.sun_b_guard_rad, 25.0 * DEG, 1e-15); /* unchanged */
    ts_put_f64(g, NAN);
    CU_ASSERT_EQUAL(ts_scdad_tc(&s, &c, 5, TS_SCDAD_TC_SET_GUARDS, g, 16), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_scdad_tc(&s, &c, 5, 0x18ffu, NULL, 0), TS_ERR_UNKNOWN_OPCODE);
    /* telemetry: layout of scdad.h */
    s.sun_out.aspect_rad = 1.25;
    s.est_out.x[2] = 9.0;
    s.est_out.sigma[4] = 3.5;
    uint8_t tm[TS_SCDAD_TM_PAYLOAD_BYTES];
    CU_ASSERT_EQUAL(ts_scdad_tm_payload(&s, tm, sizeof tm - 1), 0u);
    CU_ASSERT_EQUAL(ts_scdad_tm_payload(&s, tm, sizeof tm), TS_SCDAD_TM_PAYLOAD_BYTES);
    TS_ASSERT_NEAR(ts_get_f32(tm), 1.25, 1e-6);
    TS_ASSERT_NEAR(ts_get_f32(tm + 4 * 10), 9.0, 1e-6);
    TS_ASSERT_NEAR(ts_get_f32(tm + 4 * 17), 3.5, 1e-6);
    CU_ASSERT_EQUAL((int8_t)tm[72], -1); /* no Shuster solution chosen yet */
    CU_ASSERT_EQUAL(ts_scdad_tc(&s, &c, 6, TS_SCDAD_TC_RESET, NULL, 0), TS_OK);
    CU_ASSERT(!s.est.seeded && !s.att.have_axis);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"propagation vs closed form (cone about B, exponential decay)",
         test_propagation_closed_form},
        {"apparent (field-relative) spin rate", test_apparent_rate},
        {"updates converge, outlier gated, bad input keeps state", test_updates_gating_bad_input},
        {"telecommands validated, telemetry layout", test_telecommands_telemetry},
    };
    return TS_RUN_SUITE("scdad_est", cases);
}
