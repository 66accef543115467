/* The onboard orbit as an executive task (app layer): the adapter between the orbit propagator
 * (orbit.h, an algorithm that knows nothing of the executive) and the executive (exec.h). */
#ifndef TOPSPIN_APP_ORBIT_H
#define TOPSPIN_APP_ORBIT_H

#include "topspin/exec.h"
#include "topspin/orbit.h"

/* One orbit task (ts_task_fn) and the uplink telecommand handler (ts_tc_fn) on one context.
 * The handler validates and installs an uplink at once (a refusal is the TC's status and keeps
 * the previous state). The task calls ts_orbit_step at its frame time and, every tm_divisor
 * runs (0 = never), pushes telemetry TS_TM_ORBIT / TS_TM_ORBIT_STATE:
 *   u8 status, u8 flags (bit0 valid, bit1 catching_up), f64 x y z (km), f64 vx vy vz (km/s),
 *   u32 steps, u32 monitor_trips, f32 err_est_km   (62 bytes, big-endian). */
#define TS_TM_ORBIT_STATE 0x01
#define TS_TM_ORBIT_STATE_LEN 62u
typedef struct {
    ts_orbit_state_t state;
    ts_orbit_config_t config;
    ts_orbit_output_t out; /* of the last task run */
    uint16_t tm_divisor;
    uint32_t runs;
} ts_orbit_app_t;

ts_status_t ts_orbit_app_init(ts_orbit_app_t *a, const ts_orbit_config_t *c, uint16_t tm_divisor);
ts_status_t ts_orbit_app_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us);
ts_status_t ts_orbit_app_tc(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                            const uint8_t *data, size_t len);

#endif
