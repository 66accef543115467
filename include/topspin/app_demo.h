/* Demo application: a trivial module set that exercises the executive end to end.
 * Used by `make run` (until a mission scenario replaces it) and by the target check, where the
 * CRC-32 of every telemetry byte must be identical on the host and on both flight processors. */
#ifndef TOPSPIN_APP_DEMO_H
#define TOPSPIN_APP_DEMO_H

#include <stdint.h>
#include "topspin/app.h"
#include "topspin/exec.h"

typedef struct {
    double q_body_eci[4];   /* propagated attitude */
    double w_body_radps[3]; /* constant body rate */
    uint32_t spin_steps, slow_steps;
    double phase_rad; /* accumulated spin phase, wrapped */
} ts_demo_state_t;

typedef struct {
    ts_exec_t exec;
    ts_sensors_t sensors;
    ts_actuators_t actuators;
    ts_demo_state_t demo;
} ts_demo_app_t;

/* Initialise at onboard time t0 and queue a time-tagged switch to NOMINAL at t0 + 3 s. */
ts_status_t ts_demo_app_init(ts_demo_app_t *app, ts_time_us_t t0_us);
/* Run one minor frame at t_us; its telemetry stays in app->exec.tm for the platform. */
ts_status_t ts_demo_app_step(ts_demo_app_t *app, ts_time_us_t t_us);

#endif
