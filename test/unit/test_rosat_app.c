/* ROSAT application: parameters, telecommand validation, mode logic (survival in eclipse,
 * FDIR fallback), shadow-inhibited unloading, rate-source switch telemetry. */
#include <string.h>
#include "topspin/ephem.h"
#include "topspin/igrf.h"
#include "topspin/math.h"
#include "topspin/app_rosat.h"
#include "ts_test.h"

static ts_rosat_app_t g_app;
static const ts_time_us_t T0 = INT64_C(827290000000000);

/* Sunlit or shadowed pool: body = eci, sun along -x (the array axis points at it). */
static void pool(ts_rosat_app_t *a, bool shadow, int n_gyro)
{
    ts_sensors_t *se = &a->sensors;
    memset(se, 0, sizeof *se);
    se->ref.sun_valid = se->ref.field_valid = se->ref.pos_valid = true;
    ts_v3_set(se->ref.sun_eci, -1, 0, 0);
    ts_v3_set(se->ref.b_eci_nT, 10000, 20000, -15000);
    ts_v3_set(se->ref.r_eci_km, shadow ? 6958.0 : -6958.0, 0, 0); /* +x is behind the Earth */
    se->sun2.valid = !shadow;
    ts_v3_set(se->sun2.s_body, -1, 0, 0);
    se->mag.valid = true;
    ts_v3_copy(se->mag.b_body_nT, se->ref.b_eci_nT);
    se->gyro.n = 3;
    /* live sensors: every sample differs a little (a frozen output is an FDIR fault) */
    static unsigned frame;
    frame++;
    for (int i = 0; i < 3; i++) {
        se->gyro.valid[i] = i < n_gyro;
        se->gyro.rate_radps[i] = 1e-9 * (double)(frame % 7u);
    }
    se->mag.b_body_nT[0] += (double)(frame % 3u);
    se->wheels.valid = true;
    se->wheels.n = 4;
    for (int j = 0; j < 4; j++)
        se->wheels.speed_radps[j] = 50.0; /* momentum to unload */
}

static ts_status_t tc(uint16_t op, const uint8_t *d, uint8_t len)
{
    ts_tc_t t;
    memset(&t, 0, sizeof t);
    t.opcode = op;
    t.len = len;
    memcpy(t.data, d, len);
    return ts_exec_tc_immediate(&g_app.exec, &t);
}

static void test_params(void)
{
    ts_app_param_t ok[] = {
        {"rosat.mode", 1}, {"rosat.mag_period_s", 10}, {"rosat.q0_w", 1.0}, {"rosat.Jzz", 7000}};
    CU_ASSERT_EQUAL(ts_rosat_app_init(&g_app, T0, ok, 4), TS_OK);
    CU_ASSERT_EQUAL(g_app.exec.mode, TS_ROSAT_MODE_SURVEILLANCE);
    CU_ASSERT_EQUAL(g_app.rs_cfg.inertia_kgm2.m[2][2], 7000.0);
    ts_app_param_t unknown[] = {{"no_such_key", 1}};
    CU_ASSERT_EQUAL(ts_rosat_app_init(&g_app, T0, unknown, 1), TS_ERR_ARG);
    ts_app_param_t bad[] = {{"rosat.mode", 7}};
    CU_ASSERT_EQUAL(ts_rosat_app_init(&g_app, T0, bad, 1), TS_ERR_RANGE);
    ts_app_param_t badp[] = {{"rosat.blank_s", 500}}; /* window longer than the period */
    CU_ASSERT_EQUAL(ts_rosat_app_init(&g_app, T0, badp, 1), TS_ERR_RANGE);
    CU_ASSERT_PTR_EQUAL(ts_app_find("rosat"), &ts_app_rosat_ops);
}

static void test_telecommands(void)
{
    CU_ASSERT_EQUAL_FATAL(ts_rosat_app_init(&g_app, T0, NULL, 0), TS_OK);
    uint8_t zero = 0, two = 0x03, big = 0x1F;
    CU_ASSERT_EQUAL(tc(TS_TC_ROSAT_GYRO_MASK, &zero, 1), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(tc(TS_TC_ROSAT_GYRO_MASK, &big, 1), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(tc(TS_TC_ROSAT_GYRO_MASK, &two, 1), TS_OK);
    CU_ASSERT_EQUAL(g_app.rs_cfg.gyro_enable_mask, 0x03);
    uint8_t q[32];
    for (int i = 0; i < 4; i++)
        (void)ts_put_f64(&q[8 * i], 0.0);
    CU_ASSERT_EQUAL(tc(TS_TC_ROSAT_SET_ATT, q, 32), TS_ERR_RANGE); /* zero quaternion refused */
    CU_ASSERT_EQUAL(g_app.att.q_body_eci[0], 1.0);                 /* kept */
    (void)ts_put_f64(&q[0], 0.6);
    (void)ts_put_f64(&q[24], 0.8);
    CU_ASSERT_EQUAL(tc(TS_TC_ROSAT_SET_ATT, q, 31), TS_ERR_ARG);
    CU_ASSERT_EQUAL(tc(TS_TC_ROSAT_SET_ATT, q, 32), TS_OK);
    TS_ASSERT_NEAR(g_app.att.q_body_eci[3], 0.8, 1e-15);
    uint8_t lim[8];
    (void)ts_put_f64(lim, -1.0);
    CU_ASSERT_EQUAL(tc(TS_TC_ROSAT_UPDATE_LIMIT, lim, 8), TS_ERR_RANGE);
    uint8_t two_v = 2;
    CU_ASSERT_EQUAL(tc(TS_TC_ROSAT_UNLOAD_SHADOW, &two_v, 1), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(tc(0x05FF, &two_v, 1), TS_ERR_UNKNOWN_OPCODE);
}

/* One frame through the executive only (telemetry left in the buffer); count rate-source switch
 * packets (TS_TM_ROSAT subtype 1) that record a switch away from GYRO. */
static int step_count_switch_packets(ts_time_us_t t)
{
    CU_ASSERT_EQUAL(ts_exec_step(&g_app.exec, t), TS_OK);
    uint8_t pkt[TS_TM_HEADER_BYTES + TS_TM_MAX_PAYLOAD + 2];
    size_t len;
    int n = 0;
    while (ts_tm_pop(&g_app.exec.tm, pkt, sizeof pkt, &len) == TS_OK) {
        CU_ASSERT_EQUAL(ts_tm_check(pkt, len), TS_OK);
        if (ts_tm_is(pkt, len, TS_TM_ROSAT, 1) && pkt[TS_TM_HEADER_BYTES] == TS_ROSAT_RATE_GYRO &&
            pkt[TS_TM_HEADER_BYTES + 2] == TS_ROSAT_SW_GYROS)
            n++;
    }
    return n;
}

/* SURVEILLANCE with three gyros along body x, y, z (the mounting is configuration). */
static ts_status_t init_xyz(void)
{
    const ts_app_param_t p[] = {{"rosat.mode", 1},         {"rosat.gyro1_axis_x", 0},
                                {"rosat.gyro1_axis_y", 1}, {"rosat.gyro1_axis_z", 0},
                                {"rosat.gyro2_axis_x", 0}, {"rosat.gyro2_axis_y", 0},
                                {"rosat.gyro2_axis_z", 1}};
    return ts_rosat_app_init(&g_app, T0, p, sizeof p / sizeof p[0]);
}

/* Issue 20: the gyro mounting is configuration (the sample carries rates only): the same rates
 * read through the configured axes (x, y, z) and through the default ones (x, s, y) differ. */
static void test_gyro_axes_are_configuration(void)
{
    CU_ASSERT_EQUAL_FATAL(init_xyz(), TS_OK);
    CU_ASSERT_EQUAL(g_app.cfg.gyro_axis_body[1][1], 1.0);
    double w[2][3];
    const ts_app_param_t dflt[] = {{"rosat.mode", 1}};
    for (int run = 0; run < 2; run++) {
        CU_ASSERT_EQUAL_FATAL(run ? ts_rosat_app_init(&g_app, T0, dflt, 1) : init_xyz(), TS_OK);
        ts_time_us_t t = T0;
        for (int k = 0; k < 30; k++, t += 100000) {
            pool(&g_app, false, 3);
            for (int i = 0; i < 3; i++) { /* gyro rates (1, 2, 3) mrad/s, live (FDIR) */
                g_app.sensors.gyro.rate_radps[i] = 1e-3 * (i + 1) + 1e-12 * k;
            }
            CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t), TS_OK);
        }
        ts_v3_copy(w[run], g_app.rs_out.w_body_radps);
    }
    TS_ASSERT_NEAR(w[0][1], 2e-3, 1e-6); /* gyro 1 read along body y, as configured */
    TS_ASSERT_NEAR(w[1][1], 3e-3, 1e-6); /* default mounting: gyro 2 is the y gyro */
    /* a mounting axis must be a unit vector; only gyros 0..3 and components x, y, z exist */
    const ts_app_param_t bad[] = {{"rosat.gyro1_axis_y", 2.0}};
    CU_ASSERT_EQUAL(ts_rosat_app_init(&g_app, T0, bad, 1), TS_ERR_RANGE);
    const ts_app_param_t gyro4[] = {{"rosat.gyro4_axis_x", 1.0}};
    CU_ASSERT_EQUAL(ts_rosat_app_init(&g_app, T0, gyro4, 1), TS_ERR_ARG);
    const ts_app_param_t comp_w[] = {{"rosat.gyro0_axis_w", 1.0}};
    CU_ASSERT_EQUAL(ts_rosat_app_init(&g_app, T0, comp_w, 1), TS_ERR_ARG);
}

static void test_modes_and_unloading(void)
{
    CU_ASSERT_EQUAL_FATAL(init_xyz(), TS_OK);
    ts_time_us_t t = T0;
    for (int k = 0; k < 50; k++, t += 100000) {
        pool(&g_app, false, 3);
        CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t), TS_OK);
    }
    CU_ASSERT_EQUAL(g_app.rs.src, TS_ROSAT_RATE_GYRO);
    CU_ASSERT(g_app.ctrl_out.unloading); /* sunlit: unloading active */
    CU_ASSERT(!g_app.in_shadow);
    /* a gyro fails: switch away from GYRO, logged and telemetered */
    uint32_t n0 = g_app.rs.n_switches;
    int packets = 0;
    for (int k = 0; k < 50; k++, t += 100000) {
        pool(&g_app, false, 2);
        packets += step_count_switch_packets(t);
    }
    CU_ASSERT(g_app.rs.n_switches > n0);
    CU_ASSERT_NOT_EQUAL(g_app.rs.src, TS_ROSAT_RATE_GYRO);
    CU_ASSERT_EQUAL(packets, 1); /* exactly one GYRO -> x switch, telemetered */
    /* shadow: unloading inhibited (default) */
    for (int k = 0; k < 20; k++, t += 100000) {
        pool(&g_app, true, 2);
        CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t), TS_OK);
    }
    CU_ASSERT(g_app.in_shadow);
    CU_ASSERT(!g_app.ctrl_out.unloading && !g_app.actuators.coil_on[0]);
    uint8_t allow = 0;
    CU_ASSERT_EQUAL(tc(TS_TC_ROSAT_UNLOAD_SHADOW, &allow, 1), TS_OK);
    pool(&g_app, true, 2);
    CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t), TS_OK);
    t += 100000;
    CU_ASSERT(g_app.ctrl_out.unloading);
    /* survival in eclipse: no control, wheels at constant speed, no unloading */
    CU_ASSERT_EQUAL(ts_exec_set_mode(&g_app.exec, TS_ROSAT_MODE_SURVIVAL, 0), TS_OK);
    pool(&g_app, true, 2);
    CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t), TS_OK);
    t += 100000;
    for (int j = 0; j < 4; j++)
        CU_ASSERT_EQUAL(g_app.actuators.wheel_torque_Nm[j], 0.0);
    CU_ASSERT(!g_app.actuators.coil_on[0]);
}

static void test_fdir_fallback(void)
{
    CU_ASSERT_EQUAL_FATAL(init_xyz(), TS_OK);
    ts_time_us_t t = T0;
    pool(&g_app, false, 2);
    CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t), TS_OK);
    CU_ASSERT_EQUAL(g_app.exec.mode, TS_ROSAT_MODE_SURVEILLANCE);
    /* the sun sensor sees the sun 20 deg away from where the estimate expects it */
    pool(&g_app, false, 2);
    ts_v3_set(g_app.sensors.sun2.s_body, -cos(20 * TS_DEG2RAD), sin(20 * TS_DEG2RAD), 0);
    CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t + 100000), TS_OK);
    CU_ASSERT_EQUAL(g_app.exec.mode, TS_ROSAT_MODE_SURVIVAL);
    ts_mode_transition_t tr;
    CU_ASSERT_EQUAL(ts_exec_mode_log_get(&g_app.exec, 0, &tr), TS_OK);
    CU_ASSERT_EQUAL(tr.reason, 0x0550);
    /* bad input: NaN gyro and field never reach the estimate */
    pool(&g_app, false, 2);
    g_app.sensors.gyro.rate_radps[0] = NAN;
    g_app.sensors.mag.b_body_nT[1] = NAN;
    CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t + 200000), TS_OK);
    for (int i = 0; i < 4; i++)
        CU_ASSERT(isfinite(g_app.att.q_body_eci[i]));
    CU_ASSERT(ts_v3_is_finite(g_app.rs_out.w_body_radps));
}

static void test_onboard_reference(void)
{
    /* the pool gives only the position (circular 580 km orbit): the reference layer gives the field
     * from
     * the onboard IGRF (degree 8, once per second, extrapolated) and the sun from the ephemeris;
     * the input pool itself is never written (issue 20).
     * Between evaluations the extrapolated field must stay within 1 nT of a direct synthesis
     * (second-order term: 0.5 (2 w_orb)^2 |B| (1 s)^2 ~ 0.1 nT). */
    CU_ASSERT_EQUAL_FATAL(ts_rosat_app_init(&g_app, T0, NULL, 0), TS_OK);
    const double a = 6958.137, n = sqrt(398600.4418 / (a * a * a));
    double worst = 0.0;
    for (int k = 0; k < 100; k++) {
        ts_time_us_t t = T0 + (ts_time_us_t)k * 100000;
        pool(&g_app, false, 2);
        g_app.sensors.ref.field_valid = g_app.sensors.ref.sun_valid = false;
        double u = n * 0.1 * k;
        ts_v3_set(g_app.sensors.ref.r_eci_km, a * cos(u), a * sin(u) * 0.6, a * sin(u) * 0.8);
        CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t), TS_OK);
        CU_ASSERT(g_app.ref.field_valid && g_app.ref.sun_valid);
        CU_ASSERT(!g_app.sensors.ref.field_valid && !g_app.sensors.ref.sun_valid); /* pool kept */
        double b[3], d[3], s[3];
        CU_ASSERT_EQUAL(ts_igrf_eci(&ts_igrf14_model, t, 8, g_app.sensors.ref.r_eci_km, b), TS_OK);
        ts_v3_sub(d, b, g_app.ref.b_eci_nT);
        if (k >= 10) /* after the second evaluation */
            worst = fmax(worst, ts_v3_norm(d));
        ts_sun_eci(t, s, NULL);
        CU_ASSERT(ts_v3_angle(s, g_app.ref.sun_eci) < 1e-3); /* 10 s hold: < 0.06 deg */
    }
    CU_ASSERT(worst < 1.0);
    CU_ASSERT(worst > 0.0); /* really extrapolated, not evaluated every frame */
    CU_ASSERT_EQUAL(g_app.status_errors, 0u);
}

/* The sun sensor samples at 5 Hz, the AMCS frame at 10 Hz: a frame without a sample keeps the
 * sun-rate pair, so the SUN rate source is selected with two gyros (it never was while every
 * empty frame dropped the pair); a sun unseen for sun_lost_us loses it. */
static void test_sun_rate_from_a_slower_sensor(void)
{
    CU_ASSERT_EQUAL_FATAL(init_xyz(), TS_OK);
    ts_time_us_t t = T0;
    for (int k = 0; k < 150; k++, t += 100000) {
        pool(&g_app, false, 2);
        g_app.sensors.sun2.valid = (k % 2) == 0;
        CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t), TS_OK);
    }
    CU_ASSERT_EQUAL(g_app.rs.src, TS_ROSAT_RATE_SUN);
    for (int k = 0; k < 30; k++, t += 100000) { /* 3 s without a sun sample (lost after 1 s) */
        pool(&g_app, false, 2);
        g_app.sensors.sun2.valid = false;
        CU_ASSERT_EQUAL(ts_rosat_app_step(&g_app, t), TS_OK);
    }
    CU_ASSERT_NOT_EQUAL(g_app.rs.src, TS_ROSAT_RATE_SUN);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"parameters", test_params},
        {"telecommand validation", test_telecommands},
        {"modes, gyro loss, shadow-inhibited unloading", test_modes_and_unloading},
        {"FDIR fallback to survival, bad input", test_fdir_fallback},
        {"onboard field and sun when the pool has only the position", test_onboard_reference},
        {"gyro mounting axes are configuration", test_gyro_axes_are_configuration},
        {"sun rate from a sensor slower than the frame", test_sun_rate_from_a_slower_sensor},
    };
    return TS_RUN_SUITE("rosat_app", cases);
}
