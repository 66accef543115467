/* SCD application: the onboard spin-axis attitude determination hooks (issue 18, docs/scdad.md
 * s6): the onboard mean-element orbit, the reference layer at its position and the scdad set
 * driver on the magnetometer and DSS words, as one executive task. */
#include <math.h>
#include <string.h>
#include "topspin/app_param.h"
#include "topspin/app_scd.h"
#include "topspin/math.h"

static const double RPM = TS_TWO_PI / 60.0;

static const char *const k_orbit_keys[4] = {"scdad.orbit_sma_km", "scdad.orbit_inc_deg",
                                            "scdad.orbit_raan_deg", "scdad.orbit_u0_deg"};
static const char *const k_seed_keys[3] = {"scdad.seed_ra_deg", "scdad.seed_dec_deg",
                                           "scdad.seed_rpm"};

void ts_scd_ad_defaults(ts_scd_ad_t *ad)
{
    (void)memset(ad, 0, sizeof *ad);
    ts_scdad_drv_config_default(&ad->cfg);
    ad->refs_cfg.field_degree = 10u; /* as USSP; SCD1 flew IGRF on ground */
    ad->refs_cfg.field_period_us = INT64_C(10) * TS_US_PER_S; /* extrapolated in between */
    ad->refs_cfg.field_extrapolate = true;
    ad->refs_cfg.sun_period_us = INT64_C(60) * TS_US_PER_S;
    ad->refs_cfg.sun_apparent = true;
    /* SCD2's target: the J2000 ecliptic pole; SCD's prohibited sun aspect: 90-180 deg */
    ad->mnv.target_ra_deg = 270.0;
    ad->mnv.target_dec_deg = 66.560708;
    ad->mnv.cone_deg = 0.2;
    ad->mnv.saa_max_deg = 90.0;
    ad->mnv.seg_s = 300.0;
    ad->mnv.start_s = 3600.0;
}

ts_status_t ts_scd_ad_param(ts_scd_ad_t *ad, const char *key, double v)
{
    double *const orbit[4] = {&ad->orbit.sma_km, &ad->orbit.inc_rad, &ad->orbit.raan_rad,
                              &ad->orbit.u0_rad};
    for (unsigned i = 0; i < 4u; i++) {
        if (strcmp(key, k_orbit_keys[i]) == 0) {
            if (i == 0u ? !(v > 6378.0 && v < 50000.0) : !(fabs(v) <= 360.0)) {
                return TS_ERR_ARG;
            }
            *orbit[i] = i == 0u ? v : v * TS_DEG2RAD;
            ad->orbit_given |= (uint8_t)(1u << i);
            return TS_OK;
        }
    }
    for (unsigned i = 0; i < 3u; i++) {
        if (strcmp(key, k_seed_keys[i]) == 0) {
            ad->seed[i] = v;
            ad->seed_given |= (uint8_t)(1u << i);
            return TS_OK;
        }
    }
    int64_t iv = 0;
    ts_scd_mnv_closed_t *m = &ad->mnv;
    if (strcmp(key, "scdad.enabled") == 0 && ts_app_param_int(v, 0, 1, &iv)) {
        ad->enabled = iv == 1;
    } else if (strcmp(key, "scdad.mnv_closed") == 0 && ts_app_param_int(v, 0, 1, &iv)) {
        m->enabled = iv == 1;
    } else if (strcmp(key, "scdad.mnv_target_ra_deg") == 0 && v >= 0.0 && v < 360.0) {
        m->target_ra_deg = v;
    } else if (strcmp(key, "scdad.mnv_target_dec_deg") == 0 && fabs(v) <= 90.0) {
        m->target_dec_deg = v;
    } else if (strcmp(key, "scdad.mnv_cone_deg") == 0 && v > 0.0 && v <= 30.0) {
        m->cone_deg = v;
    } else if (strcmp(key, "scdad.mnv_saa_max_deg") == 0 && v > 0.0 && v <= 180.0) {
        m->saa_max_deg = v;
    } else if (strcmp(key, "scdad.mnv_seg_s") == 0 && v >= 10.0 && v <= 3600.0) {
        m->seg_s = v;
    } else if (strcmp(key, "scdad.mnv_start_s") == 0 && v >= 0.0 && v <= 1e7) {
        m->start_s = v;
    } else if (strcmp(key, "scdad.inertia_z_kgm2") == 0 && v > 0.01 && v < 1e6) {
        ad->cfg.inertia_z_kgm2 = v;
    } else if (strcmp(key, "scdad.set_period_s") == 0 && v >= 16.0 && v <= 3600.0) {
        ad->cfg.set_period_s = v;
    } else if (strcmp(key, "refs.field_degree") == 0 && ts_app_param_int(v, 1, 13, &iv)) {
        ad->refs_cfg.field_degree = (unsigned)iv;
    } else {
        return strncmp(key, "scdad.", 6) == 0 || strncmp(key, "refs.", 5) == 0
                   ? TS_ERR_ARG
                   : TS_ERR_UNKNOWN_OPCODE;
    }
    return TS_OK;
}

/* Circular mean-element orbit: the argument of latitude at the Kepler mean motion of the mean
 * semi-major axis, the node with the J2 drift (Vallado eq 9-41, e = 0). */
static void position(const ts_scd_ad_orbit_t *o, ts_time_us_t t_us, double r[3])
{
    const double mu = 398600.4418, re = 6378.137, j2 = 1.08262668e-3;
    const ts_time_us_t d_us = t_us - o->t0_us;
    const double dt = (double)d_us * 1e-6, n = sqrt(mu / (o->sma_km * o->sma_km * o->sma_km));
    const double raan =
        o->raan_rad - 1.5 * n * j2 * (re / o->sma_km) * (re / o->sma_km) * cos(o->inc_rad) * dt;
    const double u = o->u0_rad + n * dt, cu = cos(u), su = sin(u), ci = cos(o->inc_rad);
    const double co = cos(raan), so = sin(raan);
    ts_v3_set(r, o->sma_km * (co * cu - so * su * ci), o->sma_km * (so * cu + co * su * ci),
              o->sma_km * su * sin(o->inc_rad));
}

static void unit_of(double a[3], double ra_deg, double dec_deg)
{
    const double ra = ra_deg * TS_DEG2RAD, dec = dec_deg * TS_DEG2RAD;
    ts_v3_set(a, cos(dec) * cos(ra), cos(dec) * sin(ra), sin(dec));
}

/* Stop with the event: reason, estimated sun aspect and error to the target (deg). */
static void mnv_event(ts_scd_app_t *a, ts_time_us_t t_us, uint8_t reason)
{
    ts_scd_mnv_closed_t *m = &a->ad.mnv;
    m->reason = reason;
    m->events++;
    uint8_t p[9];
    p[0] = reason;
    (void)ts_put_f32(&p[1], (float)m->saa_est_deg);
    (void)ts_put_f32(&p[5], (float)m->err_est_deg);
    (void)ts_tm_push(&a->exec.tm, TS_TM_SPINCOIL, 2, t_us, p, sizeof p);
}

static void mnv_command(ts_scd_app_t *a, ts_time_us_t t_us, uint8_t cmd, int8_t u, double dur_s)
{
    ts_spincoil_mnv_input_t in;
    (void)memset(&in, 0, sizeof in);
    in.cmd = cmd;
    in.id = 0xAD;
    in.n = 1u;
    in.entries[0].polarity = u;
    in.entries[0].duration_s = (uint32_t)dur_s;
    if (ts_spincoil_mnv_step(&a->mnv, &a->mnv_cfg, t_us, &in, &a->mnv_out) != TS_OK &&
        cmd == (uint8_t)TS_SPINCOIL_MNV_CMD_BLOCK) {
        mnv_event(a, t_us, TS_SCD_MNV_REFUSED);
    }
}

/* The closed-loop precession (ts_scd_mnv_closed_t), once per frame after the estimator. */
static void mnv_closed(ts_scd_app_t *a, ts_time_us_t t_us, const ts_scdad_drv_output_t *est)
{
    ts_scd_ad_t *ad = &a->ad;
    ts_scd_mnv_closed_t *m = &ad->mnv;
    if (!m->enabled || m->stopped || !ad->ref_valid) {
        return;
    }
    const bool valid = est->valid;
    double e[3], axb[3], bu[3];
    unit_of(e, m->target_ra_deg, m->target_dec_deg);
    if (valid) {
        m->saa_est_deg = ts_v3_angle(est->axis_r, ad->sun_r) * TS_RAD2DEG;
        m->err_est_deg = ts_v3_angle(est->axis_r, e) * TS_RAD2DEG;
    }
    if (a->mnv_out.active) { /* a running segment: abort at the prohibited region */
        if (valid && m->saa_est_deg > m->saa_max_deg) {
            mnv_command(a, t_us, TS_SPINCOIL_MNV_CMD_ABORT, 0, 0.0);
            m->stopped = true;
            mnv_event(a, t_us, TS_SCD_MNV_SAA_GUARD);
        }
        return;
    }
    if (t_us < m->t_next_us) {
        return;
    }
    m->t_next_us = t_us + (ts_time_us_t)llround(m->seg_s * 1e6);
    if (!valid) {
        m->reason = TS_SCD_MNV_NO_ESTIMATE;
        return;
    }
    if (m->err_est_deg <= m->cone_deg) {
        m->stopped = true;
        mnv_event(a, t_us, TS_SCD_MNV_REACHED);
        return;
    }
    const double *ax = est->axis_r;
    (void)ts_v3_unit(bu, ad->b_ref_nT);
    ts_v3_cross(axb, ax, bu);
    double exa[3];
    ts_v3_cross(exa, e, ax);
    /* the torque's useful fraction: E . (a x B) relative to |E x a| (the whole error) */
    const double sw = ts_v3_dot(e, axb) / fmax(ts_v3_norm(exa), 1e-9);
    if (fabs(sw) < 0.05) {
        m->reason = TS_SCD_MNV_WEAK;
        return;
    }
    const int8_t u = sw > 0.0 ? (int8_t)1 : (int8_t)-1;
    /* the axis after the segment: da/dt = (u m_c / (I_z w)) (a x B) */
    const double k = (double)u * a->mnv_cfg.m_c_Am2 * ts_v3_norm(ad->b_ref_nT) * 1e-9 /
                     (ad->cfg.inertia_z_kgm2 * est->omega_radps) * m->seg_s;
    double a1[3];
    ts_v3_axpy(a1, k, axb, ax);
    (void)ts_v3_unit(a1, a1);
    if (ts_v3_angle(a1, ad->sun_r) * TS_RAD2DEG > m->saa_max_deg ||
        m->saa_est_deg > m->saa_max_deg) {
        m->stopped = true;
        mnv_event(a, t_us, TS_SCD_MNV_SAA_GUARD);
        return;
    }
    m->reason = TS_SCD_MNV_SEGMENT;
    m->segments++;
    mnv_command(a, t_us, TS_SPINCOIL_MNV_CMD_BLOCK, u, m->seg_s);
}

static ts_status_t ad_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    ts_scd_app_t *a = (ts_scd_app_t *)ctx;
    ts_scd_ad_t *ad = &a->ad;
    const ts_sensors_t *sn = &a->sensors;
    (void)ex;
    if (ad->drv.stage == 0u) { /* not in a frame of the chain's stages: the worst frame budget */
        ts_app_refs_input(sn, &ad->ri);
        ad->ri.orbit_valid = ad->orbit_given == 0x0Fu;
        ad->ri.orbit_t_us = t_us;
        if (ad->ri.orbit_valid) {
            position(&ad->orbit, t_us, ad->ri.orbit_r_eci_km);
        }
        (void)ts_refs_step(&ad->refs, &ad->refs_cfg, t_us, &ad->ri, &ad->ro);
        ad->ref_valid = ad->ro.field_valid && ad->ro.sun_valid && !ad->ro.field_stale;
        ts_v3_copy(ad->b_ref_nT, ad->ro.b_eci_nT);
        ts_v3_copy(ad->sun_r, ad->ro.sun_eci);
    }
    ts_scdad_drv_input_t *in = &ad->in;
    (void)memset(in, 0, sizeof *in);
    in->mag_valid = a->mag_new;
    in->mag_t_us = sn->mag.t_us;
    ts_v3_copy(in->b_body_nT, sn->mag.b_body_nT);
    in->dss_crossing = sn->dss.valid && sn->dss.crossing;
    in->dss_word = sn->dss.aspect_code;
    in->ref_valid = ad->ref_valid;
    ts_v3_copy(in->b_ref_nT, ad->b_ref_nT);
    ts_v3_copy(in->sun_r, ad->sun_r);
    in->rate_valid = a->dss_out.valid;
    in->rate_radps = a->dss_out.rate_radps;
    in->coil_axial_Am2 = a->actuators.coil_on[SCD_COIL_AXIAL] ? a->mnv_out.dipole_Am2 : 0.0;
    const ts_status_t st = ts_scdad_drv_step(&ad->drv, &ad->cfg, t_us, in, &ad->out);
    mnv_closed(a, t_us, &ad->out);
    return st;
}

ts_status_t ts_scd_ad_tc(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                         const uint8_t *d, size_t len)
{
    ts_scd_ad_t *ad = &((ts_scd_app_t *)ctx)->ad;
    (void)ex;
    return ts_scdad_tc(&ad->drv.m, &ad->cfg.m, t_us, opcode, d, len);
}

static ts_status_t seed(ts_scd_ad_t *ad, ts_time_us_t t0_us)
{
    if (ad->seed_given == 0u) {
        return TS_OK; /* seeded later by TS_SCDAD_TC_SEED_AXIS */
    }
    if (ad->seed_given != 7u) {
        return TS_ERR_ARG;
    }
    uint8_t d[24];
    (void)ts_put_f64(d, ad->seed[0] * TS_DEG2RAD);
    (void)ts_put_f64(&d[8], ad->seed[1] * TS_DEG2RAD);
    (void)ts_put_f64(&d[16], ad->seed[2] * RPM);
    return ts_scdad_tc(&ad->drv.m, &ad->cfg.m, t0_us, TS_SCDAD_TC_SEED_AXIS, d, sizeof d) == TS_OK
               ? TS_OK
               : TS_ERR_ARG;
}

ts_status_t ts_scd_ad_init(ts_scd_app_t *app, ts_time_us_t t0_us)
{
    ts_scd_ad_t *ad = &app->ad;
    if (!ad->enabled) {
        return ad->orbit_given == 0u && ad->seed_given == 0u && !ad->mnv.enabled ? TS_OK
                                                                                 : TS_ERR_ARG;
    }
    ad->orbit.t0_us = t0_us;
    ad->mnv.t_next_us = t0_us + (ts_time_us_t)llround(ad->mnv.start_s * 1e6);
    ts_status_t st = ad->orbit_given == 0u || ad->orbit_given == 0x0Fu ? TS_OK : TS_ERR_ARG;
    if (st == TS_OK) {
        st = ts_refs_init(&ad->refs, &ad->refs_cfg);
    }
    if (st == TS_OK) {
        st = ts_scdad_drv_init(&ad->drv, &ad->cfg);
    }
    if (st == TS_OK) {
        st = seed(ad, t0_us);
    }
    const ts_task_t task = {"scd.ad", 1, 0, ad_task, app};
    if (st == TS_OK) {
        st = ts_exec_add_task(&app->exec, &task);
    }
    return st; /* its telecommands 0x18xx: the application's table (scd.c) */
}

static double deg_of_axis(const double a[3], int dec)
{
    return dec ? asin(fmax(-1.0, fmin(1.0, a[2]))) * TS_RAD2DEG
               : ts_wrap_two_pi(atan2(a[1], a[0])) * TS_RAD2DEG;
}

size_t ts_scd_ad_tm_fields(const ts_scd_app_t *app, ts_tm_field_t *f, size_t max)
{
    const ts_scd_ad_t *ad = &app->ad;
    if (!ad->enabled) {
        return 0u;
    }
    const ts_scdad_drv_state_t *d = &ad->drv;
    const ts_scdad_est_output_t *e = &d->m.est_out;
    const bool ok = ts_scdad_drv_valid(d, &ad->cfg, app->exec.t_us);
    const ts_scdad_att_output_t *att = &d->m.att_out;
    const bool sh = att->status == TS_OK && att->chosen >= 0;
    const double *sh_axis = sh ? att->axis_r[att->chosen] : e->axis_r;
    const ts_tm_field_t all[] = {
        {"scdad.est_valid", ok ? 1.0 : 0.0},
        {"scdad.ra_deg", ok ? deg_of_axis(e->axis_r, 0) : 0.0},
        {"scdad.dec_deg", ok ? deg_of_axis(e->axis_r, 1) : 0.0},
        {"scdad.sigma_axis_deg", ok ? e->sigma_axis_rad * TS_RAD2DEG : 0.0},
        {"scdad.rate_rpm", ok ? e->x[2] / RPM : 0.0},
        {"scdad.drift", ok ? e->x[3] : 0.0},
        {"scdad.decay", ok ? e->x[4] : 0.0},
        {"scdad.mag_aspect_deg", d->m.mag_aspect_rad * TS_RAD2DEG},
        {"scdad.sun_aspect_deg", d->m.sun_out.aspect_rad * TS_RAD2DEG},
        {"scdad.sun_held", d->m.sun_out.held ? 1.0 : 0.0},
        {"scdad.shuster_valid", sh ? 1.0 : 0.0},
        {"scdad.shuster_ra_deg", sh ? deg_of_axis(sh_axis, 0) : 0.0},
        {"scdad.shuster_dec_deg", sh ? deg_of_axis(sh_axis, 1) : 0.0},
        {"scdad.set_status", (double)d->set_status},
        {"scdad.att_status", (double)d->att_status},
        {"scdad.est_status", (double)d->est_status},
        {"scdad.sets", (double)d->n_sets},
        {"scdad.sets_fitted", (double)d->n_fitted},
        {"scdad.sets_resonance", (double)d->n_resonance},
        {"scdad.sets_no_ref", (double)d->n_no_ref},
        {"scdad.shuster_refused", (double)d->n_att_refused},
        {"scdad.ref_valid", ad->ref_valid ? 1.0 : 0.0},
        {"scdad.mnv_reason", (double)ad->mnv.reason},
        {"scdad.mnv_stopped", ad->mnv.stopped ? 1.0 : 0.0},
        {"scdad.mnv_segments", (double)ad->mnv.segments},
        {"scdad.mnv_events", (double)ad->mnv.events},
        {"scdad.saa_est_deg", ad->mnv.saa_est_deg},
        {"scdad.mnv_err_est_deg", ad->mnv.err_est_deg},
    };
    return ts_tm_fields_copy(f, max, all, sizeof all / sizeof all[0]);
}
