/* SCD2 spin-rate autonomy: electronics enabled below 28 rpm, disabled at 32 rpm, from the
 * sun-sensor rate (Carrara & Guedes, "Spin Plane Maneuvers"); inhibited while the rate is invalid.
 */
#include <math.h>
#include <string.h>
#include "topspin/codec.h"
#include "topspin/math.h"
#include "topspin/spincoil.h"

ts_status_t ts_spincoil_auto_config_check(const ts_spincoil_auto_config_t *c)
{
    const double max_radps = 600.0 * 6.28318530717958647692 / 60.0;
    if (!c) {
        return TS_ERR_ARG;
    }
    if (!(c->on_below_radps > 0.0) || !(c->off_above_radps > c->on_below_radps) ||
        !(c->off_above_radps <= max_radps)) {
        return TS_ERR_RANGE;
    }
    return TS_OK;
}

void ts_spincoil_auto_reset(ts_spincoil_auto_state_t *s)
{
    (void)memset(s, 0, sizeof *s);
    s->mode = TS_SPINCOIL_AUTO_AUTO;
}

ts_status_t ts_spincoil_auto_init(ts_spincoil_auto_state_t *s, const ts_spincoil_auto_config_t *c)
{
    if (!s || ts_spincoil_auto_config_check(c) != TS_OK) {
        return TS_ERR_ARG;
    }
    ts_spincoil_auto_reset(s);
    return TS_OK;
}

static void auto_hysteresis(ts_spincoil_auto_state_t *s, const ts_spincoil_auto_config_t *c,
                            double w)
{
    if (!s->active && w < c->on_below_radps) {
        s->active = true;
        s->enables++;
    } else if (s->active && w >= c->off_above_radps) {
        s->active = false;
        s->disables++;
    } else {
        /* no other case: nothing to do */
    }
}

ts_status_t ts_spincoil_auto_step(ts_spincoil_auto_state_t *s, const ts_spincoil_auto_config_t *c,
                                  ts_time_us_t t_us, const ts_spincoil_auto_input_t *in,
                                  ts_spincoil_auto_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    s->t_last_us = t_us;
    (void)memset(out, 0, sizeof *out);
    out->direction = 1;
    bool rate_ok = in->rate_valid && isfinite(in->rate_radps) && in->rate_radps >= 0.0;
    ts_status_t st = (in->rate_valid && !rate_ok) ? TS_ERR_INVALID_INPUT : TS_OK;
    switch (s->mode) {
    case TS_SPINCOIL_AUTO_AUTO:
        if (rate_ok) {
            auto_hysteresis(s, c, in->rate_radps);
        }
        out->enable = s->active && rate_ok;
        out->inhibited = s->active && !rate_ok;
        break;
    case TS_SPINCOIL_AUTO_UP:
        out->enable = true;
        break;
    case TS_SPINCOIL_AUTO_DOWN:
        out->enable = true;
        out->direction = -1;
        break;
    default:
        break; /* TS_SPINCOIL_AUTO_OFF */
    }
    return st;
}

/* ---- telecommands ---- */
static ts_spincoil_auto_config_t limits_of(const uint8_t *d)
{
    const double rpm = TS_TWO_PI / 60.0;
    ts_spincoil_auto_config_t c = {(double)ts_get_f32(d) * rpm, (double)ts_get_f32(&d[4]) * rpm};
    return c;
}

/* The values of an autonomy telecommand; *cand: the new limits of SET_RATE_LIMITS. */
static ts_status_t auto_tc_values(uint16_t opcode, const uint8_t *d,
                                  ts_spincoil_auto_config_t *cand)
{
    if (opcode == (uint16_t)TS_SPINCOIL_TC_SET_MODE) {
        return d[0] < (uint8_t)TS_SPINCOIL_AUTO_MODE_COUNT ? TS_OK : TS_ERR_RANGE;
    }
    if (opcode == (uint16_t)TS_SPINCOIL_TC_SET_RATE_LIMITS) {
        *cand = limits_of(d);
        return ts_spincoil_auto_config_check(cand) == TS_OK ? TS_OK : TS_ERR_RANGE;
    }
    return TS_ERR_UNKNOWN_OPCODE;
}

ts_status_t ts_spincoil_auto_tc_check(uint16_t opcode, const uint8_t *d, size_t len)
{
    ts_spincoil_auto_config_t cand;
    (void)len;
    return auto_tc_values(opcode, d, &cand);
}

ts_status_t ts_spincoil_auto_tc(ts_spincoil_auto_state_t *s, ts_spincoil_auto_config_t *c,
                                ts_time_us_t t_us, uint16_t opcode, const uint8_t *d, size_t len)
{
    ts_spincoil_auto_config_t cand;
    (void)t_us;
    (void)len;
    const ts_status_t st = auto_tc_values(opcode, d, &cand);
    if (st != TS_OK) {
        return st;
    }
    if (opcode == (uint16_t)TS_SPINCOIL_TC_SET_MODE) {
        s->mode = d[0];
        s->active = false;
    } else {
        *c = cand;
    }
    return TS_OK;
}
