/* Orbit propagator in the executive: uplink telecommand (accepted, refused), 1 Hz task,
 * telemetry packet contents. The expected state is the ts_orbit_propagate run over the same
 * nodes; the refused uplinks are hand-made (under the surface, hyperbolic, short). */
#include <math.h>
#include <string.h>
#include "topspin/exec.h"
#include "topspin/app_orbit.h"
#include "ts_test.h"

static ts_exec_t g_ex;
static ts_orbit_app_t g_app;
static ts_orbit_state_t g_ref;

static const ts_time_us_t T0 = INT64_C(820540800000000);

static void make_tc(ts_tc_t *tc, ts_time_us_t t, const double r[3], const double v[3])
{
    memset(tc, 0, sizeof *tc);
    tc->opcode = TS_TC_ORBIT_UPLINK;
    size_t n = ts_put_i64(tc->data, t);
    for (int i = 0; i < 3; i++)
        n += ts_put_f64(tc->data + n, r[i]);
    for (int i = 0; i < 3; i++)
        n += ts_put_f64(tc->data + n, v[i]);
    tc->len = (uint8_t)n;
}

static void setup(void)
{
    ts_orbit_config_t c;
    ts_orbit_config_default(&c);
    CU_ASSERT_EQUAL(ts_exec_init(&g_ex, TS_EXEC_DEFAULT_FRAME_US, 1, 0), TS_OK);
    CU_ASSERT_EQUAL(ts_orbit_app_init(&g_app, &c, 11), TS_OK);
    const ts_task_t task = {"orbit", 10, 0, ts_orbit_app_task, &g_app};
    CU_ASSERT_EQUAL(ts_exec_add_task(&g_ex, &task), TS_OK);
    const ts_tc_handler_t h = {0x0200, 0x02FF, ts_orbit_app_tc, &g_app};
    CU_ASSERT_EQUAL(ts_exec_add_tc_handler(&g_ex, &h), TS_OK);
}

static void test_uplink_task_telemetry(void)
{
    setup();
    const double r[3] = {7128.137, 0, 0}, v[3] = {0, 6.777297971613233, 3.160305945761589};
    ts_tc_t tc;
    /* before any state the task reports TS_ERR_STATE (called directly: no frame is run) */
    CU_ASSERT_EQUAL(ts_orbit_app_task(&g_app, &g_ex, T0 - 100000), TS_ERR_STATE);
    CU_ASSERT_EQUAL(g_app.out.status, TS_ERR_STATE);
    g_app.runs = 0;
    make_tc(&tc, T0, r, v);
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&g_ex, &tc), TS_OK);
    /* refused uplinks: under the surface, hyperbolic, wrong length; the state is kept */
    const double r_low[3] = {6000, 0, 0}, v_hyp[3] = {0, 11.0, 0};
    make_tc(&tc, T0 + 5, r_low, v);
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&g_ex, &tc), TS_ERR_RANGE);
    make_tc(&tc, T0 + 5, r, v_hyp);
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&g_ex, &tc), TS_ERR_RANGE);
    make_tc(&tc, T0 + 5, r, v);
    tc.len = 40;
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&g_ex, &tc), TS_ERR_ARG);
    CU_ASSERT_EQUAL(g_app.state.uplinks, 1);
    CU_ASSERT_EQUAL(g_app.state.uplinks_refused, 3);
    CU_ASSERT_EQUAL(g_app.state.epoch_us, T0);

    /* 10 Hz frames for 120 s: the task runs at 1 Hz */
    for (int k = 0; k <= 1200; k++)
        (void)ts_exec_step(&g_ex, T0 + k * TS_EXEC_DEFAULT_FRAME_US);
    CU_ASSERT(g_app.out.valid);
    CU_ASSERT_EQUAL(g_app.out.status, TS_OK);
    CU_ASSERT_EQUAL(g_app.out.t_us, T0 + 120 * TS_US_PER_S);
    double rr[3], vv[3];
    const ts_orbit_uplink_t u = {T0, {r[0], r[1], r[2]}, {v[0], v[1], v[2]}};
    CU_ASSERT_EQUAL(ts_orbit_propagate(&g_ref, &g_app.config, &u, 120.0, 12, rr, vv, NULL, NULL),
                    TS_OK);
    for (int i = 0; i < 3; i++) {
        TS_ASSERT_NEAR(g_app.out.r_eci_km[i], rr[i], 1e-9);
        TS_ASSERT_NEAR(g_app.out.v_eci_kmps[i], vv[i], 1e-12);
    }
    CU_ASSERT_EQUAL(g_app.state.steps, 12);

    /* the last telemetry packet carries that state */
    uint8_t pkt[TS_TM_HEADER_BYTES + TS_TM_MAX_PAYLOAD + 2], last[sizeof pkt];
    size_t len = 0, last_len = 0;
    int n_orbit = 0;
    while (ts_tm_pop(&g_ex.tm, pkt, sizeof pkt, &len) == TS_OK) {
        CU_ASSERT_EQUAL(ts_tm_check(pkt, len), TS_OK);
        if (pkt[0] == TS_TM_ORBIT && pkt[1] == TS_TM_ORBIT_STATE) {
            n_orbit++;
            memcpy(last, pkt, len);
            last_len = len;
        }
    }
    CU_ASSERT_EQUAL(n_orbit, 11); /* every 11 runs: runs 11, ..., 121 (t = 0 .. 120 s) */
    CU_ASSERT_EQUAL(ts_get_i64(last + 4), T0 + 120 * TS_US_PER_S);
    CU_ASSERT_EQUAL(last_len, TS_TM_HEADER_BYTES + TS_TM_ORBIT_STATE_LEN + 2);
    const uint8_t *p = last + TS_TM_HEADER_BYTES;
    CU_ASSERT_EQUAL(p[0], TS_OK);
    CU_ASSERT_EQUAL(p[1] & 1u, 1u);
    TS_ASSERT_NEAR(ts_get_f64(p + 2), rr[0], 1e-9);
    TS_ASSERT_NEAR(ts_get_f64(p + 2 + 40), vv[2], 1e-12);
    CU_ASSERT_EQUAL(ts_get_u32(p + 50), 12);
}

static void test_unknown_opcode(void)
{
    setup();
    ts_tc_t tc;
    memset(&tc, 0, sizeof tc);
    tc.opcode = 0x0202;
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&g_ex, &tc), TS_ERR_UNKNOWN_OPCODE);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"uplink_task_telemetry", test_uplink_task_telemetry},
        {"unknown_opcode", test_unknown_opcode},
    };
    return TS_RUN_SUITE("orbit_app", cases);
}
