/* ROSAT wheel controller and cross-product unloading: eqs (C1)-(C3) of
 * include/topspin/rosat_ctrl.h. */
#include <math.h>
#include <string.h>
#include "topspin/math.h"
#include "topspin/rosat_ctrl.h"

static bool wheels_span(ts_m3_t *alloc, const ts_rosat_ctrl_config_t *c)
{
    ts_m3_t WWt = {{{0}}};
    for (uint8_t j = 0; j < c->n_wheels; j++) {
        for (int r = 0; r < 3; r++) {
            for (int q = 0; q < 3; q++) {
                WWt.m[r][q] += c->wheel_axis_body[j][r] * c->wheel_axis_body[j][q];
            }
        }
    }
    return ts_m3_inverse(alloc, &WWt) == TS_OK;
}

ts_status_t ts_rosat_ctrl_init(ts_rosat_ctrl_state_t *s, const ts_rosat_ctrl_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    ts_rosat_ctrl_reset(s);
    if (c->n_wheels < 3u || c->n_wheels > TS_MAX_WHEELS || !(c->kp_Nm_per_rad >= 0.0) ||
        !(c->kd_Nms_per_rad >= 0.0) || !(c->wheel_inertia_kgm2 > 0.0) ||
        !(c->torque_max_Nm > 0.0) || !(c->unload_gain_per_s >= 0.0) || !(c->coil_max_Am2 >= 0.0) ||
        c->period_us <= 0 || c->blank_us < 0 || c->blank_us >= c->period_us ||
        !ts_v3_is_finite(c->h_bias_body_Nms) || fabs(ts_v3_norm(c->sun_axis_body) - 1.0) > 1e-6 ||
        !wheels_span(&s->alloc, c)) {
        return TS_ERR_RANGE;
    }
    return TS_OK;
}

void ts_rosat_ctrl_reset(ts_rosat_ctrl_state_t *s)
{
    if (s != NULL) {
        (void)memset(s, 0, sizeof *s);
    }
}

ts_status_t ts_rosat_ctrl_unload_dipole(double m_Am2[3], const double dh_Nms[3],
                                        const double b_nT[3], double gain_per_s, double m_max_Am2)
{
    double b_T[3];
    ts_v3_scale(b_T, 1e-9, b_nT);
    double b2 = ts_v3_dot(b_T, b_T);
    if (!(b2 > 1e-20) || !isfinite(b2)) { /* < 0.1 nT: no usable field */
        ts_v3_set(m_Am2, 0, 0, 0);
        return TS_ERR_SINGULAR;
    }
    ts_v3_cross(m_Am2, dh_Nms, b_T);
    ts_v3_scale(m_Am2, gain_per_s / b2, m_Am2);
    double mmax = fmax(fabs(m_Am2[0]), fmax(fabs(m_Am2[1]), fabs(m_Am2[2])));
    if (mmax > m_max_Am2) { /* keep the direction: scale all coils together */
        ts_v3_scale(m_Am2, m_max_Am2 / mmax, m_Am2);
    }
    return TS_OK;
}

static void wanted_torque(const ts_rosat_ctrl_config_t *c, const ts_rosat_ctrl_input_t *in,
                          double T[3], double *err_rad)
{
    double damp[3];
    ts_v3_scale(damp, -c->kd_Nms_per_rad, in->w_body_radps);
    ts_v3_set(T, 0, 0, 0);
    *err_rad = 0.0;
    if (in->mode == TS_ROSAT_CTRL_SUN) {
        double s[3], axs[3];
        if (!in->sun_valid || ts_v3_unit(s, in->sun_body) != TS_OK) {
            ts_v3_copy(T, damp); /* no sun: rate damping only */
            return;
        }
        ts_v3_cross(axs, c->sun_axis_body, s); /* (C1) */
        ts_v3_axpy(T, c->kp_Nm_per_rad, axs, damp);
        *err_rad = ts_v3_angle(c->sun_axis_body, s);
    } else if (in->mode == TS_ROSAT_CTRL_INERTIAL) {
        double q_eci_tgt[4], q_bt[4], theta[3];
        ts_quat_conj(q_eci_tgt, in->q_target_eci);
        ts_quat_compose(q_bt, in->q_body_eci, q_eci_tgt); /* q0 >= 0: shortest rotation */
        ts_v3_set(theta, 2.0 * q_bt[1], 2.0 * q_bt[2], 2.0 * q_bt[3]);
        ts_v3_axpy(T, -c->kp_Nm_per_rad, theta, damp); /* (C2) */
        *err_rad = ts_quat_angle(q_bt);
    } else {
        /* no other case: nothing to do */
    }
}

static void allocate(ts_rosat_ctrl_state_t *s, const ts_rosat_ctrl_config_t *c, const double T[3],
                     ts_rosat_ctrl_output_t *out)
{
    double y[3], tmax = 0.0;
    ts_m3_mul_v3(y, &s->alloc, T);
    for (uint8_t j = 0; j < c->n_wheels; j++) {
        out->wheel_torque_Nm[j] = -ts_v3_dot(c->wheel_axis_body[j], y);
        tmax = fmax(tmax, fabs(out->wheel_torque_Nm[j]));
    }
    double k = tmax > c->torque_max_Nm ? c->torque_max_Nm / tmax : 1.0;
    s->saturated += k < 1.0 ? 1u : 0u;
    ts_v3_set(out->torque_body_Nm, 0, 0, 0);
    for (uint8_t j = 0; j < c->n_wheels; j++) {
        out->wheel_torque_Nm[j] *= k;
        ts_v3_axpy(out->torque_body_Nm, -out->wheel_torque_Nm[j], c->wheel_axis_body[j],
                   out->torque_body_Nm);
    }
}

static void unload(const ts_rosat_ctrl_config_t *c, const ts_rosat_ctrl_input_t *in,
                   ts_time_us_t t_us, ts_rosat_ctrl_output_t *out)
{
    out->unloading = in->mode != TS_ROSAT_CTRL_HOLD && in->field_valid && in->wheels_valid &&
                     !(c->inhibit_in_shadow && in->in_shadow) && c->unload_gain_per_s > 0.0;
    if (!out->unloading) {
        return;
    }
    ts_time_us_t phase = t_us % c->period_us;
    if (phase < 0) {
        phase += c->period_us;
    }
    if (phase >= c->period_us - c->blank_us) {
        return; /* blanking window: coils off, the magnetometer samples */
    }
    double dh[3];
    ts_v3_sub(dh, out->h_wheels_body_Nms, c->h_bias_body_Nms);
    if (ts_rosat_ctrl_unload_dipole(out->coil_dipole_Am2, dh, in->b_body_nT, c->unload_gain_per_s,
                                    c->coil_max_Am2) == TS_OK) {
        out->coils_on = ts_v3_norm(out->coil_dipole_Am2) > 0.0;
    }
}

ts_status_t ts_rosat_ctrl_step(ts_rosat_ctrl_state_t *s, const ts_rosat_ctrl_config_t *c,
                               ts_time_us_t t_us, const ts_rosat_ctrl_input_t *in,
                               ts_rosat_ctrl_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    (void)memset(out, 0, sizeof *out);
    s->steps++;
    if (in->wheels_valid) {
        for (uint8_t j = 0; j < c->n_wheels; j++) {
            ts_v3_axpy(out->h_wheels_body_Nms, c->wheel_inertia_kgm2 * in->wheel_speed_radps[j],
                       c->wheel_axis_body[j], out->h_wheels_body_Nms);
        }
    }
    if (!ts_v3_is_finite(in->w_body_radps) ||
        !isfinite(in->q_body_eci[0] + in->q_body_eci[1] + in->q_body_eci[2] + in->q_body_eci[3]) ||
        !ts_v3_is_finite(out->h_wheels_body_Nms)) {
        (void)memset(out, 0, sizeof *out);
        return TS_ERR_INVALID_INPUT;
    }
    double T[3];
    wanted_torque(c, in, T, &out->att_err_rad);
    allocate(s, c, T, out);
    unload(c, in, t_us, out);
    return TS_OK;
}

/* ---- telecommand ---- */
ts_status_t ts_rosat_ctrl_tc_check(uint16_t opcode, const uint8_t *data, size_t len)
{
    if (opcode != TS_TC_ROSAT_UNLOAD_SHADOW) {
        return TS_ERR_UNKNOWN_OPCODE;
    }
    if (len != 1u || data == NULL) {
        return TS_ERR_ARG;
    }
    return data[0] <= 1u ? TS_OK : TS_ERR_RANGE;
}

ts_status_t ts_rosat_ctrl_tc(const ts_rosat_ctrl_state_t *s, ts_rosat_ctrl_config_t *c,
                             ts_time_us_t t_us, uint16_t opcode, const uint8_t *data, size_t len)
{
    (void)t_us;
    const ts_status_t st = ts_rosat_ctrl_tc_check(opcode, data, len);
    if (s == NULL || c == NULL || st != TS_OK) {
        return s == NULL || c == NULL ? TS_ERR_ARG : st;
    }
    c->inhibit_in_shadow = data[0] == 1u;
    return TS_OK;
}
