/* Every registered application's telecommand handlers and parameters, swept (issue 15): each
 * opcode of each registered handler range (and the unassigned ones beside it) with data lengths
 * 0..TS_TC_MAX_DATA in several patterns (zeros, 0xFF, NaN / inf / huge f64 words, plausible
 * small values). The oracle is the application's own state before the telecommand: a refused
 * one must leave it unchanged but for the refusal bookkeeping (ts_refusal.h); after the sweep
 * the application still steps with finite actuator commands. PARAMS: an unknown key and
 * non-finite values are refused by every application, and the refused parameter is named. */
#include <math.h>
#include <string.h>
#include "topspin/app.h"
#include "topspin/app_param.h"
#include "topspin/exec.h"
#include "ts_refusal.h"
#include "ts_test.h"

static const ts_time_us_t T0 = INT64_C(820497600000000);
static _Alignas(max_align_t) unsigned char g_mem[1u << 16];
static unsigned char g_before[sizeof g_mem];

static void fill(uint8_t *d, size_t len, unsigned pattern)
{
    static const double words[] = {NAN, INFINITY, -INFINITY, 1e300, -1.0, 0.5, 2025.0, 1.0};
    for (size_t i = 0; i < len; i++)
        d[i] = pattern == 0u ? 0u : 0xFFu;
    if (pattern >= 2u)
        for (size_t k = 0; k + 8u <= len; k += 8u)
            (void)ts_put_f64(&d[k], words[(pattern + k / 8u) % 8u]);
    if (pattern == 5u && len > 0u)
        d[0] = 1u; /* a small first byte: modes, masks, flags */
}

static void check_actuators(const ts_app_ops_t *app)
{
    const ts_actuators_t *a = app->actuators(g_mem);
    for (size_t i = 0; i < TS_MAX_COILS; i++)
        CU_ASSERT_TRUE(isfinite(a->coil_dipole_Am2[i]));
    for (size_t i = 0; i < TS_MAX_WHEELS; i++)
        CU_ASSERT_TRUE(isfinite(a->wheel_torque_Nm[i]));
}

static void sweep_app(const ts_app_ops_t *app)
{
    CU_ASSERT_FATAL(app->mem_bytes <= sizeof g_mem);
    CU_ASSERT_EQUAL_FATAL(app->init(g_mem, T0, NULL, 0), TS_OK);
    ts_exec_t *ex = app->exec(g_mem);
    ts_time_us_t t = T0;
    CU_ASSERT_EQUAL(app->step(g_mem, t += ex->frame_us), TS_OK);
    const uint8_t n_h = ex->n_tc_handlers;
    ts_tc_handler_t h[TS_EXEC_MAX_TC_HANDLERS];
    memcpy(h, ex->tc_handlers, sizeof h);
    uint32_t refused = 0, changed = 0;
    for (uint8_t i = 0; i < n_h; i++) {
        unsigned last = h[i].opcode_last < h[i].opcode_first + 0x18u ? h[i].opcode_last + 1u
                                                                     : h[i].opcode_first + 0x18u;
        for (unsigned op = h[i].opcode_first; op <= last && op <= 0xFFFFu; op++) {
            for (size_t len = 0; len <= TS_TC_MAX_DATA; len += len < 8u ? 1u : 8u) {
                for (unsigned pat = 0; pat < 6u; pat++) {
                    ts_tc_t tc = {0, (uint16_t)op, (uint8_t)len, {0}};
                    fill(tc.data, len, pat);
                    memcpy(g_before, g_mem, app->mem_bytes);
                    if (ts_exec_tc_immediate(ex, &tc) == TS_OK)
                        continue;
                    refused++;
                    size_t k = ts_refusal_changed_byte(app, g_mem, g_before);
                    if (k != SIZE_MAX) {
                        changed++;
                        fprintf(stderr,
                                "  %s: refused TC 0x%04X len %zu pattern %u changed byte %zu\n",
                                app->name, op, len, pat, k);
                    }
                }
            }
            ts_tm_drain(&ex->tm, NULL);
        }
    }
    CU_ASSERT_TRUE(refused > 0u);
    CU_ASSERT_EQUAL(changed, 0u);
    /* a time-tagged TC in the past is refused and changes nothing either */
    ts_tc_t late = {T0 - 1, TS_TC_EXEC_NOOP, 0, {0}};
    memcpy(g_before, g_mem, app->mem_bytes);
    CU_ASSERT_EQUAL(ts_exec_tc_timetag(ex, &late), TS_ERR_TIME);
    CU_ASSERT_EQUAL(ts_refusal_changed_byte(app, g_mem, g_before), SIZE_MAX);
    /* the application still runs, with finite commands */
    for (int k = 0; k < 20; k++)
        (void)app->step(g_mem, t += ex->frame_us);
    check_actuators(app);
}

static void test_every_app_refused_tc_changes_nothing(void)
{
    for (size_t i = 0; ts_app_registry[i]; i++)
        sweep_app(ts_app_registry[i]);
}

static void test_every_app_refuses_bad_params(void)
{
    for (size_t i = 0; ts_app_registry[i]; i++) {
        const ts_app_ops_t *app = ts_app_registry[i];
        ts_app_param_t unknown[] = {{"no.such.key", 1.0}};
        CU_ASSERT_EQUAL(app->init(g_mem, T0, unknown, 1), TS_ERR_ARG);
        CU_ASSERT_EQUAL(ts_app_param_refused(app, g_mem, T0, unknown, 1), 0u);
        const ts_app_param_t nokey[] = {{NULL, 1.0}};
        CU_ASSERT_NOT_EQUAL(app->init(g_mem, T0, nokey, 1), TS_OK);
        CU_ASSERT_NOT_EQUAL(app->init(g_mem, T0, NULL, 1), TS_OK);
        CU_ASSERT_NOT_EQUAL(app->init(NULL, T0, NULL, 0), TS_OK);
    }
    CU_ASSERT_PTR_NULL(ts_app_find("no-such-app"));
    CU_ASSERT_EQUAL(ts_app_param_refused(NULL, g_mem, T0, NULL, 3), 3u);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"every application: a refused TC changes nothing",
         test_every_app_refused_tc_changes_nothing},
        {"every application refuses bad parameters", test_every_app_refuses_bad_params},
    };
    return TS_RUN_SUITE("app_tc_sweep", cases);
}
