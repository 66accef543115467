/* Low-precision Sun and Moon, ecliptic pole (definitions in include/topspin/ephem.h). */
#include <math.h>
#include "topspin/ephem.h"

#define ARCSEC2RAD (TS_DEG2RAD / 3600.0)

/* Ecliptic (longitude, latitude) -> equatorial unit vector, obliquity eps. */
static void ecl_to_equ(double lon, double lat, double eps, double v[3])
{
    const double cb = cos(lat), sb = sin(lat), ce = cos(eps), se = sin(eps);
    const double x = cb * cos(lon), y = cb * sin(lon);
    v[0] = x;
    v[1] = ce * y - se * sb;
    v[2] = se * y + ce * sb;
}

/* TS_ERR_LIMIT outside 1950-2050, where the series' stated accuracy ends. */
static ts_status_t series_span(ts_time_us_t t_us)
{
    const double t = ts_time_centuries_tt(t_us);
    return (t < -0.5 || t > 0.5) ? TS_ERR_LIMIT : TS_OK;
}

/* Mean-of-date vector to ECI (J2000): v_eci = P^T v_mod. */
static void mod_to_eci(ts_time_us_t t_us, const double v_mod[3], double v_eci[3])
{
    ts_m3_t P;
    (void)ts_precession_mod_from_eci(t_us, &P);
    ts_m3_tmul_v3(v_eci, &P, v_mod);
}

ts_status_t ts_sun_eci(ts_time_us_t t_us, double sun_eci[3], double *dist_km)
{
    /* Low-precision solar coordinates: the Astronomical Almanac series (AA p. C5) in the form
     * of Meeus (1998) ch. 25 that keeps its secular terms, T = centuries TT from J2000:
     *   L0 = 280.46646 + 36000.76983 T + 0.0003032 T^2     mean longitude (deg)
     *   M  = 357.52911 + 35999.05029 T - 0.0001537 T^2     mean anomaly
     *   e  = 0.016708634 - 0.000042037 T - 0.0000001267 T^2
     *   C  = (1.914602 - 0.004817 T - 0.000014 T^2) sin M + (0.019993 - 0.000101 T) sin 2M
     *        + 0.000289 sin 3M                              equation of the centre
     *   lambda = L0 + C - 0.00569 (annual aberration), beta = 0, mean equinox of date,
     *   R = 1.000001018 (1 - e^2) / (1 + e cos(M + C)) au.
     * Plus the largest term the series leaves out: the Earth's monthly motion about the
     * Earth-Moon barycentre, +6.44" sin D (D = mean elongation of the Moon; Montenbruck &
     * Pfleger, Astronomy on the Personal Computer, SUN200). */
    if (!sun_eci) {
        return TS_ERR_ARG;
    }
    const double t = ts_time_centuries_tt(t_us);
    const double L0 = fmod(280.46646 + t * (36000.76983 + t * 0.0003032), 360.0);
    const double M = fmod(357.52911 + t * (35999.05029 - t * 0.0001537), 360.0) * TS_DEG2RAD;
    const double e = 0.016708634 - t * (0.000042037 + t * 0.0000001267);
    const double C = (1.914602 - t * (0.004817 + t * 0.000014)) * sin(M) +
                     (0.019993 - t * 0.000101) * sin(2.0 * M) + 0.000289 * sin(3.0 * M);
    const double D = fmod(297.85036 + 445267.111480 * t, 360.0) * TS_DEG2RAD;
    const double lam = (L0 + C - 0.00569 + 6.44 / 3600.0 * sin(D)) * TS_DEG2RAD;
    double s_mod[3];
    ecl_to_equ(lam, 0.0, ts_obliquity_mean_rad(t_us), s_mod);
    mod_to_eci(t_us, s_mod, sun_eci);
    if (dist_km != NULL) {
        *dist_km = 1.000001018 * (1.0 - e * e) / (1.0 + e * cos(M + C * TS_DEG2RAD)) * TS_AU_KM;
    }
    return series_span(t_us);
}

ts_status_t ts_sun_pos_eci(ts_time_us_t t_us, double r_sun_eci_km[3])
{
    if (!r_sun_eci_km) {
        return TS_ERR_ARG;
    }
    double u[3], d;
    const ts_status_t st = ts_sun_eci(t_us, u, &d);
    ts_v3_scale(r_sun_eci_km, d, u);
    return st;
}

ts_status_t ts_moon_pos_eci(ts_time_us_t t_us, double r_moon_eci_km[3])
{
    if (!r_moon_eci_km) {
        return TS_ERR_ARG;
    }
    /* Montenbruck & Gill (2000) eq. 3.47: mean elements (deg), T = centuries TT from J2000;
     * the -1.3972 T term refers the longitude to the J2000 equinox. */
    const double t = ts_time_centuries_tt(t_us);
    const double d2r = TS_DEG2RAD;
    const double L0 = fmod(218.31617 + 481267.88088 * t - 1.3972 * t, 360.0) * d2r;
    const double l = fmod(134.96292 + 477198.86753 * t, 360.0) * d2r;
    const double lp = fmod(357.52543 + 35999.04944 * t, 360.0) * d2r;
    const double F = fmod(93.27283 + 483202.01873 * t, 360.0) * d2r;
    const double D = fmod(297.85027 + 445267.11135 * t, 360.0) * d2r;
    const double dlam = 22640.0 * sin(l) + 769.0 * sin(2.0 * l) - 4586.0 * sin(l - 2.0 * D) +
                        2370.0 * sin(2.0 * D) - 668.0 * sin(lp) - 412.0 * sin(2.0 * F) -
                        212.0 * sin(2.0 * l - 2.0 * D) - 206.0 * sin(l + lp - 2.0 * D) +
                        192.0 * sin(l + 2.0 * D) - 165.0 * sin(lp - 2.0 * D) + 148.0 * sin(l - lp) -
                        125.0 * sin(D) - 110.0 * sin(l + lp) - 55.0 * sin(2.0 * F - 2.0 * D);
    const double lam = L0 + dlam * ARCSEC2RAD;
    /* eq. 3.47, latitude */
    const double arg = F + lam - L0 + (412.0 * sin(2.0 * F) + 541.0 * sin(lp)) * ARCSEC2RAD;
    const double beta =
        (18520.0 * sin(arg) - 526.0 * sin(F - 2.0 * D) + 44.0 * sin(l + F - 2.0 * D) -
         31.0 * sin(-l + F - 2.0 * D) - 25.0 * sin(-2.0 * l + F) - 23.0 * sin(lp + F - 2.0 * D) +
         21.0 * sin(-l + F) + 11.0 * sin(-lp + F - 2.0 * D)) *
        ARCSEC2RAD;
    /* eq. 3.48, distance (km) */
    const double r = 385000.0 - 20905.0 * cos(l) - 3699.0 * cos(2.0 * D - l) -
                     2956.0 * cos(2.0 * D) - 570.0 * cos(2.0 * l) + 246.0 * cos(2.0 * l - 2.0 * D) -
                     205.0 * cos(lp - 2.0 * D) - 171.0 * cos(l + 2.0 * D) -
                     152.0 * cos(l + lp - 2.0 * D);
    double u[3];
    ecl_to_equ(lam, beta, TS_OBLIQUITY_J2000_RAD, u);
    ts_v3_scale(r_moon_eci_km, r, u);
    return series_span(t_us);
}

ts_status_t ts_ecliptic_pole_eci(ts_time_us_t t_us, bool of_date, double k_eci[3])
{
    if (!k_eci) {
        return TS_ERR_ARG;
    }
    if (!of_date) {
        ts_v3_set(k_eci, 0.0, -sin(TS_OBLIQUITY_J2000_RAD), cos(TS_OBLIQUITY_J2000_RAD));
        return TS_OK;
    }
    /* pole of the mean ecliptic of date: (0, -sin eps_A, cos eps_A) in the mean equator and
     * equinox of date, taken back to J2000 with the transposed precession matrix */
    const double eps = ts_obliquity_mean_rad(t_us);
    double k_mod[3];
    ts_v3_set(k_mod, 0.0, -sin(eps), cos(eps));
    mod_to_eci(t_us, k_mod, k_eci);
    return TS_OK;
}
