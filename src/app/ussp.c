/* USSP mission application (include/topspin/app_ussp.h). */
#include <math.h>
#include <string.h>
#include "topspin/app_ussp.h"
#include "topspin/math.h"

#define USSP_SEQ_DIV 10     /* sequencer at 1 Hz */
#define USSP_STATUS_DIV 100 /* status packet every 10 s */

/* Position and model field for the pole-pass prediction and the libration monitor: the
 * reference block when use_ref is set and it carries both, else the onboard circular orbit
 * (ts_ggacs_model_eval) with the field of the reference layer (refs.h: IGRF of degree
 * refs.field_degree at that position) or, with refs.field_degree = 0, the tilted dipole of the
 * flight model (the fast-loop and paper comparison). */
static void model_inputs(ts_ussp_app_t *a, ts_time_us_t t_us, ts_ggacs_input_t *in)
{
    const ts_sensors_t *s = &a->sensors;
    if (a->use_ref && s->ref.pos_valid && s->ref.field_valid) {
        ts_v3_copy(in->r_eci_km, s->ref.r_eci_km);
        ts_v3_copy(in->b_model_eci_nT, s->ref.b_eci_nT);
        in->model_valid = true;
        return;
    }
    in->model_valid =
        ts_ggacs_model_eval(&a->model, t_us, in->r_eci_km, in->b_model_eci_nT) == TS_OK;
    if (!in->model_valid || a->refs_cfg.field_degree == 0u) {
        return;
    }
    ts_refs_input_t ri;
    (void)memset(&ri, 0, sizeof ri);
    ri.orbit_valid = true;
    ri.orbit_t_us = t_us;
    ts_v3_copy(ri.orbit_r_eci_km, in->r_eci_km);
    ts_refs_output_t r;
    (void)ts_refs_step(&a->refs, &a->refs_cfg, t_us, &ri, &r);
    in->model_valid = r.field_valid && !r.field_stale;
    ts_v3_copy(in->b_model_eci_nT, r.b_eci_nT);
}

static void put_f32_deg(uint8_t *p, size_t *n, double rad)
{
    *n += ts_put_f32(&p[*n], (float)(rad < 0.0 ? -1.0 : rad * TS_RAD2DEG));
}

/* Keep the executive mode equal to the phase: every transition is logged and telemetered. */
static void sync_mode(ts_ussp_app_t *a, ts_exec_t *ex, ts_time_us_t t_us)
{
    if (ex->mode == (uint8_t)a->st.phase) {
        return;
    }
    uint8_t p[5] = {ex->mode, (uint8_t)a->st.phase, 0, 0, a->st.retries};
    (void)ts_put_u16(&p[2], a->st.last_reason);
    (void)ts_exec_set_mode(ex, (uint8_t)a->st.phase, a->st.last_reason);
    (void)ts_tm_push(&ex->tm, TS_TM_GGACS, 1, t_us, p, sizeof p);
}

static ts_status_t seq_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_ussp_app_t *a = (ts_ussp_app_t *)ctx;
    const ts_sensors_t *s = &a->sensors;
    ts_ggacs_input_t in;
    (void)memset(&in, 0, sizeof in);
    in.mag_valid = s->mag.valid;
    ts_v3_copy(in.b_body_nT, s->mag.b_body_nT);
    in.boom_switch_valid = s->boom.valid;
    in.boom_deployed = s->boom.deployed;
    model_inputs(a, t_us, &in);
    a->last_status = ts_ggacs_step(&a->st, &a->cfg, t_us, &in, &a->out);
    a->actuators.float_caged = a->out.float_caged;
    a->actuators.spring_on = a->out.spring_on;
    a->actuators.boom_deploy = a->out.boom_deploy;
    sync_mode(a, ex, t_us);
    return a->last_status == TS_ERR_INVALID_INPUT ? TS_OK : a->last_status;
}

static ts_status_t status_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    const ts_ussp_app_t *a = (const ts_ussp_app_t *)ctx;
    const ts_ggacs_output_t *o = &a->out;
    uint8_t p[1 + 5 * 4 + 2];
    size_t n = 0;
    p[n++] = (uint8_t)o->phase;
    put_f32_deg(p, &n, o->lib_window_rad);
    put_f32_deg(p, &n, o->lib_bound_rad);
    put_f32_deg(p, &n, o->pole_angle_rad);
    put_f32_deg(p, &n, o->mag_rate_f_radps);
    put_f32_deg(p, &n, o->mag_angle_f_rad);
    p[n++] = o->earth_pointing ? 1U : 0U;
    p[n++] = (uint8_t)((o->float_caged ? 1U : 0U) | (o->spring_on ? 2U : 0U) |
                       (o->boom_deploy ? 4U : 0U));
    return ts_tm_push(&ex->tm, TS_TM_GGACS, 2, t_us, p, n);
}

/* ---- telecommands 0x06xx: opcode -> the ggacs module's handler (app.h ts_app_tc_dispatch) ---- */
static ts_status_t range_u8(const void *ctx, uint16_t opcode, const uint8_t *d, size_t len)
{
    (void)ctx;
    (void)len;
    const unsigned max = opcode == TS_GGACS_TC_SET_PHASE ? (unsigned)TS_GGACS_PH_COUNT - 1u : 1u;
    return d[0] <= max ? TS_OK : TS_ERR_RANGE;
}

static ts_status_t tc_ggacs(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                            const uint8_t *data, size_t len)
{
    ts_ussp_app_t *a = (ts_ussp_app_t *)ctx;
    ts_status_t st = ts_ggacs_command(&a->st, &a->cfg, t_us, opcode, data, len);
    if (st == TS_OK) { /* a refused command changes nothing, not even the mode (issue 15 fuzzing) */
        sync_mode(a, ex, t_us);
    }
    return st;
}

static const ts_app_tc_entry_t USSP_TC[] = {
    {TS_GGACS_TC_NEXT, 0, 0, NULL, tc_ggacs},
    {TS_GGACS_TC_SET_PHASE, 1, 1, range_u8, tc_ggacs},
    {TS_GGACS_TC_AUTONOMY, 1, 1, range_u8, tc_ggacs},
    {TS_GGACS_TC_SPRING, 1, 1, range_u8, tc_ggacs},
    {TS_GGACS_TC_DEPLOY, 0, 0, NULL, tc_ggacs},
    {TS_GGACS_TC_CAGE, 1, 1, range_u8, tc_ggacs},
    {TS_GGACS_TC_RELEASE, 0, 0, NULL, tc_ggacs},
};

static ts_status_t tc_handler(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                              const uint8_t *data, size_t len)
{
    return ts_app_tc_dispatch(USSP_TC, sizeof USSP_TC / sizeof USSP_TC[0], ctx, ex, t_us, opcode,
                              data, len);
}

typedef struct {
    const char *key;
    double *dst;
    double scale; /* to internal units */
} param_map_t;

static ts_status_t apply_params(ts_ussp_app_t *a, const ts_app_param_t *params, size_t n)
{
    double use_ref = 0.0, alt_km = a->model.sma_km - 6378.137;
    double field_degree = (double)a->refs_cfg.field_degree;
    const param_map_t map[] = {
        {"ggacs.alt_km", &alt_km, 1.0},
        {"ggacs.inc_deg", &a->model.inc_rad, TS_DEG2RAD},
        {"ggacs.raan_deg", &a->model.raan_rad, TS_DEG2RAD},
        {"ggacs.u0_deg", &a->model.u0_rad, TS_DEG2RAD},
        {"ggacs.use_ref", &use_ref, 1.0},
        {"refs.field_degree", &field_degree, 1.0},
        {"ggacs.spring_sign", &a->cfg.spring_sign, 1.0},
        {"ggacs.uncage_delay_s", &a->cfg.uncage_delay_s, 1.0},
        {"ggacs.mag_hold_s", &a->cfg.mag_hold_s, 1.0},
        {"ggacs.mag_timeout_s", &a->cfg.mag_timeout_s, 1.0},
        {"ggacs.pole_cone_deg", &a->cfg.pole_cone_rad, TS_DEG2RAD},
        {"ggacs.pole_timeout_s", &a->cfg.pole_timeout_s, 1.0},
        {"ggacs.gg_window_s", &a->cfg.gg_window_s, 1.0},
        {"ggacs.gg_capture_deg", &a->cfg.gg_capture_rad, TS_DEG2RAD},
        {"ggacs.gg_timeout_s", &a->cfg.gg_timeout_s, 1.0},
    };
    for (size_t i = 0; i < n; i++) {
        if (!params[i].key) { /* as every application: a parameter without a key is refused */
            return TS_ERR_ARG;
        }
        size_t j = 0;
        while (j < sizeof map / sizeof map[0] && strcmp(map[j].key, params[i].key) != 0) {
            j++;
        }
        if (j == sizeof map / sizeof map[0] || !isfinite(params[i].value)) {
            return TS_ERR_ARG;
        }
        *map[j].dst = params[i].value * map[j].scale;
    }
    if (!(field_degree >= 0.0) || field_degree > (double)TS_IGRF_NMAX ||
        field_degree != floor(field_degree)) {
        return TS_ERR_RANGE;
    }
    a->refs_cfg.field_degree = (unsigned)field_degree;
    a->model.sma_km = 6378.137 + alt_km;
    a->use_ref = use_ref != 0.0;
    return TS_OK;
}

static ts_status_t ussp_start(ts_ussp_app_t *a, ts_time_us_t t0_us);

static ts_status_t ussp_init(void *mem, ts_time_us_t t0_us, const ts_app_param_t *params,
                             size_t n_params)
{
    ts_ussp_app_t *a = (ts_ussp_app_t *)mem;
    if (!a || (n_params > 0u && !params)) {
        return TS_ERR_ARG;
    }
    (void)memset(a, 0, sizeof *a);
    ts_ggacs_config_default(&a->cfg);
    ts_ggacs_model_default(&a->model);
    a->refs_cfg.field_degree = 10; /* the real field (issue 20); 0: the flight's tilted dipole */
    ts_status_t st = apply_params(a, params, n_params);
    return st == TS_OK ? ussp_start(a, t0_us) : st;
}

/* Everything but the configuration: the state right after init at t0_us (the model orbit's
 * elements hold at t0_us). */
static ts_status_t ussp_start(ts_ussp_app_t *a, ts_time_us_t t0_us)
{
    a->model.t0_us = t0_us;
    ts_status_t st = ts_refs_init(&a->refs, &a->refs_cfg);
    if (st == TS_OK) {
        st = ts_ggacs_init(&a->st, &a->cfg);
    }
    if (st == TS_OK) {
        st = ts_exec_init(&a->exec, TS_EXEC_DEFAULT_FRAME_US, TS_GGACS_PH_COUNT, TS_GGACS_PH_CAGED);
    }
    a->exec.t_us = t0_us;
    const ts_task_t tasks[] = {
        {"ggacs", USSP_SEQ_DIV, 0, seq_task, a},
        {"ggacs_tm", USSP_STATUS_DIV, 5, status_task, a},
    };
    for (size_t i = 0; st == TS_OK && i < sizeof tasks / sizeof tasks[0]; i++) {
        st = ts_exec_add_task(&a->exec, &tasks[i]);
    }
    ts_tc_handler_t h = {0x0600, 0x06FF, tc_handler, a};
    if (st == TS_OK) {
        st = ts_exec_add_tc_handler(&a->exec, &h);
    }
    a->actuators.float_caged = true;
    return st;
}

static ts_status_t ussp_reset(void *mem, ts_time_us_t t_us)
{
    ts_ussp_app_t *a = (ts_ussp_app_t *)mem;
    if (!a) {
        return TS_ERR_ARG;
    }
    static const ts_app_keep_t keep[] = {TS_APP_KEEP(ts_ussp_app_t, cfg, cfg),
                                         TS_APP_KEEP(ts_ussp_app_t, model, refs_cfg)};
    ts_app_clear_except(a, sizeof *a, keep, sizeof keep / sizeof keep[0]);
    return ussp_start(a, t_us);
}

static ts_status_t ussp_step(void *mem, ts_time_us_t t_us)
{
    return ts_exec_step(&((ts_ussp_app_t *)mem)->exec, t_us);
}

TS_APP_DEFINE_ACCESSORS(ussp, ts_ussp_app_t)

static double deg_or_neg(double rad)
{
    return rad < 0.0 ? -1.0 : rad * TS_RAD2DEG;
}

static size_t ussp_tm_fields(const void *mem, ts_tm_field_t *f, size_t max)
{
    const ts_ussp_app_t *a = (const ts_ussp_app_t *)mem;
    const ts_ggacs_output_t *o = &a->out;
    const ts_tm_field_t all[] = {
        {"ggacs.phase", (double)o->phase},
        {"ggacs.lib_window_deg", deg_or_neg(o->lib_window_rad)},
        {"ggacs.lib_bound_deg", deg_or_neg(o->lib_bound_rad)},
        {"ggacs.pole_angle_deg", deg_or_neg(o->pole_angle_rad)},
        {"ggacs.mag_rate_dps", o->mag_rate_f_radps * TS_RAD2DEG},
        {"ggacs.mag_angle_deg", o->mag_angle_f_rad * TS_RAD2DEG},
        {"ggacs.earth_pointing", o->earth_pointing ? 1.0 : 0.0},
        {"ggacs.float_caged", o->float_caged ? 1.0 : 0.0},
        {"ggacs.spring_on", o->spring_on ? 1.0 : 0.0},
        {"ggacs.boom_deploy", o->boom_deploy ? 1.0 : 0.0},
        {"ggacs.retries", (double)o->retries},
        {"ggacs.transitions", (double)a->st.transitions},
    };
    return ts_tm_fields_copy(f, max, all, sizeof all / sizeof all[0]);
}

const ts_app_ops_t ts_app_ussp_ops = {
    "ussp",    sizeof(ts_ussp_app_t), ussp_init,  ussp_step, ussp_sensors, ussp_actuators,
    ussp_exec, ussp_tm_fields,        ussp_reset,
};
