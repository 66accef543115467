/* SCD application end to end in the executive: autonomy from synthetic sun-sensor crossings,
 * spin-plane coil torque sign, time-tagged spin-axis manoeuvre segments and their abort. */
#include <string.h>
#include "topspin/app_scd.h"
#include "topspin/codec.h"
#include "topspin/math.h"
#include "ts_test.h"

static const double RPM = TS_TWO_PI / 60.0;
static const ts_time_us_t T0 = INT64_C(800000000000000); /* ~2025 */

/* One 10 Hz frame of sensors for a spinner at rpm about +z in a constant inertial field. */
static void sensors_at(ts_scd_app_t *a, double t_s, double rpm, double *last_cross_rev)
{
    ts_sensors_t *sn = &a->sensors;
    double rev = rpm / 60.0 * t_s;
    sn->dss.valid = true;
    sn->dss.crossing = false;
    if (floor(rev) > *last_cross_rev) {
        *last_cross_rev = floor(rev);
        double t_cross = floor(rev) * 60.0 / rpm;
        sn->dss.crossing = true;
        sn->dss.t_crossing_us = T0 + (ts_time_us_t)llround(t_cross * 1e6);
        sn->dss.toggle_bit = (uint8_t)(((long)floor(rev) / 16) & 1);
        sn->dss.aspect_code = 80;
    }
    double th = TS_TWO_PI * rev; /* body x at angle th from the inertial X (field along X) */
    sn->mag.valid = true;
    sn->mag.t_us = T0 + (ts_time_us_t)llround(t_s * 1e6);
    ts_v3_set(sn->mag.b_body_nT, 30000 * cos(th), -30000 * sin(th), 20000);
}

static void test_autonomy_closed_frames(void)
{
    static ts_scd_app_t a;
    ts_tm_sink_t sink = {0}; /* the platform drains, the application never does */
    CU_ASSERT_EQUAL_FATAL(ts_scd_app_init(&a, T0, NULL, 0), TS_OK);
    double last = -1, torque_z = 0;
    int on_frames = 0;
    for (int k = 1; k <= 1200; k++) {
        double t = 0.1 * k;
        sensors_at(&a, t, 27.0, &last);
        CU_ASSERT_EQUAL(ts_scd_app_step(&a, T0 + k * 100000), TS_OK);
        ts_tm_drain(&a.exec.tm, &sink);
        /* spin torque of the commanded dipoles: T = m x B, z component */
        const ts_actuators_t *act = &a.actuators;
        const double *b = a.sensors.mag.b_body_nT;
        torque_z += act->coil_dipole_Am2[1] * b[1] - act->coil_dipole_Am2[2] * b[0];
        on_frames += act->coil_on[1];
        CU_ASSERT(!act->coil_on[2]); /* backup not selected */
    }
    double rate;
    CU_ASSERT(ts_scd_sun_rate(&a, &rate));
    TS_ASSERT_NEAR(rate / RPM, 27.0, 0.01);
    CU_ASSERT(a.auto_out.enable);
    CU_ASSERT(on_frames > 300);
    CU_ASSERT(torque_z > 0); /* spin up */
    CU_ASSERT(a.gyro_out.valid);
    TS_ASSERT_NEAR(a.gyro_out.rate_radps / RPM, 27.0, 0.1);
    CU_ASSERT(sink.packets > 100);
    CU_ASSERT_EQUAL(sink.bad, 0);
    CU_ASSERT_EQUAL(sink.seq_gaps, 0);
    /* 33 rpm: the autonomy releases */
    for (int k = 1201; k <= 1800; k++) {
        sensors_at(&a, 0.1 * k, 33.0, &last);
        (void)ts_scd_app_step(&a, T0 + k * 100000);
    }
    CU_ASSERT(!a.auto_out.enable);
    CU_ASSERT(!a.actuators.coil_on[1]);
    /* the sun sensor goes silent: rate invalid, electronics stay off */
    a.sensors.dss.valid = false;
    for (int k = 1801; k <= 6400; k++) /* beyond the toggle-bit timeout (400 s) too */
        (void)ts_scd_app_step(&a, T0 + k * 100000);
    CU_ASSERT(!ts_scd_sun_rate(&a, &rate));
    CU_ASSERT(!a.auto_out.enable);
}

static ts_tc_t segment_tc(ts_time_us_t t, uint16_t id, int8_t u, uint32_t dur_s)
{
    ts_tc_t tc = {t, TS_SPINCOIL_TC_MNV_SEGMENT, TS_SPINCOIL_TC_MNV_SEGMENT_LEN, {0}};
    ts_spincoil_tc_mnv_segment_encode(tc.data, id, u, dur_s);
    return tc;
}

/* Issue 19: in eclipse the magnetometer gyro still measures the spin (10 Hz, no reference
 * needed), but the autonomy acts only on the sun-sensor rate (meridian crossings, else toggle
 * bit): with that rate missing the electronics are inhibited, whatever the magnetometer says. */
static void test_autonomy_ignores_mag_rate(void)
{
    static ts_scd_app_t a;
    const ts_app_param_t p[] = {{"spincoil.mag_rate_hz", 10}};
    CU_ASSERT_EQUAL_FATAL(ts_scd_app_init(&a, T0, p, 1), TS_OK);
    double last = -1, rate;
    int k = 1;
    for (; k <= 1200; k++) {
        sensors_at(&a, 0.1 * k, 27.0, &last);
        (void)ts_scd_app_step(&a, T0 + k * 100000);
    }
    CU_ASSERT(a.auto_out.enable);
    for (; k <= 7000; k++) { /* eclipse: 580 s, beyond the toggle-bit timeout */
        sensors_at(&a, 0.1 * k, 27.0, &last);
        a.sensors.dss.valid = false;
        (void)ts_scd_app_step(&a, T0 + k * 100000);
    }
    CU_ASSERT(!ts_scd_sun_rate(&a, &rate));
    CU_ASSERT(a.gyro_out.valid); /* the magnetometer rate is there (27 rpm < 28) ... */
    TS_ASSERT_NEAR(a.gyro_out.rate_radps / RPM, 27.0, 0.05);
    CU_ASSERT(!a.auto_out.enable); /* ... but the autonomy is inhibited */
    CU_ASSERT(a.auto_out.inhibited);
    CU_ASSERT(!a.actuators.coil_on[1]);
}

static void test_timetagged_manoeuvre_and_abort(void)
{
    static ts_scd_app_t a;
    const ts_app_param_t p[] = {{"spincoil.mode", 0}, {"spincoil.m_c_Am2", 6}};
    CU_ASSERT_EQUAL_FATAL(ts_scd_app_init(&a, T0, p, 2), TS_OK);
    ts_time_us_t t = T0;
    ts_tc_t s1 = segment_tc(T0 + 10 * TS_US_PER_S, 3, +1, 20);
    ts_tc_t s2 = segment_tc(T0 + 30 * TS_US_PER_S, 3, -1, 20);
    ts_tc_t s3 = segment_tc(T0 + 60 * TS_US_PER_S, 3, +1, 20);
    CU_ASSERT_EQUAL(ts_exec_tc_timetag(&a.exec, &s1), TS_OK);
    CU_ASSERT_EQUAL(ts_exec_tc_timetag(&a.exec, &s2), TS_OK);
    CU_ASSERT_EQUAL(ts_exec_tc_timetag(&a.exec, &s3), TS_OK);
    CU_ASSERT_EQUAL(ts_scd_mnv_pending(&a.exec.ttq), 3);
    int8_t seen[80] = {0};
    for (int k = 1; k <= 550; k++) {
        t = T0 + k * 100000;
        (void)ts_scd_app_step(&a, t);
        if (k % 10 == 5)
            seen[k / 10] = (int8_t)(a.actuators.coil_dipole_Am2[0] > 0   ? 1
                                    : a.actuators.coil_dipole_Am2[0] < 0 ? -1
                                                                         : 0);
    }
    CU_ASSERT_EQUAL(seen[5], 0);
    CU_ASSERT_EQUAL(seen[15], 1);
    CU_ASSERT_EQUAL(seen[35], -1);
    TS_ASSERT_NEAR(a.actuators.coil_dipole_Am2[0], 0, 0); /* 55 s: between s2 and s3 */
    CU_ASSERT_EQUAL(ts_scd_mnv_pending(&a.exec.ttq), 1);
    CU_ASSERT_EQUAL(a.mnv.segments_done, 2);
    /* abort while s3 is still queued and after it started */
    for (int k = 551; k <= 650; k++)
        (void)ts_scd_app_step(&a, T0 + k * 100000);
    CU_ASSERT(a.mnv_out.active);
    TS_ASSERT_NEAR(a.actuators.coil_dipole_Am2[0], 6.0, 0);
    ts_tc_t s4 = segment_tc(T0 + 200 * TS_US_PER_S, 4, -1, 20);
    CU_ASSERT_EQUAL(ts_exec_tc_timetag(&a.exec, &s4), TS_OK);
    ts_tc_t abort_tc = {0, TS_SPINCOIL_TC_MNV_ABORT, 0, {0}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &abort_tc), TS_OK);
    CU_ASSERT_EQUAL(ts_scd_mnv_pending(&a.exec.ttq), 0);
    TS_ASSERT_NEAR(a.actuators.coil_dipole_Am2[0], 0, 0);
    for (int k = 651; k <= 2200; k++)
        (void)ts_scd_app_step(&a, T0 + k * 100000);
    CU_ASSERT(!a.mnv_out.active);
    CU_ASSERT_EQUAL(a.mnv.aborts, 1);
    /* bad telecommands are refused and change nothing */
    ts_tc_t bad = segment_tc(0, 1, 1, 0);
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &bad), TS_ERR_RANGE);
    ts_tc_t lim = {0, TS_SPINCOIL_TC_SET_RATE_LIMITS, 8, {0}};
    (void)ts_put_f32(lim.data, 33.0f);
    (void)ts_put_f32(&lim.data[4], 29.0f);
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &lim), TS_ERR_RANGE);
    TS_ASSERT_NEAR(a.auto_cfg.on_below_radps / RPM, 28.0, 1e-12);
    (void)ts_put_f32(lim.data, 25.0f);
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &lim), TS_OK);
    TS_ASSERT_NEAR(a.auto_cfg.on_below_radps / RPM, 25.0, 1e-6);
    ts_tc_t sel = {0, TS_SPINCOIL_TC_SELECT_COIL, 1, {1}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &sel), TS_OK);
    CU_ASSERT_EQUAL(a.sw.coil, 1);
    /* the opcode table checks length (TS_ERR_ARG) then range (TS_ERR_RANGE) before dispatch */
    ts_tc_t mode = {0, TS_SPINCOIL_TC_SET_MODE, 2, {2, 0}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &mode), TS_ERR_ARG);
    mode.len = 1;
    mode.data[0] = TS_SPINCOIL_AUTO_MODE_COUNT;
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &mode), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(a.autonomy.mode, TS_SPINCOIL_AUTO_OFF); /* unchanged (mode 0 at init) */
    sel.data[0] = 2;
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &sel), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(a.sw.coil, 1);
    ts_tc_t gate = {0, TS_SPINCOIL_TC_SET_GATE, 7, {0}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &gate), TS_ERR_ARG);
    gate.len = 8;
    (void)ts_put_f32(gate.data, 50.0f); /* on below off: refused */
    (void)ts_put_f32(&gate.data[4], 60.0f);
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &gate), TS_ERR_RANGE);
    TS_ASSERT_NEAR(a.sw_cfg.b_on_nT, 12000.0, 1e-9);
    ts_tc_t abort_len = {0, TS_SPINCOIL_TC_MNV_ABORT, 1, {0}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &abort_len), TS_ERR_ARG);
    ts_tc_t unknown = {0, 0x04EE, 0, {0}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &unknown), TS_ERR_UNKNOWN_OPCODE);
}

static void test_params(void)
{
    static ts_scd_app_t a;
    const ts_app_param_t bad[] = {{"spincoil.nope", 1}};
    CU_ASSERT_EQUAL(ts_scd_app_init(&a, T0, bad, 1), TS_ERR_ARG);
    const ts_app_param_t inv[] = {{"spincoil.on_rpm", 40}};
    CU_ASSERT_EQUAL(ts_scd_app_init(&a, T0, inv, 1), TS_ERR_ARG);
    const ts_app_param_t ok[] = {{"spincoil.mag_rate_hz", 2}, {"spincoil.coil", 1}};
    CU_ASSERT_EQUAL(ts_scd_app_init(&a, T0, ok, 2), TS_OK);
    CU_ASSERT_EQUAL(a.sw_cfg.sample_us, 500000);
    CU_ASSERT(a.gyro_cfg.require_ref);
    /* a manoeuvre table given as parameters is queued as time-tagged segments */
    const ts_app_param_t plan[] = {
        {"spincoil.plan_id", 9},     {"spincoil.plan_n", 2},  {"spincoil.seg0_t_s", 100},
        {"spincoil.seg0_dur_s", 50}, {"spincoil.seg0_u", -1}, {"spincoil.seg1_t_s", 150},
        {"spincoil.seg1_dur_s", 60}, {"spincoil.seg1_u", 1},
    };
    CU_ASSERT_EQUAL(ts_scd_app_init(&a, T0, plan, 8), TS_OK);
    /* contiguous (150 = 100 + 50): one block of two segments */
    CU_ASSERT_EQUAL(ts_scd_mnv_pending(&a.exec.ttq), 1);
    CU_ASSERT_EQUAL(a.exec.ttq.items[0].opcode, TS_SPINCOIL_TC_MNV_BLOCK);
    CU_ASSERT_EQUAL(a.exec.ttq.items[0].t_us, T0 + 100 * TS_US_PER_S);
    CU_ASSERT_EQUAL(a.exec.ttq.items[0].data[2], 2);
    CU_ASSERT_EQUAL(ts_scd_app_init(&a, T0, plan, 7), TS_ERR_ARG); /* seg1_u missing */
    const ts_app_param_t badseg[] = {{"spincoil.seg200_u", 1}};
    CU_ASSERT_EQUAL(ts_scd_app_init(&a, T0, badseg, 1), TS_ERR_ARG);
    const ts_app_ops_t *ops = ts_app_find("scd");
    CU_ASSERT_PTR_NOT_NULL_FATAL(ops);
    CU_ASSERT(ops->mem_bytes >= sizeof(ts_scd_app_t));
    ts_tm_field_t f[32];
    CU_ASSERT(ops->tm_fields(&a, f, 32) >= 16);
}

/* Issue 20: the estimator's telecommands 0x18xx go through the application's table (length, then
 * the scdad handler's own value checks); without the estimator the range is not handled. */
static void test_estimator_telecommands_in_the_table(void)
{
    static ts_scd_app_t a;
    CU_ASSERT_EQUAL_FATAL(ts_scd_app_init(&a, T0, NULL, 0), TS_OK);
    ts_tc_t seed = {0, TS_SCDAD_TC_SEED_AXIS, 24, {0}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &seed), TS_ERR_UNKNOWN_OPCODE);
    const ts_app_param_t on[] = {{"scdad.enabled", 1}};
    CU_ASSERT_EQUAL_FATAL(ts_scd_app_init(&a, T0, on, 1), TS_OK);
    CU_ASSERT_FALSE(a.ad.drv.m.est.seeded);
    seed.len = 23; /* the table refuses the length */
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &seed), TS_ERR_ARG);
    seed.len = 24;
    (void)ts_put_f64(seed.data, 0.1);
    (void)ts_put_f64(&seed.data[8], 2.0); /* |dec| > pi/2: the module refuses the value */
    (void)ts_put_f64(&seed.data[16], 3.0);
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &seed), TS_ERR_RANGE);
    CU_ASSERT_FALSE(a.ad.drv.m.est.seeded);
    (void)ts_put_f64(&seed.data[8], 1.2);
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &seed), TS_OK);
    CU_ASSERT_TRUE(a.ad.drv.m.est.seeded);
    ts_tc_t reset = {0, TS_SCDAD_TC_RESET, 0, {0}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &reset), TS_OK);
    CU_ASSERT_FALSE(a.ad.drv.m.est.seeded);
    ts_tc_t unknown = {0, 0x18EE, 0, {0}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&a.exec, &unknown), TS_ERR_UNKNOWN_OPCODE);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"autonomy and coil torque in the executive", test_autonomy_closed_frames},
        {"time-tagged manoeuvre segments and abort", test_timetagged_manoeuvre_and_abort},
        {"eclipse: the autonomy does not act on the magnetometer rate",
         test_autonomy_ignores_mag_rate},
        {"parameters and registry", test_params},
        {"estimator telecommands in the application's table",
         test_estimator_telecommands_in_the_table},
    };
    return TS_RUN_SUITE("scd_app", cases);
}
