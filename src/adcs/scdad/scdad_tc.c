/* scdad module: initialisation of all parts, the telecommand handler and the telemetry packet
 * (issue 18). */
#include <math.h>
#include <string.h>
#include "topspin/codec.h"
#include "topspin/scdad.h"

void ts_scdad_config_default(ts_scdad_config_t *c)
{
    if (!c) {
        return;
    }
    ts_scdad_att_config_default(&c->att);
    ts_scdad_mag_config_default(&c->mag);
    ts_scdad_sun_config_default(&c->sun);
    ts_scdad_est_config_default(&c->est);
}

ts_status_t ts_scdad_init(ts_scdad_state_t *s, const ts_scdad_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    ts_status_t st = ts_scdad_att_init(&s->att, &c->att);
    if (st == TS_OK) {
        st = ts_scdad_mag_init(&s->mag, &c->mag);
    }
    if (st == TS_OK) {
        st = ts_scdad_sun_init(&s->sun, &c->sun);
    }
    if (st == TS_OK) {
        st = ts_scdad_est_init(&s->est, &c->est);
    }
    if (st == TS_OK) {
        ts_scdad_reset(s);
    }
    return st;
}

void ts_scdad_reset(ts_scdad_state_t *s)
{
    if (!s) {
        return;
    }
    (void)memset(s, 0, sizeof *s);
    s->att_out.chosen = -1;
    s->att_out.status = TS_ERR_EMPTY;
    s->sun_out.status = TS_ERR_EMPTY;
    s->est_out.status = TS_ERR_STATE;
}

ts_status_t ts_scdad_tc(ts_scdad_state_t *s, ts_scdad_config_t *c, ts_time_us_t t_us,
                        uint16_t opcode, const uint8_t *data, size_t len)
{
    if (!s || !c || (len > 0u && !data)) {
        return TS_ERR_ARG;
    }
    switch (opcode) {
    case TS_SCDAD_TC_RESET:
        if (len != 0u) {
            return TS_ERR_ARG;
        }
        ts_scdad_reset(s);
        return TS_OK;
    case TS_SCDAD_TC_SEED_AXIS: {
        if (len != 24u) {
            return TS_ERR_ARG;
        }
        const double ra = ts_get_f64(data), dec = ts_get_f64(data + 8), w = ts_get_f64(data + 16);
        if (!isfinite(ra) || !isfinite(dec) || fabs(dec) > 0.5 * TS_PI) {
            return TS_ERR_RANGE;
        }
        const double a[3] = {cos(dec) * cos(ra), cos(dec) * sin(ra), sin(dec)};
        const ts_status_t st = ts_scdad_est_seed(&s->est, &c->est, t_us, a, w);
        if (st != TS_OK) {
            return st;
        }
        (void)memcpy(s->att.axis_r, a, sizeof a);
        s->att.have_axis = true;
        s->att.t_axis_us = t_us;
        return TS_OK;
    }
    case TS_SCDAD_TC_SET_GUARDS: {
        if (len != 16u) {
            return TS_ERR_ARG;
        }
        ts_scdad_att_config_t a = c->att;
        a.sun_b_guard_rad = ts_get_f64(data);
        a.coplanar_min = ts_get_f64(data + 8);
        if (!(a.sun_b_guard_rad >= 0.0 && a.sun_b_guard_rad < 0.5 * TS_PI) ||
            !(a.coplanar_min >= 0.0 && a.coplanar_min < 1.0)) {
            return TS_ERR_RANGE;
        }
        c->att = a;
        return TS_OK;
    }
    default:
        return TS_ERR_UNKNOWN_OPCODE;
    }
}

static void ra_dec(const double a[3], float *ra, float *dec)
{
    *ra = (float)ts_wrap_two_pi(atan2(a[1], a[0]));
    *dec = (float)asin(fmax(-1.0, fmin(1.0, a[2])));
}

size_t ts_scdad_tm_payload(const ts_scdad_state_t *s, uint8_t *buf, size_t cap)
{
    if (!s || !buf || cap < TS_SCDAD_TM_PAYLOAD_BYTES) {
        return 0u;
    }
    float f[18];
    f[0] = (float)s->sun_out.aspect_rad;
    f[1] = (float)s->sun_out.sigma_rad;
    f[2] = (float)s->mag_aspect_rad;
    f[3] = (float)s->sigma_mag_rad;
    for (int k = 0; k < 2; k++) {
        if (s->att_out.n_solutions == 2u) {
            ra_dec(s->att_out.axis_r[k], &f[4 + 2 * k], &f[5 + 2 * k]);
        } else {
            f[4 + 2 * k] = f[5 + 2 * k] = 0.0f;
        }
    }
    for (int i = 0; i < TS_SCDAD_EST_N; i++) {
        f[8 + i] = (float)s->est_out.x[i];
        f[13 + i] = (float)s->est_out.sigma[i];
    }
    size_t n = 0;
    for (int i = 0; i < 18; i++) {
        n += ts_put_f32(buf + n, isfinite(f[i]) ? f[i] : 0.0f);
    }
    buf[n++] = (uint8_t)s->att_out.chosen;
    buf[n++] = (uint8_t)s->att_out.status;
    buf[n++] = (uint8_t)s->est_out.status;
    buf[n++] = s->sun_out.held ? 1u : 0u;
    return n;
}
