/* Fuzz target app_tc: every application's PARAMS (init) and telecommand handlers.
 * Input: application byte, parameters, then operations (immediate TC, time-tagged TC, a frame
 * with fuzzed sensor frames). Properties: init refusals name a parameter index in range; a
 * refused immediate TC changes nothing in the application state except the refusal
 * bookkeeping (executive TC counter and TC_ACK telemetry, orbit uplinks_refused); a refused
 * time-tagged TC changes nothing but the queue's refusal counters; actuator commands stay
 * finite. */
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include "fuzz_common.h"
#include "topspin/app_interball.h"
#include "topspin/app_param.h"
#include "ts_refusal.h"

static unsigned char g_before[FZ_APP_MEM];

static void check_unchanged(const ts_app_ops_t *app, void *mem)
{
    size_t k = ts_refusal_changed_byte(app, mem, g_before);
    if (k != SIZE_MAX) {
        fprintf(stderr, "app %s: refused TC changed state byte %zu\n", app->name, k);
        FZ_CHECK(!"a refused telecommand changed the application state");
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_in_t in = {data, size, 0};
    const ts_app_ops_t *app = fz_pick_app(&in);
    void *mem = fz_app_mem;
    ts_app_param_t params[TS_BUS_MAX_PARAMS];
    char text[TS_BUS_PARAMS_TEXT];
    size_t np = fz_params(&in, params, TS_BUS_MAX_PARAMS, text, sizeof text, FZ_APP_TC_KEY_MOD);
    ts_time_us_t t = INT64_C(820497600000000) + (int64_t)(fz_u32(&in) % 1000000000u) * 1000;
    if (app->init(mem, t, params, np) != TS_OK) {
        size_t k = ts_app_param_refused(app, mem, t, params, np);
        FZ_CHECK(k <= np);
        return 0;
    }
    ts_exec_t *ex = app->exec(mem);
    FZ_CHECK(ex != NULL);
    for (int ops = 0; fz_more(&in) && ops < 64; ops++) {
        uint8_t op = fz_u8(&in) % 4u;
        if (op <= 1u) { /* immediate telecommand */
            ts_tc_t tc;
            fz_tc(&in, &tc);
            memcpy(g_before, mem, app->mem_bytes);
            if (ts_exec_tc_immediate(ex, &tc) != TS_OK)
                check_unchanged(app, mem);
        } else if (op == 2u) { /* time-tagged */
            ts_tc_t tc;
            fz_tc(&in, &tc);
            tc.t_us = t + (int64_t)(int16_t)fz_u16(&in) * 100000;
            memcpy(g_before, mem, app->mem_bytes);
            if (ts_exec_tc_timetag(ex, &tc) != TS_OK)
                check_unchanged(app, mem);
        } else { /* one frame with fuzzed sensors */
            ts_sensors_t *s = app->sensors(mem);
            ts_bus_sensors_invalidate(s);
            uint8_t nf = fz_u8(&in) % 8u;
            t += 1 + (int64_t)(fz_u16(&in) % 2000u) * 1000;
            for (uint8_t i = 0; i < nf; i++) {
                ts_can_frame_t f;
                fz_sensor_frame(&in, &f);
                (void)ts_bus_decode_sensor(&f, t, s);
            }
            (void)app->step(mem, t);
            fz_check_actuators(app, mem);
            ts_tm_drain(&ex->tm, NULL);
        }
    }
    return 0;
}
