/* Executive adapter of the orbit propagator: periodic task, uplink telecommand, telemetry
 * (orbit.h, exec.h). */
#include <string.h>
#include "topspin/app_orbit.h"

ts_status_t ts_orbit_app_init(ts_orbit_app_t *a, const ts_orbit_config_t *c, uint16_t tm_divisor)
{
    if (a == NULL || c == NULL) {
        return TS_ERR_ARG;
    }
    (void)memset(a, 0, sizeof *a);
    a->config = *c;
    a->tm_divisor = tm_divisor;
    return ts_orbit_init(&a->state, &a->config);
}

ts_status_t ts_orbit_app_tc(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                            const uint8_t *data, size_t len)
{
    (void)ex;
    (void)t_us;
    ts_orbit_app_t *a = ctx;
    if (opcode != TS_TC_ORBIT_UPLINK) {
        return TS_ERR_UNKNOWN_OPCODE;
    }
    ts_orbit_uplink_t u;
    const ts_status_t st = ts_orbit_tc_decode(&a->config, data, len, &u);
    if (st != TS_OK) {
        a->state.uplinks_refused++;
        return st;
    }
    return ts_orbit_set_state(&a->state, &a->config, &u);
}

static void push_tm(const ts_orbit_app_t *a, ts_exec_t *ex, ts_time_us_t t_us)
{
    uint8_t p[TS_TM_ORBIT_STATE_LEN];
    const ts_orbit_output_t *o = &a->out;
    size_t n = 0;
    p[n++] = (uint8_t)o->status;
    p[n++] = (uint8_t)((o->valid ? 1u : 0u) | (o->catching_up ? 2u : 0u));
    for (int i = 0; i < 3; i++) {
        n += ts_put_f64(p + n, o->r_eci_km[i]);
    }
    for (int i = 0; i < 3; i++) {
        n += ts_put_f64(p + n, o->v_eci_kmps[i]);
    }
    n += ts_put_u32(p + n, a->state.steps);
    n += ts_put_u32(p + n, a->state.monitor_trips);
    n += ts_put_f32(p + n, (float)o->err_est_km);
    (void)ts_tm_push(&ex->tm, TS_TM_ORBIT, TS_TM_ORBIT_STATE, t_us, p, n);
}

ts_status_t ts_orbit_app_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_orbit_app_t *a = ctx;
    const ts_status_t st = ts_orbit_step(&a->state, &a->config, t_us, NULL, &a->out);
    a->runs++;
    if (a->tm_divisor != 0u && a->runs % a->tm_divisor == 0u) {
        push_tm(a, ex, t_us);
    }
    return st;
}
