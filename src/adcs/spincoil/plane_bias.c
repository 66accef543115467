/* Spin-plane magnetometer bias: first-order low-pass of the spin-plane field components while
 * spinning (the field turns at -w in body axes and averages out; the bias does not). */
#include <math.h>
#include <string.h>
#include "topspin/math.h"
#include "topspin/spincoil.h"

void ts_spincoil_bias_reset(ts_spincoil_bias_state_t *s)
{
    (void)memset(s, 0, sizeof *s);
}

ts_status_t ts_spincoil_bias_init(ts_spincoil_bias_state_t *s, const ts_spincoil_bias_config_t *c)
{
    if (!s || !c || !(c->tau_s > 0.0) || c->sample_us <= 0 || !(c->min_rate_radps > 0.0) ||
        !ts_v3_is_finite(c->spin_axis_body) || fabs(ts_v3_norm(c->spin_axis_body) - 1.0) > 1e-6) {
        return TS_ERR_ARG;
    }
    ts_spincoil_bias_reset(s);
    return TS_OK;
}

ts_status_t ts_spincoil_bias_step(ts_spincoil_bias_state_t *s, const ts_spincoil_bias_config_t *c,
                                  ts_time_us_t t_us, const ts_spincoil_bias_input_t *in,
                                  ts_spincoil_bias_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    s->t_last_us = t_us;
    ts_status_t st = TS_OK;
    bool good = in->valid && ts_v3_is_finite(in->b_body_nT);
    if (in->valid && !good) {
        st = TS_ERR_INVALID_INPUT;
    }
    bool spinning =
        in->rate_valid && isfinite(in->rate_radps) && fabs(in->rate_radps) >= c->min_rate_radps;
    if (good && spinning) {
        const double dt = (double)c->sample_us * 1e-6;
        const double k = dt / (c->tau_s + dt); /* stable for any dt */
        double plane[3];
        ts_v3_axpy(plane, -ts_v3_dot(c->spin_axis_body, in->b_body_nT), c->spin_axis_body,
                   in->b_body_nT);
        for (int i = 0; i < 3; i++) {
            s->bias_nT[i] += k * (plane[i] - s->bias_nT[i]);
        }
        s->age_s += dt;
    }
    out->converged = s->age_s >= 3.0 * c->tau_s;
    for (int i = 0; i < 3; i++) {
        out->bias_nT[i] = out->converged ? s->bias_nT[i] : 0.0;
        out->b_corr_nT[i] = good ? in->b_body_nT[i] - out->bias_nT[i] : 0.0;
    }
    return st;
}
