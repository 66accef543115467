/* INTERBALL mission application: the TS estimator (src/adcs/tos) in the executive. */
#include <math.h>
#include <stddef.h>
#include <string.h>
#include "topspin/app_interball.h"
#include "topspin/ephem.h"
#include "topspin/igrf.h"

enum { IB_MODE_NOMINAL, IB_MODE_COUNT };

#define IB_EARTH_RADIUS_KM 6378.137

/* ---------------------------------------------------------------- parameters ---- */
typedef struct {
    const char *key;
    size_t off;   /* offset of a double in tos_config_t */
    double scale; /* parameter unit -> config unit */
} ib_param_t;

static const ib_param_t k_params[] = {
    {"tos.sample_step_s", offsetof(tos_config_t, sample_step_s), 1.0},
    {"tos.window_s", offsetof(tos_config_t, window_s), 1.0},
    {"tos.extrap_s", offsetof(tos_config_t, extrap_s), 1.0},
    {"tos.shadow_extrap_s", offsetof(tos_config_t, shadow_extrap_s), 1.0},
    {"tos.eps_deg", offsetof(tos_config_t, eps_rad), TS_DEG2RAD},
    {"tos.c_ratio", offsetof(tos_config_t, c_ratio), 1.0},
    {"tos.max_resid_deg", offsetof(tos_config_t, max_resid_rad), TS_DEG2RAD},
    {"tos.outlier_deg", offsetof(tos_config_t, outlier_rad), TS_DEG2RAD},
    {"tos.max_phase_unc_deg", offsetof(tos_config_t, max_phase_unc_rad), TS_DEG2RAD},
    {"tos.alg1_alt_max_km", offsetof(tos_config_t, alg1_alt_max_km), 1.0},
    {"tos.l0_alt_min_km", offsetof(tos_config_t, l0_alt_min_km), 1.0},
    {"tos.search_alt_min_km", offsetof(tos_config_t, search_alt_min_km), 1.0},
    {"tos.alg2_step_s", offsetof(tos_config_t, alg2_step_s), 1.0},
};

static ts_status_t apply_special(ts_interball_app_t *app, const char *key, double v)
{
    tos_config_t *c = &app->cfg;
    if (strcmp(key, "tos.period_min_s") == 0 && v > 0.0)
        c->omega_max_radps = TS_TWO_PI / v;
    else if (strcmp(key, "tos.period_max_s") == 0 && v > 0.0)
        c->omega_min_radps = TS_TWO_PI / v;
    else if (strcmp(key, "tos.min_sun_field_deg") == 0 && v >= 0.0 && v < 90.0)
        c->min_sin_sv = sin(v * TS_DEG2RAD);
    else if (strcmp(key, "tos.harmonics") == 0 && v >= 0.0 && v <= 3.0)
        c->harmonics = (unsigned)v;
    else if (strcmp(key, "tos.mode") == 0 && v >= 0.0 && v < (double)TOS_MODE_COUNT)
        app->tos.mode = (uint8_t)v;
    else if (strcmp(key, "tos.field_degree") == 0 && v >= 1.0 && v <= (double)TS_IGRF_NMAX)
        app->field_degree = (unsigned)v;
    else if (strcmp(key, "tos.use_codes") == 0)
        app->use_codes = v != 0.0;
    else if (strcmp(key, "tos.sun_lsb_arcmin") == 0 && v > 0.0 && v <= 60.0)
        app->sun_lsb_arcmin = v;
    else if (strcmp(key, "tos.sun_theta_arcmin") == 0 && fabs(v) <= 5400.0)
        app->sun_theta_arcmin = v;
    else if (strcmp(key, "tos.sun_psi_arcmin") == 0 && fabs(v) <= 5400.0)
        app->sun_psi_arcmin = v;
    else
        return TS_ERR_ARG;
    return TS_OK;
}

static ts_status_t apply_param(ts_interball_app_t *app, const ts_app_param_t *p)
{
    if (!p->key || !isfinite(p->value))
        return TS_ERR_ARG;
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
/* Reference vectors in J2000: the reference block's Sun and field when present (replay or
 * external simulator), else the onboard models (Sun series, IGRF of degree field_degree) at the
 * position of the block; the J2000 ecliptic pole. */
static void onboard_refs(const ts_interball_app_t *app, ts_time_us_t t_us, tos_input_t *in)
{
    const ts_sensors_t *s = &app->sensors;
    if (!s->ref.pos_valid || !ts_v3_is_finite(s->ref.r_eci_km))
        return;
    const double *r = s->ref.r_eci_km;
    in->alt_km = ts_v3_norm(r) - IB_EARTH_RADIUS_KM;
    ts_v3_copy(in->r_eci_km, r);
    in->pos_valid = true;
    if (s->ref.sun_valid) {
        ts_v3_copy(in->s_ref, s->ref.sun_eci);
    } else {
        double rs[3];
        ts_sun_pos_eci(t_us, rs);
        ts_v3_sub(rs, rs, r); /* spacecraft -> Sun */
        if (ts_v3_unit(in->s_ref, rs) != TS_OK)
            return;
    }
    if (s->ref.field_valid) {
        ts_v3_copy(in->b_ref_nT, s->ref.b_eci_nT);
        in->field_ok = true;
    } else {
        ts_status_t st = ts_igrf_eci(&ts_igrf14_model, t_us, app->field_degree, r, in->b_ref_nT);
        in->field_ok = (st == TS_OK);
    }
    ts_v3_copy(in->n_ref, app->n_ref);
    in->ref_valid = true;
}

static void make_input(const ts_interball_app_t *app, ts_time_us_t t_us, tos_input_t *in)
{
    const ts_sensors_t *s = &app->sensors;
    memset(in, 0, sizeof *in);
    in->sun_valid = s->sun2.valid;
    if (s->sun2.valid && app->use_codes)
        tos_sun_decode(s->sun2.k1, s->sun2.k2, app->sun_lsb_arcmin, app->sun_theta_arcmin,
                       app->sun_psi_arcmin, in->s_body);
    else if (s->sun2.valid)
        ts_v3_copy(in->s_body, s->sun2.s_body);
    in->mag_valid = s->mag.valid;
    if (s->mag.valid)
        ts_v3_copy(in->b_body_nT, s->mag.b_body_nT);
    onboard_refs(app, t_us, in);
}

static ts_status_t tos_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_interball_app_t *app = (ts_interball_app_t *)ctx;
    tos_input_t in;
    make_input(app, t_us, &in);
    ts_status_t st = tos_step(&app->tos, &app->cfg, t_us, &in, &app->out);
    app->last_status = st;
    ts_actuators_t *a = &app->actuators;
    a->ts_pulse_armed = app->out.pulse_armed;
    a->ts_pulse_t_us = app->out.pulse_t_us;
    a->ts_pulse_extrapolating = app->out.pulse_extrapolating;
    if (app->out.window_done) {
        uint8_t p[TOS_TM_PAYLOAD_BYTES];
        size_t n = tos_tm_payload(&app->tos, p, sizeof p);
        if (n > 0 && ts_tm_push(&ex->tm, TS_TM_TOS, 1, t_us, p, n) == TS_OK)
            app->tm_windows++;
    }
    return st;
}

static ts_status_t tos_tc_handler(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                                  const uint8_t *data, size_t len)
{
    ts_interball_app_t *app = (ts_interball_app_t *)ctx;
    (void)ex;
    if (opcode == TOS_TC_SET_ORBIT)
        return TS_ERR_STATE; /* this build takes the position from the reference block */
    return tos_tc(&app->tos, &app->cfg, t_us, opcode, data, len);
}

ts_status_t ts_interball_app_init(ts_interball_app_t *app, ts_time_us_t t0_us,
                                  const ts_app_param_t *params, size_t n_params)
{
    if (!app || (n_params > 0 && !params))
        return TS_ERR_ARG;
    memset(app, 0, sizeof *app);
    tos_config_default(&app->cfg);
    app->sun_lsb_arcmin = 0.5;
    app->sun_theta_arcmin = -2048.0;
    app->sun_psi_arcmin = -2048.0;
    app->use_codes = true;
    app->field_degree = 8; /* ROSAT flew degree 8; the onboard model */
    ts_ecliptic_pole_eci(t0_us, false, app->n_ref); /* J2000 ecliptic: same frame as Sun, field */
    ts_status_t st = tos_init(&app->tos, &app->cfg);
    if (st != TS_OK)
        return st;
    for (size_t i = 0; i < n_params; i++)
        if (apply_param(app, &params[i]) != TS_OK)
            return TS_ERR_ARG;
    uint8_t mode = app->tos.mode;
    if ((st = tos_init(&app->tos, &app->cfg)) != TS_OK)
        return st;
    app->tos.mode = mode;
    st = ts_exec_init(&app->exec, TS_EXEC_DEFAULT_FRAME_US, IB_MODE_COUNT, IB_MODE_NOMINAL);
    if (st != TS_OK)
        return st;
    const ts_task_t task = {"tos", 1, 0, tos_task, app};
    const ts_tc_handler_t tc = {0x0300, 0x03ff, tos_tc_handler, app};
    if ((st = ts_exec_add_task(&app->exec, &task)) != TS_OK ||
        (st = ts_exec_add_tc_handler(&app->exec, &tc)) != TS_OK)
        return st;
    app->exec.t_us = t0_us;
    return TS_OK;
}

ts_status_t ts_interball_app_step(ts_interball_app_t *app, ts_time_us_t t_us)
{
    if (!app)
        return TS_ERR_ARG;
    ts_status_t st = ts_exec_step(&app->exec, t_us);
    if (st != TS_OK)
        app->step_errors++;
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
    const tos_state_t *s = &app->tos;
    const tos_output_t *o = &app->out;
    const ts_tm_field_t all[] = {
        {"exec.mode", (double)app->exec.mode},
        {"tos.gamma_rad", o->gamma_rad},
        {"tos.omega1_radps", o->omega1_radps},
        {"tos.flags", (double)o->flags},
        {"tos.locked", (o->flags & TOS_F_LOCKED) ? 1.0 : 0.0},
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
        {"tos.reacq", (double)s->reacq},
        {"tos.pulses", (double)s->pulse.fired},
        {"tos.status", (double)app->last_status},
    };
    return ts_tm_fields_copy(f, max, all, sizeof all / sizeof all[0]);
}

const ts_app_ops_t ts_app_interball_ops = {
    "interball",  sizeof(ts_interball_app_t), ib_init, ib_step, ib_sensors, ib_actuators, ib_exec,
    ib_tm_fields,
};
