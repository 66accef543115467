/* ROSAT mission application: module wiring, modes, telecommands, telemetry
 * (include/topspin/app_rosat.h; Bollner et al. 1994, seed 002 L3198). */
#include <math.h>
#include <string.h>
#include "topspin/app_param.h"
#include "topspin/ephem.h"
#include "topspin/igrf.h"
#include "topspin/math.h"
#include "topspin/app_rosat.h"

#define EARTH_RADIUS_KM 6378.137

void ts_rosat_app_defaults(ts_rosat_app_t *app)
{
    ts_rosat_app_config_t a = {15.0 * TS_DEG2RAD,
                               2.0 * TS_DEG2RAD,
                               300 * TS_US_PER_S,
                               5 * TS_US_PER_S,
                               TS_US_PER_S,
                               250 * TS_US_PER_S,
                               false,
                               398600.4418,
                               50.0 * TS_DEG2RAD,
                               8,
                               {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
    app->cfg = a;
    /* the skewed s gyro: the scenario's (0.57735026919, x3) normalised, bit for bit as the
     * simulator's mounting (sim/builtin/sensors.cpp) */
    const double ks = 0.57735026919, s = ks / sqrt(ks * ks + ks * ks + ks * ks);
    ts_v3_set(app->cfg.gyro_axis_body[0], 1.0, 0.0, 0.0);
    ts_v3_set(app->cfg.gyro_axis_body[1], s, s, s);
    ts_v3_set(app->cfg.gyro_axis_body[2], 0.0, 1.0, 0.0);
    ts_v3_set(app->cfg.gyro_axis_body[3], 0.0, 0.0, 1.0);
    ts_rosat_magrate_config_t m = {10 * TS_US_PER_S, TS_US_PER_S, 300 * TS_US_PER_S,
                                   5000.0,           80000.0,     15.0 * TS_DEG2RAD};
    app->mag_cfg = m;
    ts_rosat_ratesel_config_t *r = &app->rs_cfg;
    (void)memset(r, 0, sizeof *r);
    r->q_enter = 0.8;
    r->q_exit = 0.5;
    r->n_confirm = 20; /* 2 s at 10 Hz */
    r->n_lose = 5;
    r->gyro_enable_mask = 0x0F;
    r->sigma_gyro_radps = 2e-6;
    r->sigma_star_radps = 1e-5;
    /* sun rate: sqrt(2) x 0.02 deg noise over 5 s; magnetometer rate: noise plus the model term
     * error of ~1 deg attitude error at twice the orbital rate (docs/rosat.md s3) */
    r->sigma_sun_radps = 1e-4;
    r->sigma_mag_radps = 1e-4;
    /* Euler prior per sqrt(0.1 s step): unmodelled torques ~1e-4 N m; x10 while the coils act
     * and their torque is not modelled (0.01 N m on 2000 kg m^2) */
    r->sigma_prior_radps = 2e-6;
    ts_m3_identity(&r->inertia_kgm2);
    r->inertia_kgm2.m[0][0] = 2000.0; /* ROSAT-like: 2.4 t, telescope along x */
    r->inertia_kgm2.m[1][1] = 6500.0;
    r->inertia_kgm2.m[2][2] = 6800.0;
    ts_rosat_att_config_t t = {0.2 * TS_DEG2RAD,
                               1.0,
                               0.3,
                               20.0 / 3600.0 * TS_DEG2RAD,
                               600 * TS_US_PER_S,
                               0.5 * TS_DEG2RAD,
                               1.0 * TS_DEG2RAD,
                               2.0 * TS_DEG2RAD};
    app->att_cfg = t;
    ts_rosat_ctrl_config_t *c = &app->ctrl_cfg;
    (void)memset(c, 0, sizeof *c);
    c->kp_Nm_per_rad = 1.5; /* ~0.005 Hz bandwidth on 6500 kg m^2, damping ~0.9 */
    c->kd_Nms_per_rad = 120.0;
    ts_v3_set(c->sun_axis_body, -1.0, 0.0, 0.0);
    c->n_wheels = 4;
    const double k = 1.0 / sqrt(3.0);
    for (int j = 0; j < 4; j++) {
        ts_v3_set(c->wheel_axis_body[j], (j & 1) ? -k : k, (j & 2) ? -k : k, k);
    }
    c->wheel_inertia_kgm2 = 0.2;
    c->torque_max_Nm = 0.2;
    c->unload_gain_per_s = 0.002;
    c->coil_max_Am2 = 400.0;
    c->inhibit_in_shadow = true;
    c->period_us = 120 * TS_US_PER_S;
    c->blank_us = 3 * TS_US_PER_S;
    /* FDIR thresholds (docs/rosat.md s9 derives each) */
    ts_rosat_fdir_config_t f = {
        2 * TS_US_PER_S,   10, 65000.0, 10.0, 10000.0, 2000.0, 10 * TS_US_PER_S,
        0.03 * TS_DEG2RAD, 2,  0.5};
    app->fdir_cfg = f;
}

/* ---- parameters (scenario section [fsw]) ---- */
/* FDIR thresholds that are plain numbers: key, range (in the key's unit), scale to the field
 * (the fields in this order in set_param) */
typedef struct {
    const char *key;
    double lo, hi, scale;
} fdir_num_t;
static const fdir_num_t FDIR_NUM[] = {
    {"rosat.mag_range_nT", 1000.0, 1e6, 1.0},
    {"rosat.fdir_mag_clamp_margin_nT", 0.0, 1000.0, 1.0},
    {"rosat.fdir_mag_pin_min_nT", 100.0, 1e6, 1.0},
    {"rosat.fdir_mag_norm_nT", 100.0, 50000.0, 1.0},
    {"rosat.fdir_gyro_dps", 1e-4, 10.0, TS_DEG2RAD},
    {"rosat.fdir_gyro_min_perp", 0.0, 1.0, 1.0},
    {"rosat.fdir_sun_fov_deg", 1.0, 89.0, TS_DEG2RAD},
};

/* TS_ERR_ARG: unknown key; TS_ERR_RANGE: a value out of its range (refused, not converted). */
static ts_status_t set_param(ts_rosat_app_t *app, const char *key, double v, double q0[4],
                             double qt[4], bool *have_qt, uint8_t *mode)
{
    static const char *const qn[4] = {"rosat.q0_w", "rosat.q0_x", "rosat.q0_y", "rosat.q0_z"};
    static const char *const tn[4] = {"rosat.qt_w", "rosat.qt_x", "rosat.qt_y", "rosat.qt_z"};
    for (int i = 0; i < 4; i++) {
        if (strcmp(key, qn[i]) == 0) {
            q0[i] = v;
            return TS_OK;
        }
        if (strcmp(key, tn[i]) == 0) {
            qt[i] = v;
            *have_qt = true;
            return TS_OK;
        }
    }
    if (strncmp(key, "rosat.gyro", 10) == 0 && key[10] >= '0' && key[10] < '0' + TS_MAX_GYROS &&
        strncmp(&key[11], "_axis_", 6) == 0 && key[17] >= 'x' && key[17] <= 'z' &&
        key[18] == '\0') {
        app->cfg.gyro_axis_body[key[10] - '0'][key[17] - 'x'] = v;
        return TS_OK;
    }
    ts_rosat_ctrl_config_t *c = &app->ctrl_cfg;
    /* integers and times are converted checked: out of range is refused, never wrapped */
    const double day_s = 86400.0;
    if (strcmp(key, "rosat.mode") == 0) {
        return ts_app_param_u8(v, 0, (uint8_t)(TS_ROSAT_MODE_COUNT - 1), mode) ? TS_OK
                                                                               : TS_ERR_RANGE;
    }
    if (strcmp(key, "rosat.gyro_mask") == 0) {
        return ts_app_param_u8(v, 0, (uint8_t)((1u << TS_MAX_GYROS) - 1u),
                               &app->rs_cfg.gyro_enable_mask)
                   ? TS_OK
                   : TS_ERR_RANGE;
    }
    if (strcmp(key, "rosat.mag_period_s") == 0) {
        return ts_app_param_us(v, 0.0, day_s, &app->mag_cfg.period_us) ? TS_OK : TS_ERR_RANGE;
    }
    if (strcmp(key, "rosat.unload_period_s") == 0) {
        return ts_app_param_us(v, 0.0, day_s, &c->period_us) ? TS_OK : TS_ERR_RANGE;
    }
    if (strcmp(key, "rosat.blank_s") == 0) {
        return ts_app_param_us(v, 0.0, day_s, &c->blank_us) ? TS_OK : TS_ERR_RANGE;
    }
    if (strcmp(key, "rosat.settle_s") == 0) {
        return ts_app_param_us(v, 0.0, day_s, &app->mag_cfg.settle_us) ? TS_OK : TS_ERR_RANGE;
    }
    ts_rosat_fdir_config_t *f = &app->fdir_cfg;
    if (strcmp(key, "rosat.fdir_mag_dead_s") == 0) {
        return ts_app_param_us(v, 0.1, 3600.0, &f->mag_dead_us) ? TS_OK : TS_ERR_RANGE;
    }
    if (strcmp(key, "rosat.fdir_sun_dead_s") == 0) {
        return ts_app_param_us(v, 0.5, 3600.0, &f->sun_dead_us) ? TS_OK : TS_ERR_RANGE;
    }
    if (strcmp(key, "rosat.fdir_frozen_n") == 0) {
        return ts_app_param_u8(v, 2, 100, &f->frozen_n) ? TS_OK : TS_ERR_RANGE;
    }
    if (strcmp(key, "rosat.fdir_gyro_n") == 0) {
        return ts_app_param_u8(v, 1, 100, &f->gyro_n) ? TS_OK : TS_ERR_RANGE;
    }
    double *const fdir_dst[] = {&f->mag_range_nT,     &f->clamp_margin_nT, &f->pin_min_nT,
                                &f->norm_tol_nT,      &f->gyro_tol_radps,  &f->min_perp,
                                &app->cfg.sun_fov_rad};
    for (size_t i = 0; i < sizeof FDIR_NUM / sizeof FDIR_NUM[0]; i++) {
        if (strcmp(key, FDIR_NUM[i].key) == 0) {
            if (!(v >= FDIR_NUM[i].lo && v <= FDIR_NUM[i].hi)) {
                return TS_ERR_RANGE;
            }
            *fdir_dst[i] = v * FDIR_NUM[i].scale;
            return TS_OK;
        }
    }
    if (strcmp(key, "refs.field_degree") == 0) {
        uint8_t deg;
        if (!ts_app_param_u8(v, 0, TS_IGRF_NMAX, &deg)) {
            return TS_ERR_RANGE;
        }
        app->cfg.field_degree = deg;
    } else if (strcmp(key, "rosat.unload_inhibit_shadow") == 0) {
        c->inhibit_in_shadow = v != 0.0;
    } else if (strcmp(key, "rosat.update_limit_deg") == 0) {
        app->att_cfg.update_limit_rad = v * TS_DEG2RAD;
    } else if (strcmp(key, "rosat.unobs_angle_deg") == 0) {
        app->mag_cfg.unobs_angle_rad = v * TS_DEG2RAD;
    } else if (strcmp(key, "rosat.euler_coil_torque") == 0) {
        app->cfg.euler_coil_torque = v != 0.0;
    } else if (strcmp(key, "rosat.kp") == 0) {
        c->kp_Nm_per_rad = v;
    } else if (strcmp(key, "rosat.kd") == 0) {
        c->kd_Nms_per_rad = v;
    } else if (strcmp(key, "rosat.unload_gain") == 0) {
        c->unload_gain_per_s = v;
    } else if (strcmp(key, "rosat.coil_max_Am2") == 0) {
        c->coil_max_Am2 = v;
    } else if (strcmp(key, "rosat.h_bias_Nms") == 0) { /* momentum bias along the sun axis (-x) */
        ts_v3_scale(c->h_bias_body_Nms, v, c->sun_axis_body);
    } else if (strcmp(key, "rosat.wheel_inertia_kgm2") == 0) {
        c->wheel_inertia_kgm2 = v;
    } else if (strcmp(key, "rosat.Jxx") == 0 || strcmp(key, "rosat.Jyy") == 0 ||
               strcmp(key, "rosat.Jzz") == 0) {
        const size_t n = strlen(key); /* the axis from the last two letters, whatever the prefix */
        app->rs_cfg.inertia_kgm2.m[key[n - 2u] - 'x'][key[n - 1u] - 'x'] = v;
    } else {
        return TS_ERR_ARG;
    }
    return TS_OK;
}

static ts_status_t rosat_tc(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                            const uint8_t *data, size_t len);
static ts_status_t amcs_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us);
static ts_status_t hk_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us);

static ts_status_t init_modules(ts_rosat_app_t *app, ts_time_us_t t0_us, const double q0[4])
{
    ts_status_t st;
    if ((st = ts_rosat_magrate_init(&app->mag, &app->mag_cfg)) != TS_OK ||
        (st = ts_rosat_ratesel_init(&app->rs, &app->rs_cfg)) != TS_OK ||
        (st = ts_rosat_att_init(&app->att, &app->att_cfg)) != TS_OK ||
        /* the estimate is valid one frame before the first frame, which propagates it */
        (st = ts_rosat_att_set(&app->att, t0_us - TS_EXEC_DEFAULT_FRAME_US, q0)) != TS_OK ||
        (st = ts_rosat_ctrl_init(&app->ctrl, &app->ctrl_cfg)) != TS_OK ||
        (st = ts_rosat_fdir_init(&app->fdir, &app->fdir_cfg)) != TS_OK) {
        return st;
    }
    return TS_OK;
}

static ts_status_t start(ts_rosat_app_t *app, ts_time_us_t t0_us);

ts_status_t ts_rosat_app_init(ts_rosat_app_t *app, ts_time_us_t t0_us, const ts_app_param_t *params,
                              size_t n_params)
{
    if (!app || (n_params > 0u && !params)) {
        return TS_ERR_ARG;
    }
    (void)memset(app, 0, sizeof *app);
    ts_rosat_app_defaults(app);
    double q0[4] = {1, 0, 0, 0}, qt[4] = {1, 0, 0, 0};
    bool have_qt = false;
    uint8_t mode = TS_ROSAT_MODE_SURVIVAL;
    for (size_t i = 0; i < n_params; i++) {
        if (!params[i].key || !isfinite(params[i].value)) {
            return TS_ERR_ARG;
        }
        ts_status_t st = set_param(app, params[i].key, params[i].value, q0, qt, &have_qt, &mode);
        if (st != TS_OK) {
            return st;
        }
    }
    if (mode >= TS_ROSAT_MODE_COUNT) {
        return TS_ERR_RANGE;
    }
    for (int i = 0; i < TS_MAX_GYROS; i++) { /* a mounting axis is a unit vector (1e-6) */
        if (!(fabs(ts_v3_norm(app->cfg.gyro_axis_body[i]) - 1.0) <= 1e-6)) {
            return TS_ERR_RANGE;
        }
    }
    (void)memcpy(app->q0_eci, q0, sizeof app->q0_eci);
    app->mode0 = mode;
    ts_status_t st = start(app, t0_us);
    if (st != TS_OK) {
        return st;
    }
    return ts_quat_normalize(app->q_target_eci, have_qt ? qt : q0) == TS_OK ? TS_OK : TS_ERR_RANGE;
}

/* Everything but the configuration: the state right after init at t0_us. */
static ts_status_t start(ts_rosat_app_t *app, ts_time_us_t t0_us)
{
    ts_status_t st = init_modules(app, t0_us, app->q0_eci);
    if (st != TS_OK) {
        return st;
    }
    /* onboard models as flown: IGRF every 1 s, extrapolated; the apparent Sun every 10 s */
    app->refs_cfg = (ts_refs_config_t){
        app->cfg.field_degree, TS_US_PER_S, true, 10 * TS_US_PER_S, false, true, false, 0, NULL};
    if ((st = ts_refs_init(&app->refs, &app->refs_cfg)) != TS_OK) {
        return st;
    }
    if ((st = ts_exec_init(&app->exec, TS_EXEC_DEFAULT_FRAME_US, TS_ROSAT_MODE_COUNT,
                           app->mode0)) != TS_OK) {
        return st;
    }
    const ts_task_t tasks[] = {{"amcs", 1, 0, amcs_task, app}, {"rosat_hk", 10, 5, hk_task, app}};
    for (size_t i = 0; i < sizeof tasks / sizeof tasks[0]; i++) {
        if ((st = ts_exec_add_task(&app->exec, &tasks[i])) != TS_OK) {
            return st;
        }
    }
    ts_tc_handler_t h = {0x0500, 0x05FF, rosat_tc, app};
    app->exec.t_us = t0_us;
    return ts_exec_add_tc_handler(&app->exec, &h);
}

/* ---- telecommands 0x05xx: opcode -> module handler (app.h ts_app_tc_dispatch) ---- */
static ts_status_t range_att(const void *a, uint16_t op, const uint8_t *d, size_t len)
{
    (void)a;
    return ts_rosat_att_tc_check(op, d, len);
}

static ts_status_t range_ratesel(const void *a, uint16_t op, const uint8_t *d, size_t len)
{
    (void)a;
    return ts_rosat_ratesel_tc_check(op, d, len);
}

static ts_status_t range_ctrl(const void *a, uint16_t op, const uint8_t *d, size_t len)
{
    (void)a;
    return ts_rosat_ctrl_tc_check(op, d, len);
}

static ts_status_t tc_att(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t op,
                          const uint8_t *d, size_t len)
{
    ts_rosat_app_t *app = (ts_rosat_app_t *)ctx;
    (void)ex;
    return ts_rosat_att_tc(&app->att, &app->att_cfg, t_us, op, d, len);
}

static ts_status_t tc_ratesel(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t op,
                              const uint8_t *d, size_t len)
{
    ts_rosat_app_t *app = (ts_rosat_app_t *)ctx;
    (void)ex;
    const ts_status_t st = ts_rosat_ratesel_tc(&app->rs, &app->rs_cfg, t_us, op, d, len);
    if (st == TS_OK) {
        ts_rosat_fdir_clear_gyros(&app->fdir); /* ground re-enables: FDIR exclusions cleared */
    }
    return st;
}

static ts_status_t tc_ctrl(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t op,
                           const uint8_t *d, size_t len)
{
    ts_rosat_app_t *app = (ts_rosat_app_t *)ctx;
    (void)ex;
    return ts_rosat_ctrl_tc(&app->ctrl, &app->ctrl_cfg, t_us, op, d, len);
}

/* The inertial-hold target belongs to the application (it composes the controller's input):
 * the same quaternion check as the attitude update. */
static ts_status_t range_target(const void *a, uint16_t op, const uint8_t *d, size_t len)
{
    (void)a;
    (void)op;
    return ts_rosat_att_tc_check(TS_TC_ROSAT_SET_ATT, d, len);
}

static ts_status_t tc_target(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t op,
                             const uint8_t *d, size_t len)
{
    ts_rosat_app_t *app = (ts_rosat_app_t *)ctx;
    (void)ex;
    (void)t_us;
    (void)op;
    (void)len;
    double v[4];
    for (size_t i = 0; i < 4u; i++) {
        v[i] = ts_get_f64(&d[8u * i]);
    }
    return ts_quat_normalize(app->q_target_eci, v) == TS_OK ? TS_OK : TS_ERR_RANGE;
}

static const ts_app_tc_entry_t ROSAT_TC[] = {
    {TS_TC_ROSAT_GYRO_MASK, 1, 1, range_ratesel, tc_ratesel},
    {TS_TC_ROSAT_SET_ATT, 32, 32, range_att, tc_att},
    {TS_TC_ROSAT_SET_TARGET, 32, 32, range_target, tc_target},
    {TS_TC_ROSAT_UNLOAD_SHADOW, 1, 1, range_ctrl, tc_ctrl},
    {TS_TC_ROSAT_UPDATE_LIMIT, 8, 8, range_att, tc_att},
};

static ts_status_t rosat_tc(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                            const uint8_t *data, size_t len)
{
    return ts_app_tc_dispatch(ROSAT_TC, sizeof ROSAT_TC / sizeof ROSAT_TC[0], ctx, ex, t_us, opcode,
                              data, len);
}

/* ---- the 10 Hz AMCS frame ---- */
/* Reference vectors (refs.h) from the platform's reference block, else the onboard models at the
 * block's position: IGRF every 1 s, linearly extrapolated in between; the apparent Sun every
 * 10 s. A stale field model (date beyond its secular-variation range) is refused, as flown. */
static void onboard_refs(ts_rosat_app_t *app, ts_time_us_t t_us)
{
    ts_refs_input_t ri;
    ts_app_refs_input(&app->sensors, &ri);
    (void)ts_refs_step(&app->refs, &app->refs_cfg, t_us, &ri, &app->ref);
    if (app->ref.field_stale) {
        app->ref.field_valid = false;
    }
}

static bool compute_shadow(const ts_rosat_app_t *app)
{
    const ts_sensors_t *se = &app->sensors;
    if (!app->ref.pos_valid || !app->ref.sun_valid) {
        return !se->sun2.valid;
    }
    double s[3];
    if (ts_v3_unit(s, app->ref.sun_eci) != TS_OK) {
        return !se->sun2.valid;
    }
    /* cylindrical shadow: behind the Earth and within one Earth radius of the sun line */
    double along = ts_v3_dot(app->ref.r_eci_km, s), perp[3];
    ts_v3_axpy(perp, -along, s, app->ref.r_eci_km);
    return along < 0.0 && ts_v3_norm(perp) < EARTH_RADIUS_KM;
}

static uint8_t gyro_inputs(ts_rosat_app_t *app, ts_rosat_ratesel_input_t *ri)
{
    const ts_sensors_t *se = &app->sensors;
    uint8_t mask = 0;
    ri->n_gyro = se->gyro.n > TS_MAX_GYROS ? TS_MAX_GYROS : se->gyro.n;
    for (uint8_t i = 0; i < ri->n_gyro; i++) {
        /* a gyro FDIR excluded (rosat_fdir.h F1) counts as failed */
        ri->gyro_valid[i] =
            se->gyro.valid[i] && ((unsigned)app->fdir.gyro_failed_mask & (1u << i)) == 0u;
        ts_v3_copy(ri->gyro_axis_body[i], app->cfg.gyro_axis_body[i]); /* configuration */
        ri->gyro_rate_radps[i] = se->gyro.rate_radps[i] - app->att.drift_radps[i];
        if (ri->gyro_valid[i] && isfinite(se->gyro.rate_radps[i]) &&
            ((unsigned)app->rs_cfg.gyro_enable_mask & (1u << i)) != 0u) {
            mask = (uint8_t)(mask | (1u << i));
        }
    }
    return mask;
}

static void mag_rate(ts_rosat_app_t *app, ts_time_us_t t_us, const ts_rosat_ratesel_input_t *ri,
                     uint8_t gmask)
{
    const ts_sensors_t *se = &app->sensors;
    ts_rosat_magrate_input_t mi;
    (void)memset(&mi, 0, sizeof mi);
    /* FDIR first: a dead, stuck, clamped or off-model sample never reaches the rate or the
     * attitude update; the norm is judged only with the coils quiet (their field adds to it) */
    ts_rosat_fdir_mag_input_t fi;
    fi.valid = se->mag.valid;
    ts_v3_copy(fi.b_body_nT, se->mag.b_body_nT);
    fi.ref_valid = app->ref.field_valid && !app->ctrl_out.coils_on && !app->mag.coils_were_on &&
                   ts_time_diff_us(t_us, app->mag.t_coils_off_us) >= app->mag_cfg.settle_us;
    ts_v3_copy(fi.b_ref_nT, app->ref.b_eci_nT);
    mi.mag_valid = ts_rosat_fdir_mag(&app->fdir, &app->fdir_cfg, t_us, &fi);
    ts_v3_copy(mi.b_body_nT, se->mag.b_body_nT);
    mi.ref_valid = app->ref.field_valid;
    ts_v3_copy(mi.b_ref_nT, app->ref.b_eci_nT);
    (void)memcpy(mi.q_body_ref, app->att.q_body_eci, sizeof mi.q_body_ref);
    mi.coils_on = app->ctrl_out.coils_on;
    for (uint8_t i = 0; i < ri->n_gyro; i++) {
        if (((unsigned)gmask & (1u << i)) != 0u) {
            ts_v3_copy(mi.gyro_axis_body[mi.n_gyro++], ri->gyro_axis_body[i]);
        }
    }
    if (ts_rosat_magrate_step(&app->mag, &app->mag_cfg, t_us, &mi, &app->mag_out) != TS_OK) {
        app->status_errors++;
    }
    if (app->mag_out.new_rate) {
        app->t_mag_rate_us = t_us;
    }
}

static void sun_rate(ts_rosat_app_t *app, ts_time_us_t t_us)
{
    const ts_sensors_t *se = &app->sensors;
    ts_rosat_ratesel_meas_t *m = &app->sun_rate;
    m->fresh = false;
    const bool seen = se->sun2.valid && app->ref.sun_valid && ts_v3_is_finite(se->sun2.s_body);
    if (!seen) {
        /* the sensor samples slower than the frame (ROSAT 5 Hz): a frame without a sample keeps
         * the pair; a sun not seen for sun_lost_us is lost */
        if (t_us - app->t_sun_seen_us > app->cfg.sun_lost_us) {
            app->have_sun_prev = false;
        }
        m->available = m->available && app->have_sun_prev;
        return;
    }
    app->t_sun_seen_us = t_us;
    m->available = app->have_sun_prev;
    if (app->have_sun_prev && t_us - app->t_sun_prev_us < app->cfg.sun_rate_dt_us) {
        return;
    }
    if (app->have_sun_prev) {
        double dref[3], dref_b[3];
        ts_v3_sub(dref, app->ref.sun_eci, app->sun_prev_eci);
        ts_quat_rotate_frame(dref_b, app->att.q_body_eci, dref);
        double dt_s = (double)(t_us - app->t_sun_prev_us) * 1e-6;
        if (ts_rosat_magrate_vector_rate(m->w_body_radps, app->sun_prev_body, se->sun2.s_body,
                                         dref_b, dt_s) == TS_OK) {
            m->fresh = true;
            m->quality = 1.0;
            (void)ts_v3_unit(m->dir_b, se->sun2.s_body);
        }
    }
    app->have_sun_prev = true;
    app->t_sun_prev_us = t_us;
    ts_v3_copy(app->sun_prev_body, se->sun2.s_body);
    ts_v3_copy(app->sun_prev_eci, app->ref.sun_eci);
}

static void star_rate(ts_rosat_app_t *app, ts_time_us_t t_us)
{
    const ts_sensors_t *se = &app->sensors;
    ts_rosat_ratesel_meas_t *m = &app->star_rate;
    m->fresh = false;
    double q[4];
    if (!se->star.valid || ts_quat_normalize(q, se->star.q_body_eci) != TS_OK) {
        m->available = app->have_star_prev = false;
        return;
    }
    if (app->have_star_prev && t_us - app->t_star_prev_us <= 2 * TS_US_PER_S) {
        /* q2 = dq (x) q1 with dq = exp(w dt / 2): w dt = rotation vector of q2 q1^-1 */
        double qc[4], dq[4];
        ts_quat_conj(qc, app->q_star_prev);
        ts_quat_compose(dq, q, qc);
        double ang = ts_quat_angle(dq), s = sqrt(dq[1] * dq[1] + dq[2] * dq[2] + dq[3] * dq[3]);
        double dt_s = (double)(t_us - app->t_star_prev_us) * 1e-6;
        double k = s > 1e-15 ? ang / (s * dt_s) : 2.0 / dt_s;
        ts_v3_set(m->w_body_radps, k * dq[1], k * dq[2], k * dq[3]);
        m->available = m->fresh = true;
        m->quality = 1.0;
        ts_v3_set(m->dir_b, 1, 0, 0);
    }
    app->have_star_prev = true;
    app->t_star_prev_us = t_us;
    (void)memcpy(app->q_star_prev, q, sizeof q);
}

/* Known torque over the last frame for the Euler prior: wheel reaction, gravity gradient from the
 * onboard position, optionally the coil torque with the model field. */
static void known_torque(const ts_rosat_app_t *app, double T[3])
{
    ts_v3_copy(T, app->ctrl_out.torque_body_Nm);
    if (app->ref.pos_valid) {
        double r_b[3];
        ts_quat_rotate_frame(r_b, app->att.q_body_eci, app->ref.r_eci_km);
        double r = ts_v3_norm(r_b);
        if (r > EARTH_RADIUS_KM) { /* T_gg = 3 mu / r^5 r x J r (km -> m: r^-3 in m) */
            double Jr[3], g[3];
            ts_m3_mul_v3(Jr, &app->rs_cfg.inertia_kgm2, r_b);
            ts_v3_cross(g, r_b, Jr);
            ts_v3_axpy(T, 3.0 * app->cfg.earth_mu_km3s2 / (r * r * r * r * r), g, T);
        }
    }
    if (app->cfg.euler_coil_torque && app->ctrl_out.coils_on && app->ref.field_valid) {
        double b_b[3], mxb[3];
        ts_quat_rotate_frame(b_b, app->att.q_body_eci, app->ref.b_eci_nT);
        ts_v3_cross(mxb, app->ctrl_out.coil_dipole_Am2, b_b);
        ts_v3_axpy(T, 1e-9, mxb, T);
    }
}

static void select_rate(ts_rosat_app_t *app, ts_time_us_t t_us, ts_rosat_ratesel_input_t *ri)
{
    ri->src[TS_ROSAT_RATE_STAR] = app->star_rate;
    ri->src[TS_ROSAT_RATE_SUN] = app->sun_rate;
    ts_rosat_ratesel_meas_t *mm = &ri->src[TS_ROSAT_RATE_MAG];
    mm->available = app->mag.rates > 0u && t_us - app->t_mag_rate_us <= app->cfg.mag_age_us;
    mm->fresh = app->mag_out.new_rate;
    /* quality from the geometry: 0.5 (q_exit) exactly at the unobservability threshold */
    double thr = sin(app->mag_cfg.unobs_angle_rad);
    mm->quality = thr > 0.0 ? fmin(1.0, 0.5 * app->mag_out.obs_metric / thr) : 1.0;
    ts_v3_copy(mm->w_body_radps, app->mag_out.w_perp_body_radps);
    ts_v3_copy(mm->dir_b, app->mag_out.b_unit_body);
    known_torque(app, ri->torque_body_Nm);
    ri->prior_scale = app->ctrl_out.coils_on && !app->cfg.euler_coil_torque ? 10.0 : 1.0;
    ts_v3_copy(ri->h_wheels_body_Nms, app->ctrl_out.h_wheels_body_Nms);
    if (ts_rosat_ratesel_step(&app->rs, &app->rs_cfg, t_us, ri, &app->rs_out) != TS_OK) {
        app->status_errors++;
    }
}

static void attitude(ts_rosat_app_t *app, ts_time_us_t t_us, uint8_t gmask,
                     const ts_rosat_ratesel_input_t *ri)
{
    const ts_sensors_t *se = &app->sensors;
    ts_rosat_att_input_t ai;
    (void)memset(&ai, 0, sizeof ai);
    ts_v3_copy(ai.w_body_radps, app->rs_out.w_body_radps);
    ai.gyros_used_mask = gmask;
    ai.n_gyro = ri->n_gyro;
    (void)memcpy(ai.gyro_axis_body, ri->gyro_axis_body, sizeof ai.gyro_axis_body);
    ai.sun_valid = se->sun2.valid && app->ref.sun_valid;
    ts_v3_copy(ai.sun_body, se->sun2.s_body);
    ts_v3_copy(ai.sun_eci, app->ref.sun_eci);
    ai.mag_valid = app->mag_out.sampled && app->ref.field_valid; /* clean (coil-free) samples */
    ts_v3_copy(ai.b_body_nT, se->mag.b_body_nT);
    ts_v3_copy(ai.b_eci_nT, app->ref.b_eci_nT);
    /* without the sun the magnetometer corrections carry the ~1 deg field-model error alone:
     * the drift estimate is held (docs/rosat.md s9) */
    ai.drift_hold = (app->fdir.flags & TS_ROSAT_FDIR_SUN_DEAD) != 0u;
    if (ts_rosat_att_step(&app->att, &app->att_cfg, t_us, &ai, &app->att_out) != TS_OK) {
        app->status_errors++;
    }
    if (app->att_out.sun_used && app->att_out.mag_used) {
        app->t_combined_us = t_us;
    }
}

/* Sensor FDIR of the frame (rosat_fdir.h): sun liveness against the onboard geometry, gyro
 * consistency (F1) with the magnetometer rate; every flag that comes up is an ST[05,2] event. */
static void fdir_frame(ts_rosat_app_t *app, ts_exec_t *ex, ts_time_us_t t_us,
                       const ts_rosat_ratesel_input_t *ri, uint8_t gmask)
{
    const ts_sensors_t *se = &app->sensors;
    ts_rosat_fdir_input_t fi;
    (void)memset(&fi, 0, sizeof fi);
    fi.sun_sample = se->sun2.valid;
    if (!app->in_shadow && app->ref.sun_valid && app->ref.pos_valid) {
        double s_pred[3];
        ts_quat_rotate_frame(s_pred, app->att.q_body_eci, app->ref.sun_eci);
        fi.sun_expected = ts_v3_angle(s_pred, app->ctrl_cfg.sun_axis_body) < app->cfg.sun_fov_rad;
    }
    fi.n_gyro = ri->n_gyro;
    fi.gyro_used_mask = gmask;
    for (uint8_t i = 0; i < ri->n_gyro; i++) {
        fi.gyro_valid[i] = se->gyro.valid[i];
        fi.gyro_rate_radps[i] = ri->gyro_rate_radps[i];
        fi.gyro_raw_radps[i] = se->gyro.rate_radps[i];
    }
    (void)memcpy(fi.gyro_axis_body, ri->gyro_axis_body, sizeof fi.gyro_axis_body);
    ts_v3_copy(fi.w_body_radps, app->rs_out.w_body_radps);
    fi.mag_sampled = app->mag_out.sampled;
    fi.mag_new_rate = app->mag_out.new_rate;
    ts_v3_copy(fi.w_perp_body_radps, app->mag_out.w_perp_body_radps);
    ts_v3_copy(fi.b_unit_body, app->mag_out.b_unit_body);
    ts_rosat_fdir_output_t fo;
    if (ts_rosat_fdir_step(&app->fdir, &app->fdir_cfg, t_us, &fi, &fo) != TS_OK) {
        app->status_errors++;
        fo.flags = app->fdir.flags;
        fo.gyro_failed_mask = app->fdir.gyro_failed_mask;
    }
    for (unsigned k = 0; k < (unsigned)TS_ROSAT_FDIR_FLAG_COUNT; k++) {
        if (app->fdir_sent[k] == app->fdir.events[k]) {
            continue;
        }
        app->fdir_sent[k] = app->fdir.events[k];
        uint8_t p[3 + 8];
        p[0] = (uint8_t)(1u << k);
        p[1] = fo.flags;
        p[2] = fo.gyro_failed_mask;
        (void)ts_put_i64(&p[3], t_us);
        (void)ts_tm_push(&ex->tm, TS_TM_ROSAT, 3, t_us, p, sizeof p);
    }
}

/* Solar-array constraint (15 deg): the sun sensor disagreeing with the estimate by more means the
 * inertial reference is lost -> SURVIVAL. */
static void fdir_sun(const ts_rosat_app_t *app, ts_exec_t *ex)
{
    const ts_sensors_t *se = &app->sensors;
    if (ex->mode == TS_ROSAT_MODE_SURVIVAL || !se->sun2.valid || !app->ref.sun_valid) {
        return;
    }
    double s_pred[3];
    ts_quat_rotate_frame(s_pred, app->att.q_body_eci, app->ref.sun_eci);
    if (ts_v3_angle(s_pred, se->sun2.s_body) > app->cfg.fdir_sun_rad) {
        (void)ts_exec_set_mode(ex, TS_ROSAT_MODE_SURVIVAL, 0x0550);
    }
}

/* Star-acquisition support: a recent combined sun + magnetometer update within the gate. */
static void star_gate(ts_rosat_app_t *app, const ts_exec_t *ex, ts_time_us_t t_us)
{
    app->star_gate_ok = ex->mode == TS_ROSAT_MODE_STAR_ACQ && app->t_combined_us > 0 &&
                        t_us - app->t_combined_us <= app->cfg.star_gate_age_us &&
                        app->att.last_residual_rad <= app->cfg.star_gate_rad;
}

static void control(ts_rosat_app_t *app, const ts_exec_t *ex, ts_time_us_t t_us)
{
    const ts_sensors_t *se = &app->sensors;
    ts_rosat_ctrl_input_t ci;
    (void)memset(&ci, 0, sizeof ci);
    if (ex->mode == TS_ROSAT_MODE_SURVIVAL) {
        ci.mode = se->sun2.valid && !app->in_shadow ? TS_ROSAT_CTRL_SUN : TS_ROSAT_CTRL_HOLD;
    } else {
        ci.mode = TS_ROSAT_CTRL_INERTIAL;
    }
    (void)memcpy(ci.q_body_eci, app->att.q_body_eci, sizeof ci.q_body_eci);
    ts_v3_copy(ci.w_body_radps, app->rs_out.w_body_radps);
    (void)memcpy(ci.q_target_eci, app->q_target_eci, sizeof ci.q_target_eci);
    ci.sun_valid = se->sun2.valid;
    ts_v3_copy(ci.sun_body, se->sun2.s_body);
    /* a dead sun sensor leaves the attitude to the magnetometer as in shadow: unloading waits
     * (coil-free samples every mag_period_s, no coil torque in the Euler prior; docs/rosat.md s9)
     */
    ci.in_shadow = app->in_shadow || (app->fdir.flags & TS_ROSAT_FDIR_SUN_DEAD) != 0u;
    ci.field_valid = app->ref.field_valid;
    ts_quat_rotate_frame(ci.b_body_nT, app->att.q_body_eci, app->ref.b_eci_nT);
    ci.wheels_valid = se->wheels.valid && se->wheels.n >= app->ctrl_cfg.n_wheels;
    (void)memcpy(ci.wheel_speed_radps, se->wheels.speed_radps, sizeof ci.wheel_speed_radps);
    if (ts_rosat_ctrl_step(&app->ctrl, &app->ctrl_cfg, t_us, &ci, &app->ctrl_out) != TS_OK) {
        app->status_errors++;
    }
    ts_actuators_t *a = &app->actuators;
    for (int j = 0; j < TS_MAX_WHEELS; j++) {
        a->wheel_torque_Nm[j] = j < app->ctrl_cfg.n_wheels ? app->ctrl_out.wheel_torque_Nm[j] : 0.0;
    }
    for (int i = 0; i < TS_MAX_COILS; i++) {
        a->coil_dipole_Am2[i] = i < 3 ? app->ctrl_out.coil_dipole_Am2[i] : 0.0;
        a->coil_on[i] = i < 3 && app->ctrl_out.coils_on;
    }
}

static void send_switches(ts_rosat_app_t *app, ts_exec_t *ex)
{
    while (app->switches_sent < app->rs.n_switches) {
        uint32_t back = app->rs.n_switches - 1u - app->switches_sent;
        ts_rosat_ratesel_switch_t e;
        if (ts_rosat_ratesel_log_get(&app->rs, back, &e) == TS_OK) {
            uint8_t p[3 + 8];
            p[0] = e.from;
            p[1] = e.to;
            p[2] = e.reason;
            (void)ts_put_i64(&p[3], e.t_us);
            (void)ts_tm_push(&ex->tm, TS_TM_ROSAT, 1, e.t_us, p, sizeof p);
        }
        app->switches_sent++; /* entries overwritten in the ring are skipped (counted in HK) */
    }
}

static ts_status_t amcs_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_rosat_app_t *app = (ts_rosat_app_t *)ctx;
    app->frames++;
    onboard_refs(app, t_us);
    app->in_shadow = compute_shadow(app);
    ts_rosat_ratesel_input_t ri;
    (void)memset(&ri, 0, sizeof ri);
    uint8_t gmask = gyro_inputs(app, &ri);
    mag_rate(app, t_us, &ri, gmask);
    sun_rate(app, t_us);
    star_rate(app, t_us);
    select_rate(app, t_us, &ri);
    fdir_frame(app, ex, t_us, &ri, gmask);
    fdir_sun(app, ex); /* on the innovation, before the update absorbs it */
    attitude(app, t_us, gmask, &ri);
    star_gate(app, ex, t_us);
    control(app, ex, t_us);
    send_switches(app, ex);
    return TS_OK;
}

static ts_status_t hk_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    const ts_rosat_app_t *app = (const ts_rosat_app_t *)ctx;
    uint8_t
        p[7 * 8 + 2 * 4 + 4 + 4]; /* q, w (f64); drift (f32); switches; src, flags, mode, errors */
    size_t n = 0;
    for (int i = 0; i < 4; i++) {
        n += ts_put_f64(&p[n], app->att.q_body_eci[i]);
    }
    for (int i = 0; i < 3; i++) {
        n += ts_put_f64(&p[n], app->rs_out.w_body_radps[i]);
    }
    for (int i = 0; i < 2; i++) {
        n += ts_put_f32(&p[n], (float)app->att.drift_radps[i]);
    }
    n += ts_put_u32(&p[n], app->rs.n_switches);
    p[n++] = (uint8_t)app->rs.src;
    p[n++] = (uint8_t)((app->in_shadow ? 1u : 0u) | (app->mag_out.unobservable ? 2u : 0u) |
                       (app->ctrl_out.unloading ? 4u : 0u) | (app->star_gate_ok ? 8u : 0u) |
                       ((app->fdir.flags & 0x0Fu) != 0u ? 16u : 0u) |
                       ((app->fdir.flags & TS_ROSAT_FDIR_SUN_DEAD) != 0u ? 32u : 0u) |
                       ((app->fdir.flags & 0x60u) != 0u ? 64u : 0u));
    p[n++] = ex->mode;
    p[n++] = (uint8_t)(app->status_errors > 255u ? 255u : app->status_errors);
    return ts_tm_push(&ex->tm, TS_TM_ROSAT, 2, t_us, p, n);
}

ts_status_t ts_rosat_app_reset(ts_rosat_app_t *app, ts_time_us_t t_us)
{
    if (!app) {
        return TS_ERR_ARG;
    }
    static const ts_app_keep_t keep[] = {TS_APP_KEEP(ts_rosat_app_t, cfg, fdir_cfg),
                                         TS_APP_KEEP(ts_rosat_app_t, q_target_eci, mode0)};
    ts_app_clear_except(app, sizeof *app, keep, sizeof keep / sizeof keep[0]);
    return start(app, t_us);
}

ts_status_t ts_rosat_app_step(ts_rosat_app_t *app, ts_time_us_t t_us)
{
    if (!app) {
        return TS_ERR_ARG;
    }
    return ts_exec_step(&app->exec, t_us);
}

/* ---- ts_app_ops_t adapter ---- */
static ts_status_t op_init(void *mem, ts_time_us_t t0_us, const ts_app_param_t *params,
                           size_t n_params)
{
    return ts_rosat_app_init((ts_rosat_app_t *)mem, t0_us, params, n_params);
}

static ts_status_t op_step(void *mem, ts_time_us_t t_us)
{
    return ts_rosat_app_step((ts_rosat_app_t *)mem, t_us);
}

static ts_status_t op_reset(void *mem, ts_time_us_t t_us)
{
    return ts_rosat_app_reset((ts_rosat_app_t *)mem, t_us);
}

TS_APP_DEFINE_ACCESSORS(op, ts_rosat_app_t)

static uint32_t fdir_events(const ts_rosat_app_t *a)
{
    uint32_t n = 0;
    for (unsigned k = 0; k < (unsigned)TS_ROSAT_FDIR_FLAG_COUNT; k++) {
        n += a->fdir.events[k];
    }
    return n;
}

static size_t op_tm_fields(const void *mem, ts_tm_field_t *f, size_t max)
{
    const ts_rosat_app_t *a = (const ts_rosat_app_t *)mem;
    const ts_tm_field_t all[] = {
        {"exec.mode", (double)a->exec.mode},
        {"rosat.q0", a->att.q_body_eci[0]},
        {"rosat.q1", a->att.q_body_eci[1]},
        {"rosat.q2", a->att.q_body_eci[2]},
        {"rosat.q3", a->att.q_body_eci[3]},
        {"rosat.w_x_radps", a->rs_out.w_body_radps[0]},
        {"rosat.w_y_radps", a->rs_out.w_body_radps[1]},
        {"rosat.w_z_radps", a->rs_out.w_body_radps[2]},
        {"rosat.rate_src", (double)a->rs.src},
        {"rosat.rate_switches", (double)a->rs.n_switches},
        {"rosat.magrate_new", a->mag_out.new_rate ? 1.0 : 0.0},
        {"rosat.magrate_t_s", (double)a->mag_out.t_rate_us * 1e-6},
        {"rosat.w_perp_x_radps", a->mag_out.w_perp_body_radps[0]},
        {"rosat.w_perp_y_radps", a->mag_out.w_perp_body_radps[1]},
        {"rosat.w_perp_z_radps", a->mag_out.w_perp_body_radps[2]},
        {"rosat.unobservable", a->mag_out.unobservable ? 1.0 : 0.0},
        {"rosat.obs_metric", a->mag_out.obs_metric},
        {"rosat.in_shadow", a->in_shadow ? 1.0 : 0.0},
        {"rosat.unloading", a->ctrl_out.unloading ? 1.0 : 0.0},
        {"rosat.coils_on", a->ctrl_out.coils_on ? 1.0 : 0.0},
        {"rosat.att_residual_deg", a->att.last_residual_rad * TS_RAD2DEG},
        {"rosat.att_updates", (double)a->att.updates},
        {"rosat.drift0_dps", a->att.drift_radps[0] * TS_RAD2DEG},
        {"rosat.drift1_dps", a->att.drift_radps[1] * TS_RAD2DEG},
        {"rosat.ctrl_err_deg", a->ctrl_out.att_err_rad * TS_RAD2DEG},
        {"rosat.star_gate_ok", a->star_gate_ok ? 1.0 : 0.0},
        {"rosat.status_errors", (double)a->status_errors},
        {"rosat.fdir_flags", (double)a->fdir.flags},
        {"rosat.fdir_gyro_failed", (double)a->fdir.gyro_failed_mask},
        {"rosat.fdir_events", (double)fdir_events(a)},
        {"rosat.fdir_mag_refused", (double)a->fdir.mag_refused},
        {"rosat.fdir_resid0_dps", a->fdir.resid_radps[0] * TS_RAD2DEG},
        {"rosat.fdir_resid1_dps", a->fdir.resid_radps[1] * TS_RAD2DEG},
    };
    return ts_tm_fields_copy(f, max, all, sizeof all / sizeof all[0]);
}

const ts_app_ops_t ts_app_rosat_ops = {
    "rosat", sizeof(ts_rosat_app_t), op_init,  op_step, op_sensors, op_actuators,
    op_exec, op_tm_fields,           op_reset,
};
