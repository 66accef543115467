/* Orbit propagation unit tests (issue 5). Expected values come from Basilisk's published RK4
 * regression vector, closed-form Kepler motion, hand-derived field values, or exact polynomial
 * identities; none is copied from the code under test. */
#include <math.h>
#include <string.h>
#include "topspin/ephem.h"
#include "topspin/exec.h"
#include "topspin/math.h"
#include "topspin/orbit.h"
#include "ts_test.h"

static ts_orbit_state_t g_s;

/* Classical elements -> r, v (perifocal frame rotated by R3(RAAN) R1(i) R3(argp)). */
static void coe_to_rv(double mu, double a, double e, double i, double raan, double argp, double f,
                      double r[3], double v[3])
{
    const double p = a * (1 - e * e), rn = p / (1 + e * cos(f)), k = sqrt(mu / p);
    const double rp[2] = {rn * cos(f), rn * sin(f)}, vp[2] = {-k * sin(f), k * (e + cos(f))};
    const double cO = cos(raan), sO = sin(raan), ci = cos(i), si = sin(i), cw = cos(argp),
                 sw = sin(argp);
    const double P[3] = {cO * cw - sO * sw * ci, sO * cw + cO * sw * ci, sw * si};
    const double Q[3] = {-cO * sw - sO * cw * ci, -sO * sw + cO * cw * ci, cw * si};
    for (int j = 0; j < 3; j++) {
        r[j] = rp[0] * P[j] + rp[1] * Q[j];
        v[j] = vp[0] * P[j] + vp[1] * Q[j];
    }
}

static double dist3(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                (a[2] - b[2]) * (a[2] - b[2]));
}

static void cfg_twobody(ts_orbit_config_t *c, ts_orbit_method_t m)
{
    ts_orbit_config_default(c);
    c->forces.flags = 0;
    c->method = m;
    c->err_limit_km = 1e9;
}

/* Basilisk scenarioBasicOrbit / test_orbitalMotion RK4 vector: mu = 3.986004415e14 m^3/s^2,
 * a = 7000 km, e = 1e-4, i = 33.3, RAAN = 48.2, argp = 347.8, f0 = 85.3 deg, 36 RK4 steps of
 * 120 s: r = (5879095.186201691, 3561495.655367985, -1319582.1703218794) m. */
static void test_basilisk_rk4_vector(void)
{
    ts_orbit_config_t c;
    cfg_twobody(&c, TS_ORBIT_RK4);
    c.forces.mu_km3s2 = 3.986004415e5;
    ts_orbit_uplink_t u = {0};
    coe_to_rv(c.forces.mu_km3s2, 7000.0, 1e-4, 33.3 * TS_DEG2RAD, 48.2 * TS_DEG2RAD,
              347.8 * TS_DEG2RAD, 85.3 * TS_DEG2RAD, u.r_eci_km, u.v_eci_kmps);
    double r[3], v[3];
    uint32_t steps = 0;
    CU_ASSERT_EQUAL(ts_orbit_propagate(&g_s, &c, &u, 36 * 120.0, 36, r, v, &steps, NULL), TS_OK);
    CU_ASSERT_EQUAL(steps, 36);
    const double ref_m[3] = {5879095.186201691, 3561495.655367985, -1319582.1703218794};
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(r[i] * 1e3, ref_m[i], 1e-3);
}

/* Hand values from U = mu/r (1 - J2 (Re/r)^2 P2(z/r)): equator |a| = mu/r^2 (1 + 3/2 J2 q^2),
 * pole |a| = mu/r^2 (1 - 3 J2 q^2). */
static void test_j2_hand_values(void)
{
    ts_orbit_forces_t f;
    ts_orbit_forces_default(&f, TS_ORBIT_F_J2);
    const double rn = 7000.0, q = f.re_km / rn, g0 = f.mu_km3s2 / (rn * rn);
    const double req[3] = {rn, 0, 0}, rpole[3] = {0, 0, rn}, v[3] = {0};
    double a[3];
    ts_orbit_accel(&f, NULL, 0.0, req, v, a);
    TS_ASSERT_NEAR(a[0], -g0 * (1 + 1.5 * f.j2 * q * q), 1e-16);
    TS_ASSERT_NEAR(a[1], 0.0, 1e-20);
    TS_ASSERT_NEAR(a[2], 0.0, 1e-20);
    ts_orbit_accel(&f, NULL, 0.0, rpole, v, a);
    TS_ASSERT_NEAR(a[2], -g0 * (1 - 3 * f.j2 * q * q), 1e-16);
}

/* Every zonal acceleration equals the numerical gradient of the Legendre-series potential. */
static void test_zonal_gradient(void)
{
    const uint32_t sets[] = {TS_ORBIT_F_J2, TS_ORBIT_F_J3, TS_ORBIT_F_J4,
                             TS_ORBIT_F_J2 | TS_ORBIT_F_J3 | TS_ORBIT_F_J4};
    const double pts[3][3] = {
        {6800.0, 1200.0, 2500.0}, {-3000.0, 4000.0, -5500.0}, {100.0, -200.0, 7100.0}};
    const double v[3] = {0};
    for (size_t k = 0; k < 4; k++) {
        ts_orbit_forces_t f, f0;
        ts_orbit_forces_default(&f, sets[k]);
        ts_orbit_forces_default(&f0, 0);
        for (int p = 0; p < 3; p++) {
            double a[3], a0[3];
            ts_orbit_accel(&f, NULL, 0.0, pts[p], v, a);
            ts_orbit_accel(&f0, NULL, 0.0, pts[p], v, a0);
            for (int i = 0; i < 3; i++) {
                double rp[3], rm[3];
                memcpy(rp, pts[p], sizeof rp);
                memcpy(rm, pts[p], sizeof rm);
                const double dx = 1e-2;
                rp[i] += dx;
                rm[i] -= dx;
                /* perturbation only (the central term dominates the FD rounding) */
                const double g = (ts_orbit_potential(&f, rp) - ts_orbit_potential(&f0, rp) -
                                  ts_orbit_potential(&f, rm) + ts_orbit_potential(&f0, rm)) /
                                 (2 * dx);
                TS_ASSERT_NEAR(a[i] - a0[i], g, 1e-11 + 1e-6 * fabs(g));
            }
        }
    }
}

static ts_status_t fixed_bodies(void *ctx, ts_time_us_t t_us, double rs[3], double rm[3])
{
    (void)ctx;
    (void)t_us;
    const double s[3] = {1.496e8, 0.0, 0.0}, m[3] = {0.0, 384400.0, 0.0};
    memcpy(rs, s, sizeof s);
    memcpy(rm, m, sizeof m);
    return TS_OK;
}

/* Third body: zero at the geocentre; on the Sun line the tide is 2 mu r / d^3 (1 + O(r/d)). */
/* Zonals about a tilted pole (TS_ORBIT_F_POLE_OF_DATE): the same as rotating the position into
 * the mean-of-date frame, taking the z-axis forms there and rotating the acceleration back. */
static void test_zonal_pole_of_date(void)
{
    ts_m3_t P;
    CU_ASSERT_EQUAL_FATAL(ts_precession_mod_from_eci(INT64_C(848491200000000), &P), TS_OK);
    ts_orbit_forces_t fz, fp;
    const uint32_t zon = TS_ORBIT_F_J2 | TS_ORBIT_F_J3 | TS_ORBIT_F_J4;
    ts_orbit_forces_default(&fz, zon);
    ts_orbit_forces_default(&fp, zon | TS_ORBIT_F_POLE_OF_DATE);
    ts_orbit_bodies_t b;
    memset(&b, 0, sizeof b);
    for (int i = 0; i < 3; i++)
        b.pole_eci[i] = P.m[2][i];
    b.pole_valid = true;
    const double rs[3][3] = {
        {6878.0, 120.0, -35.0}, {-1200.0, 4500.0, 5300.0}, {3000.0, -2000.0, -6100.0}};
    const double v[3] = {0.0, 7.6, 0.0};
    for (int k = 0; k < 3; k++) {
        double r_mod[3], a_mod[3], a_ref[3], a[3];
        ts_m3_mul_v3(r_mod, &P, rs[k]);
        ts_orbit_accel(&fz, NULL, 0.0, r_mod, v, a_mod);
        ts_m3_tmul_v3(a_ref, &P, a_mod);
        ts_orbit_accel(&fp, &b, 0.0, rs[k], v, a);
        for (int i = 0; i < 3; i++)
            TS_ASSERT_NEAR(a[i], a_ref[i], 1e-17); /* |a| ~ 8e-3 km/s^2: 1e-15 relative */
        /* and the tilt matters: the J2000-axis field is off by ~J2 x 0.36 deg */
        double a_j2000[3];
        ts_orbit_accel(&fz, NULL, 0.0, rs[k], v, a_j2000);
        CU_ASSERT_TRUE(fabs(a_j2000[0] - a[0]) + fabs(a_j2000[1] - a[1]) + fabs(a_j2000[2] - a[2]) >
                       1e-9);
    }
    /* without a pole in the table the flag falls back to the z axis */
    b.pole_valid = false;
    double a0[3], a1[3];
    ts_orbit_accel(&fp, &b, 0.0, rs[1], v, a0);
    ts_orbit_accel(&fz, NULL, 0.0, rs[1], v, a1);
    for (int i = 0; i < 3; i++)
        CU_ASSERT_EQUAL(a0[i], a1[i]);
}

static void test_third_body_tide(void)
{
    ts_orbit_forces_t f;
    ts_orbit_forces_default(&f, TS_ORBIT_F_SUN);
    ts_orbit_bodies_t b;
    CU_ASSERT_EQUAL(ts_orbit_bodies_fill(&b, fixed_bodies, NULL, 0, 0.0, 600.0), TS_OK);
    const double r[3] = {7000.0, 0, 0}, v[3] = {0};
    double a[3], a0[3];
    ts_orbit_accel(&f, &b, 100.0, r, v, a);
    f.flags = 0;
    ts_orbit_accel(&f, &b, 100.0, r, v, a0);
    const double d = 1.496e8, tide = 2 * f.mu_sun_km3s2 * 7000.0 / (d * d * d);
    TS_ASSERT_NEAR(a[0] - a0[0], tide, tide * 1e-4);
    TS_ASSERT_NEAR(a[1] - a0[1], 0.0, 1e-20);
    /* Moon across (perpendicular): the tide compresses, -mu r / d^3 */
    f.flags = TS_ORBIT_F_MOON;
    CU_ASSERT_EQUAL(ts_orbit_bodies_fill(&b, fixed_bodies, NULL, 0, 0.0, 600.0), TS_OK);
    ts_orbit_accel(&f, &b, 100.0, r, v, a);
    const double dm = 384400.0, tm = f.mu_moon_km3s2 * 7000.0 / (dm * dm * dm);
    TS_ASSERT_NEAR(a[0] - a0[0], -tm, tm * 2e-2);
}

/* Drag: opposite the air-relative velocity, |a| = 1/2 CdA/m rho v^2 (hand value). */
static void test_drag(void)
{
    ts_orbit_forces_t f;
    ts_orbit_forces_default(&f, TS_ORBIT_F_DRAG);
    const double rn = f.re_km + f.drag_h0_km, r[3] = {rn, 0, 0}, v[3] = {0, 7.6, 0};
    double a[3], a0[3];
    ts_orbit_accel(&f, NULL, 0.0, r, v, a);
    f.flags = 0;
    ts_orbit_accel(&f, NULL, 0.0, r, v, a0);
    const double vrel = 7.6 - f.w_earth_radps * rn;
    const double expect = -0.5 * f.drag_cda_m_m2kg * f.drag_rho0_kgm3 * vrel * vrel * 1e3;
    TS_ASSERT_NEAR(a[1] - a0[1], expect, fabs(expect) * 1e-12);
    TS_ASSERT_NEAR(a[0] - a0[0], 0.0, 1e-25);
}

/* Circular two-body orbit in the xy plane: the exact solution is a uniform rotation. */
static double circular_error(ts_orbit_method_t m, uint32_t n_per_rev, bool reg)
{
    ts_orbit_config_t c;
    cfg_twobody(&c, m);
    c.regularized = reg;
    const double rn = 7000.0, vn = sqrt(c.forces.mu_km3s2 / rn);
    const double period = TS_TWO_PI * rn / vn, dur = 0.3 * period;
    ts_orbit_uplink_t u = {0, {rn, 0, 0}, {0, vn, 0}};
    double r[3], v[3];
    (void)ts_orbit_propagate(&g_s, &c, &u, dur, (uint32_t)(0.3 * n_per_rev), r, v, NULL, NULL);
    const double th = TS_TWO_PI * 0.3, ref[3] = {rn * cos(th), rn * sin(th), 0};
    return dist3(r, ref);
}

static double observed_order(ts_orbit_method_t m, bool reg)
{
    return log2(circular_error(m, 100, reg) / circular_error(m, 200, reg));
}

/* Halving the step divides the error by 2^p: p = 4 for RK4 (also with the Sundman clock, whose
 * equations differ from the physical-time ones even on a circle), p = 5 for DP5(4). */
static void test_convergence_order(void)
{
    const double p_rk4 = observed_order(TS_ORBIT_RK4, false);
    const double p_dp5 = observed_order(TS_ORBIT_DP54, false);
    const double p_reg = observed_order(TS_ORBIT_RK4, true);
    CU_ASSERT(p_rk4 > 3.8 && p_rk4 < 4.2);
    CU_ASSERT(p_dp5 > 4.7 && p_dp5 < 5.5);
    CU_ASSERT(p_reg > 3.8 && p_reg < 4.2);
    CU_ASSERT(circular_error(TS_ORBIT_DP54, 100, false) <
              circular_error(TS_ORBIT_RK4, 100, false) / 10.0);
}

/* DP5(4) monitor: the embedded estimate tracks the true one-step error of the 4th-order
 * solution; a limit below it raises TS_ERR_LIMIT with the result still produced. */
static void test_dp54_monitor(void)
{
    ts_orbit_config_t c;
    cfg_twobody(&c, TS_ORBIT_DP54);
    const double rn = 7000.0, vn = sqrt(c.forces.mu_km3s2 / rn), w = vn / rn;
    ts_orbit_uplink_t u = {0, {rn, 0, 0}, {0, vn, 0}};
    double r[3], v[3], err_max = 0.0;
    CU_ASSERT_EQUAL(ts_orbit_propagate(&g_s, &c, &u, 120.0, 1, r, v, NULL, &err_max), TS_OK);
    const double ref[3] = {rn * cos(w * 120), rn * sin(w * 120), 0};
    const double e5 = dist3(r, ref);
    /* the 5th-order error is much smaller than the estimate, which is the 4th-order error */
    CU_ASSERT(err_max > 3.0 * e5);
    CU_ASSERT(err_max > 1e-7 && err_max < 1e-3);
    c.err_limit_km = err_max / 2;
    CU_ASSERT_EQUAL(ts_orbit_propagate(&g_s, &c, &u, 120.0, 1, r, v, NULL, NULL), TS_ERR_LIMIT);
    TS_ASSERT_NEAR(dist3(r, ref), e5, 1e-12);
    CU_ASSERT_EQUAL(g_s.monitor_trips, 1);
}

/* Hermite quintic: exact on a quintic trajectory. */
static void test_hermite_exact_quintic(void)
{
    const double c5[6] = {1.0, -2.0, 0.5, 0.25, -0.125, 0.0625}; /* x(t) = sum c_k t^k */
    ts_orbit_node_t n[2];
    const double ts[2] = {1.0, 3.0};
    for (int k = 0; k < 2; k++) {
        const double t = ts[k];
        double x = 0, dx = 0, ddx = 0;
        for (int j = 0; j < 6; j++) {
            x += c5[j] * pow(t, j);
            dx += j ? j * c5[j] * pow(t, j - 1) : 0;
            ddx += j > 1 ? j * (j - 1) * c5[j] * pow(t, j - 2) : 0;
        }
        n[k].t_s = t;
        for (int i = 0; i < 3; i++) {
            n[k].r_km[i] = x * (i + 1);
            n[k].v_kmps[i] = dx * (i + 1);
            n[k].a_kms2[i] = ddx * (i + 1);
        }
    }
    const double t = 2.3;
    double x = 0, dx = 0, r[3], v[3];
    for (int j = 0; j < 6; j++) {
        x += c5[j] * pow(t, j);
        dx += j ? j * c5[j] * pow(t, j - 1) : 0;
    }
    CU_ASSERT_EQUAL(ts_orbit_hermite(&n[0], &n[1], t, r, v), TS_OK);
    for (int i = 0; i < 3; i++) {
        TS_ASSERT_NEAR(r[i], x * (i + 1), 1e-12);
        TS_ASSERT_NEAR(v[i], dx * (i + 1), 1e-12);
    }
    CU_ASSERT_EQUAL(ts_orbit_hermite(&n[0], &n[0], t, r, v), TS_ERR_ARG);
}

/* Uplink validation and telecommand decoding. */
static void put_uplink(uint8_t *d, ts_time_us_t t, const double r[3], const double v[3])
{
    size_t o = ts_put_i64(d, t);
    for (int i = 0; i < 3; i++)
        o += ts_put_f64(d + o, r[i]);
    for (int i = 0; i < 3; i++)
        o += ts_put_f64(d + o, v[i]);
    CU_ASSERT_EQUAL(o, TS_ORBIT_UPLINK_LEN);
}

static void test_uplink_validation(void)
{
    ts_orbit_config_t c;
    ts_orbit_config_default(&c);
    CU_ASSERT_EQUAL(ts_orbit_init(&g_s, &c), TS_OK);
    const double r[3] = {7000, 0, 0}, v[3] = {0, 7.5, 0};
    const double r_low[3] = {6300, 0, 0}, v_hyp[3] = {0, 10.8, 0}; /* v_esc(7000) = 10.67 */
    const double r_nan[3] = {7000, NAN, 0};
    uint8_t d[TS_ORBIT_UPLINK_LEN];
    ts_orbit_uplink_t u;
    put_uplink(d, 123456789, r, v);
    CU_ASSERT_EQUAL(ts_orbit_tc_decode(&c, d, sizeof d, &u), TS_OK);
    CU_ASSERT_EQUAL(u.t_us, 123456789);
    TS_ASSERT_NEAR(u.v_eci_kmps[1], 7.5, 0);
    CU_ASSERT_EQUAL(ts_orbit_tc_decode(&c, d, sizeof d - 1, &u), TS_ERR_ARG);
    put_uplink(d, 5, r_low, v);
    CU_ASSERT_EQUAL(ts_orbit_tc_decode(&c, d, sizeof d, &u), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(u.t_us, 123456789); /* untouched */
    put_uplink(d, 5, r, v_hyp);
    CU_ASSERT_EQUAL(ts_orbit_tc_decode(&c, d, sizeof d, &u), TS_ERR_RANGE);
    put_uplink(d, 5, r_nan, v);
    CU_ASSERT_EQUAL(ts_orbit_tc_decode(&c, d, sizeof d, &u), TS_ERR_INVALID_INPUT);

    /* a refused uplink through the step keeps the previous state and reports the refusal */
    ts_orbit_input_t in = {true, {0, {7000, 0, 0}, {0, 7.5, 0}}};
    ts_orbit_output_t out;
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 0, &in, &out), TS_OK);
    CU_ASSERT(out.valid);
    in.uplink.r_eci_km[0] = 6000.0;
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 20000000, &in, &out), TS_ERR_RANGE);
    CU_ASSERT(out.valid);
    CU_ASSERT(out.r_eci_km[0] > 6990.0 && out.r_eci_km[1] > 140.0); /* propagated old state */
    CU_ASSERT_EQUAL(g_s.uplinks, 1);
    CU_ASSERT_EQUAL(g_s.uplinks_refused, 1);
    for (int i = 0; i < 3; i++)
        CU_ASSERT(isfinite(out.r_eci_km[i]) && isfinite(out.v_eci_kmps[i]));
}

static void test_step_time_rules(void)
{
    ts_orbit_config_t c;
    ts_orbit_config_default(&c);
    ts_orbit_output_t out;
    CU_ASSERT_EQUAL(ts_orbit_init(&g_s, &c), TS_OK);
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 0, NULL, &out), TS_ERR_STATE);
    CU_ASSERT(!out.valid);
    ts_orbit_input_t in = {true, {1000000, {7000, 0, 0}, {0, 7.5, 0}}};
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 1000000, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 999999, NULL, &out), TS_ERR_TIME);
    CU_ASSERT(!out.valid);
    ts_orbit_config_t bad = c;
    bad.step_s = 0.0;
    CU_ASSERT_EQUAL(ts_orbit_init(&g_s, &bad), TS_ERR_RANGE);
    bad = c;
    bad.ephem = NULL;
    CU_ASSERT_EQUAL(ts_orbit_init(&g_s, &bad), TS_ERR_ARG);
    bad = c;
    bad.forces.mu_km3s2 = NAN;
    CU_ASSERT_EQUAL(ts_orbit_init(&g_s, &bad), TS_ERR_RANGE);
}

/* Frame spreading: 8 steps per call at most; the frame-by-frame run ends where a one-shot run
 * over the same nodes does, and outputs between nodes follow the Kepler circle closely. */
static void test_frame_spread(void)
{
    ts_orbit_config_t c;
    ts_orbit_config_default(&c);
    c.forces.flags = TS_ORBIT_F_J2;
    c.max_steps_per_call = 3;
    CU_ASSERT_EQUAL(ts_orbit_init(&g_s, &c), TS_OK);
    ts_orbit_input_t in = {true, {0, {7000, 0, 0}, {0, 0, 0}}};
    in.uplink.v_eci_kmps[1] = sqrt(c.forces.mu_km3s2 / 7000.0);
    ts_orbit_output_t out;
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 0, &in, &out), TS_OK);
    int calls = 0;
    do {
        CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 100 * TS_US_PER_S, NULL, &out), TS_OK);
        CU_ASSERT(out.steps_this_call <= 3);
        calls++;
    } while (out.catching_up && calls < 10);
    CU_ASSERT_EQUAL(calls, 4); /* 10 steps: 3 + 3 + 3 + 1 */
    CU_ASSERT(out.valid);
    double r[3], v[3];
    static ts_orbit_state_t s2;
    CU_ASSERT_EQUAL(ts_orbit_propagate(&s2, &c, &in.uplink, 100.0, 10, r, v, NULL, NULL), TS_OK);
    TS_ASSERT_NEAR(dist3(r, out.r_eci_km), 0.0, 1e-9);
    TS_ASSERT_NEAR(dist3(v, out.v_eci_kmps), 0.0, 1e-12);
    /* 1 Hz outputs between 10 s nodes: < 1 mm and < 3 um/s from a 1 s-step reference */
    ts_orbit_config_t cf = c;
    cf.step_s = 1.0;
    cf.max_steps_per_call = 200;
    static ts_orbit_state_t s3;
    CU_ASSERT_EQUAL(ts_orbit_init(&s3, &cf), TS_OK);
    ts_orbit_output_t o3;
    CU_ASSERT_EQUAL(ts_orbit_step(&s3, &cf, 0, &in, &o3), TS_OK);
    for (int k = 101; k <= 137; k++) {
        CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, k * TS_US_PER_S, NULL, &out), TS_OK);
        CU_ASSERT_EQUAL(ts_orbit_step(&s3, &cf, k * TS_US_PER_S, NULL, &o3), TS_OK);
        TS_ASSERT_NEAR(dist3(out.r_eci_km, o3.r_eci_km), 0.0, 1e-6);
        TS_ASSERT_NEAR(dist3(out.v_eci_kmps, o3.v_eci_kmps), 0.0, 3e-9); /* O(h^5) */
    }
}

/* J2-only invariants over 10 LEO revolutions at 10 s RK4: energy with the J2 potential and the
 * z angular momentum, relative 1e-9. */
static void test_j2_invariants(void)
{
    ts_orbit_config_t c;
    ts_orbit_config_default(&c);
    c.forces.flags = TS_ORBIT_F_J2;
    ts_orbit_uplink_t u = {0};
    coe_to_rv(c.forces.mu_km3s2, 7128.137, 0.001, 25 * TS_DEG2RAD, 0.3, 0.5, 0.0, u.r_eci_km,
              u.v_eci_kmps);
    const double period = TS_TWO_PI * sqrt(pow(7128.137, 3) / c.forces.mu_km3s2);
    const uint32_t n = (uint32_t)(10 * period / 10.0);
    double r[3], v[3];
    CU_ASSERT_EQUAL(ts_orbit_propagate(&g_s, &c, &u, n * 10.0, n, r, v, NULL, NULL), TS_OK);
    const double e0 = ts_orbit_energy(&c.forces, u.r_eci_km, u.v_eci_kmps);
    const double e1 = ts_orbit_energy(&c.forces, r, v);
    const double hz0 = u.r_eci_km[0] * u.v_eci_kmps[1] - u.r_eci_km[1] * u.v_eci_kmps[0];
    const double hz1 = r[0] * v[1] - r[1] * v[0];
    TS_ASSERT_NEAR((e1 - e0) / e0, 0.0, 1e-9);
    TS_ASSERT_NEAR((hz1 - hz0) / hz0, 0.0, 1e-9);
}

/* Sundman: a full period spans exactly one period of fictitious time, and 2000 DP5(4) steps
 * close a 500 x 200,000 km Kepler orbit (e = 0.935) on itself to < 100 m. */
static void test_regularized_tail(void)
{
    ts_orbit_config_t c;
    cfg_twobody(&c, TS_ORBIT_DP54);
    c.regularized = true;
    const double rp = TS_ORBIT_RE_KM + 500, ra = TS_ORBIT_RE_KM + 200000, a = (rp + ra) / 2;
    const double period = TS_TWO_PI * sqrt(a * a * a / c.forces.mu_km3s2);
    ts_orbit_uplink_t u = {0, {rp, 0, 0}, {0, sqrt(c.forces.mu_km3s2 * (2 / rp - 1 / a)), 0}};
    double ds = 0;
    CU_ASSERT_EQUAL(
        ts_orbit_sundman_span(&c.forces, u.r_eci_km, u.v_eci_kmps, period, TS_ORBIT_SUNDMAN_1, &ds),
        TS_OK);
    TS_ASSERT_NEAR(ds, period, 1e-6 * period);
    /* p = 2: (1/n) int (1 - e cos E)^-1 dE = T / sqrt(1 - e^2) per revolution (closed form); the
     * quadrature of a partial revolution adds up: span(0.3 T) + span(0.7 T from there) = span(T) */
    const double e = (ra - rp) / (ra + rp);
    CU_ASSERT_EQUAL(
        ts_orbit_sundman_span(&c.forces, u.r_eci_km, u.v_eci_kmps, period, TS_ORBIT_SUNDMAN_2, &ds),
        TS_OK);
    TS_ASSERT_NEAR(ds, period / sqrt(1 - e * e), 1e-9 * period);
    double d1 = 0, d2 = 0, d3 = 0;
    (void)ts_orbit_sundman_span(&c.forces, u.r_eci_km, u.v_eci_kmps, 2.3 * period,
                                TS_ORBIT_SUNDMAN_3_2, &d1);
    (void)ts_orbit_sundman_span(&c.forces, u.r_eci_km, u.v_eci_kmps, 0.3 * period,
                                TS_ORBIT_SUNDMAN_3_2, &d2);
    (void)ts_orbit_sundman_span(&c.forces, u.r_eci_km, u.v_eci_kmps, period, TS_ORBIT_SUNDMAN_3_2,
                                &d3);
    TS_ASSERT_NEAR(d1, 2 * d3 + d2, 1e-6 * d1);
    CU_ASSERT(d3 > period && d3 < period / sqrt(1 - e * e)); /* between p = 1 and p = 2 */
    double r[3], v[3];
    uint32_t steps = 0;
    CU_ASSERT_EQUAL(ts_orbit_propagate(&g_s, &c, &u, period, 2000, r, v, &steps, NULL), TS_OK);
    CU_ASSERT(steps <= 2000);
    CU_ASSERT(dist3(r, u.r_eci_km) < 0.1);
    CU_ASSERT(dist3(v, u.v_eci_kmps) < 1e-4);
    /* with a 30 x J2 the Kepler clock estimate (energy semi-major axis) is off, slow for an
     * equatorial perigee and fast for a polar orbit with its perigee at 60 deg latitude, so more
     * or fewer steps reach the end time (both landing paths): the end state must still be the
     * one at the requested time (40,000 physical-time steps) */
    c.forces.flags = TS_ORBIT_F_J2;
    c.forces.j2 = 30 * TS_ORBIT_J2;
    for (int k = 0; k < 2; k++) {
        const double lat = k ? 60.0 * TS_DEG2RAD : 0.0, vp = u.v_eci_kmps[1];
        ts_orbit_uplink_t ui = {0, {rp * cos(lat), 0, rp * sin(lat)}, {0, vp, 0}};
        c.regularized = true;
        CU_ASSERT_EQUAL(ts_orbit_propagate(&g_s, &c, &ui, period, 2000, r, v, &steps, NULL), TS_OK);
        CU_ASSERT(k ? steps < 2000 : steps > 2000);
        double r_ref[3], v_ref[3];
        c.regularized = false;
        CU_ASSERT_EQUAL(ts_orbit_propagate(&g_s, &c, &ui, period, 40000, r_ref, v_ref, NULL, NULL),
                        TS_OK);
        CU_ASSERT(dist3(r, r_ref) < 0.01);
    }
    c.forces.j2 = TS_ORBIT_J2;
    c.forces.flags = 0;
    /* the same step count in physical time fails by kilometres: the mode matters */
    CU_ASSERT_EQUAL(ts_orbit_propagate(&g_s, &c, &u, period, 2000, r, v, NULL, NULL), TS_OK);
    CU_ASSERT(dist3(r, u.r_eci_km) > 1.0);
}

/* The mean provider: Sun at ~1 AU in the ecliptic (declination within +/- 23.44 deg), Moon at
 * 384,400 km; AA value at J2000.0: apparent longitude 280.46 + 1.915 sin(357.528) ... */
static void test_mean_bodies(void)
{
    double rs[3], rm[3];
    CU_ASSERT_EQUAL(ts_orbit_bodies_mean(NULL, 0, rs, rm), TS_OK);
    const double lam =
        (280.460 + 1.915 * sin(357.528 * TS_DEG2RAD) + 0.020 * sin(2 * 357.528 * TS_DEG2RAD)) *
        TS_DEG2RAD;
    const double ra = atan2(rs[1], rs[0]);
    TS_ASSERT_NEAR(ra, atan2(cos(23.4392911 * TS_DEG2RAD) * sin(lam), cos(lam)), 1e-12);
    TS_ASSERT_NEAR(ts_v3_norm(rm), 384400.0, 1e-6);
    TS_ASSERT_NEAR(ts_v3_norm(rs) / 149597870.7, 0.9833, 2e-4); /* early January: perihelion */
}

/* Third-body table against its provider inside a 600 s interval: exact at the ends; the Sun's
 * chord sags < 0.3 km (a^2 T^2/8 with a = 5.9e-6 km/s^2), the Moon with its Kepler curvature
 * term stays < 5 m (the plain chord would sag 0.12 km). */
static void test_bodies_table(void)
{
    ts_orbit_bodies_t b;
    const ts_time_us_t ep = INT64_C(820497600000000);
    CU_ASSERT_EQUAL(ts_orbit_bodies_fill(&b, ts_orbit_bodies_mean, NULL, ep, 100.0, 700.0), TS_OK);
    double es_max = 0, em_max = 0, es_end = 0, em_end = 0;
    for (int k = 0; k <= 12; k++) {
        const double t = 100.0 + 50.0 * k;
        double rs[3], rm[3], ts_[3], tm[3];
        ts_orbit_bodies_at(&b, t, rs, rm);
        (void)ts_orbit_bodies_mean(NULL, ep + (ts_time_us_t)(t * 1e6), ts_, tm);
        es_max = fmax(es_max, dist3(rs, ts_));
        em_max = fmax(em_max, dist3(rm, tm));
        if (k == 0 || k == 12) {
            es_end = fmax(es_end, dist3(rs, ts_));
            em_end = fmax(em_end, dist3(rm, tm));
        }
    }
    CU_ASSERT(es_end < 1e-6 && em_end < 1e-6);
    CU_ASSERT(es_max < 0.3 && es_max > 0.1);
    CU_ASSERT(em_max < 5e-3);
    CU_ASSERT_EQUAL(ts_orbit_bodies_fill(&b, NULL, NULL, ep, 0.0, 600.0), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_orbit_bodies_fill(&b, ts_orbit_bodies_mean, NULL, ep, 10.0, 10.0),
                    TS_ERR_ARG);
}

/* The flight provider is ephem.h: Sun within 1 deg and Moon within 10 deg of the mean model
 * (which ignores precession since J2000, the Moon's eccentricity and its perturbations), at
 * the right distances. */
static void test_onboard_provider(void)
{
    const ts_time_us_t t = INT64_C(820540800000000);
    double rs[3], rm[3], ms[3], mm[3];
    CU_ASSERT_EQUAL(ts_orbit_bodies_onboard(NULL, t, rs, rm), TS_OK);
    CU_ASSERT_EQUAL(ts_orbit_bodies_mean(NULL, t, ms, mm), TS_OK);
    CU_ASSERT(ts_v3_angle(rs, ms) < 1.0 * TS_DEG2RAD);
    CU_ASSERT(ts_v3_angle(rm, mm) < 10.0 * TS_DEG2RAD);
    TS_ASSERT_NEAR(ts_v3_norm(rs) / ts_v3_norm(ms), 1.0, 1e-3);
    CU_ASSERT(ts_v3_norm(rm) > 356000.0 && ts_v3_norm(rm) < 407000.0);
    ts_orbit_config_t c;
    ts_orbit_config_default(&c);
    CU_ASSERT(c.ephem == ts_orbit_bodies_onboard);
    /* a null output is refused (the series' TS_ERR_ARG was dropped: TS_OK with nothing written) */
    CU_ASSERT_EQUAL(ts_orbit_bodies_onboard(NULL, t, NULL, rm), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_orbit_bodies_onboard(NULL, t, rs, NULL), TS_ERR_ARG);
    /* 2110 (outside 1950-2050): still written and used; Sun 1 AU within 2 % */
    const ts_time_us_t t2110 = t + INT64_C(84) * 365 * 86400 * 1000000;
    double rs2[3] = {0}, rm2[3] = {0};
    CU_ASSERT_EQUAL(ts_orbit_bodies_onboard(NULL, t2110, rs2, rm2), TS_OK);
    CU_ASSERT(fabs(ts_v3_norm(rs2) / 1.495978707e8 - 1.0) < 0.02);
    CU_ASSERT(ts_v3_norm(rm2) > 356000.0 && ts_v3_norm(rm2) < 407000.0);
}

static int g_fail_after;
static ts_status_t flaky_bodies(void *ctx, ts_time_us_t t_us, double rs[3], double rm[3])
{
    (void)ctx;
    if (g_fail_after-- <= 0) {
        rs[0] = NAN;
        return g_fail_after < -4 ? TS_ERR_RANGE : TS_OK; /* first NaN output, then an error */
    }
    return ts_orbit_bodies_mean(NULL, t_us, rs, rm);
}

/* A failing ephemeris: the step reports it (TS_ERR_INVALID_INPUT for NaN output, the provider's
 * own status otherwise), no step is taken, the state stays finite and unchanged; the DP5(4)
 * monitor trips through ts_orbit_step with the result still produced. */
static void test_bad_ephemeris_and_monitor(void)
{
    ts_orbit_config_t c;
    ts_orbit_config_default(&c);
    c.ephem = flaky_bodies;
    c.max_steps_per_call = 100;
    g_fail_after = 2; /* one good table (two calls, covering [0, 600] s), then bad */
    CU_ASSERT_EQUAL(ts_orbit_init(&g_s, &c), TS_OK);
    ts_orbit_input_t in = {true, {0, {7000, 0, 0}, {0, 7.546, 0}}};
    ts_orbit_output_t out;
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 0, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 600 * TS_US_PER_S, NULL, &out), TS_OK);
    CU_ASSERT(out.valid);
    const ts_orbit_node_t before = g_s.node;
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 700 * TS_US_PER_S, NULL, &out), TS_ERR_INVALID_INPUT);
    CU_ASSERT(!out.valid);
    CU_ASSERT_EQUAL(memcmp(&before, &g_s.node, sizeof before), 0);
    for (int k = 0; k < 4; k++)
        (void)ts_orbit_step(&g_s, &c, 700 * TS_US_PER_S, NULL, &out);
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 700 * TS_US_PER_S, NULL, &out), TS_ERR_RANGE);
    CU_ASSERT(ts_v3_is_finite(g_s.node.r_km) && ts_v3_is_finite(g_s.node.v_kmps));
    CU_ASSERT_EQUAL(memcmp(&before, &g_s.node, sizeof before), 0);

    ts_orbit_config_default(&c);
    c.forces.flags = TS_ORBIT_F_J2;
    c.method = TS_ORBIT_DP54;
    c.step_s = 120.0;
    c.err_limit_km = 1e-6;
    CU_ASSERT_EQUAL(ts_orbit_init(&g_s, &c), TS_OK);
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 0, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 60 * TS_US_PER_S, NULL, &out), TS_ERR_LIMIT);
    CU_ASSERT(out.valid && out.err_est_km > 1e-6);
    CU_ASSERT_EQUAL(g_s.monitor_trips, 1);
}

/* Regularised onboard stepping: step_s is the mean time step (p = 3/2 here, whose s-period is
 * not the period), so one Tail revolution takes ~T/step_s steps and ends on the Kepler orbit. */
static void test_regularized_step_mode(void)
{
    ts_orbit_config_t c;
    cfg_twobody(&c, TS_ORBIT_DP54);
    c.regularized = true;
    const double rp = TS_ORBIT_RE_KM + 500, ra = TS_ORBIT_RE_KM + 200000, a = (rp + ra) / 2;
    const double period = TS_TWO_PI * sqrt(a * a * a / c.forces.mu_km3s2);
    c.step_s = period / 2000;
    c.max_steps_per_call = 4000;
    CU_ASSERT_EQUAL(ts_orbit_init(&g_s, &c), TS_OK);
    ts_orbit_input_t in = {true,
                           {0, {rp, 0, 0}, {0, sqrt(c.forces.mu_km3s2 * (2 / rp - 1 / a)), 0}}};
    ts_orbit_output_t out;
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, 0, &in, &out), TS_OK);
    const ts_time_us_t t_end = (ts_time_us_t)llround(period * 1e6);
    CU_ASSERT_EQUAL(ts_orbit_step(&g_s, &c, t_end, NULL, &out), TS_OK);
    CU_ASSERT(out.valid);
    CU_ASSERT(out.steps_this_call >= 1995 && out.steps_this_call <= 2005);
    CU_ASSERT(dist3(out.r_eci_km, in.uplink.r_eci_km) < 0.01);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"basilisk_rk4_vector", test_basilisk_rk4_vector},
        {"j2_hand_values", test_j2_hand_values},
        {"zonal_gradient", test_zonal_gradient},
        {"zonal_pole_of_date", test_zonal_pole_of_date},
        {"third_body_tide", test_third_body_tide},
        {"drag", test_drag},
        {"convergence_order", test_convergence_order},
        {"dp54_monitor", test_dp54_monitor},
        {"hermite_exact_quintic", test_hermite_exact_quintic},
        {"uplink_validation", test_uplink_validation},
        {"step_time_rules", test_step_time_rules},
        {"frame_spread", test_frame_spread},
        {"j2_invariants", test_j2_invariants},
        {"regularized_tail", test_regularized_tail},
        {"regularized_step_mode", test_regularized_step_mode},
        {"mean_bodies", test_mean_bodies},
        {"bodies_table", test_bodies_table},
        {"onboard_provider", test_onboard_provider},
        {"bad_ephemeris_and_monitor", test_bad_ephemeris_and_monitor},
    };
    return TS_RUN_SUITE("orbit", cases);
}
