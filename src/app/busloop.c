/* Bus loop application: B-dot detumbling (see include/topspin/app_busloop.h). */
#include <math.h>
#include <string.h>
#include "topspin/app_busloop.h"
#include "topspin/math.h"

static double clamp(double x, double lim)
{
    return x > lim ? lim : (x < -lim ? -lim : x);
}

static ts_status_t bdot_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_busloop_app_t *app = (ts_busloop_app_t *)ctx;
    ts_busloop_state_t *s = &app->st;
    const ts_sensors_t *in = &app->sensors;
    s->steps++;
    bool on = ex->mode == TS_BUSLOOP_MODE_DETUMBLE;
    if (!in->mag.valid || !ts_v3_is_finite(in->mag.b_body_nT)) {
        s->mag_invalid++;
        s->have_prev = false; /* a gap breaks the difference: restart it */
        ts_v3_set(s->m_Am2, 0.0, 0.0, 0.0);
    } else {
        if (s->have_prev && in->mag.t_us > s->t_prev_us) {
            double dt_s = (double)(in->mag.t_us - s->t_prev_us) * 1e-6;
            ts_v3_sub(s->bdot_nTps, in->mag.b_body_nT, s->b_prev_nT);
            ts_v3_scale(s->bdot_nTps, 1.0 / dt_s, s->bdot_nTps);
            for (int i = 0; i < 3; i++) {
                s->m_Am2[i] = clamp(-app->cfg.gain * s->bdot_nTps[i], app->cfg.m_max_Am2);
            }
        }
        ts_v3_copy(s->b_prev_nT, in->mag.b_body_nT);
        s->t_prev_us = in->mag.t_us;
        s->have_prev = true;
    }
    for (int i = 0; i < 3; i++) {
        app->actuators.coil_on[i] = on;
        app->actuators.coil_dipole_Am2[i] = on ? s->m_Am2[i] : 0.0;
    }
    (void)t_us;
    return TS_OK;
}

static ts_status_t report_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    const ts_busloop_app_t *app = (const ts_busloop_app_t *)ctx;
    uint8_t p[6 * 8 + 4 + 4 + 1];
    size_t n = 0;
    for (int i = 0; i < 3; i++) {
        n += ts_put_f64(&p[n], app->st.bdot_nTps[i]);
    }
    for (int i = 0; i < 3; i++) {
        n += ts_put_f64(&p[n], app->st.m_Am2[i]);
    }
    n += ts_put_u32(&p[n], app->st.steps);
    n += ts_put_u32(&p[n], app->st.mag_invalid);
    p[n++] = ex->mode;
    return ts_tm_push(&ex->tm, TS_TM_APP, 2, t_us, p, n);
}

static ts_status_t set_param(ts_busloop_config_t *c, const ts_app_param_t *p)
{
    if (!p->key || !isfinite(p->value) || p->value < 0.0) {
        return TS_ERR_ARG;
    }
    if (strcmp(p->key, "busloop.gain") == 0) {
        c->gain = p->value;
    } else if (strcmp(p->key, "busloop.m_max_Am2") == 0) {
        c->m_max_Am2 = p->value;
    } else {
        return TS_ERR_ARG;
    }
    return TS_OK;
}

static ts_status_t busloop_start(ts_busloop_app_t *app, ts_time_us_t t0_us);

static ts_status_t busloop_init(void *mem, ts_time_us_t t0_us, const ts_app_param_t *params,
                                size_t n_params)
{
    ts_busloop_app_t *app = (ts_busloop_app_t *)mem;
    if (!app || (n_params && !params)) {
        return TS_ERR_ARG;
    }
    (void)memset(app, 0, sizeof *app);
    app->cfg.gain = 2.0e-2;
    app->cfg.m_max_Am2 = 1.0;
    for (size_t i = 0; i < n_params; i++) {
        if (set_param(&app->cfg, &params[i]) != TS_OK) {
            return TS_ERR_ARG;
        }
    }
    return busloop_start(app, t0_us);
}

/* Everything but the configuration: the state right after init at t0_us. */
static ts_status_t busloop_start(ts_busloop_app_t *app, ts_time_us_t t0_us)
{
    ts_status_t st = ts_exec_init(&app->exec, TS_EXEC_DEFAULT_FRAME_US, TS_BUSLOOP_MODE_COUNT,
                                  TS_BUSLOOP_MODE_DETUMBLE);
    const ts_task_t tasks[] = {{"bdot", 1, 0, bdot_task, app}, {"report", 10, 9, report_task, app}};
    for (size_t i = 0; st == TS_OK && i < sizeof tasks / sizeof tasks[0]; i++) {
        st = ts_exec_add_task(&app->exec, &tasks[i]);
    }
    app->exec.t_us = t0_us;
    return st;
}

static ts_status_t busloop_reset(void *mem, ts_time_us_t t_us)
{
    ts_busloop_app_t *app = (ts_busloop_app_t *)mem;
    if (!app) {
        return TS_ERR_ARG;
    }
    static const ts_app_keep_t keep[] = {TS_APP_KEEP(ts_busloop_app_t, cfg, cfg)};
    ts_app_clear_except(app, sizeof *app, keep, 1);
    return busloop_start(app, t_us);
}

static ts_status_t busloop_step(void *mem, ts_time_us_t t_us)
{
    return ts_exec_step(&((ts_busloop_app_t *)mem)->exec, t_us);
}

static ts_sensors_t *busloop_sensors(void *mem)
{
    return &((ts_busloop_app_t *)mem)->sensors;
}

static const ts_actuators_t *busloop_actuators(const void *mem)
{
    return &((const ts_busloop_app_t *)mem)->actuators;
}

static ts_exec_t *busloop_exec(void *mem)
{
    return &((ts_busloop_app_t *)mem)->exec;
}

static size_t busloop_tm_fields(const void *mem, ts_tm_field_t *f, size_t max)
{
    const ts_busloop_app_t *app = (const ts_busloop_app_t *)mem;
    const ts_busloop_state_t *s = &app->st;
    const ts_tm_field_t all[] = {
        {"exec.mode", (double)app->exec.mode},
        {"busloop.bdot_x_nTps", s->bdot_nTps[0]},
        {"busloop.bdot_y_nTps", s->bdot_nTps[1]},
        {"busloop.bdot_z_nTps", s->bdot_nTps[2]},
        {"busloop.m_x_Am2", s->m_Am2[0]},
        {"busloop.m_y_Am2", s->m_Am2[1]},
        {"busloop.m_z_Am2", s->m_Am2[2]},
        {"busloop.steps", (double)s->steps},
        {"busloop.mag_invalid", (double)s->mag_invalid},
    };
    size_t n = sizeof all / sizeof all[0];
    if (n > max) {
        n = max;
    }
    for (size_t i = 0; i < n; i++) {
        f[i] = all[i];
    }
    return n;
}

const ts_app_ops_t ts_app_busloop_ops = {
    "busloop",    sizeof(ts_busloop_app_t), busloop_init,
    busloop_step, busloop_sensors,          busloop_actuators,
    busloop_exec, busloop_tm_fields,        busloop_reset,
};
