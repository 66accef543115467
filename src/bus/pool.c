/* Data pool (ts_sensors_t, ts_actuators_t) <-> CAN frames. One frame per sensor sample so that a
 * lost frame only invalidates that sensor; time tags travel as offsets from the frame time. */
#include <math.h>
#include <string.h>
#include "topspin/bus.h"

typedef struct {
    ts_can_frame_t *out;
    size_t max, n;
    uint32_t bad;
} enc_t;

/* Pack phys into the next output frame; on a value that does not fit, retry with the message's
 * first signal set to 0 (the valid flag in every sensor message that has one) and the others 0. */
static bool put(enc_t *e, uint32_t id, const double *phys)
{
    const ts_can_msg_t *m = ts_can_msg_find(id);
    if (!m || e->n >= e->max) {
        return false;
    }
    if (ts_can_pack(m, phys, &e->out[e->n]) == TS_OK) {
        e->n++;
        return true;
    }
    e->bad++;
    const int64_t zero[TS_CAN_MAX_SIGNALS] = {0};
    (void)ts_can_pack_raw(m, zero, &e->out[e->n++]);
    return false;
}

static double dt_us(ts_time_us_t t_us, ts_time_us_t t_frame_us)
{
    return (double)ts_time_diff_us(t_us,
                                   t_frame_us); /* any time tag: saturated, then range-checked */
}

static double b(bool v)
{
    return v ? 1.0 : 0.0;
}

static void enc_sun2(enc_t *e, const ts_sensors_t *s, ts_time_us_t t0)
{
    const double ang[] = {s->sun2.alpha_rad, s->sun2.beta_rad};
    const double vec[] = {s->sun2.s_body[0], s->sun2.s_body[1], s->sun2.s_body[2]};
    const double z[3] = {0};
    bool v = s->sun2.valid;
    bool ok_ang = put(e, TS_CAN_ID_SUN2_ANG, v ? ang : z);
    bool ok_vec = put(e, TS_CAN_ID_SUN2_VEC, v ? vec : z);
    bool ok = ok_ang && ok_vec;
    const double raw[] = {s->sun2.k1, s->sun2.k2, b(s->sun2.valid && ok),
                          s->sun2.valid ? dt_us(s->sun2.t_us, t0) : 0.0};
    (void)put(e, TS_CAN_ID_SUN2_RAW, raw);
}

static void enc_gyros(enc_t *e, const ts_sensors_t *s, ts_time_us_t t0)
{
    unsigned n = s->gyro.n < TS_MAX_GYROS ? (unsigned)s->gyro.n : TS_MAX_GYROS;
    for (unsigned i = 0; i < n; i++) {
        bool v = s->gyro.valid[i];
        const double g[] = {b(v), (double)n, v ? s->gyro.rate_radps[i] : 0.0,
                            v ? dt_us(s->gyro.t_us, t0) : 0.0};
        if (!put(e, TS_CAN_ID_GYRO0 + i, g)) {
            const double g0[] = {0.0, (double)n, 0.0, 0.0};
            e->n--;
            (void)put(e, TS_CAN_ID_GYRO0 + i, g0);
        }
    }
}

static void enc_vec_msg(enc_t *e, uint32_t id, bool valid, const double *v3)
{
    const double p[] = {b(valid), valid ? v3[0] : 0.0, valid ? v3[1] : 0.0, valid ? v3[2] : 0.0};
    (void)put(e, id, p);
}

static void enc_star(enc_t *e, const ts_sensors_t *s)
{
    /* the hemisphere with q0 >= 0 is sent, q0 is rebuilt from the unit norm */
    const double *q = s->star.q_body_eci;
    double sg = q[0] < 0.0 ? -1.0 : 1.0;
    const double v[3] = {sg * q[1], sg * q[2], sg * q[3]};
    enc_vec_msg(e, TS_CAN_ID_STAR, s->star.valid, v);
}

static void enc_ref(enc_t *e, const ts_sensors_t *s)
{
    enc_vec_msg(e, TS_CAN_ID_REF_SUN, s->ref.sun_valid, s->ref.sun_eci);
    enc_vec_msg(e, TS_CAN_ID_REF_B, s->ref.field_valid, s->ref.b_eci_nT);
    const double *r = s->ref.r_eci_km;
    bool pv = s->ref.pos_valid;
    const double xy[] = {pv ? r[0] : 0.0, pv ? r[1] : 0.0};
    bool ok = put(e, TS_CAN_ID_REF_R_XY, xy);
    const double z[] = {b(pv && ok), pv && ok ? r[2] : 0.0};
    (void)put(e, TS_CAN_ID_REF_R_Z, z);
}

size_t ts_bus_encode_sensors(const ts_sensors_t *s, ts_time_us_t t_frame_us, ts_can_frame_t *out,
                             size_t max, uint32_t *n_bad)
{
    if (!s || !out || max < TS_BUS_MAX_SENSOR_FRAMES) {
        return 0;
    }
    enc_t e = {out, max, 0, 0};
    enc_sun2(&e, s, t_frame_us);
    const double dss[] = {b(s->dss.crossing), b(s->dss.valid), b((s->dss.toggle_bit & 1u) != 0u),
                          s->dss.aspect_code,
                          s->dss.crossing ? dt_us(s->dss.t_crossing_us, t_frame_us) : 0.0};
    (void)put(&e, TS_CAN_ID_DSS, dss);
    enc_vec_msg(&e, TS_CAN_ID_MAG, s->mag.valid, s->mag.b_body_nT);
    enc_gyros(&e, s, t_frame_us);
    enc_star(&e, s);
    unsigned nw = s->wheels.n < TS_MAX_WHEELS ? (unsigned)s->wheels.n : TS_MAX_WHEELS;
    for (unsigned i = 0; i < nw; i++) {
        const double w[] = {b(s->wheels.valid), (double)nw,
                            s->wheels.valid ? s->wheels.speed_radps[i] : 0.0};
        (void)put(&e, TS_CAN_ID_WHEEL0 + i, w);
    }
    enc_ref(&e, s);
    if (n_bad != NULL) {
        *n_bad += e.bad;
    }
    return e.n;
}

void ts_bus_sensors_invalidate(ts_sensors_t *s)
{
    if (!s) {
        return;
    }
    s->sun2.valid = false;
    s->dss.crossing = false;
    s->dss.valid = false;
    s->mag.valid = false;
    for (unsigned i = 0; i < TS_MAX_GYROS; i++) {
        s->gyro.valid[i] = false;
    }
    s->star.valid = false;
    s->wheels.valid = false;
    s->ref.sun_valid = false;
    s->ref.field_valid = false;
    s->ref.pos_valid = false;
}

static void set3(double *dst, const double *p)
{
    dst[0] = p[0];
    dst[1] = p[1];
    dst[2] = p[2];
}

static ts_time_us_t at(ts_time_us_t t0, double dt)
{
    return t0 + (ts_time_us_t)dt;
}

static void dec_star(ts_sensors_t *s, const double *p, ts_time_us_t t0)
{
    double n2 = p[1] * p[1] + p[2] * p[2] + p[3] * p[3];
    s->star.valid = p[0] != 0.0 && n2 <= 1.0 + 4e-6;
    s->star.q_body_eci[0] = n2 < 1.0 ? sqrt(1.0 - n2) : 0.0;
    set3(&s->star.q_body_eci[1], &p[1]);
    s->star.t_us = t0;
}

static void dec_gyro(ts_sensors_t *s, unsigned i, const double *p, ts_time_us_t t0)
{
    s->gyro.valid[i] = p[0] != 0.0;
    s->gyro.n = (uint8_t)p[1];
    s->gyro.rate_radps[i] = p[2];
    s->gyro.t_us = at(t0, p[3]);
}

static void dec_wheel(ts_sensors_t *s, unsigned i, const double *p)
{
    s->wheels.valid = p[0] != 0.0;
    s->wheels.n = (uint8_t)p[1];
    s->wheels.speed_radps[i] = p[2];
}

static ts_status_t dec_indexed(uint32_t id, const double *p, ts_time_us_t t0, ts_sensors_t *s)
{
    if (id >= TS_CAN_ID_GYRO0 && id < TS_CAN_ID_GYRO0 + TS_MAX_GYROS) {
        dec_gyro(s, id - TS_CAN_ID_GYRO0, p, t0);
    } else if (id >= TS_CAN_ID_WHEEL0 && id < TS_CAN_ID_WHEEL0 + TS_MAX_WHEELS) {
        dec_wheel(s, id - TS_CAN_ID_WHEEL0, p);
    } else {
        return TS_ERR_UNKNOWN_OPCODE;
    }
    return TS_OK;
}

static ts_status_t dec_fixed(uint32_t id, const double *p, ts_time_us_t t0, ts_sensors_t *s)
{
    switch (id) {
    case TS_CAN_ID_SUN2_RAW:
        s->sun2.k1 = (uint16_t)p[0];
        s->sun2.k2 = (uint16_t)p[1];
        s->sun2.valid = p[2] != 0.0;
        s->sun2.t_us = at(t0, p[3]);
        break;
    case TS_CAN_ID_SUN2_ANG:
        s->sun2.alpha_rad = p[0];
        s->sun2.beta_rad = p[1];
        break;
    case TS_CAN_ID_SUN2_VEC:
        set3(s->sun2.s_body, p);
        break;
    case TS_CAN_ID_DSS:
        s->dss.crossing = p[0] != 0.0;
        s->dss.valid = p[1] != 0.0;
        s->dss.toggle_bit = (uint8_t)p[2];
        s->dss.aspect_code = (uint16_t)p[3];
        s->dss.t_crossing_us = at(t0, p[4]);
        break;
    case TS_CAN_ID_MAG:
        s->mag.valid = p[0] != 0.0;
        set3(s->mag.b_body_nT, &p[1]);
        s->mag.t_us = t0;
        break;
    case TS_CAN_ID_STAR:
        dec_star(s, p, t0);
        break;
    case TS_CAN_ID_REF_SUN:
        s->ref.sun_valid = p[0] != 0.0;
        set3(s->ref.sun_eci, &p[1]);
        break;
    case TS_CAN_ID_REF_B:
        s->ref.field_valid = p[0] != 0.0;
        set3(s->ref.b_eci_nT, &p[1]);
        break;
    case TS_CAN_ID_REF_R_XY:
        s->ref.r_eci_km[0] = p[0];
        s->ref.r_eci_km[1] = p[1];
        break;
    case TS_CAN_ID_REF_R_Z:
        s->ref.pos_valid = p[0] != 0.0;
        s->ref.r_eci_km[2] = p[1];
        break;
    default:
        return dec_indexed(id, p, t0, s);
    }
    return TS_OK;
}

ts_status_t ts_bus_decode_sensor(const ts_can_frame_t *f, ts_time_us_t t_frame_us, ts_sensors_t *s)
{
    if (!f || !s) {
        return TS_ERR_ARG;
    }
    const ts_can_msg_t *m = ts_can_msg_find(f->id);
    if (!m || (f->id & 0xFF000000u) != 0x04000000u) {
        return TS_ERR_UNKNOWN_OPCODE;
    }
    double p[TS_CAN_MAX_SIGNALS];
    ts_status_t st = ts_can_unpack(m, f, p);
    if (st != TS_OK) {
        return st;
    }
    return dec_fixed(f->id, p, t_frame_us, s);
}

size_t ts_bus_encode_actuators(const ts_actuators_t *a, ts_time_us_t t_frame_us,
                               ts_can_frame_t *out, size_t max, uint32_t *n_bad)
{
    if (!a || !out || max < TS_BUS_MAX_ACT_FRAMES) {
        return 0;
    }
    enc_t e = {out, max, 0, 0};
    const double *d = a->coil_dipole_Am2;
    const bool *on = a->coil_on;
    const double c01[] = {d[0], b(on[0]), d[1], b(on[1])};
    const double c23[] = {d[2], b(on[2]), d[3], b(on[3])};
    (void)put(&e, TS_CAN_ID_COIL01, c01);
    (void)put(&e, TS_CAN_ID_COIL23, c23);
    const double *w = a->wheel_torque_Nm;
    const double w01[] = {w[0], w[1]};
    const double w23[] = {w[2], w[3]};
    (void)put(&e, TS_CAN_ID_WHEEL_TQ01, w01);
    (void)put(&e, TS_CAN_ID_WHEEL_TQ23, w23);
    const double fl[] = {
        b(a->ts_pulse_armed), b(a->ts_pulse_extrapolating),
        b(a->float_caged),    b(a->spring_on),
        b(a->boom_deploy),    a->ts_pulse_armed ? dt_us(a->ts_pulse_t_us, t_frame_us) : 0.0};
    (void)put(&e, TS_CAN_ID_ACT_FLAGS, fl);
    if (n_bad != NULL) {
        *n_bad += e.bad;
    }
    return e.n;
}

ts_status_t ts_bus_decode_actuator(const ts_can_frame_t *f, ts_time_us_t t_frame_us,
                                   ts_actuators_t *a)
{
    if (!f || !a) {
        return TS_ERR_ARG;
    }
    const ts_can_msg_t *m = ts_can_msg_find(f->id);
    if (!m || (f->id & 0xFF000000u) != 0x05000000u) {
        return TS_ERR_UNKNOWN_OPCODE;
    }
    double p[TS_CAN_MAX_SIGNALS];
    ts_status_t st = ts_can_unpack(m, f, p);
    if (st != TS_OK) {
        return st;
    }
    unsigned k = (f->id == TS_CAN_ID_COIL23 || f->id == TS_CAN_ID_WHEEL_TQ23) ? 2u : 0u;
    if (f->id == TS_CAN_ID_COIL01 || f->id == TS_CAN_ID_COIL23) {
        a->coil_dipole_Am2[k] = p[0];
        a->coil_on[k] = p[1] != 0.0;
        a->coil_dipole_Am2[k + 1u] = p[2];
        a->coil_on[k + 1u] = p[3] != 0.0;
    } else if (f->id == TS_CAN_ID_WHEEL_TQ01 || f->id == TS_CAN_ID_WHEEL_TQ23) {
        a->wheel_torque_Nm[k] = p[0];
        a->wheel_torque_Nm[k + 1u] = p[1];
    } else {
        a->ts_pulse_armed = p[0] != 0.0;
        a->ts_pulse_extrapolating = p[1] != 0.0;
        a->float_caged = p[2] != 0.0;
        a->spring_on = p[3] != 0.0;
        a->boom_deploy = p[4] != 0.0;
        /* the pulse time means nothing when no pulse is armed: 0, as the applications keep it */
        a->ts_pulse_t_us = a->ts_pulse_armed ? at(t_frame_us, p[5]) : 0;
    }
    return TS_OK;
}
