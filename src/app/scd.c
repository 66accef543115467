/* SCD mission application: rate estimators, SCD2 spin-plane coil electronics with autonomy, and
 * the spin-axis manoeuvre executor, run by the executive at 10 Hz (docs/spincoil.md). */
#include <math.h>
#include <string.h>
#include "topspin/app_param.h"
#include "topspin/app_scd.h"

/* a magnetometer silent for longer than this (3 samples at SCD's 2 Hz) ends the magnetometer rate
 */
#define SCD_MAG_MAX_AGE_US (INT64_C(1500000))
#include "topspin/math.h"

enum { SCD_MODE_SAFE, SCD_MODE_NOMINAL, SCD_MODE_COUNT };

static const double RPM = TS_TWO_PI / 60.0;
#define SCD_S(x) ((ts_time_us_t)((x)*1e6))
/* Physics bound of the magnetometer gyro's rate checks: the SCD2 spin-plane coil (4 A m^2) in
 * the strongest LEO field (60 uT) on I_z = 13.4 kg m^2 gives 1.8e-5 rad/s^2; twice that. */
#define SCD_MAG_MAX_ACCEL_RADPS2 3.6e-5
/* Spin-plane / total field below which the magnetometer gyro takes no crossing (issue 19 sweep,
 * docs/spincoil.md s2). */
#define SCD_MAG_MIN_PERP_RATIO 0.35

/* ---- default configuration ---- */
static void defaults(ts_scd_app_t *a)
{
    /* meridian crossings: 5..200 rpm, adaptive +/- 20 %, 16 revolutions averaged */
    const ts_spincoil_pulse_config_t dss = {1.0, SCD_S(0.3), SCD_S(12.0), 0.2, 16, 4, 3, SCD_S(30)};
    /* toggle bit: 16 revolutions per toggle, 5..200 rpm */
    const ts_spincoil_toggle_config_t tog = {
        {16.0, SCD_S(4.8), SCD_S(192.0), 0.15, 16, 2, 4, SCD_S(400)}};
    a->dss_cfg = dss;
    a->toggle_cfg = tog;
    ts_spincoil_maggyro_config_t g = {
        SCD_S(0.1),
        SCD_S(0.35),
        8000.0, /* 80 mG: below it the in-plane field direction can swing fast */
        SCD_MAG_MIN_PERP_RATIO,
        0.35,
        0.05,
        true,
        0,
        1,
        48,   /* crossings: 12 apparent revolutions (24 s at 30 rpm) */
        0.4,  /* quarter turns: the hypothesis test */
        0.15, /* quarter turns: uniform-rotation residual */
        0.01, /* x/y rate agreement */
        0.2,  /* rad: x/y 90 deg phase */
        SCD_MAG_MAX_ACCEL_RADPS2,
        0.2 * RPM,
    };
    a->gyro_cfg = g;
    const ts_spincoil_switch_config_t sw = {
        {0, 0, 1},
        {{1, 0, 0}, {0, 1, 0}},
        4.0,
        120 * TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS,
        60 * TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS,
        true,
        SCD_S(0.1),
    };
    a->sw_cfg = sw;
    const ts_spincoil_bias_config_t bias = {120.0, SCD_S(0.1), 5.0 * RPM, {0, 0, 1}};
    a->bias_cfg = bias;
    a->auto_cfg.on_below_radps = 28.0 * RPM;
    a->auto_cfg.off_above_radps = 32.0 * RPM;
    a->mnv_cfg.m_c_Am2 = 12.0;
    a->mnv_cfg.max_segment_us = INT64_C(86400) * TS_US_PER_S;
}

/* spincoil.seg<i>_t_s / _dur_s / _u: one field of plan entry i. */
static ts_status_t plan_param(ts_scd_app_t *a, const char *k, double v)
{
    const char *p = k + strlen("spincoil.seg");
    unsigned i = 0;
    int digits = 0;
    while (*p >= '0' && *p <= '9' && digits < 4) {
        i = i * 10u + (unsigned)(*p++ - '0');
        digits++;
    }
    if (digits == 0 || i >= SCD_PLAN_MAX || v != floor(v) || fabs(v) > 1e9) {
        return TS_ERR_ARG;
    }
    if (strcmp(p, "_t_s") == 0 && v >= 0.0) {
        a->plan[i].t_s = (int32_t)v;
        a->plan[i].given |= 1u;
    } else if (strcmp(p, "_dur_s") == 0 && v > 0.0 && v <= 86400.0) {
        a->plan[i].dur_s = (int32_t)v;
        a->plan[i].given |= 2u;
    } else if (strcmp(p, "_u") == 0 && v >= -1.0 && v <= 1.0) {
        a->plan[i].u = (int8_t)v;
        a->plan[i].given |= 4u;
    } else {
        return TS_ERR_ARG;
    }
    return TS_OK;
}

/* Queue entries [i0, i0 + n) of the parameter table as one block telecommand. */
static ts_status_t plan_block(ts_scd_app_t *a, ts_time_us_t t0_us, int i0, uint8_t n)
{
    ts_spincoil_mnv_entry_t e[TS_SPINCOIL_MNV_BLOCK_MAX];
    for (uint8_t j = 0; j < n; j++) {
        e[j].polarity = a->plan[i0 + j].u;
        e[j].duration_s = (uint32_t)a->plan[i0 + j].dur_s;
    }
    ts_tc_t tc = {
        t0_us + (ts_time_us_t)a->plan[i0].t_s * TS_US_PER_S, TS_SPINCOIL_TC_MNV_BLOCK, 0, {0}};
    tc.len = (uint8_t)ts_spincoil_tc_mnv_block_encode(tc.data, (uint16_t)a->plan_id, e, n);
    return ts_exec_tc_timetag(&a->exec, &tc);
}

/* Queue the parameter table: runs of contiguous segments become block telecommands. */
static ts_status_t plan_queue(ts_scd_app_t *a, ts_time_us_t t0_us)
{
    int64_t n_plan, id; /* id: checked here, used as a->plan_id by plan_block */
    if (!ts_app_param_int(a->plan_n, 0, SCD_PLAN_MAX, &n_plan) ||
        !ts_app_param_int(a->plan_id, 0, 65535, &id)) {
        return TS_ERR_ARG; /* integers, checked (2.5 is not 2) */
    }
    const int n = (int)n_plan;
    for (int i = 0; i < n; i++) {
        if (a->plan[i].given != 7u) {
            return TS_ERR_ARG;
        }
    }
    for (int i = 0; i < n;) {
        uint8_t len = 1;
        while (i + len < n && len < TS_SPINCOIL_MNV_BLOCK_MAX &&
               a->plan[i + len].t_s == a->plan[i + len - 1].t_s + a->plan[i + len - 1].dur_s) {
            len++;
        }
        ts_status_t st = plan_block(a, t0_us, i, len);
        if (st != TS_OK) {
            return st;
        }
        i += len;
    }
    return TS_OK;
}

/* Apply one [fsw] parameter; TS_ERR_ARG for an unknown key or a bad value. */
static ts_status_t apply_param(ts_scd_app_t *a, const ts_app_param_t *p, uint8_t *mode,
                               uint8_t *coil)
{
    double v = p->value;
    if (!p->key || !isfinite(v)) {
        return TS_ERR_ARG;
    }
    const char *k = p->key;
    if (strncmp(k, "spincoil.seg", 12) == 0) {
        return plan_param(a, k, v);
    }
    const ts_status_t ad = ts_scd_ad_param(&a->ad, k, v); /* scdad., refs., orbit. keys */
    if (ad != TS_ERR_UNKNOWN_OPCODE) {
        return ad;
    }
    if (strcmp(k, "spincoil.plan_id") == 0) {
        a->plan_id = v;
    } else if (strcmp(k, "spincoil.plan_n") == 0) {
        a->plan_n = v;
    } else if (strcmp(k, "spincoil.on_rpm") == 0) {
        a->auto_cfg.on_below_radps = v * RPM;
    } else if (strcmp(k, "spincoil.off_rpm") == 0) {
        a->auto_cfg.off_above_radps = v * RPM;
    } else if (strcmp(k, "spincoil.mode") == 0) {
        return ts_app_param_u8(v, 0, (uint8_t)(TS_SPINCOIL_AUTO_MODE_COUNT - 1), mode) ? TS_OK
                                                                                       : TS_ERR_ARG;
    } else if (strcmp(k, "spincoil.coil") == 0) {
        return ts_app_param_u8(v, 0, 1, coil) ? TS_OK : TS_ERR_ARG;
    } else if (strcmp(k, "spincoil.lead") == 0) {
        a->sw_cfg.lead = v != 0.0;
    } else if (strcmp(k, "spincoil.m_s_Am2") == 0) {
        a->sw_cfg.m_s_Am2 = v;
    } else if (strcmp(k, "spincoil.b_on_mG") == 0) {
        a->sw_cfg.b_on_nT = v * TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS;
    } else if (strcmp(k, "spincoil.b_off_mG") == 0) {
        a->sw_cfg.b_off_nT = v * TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS;
    } else if (strcmp(k, "spincoil.m_c_Am2") == 0) {
        a->mnv_cfg.m_c_Am2 = v;
    } else if (strcmp(k, "spincoil.mag_rate_hz") == 0 && v >= 1.0 && v <= 10.0 &&
               fmod(10.0, v) == 0.0) {
        const ts_time_us_t dt = (ts_time_us_t)(1e6 / v);
        a->gyro_cfg.sample_us = dt;
        a->gyro_cfg.max_gap_us = 3 * dt + SCD_S(0.05);
        a->gyro_cfg.require_ref = v < 10.0; /* below 10 Hz, 120 rpm is above Nyquist */
        a->sw_cfg.sample_us = dt;
        a->bias_cfg.sample_us = dt;
    } else if (strcmp(k, "spincoil.mag_min_perp_ratio") == 0 && v >= 0.0 && v < 1.0) {
        a->gyro_cfg.min_perp_ratio = v;
    } else if (strcmp(k, "spincoil.bias_tau_s") == 0 && v >= 0.0) {
        a->bias_tau_s = v; /* 0: no bias correction */
    } else if (strcmp(k, "spincoil.spin_sign") == 0 && (v == 1.0 || v == -1.0)) {
        a->sw_cfg.spin_axis_body[2] = v;
        a->bias_cfg.spin_axis_body[2] = v;
    } else {
        return TS_ERR_ARG;
    }
    return TS_OK;
}

/* ---- tasks ---- */
static ts_status_t rate_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_scd_app_t *a = (ts_scd_app_t *)ctx;
    (void)ex;
    const ts_sensors_t *sn = &a->sensors;
    ts_spincoil_pulse_input_t cross = {sn->dss.valid && sn->dss.crossing, sn->dss.t_crossing_us};
    ts_status_t st = ts_spincoil_pulse_step(&a->dss, &a->dss_cfg, t_us, &cross, &a->dss_out);
    ts_spincoil_toggle_input_t tog = {sn->dss.valid && sn->dss.crossing, sn->dss.toggle_bit,
                                      sn->dss.t_crossing_us};
    ts_status_t st2 =
        ts_spincoil_toggle_step(&a->toggle, &a->toggle_cfg, t_us, &tog, &a->toggle_out);
    if (sn->dss.valid && sn->dss.crossing) {
        a->sun_aspect_rad = (double)sn->dss.aspect_code * TS_DEG2RAD;
        a->sun_aspect_valid = true;
    }
    a->mag_new = sn->mag.valid && (!a->mag_seen || sn->mag.t_us > a->mag_last_us);
    if (a->mag_new) {
        double ref = 0.0;
        bool ref_ok = ts_scd_sun_rate(a, &ref);
        ts_spincoil_bias_input_t bi = {true, {0}, ref_ok, ref};
        (void)memcpy(bi.b_body_nT, sn->mag.b_body_nT, sizeof bi.b_body_nT);
        ts_spincoil_bias_output_t bo;
        if (a->bias_tau_s > 0.0 &&
            ts_spincoil_bias_step(&a->bias, &a->bias_cfg, t_us, &bi, &bo) == TS_OK) {
            (void)memcpy(a->b_corr_nT, bo.b_corr_nT, sizeof a->b_corr_nT);
        } else {
            (void)memcpy(a->b_corr_nT, sn->mag.b_body_nT, sizeof a->b_corr_nT);
        }
        ts_spincoil_maggyro_input_t m = {
            ts_v3_is_finite(a->b_corr_nT), sn->mag.t_us, {0}, ref_ok, ref};
        (void)memcpy(m.b_body_nT, a->b_corr_nT, sizeof m.b_body_nT);
        (void)ts_spincoil_maggyro_step(&a->gyro, &a->gyro_cfg, t_us, &m, &a->gyro_out);
        a->mag_last_us = sn->mag.t_us;
        a->mag_seen = true;
    } else if (a->mag_seen && a->gyro_out.valid &&
               ts_time_diff_us(t_us, a->mag_last_us) > SCD_MAG_MAX_AGE_US) {
        /* the magnetometer went silent: "no rate", never the last one carried on (issue 19;
         * fault scenario scd-mag-dead) */
        double ref = 0.0;
        bool ref_ok = ts_scd_sun_rate(a, &ref);
        ts_spincoil_maggyro_input_t m = {false, t_us, {0}, ref_ok, ref};
        (void)ts_spincoil_maggyro_step(&a->gyro, &a->gyro_cfg, t_us, &m, &a->gyro_out);
    } else {
        /* between samples, or already "no rate": the gyro output stands (MISRA 15.7) */
    }
    return st != TS_OK ? st : st2;
}

/* The switch decides at each new magnetometer sample and holds in between; without a sample for
 * 2.5 periods (or when disabled) it releases the coils. */
static ts_status_t switch_update(ts_scd_app_t *a, ts_time_us_t t_us,
                                 const ts_spincoil_auto_input_t *rate)
{
    bool stale =
        !a->mag_seen || ts_time_diff_us(t_us, a->mag_last_us) > a->sw_cfg.sample_us * 5 / 2;
    if (!a->mag_new && !stale && a->auto_out.enable) {
        return TS_OK; /* hold the decision of the last sample */
    }
    ts_spincoil_switch_input_t si = {a->mag_new && !stale, {0},
                                     a->auto_out.enable,   a->auto_out.direction,
                                     rate->rate_valid,     rate->rate_radps};
    (void)memcpy(si.b_body_nT, a->b_corr_nT, sizeof si.b_body_nT);
    return ts_spincoil_switch_step(&a->sw, &a->sw_cfg, t_us, &si, &a->sw_out);
}

static ts_status_t control_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_scd_app_t *a = (ts_scd_app_t *)ctx;
    (void)ex;
    ts_spincoil_auto_input_t ai = {false, 0.0};
    ai.rate_valid = ts_scd_sun_rate(a, &ai.rate_radps);
    ts_status_t st = ts_spincoil_auto_step(&a->autonomy, &a->auto_cfg, t_us, &ai, &a->auto_out);
    ts_status_t st2 = switch_update(a, t_us, &ai);
    const ts_spincoil_mnv_input_t no_cmd = {TS_SPINCOIL_MNV_CMD_NONE, 0, 0, {{0, 0}}};
    (void)ts_spincoil_mnv_step(&a->mnv, &a->mnv_cfg, t_us, &no_cmd, &a->mnv_out);
    ts_actuators_t *act = &a->actuators;
    act->coil_dipole_Am2[SCD_COIL_AXIAL] = a->mnv_out.dipole_Am2 * a->sw_cfg.spin_axis_body[2];
    act->coil_on[SCD_COIL_AXIAL] = a->mnv_out.polarity != 0;
    for (int i = 0; i < TS_SPINCOIL_N_PLANE_COILS; i++) {
        act->coil_dipole_Am2[SCD_COIL_PLANE_MAIN + i] = a->sw_out.dipole_Am2[i];
        act->coil_on[SCD_COIL_PLANE_MAIN + i] = a->sw_out.dipole_Am2[i] != 0.0;
    }
    return st != TS_OK ? st : st2;
}

static ts_status_t tm_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    const ts_scd_app_t *a = (const ts_scd_app_t *)ctx;
    uint8_t p[48];
    size_t n = 0;
    n += ts_put_f32(&p[n], (float)(a->dss_out.rate_radps / RPM));
    n += ts_put_f32(&p[n], (float)(a->toggle_out.rate_radps / RPM));
    n += ts_put_f32(&p[n], (float)(a->gyro_out.rate_radps / RPM));
    n += ts_put_f32(&p[n], (float)(a->sw_out.b_ctrl_nT / TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS));
    n += ts_put_f32(&p[n], (float)(a->sun_aspect_rad * TS_RAD2DEG));
    p[n++] = (uint8_t)((a->dss_out.valid ? 1u : 0u) | (a->toggle_out.valid ? 2u : 0u) |
                       (a->gyro_out.valid ? 4u : 0u) | (a->gyro_out.aliasing ? 8u : 0u) |
                       (a->auto_out.enable ? 16u : 0u) | (a->auto_out.inhibited ? 32u : 0u) |
                       (a->mnv_out.active ? 64u : 0u));
    p[n++] = a->autonomy.mode;
    p[n++] = a->sw.coil;
    p[n++] = (uint8_t)a->sw_out.polarity;
    p[n++] = (uint8_t)a->mnv_out.polarity;
    n += ts_put_u16(&p[n], a->mnv.id);
    p[n++] = (uint8_t)(ts_scd_mnv_pending(&ex->ttq) + ts_spincoil_mnv_remaining(&a->mnv));
    n += ts_put_u32(&p[n], a->mnv.segments_done);
    n += ts_put_u32(&p[n], a->sw.activations);
    return ts_tm_push(&ex->tm, TS_TM_SPINCOIL, 1, t_us, p, n);
}

/* ---- telecommands 0x04xx and, with the estimator, 0x18xx: opcode -> the handler of the module
 * (part) that owns it (app.h ts_app_tc_dispatch). The table checks the length, then the values
 * with the part's check, before the handler runs; scdad's handler checks its values itself. */
static ts_status_t range_auto(const void *ctx, uint16_t opcode, const uint8_t *d, size_t len)
{
    (void)ctx;
    return ts_spincoil_auto_tc_check(opcode, d, len);
}

static ts_status_t range_switch(const void *ctx, uint16_t opcode, const uint8_t *d, size_t len)
{
    return ts_spincoil_switch_tc_check(&((const ts_scd_app_t *)ctx)->sw_cfg, opcode, d, len);
}

static ts_status_t tc_auto(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                           const uint8_t *d, size_t len)
{
    ts_scd_app_t *a = (ts_scd_app_t *)ctx;
    (void)ex;
    return ts_spincoil_auto_tc(&a->autonomy, &a->auto_cfg, t_us, opcode, d, len);
}

static ts_status_t tc_switch(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                             const uint8_t *d, size_t len)
{
    ts_scd_app_t *a = (ts_scd_app_t *)ctx;
    (void)ex;
    return ts_spincoil_switch_tc(&a->sw, &a->sw_cfg, t_us, opcode, d, len);
}

/* The manoeuvre executor's commands; an abort also removes the queued segments (the executive's
 * time-tag queue belongs to the application) and releases the axial coil now, not at the next
 * control task. */
static ts_status_t tc_mnv(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                          const uint8_t *d, size_t len)
{
    ts_scd_app_t *a = (ts_scd_app_t *)ctx;
    const bool abort = opcode == (uint16_t)TS_SPINCOIL_TC_MNV_ABORT;
    if (abort) {
        (void)ts_ttq_remove_opcodes(&ex->ttq, TS_SPINCOIL_TC_MNV_SEGMENT,
                                    TS_SPINCOIL_TC_MNV_SEGMENT);
        (void)ts_ttq_remove_opcodes(&ex->ttq, TS_SPINCOIL_TC_MNV_BLOCK, TS_SPINCOIL_TC_MNV_BLOCK);
    }
    const ts_status_t st =
        ts_spincoil_mnv_tc(&a->mnv, &a->mnv_cfg, t_us, opcode, d, len, &a->mnv_out);
    if (abort) {
        a->actuators.coil_dipole_Am2[SCD_COIL_AXIAL] = 0.0;
        a->actuators.coil_on[SCD_COIL_AXIAL] = false;
    }
    return st;
}

static const ts_app_tc_entry_t SCD_TC[] = {
    {TS_SPINCOIL_TC_SET_MODE, 1, 1, range_auto, tc_auto},
    {TS_SPINCOIL_TC_SELECT_COIL, 1, 1, range_switch, tc_switch},
    {TS_SPINCOIL_TC_SET_RATE_LIMITS, 8, 8, range_auto, tc_auto},
    {TS_SPINCOIL_TC_SET_GATE, 8, 8, range_switch, tc_switch},
    {TS_SPINCOIL_TC_MNV_SEGMENT, TS_SPINCOIL_TC_MNV_SEGMENT_LEN, TS_SPINCOIL_TC_MNV_SEGMENT_LEN,
     NULL, tc_mnv},
    {TS_SPINCOIL_TC_MNV_ABORT, 0, 0, NULL, tc_mnv},
    {TS_SPINCOIL_TC_MNV_BLOCK, TS_SPINCOIL_TC_MNV_BLOCK_LEN(1),
     TS_SPINCOIL_TC_MNV_BLOCK_LEN(TS_SPINCOIL_MNV_BLOCK_MAX), NULL, tc_mnv},
    {TS_SCDAD_TC_RESET, 0, 0, NULL, ts_scd_ad_tc},
    {TS_SCDAD_TC_SEED_AXIS, 24, 24, NULL, ts_scd_ad_tc},
    {TS_SCDAD_TC_SET_GUARDS, 16, 16, NULL, ts_scd_ad_tc},
};

static ts_status_t scd_tc(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                          const uint8_t *d, size_t len)
{
    return ts_app_tc_dispatch(SCD_TC, sizeof SCD_TC / sizeof SCD_TC[0], ctx, ex, t_us, opcode, d,
                              len);
}

/* ---- application ---- */
bool ts_scd_sun_rate(const ts_scd_app_t *app, double *rate_radps)
{
    if (app->dss_out.valid) {
        *rate_radps = app->dss_out.rate_radps;
        return true;
    }
    if (app->toggle_out.valid) {
        *rate_radps = app->toggle_out.rate_radps;
        return true;
    }
    return false;
}

static ts_status_t init_modules(ts_scd_app_t *a, uint8_t mode, uint8_t coil)
{
    bool ok = ts_spincoil_pulse_init(&a->dss, &a->dss_cfg) == TS_OK &&
              ts_spincoil_toggle_init(&a->toggle, &a->toggle_cfg) == TS_OK &&
              ts_spincoil_maggyro_init(&a->gyro, &a->gyro_cfg) == TS_OK &&
              ts_spincoil_switch_init(&a->sw, &a->sw_cfg) == TS_OK &&
              ts_spincoil_bias_init(&a->bias, &a->bias_cfg) == TS_OK &&
              ts_spincoil_auto_init(&a->autonomy, &a->auto_cfg) == TS_OK &&
              ts_spincoil_mnv_init(&a->mnv, &a->mnv_cfg) == TS_OK;
    if (!ok) {
        return TS_ERR_ARG;
    }
    a->autonomy.mode = mode;
    return ts_spincoil_switch_select(&a->sw, coil);
}

static ts_status_t start(ts_scd_app_t *app, ts_time_us_t t0_us);

ts_status_t ts_scd_app_init(ts_scd_app_t *app, ts_time_us_t t0_us, const ts_app_param_t *params,
                            size_t n_params)
{
    if (!app || (n_params > 0u && !params)) {
        return TS_ERR_ARG;
    }
    (void)memset(app, 0, sizeof *app);
    defaults(app);
    ts_scd_ad_defaults(&app->ad);
    app->bias_tau_s = app->bias_cfg.tau_s;
    uint8_t mode = TS_SPINCOIL_AUTO_AUTO, coil = TS_SPINCOIL_COIL_MAIN;
    for (size_t i = 0; i < n_params; i++) {
        if (apply_param(app, &params[i], &mode, &coil) != TS_OK) {
            return TS_ERR_ARG;
        }
    }
    if (app->bias_tau_s > 0.0) {
        app->bias_cfg.tau_s = app->bias_tau_s;
    }
    app->mode0 = mode;
    app->coil0 = coil;
    return start(app, t0_us);
}

/* Everything but the configuration: the state right after init at t0_us (the parameter table's
 * manoeuvre plan queued relative to t0_us). */
static ts_status_t start(ts_scd_app_t *app, ts_time_us_t t0_us)
{
    ts_status_t st = init_modules(app, app->mode0, app->coil0);
    if (st != TS_OK) {
        return st;
    }
    st = ts_exec_init(&app->exec, TS_EXEC_DEFAULT_FRAME_US, SCD_MODE_COUNT, SCD_MODE_NOMINAL);
    if (st != TS_OK) {
        return st;
    }
    const ts_task_t tasks[] = {
        {"scd.rate", 1, 0, rate_task, app},
        {"scd.control", 1, 0, control_task, app},
        {"scd.tm", 10, 9, tm_task, app},
    };
    for (size_t i = 0; i < sizeof tasks / sizeof tasks[0]; i++) {
        if ((st = ts_exec_add_task(&app->exec, &tasks[i])) != TS_OK) {
            return st;
        }
    }
    const ts_tc_handler_t h = {0x0400, 0x04FF, scd_tc, app};
    const ts_tc_handler_t h_ad = {0x1800, 0x18FF, scd_tc, app}; /* only with the estimator */
    app->exec.t_us = t0_us;
    if ((st = ts_exec_add_tc_handler(&app->exec, &h)) != TS_OK ||
        (st = ts_scd_ad_init(app, t0_us)) != TS_OK ||
        (app->ad.enabled && (st = ts_exec_add_tc_handler(&app->exec, &h_ad)) != TS_OK)) {
        return st;
    }
    return plan_queue(app, t0_us);
}

ts_status_t ts_scd_app_step(ts_scd_app_t *app, ts_time_us_t t_us)
{
    if (!app) {
        return TS_ERR_ARG;
    }
    return ts_exec_step(&app->exec, t_us);
}

/* ---- ts_app_ops_t adapter ---- */
static ts_status_t scd_init(void *mem, ts_time_us_t t0_us, const ts_app_param_t *params,
                            size_t n_params)
{
    return ts_scd_app_init((ts_scd_app_t *)mem, t0_us, params, n_params);
}

static ts_status_t scd_reset(void *mem, ts_time_us_t t_us)
{
    ts_scd_app_t *a = (ts_scd_app_t *)mem;
    if (!a) {
        return TS_ERR_ARG;
    }
    static const ts_app_keep_t keep[] = {TS_APP_KEEP(ts_scd_app_t, dss_cfg, bias_tau_s),
                                         TS_APP_KEEP(ts_scd_app_t, plan, coil0)};
    ts_app_clear_except(a, sizeof *a, keep, sizeof keep / sizeof keep[0]);
    return start(a, t_us);
}

static ts_status_t scd_step(void *mem, ts_time_us_t t_us)
{
    return ts_scd_app_step((ts_scd_app_t *)mem, t_us);
}

TS_APP_DEFINE_ACCESSORS(scd, ts_scd_app_t)

static size_t scd_tm_fields(const void *mem, ts_tm_field_t *f, size_t max)
{
    const ts_scd_app_t *a = (const ts_scd_app_t *)mem;
    const ts_tm_field_t all[] = {
        {"scd.rate_dss_rpm", a->dss_out.rate_radps / RPM},
        {"scd.rate_dss_valid", a->dss_out.valid ? 1.0 : 0.0},
        {"scd.rate_toggle_rpm", a->toggle_out.rate_radps / RPM},
        {"scd.rate_toggle_valid", a->toggle_out.valid ? 1.0 : 0.0},
        {"scd.rate_mag_rpm", a->gyro_out.rate_radps / RPM},
        {"scd.rate_mag_valid", a->gyro_out.valid ? 1.0 : 0.0},
        {"scd.rate_mag_reason", (double)a->gyro_out.reason},
        {"scd.aliasing", a->gyro_out.aliasing ? 1.0 : 0.0},
        {"scd.sun_aspect_deg", a->sun_aspect_rad * TS_RAD2DEG},
        {"scd.auto_mode", (double)a->autonomy.mode},
        {"scd.coil_enabled", a->auto_out.enable ? 1.0 : 0.0},
        {"scd.coil_inhibited", a->auto_out.inhibited ? 1.0 : 0.0},
        {"scd.coil_select", (double)a->sw.coil},
        {"scd.plane_polarity", (double)a->sw_out.polarity},
        {"scd.b_ctrl_mG", a->sw_out.b_ctrl_nT / TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS},
        {"scd.bias_x_mG", a->bias.bias_nT[0] / TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS},
        {"scd.bias_y_mG", a->bias.bias_nT[1] / TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS},
        {"scd.axial_polarity", (double)a->mnv_out.polarity},
        {"scd.mnv_active", a->mnv_out.active ? 1.0 : 0.0},
        {"scd.mnv_pending",
         (double)(ts_scd_mnv_pending(&a->exec.ttq) + ts_spincoil_mnv_remaining(&a->mnv))},
        {"scd.mnv_id", (double)a->mnv.id},
    };
    const size_t n = ts_tm_fields_copy(f, max, all, sizeof all / sizeof all[0]);
    return n + ts_scd_ad_tm_fields(a, &f[n], max - n);
}

const ts_app_ops_t ts_app_scd_ops = {
    "scd",    sizeof(ts_scd_app_t), scd_init,  scd_step, scd_sensors, scd_actuators,
    scd_exec, scd_tm_fields,        scd_reset,
};

uint16_t ts_scd_mnv_pending(const ts_ttq_t *q)
{
    uint16_t n = 0;
    for (uint16_t i = 0; q && i < q->count; i++) {
        if (q->items[i].opcode == TS_SPINCOIL_TC_MNV_SEGMENT ||
            q->items[i].opcode == TS_SPINCOIL_TC_MNV_BLOCK) {
            n++;
        }
    }
    return n;
}
