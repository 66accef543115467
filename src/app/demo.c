/* Demo application: spin propagation at 10 Hz, a 2 Hz counter, a 1 Hz summary packet, and a
 * time-tagged mode change; telemetry is drained and checksummed every frame. */
#include <string.h>
#include "topspin/app_demo.h"
#include "topspin/math.h"

enum { DEMO_MODE_SAFE, DEMO_MODE_NOMINAL, DEMO_MODE_COUNT };

static ts_status_t spin_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_demo_state_t *s = (ts_demo_state_t *)ctx;
    (void)t_us;
    double dt = (double)ex->frame_us * 1e-6;
    ts_quat_propagate(s->q_body_eci, s->q_body_eci, s->w_body_radps, dt);
    s->phase_rad = ts_wrap_two_pi(s->phase_rad + s->w_body_radps[2] * dt);
    s->spin_steps++;
    return TS_OK;
}

static ts_status_t slow_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_demo_state_t *s = (ts_demo_state_t *)ctx;
    (void)ex;
    (void)t_us;
    s->slow_steps++;
    return TS_OK;
}

static ts_status_t summary_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    const ts_demo_state_t *s = (const ts_demo_state_t *)ctx;
    uint8_t p[4 * 8 + 8 + 8 + 1];
    size_t n = 0;
    for (int i = 0; i < 4; i++) {
        n += ts_put_f64(&p[n], s->q_body_eci[i]);
    }
    n += ts_put_f64(&p[n], s->phase_rad);
    n += ts_put_u32(&p[n], s->spin_steps);
    n += ts_put_u32(&p[n], s->slow_steps);
    p[n++] = ex->mode;
    return ts_tm_push(&ex->tm, TS_TM_APP, 1, t_us, p, n);
}

ts_status_t ts_demo_app_init(ts_demo_app_t *app, ts_time_us_t t0_us)
{
    if (!app) {
        return TS_ERR_ARG;
    }
    (void)memset(app, 0, sizeof *app);
    ts_status_t st =
        ts_exec_init(&app->exec, TS_EXEC_DEFAULT_FRAME_US, DEMO_MODE_COUNT, DEMO_MODE_SAFE);
    if (st != TS_OK) {
        return st;
    }
    ts_quat_identity(app->demo.q_body_eci);
    /* 0.5 rpm spin about z with 0.2 deg/s transverse rate: a slow coning motion */
    ts_v3_set(app->demo.w_body_radps, 0.2 * TS_DEG2RAD, 0.0, TS_TWO_PI / 120.0);
    const ts_task_t tasks[] = {
        {"spin", 1, 0, spin_task, &app->demo},
        {"slow", 5, 2, slow_task, &app->demo},
        {"summary", 10, 9, summary_task, &app->demo},
    };
    for (size_t i = 0; i < sizeof tasks / sizeof tasks[0]; i++) {
        if ((st = ts_exec_add_task(&app->exec, &tasks[i])) != TS_OK) {
            return st;
        }
    }
    ts_tc_t tc = {t0_us + 3 * TS_US_PER_S, TS_TC_EXEC_SET_MODE, 1, {DEMO_MODE_NOMINAL}};
    app->exec.t_us = t0_us;
    return ts_exec_tc_timetag(&app->exec, &tc);
}

ts_status_t ts_demo_app_step(ts_demo_app_t *app, ts_time_us_t t_us)
{
    if (!app) {
        return TS_ERR_ARG;
    }
    return ts_exec_step(&app->exec, t_us);
}

/* ---- ts_app_ops_t adapter ---- */
static ts_status_t demo_init(void *mem, ts_time_us_t t0_us, const ts_app_param_t *params,
                             size_t n_params)
{
    (void)params;
    if (n_params != 0u) {
        return TS_ERR_ARG; /* the demo takes no parameters */
    }
    return ts_demo_app_init((ts_demo_app_t *)mem, t0_us);
}

static ts_status_t demo_step(void *mem, ts_time_us_t t_us)
{
    return ts_demo_app_step((ts_demo_app_t *)mem, t_us);
}

/* The demo has no configuration: a reset is an init at t_us. */
static ts_status_t demo_reset(void *mem, ts_time_us_t t_us)
{
    return ts_demo_app_init((ts_demo_app_t *)mem, t_us);
}

TS_APP_DEFINE_ACCESSORS(demo, ts_demo_app_t)

static size_t demo_tm_fields(const void *mem, ts_tm_field_t *f, size_t max)
{
    const ts_demo_app_t *app = (const ts_demo_app_t *)mem;
    const ts_tm_field_t all[] = {
        {"exec.mode", (double)app->exec.mode},
        {"demo.q0", app->demo.q_body_eci[0]},
        {"demo.q1", app->demo.q_body_eci[1]},
        {"demo.q2", app->demo.q_body_eci[2]},
        {"demo.q3", app->demo.q_body_eci[3]},
        {"demo.phase_rad", app->demo.phase_rad},
        {"demo.tm_packets", (double)app->exec.tm.produced},
    };
    return ts_tm_fields_copy(f, max, all, sizeof all / sizeof all[0]);
}

const ts_app_ops_t ts_app_demo_ops = {
    "demo",    sizeof(ts_demo_app_t), demo_init,  demo_step, demo_sensors, demo_actuators,
    demo_exec, demo_tm_fields,        demo_reset,
};
