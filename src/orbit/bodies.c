/* Third-body position table (linear interpolation between two provider samples) and the simple
 * analytic test/fallback provider (docs/orbit.md s2). */
#include <math.h>
#include "topspin/ephem.h"
#include "topspin/math.h"
#include "topspin/orbit.h"

#define AU_KM 149597870.7
#define MOON_RADIUS_KM 384400.0
#define OBLIQUITY_J2000_RAD (23.4392911 * TS_DEG2RAD)
#define MOON_INCL_RAD (5.145 * TS_DEG2RAD)

static ts_time_us_t to_us(ts_time_us_t epoch_us, double t_s)
{
    return epoch_us + (ts_time_us_t)llround(t_s * 1e6);
}

ts_status_t ts_orbit_bodies_fill(ts_orbit_bodies_t *b, ts_orbit_ephem_fn fn, void *ctx,
                                 ts_time_us_t epoch_us, double t0_s, double t1_s)
{
    if (b == NULL || fn == NULL || !(t1_s > t0_s)) {
        return TS_ERR_ARG;
    }
    double rs[2][3], rm[2][3];
    ts_status_t st = fn(ctx, to_us(epoch_us, t0_s), rs[0], rm[0]);
    if (st == TS_OK) {
        st = fn(ctx, to_us(epoch_us, t1_s), rs[1], rm[1]);
    }
    if (st != TS_OK) {
        return st;
    }
    for (int k = 0; k < 2; k++) {
        if (!ts_v3_is_finite(rs[k]) || !ts_v3_is_finite(rm[k]) || !(ts_v3_norm(rs[k]) > 0.0) ||
            !(ts_v3_norm(rm[k]) > 0.0)) {
            return TS_ERR_INVALID_INPUT;
        }
    }
    const double span = t1_s - t0_s, inv_dt = 1.0 / span;
    /* half the Moon's geocentric two-body acceleration -(GM_E + GM_M) r / |r|^3 at t0 */
    const double m2 = ts_v3_dot(rm[0], rm[0]);
    const double kc = -0.5 * (TS_ORBIT_MU_EARTH_KM3S2 + TS_ORBIT_MU_MOON_KM3S2) / (m2 * sqrt(m2));
    for (int i = 0; i < 3; i++) {
        b->r_sun_km[i] = rs[0][i];
        b->dr_sun_kmps[i] = (rs[1][i] - rs[0][i]) * inv_dt;
        b->r_moon_km[i] = rm[0][i];
        b->c_moon_kms2[i] = kc * rm[0][i];
        b->dr_moon_kmps[i] = (rm[1][i] - rm[0][i]) * inv_dt - b->c_moon_kms2[i] * span;
    }
    b->t0_s = t0_s;
    b->t1_s = t1_s;
    b->valid = true;
    return TS_OK;
}

void ts_orbit_bodies_at(const ts_orbit_bodies_t *b, double t_s, double r_sun_km[3],
                        double r_moon_km[3])
{
    const double dt = t_s - b->t0_s;
    for (int i = 0; i < 3; i++) {
        r_sun_km[i] = b->r_sun_km[i] + dt * b->dr_sun_kmps[i];
        r_moon_km[i] = b->r_moon_km[i] + dt * (b->dr_moon_kmps[i] + dt * b->c_moon_kms2[i]);
    }
}

/* Ecliptic -> equatorial (J2000 mean obliquity). */
static void ecl_to_eq(const double e[3], double q[3])
{
    const double ce = cos(OBLIQUITY_J2000_RAD), se = sin(OBLIQUITY_J2000_RAD);
    q[0] = e[0];
    q[1] = ce * e[1] - se * e[2];
    q[2] = se * e[1] + ce * e[2];
}

ts_status_t ts_orbit_bodies_mean(void *ctx, ts_time_us_t t_us, double r_sun_eci_km[3],
                                 double r_moon_eci_km[3])
{
    (void)ctx;
    const double d = (double)t_us / (double)TS_US_PER_DAY; /* days of TT since J2000 */
    /* Sun: Astronomical Almanac low-precision formulae (mean longitude L, mean anomaly g) */
    const double L = (280.460 + 0.9856474 * d) * TS_DEG2RAD;
    const double g = (357.528 + 0.9856003 * d) * TS_DEG2RAD;
    const double lam = L + (1.915 * sin(g) + 0.020 * sin(2.0 * g)) * TS_DEG2RAD;
    const double rs = (1.00014 - 0.01671 * cos(g) - 0.00014 * cos(2.0 * g)) * AU_KM;
    const double se[3] = {rs * cos(lam), rs * sin(lam), 0.0};
    ecl_to_eq(se, r_sun_eci_km);
    /* Moon: circular, mean longitude Lm, ascending node Om, argument of latitude F = Lm - Om */
    const double Lm = (218.316 + 13.176396 * d) * TS_DEG2RAD;
    const double Om = (125.045 - 0.0529538 * d) * TS_DEG2RAD;
    const double F = Lm - Om;
    const double ci = cos(MOON_INCL_RAD), si = sin(MOON_INCL_RAD);
    const double me[3] = {MOON_RADIUS_KM * (cos(Om) * cos(F) - sin(Om) * sin(F) * ci),
                          MOON_RADIUS_KM * (sin(Om) * cos(F) + cos(Om) * sin(F) * ci),
                          MOON_RADIUS_KM * sin(F) * si};
    ecl_to_eq(me, r_moon_eci_km);
    return TS_OK;
}

ts_status_t ts_orbit_bodies_onboard(void *ctx, ts_time_us_t t_us, double r_sun_eci_km[3],
                                    double r_moon_eci_km[3])
{
    (void)ctx;
    const ts_status_t ss = ts_sun_pos_eci(t_us, r_sun_eci_km);
    const ts_status_t sm = ts_moon_pos_eci(t_us, r_moon_eci_km);
    const ts_status_t st = (ss != TS_OK) ? ss : sm;
    /* TS_ERR_LIMIT (outside 1950-2050, ephem.h): the positions are written, with less accuracy
     * than stated; the propagator keeps using them. A null output is refused (TS_ERR_ARG). */
    return (st == TS_ERR_LIMIT) ? TS_OK : st;
}
