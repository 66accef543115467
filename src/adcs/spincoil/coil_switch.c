/* SCD2 spin-plane coil switching electronics in software (Carrara & Guedes eqs 8-12, Table 1;
 * Table 1 reduced to nu = direction * sign(b) inside the 120/60 mG hysteresis gate, seed002
 * digest s3(d)). */
#include <math.h>
#include <string.h>
#include "topspin/codec.h"
#include "topspin/math.h"
#include "topspin/spincoil.h"

static bool unit_ok(const double v[3])
{
    return ts_v3_is_finite(v) && fabs(ts_v3_norm(v) - 1.0) < 1e-6;
}

/* Rodrigues: v rotated by angle about the unit axis k (active rotation). */
static void rotate_about(double out[3], const double v[3], const double k[3], double angle)
{
    double kxv[3], cs = cos(angle), sn = sin(angle), kv = ts_v3_dot(k, v);
    ts_v3_cross(kxv, k, v);
    for (int i = 0; i < 3; i++) {
        out[i] = v[i] * cs + kxv[i] * sn + k[i] * kv * (1.0 - cs);
    }
}

static bool config_ok(const ts_spincoil_switch_config_t *c)
{
    if (!c || !unit_ok(c->spin_axis_body) || !(c->m_s_Am2 > 0.0) || !(c->b_off_nT > 0.0) ||
        !(c->b_on_nT > c->b_off_nT) || !isfinite(c->b_on_nT) || c->sample_us <= 0) {
        return false;
    }
    for (int i = 0; i < TS_SPINCOIL_N_PLANE_COILS; i++) {
        /* a coil must lie in the spin plane, or it cannot produce spin torque */
        if (!unit_ok(c->coil_axis_body[i]) ||
            fabs(ts_v3_dot(c->coil_axis_body[i], c->spin_axis_body)) > 1e-3) {
            return false;
        }
    }
    return true;
}

void ts_spincoil_switch_reset(ts_spincoil_switch_state_t *s)
{
    uint8_t coil = s->coil;
    uint32_t n = s->activations;
    (void)memset(s, 0, sizeof *s);
    s->coil = coil;
    s->activations = n;
}

ts_status_t ts_spincoil_switch_init(ts_spincoil_switch_state_t *s,
                                    const ts_spincoil_switch_config_t *c)
{
    if (!s || !config_ok(c)) {
        return TS_ERR_ARG;
    }
    (void)memset(s, 0, sizeof *s);
    s->coil = TS_SPINCOIL_COIL_MAIN;
    return TS_OK;
}

ts_status_t ts_spincoil_switch_select(ts_spincoil_switch_state_t *s, uint8_t coil)
{
    if (!s) {
        return TS_ERR_ARG;
    }
    if (coil >= TS_SPINCOIL_N_PLANE_COILS) {
        return TS_ERR_RANGE;
    }
    s->coil = coil;
    ts_spincoil_switch_reset(s);
    return TS_OK;
}

/* Hysteresis gate on the (lead-compensated) control-axis field. */
static void gate(ts_spincoil_switch_state_t *s, const ts_spincoil_switch_config_t *c, double b,
                 int8_t dir)
{
    int8_t want = (int8_t)(b >= 0.0 ? dir : -dir); /* Table 1: nu = dir * sign(b) */
    if (s->on && (fabs(b) < c->b_off_nT || want != s->polarity)) {
        s->on = false; /* below B_off, or b went through zero between two samples */
        s->polarity = 0;
    }
    if (!s->on && fabs(b) >= c->b_on_nT) {
        s->on = true;
        s->polarity = want;
        s->activations++;
    }
}

ts_status_t ts_spincoil_switch_step(ts_spincoil_switch_state_t *s,
                                    const ts_spincoil_switch_config_t *c, ts_time_us_t t_us,
                                    const ts_spincoil_switch_input_t *in,
                                    ts_spincoil_switch_output_t *out)
{
    if (!s || !config_ok(c) || !in || !out) {
        return TS_ERR_ARG;
    }
    s->t_last_us = t_us;
    (void)memset(out, 0, sizeof *out);
    bool good = in->valid && ts_v3_is_finite(in->b_body_nT);
    bool dir_ok = in->direction == 1 || in->direction == -1;
    if (!good || !in->enable || !dir_ok) {
        ts_spincoil_switch_reset(s); /* released: the coil must not stay on blind */
        bool bad = (in->valid && !good) || (in->enable && !dir_ok);
        out->status = bad ? TS_ERR_INVALID_INPUT : TS_OK;
        return out->status;
    }
    double a[3]; /* control axis s x c: orthogonal to the coil and to the spin axis */
    ts_v3_cross(a, c->spin_axis_body, c->coil_axis_body[s->coil]);
    double b = ts_v3_dot(a, in->b_body_nT);
    double b_eff = b;
    if (c->lead && in->rate_valid && isfinite(in->rate_radps)) {
        /* the field half a sample ahead: turned by -w dt / 2 about the spin axis */
        double v[3];
        rotate_about(v, in->b_body_nT, c->spin_axis_body,
                     -0.5 * in->rate_radps * (double)c->sample_us * 1e-6);
        b_eff = ts_v3_dot(a, v);
    } else if (c->lead && s->have_prev) {
        b_eff = b + 0.5 * (b - s->prev_b_nT);
    } else {
        /* no other case: nothing to do */
    }
    s->prev_b_nT = b;
    s->have_prev = true;
    gate(s, c, b_eff, in->direction);
    out->polarity = s->polarity;
    out->dipole_Am2[s->coil] = (double)s->polarity * c->m_s_Am2;
    out->b_ctrl_nT = b;
    out->status = TS_OK;
    return TS_OK;
}

/* ---- telecommands ---- */
static void gate_of(ts_spincoil_switch_config_t *g, const ts_spincoil_switch_config_t *c,
                    const uint8_t *d)
{
    *g = *c;
    g->b_on_nT = (double)ts_get_f32(d) * TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS;
    g->b_off_nT = (double)ts_get_f32(&d[4]) * TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS;
}

/* The values of a switch telecommand; *cand: the new configuration of SET_GATE. */
static ts_status_t switch_tc_values(const ts_spincoil_switch_config_t *c, uint16_t opcode,
                                    const uint8_t *d, ts_spincoil_switch_config_t *cand)
{
    if (opcode == (uint16_t)TS_SPINCOIL_TC_SELECT_COIL) {
        return d[0] < TS_SPINCOIL_N_PLANE_COILS ? TS_OK : TS_ERR_RANGE;
    }
    if (opcode == (uint16_t)TS_SPINCOIL_TC_SET_GATE) {
        gate_of(cand, c, d);
        return ((double)ts_get_f32(d) <= 1000.0 && config_ok(cand)) ? TS_OK : TS_ERR_RANGE;
    }
    return TS_ERR_UNKNOWN_OPCODE;
}

ts_status_t ts_spincoil_switch_tc_check(const ts_spincoil_switch_config_t *c, uint16_t opcode,
                                        const uint8_t *d, size_t len)
{
    ts_spincoil_switch_config_t cand;
    (void)len;
    return switch_tc_values(c, opcode, d, &cand);
}

ts_status_t ts_spincoil_switch_tc(ts_spincoil_switch_state_t *s, ts_spincoil_switch_config_t *c,
                                  ts_time_us_t t_us, uint16_t opcode, const uint8_t *d, size_t len)
{
    ts_spincoil_switch_config_t cand;
    (void)t_us;
    (void)len;
    const ts_status_t st = switch_tc_values(c, opcode, d, &cand);
    if (st != TS_OK) {
        return st;
    }
    if (opcode == (uint16_t)TS_SPINCOIL_TC_SELECT_COIL) {
        return ts_spincoil_switch_select(s, d[0]);
    }
    *c = cand;
    return TS_OK;
}
