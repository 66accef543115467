/* Onboard orbit propagator: configuration checks, state uplink (validated), fixed steps spread
 * over minor frames, Hermite output at the frame time, DP5(4) error monitor (docs/orbit.md s6). */
#include <math.h>
#include <string.h>
#include "topspin/codec.h"
#include "topspin/math.h"
#include "topspin/ephem.h"
#include "topspin/orbit.h"

#define BODY_FLAGS (TS_ORBIT_F_SUN | TS_ORBIT_F_MOON)

void ts_orbit_config_default(ts_orbit_config_t *c)
{
    (void)memset(c, 0, sizeof *c);
    ts_orbit_forces_default(&c->forces, TS_ORBIT_F_J2 | BODY_FLAGS);
    c->method = TS_ORBIT_RK4;
    c->regularized = false;
    c->sundman = TS_ORBIT_SUNDMAN_3_2;
    c->step_s = 10.0;
    c->err_limit_km = 1e-3;
    c->body_update_s = 600.0;
    c->max_steps_per_call = 8;
    c->min_radius_km = TS_ORBIT_RE_KM;
    c->ephem = ts_orbit_bodies_onboard;
    c->ephem_ctx = NULL;
}

static bool pos_finite(double x)
{
    return isfinite(x) && x > 0.0;
}

static ts_status_t check_forces(const ts_orbit_forces_t *f)
{
    if (!pos_finite(f->mu_km3s2) || !pos_finite(f->re_km) || !isfinite(f->j2) || !isfinite(f->j3) ||
        !isfinite(f->j4)) {
        return TS_ERR_RANGE;
    }
    if ((f->flags & TS_ORBIT_F_SUN) && !pos_finite(f->mu_sun_km3s2)) {
        return TS_ERR_RANGE;
    }
    if ((f->flags & TS_ORBIT_F_MOON) && !pos_finite(f->mu_moon_km3s2)) {
        return TS_ERR_RANGE;
    }
    if ((f->flags & TS_ORBIT_F_DRAG) &&
        (!(f->drag_rho0_kgm3 >= 0.0) || !pos_finite(f->drag_scale_km) || !isfinite(f->drag_h0_km) ||
         !(f->drag_cda_m_m2kg >= 0.0) || !isfinite(f->w_earth_radps))) {
        return TS_ERR_RANGE;
    }
    return TS_OK;
}

static ts_status_t check_config(const ts_orbit_config_t *c)
{
    if (c->method != TS_ORBIT_RK4 && c->method != TS_ORBIT_DP54) {
        return TS_ERR_RANGE;
    }
    if (c->sundman != TS_ORBIT_SUNDMAN_1 && c->sundman != TS_ORBIT_SUNDMAN_3_2 &&
        c->sundman != TS_ORBIT_SUNDMAN_2) {
        return TS_ERR_RANGE;
    }
    if (!pos_finite(c->step_s) || c->max_steps_per_call == 0u || !(c->min_radius_km >= 0.0)) {
        return TS_ERR_RANGE;
    }
    if (c->method == TS_ORBIT_DP54 && !pos_finite(c->err_limit_km)) {
        return TS_ERR_RANGE;
    }
    if ((c->forces.flags & BODY_FLAGS) != 0u) {
        if (c->ephem == NULL) {
            return TS_ERR_ARG;
        }
        if (!pos_finite(c->body_update_s)) {
            return TS_ERR_RANGE;
        }
    }
    return check_forces(&c->forces);
}

void ts_orbit_reset(ts_orbit_state_t *s)
{
    (void)memset(s, 0, sizeof *s);
}

ts_status_t ts_orbit_init(ts_orbit_state_t *s, const ts_orbit_config_t *c)
{
    if (s == NULL || c == NULL) {
        return TS_ERR_ARG;
    }
    ts_orbit_reset(s);
    return check_config(c);
}

ts_status_t ts_orbit_check_state(const ts_orbit_config_t *c, const double r_eci_km[3],
                                 const double v_eci_kmps[3])
{
    if (!ts_v3_is_finite(r_eci_km) || !ts_v3_is_finite(v_eci_kmps)) {
        return TS_ERR_INVALID_INPUT;
    }
    const double rn = ts_v3_norm(r_eci_km);
    if (!(rn >= c->min_radius_km) || !(rn > 0.0)) {
        return TS_ERR_RANGE; /* under the surface */
    }
    const double energy = 0.5 * ts_v3_dot(v_eci_kmps, v_eci_kmps) - c->forces.mu_km3s2 / rn;
    if (!(energy < 0.0)) {
        return TS_ERR_RANGE; /* parabolic or hyperbolic */
    }
    return TS_OK;
}

ts_status_t ts_orbit_tc_decode(const ts_orbit_config_t *c, const uint8_t *data, size_t len,
                               ts_orbit_uplink_t *out)
{
    if (c == NULL || data == NULL || out == NULL || len != TS_ORBIT_UPLINK_LEN) {
        return TS_ERR_ARG;
    }
    ts_orbit_uplink_t u;
    u.t_us = ts_get_i64(data);
    for (size_t i = 0; i < 3u; i++) {
        u.r_eci_km[i] = ts_get_f64(data + 8u + 8u * i);
        u.v_eci_kmps[i] = ts_get_f64(data + 32u + 8u * i);
    }
    const ts_status_t st = ts_orbit_check_state(c, u.r_eci_km, u.v_eci_kmps);
    if (st == TS_OK) {
        *out = u;
    }
    return st;
}

static ts_orbit_rhs_t make_rhs(const ts_orbit_state_t *s, const ts_orbit_config_t *c)
{
    ts_orbit_rhs_t rhs = {&c->forces, &s->bodies, c->regularized, s->sundman_len_km, c->sundman};
    return rhs;
}

/* Node (t, r, v, a) from y and the cached derivative f0 (dy/ds when regularised). */
static void node_from_y(ts_orbit_state_t *s)
{
    const double g = s->work.f0[6];
    s->node.t_s = s->y[6];
    for (int i = 0; i < 3; i++) {
        s->node.r_km[i] = s->y[i];
        s->node.v_kmps[i] = s->y[3 + i];
        s->node.a_kms2[i] = s->work.f0[3 + i] / g;
    }
}

/* True pole of date in GCRF: the mean pole of date (IAU 1976 precession, P^T e_z) moved by the
 * nutation, whose 18.6-year term alone is 9.2" in obliquity: with the mean pole the onboard orbit
 * drifted 8 m in 2 h from an ERFA (IAU 2006/2000A) truth (issue 14). First-order CIP coordinates
 * in the mean-of-date frame, X = dpsi sin(eps), Y = deps (IERS Conventions 2010 s5.4.4), with the
 * four largest terms of the IAU 1980 series (Meeus, Astronomical Algorithms, ch. 22: 0.5"). The
 * pole moves 0.014"/day by precession and < 0.1"/hour by nutation: one value per table
 * (<= 600 s) is exact enough. */
static ts_status_t fill_pole(ts_orbit_bodies_t *b, ts_time_us_t t_us)
{
    ts_m3_t P;
    const ts_status_t st = ts_precession_mod_from_eci(t_us, &P);
    b->pole_valid = st == TS_OK;
    if (st != TS_OK) {
        return st;
    }
    const double T = ts_time_centuries_tt(t_us), as = TS_DEG2RAD / 3600.0;
    const double om = (125.04452 - 1934.136261 * T) * TS_DEG2RAD; /* Moon's node */
    const double ls = (280.4665 + 36000.7698 * T) * TS_DEG2RAD;   /* Sun's mean longitude */
    const double lm = (218.3165 + 481267.8813 * T) * TS_DEG2RAD;  /* Moon's mean longitude */
    const double dpsi =
        (-17.20 * sin(om) - 1.32 * sin(2.0 * ls) - 0.23 * sin(2.0 * lm) + 0.21 * sin(2.0 * om)) *
        as;
    const double deps =
        (9.20 * cos(om) + 0.57 * cos(2.0 * ls) + 0.10 * cos(2.0 * lm) - 0.09 * cos(2.0 * om)) * as;
    double p_mod[3] = {dpsi * sin(ts_obliquity_mean_rad(t_us)), deps, 1.0}, p_eci[3];
    (void)ts_v3_unit(p_mod, p_mod);
    ts_m3_tmul_v3(p_eci, &P, p_mod); /* r_eci = P^T r_mod */
    ts_v3_copy(b->pole_eci, p_eci);
    return TS_OK;
}

/* Keep the third-body table covering [t, t + dt_est]; a refill invalidates the cached f0. */
static ts_status_t ensure_bodies(ts_orbit_state_t *s, const ts_orbit_config_t *c, double dt_est)
{
    if (!(c->forces.flags & BODY_FLAGS)) {
        return TS_OK;
    }
    const double t = s->y[6];
    const ts_orbit_bodies_t *b = &s->bodies;
    if (b->valid && t >= b->t0_s && t + dt_est <= b->t1_s) {
        return TS_OK;
    }
    const double span = fmax(c->body_update_s, 1.5 * dt_est);
    ts_status_t st =
        ts_orbit_bodies_fill(&s->bodies, c->ephem, c->ephem_ctx, s->epoch_us, t, t + span);
    if (st == TS_OK && (c->forces.flags & TS_ORBIT_F_POLE_OF_DATE)) {
        st = fill_pole(&s->bodies, s->epoch_us + (ts_time_us_t)llround(t * 1e6));
    }
    if (st == TS_OK) {
        s->work.f0_valid = false;
    }
    return st;
}

/* One integration step of size h (time or fictitious time). A non-finite or sub-surface result
 * is undone (TS_ERR_INVALID_INPUT). */
/* dt/ds at the current node (1 in physical time). */
static double step_clock(const ts_orbit_state_t *s, const ts_orbit_config_t *c)
{
    return c->regularized ? ts_orbit_sundman_rate(c->sundman, ts_v3_norm(s->y) / s->sundman_len_km)
                          : 1.0;
}

static ts_status_t advance(ts_orbit_state_t *s, const ts_orbit_config_t *c, double h)
{
    ts_status_t st = ensure_bodies(s, c, h * step_clock(s, c));
    if (st != TS_OK) {
        return st;
    }
    if (!s->work.f0_valid) {
        const ts_orbit_rhs_t rhs = make_rhs(s, c);
        ts_orbit_rhs(&rhs, s->y, s->work.f0);
        s->work.f0_valid = true;
        node_from_y(s);
    }
    double y_old[TS_ORBIT_NY], f_old[TS_ORBIT_NY];
    (void)memcpy(y_old, s->y, sizeof y_old);
    (void)memcpy(f_old, s->work.f0, sizeof f_old);
    const ts_orbit_rhs_t rhs = make_rhs(s, c);
    double err_km = 0.0;
    if (c->method == TS_ORBIT_DP54) {
        err_km = ts_orbit_dp54_step(&rhs, s->y, h, &s->work);
    } else {
        ts_orbit_rk4_step(&rhs, s->y, h, &s->work);
    }
    bool ok = true;
    for (int n = 0; n < TS_ORBIT_NY; n++) {
        ok = ok && isfinite(s->y[n]) && isfinite(s->work.f0[n]);
    }
    if (!ok || !(ts_v3_norm(s->y) >= c->min_radius_km) || !(s->y[6] > y_old[6])) {
        (void)memcpy(s->y, y_old, sizeof y_old);
        (void)memcpy(s->work.f0, f_old, sizeof f_old);
        return TS_ERR_INVALID_INPUT;
    }
    s->prev = s->node;
    s->has_prev = true;
    node_from_y(s);
    s->steps++;
    s->err_est_km = err_km;
    s->err_est_max_km = fmax(s->err_est_max_km, err_km);
    if (c->method == TS_ORBIT_DP54 && err_km > c->err_limit_km) {
        s->monitor_trips++;
        return TS_ERR_LIMIT;
    }
    return TS_OK;
}

ts_status_t ts_orbit_set_state(ts_orbit_state_t *s, const ts_orbit_config_t *c,
                               const ts_orbit_uplink_t *u)
{
    if (s == NULL || c == NULL || u == NULL) {
        return TS_ERR_ARG;
    }
    const ts_status_t st = ts_orbit_check_state(c, u->r_eci_km, u->v_eci_kmps);
    if (st != TS_OK) {
        s->uplinks_refused++;
        return st;
    }
    s->epoch_us = u->t_us;
    for (int i = 0; i < 3; i++) {
        s->y[i] = u->r_eci_km[i];
        s->y[3 + i] = u->v_eci_kmps[i];
    }
    s->y[6] = 0.0;
    double ratio = 1.0;
    if (c->regularized && ts_orbit_sundman_s_per_t(&c->forces, u->r_eci_km, u->v_eci_kmps,
                                                   c->sundman, &ratio) != TS_OK) {
        ratio = 1.0; /* unbound by the zonal energy (not by two-body): only the clock rate is off */
    }
    s->sundman_len_km = ts_orbit_energy_sma_km(&c->forces, u->r_eci_km, u->v_eci_kmps);
    if (!(s->sundman_len_km > 0.0) || !isfinite(s->sundman_len_km)) {
        s->sundman_len_km = ts_orbit_sma_km(c->forces.mu_km3s2, u->r_eci_km, u->v_eci_kmps);
    }
    s->sundman_s_per_t = ratio;
    s->bodies.valid = false;
    s->work.f0_valid = false;
    s->has_state = true;
    s->has_prev = false;
    (void)memset(&s->node, 0, sizeof s->node);
    ts_v3_copy(s->node.r_km, u->r_eci_km);
    ts_v3_copy(s->node.v_kmps, u->v_eci_kmps);
    s->uplinks++;
    return TS_OK;
}

/* State at t_s in [prev, node] (or exactly the node). */
static ts_status_t output_at(const ts_orbit_state_t *s, double t_s, ts_orbit_output_t *out)
{
    if (t_s == s->node.t_s || !s->has_prev) {
        ts_v3_copy(out->r_eci_km, s->node.r_km);
        ts_v3_copy(out->v_eci_kmps, s->node.v_kmps);
        return TS_OK;
    }
    return ts_orbit_hermite(&s->prev, &s->node, t_s, out->r_eci_km, out->v_eci_kmps);
}

ts_status_t ts_orbit_step(ts_orbit_state_t *s, const ts_orbit_config_t *c, ts_time_us_t t_us,
                          const ts_orbit_input_t *in, ts_orbit_output_t *out)
{
    if (s == NULL || c == NULL || out == NULL) {
        return TS_ERR_ARG;
    }
    (void)memset(out, 0, sizeof *out);
    out->t_us = t_us;
    ts_status_t result = TS_OK;
    if (in != NULL && in->uplink_valid) {
        result = ts_orbit_set_state(s, c, &in->uplink);
    }
    if (!s->has_state) {
        return out->status = TS_ERR_STATE;
    }
    const double t_s = (double)(t_us - s->epoch_us) * 1e-6;
    const double t_min = s->has_prev ? s->prev.t_s : s->node.t_s;
    if (t_s < t_min) {
        return out->status = TS_ERR_TIME;
    }
    while (s->node.t_s < t_s && out->steps_this_call < c->max_steps_per_call) {
        const double h = c->regularized ? c->step_s * s->sundman_s_per_t : c->step_s;
        const ts_status_t st = advance(s, c, h);
        if (st != TS_ERR_LIMIT && st != TS_OK) {
            return out->status = st;
        }
        out->steps_this_call++;
        if (st == TS_ERR_LIMIT && result == TS_OK) {
            result = TS_ERR_LIMIT;
        }
    }
    out->err_est_km = s->err_est_km;
    if (s->node.t_s < t_s) {
        out->catching_up = true;
        return out->status = result;
    }
    /* idle call (no step needed): refresh the third-body table for the next step now, so that
     * no call pays for a step and an ephemeris refresh together (a failure is retried when the
     * step needs the table) */
    if (out->steps_this_call == 0u) {
        (void)ensure_bodies(s, c, c->step_s * step_clock(s, c));
    }
    const ts_status_t st = output_at(s, t_s, out);
    out->valid = (st == TS_OK);
    if (result == TS_OK) {
        result = st;
    }
    return out->status = result;
}

ts_status_t ts_orbit_propagate(ts_orbit_state_t *s, const ts_orbit_config_t *c,
                               const ts_orbit_uplink_t *u0, double duration_s, uint32_t n_steps,
                               double r_km[3], double v_kmps[3], uint32_t *steps_out,
                               double *err_max_km)
{
    if (s == NULL || c == NULL || u0 == NULL || r_km == NULL || v_kmps == NULL || n_steps == 0u ||
        !pos_finite(duration_s)) {
        return TS_ERR_ARG;
    }
    ts_status_t st = check_config(c);
    if (st == TS_OK) {
        st = ts_orbit_set_state(s, c, u0);
    }
    double h = duration_s / (double)n_steps;
    if (st == TS_OK && c->regularized) {
        st = ts_orbit_sundman_span(&c->forces, u0->r_eci_km, u0->v_eci_kmps, duration_s, c->sundman,
                                   &h);
    }
    if (st != TS_OK) {
        return st;
    }
    if (c->regularized) {
        h /= (double)n_steps;
    }
    ts_status_t result = TS_OK;
    const uint32_t steps0 = s->steps;
    /* n steps; regularised: more while the end time is not reached (perturbations change the
     * clock rate that the Kepler span assumed), except for a shortfall below 1e-3 of the last
     * step, which the Hermite polynomial bridges; an overshoot is interpolated back */
    const uint32_t n_max = n_steps + n_steps / 4u + 8u;
    for (uint32_t k = 0;; k++) {
        const double short_s = duration_s - s->node.t_s;
        const double last_s = s->has_prev ? s->node.t_s - s->prev.t_s : 0.0;
        bool done = k >= n_steps;
        if (c->regularized) {
            done = short_s <= 1e-3 * last_s && (done || short_s <= 0.0);
        }
        if (done) {
            break;
        }
        if (k >= n_max) {
            return TS_ERR_NOT_CONVERGED;
        }
        st = advance(s, c, h);
        if (st == TS_ERR_LIMIT) {
            result = TS_ERR_LIMIT;
        } else if (st != TS_OK) {
            return st;
        } else {
            /* no other case: nothing to do */
        }
    }
    if (steps_out != NULL) {
        *steps_out = s->steps - steps0;
    }
    if (err_max_km != NULL) {
        *err_max_km = s->err_est_max_km;
    }
    ts_orbit_output_t out;
    double t_end = duration_s;
    if (!c->regularized) {
        t_end = s->node.t_s; /* n h: the end time up to rounding */
    }
    st = output_at(s, t_end, &out);
    if (st != TS_OK) {
        return st;
    }
    ts_v3_copy(r_km, out.r_eci_km);
    ts_v3_copy(v_kmps, out.v_eci_kmps);
    return result;
}
