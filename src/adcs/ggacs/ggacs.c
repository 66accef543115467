/* GGACS / PMACS onboard sequencer (Ovchinnikov & Dyachenko, seed002 L5030, digest s4(d)):
 * phase logic, timeouts, retries, telecommand overrides, device commands. */
#include <math.h>
#include <string.h>
#include "ggacs_internal.h"
#include "topspin/codec.h"
#include "topspin/math.h"

void ts_ggacs_config_default(ts_ggacs_config_t *c)
{
    (void)memset(c, 0, sizeof *c);
    ts_v3_set(c->boom_axis_body, 0.0, 0.0, 1.0);
    c->spring_sign = 1.0;
    c->uncage_delay_s = 10.0;
    c->mag_rate_max_radps = 0.1 * TS_DEG2RAD;
    c->mag_angle_max_rad = 20.0 * TS_DEG2RAD;
    c->mag_filter_tau_s = 120.0;
    c->mag_hold_s = 1200.0;
    c->mag_timeout_s = 8.0 * 3600.0;
    c->mag_retries = 2;
    c->pole_cone_rad = 15.0 * TS_DEG2RAD;
    c->pole_bmag_tol = 0.2;
    c->pole_timeout_s = 6.0 * 3600.0;
    c->pole_retries = 2;
    c->deploy_timeout_s = 120.0;
    c->deploy_retries = 2;
    c->gg_window_s = 6000.0;
    c->gg_capture_rad = 20.0 * TS_DEG2RAD;
    c->gg_lost_rad = 60.0 * TS_DEG2RAD;
    c->gg_timeout_s = 48.0 * 3600.0;
    c->mag_max_gap_s = 10.0;
}

static bool pos(double x)
{
    return isfinite(x) && x > 0.0;
}

static ts_status_t check_config(const ts_ggacs_config_t *c)
{
    if (!ts_v3_is_finite(c->boom_axis_body) || fabs(ts_v3_norm(c->boom_axis_body) - 1.0) > 1e-6) {
        return TS_ERR_RANGE;
    }
    if (c->spring_sign != 1.0 && c->spring_sign != -1.0) {
        return TS_ERR_RANGE;
    }
    const double p[] = {c->mag_rate_max_radps, c->mag_angle_max_rad, c->mag_filter_tau_s,
                        c->mag_hold_s,         c->mag_timeout_s,     c->pole_cone_rad,
                        c->pole_bmag_tol,      c->pole_timeout_s,    c->deploy_timeout_s,
                        c->gg_window_s,        c->gg_capture_rad,    c->gg_lost_rad,
                        c->gg_timeout_s,       c->mag_max_gap_s};
    for (size_t i = 0; i < sizeof p / sizeof p[0]; i++) {
        if (!pos(p[i])) {
            return TS_ERR_RANGE;
        }
    }
    if (!(c->uncage_delay_s >= 0.0) || c->gg_capture_rad > c->gg_lost_rad ||
        c->pole_cone_rad > TS_PI / 2) {
        return TS_ERR_RANGE;
    }
    return TS_OK;
}

ts_status_t ts_ggacs_init(ts_ggacs_state_t *s, const ts_ggacs_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    ts_status_t st = check_config(c);
    if (st != TS_OK) {
        return st;
    }
    ts_ggacs_reset(s);
    return TS_OK;
}

void ts_ggacs_reset(ts_ggacs_state_t *s)
{
    (void)memset(s, 0, sizeof *s);
    s->phase = TS_GGACS_PH_CAGED;
    s->hold_from = TS_GGACS_PH_CAGED;
    s->autonomy = true;
    s->ovr_spring = -1;
    s->ovr_cage = -1;
    s->t_ok_us = -1;
    s->pole_prev_rad = -1.0;
    ts_ggacs_filters_reset(s);
    ts_ggacs_window_reset(s);
}

static void enter(ts_ggacs_state_t *s, ts_ggacs_phase_t to, ts_time_us_t t_us, uint16_t why)
{
    if (to == TS_GGACS_PH_HOLD && s->phase != TS_GGACS_PH_HOLD) {
        s->hold_from = s->phase;
    }
    s->last_from = s->phase;
    s->last_reason = why;
    s->phase = to;
    s->t_phase_us = t_us;
    s->t_ok_us = -1;
    s->pole_prev_rad = -1.0;
    s->transitions++;
    if (why != TS_GGACS_WHY_TIMEOUT_RETRY) {
        s->retries = 0;
    }
    if (to == TS_GGACS_PH_DEPLOY) {
        s->deploy_cmd = true;
    }
    if (to == TS_GGACS_PH_GG_ACQ) {
        ts_ggacs_window_reset(s);
    }
}

static double since_s(ts_time_us_t t_us, ts_time_us_t t0_us)
{
    return (double)(t_us - t0_us) * 1e-6;
}

/* "Condition held continuously for hold_s": t_ok_us marks the start of the current run. */
static bool held(ts_ggacs_state_t *s, bool cond, ts_time_us_t t_us, double hold_s)
{
    if (!cond) {
        s->t_ok_us = -1;
        return false;
    }
    if (s->t_ok_us < 0) {
        s->t_ok_us = t_us;
    }
    return since_s(t_us, s->t_ok_us) >= hold_s;
}

/* A step timed out: retry (re-enter to_retry with fresh timers) or HOLD. */
static void on_timeout(ts_ggacs_state_t *s, ts_ggacs_phase_t to_retry, uint8_t max_retries,
                       ts_time_us_t t_us)
{
    if (s->retries < max_retries) {
        s->retries++;
        enter(s, to_retry, t_us, TS_GGACS_WHY_TIMEOUT_RETRY);
        ts_ggacs_filters_reset(s);
    } else {
        enter(s, TS_GGACS_PH_HOLD, t_us, TS_GGACS_WHY_TIMEOUT_HOLD);
    }
}

static void step_mag_acq(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                         bool mag)
{
    bool settled = mag && s->filt_init && s->rate_f_radps < c->mag_rate_max_radps &&
                   s->angle_f_rad < c->mag_angle_max_rad;
    if (held(s, settled, t_us, c->mag_hold_s)) {
        enter(s, TS_GGACS_PH_MAG_MODE, t_us, TS_GGACS_WHY_MAG_SETTLED);
    } else if (since_s(t_us, s->t_phase_us) > c->mag_timeout_s) {
        on_timeout(s, TS_GGACS_PH_MAG_ACQ, c->mag_retries, t_us);
    } else {
        /* no other case: nothing to do */
    }
}

/* Deploy at the minimum of the model pole angle inside the cone, when the magnetometer agrees:
 * |B| matches the model and the field is still along the spring axis (magnetic mode holds). */
static void step_mag_mode(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                          const ts_ggacs_input_t *in, bool mag, bool model, ts_ggacs_output_t *out)
{
    if (model) {
        double a = ts_ggacs_pole_angle(in->b_model_eci_nT, in->r_eci_km, c->spring_sign);
        out->pole_angle_rad = a;
        bool confirmed = false;
        if (mag) {
            double ratio = ts_v3_norm(in->b_body_nT) / ts_v3_norm(in->b_model_eci_nT);
            double axis[3];
            ts_v3_scale(axis, c->spring_sign, c->boom_axis_body);
            confirmed = fabs(ratio - 1.0) <= c->pole_bmag_tol &&
                        ts_v3_angle(in->b_body_nT, axis) < c->mag_angle_max_rad;
        }
        bool at_min = s->pole_prev_rad >= 0.0 && a >= s->pole_prev_rad;
        s->pole_prev_rad = a;
        if (a < c->pole_cone_rad && at_min && confirmed) {
            enter(s, TS_GGACS_PH_DEPLOY, t_us, TS_GGACS_WHY_POLE_PASS);
            return;
        }
    }
    if (since_s(t_us, s->t_phase_us) > c->pole_timeout_s) {
        on_timeout(s, TS_GGACS_PH_MAG_MODE, c->pole_retries, t_us);
    }
}

static void step_deploy(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                        const ts_ggacs_input_t *in)
{
    if (in->boom_switch_valid && in->boom_deployed) {
        enter(s, TS_GGACS_PH_GG_ACQ, t_us, TS_GGACS_WHY_DEPLOYED);
        return;
    }
    if (!s->deploy_cmd) { /* re-arm step of a retry: the pulse is fired again now */
        s->deploy_cmd = true;
        return;
    }
    if (since_s(t_us, s->t_phase_us) <= c->deploy_timeout_s) {
        return;
    }
    if (s->retries < c->deploy_retries) {
        s->retries++;
        s->t_phase_us = t_us;
        s->deploy_cmd = false; /* one step low, then high again: a fresh pulse */
    } else {
        s->deploy_assumed = true;
        enter(s, TS_GGACS_PH_GG_ACQ, t_us, TS_GGACS_WHY_DEPLOY_ASSUMED);
    }
}

static void step_gg(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us, double wmax)
{
    if (s->phase == TS_GGACS_PH_GG_ACQ) {
        if (wmax >= 0.0 && wmax < c->gg_capture_rad) {
            enter(s, TS_GGACS_PH_GG_MODE, t_us, TS_GGACS_WHY_GG_CAPTURED);
        } else if (since_s(t_us, s->t_phase_us) > c->gg_timeout_s) {
            enter(s, TS_GGACS_PH_HOLD, t_us, TS_GGACS_WHY_TIMEOUT_HOLD);
        } else {
            /* no other case: nothing to do */
        }
    } else if (wmax > c->gg_lost_rad) {
        enter(s, TS_GGACS_PH_GG_ACQ, t_us, TS_GGACS_WHY_GG_LOST);
    } else {
        /* no other case: nothing to do */
    }
}

static void autonomy(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                     const ts_ggacs_input_t *in, bool mag, bool model, ts_ggacs_output_t *out)
{
    switch (s->phase) {
    case TS_GGACS_PH_CAGED:
        if (since_s(t_us, s->t_phase_us) >= c->uncage_delay_s) {
            enter(s, TS_GGACS_PH_MAG_ACQ, t_us, TS_GGACS_WHY_DELAY);
            ts_ggacs_filters_reset(s);
        }
        break;
    case TS_GGACS_PH_MAG_ACQ:
        step_mag_acq(s, c, t_us, mag);
        break;
    case TS_GGACS_PH_MAG_MODE:
        step_mag_mode(s, c, t_us, in, mag, model, out);
        break;
    case TS_GGACS_PH_DEPLOY:
        step_deploy(s, c, t_us, in);
        break;
    case TS_GGACS_PH_GG_ACQ:
    case TS_GGACS_PH_GG_MODE:
        step_gg(s, c, t_us, out->lib_window_rad);
        break;
    default: /* HOLD: ground acts */
        break;
    }
}

static void devices(const ts_ggacs_state_t *s, ts_ggacs_output_t *out)
{
    ts_ggacs_phase_t p = s->phase == TS_GGACS_PH_HOLD ? s->hold_from : s->phase;
    out->float_caged = p == TS_GGACS_PH_CAGED;
    out->spring_on = p == TS_GGACS_PH_MAG_ACQ || p == TS_GGACS_PH_MAG_MODE;
    out->boom_deploy = p >= TS_GGACS_PH_DEPLOY && s->deploy_cmd;
    if (s->ovr_spring >= 0) {
        out->spring_on = s->ovr_spring == 1;
    }
    if (s->ovr_cage >= 0) {
        out->float_caged = s->ovr_cage == 1;
    }
}

static void monitors(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                     const ts_ggacs_input_t *in, bool mag, bool model, ts_ggacs_output_t *out)
{
    if (mag) {
        ts_ggacs_filters_update(s, c, t_us, in->b_body_nT);
    }
    out->lib_bound_rad = -1.0;
    bool gg = s->phase == TS_GGACS_PH_GG_ACQ || s->phase == TS_GGACS_PH_GG_MODE;
    if (mag && model) {
        out->lib_bound_rad =
            ts_ggacs_lib_bound(in->b_body_nT, c->boom_axis_body, in->b_model_eci_nT, in->r_eci_km);
        if (gg) {
            ts_ggacs_window_add(s, c, t_us, out->lib_bound_rad);
        }
    }
    out->lib_window_rad = gg ? ts_ggacs_window_max(s) : -1.0;
}

ts_status_t ts_ggacs_step(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                          const ts_ggacs_input_t *in, ts_ggacs_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    if (s->started && t_us <= s->t_last_us) {
        return TS_ERR_TIME;
    }
    if (!s->started) {
        s->started = true;
        s->t_start_us = t_us;
        s->t_phase_us = t_us;
        s->t_mag_prev_us = t_us;
    }
    s->t_last_us = t_us;
    (void)memset(out, 0, sizeof *out);
    out->pole_angle_rad = -1.0;
    bool mag = ts_ggacs_mag_ok(in), model = ts_ggacs_model_ok(in);
    if ((in->mag_valid && !mag) || (in->model_valid && !model)) {
        s->bad_inputs++;
    }
    uint32_t n0 = s->transitions;
    monitors(s, c, t_us, in, mag, model, out);
    if (s->autonomy) {
        autonomy(s, c, t_us, in, mag, model, out);
    }
    if (s->phase != TS_GGACS_PH_GG_ACQ && s->phase != TS_GGACS_PH_GG_MODE) {
        out->lib_window_rad = -1.0;
    }
    devices(s, out);
    out->phase = s->phase;
    out->transition = s->transitions != n0;
    out->from = s->last_from;
    out->reason = s->last_reason;
    out->mag_rate_f_radps = s->rate_f_radps;
    out->mag_angle_f_rad = s->angle_f_rad;
    out->earth_pointing = out->lib_window_rad >= 0.0 && out->lib_window_rad < c->gg_lost_rad;
    out->deploy_assumed = s->deploy_assumed;
    out->retries = s->retries;
    return mag ? TS_OK : TS_ERR_INVALID_INPUT;
}

static ts_status_t cmd_next(ts_ggacs_state_t *s, ts_time_us_t t_us, uint16_t op)
{
    ts_ggacs_phase_t p = s->phase == TS_GGACS_PH_HOLD ? s->hold_from : s->phase;
    if (p >= TS_GGACS_PH_GG_MODE) {
        return TS_ERR_STATE;
    }
    enter(s, (ts_ggacs_phase_t)(p + 1), t_us, op);
    return TS_OK;
}

static ts_status_t cmd_u8_bool(const uint8_t *data, size_t len, int8_t *dst)
{
    if (!data || len != 1u || data[0] > 1u) {
        return TS_ERR_ARG;
    }
    *dst = (int8_t)data[0];
    return TS_OK;
}

ts_status_t ts_ggacs_command(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                             uint16_t opcode, const uint8_t *data, size_t len)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    int8_t v = 0;
    ts_status_t st;
    switch (opcode) {
    case TS_GGACS_TC_NEXT:
        return len == 0u ? cmd_next(s, t_us, opcode) : TS_ERR_ARG;
    case TS_GGACS_TC_SET_PHASE:
        if (!data || len != 1u) {
            return TS_ERR_ARG;
        }
        if (data[0] >= TS_GGACS_PH_COUNT) {
            return TS_ERR_RANGE;
        }
        enter(s, (ts_ggacs_phase_t)data[0], t_us, opcode);
        return TS_OK;
    case TS_GGACS_TC_AUTONOMY:
        if ((st = cmd_u8_bool(data, len, &v)) == TS_OK) {
            s->autonomy = v == 1;
        }
        return st;
    case TS_GGACS_TC_SPRING:
        return cmd_u8_bool(data, len, &s->ovr_spring);
    case TS_GGACS_TC_CAGE:
        return cmd_u8_bool(data, len, &s->ovr_cage);
    case TS_GGACS_TC_RELEASE:
        if (len != 0u) {
            return TS_ERR_ARG;
        }
        s->ovr_spring = -1;
        s->ovr_cage = -1;
        return TS_OK;
    case TS_GGACS_TC_DEPLOY:
        if (len != 0u) {
            return TS_ERR_ARG;
        }
        if (s->phase < TS_GGACS_PH_DEPLOY || s->phase == TS_GGACS_PH_HOLD) {
            enter(s, TS_GGACS_PH_DEPLOY, t_us, opcode);
        }
        s->deploy_cmd = true;
        return TS_OK;
    default:
        return TS_ERR_UNKNOWN_OPCODE;
    }
}
