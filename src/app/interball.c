/* INTERBALL mission application: the TS estimator (src/adcs/tos) in the executive. */
#include <math.h>
#include <stddef.h>
#include <string.h>
#include "topspin/app_interball.h"
#include "topspin/app_param.h"
#include "topspin/igrf.h"
#include "topspin/pus.h"

enum { IB_MODE_NOMINAL, IB_MODE_COUNT };

/* ---------------------------------------------------------------- parameters ---- */
typedef struct {
    const char *key;
    size_t off;   /* offset of a double in ts_tos_config_t */
    double scale; /* parameter unit -> config unit */
} ib_param_t;

static const ib_param_t k_params[] = {
    {"tos.sample_step_s", offsetof(ts_tos_config_t, sample_step_s), 1.0},
    {"tos.window_s", offsetof(ts_tos_config_t, window_s), 1.0},
    {"tos.extrap_s", offsetof(ts_tos_config_t, extrap_s), 1.0},
    {"tos.shadow_extrap_s", offsetof(ts_tos_config_t, shadow_extrap_s), 1.0},
    {"tos.eps_deg", offsetof(ts_tos_config_t, eps_rad), TS_DEG2RAD},
    {"tos.c_ratio", offsetof(ts_tos_config_t, c_ratio), 1.0},
    {"tos.max_resid_deg", offsetof(ts_tos_config_t, max_resid_rad), TS_DEG2RAD},
    {"tos.outlier_deg", offsetof(ts_tos_config_t, outlier_rad), TS_DEG2RAD},
    {"tos.max_phase_unc_deg", offsetof(ts_tos_config_t, max_phase_unc_rad), TS_DEG2RAD},
    {"tos.alg1_alt_max_km", offsetof(ts_tos_config_t, alg1_alt_max_km), 1.0},
    {"tos.l0_alt_min_km", offsetof(ts_tos_config_t, l0_alt_min_km), 1.0},
    {"tos.search_alt_min_km", offsetof(ts_tos_config_t, search_alt_min_km), 1.0},
    {"tos.alg2_step_s", offsetof(ts_tos_config_t, alg2_step_s), 1.0},
    {"tos.gg_ratio", offsetof(ts_tos_config_t, gg_ratio), 1.0},
    {"tos.min_span_s", offsetof(ts_tos_config_t, min_span_s), 1.0},
    {"tos.phase_floor_deg", offsetof(ts_tos_config_t, phase_floor_rad), TS_DEG2RAD},
    {"tos.reject_sigma", offsetof(ts_tos_config_t, reject_sigma), 1.0},
    {"tos.window_offset_s", offsetof(ts_tos_config_t, window_offset_s), 1.0},
    {"tos.nut_bound_deg", offsetof(ts_tos_config_t, nut_bound_rad), TS_DEG2RAD},
    {"tos.field_err_deg", offsetof(ts_tos_config_t, field_err_rad), TS_DEG2RAD},
    {"tos.field_err_pow", offsetof(ts_tos_config_t, field_err_pow), 1.0},
};

/* Initial orbit state parameters: orbit.r0_x_km .. orbit.v0_z_kmps (bit i of orbit_given). */
static const char *const k_orbit_keys[6] = {"orbit.r0_x_km",   "orbit.r0_y_km",
                                            "orbit.r0_z_km",   "orbit.v0_x_kmps",
                                            "orbit.v0_y_kmps", "orbit.v0_z_kmps"};

/* Zonal harmonics J2..J<degree> of the onboard force model (Sun and Moon stay on). */
static void set_zonals(ts_orbit_config_t *c, unsigned degree)
{
    const uint32_t zonals = TS_ORBIT_F_J2 | TS_ORBIT_F_J3 | TS_ORBIT_F_J4;
    const uint32_t j2j3 = TS_ORBIT_F_J2 | TS_ORBIT_F_J3, j2 = TS_ORBIT_F_J2;
    const uint32_t want = degree >= 4u ? zonals : degree == 3u ? j2j3 : j2;
    c->forces.flags = (c->forces.flags & ~zonals) | want;
}

static bool apply_orbit_param(ts_interball_app_t *app, const char *key, double v)
{
    for (unsigned i = 0; i < 6u; i++) {
        if (strcmp(key, k_orbit_keys[i]) == 0) {
            double *dst = i < 3u ? &app->orbit_r0_km[i] : &app->orbit_v0_kmps[i - 3u];
            *dst = v;
            app->orbit_given |= 1u << i;
            return true;
        }
    }
    if (strcmp(key, "orbit.step_s") == 0 && v >= 0.1 && v <= 600.0) {
        app->orbit.config.step_s = v;
        return true;
    }
    if (strcmp(key, "orbit.zonal_degree") == 0 && v >= 2.0 && v <= 4.0 && v == floor(v)) {
        set_zonals(&app->orbit.config, (unsigned)v);
        return true;
    }
    return false;
}

static ts_status_t apply_special(ts_interball_app_t *app, const char *key, double v)
{
    ts_tos_config_t *c = &app->cfg;
    int64_t iv;
    if (apply_orbit_param(app, key, v)) {
        return TS_OK;
    }
    if (strcmp(key, "tos.period_min_s") == 0 && v > 0.0) {
        c->omega_max_radps = TS_TWO_PI / v;
    } else if (strcmp(key, "tos.period_max_s") == 0 && v > 0.0) {
        c->omega_min_radps = TS_TWO_PI / v;
    } else if (strcmp(key, "tos.min_sun_field_deg") == 0 && v >= 0.0 && v < 90.0) {
        c->min_sin_sv = sin(v * TS_DEG2RAD);
    } else if (strcmp(key, "tos.harmonics") == 0 && ts_app_param_int(v, 0, 3, &iv)) {
        c->harmonics = (unsigned)iv; /* integers: checked, 2.5 is refused (app_param.h) */
    } else if (strcmp(key, "tos.mode") == 0 && ts_app_param_int(v, 0, TS_TOS_MODE_COUNT - 1, &iv)) {
        app->tos_mode0 = (uint8_t)iv;
    } else if (strcmp(key, "tos.field_degree") == 0 && ts_app_param_int(v, 1, TS_IGRF_NMAX, &iv)) {
        app->refs_cfg.field_degree = (unsigned)iv;
    } else if (strcmp(key, "refs.pole_of_date") == 0 && ts_app_param_int(v, 0, 1, &iv)) {
        app->refs_cfg.pole_of_date = iv == 1;
    } else if (strcmp(key, "tos.use_codes") == 0) {
        app->use_codes = v != 0.0;
    } else if (strcmp(key, "tos.sun_lsb_arcmin") == 0 && v > 0.0 && v <= 60.0) {
        app->sun_lsb_arcmin = v;
    } else if (strcmp(key, "tos.sun_theta_arcmin") == 0 && fabs(v) <= 5400.0) {
        app->sun_theta_arcmin = v;
    } else if (strcmp(key, "tos.sun_psi_arcmin") == 0 && fabs(v) <= 5400.0) {
        app->sun_psi_arcmin = v;
    } else {
        return TS_ERR_ARG;
    }
    return TS_OK;
}

static ts_status_t apply_param(ts_interball_app_t *app, const ts_app_param_t *p)
{
    if (!p->key || !isfinite(p->value)) {
        return TS_ERR_ARG;
    }
    for (size_t i = 0; i < sizeof k_params / sizeof k_params[0]; i++) {
        if (strcmp(p->key, k_params[i].key) == 0) {
            double *dst = (double *)(void *)((unsigned char *)&app->cfg + k_params[i].off);
            *dst = p->value * k_params[i].scale;
            return TS_OK;
        }
    }
    return apply_special(app, p->key, p->value);
}

/* ---------------------------------------------------------------- tasks ---- */
/* Reference vectors (refs.h): the reference block's position, Sun and field when present
 * (replay, external simulator), else the onboard orbit at this frame (its task runs first) with
 * the Sun series seen from the spacecraft and IGRF of degree tos.field_degree; the ecliptic pole
 * of J2000 (default) or of date (refs.pole_of_date). */
static void onboard_refs(ts_interball_app_t *app, ts_time_us_t t_us, ts_tos_input_t *in)
{
    const ts_sensors_t *s = &app->sensors;
    const ts_orbit_output_t *o = &app->orbit.out;
    ts_refs_input_t ri;
    ts_app_refs_input(s, &ri);
    ri.orbit_valid = o->valid;
    ri.orbit_t_us = o->t_us;
    ts_v3_copy(ri.orbit_r_eci_km, o->r_eci_km);
    ts_refs_output_t r;
    (void)ts_refs_step(&app->refs, &app->refs_cfg, t_us, &ri, &r);
    if (!r.pos_valid || !r.sun_valid) {
        return;
    }
    in->alt_km = r.alt_km;
    ts_v3_copy(in->r_eci_km, r.r_eci_km);
    in->pos_valid = true;
    ts_v3_copy(in->s_ref, r.sun_eci);
    ts_v3_copy(in->b_ref_nT, r.b_eci_nT);
    in->field_ok = r.field_valid && !r.field_stale;
    ts_v3_copy(in->n_ref, r.pole_eci);
    in->ref_valid = true;
}

static void make_input(ts_interball_app_t *app, ts_time_us_t t_us, ts_tos_input_t *in)
{
    const ts_sensors_t *s = &app->sensors;
    (void)memset(in, 0, sizeof *in);
    in->sun_valid = s->sun2.valid;
    if (s->sun2.valid && app->use_codes) {
        ts_tos_sun_decode(s->sun2.k1, s->sun2.k2, app->sun_lsb_arcmin, app->sun_theta_arcmin,
                          app->sun_psi_arcmin, in->s_body);
    } else if (s->sun2.valid) {
        ts_v3_copy(in->s_body, s->sun2.s_body);
    } else {
        /* no other case: nothing to do */
    }
    in->mag_valid = s->mag.valid;
    if (s->mag.valid) {
        ts_v3_copy(in->b_body_nT, s->mag.b_body_nT);
    }
    onboard_refs(app, t_us, in);
}

static ts_status_t ts_tos_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_interball_app_t *app = (ts_interball_app_t *)ctx;
    ts_tos_input_t in;
    make_input(app, t_us, &in);
    const uint32_t fired = app->tos.pulse.fired; /* TS pulse event: */
    const uint8_t armed_flags[2] = {/* locked, extrapolating when the pulse was armed */
                                    (uint8_t)((app->out.flags & TS_TOS_F_LOCKED) != 0u ? 1u : 0u),
                                    (uint8_t)(app->out.pulse_extrapolating ? 1u : 0u)};
    ts_status_t st = ts_tos_step(&app->tos, &app->cfg, t_us, &in, &app->out);
    if (app->tos.pulse.fired != fired) { /* ST[05,1] (issue 16, docs/ground.md) */
        uint8_t p[TS_PUS_CUC_BYTES + 6u];
        ts_pus_cuc_put(p, app->tos.pulse.last_us);
        (void)ts_put_u32(&p[TS_PUS_CUC_BYTES], app->tos.pulse.fired);
        (void)memcpy(&p[TS_PUS_CUC_BYTES + 4u], armed_flags, sizeof armed_flags);
        (void)ts_tm_push(&ex->tm, TS_TM_TOS, 2, t_us, p, sizeof p);
    }
    app->last_status = st;
    ts_actuators_t *a = &app->actuators;
    a->ts_pulse_armed = app->out.pulse_armed;
    a->ts_pulse_t_us = app->out.pulse_t_us;
    a->ts_pulse_extrapolating = app->out.pulse_extrapolating;
    if (app->out.window_done) {
        uint8_t p[TS_TOS_TM_PAYLOAD_BYTES];
        size_t n = ts_tos_tm_payload(&app->tos, p, sizeof p);
        if (n > 0u && ts_tm_push(&ex->tm, TS_TM_TOS, 1, t_us, p, n) == TS_OK) {
            app->tm_windows++;
        }
    }
    return st;
}

/* The onboard orbit, once it has a state (parameters or uplink); before that the position can
 * only come from the reference block, which is not an error. */
static ts_status_t orbit_task_fn(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_interball_app_t *app = (ts_interball_app_t *)ctx;
    if (!app->orbit.state.has_state) {
        return TS_OK;
    }
    return ts_orbit_app_task(&app->orbit, ex, t_us);
}

/* ---- telecommands: opcode -> module handler (app.h ts_app_tc_dispatch) ----
 * The tos and orbit handlers validate every value before they change anything (the entries
 * without a range check); the table checks the lengths first. */
static ts_status_t tc_orbit(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                            const uint8_t *data, size_t len)
{
    ts_interball_app_t *app = (ts_interball_app_t *)ctx;
    (void)opcode; /* TS_TOS_TC_SET_ORBIT is the onboard orbit's state uplink (orbit.h) */
    return ts_orbit_app_tc(&app->orbit, ex, t_us, TS_TC_ORBIT_UPLINK, data, len);
}

static ts_status_t tc_tos(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                          const uint8_t *data, size_t len)
{
    ts_interball_app_t *app = (ts_interball_app_t *)ctx;
    (void)ex;
    return ts_tos_tc(&app->tos, &app->cfg, t_us, opcode, data, len);
}

static ts_status_t range_tos_mode(const void *ctx, uint16_t opcode, const uint8_t *d, size_t len)
{
    (void)ctx;
    (void)opcode;
    (void)len;
    return d[0] < (uint8_t)TS_TOS_MODE_COUNT ? TS_OK : TS_ERR_RANGE;
}

static const ts_app_tc_entry_t IB_TC[] = {
    {TS_TC_ORBIT_UPLINK, TS_ORBIT_UPLINK_LEN, TS_ORBIT_UPLINK_LEN, NULL, tc_orbit},
    {TS_TOS_TC_SET_ORBIT, TS_ORBIT_UPLINK_LEN, TS_ORBIT_UPLINK_LEN, NULL, tc_orbit},
    {TS_TOS_TC_SET_L0, 24, 24, NULL, tc_tos},
    {TS_TOS_TC_SET_C, 8, 8, NULL, tc_tos},
    {TS_TOS_TC_SET_PHASE_RATE, 24, 24, NULL, tc_tos},
    {TS_TOS_TC_SET_TS, 16, 16, NULL, tc_tos},
    {TS_TOS_TC_SET_MODE, 1, 1, range_tos_mode, tc_tos},
    {TS_TOS_TC_SET_STEP, 8, 8, NULL, tc_tos},
};

static ts_status_t ib_tc(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                         const uint8_t *data, size_t len)
{
    return ts_app_tc_dispatch(IB_TC, sizeof IB_TC / sizeof IB_TC[0], ctx, ex, t_us, opcode, data,
                              len);
}

/* Install the initial state given by the parameters (all six, or none: then the position comes
 * from the reference block or a later uplink). */
static ts_status_t init_orbit(ts_interball_app_t *app, ts_time_us_t t0_us)
{
    if (app->orbit_given == 0u) {
        return TS_OK;
    }
    if (app->orbit_given != 0x3Fu) {
        return TS_ERR_ARG;
    }
    ts_orbit_uplink_t u = {t0_us, {0}, {0}};
    ts_v3_copy(u.r_eci_km, app->orbit_r0_km);
    ts_v3_copy(u.v_eci_kmps, app->orbit_v0_kmps);
    if (ts_orbit_init(&app->orbit.state, &app->orbit.config) != TS_OK ||
        ts_orbit_set_state(&app->orbit.state, &app->orbit.config, &u) != TS_OK) {
        return TS_ERR_ARG;
    }
    return TS_OK;
}

static ts_status_t start(ts_interball_app_t *app, ts_time_us_t t0_us);

ts_status_t ts_interball_app_init(ts_interball_app_t *app, ts_time_us_t t0_us,
                                  const ts_app_param_t *params, size_t n_params)
{
    if (!app || (n_params > 0u && !params)) {
        return TS_ERR_ARG;
    }
    (void)memset(app, 0, sizeof *app);
    ts_tos_config_default(&app->cfg);
    app->sun_lsb_arcmin = 0.5;
    app->sun_theta_arcmin = -2048.0;
    app->sun_psi_arcmin = -2048.0;
    app->use_codes = true;
    app->refs_cfg.field_degree = 8;           /* ROSAT flew degree 8; the onboard model */
    app->refs_cfg.sun_from_spacecraft = true; /* the Moon-distance apogee: parallax matters */
    ts_status_t st = ts_tos_init(&app->tos, &app->cfg);
    if (st != TS_OK) {
        return st;
    }
    ts_orbit_config_t oc;
    ts_orbit_config_default(&oc); /* RK4 10 s, Sun + Moon (ephem.h) */
    set_zonals(&oc, 4u);          /* J2..J4: J3/J4 are km over a day at a 500 km perigee */
    oc.forces.flags |= TS_ORBIT_F_POLE_OF_DATE; /* about the pole of date, as the Earth is */
    if ((st = ts_orbit_app_init(&app->orbit, &oc, 0)) != TS_OK) {
        return st;
    }
    app->tos_mode0 = app->tos.mode;
    for (size_t i = 0; i < n_params; i++) {
        if (apply_param(app, &params[i]) != TS_OK) {
            return TS_ERR_ARG;
        }
    }
    return start(app, t0_us);
}

/* Everything but the configuration (app->cfg, the orbit's config, the orbit parameters, the sun
 * decoding constants, refs_cfg, use_codes, tos_mode0): the state right after init at t0_us. */
static ts_status_t start(ts_interball_app_t *app, ts_time_us_t t0_us)
{
    const ts_orbit_config_t oc = app->orbit.config;
    ts_status_t st;
    if ((st = ts_orbit_app_init(&app->orbit, &oc, 0)) != TS_OK ||
        (st = init_orbit(app, t0_us)) != TS_OK ||
        (st = ts_refs_init(&app->refs, &app->refs_cfg)) != TS_OK ||
        (st = ts_tos_init(&app->tos, &app->cfg)) != TS_OK) {
        return st;
    }
    app->tos.mode = app->tos_mode0;
    st = ts_exec_init(&app->exec, TS_EXEC_DEFAULT_FRAME_US, IB_MODE_COUNT, IB_MODE_NOMINAL);
    if (st != TS_OK) {
        return st;
    }
    /* the orbit task first: the TS task of the same frame uses its position */
    const ts_task_t orbit_task = {"orbit", 1, 0, orbit_task_fn, app};
    const ts_task_t task = {"tos", 1, 0, ts_tos_task, app};
    const ts_tc_handler_t tc = {0x0300, 0x03ff, ib_tc, app};
    const ts_tc_handler_t orbit_tc = {TS_TC_ORBIT_UPLINK, TS_TC_ORBIT_UPLINK, ib_tc, app};
    if ((st = ts_exec_add_task(&app->exec, &orbit_task)) != TS_OK ||
        (st = ts_exec_add_task(&app->exec, &task)) != TS_OK ||
        (st = ts_exec_add_tc_handler(&app->exec, &tc)) != TS_OK ||
        (st = ts_exec_add_tc_handler(&app->exec, &orbit_tc)) != TS_OK) {
        return st;
    }
    app->exec.t_us = t0_us;
    return TS_OK;
}

ts_status_t ts_interball_app_step(ts_interball_app_t *app, ts_time_us_t t_us)
{
    if (!app) {
        return TS_ERR_ARG;
    }
    ts_status_t st = ts_exec_step(&app->exec, t_us);
    if (st != TS_OK) {
        app->step_errors++;
    }
    return st;
}

/* ---------------------------------------------------------------- ts_app_ops_t ---- */
static ts_status_t ib_init(void *mem, ts_time_us_t t0_us, const ts_app_param_t *params,
                           size_t n_params)
{
    return ts_interball_app_init((ts_interball_app_t *)mem, t0_us, params, n_params);
}

static ts_status_t ib_step(void *mem, ts_time_us_t t_us)
{
    return ts_interball_app_step((ts_interball_app_t *)mem, t_us);
}

TS_APP_DEFINE_ACCESSORS(ib, ts_interball_app_t)

static size_t ib_tm_fields(const void *mem, ts_tm_field_t *f, size_t max)
{
    const ts_interball_app_t *app = (const ts_interball_app_t *)mem;
    const ts_tos_state_t *s = &app->tos;
    const ts_tos_output_t *o = &app->out;
    const ts_tm_field_t all[] = {
        {"exec.mode", (double)app->exec.mode},
        {"tos.gamma_rad", o->gamma_rad},
        {"tos.omega1_radps", o->omega1_radps},
        {"tos.phase_sigma_deg", o->phase_sigma_rad / TS_DEG2RAD},
        {"tos.flags", (double)o->flags},
        {"tos.locked", (o->flags & TS_TOS_F_LOCKED) ? 1.0 : 0.0},
        {"tos.extrapolating", o->pulse_extrapolating ? 1.0 : 0.0},
        {"tos.alg", (double)o->active_alg},
        {"tos.alg2_solution", s->sol.from_alg2 ? 1.0 : 0.0},
        {"tos.pulse_armed", o->pulse_armed ? 1.0 : 0.0},
        {"tos.pulse_t_us", (double)o->pulse_t_us},
        {"tos.window_done", o->window_done ? 1.0 : 0.0},
        {"tos.l_fit_valid", s->fit2.valid ? 1.0 : 0.0},
        {"tos.l_fresh", s->fit2_fresh ? 1.0 : 0.0},
        {"tos.l_body_x", s->l_body[0]},
        {"tos.l_body_y", s->l_body[1]},
        {"tos.l_body_z", s->l_body[2]},
        {"tos.l_known", s->l0_known ? 1.0 : 0.0},
        {"tos.l0_x", s->l0_ref[0]},
        {"tos.l0_y", s->l0_ref[1]},
        {"tos.l0_z", s->l0_ref[2]},
        {"tos.resid_rad", s->sol.resid_rms_rad},
        {"tos.n_samples", (double)s->sol.n},
        {"tos.windows_ok", (double)s->windows_ok},
        {"tos.windows_refused", (double)s->windows_refused},
        {"tos.windows_short", (double)s->windows_short},
        {"tos.hist_rejects", (double)s->hist_rejects},
        {"tos.reacq", (double)s->reacq},
        {"tos.pulses", (double)s->pulse.fired},
        {"tos.status", (double)app->last_status},
        {"orbit.valid", app->orbit.out.valid ? 1.0 : 0.0},
        {"orbit.r_x_km", app->orbit.out.r_eci_km[0]},
        {"orbit.r_y_km", app->orbit.out.r_eci_km[1]},
        {"orbit.r_z_km", app->orbit.out.r_eci_km[2]},
        {"orbit.steps", (double)app->orbit.state.steps},
    };
    return ts_tm_fields_copy(f, max, all, sizeof all / sizeof all[0]);
}

static ts_status_t ib_reset(void *mem, ts_time_us_t t_us)
{
    ts_interball_app_t *app = (ts_interball_app_t *)mem;
    if (!app) {
        return TS_ERR_ARG;
    }
    static const ts_app_keep_t keep[] = {
        TS_APP_KEEP(ts_interball_app_t, cfg, cfg),
        TS_APP_KEEP(ts_interball_app_t, orbit.config, orbit.config),
        TS_APP_KEEP(ts_interball_app_t, orbit_r0_km, refs_cfg),
        TS_APP_KEEP(ts_interball_app_t, use_codes, tos_mode0),
    };
    ts_app_clear_except(app, sizeof *app, keep, sizeof keep / sizeof keep[0]);
    return start(app, t_us);
}

const ts_app_ops_t ts_app_interball_ops = {
    "interball", sizeof(ts_interball_app_t),
    ib_init,     ib_step,
    ib_sensors,  ib_actuators,
    ib_exec,     ib_tm_fields,
    ib_reset,
};
