/* Earth rotation, precession and Earth frames (definitions in include/topspin/ephem.h). */
#include <math.h>
#include "topspin/ephem.h"

#define ARCSEC2RAD (TS_DEG2RAD / 3600.0)

static double frac(double x)
{
    return x - floor(x);
}

double ts_gmst_rad(ts_time_us_t t_us)
{
    /* IAU 1982 GMST (Aoki et al. 1982) in the form of Meeus (1998) eq. 12.4, degrees, with
     * the 360 deg/day part reduced exactly: 360.98564736629 Du = 360 Du + 0.98564736629 Du */
    const double du = ts_time_days_ut1(t_us);
    const double tu = du / 36525.0;
    const double deg = 280.46061837 + 360.0 * frac(du) + 0.98564736629 * du +
                       tu * tu * (0.000387933 - tu / 38710000.0);
    return ts_wrap_two_pi(deg * TS_DEG2RAD);
}

double ts_era_rad(ts_time_us_t t_us)
{
    /* IERS Conventions (2003) eq. 5.15: ERA = 2 pi (0.7790572732640 + 1.00273781191135448 Du) */
    const double du = ts_time_days_ut1(t_us);
    return TS_TWO_PI * frac(0.7790572732640 + 0.00273781191135448 * du + frac(du));
}

double ts_obliquity_mean_rad(ts_time_us_t t_us)
{
    /* IAU 1976 (Lieske et al. 1977): 84381.448" - 46.8150" T - 0.00059" T^2 + 0.001813" T^3 */
    const double t = ts_time_centuries_tt(t_us);
    return (84381.448 + t * (-46.8150 + t * (-0.00059 + t * 0.001813))) * ARCSEC2RAD;
}

/* Passive rotation matrices about z and y. */
static void rot3(ts_m3_t *r, double a)
{
    const double c = cos(a), s = sin(a);
    ts_m3_identity(r);
    r->m[0][0] = c;
    r->m[0][1] = s;
    r->m[1][0] = -s;
    r->m[1][1] = c;
}

static void rot2(ts_m3_t *r, double a)
{
    const double c = cos(a), s = sin(a);
    ts_m3_identity(r);
    r->m[0][0] = c;
    r->m[0][2] = -s;
    r->m[2][0] = s;
    r->m[2][2] = c;
}

ts_status_t ts_precession_mod_from_eci(ts_time_us_t t_us, ts_m3_t *P)
{
    if (!P) {
        return TS_ERR_ARG;
    }
    /* IAU 1976 precession, Lieske et al. (1977) with J2000 as the fundamental epoch:
     * P = R3(-z_A) R2(theta_A) R3(-zeta_A) */
    const double t = ts_time_centuries_tt(t_us);
    const double zeta = t * (2306.2181 + t * (0.30188 + t * 0.017998)) * ARCSEC2RAD;
    const double z = t * (2306.2181 + t * (1.09468 + t * 0.018203)) * ARCSEC2RAD;
    const double theta = t * (2004.3109 + t * (-0.42665 - t * 0.041833)) * ARCSEC2RAD;
    ts_m3_t a, b;
    rot3(&a, -zeta);
    rot2(&b, theta);
    ts_m3_mul(P, &b, &a);
    rot3(&a, -z);
    ts_m3_mul(P, &a, P);
    return TS_OK;
}

ts_status_t ts_dcm_ecef_from_eci(ts_time_us_t t_us, ts_earth_rot_t mode, ts_m3_t *A)
{
    if (!A || (mode != TS_EARTH_ROT_J2000 && mode != TS_EARTH_ROT_GMST_ONLY)) {
        return TS_ERR_ARG;
    }
    rot3(A, ts_gmst_rad(t_us));
    if (mode == TS_EARTH_ROT_J2000) {
        ts_m3_t P;
        (void)ts_precession_mod_from_eci(t_us, &P);
        ts_m3_mul(A, A, &P);
    }
    return TS_OK;
}

ts_status_t ts_dcm_ned_from_ecef(double lat_rad, double lon_rad, ts_m3_t *A)
{
    if (!A) {
        return TS_ERR_ARG;
    }
    if (!isfinite(lat_rad) || !isfinite(lon_rad)) {
        return TS_ERR_RANGE;
    }
    const double sp = sin(lat_rad), cp = cos(lat_rad), sl = sin(lon_rad), cl = cos(lon_rad);
    A->m[0][0] = -sp * cl;
    A->m[0][1] = -sp * sl;
    A->m[0][2] = cp;
    A->m[1][0] = -sl;
    A->m[1][1] = cl;
    A->m[1][2] = 0.0;
    A->m[2][0] = -cp * cl;
    A->m[2][1] = -cp * sl;
    A->m[2][2] = -sp;
    return TS_OK;
}

#define WGS84_E2 (TS_WGS84_F * (2.0 - TS_WGS84_F))

ts_status_t ts_geodetic_to_ecef(double lat, double lon, double h_km, double r[3])
{
    if (!r) {
        return TS_ERR_ARG;
    }
    if (!isfinite(lat) || !isfinite(lon) || !isfinite(h_km)) {
        return TS_ERR_RANGE;
    }
    const double sp = sin(lat), cp = cos(lat);
    const double n = TS_WGS84_A_KM / sqrt(1.0 - WGS84_E2 * sp * sp);
    r[0] = (n + h_km) * cp * cos(lon);
    r[1] = (n + h_km) * cp * sin(lon);
    r[2] = (n * (1.0 - WGS84_E2) + h_km) * sp;
    return TS_OK;
}

ts_status_t ts_ecef_to_geodetic(const double r[3], double *lat, double *lon, double *h_km)
{
    if (!r || !lat || !lon || !h_km || !ts_v3_is_finite(r)) {
        return TS_ERR_ARG;
    }
    const double p = hypot(r[0], r[1]);
    if (hypot(p, r[2]) < 1e-6) {
        return TS_ERR_SINGULAR;
    }
    /* fixed-point iteration on the latitude (converges by a factor ~e^2 per step):
     * h = p cos(phi) + z sin(phi) - a sqrt(1 - e^2 sin^2 phi), valid at the poles too */
    double phi = atan2(r[2], p * (1.0 - WGS84_E2)), h = 0.0;
    for (int i = 0; i < 6; i++) {
        const double sp = sin(phi), cp = cos(phi);
        const double w = sqrt(1.0 - WGS84_E2 * sp * sp);
        const double n = TS_WGS84_A_KM / w;
        h = p * cp + r[2] * sp - TS_WGS84_A_KM * w;
        phi = atan2(r[2], p * (1.0 - WGS84_E2 * n / (n + h)));
    }
    *lat = phi;
    *lon = atan2(r[1], r[0]);
    *h_km = h;
    return TS_OK;
}
