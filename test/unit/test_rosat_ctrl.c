/* ROSAT wheel controller and cross-product unloading: hand-derived torques, wheel allocation,
 * survival sun pointing direction, shadow inhibit, the coil blanking window, bad input. */
#include <string.h>
#include "topspin/math.h"
#include "topspin/rosat_ctrl.h"
#include "ts_test.h"

static const double D2R = 3.14159265358979323846 / 180.0;

static ts_rosat_ctrl_config_t cfg(void)
{
    ts_rosat_ctrl_config_t c;
    memset(&c, 0, sizeof c);
    c.kp_Nm_per_rad = 2.0;
    c.kd_Nms_per_rad = 60.0;
    ts_v3_set(c.sun_axis_body, -1, 0, 0);
    c.n_wheels = 4; /* pyramid, 54.74 deg: axes (+-1, +-1, 1)/sqrt3 */
    double k = 1.0 / sqrt(3.0);
    for (int j = 0; j < 4; j++)
        ts_v3_set(c.wheel_axis_body[j], (j & 1) ? -k : k, (j & 2) ? -k : k, k);
    c.wheel_inertia_kgm2 = 0.1;
    c.torque_max_Nm = 0.2;
    c.unload_gain_per_s = 0.002;
    c.coil_max_Am2 = 400.0;
    c.inhibit_in_shadow = true;
    c.period_us = 120 * TS_US_PER_S;
    c.blank_us = 3 * TS_US_PER_S;
    return c;
}

static void test_unload_law(void)
{
    /* by hand: dh = x, B = B z: m = k (x cross z) B / B^2 = -k/B y; T = m x B = -k x */
    double dh[3] = {1, 0, 0}, b[3] = {0, 0, 30000}, m[3];
    CU_ASSERT_EQUAL(ts_rosat_ctrl_unload_dipole(m, dh, b, 0.01, 1e9), TS_OK);
    TS_ASSERT_NEAR(m[1], -0.01 / 30000e-9, 1e-9);
    TS_ASSERT_NEAR(m[0], 0.0, 1e-12);
    /* general: T = m x B = -k dh_perp for any dh, B */
    double dh2[3] = {0.3, -1.2, 0.7}, b2[3] = {12000, -25000, 31000}, T[3], bT[3], bu[3], dp[3];
    CU_ASSERT_EQUAL(ts_rosat_ctrl_unload_dipole(m, dh2, b2, 0.01, 1e9), TS_OK);
    ts_v3_scale(bT, 1e-9, b2);
    ts_v3_cross(T, m, bT);
    (void)ts_v3_unit(bu, b2);
    ts_v3_axpy(dp, -ts_v3_dot(dh2, bu), bu, dh2);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(T[i], -0.01 * dp[i], 1e-12);
    /* clamp keeps the direction */
    double m2[3];
    CU_ASSERT_EQUAL(ts_rosat_ctrl_unload_dipole(m2, dh2, b2, 0.01, 50.0), TS_OK);
    double mx = fmax(fabs(m2[0]), fmax(fabs(m2[1]), fabs(m2[2])));
    TS_ASSERT_NEAR(mx, 50.0, 1e-9);
    TS_ASSERT_NEAR(ts_v3_angle(m, m2), 0.0, 1e-9);
    double z[3] = {0, 0, 0};
    CU_ASSERT_EQUAL(ts_rosat_ctrl_unload_dipole(m2, dh2, z, 0.01, 50.0), TS_ERR_SINGULAR);
}

static ts_rosat_ctrl_input_t base_in(void)
{
    ts_rosat_ctrl_input_t in;
    memset(&in, 0, sizeof in);
    ts_quat_identity(in.q_body_eci);
    ts_quat_identity(in.q_target_eci);
    in.field_valid = in.wheels_valid = true;
    ts_v3_set(in.b_body_nT, 0, 20000, 20000);
    return in;
}

static void test_inertial_and_allocation(void)
{
    ts_rosat_ctrl_config_t c = cfg();
    ts_rosat_ctrl_state_t s;
    ts_rosat_ctrl_output_t o;
    CU_ASSERT_EQUAL_FATAL(ts_rosat_ctrl_init(&s, &c), TS_OK);
    ts_rosat_ctrl_input_t in = base_in();
    in.mode = TS_ROSAT_CTRL_INERTIAL;
    double z[3] = {0, 0, 1};
    /* body rotated +0.01 rad about z from the target: restoring torque -kp 0.01 z */
    ts_quat_from_axis_angle(in.q_body_eci, z, 0.01);
    ts_v3_set(in.w_body_radps, 1e-4, 0, 0);
    CU_ASSERT_EQUAL(ts_rosat_ctrl_step(&s, &c, 0, &in, &o), TS_OK);
    TS_ASSERT_NEAR(o.torque_body_Nm[2], -2.0 * 0.01, 1e-6);
    TS_ASSERT_NEAR(o.torque_body_Nm[0], -60.0 * 1e-4, 1e-9);
    TS_ASSERT_NEAR(o.torque_body_Nm[1], 0.0, 1e-12);
    TS_ASSERT_NEAR(o.att_err_rad, 0.01, 1e-9);
    /* the wheel torques reproduce it: -sum tau_j a_j */
    double sum[3] = {0, 0, 0};
    for (int j = 0; j < 4; j++)
        ts_v3_axpy(sum, -o.wheel_torque_Nm[j], c.wheel_axis_body[j], sum);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(sum[i], o.torque_body_Nm[i], 1e-12);
    /* saturation: a 1 rad error wants 2 Nm; wheels give <= 0.2 Nm each, direction kept */
    ts_quat_from_axis_angle(in.q_body_eci, z, 1.0);
    ts_v3_set(in.w_body_radps, 0, 0, 0);
    CU_ASSERT_EQUAL(ts_rosat_ctrl_step(&s, &c, 0, &in, &o), TS_OK);
    for (int j = 0; j < 4; j++)
        CU_ASSERT(fabs(o.wheel_torque_Nm[j]) <= 0.2 + 1e-12);
    CU_ASSERT(o.torque_body_Nm[2] < 0.0);
    TS_ASSERT_NEAR(fabs(o.torque_body_Nm[0]) + fabs(o.torque_body_Nm[1]), 0.0, 1e-12);
    CU_ASSERT_EQUAL(s.saturated, 1u);
}

static void test_sun_pointing(void)
{
    ts_rosat_ctrl_config_t c = cfg();
    c.kp_Nm_per_rad = 0.2; /* stay below the wheel torque limit */
    ts_rosat_ctrl_state_t s;
    ts_rosat_ctrl_output_t o;
    CU_ASSERT_EQUAL_FATAL(ts_rosat_ctrl_init(&s, &c), TS_OK);
    ts_rosat_ctrl_input_t in = base_in();
    in.mode = TS_ROSAT_CTRL_SUN;
    in.sun_valid = true;
    /* sun 30 deg off -x towards +y: rotating about +z... a x s = (-x) x (-cos x + sin y) = -sin z
     */
    ts_v3_set(in.sun_body, -cos(30 * D2R), sin(30 * D2R), 0);
    CU_ASSERT_EQUAL(ts_rosat_ctrl_step(&s, &c, 0, &in, &o), TS_OK);
    TS_ASSERT_NEAR(o.torque_body_Nm[2], -0.2 * sin(30 * D2R), 1e-12);
    TS_ASSERT_NEAR(o.att_err_rad, 30 * D2R, 1e-12);
    /* a positive rotation about z carries -x towards -y, away from the sun at +y: the torque
     * must be negative about z, as found */
    in.sun_valid = false; /* eclipse: rate damping only */
    ts_v3_set(in.w_body_radps, 0, 1e-3, 0);
    CU_ASSERT_EQUAL(ts_rosat_ctrl_step(&s, &c, 0, &in, &o), TS_OK);
    TS_ASSERT_NEAR(o.torque_body_Nm[1], -60.0 * 1e-3, 1e-12);
    in.mode = TS_ROSAT_CTRL_HOLD; /* survival in eclipse: nothing */
    CU_ASSERT_EQUAL(ts_rosat_ctrl_step(&s, &c, 0, &in, &o), TS_OK);
    CU_ASSERT_EQUAL(ts_v3_norm(o.torque_body_Nm), 0.0);
    CU_ASSERT(!o.coils_on && !o.unloading);
}

static void test_shadow_inhibit_and_blanking(void)
{
    ts_rosat_ctrl_config_t c = cfg();
    ts_rosat_ctrl_state_t s;
    ts_rosat_ctrl_output_t o;
    CU_ASSERT_EQUAL_FATAL(ts_rosat_ctrl_init(&s, &c), TS_OK);
    ts_rosat_ctrl_input_t in = base_in();
    in.mode = TS_ROSAT_CTRL_INERTIAL;
    in.wheel_speed_radps[0] = 100.0; /* 10 Nms on wheel 0 */
    CU_ASSERT_EQUAL(ts_rosat_ctrl_step(&s, &c, 10 * TS_US_PER_S, &in, &o), TS_OK);
    CU_ASSERT(o.unloading && o.coils_on);
    TS_ASSERT_NEAR(o.h_wheels_body_Nms[2], 10.0 / sqrt(3.0), 1e-12);
    in.in_shadow = true; /* the ROSAT fix */
    CU_ASSERT_EQUAL(ts_rosat_ctrl_step(&s, &c, 10 * TS_US_PER_S, &in, &o), TS_OK);
    CU_ASSERT(!o.unloading && !o.coils_on);
    CU_ASSERT_EQUAL(ts_v3_norm(o.coil_dipole_Am2), 0.0);
    c.inhibit_in_shadow = false; /* the flight version before the fix */
    CU_ASSERT_EQUAL(ts_rosat_ctrl_step(&s, &c, 10 * TS_US_PER_S, &in, &o), TS_OK);
    CU_ASSERT(o.unloading && o.coils_on);
    /* blanking: coils off in the last 3 s of every 120 s */
    int on = 0, off = 0;
    for (int k = 0; k < 2400; k++) {
        ts_time_us_t t = (ts_time_us_t)k * 100000;
        CU_ASSERT_EQUAL(ts_rosat_ctrl_step(&s, &c, t, &in, &o), TS_OK);
        ts_time_us_t ph = t % c.period_us;
        CU_ASSERT_EQUAL(o.coils_on, ph < c.period_us - c.blank_us);
        on += o.coils_on;
        off += !o.coils_on;
    }
    CU_ASSERT_EQUAL(off, 60);
    CU_ASSERT_EQUAL(on, 2340);
}

static void test_bad_input(void)
{
    ts_rosat_ctrl_config_t c = cfg();
    ts_rosat_ctrl_state_t s;
    ts_rosat_ctrl_output_t o;
    CU_ASSERT_EQUAL_FATAL(ts_rosat_ctrl_init(&s, &c), TS_OK);
    ts_rosat_ctrl_input_t in = base_in();
    in.mode = TS_ROSAT_CTRL_INERTIAL;
    in.q_body_eci[2] = NAN;
    CU_ASSERT_EQUAL(ts_rosat_ctrl_step(&s, &c, 0, &in, &o), TS_ERR_INVALID_INPUT);
    CU_ASSERT_EQUAL(ts_v3_norm(o.torque_body_Nm), 0.0);
    CU_ASSERT(!o.coils_on);
    ts_rosat_ctrl_config_t bad = c;
    bad.n_wheels = 2;
    CU_ASSERT_EQUAL(ts_rosat_ctrl_init(&s, &bad), TS_ERR_RANGE);
    bad = c;
    for (int j = 0; j < 4; j++) /* all wheels on one axis: torque cannot be allocated */
        ts_v3_set(bad.wheel_axis_body[j], 0, 0, 1);
    CU_ASSERT_EQUAL(ts_rosat_ctrl_init(&s, &bad), TS_ERR_RANGE);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"cross-product unloading law", test_unload_law},
        {"inertial hold and wheel allocation", test_inertial_and_allocation},
        {"survival sun pointing and eclipse hold", test_sun_pointing},
        {"unloading inhibited in shadow; coil blanking", test_shadow_inhibit_and_blanking},
        {"bad input", test_bad_input},
    };
    return TS_RUN_SUITE("rosat_ctrl", cases);
}
