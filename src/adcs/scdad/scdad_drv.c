/* scdad set driver: one 32-sample set of a platform's magnetometer and DSS words, then the chain
 * fit -> magnetic aspect / sun aspect / Shuster -> estimator, one stage per call (issue 18,
 * docs/scdad.md s6). */
#include <math.h>
#include <string.h>
#include "topspin/scdad.h"

#define NS ((uint8_t)TS_SCDAD_SET_N)
#define MG_PER_NT 0.01
#define SLOT_A 14u /* the set's middle (7.75 s) is between slots 14 and 17 (+-0.75 s) */
#define SLOT_B 17u

enum { STAGE_COLLECT = 0, STAGE_FIT = 1, STAGE_ATT = 2, STAGE_EST = 3 };

void ts_scdad_drv_config_default(ts_scdad_drv_config_t *c)
{
    if (!c) {
        return;
    }
    /* a set every 62 s, passes of 12 min (Lopes et al.), SCD's inertia (scd1-decay.ini) */
    static const ts_scdad_drv_config_t d = {
        .set_period_s = 62.0,
        .pass_s = 720.0,
        .z_sign_min_mG = 60.0,
        .model_rel_sigma = 0.01,
        .sigma_mag_min_rad = 0.3 * TS_DEG2RAD,
        .sigma_sun_rad = 0.3 * TS_DEG2RAD,
        .sigma_rate_radps = 0.05 * TS_TWO_PI / 60.0,
        .meas_max_age_s = 1800.0,
        .inertia_z_kgm2 = 13.4,
    };
    *c = d;
    ts_scdad_config_default(&c->m);
}

static bool drv_config_ok(const ts_scdad_drv_config_t *c)
{
    const double set_s = c->m.mag.dt_s * (double)NS;
    return c->set_period_s >= set_s && c->set_period_s <= 86400.0 && c->pass_s >= c->set_period_s &&
           c->pass_s <= 86400.0 && c->z_sign_min_mG >= 0.0 && c->model_rel_sigma > 0.0 &&
           c->model_rel_sigma < 1.0 && c->sigma_mag_min_rad > 0.0 && c->sigma_sun_rad > 0.0 &&
           c->sigma_rate_radps > 0.0 && c->sigma_mag_min_rad < 1.0 && c->sigma_sun_rad < 1.0 &&
           c->sigma_rate_radps < 10.0;
}

ts_status_t ts_scdad_drv_init(ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    if (!drv_config_ok(c)) {
        return TS_ERR_RANGE;
    }
    (void)memset(s, 0, sizeof *s);
    const ts_status_t st = ts_scdad_init(&s->m, &c->m);
    if (st == TS_OK) {
        ts_scdad_drv_reset(s);
    }
    return st;
}

void ts_scdad_drv_reset(ts_scdad_drv_state_t *s)
{
    if (!s) {
        return;
    }
    const ts_scdad_state_t keep = s->m; /* the module's own reset is its telecommand */
    (void)memset(s, 0, sizeof *s);
    s->m = keep;
    s->set_status = s->att_status = s->est_status = TS_ERR_EMPTY; /* no set yet */
}

static ts_time_us_t us_of(double s)
{
    return (ts_time_us_t)llround(s * 1e6);
}

/* Collect: a magnetometer sample within dt/8 of its slot fills it; the DSS words of the set. */
static void collect(ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c, ts_time_us_t t_us,
                    const ts_scdad_drv_input_t *in)
{
    const ts_time_us_t dt_us = us_of(c->m.mag.dt_s);
    if (!s->collecting) {
        if (!in->mag_valid || in->mag_t_us < s->t_next_set_us) {
            return;
        }
        s->collecting = true;
        s->t_set0_us = in->mag_t_us;
        s->t_next_set_us = s->t_set0_us + us_of(c->set_period_s);
        (void)memset(&s->set, 0, sizeof s->set);
        (void)memset(&s->sun, 0, sizeof s->sun);
        s->sun.new_pass = s->t_set0_us >= s->t_next_pass_us;
        if (s->sun.new_pass) {
            s->t_next_pass_us = s->t_set0_us + us_of(c->pass_s);
        }
        s->have_ref[0] = s->have_ref[1] = false;
        s->n_slots = 0u;
    }
    if (in->mag_valid) {
        const ts_time_us_t d = in->mag_t_us - s->t_set0_us;
        const int64_t k = (d + dt_us / 2) / dt_us;
        const ts_time_us_t off = d - k * dt_us;
        if (k >= 0 && k < (int64_t)NS && off <= dt_us / 8 && off >= -dt_us / 8) {
            const uint8_t slot = (uint8_t)k;
            s->set.x[slot] = in->b_body_nT[0] * MG_PER_NT;
            s->set.y[slot] = in->b_body_nT[1] * MG_PER_NT;
            s->set.z[slot] = in->b_body_nT[2] * MG_PER_NT;
            s->set.valid_mask |= (uint32_t)1u << slot;
            s->n_slots = (uint8_t)(slot + 1u);
            if ((slot == SLOT_A || slot == SLOT_B) && in->ref_valid) {
                unsigned j = 1u;
                if (slot == SLOT_A) {
                    j = 0u;
                }
                (void)memcpy(s->b_ref_nT[j], in->b_ref_nT, sizeof s->b_ref_nT[j]);
                s->have_ref[j] = true;
                if (j == 0u) {
                    (void)memcpy(s->sun_r, in->sun_r, sizeof s->sun_r);
                }
            }
        }
    }
    if (in->dss_crossing && s->sun.n < NS) {
        s->sun.word[s->sun.n] = (uint8_t)(in->dss_word > 255u ? 255u : in->dss_word);
        s->sun.valid_mask |= (uint32_t)1u << s->sun.n;
        s->sun.n++;
    }
    /* complete at the last slot, or once its time has passed */
    if (s->n_slots >= NS || t_us - s->t_set0_us > dt_us * (int64_t)NS) {
        s->collecting = false;
        s->stage = STAGE_FIT;
        s->rate_valid = in->rate_valid;
        s->rate_radps = in->rate_radps;
        s->t_mid_us = s->t_set0_us + us_of(0.5 * c->m.mag.dt_s * ((double)NS - 1.0));
        s->n_sets++;
    }
}

/* The set's model field at its middle (tesla) and its rate (tesla/s). */
static void field_mid(const ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c, double b[3],
                      double bdot[3])
{
    const double dt = c->m.mag.dt_s * ((double)SLOT_B - (double)SLOT_A);
    for (int i = 0; i < 3; i++) {
        b[i] = 0.5 * (s->b_ref_nT[0][i] + s->b_ref_nT[1][i]) * 1e-9;
        bdot[i] = (s->b_ref_nT[1][i] - s->b_ref_nT[0][i]) * 1e-9 / dt;
    }
}

/* The estimator's current spin axis (reference frame) from its state (seeded or updated). */
static void est_axis(const ts_scdad_drv_state_t *s, double a[3])
{
    const double *x = s->m.est.x;
    ts_v3_set(a, cos(x[1]) * cos(x[0]), cos(x[1]) * sin(x[0]), sin(x[1]));
}

static void stage_fit(ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c)
{
    s->have_mag_meas = false;
    if (!s->have_ref[0] || !s->have_ref[1] || !s->m.est.seeded) {
        s->set_status = !s->m.est.seeded ? TS_ERR_STATE : TS_ERR_INVALID_INPUT;
        s->n_no_ref++;
        return;
    }
    double b[3], bdot[3], a[3];
    field_mid(s, c, b, bdot);
    est_axis(s, a);
    s->set.omega_seed_radps = ts_scdad_apparent_rate(a, b, bdot, s->m.est.x[2]);
    s->set.freq_fixed = true;
    s->set_status = ts_scdad_mag_step(&s->m.mag, &c->m.mag, s->t_mid_us, &s->set, &s->mo);
    if (s->set_status == TS_OK) {
        s->n_fitted++;
    } else if (s->mo.resonance) {
        s->n_resonance++;
    } else {
        /* refused for another reason: counted by set_status only */
    }
}

static void stage_att(ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c)
{
    ts_scdad_sun_output_t so;
    (void)ts_scdad_sun_step(&s->m.sun, &c->m.sun, s->t_mid_us, &s->sun, &so);
    s->m.sun_out = so;
    if (s->set_status != TS_OK) {
        return;
    }
    const ts_scdad_mag_output_t *mo = &s->m.mag.last_good;
    double b[3], bdot[3], bu[3];
    field_mid(s, c, b, bdot);
    const double bmod_mG = ts_v3_norm(b) * 1e9 * MG_PER_NT;
    (void)ts_v3_unit(bu, b);
    double a[3];
    est_axis(s, a);
    const double seed = ts_v3_angle(a, bu);
    const int sgn = ts_scdad_aspect_sign(mo->z_mean, c->z_sign_min_mG, true, seed);
    const double sp[2] = {fmax(mo->sigma_amp[0], 0.1), fmax(mo->sigma_amp[1], 0.1)};
    double th = 0.0, sth = 0.0;
    if (sgn == 0 ||
        ts_scdad_mag_aspect(mo->amp, sp, (double)sgn, 0.0, bmod_mG, c->model_rel_sigma * bmod_mG,
                            seed, 20u, 1e-9, &th, &sth, NULL) != TS_OK) {
        return;
    }
    s->have_mag_meas = true;
    s->n_aspect++;
    s->m.mag_aspect_rad = th;
    s->m.sigma_mag_rad = fmax(sth, c->sigma_mag_min_rad);
    if (so.status != TS_OK) {
        return;
    }
    ts_scdad_att_input_t ai;
    (void)memset(&ai, 0, sizeof ai);
    ts_v3_set(ai.w1_b, sin(th), 0.0, cos(th));
    (void)memcpy(ai.v1_r, bu, sizeof bu);
    (void)ts_v3_unit(ai.v2_r, s->sun_r);
    ts_v3_set(ai.s2_b, 0.0, 0.0, 1.0);
    ai.d = cos(so.aspect_rad);
    ai.have_prior = true;
    (void)memcpy(ai.prior_axis_r, a, sizeof ai.prior_axis_r);
    s->att_status = ts_scdad_att_step(&s->m.att, &c->m.att, s->t_mid_us, &ai, &s->m.att_out);
    if (s->att_status == TS_OK) {
        s->n_att_ok++;
    } else {
        s->n_att_refused++;
    }
}

static void stage_est(ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c)
{
    if (!s->m.est.seeded || !s->have_ref[0] || !s->have_ref[1]) {
        return;
    }
    ts_scdad_est_input_t ei;
    (void)memset(&ei, 0, sizeof ei);
    field_mid(s, c, ei.b_ref_t, ei.b_dot_tps);
    (void)ts_v3_unit(ei.sun_r, s->sun_r);
    if (s->have_mag_meas) {
        ei.have_mag = true;
        ei.mag_aspect_rad = s->m.mag_aspect_rad;
        ei.sigma_mag_rad = s->m.sigma_mag_rad;
    }
    if (s->m.sun_out.pass_closed) {
        ei.have_sun = true;
        ei.sun_aspect_rad = s->m.sun_out.closed_rad;
        ei.sigma_sun_rad = c->sigma_sun_rad;
    }
    if (s->rate_valid) {
        /* the DSS rate is inertial; as the magnetometer's apparent rate on the estimator's own
         * axis, its innovation is the rate difference */
        double a[3];
        est_axis(s, a);
        ei.have_rate = true;
        ei.rate_radps = ts_scdad_apparent_rate(a, ei.b_ref_t, ei.b_dot_tps, s->rate_radps);
        ei.sigma_rate_radps = c->sigma_rate_radps;
    }
    const ts_time_us_t span_us = s->t_mid_us - s->t_est_us;
    const double span_s = (double)span_us * 1e-6;
    ei.p_cmd = span_s > 0.0 ? s->coil_int_Am2s / span_s / c->inertia_z_kgm2 : 0.0;
    s->coil_int_Am2s = 0.0;
    s->t_est_us = s->t_mid_us;
    /* into the module's output: a refused step leaves the previous state with its status */
    ts_scdad_est_output_t *eo = &s->m.est_out;
    s->est_status = ts_scdad_est_step(&s->m.est, &c->m.est, s->t_mid_us, &ei, eo);
    if (s->est_status == TS_OK) {
        s->n_est_ok++;
        if (ei.have_mag && eo->accepted > 0u) {
            s->have_mag_used = true;
            s->t_mag_used_us = s->t_mid_us;
        }
    }
}

bool ts_scdad_drv_valid(const ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c,
                        ts_time_us_t t_us)
{
    return s && c && s->m.est_out.status == TS_OK && s->have_mag_used &&
           t_us - s->t_mag_used_us <= us_of(c->meas_max_age_s);
}

ts_status_t ts_scdad_drv_step(ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c,
                              ts_time_us_t t_us, const ts_scdad_drv_input_t *in,
                              ts_scdad_drv_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    if (!s->started) { /* next set, next pass, last call, last estimator step: now */
        s->t_next_set_us = s->t_next_pass_us = s->t_prev_us = s->t_est_us = t_us;
        s->started = true;
    }
    /* the commanded axial dipole, held since the previous call, integrated for the estimator */
    const ts_time_us_t held_us = t_us - s->t_prev_us;
    s->coil_int_Am2s += s->coil_Am2 * (double)held_us * 1e-6;
    s->coil_Am2 = isfinite(in->coil_axial_Am2) ? in->coil_axial_Am2 : 0.0;
    s->t_prev_us = t_us;
    switch (s->stage) {
    case STAGE_FIT:
        stage_fit(s, c);
        s->stage = STAGE_ATT;
        break;
    case STAGE_ATT:
        stage_att(s, c);
        s->stage = STAGE_EST;
        break;
    case STAGE_EST:
        stage_est(s, c);
        s->stage = STAGE_COLLECT;
        break;
    default:
        collect(s, c, t_us, in);
        break;
    }
    out->valid = ts_scdad_drv_valid(s, c, t_us);
    (void)memcpy(out->axis_r, s->m.est_out.axis_r, sizeof out->axis_r);
    out->omega_radps = s->m.est_out.x[2];
    return TS_OK;
}
