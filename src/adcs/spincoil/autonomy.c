/* SCD2 spin-rate autonomy: electronics enabled below 28 rpm, disabled at 32 rpm, from the
 * sun-sensor rate (Carrara & Guedes, "Spin Plane Maneuvers"); inhibited while the rate is invalid.
 */
#include <math.h>
#include <string.h>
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
