/* INTERBALL application and its onboard orbit: the initial state parameters (all six or none,
 * refused under the surface), the propagated position the TS estimator uses (equal to a
 * stand-alone ts_orbit_propagate of the same state: the propagator itself is checked against
 * scipy in test_orbit / test_orbit_reference.py), the 0x0301 / 0x0201 uplinks, and an app
 * without any position (no reference vectors, no error). */
#include <math.h>
#include <string.h>
#include "topspin/app_interball.h"
#include "ts_test.h"

extern const ts_app_ops_t ts_app_interball_ops;

static ts_interball_app_t g_app;
static const ts_time_us_t T0 = INT64_C(827280069184000); /* 2026-03-20T12:00:00Z, TT */
/* an Auroral-like state: 500 km perigee, 20,000 km apogee, inclination 65 deg */
static const double R0[3] = {-671.529722637, -3541.799206706, -5857.770463389};
static const double V0[3] = {8.495747688775, 3.304716147034, -2.972084383608};

static void state_params(ts_app_param_t p[6], const double r[3], const double v[3])
{
    static const char *const keys[6] = {"orbit.r0_x_km",   "orbit.r0_y_km",   "orbit.r0_z_km",
                                        "orbit.v0_x_kmps", "orbit.v0_y_kmps", "orbit.v0_z_kmps"};
    for (int i = 0; i < 6; i++)
        p[i] = (ts_app_param_t){keys[i], i < 3 ? r[i] : v[i - 3]};
}

static double field(const char *name)
{
    ts_tm_field_t f[64];
    size_t n = ts_app_interball_ops.tm_fields(&g_app, f, 64);
    for (size_t i = 0; i < n; i++)
        if (strcmp(f[i].name, name) == 0)
            return f[i].value;
    CU_FAIL("telemetry field missing");
    return NAN;
}

static int g_frame; /* frames run since the last init */

static void run_frames(int n)
{
    for (int k = 0; k < n; k++) {
        g_frame++;
        CU_ASSERT_EQUAL(ts_interball_app_step(&g_app, T0 + (ts_time_us_t)g_frame * 100000), TS_OK);
    }
}

static void test_initial_state_is_propagated(void)
{
    ts_app_param_t p[7];
    state_params(p, R0, V0);
    p[6] = (ts_app_param_t){"orbit.zonal_degree", 2.0};
    CU_ASSERT_EQUAL_FATAL(ts_interball_app_init(&g_app, T0, p, 7), TS_OK);
    g_frame = 0;
    run_frames(6000); /* 600 s */
    CU_ASSERT_EQUAL(field("orbit.valid"), 1.0);
    /* the same state through the stand-alone propagator, same force model (J2 about the pole of
     * date + Sun + Moon) */
    ts_orbit_config_t c;
    ts_orbit_config_default(&c);
    c.forces.flags |= TS_ORBIT_F_POLE_OF_DATE; /* the app's zonals are about the pole of date */
    static ts_orbit_state_t ref;
    const ts_orbit_uplink_t u = {T0, {R0[0], R0[1], R0[2]}, {V0[0], V0[1], V0[2]}};
    double r[3], v[3];
    CU_ASSERT_EQUAL(ts_orbit_propagate(&ref, &c, &u, 600.0, 60, r, v, NULL, NULL), TS_OK);
    TS_ASSERT_NEAR(field("orbit.r_x_km"), r[0], 1e-6);
    TS_ASSERT_NEAR(field("orbit.r_y_km"), r[1], 1e-6);
    TS_ASSERT_NEAR(field("orbit.r_z_km"), r[2], 1e-6);
    /* and it moved: about |v| x 600 s along the orbit */
    double d[3];
    ts_v3_sub(d, r, R0);
    CU_ASSERT_TRUE(ts_v3_norm(d) > 3000.0);
    CU_ASSERT_EQUAL(field("orbit.steps"), 60.0);
}

static void test_state_parameters_all_or_none(void)
{
    ts_app_param_t p[6];
    state_params(p, R0, V0);
    CU_ASSERT_EQUAL(ts_interball_app_init(&g_app, T0, p, 5), TS_ERR_ARG); /* v0_z missing */
    const double under[3] = {3000.0, 0.0, 0.0};                           /* inside the Earth */
    state_params(p, under, V0);
    CU_ASSERT_EQUAL(ts_interball_app_init(&g_app, T0, p, 6), TS_ERR_ARG);
    const ts_app_param_t bad = {"orbit.zonal_degree", 5.0};
    CU_ASSERT_EQUAL(ts_interball_app_init(&g_app, T0, &bad, 1), TS_ERR_ARG);
}

static void test_uplink_without_initial_state(void)
{
    CU_ASSERT_EQUAL_FATAL(ts_interball_app_init(&g_app, T0, NULL, 0), TS_OK);
    g_frame = 0;
    run_frames(10); /* no position at all: no orbit, and not an error */
    CU_ASSERT_EQUAL(field("orbit.valid"), 0.0);
    CU_ASSERT_EQUAL(g_app.step_errors, 0u);
    ts_tc_t tc;
    memset(&tc, 0, sizeof tc);
    tc.opcode = TS_TOS_TC_SET_ORBIT; /* INTERBALL's own opcode for the same 56-byte uplink */
    size_t n = ts_put_i64(tc.data, T0 + 1000000);
    for (int i = 0; i < 3; i++)
        n += ts_put_f64(tc.data + n, R0[i]);
    for (int i = 0; i < 3; i++)
        n += ts_put_f64(tc.data + n, V0[i]);
    tc.len = (uint8_t)n;
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&g_app.exec, &tc), TS_OK);
    run_frames(20);
    CU_ASSERT_EQUAL(field("orbit.valid"), 1.0);
    tc.len = 55; /* short: refused, the state kept */
    CU_ASSERT_NOT_EQUAL(ts_exec_tc_immediate(&g_app.exec, &tc), TS_OK);
    CU_ASSERT_EQUAL(field("orbit.valid"), 1.0);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"initial state is propagated", test_initial_state_is_propagated},
        {"state parameters all or none", test_state_parameters_all_or_none},
        {"uplink without initial state", test_uplink_without_initial_state},
    };
    return TS_RUN_SUITE("interball_app", cases);
}
