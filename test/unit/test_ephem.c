/* Ephemerides and Earth frames against published worked examples (Meeus 1998, Vallado 2013). */
#include <math.h>
#include <string.h>
#include "topspin/ephem.h"
#include "ts_test.h"

static ts_time_us_t utc(int y, int mo, int d, int h, int mi, double s)
{
    ts_utc_t u = {y, mo, d, h, mi, s};
    ts_time_us_t t = 0;
    CU_ASSERT_EQUAL(ts_time_from_utc(&u, &t), TS_OK);
    return t;
}

/* TT instant from a Julian date in TT (the examples are given in TD = TT). */
static ts_time_us_t tt_jd(double jd)
{
    return (ts_time_us_t)llround((jd - TS_JD_J2000) * 86400.0e6);
}

static void radec(const double v[3], double *ra_deg, double *dec_deg)
{
    *ra_deg = ts_wrap_two_pi(atan2(v[1], v[0])) * TS_RAD2DEG;
    *dec_deg = atan2(v[2], hypot(v[0], v[1])) * TS_RAD2DEG;
}

/* Meeus, Astronomical Algorithms (2nd ed.), examples 12.a and 12.b: 1987-04-10 0h UT,
 * GMST = 13h10m46.3668s; 19h21m00s UT, GMST = 8h34m57.0896s. UT1 = UTC is assumed by the
 * module, so UTC is passed (UT1-UTC was 0.0x s on that day: < 0.0003 deg). */
static void test_gmst(void)
{
    double g = ts_gmst_rad(utc(1987, 4, 10, 0, 0, 0.0)) * TS_RAD2DEG;
    TS_ASSERT_NEAR(g, (13.0 + 10.0 / 60 + 46.3668 / 3600) * 15.0, 5e-4);
    g = ts_gmst_rad(utc(1987, 4, 10, 19, 21, 0.0)) * TS_RAD2DEG;
    TS_ASSERT_NEAR(g, (8.0 + 34.0 / 60 + 57.0896 / 3600) * 15.0, 5e-4);
    /* ERA and GMST differ by the accumulated precession in RA (+ a constant): at J2000 UT1
     * ERA = 280.46061837504 deg (IERS 2003 eq. 5.15 at Du = 0), GMST = 280.46061837 deg */
    const ts_time_us_t j2000_ut1 = utc(2000, 1, 1, 12, 0, 0.0);
    TS_ASSERT_NEAR(ts_era_rad(j2000_ut1) * TS_RAD2DEG, 280.46061837504, 1e-7);
    TS_ASSERT_NEAR(ts_gmst_rad(j2000_ut1) * TS_RAD2DEG, 280.46061837, 1e-7);
}

/* Meeus example 21.b: theta Persei, J2000 RA 2h44m11.986s, Dec +49d13m42.48s, proper motion
 * +0.03425 s/yr, -0.0895"/yr; mean place of 2028 Nov 13.19 TD (JD 2462088.69):
 * RA 2h46m11.331s, Dec +49d20m54.54s (IAU 1976 precession, as here). */
static void test_precession(void)
{
    const double yrs = (2462088.69 - TS_JD_J2000) / 365.25;
    const double ra0 = (2.0 + 44.0 / 60 + (11.986 + 0.03425 * yrs) / 3600) * 15.0 * TS_DEG2RAD;
    const double de0 = (49.0 + 13.0 / 60 + (42.48 - 0.0895 * yrs) / 3600) * TS_DEG2RAD;
    const double v[3] = {cos(de0) * cos(ra0), cos(de0) * sin(ra0), sin(de0)};
    ts_m3_t P;
    ts_precession_mod_from_eci(tt_jd(2462088.69), &P);
    double w[3], ra, de;
    ts_m3_mul_v3(w, &P, v);
    radec(w, &ra, &de);
    TS_ASSERT_NEAR(ra, (2.0 + 46.0 / 60 + 11.331 / 3600) * 15.0, 2e-4);
    TS_ASSERT_NEAR(de, 49.0 + 20.0 / 60 + 54.54 / 3600, 2e-4);
    ts_precession_mod_from_eci(0, &P);
    TS_ASSERT_NEAR(P.m[0][0], 1.0, 1e-15);
    TS_ASSERT_NEAR(P.m[0][1], 0.0, 1e-15);
}

/* Meeus example 25.a: 1992 Oct 13.0 TD, low-accuracy apparent Sun: RA 13h13m31.4s,
 * Dec -7d47'06", R = 0.99766 au (true equator of date; nutation, <= 0.005 deg, ignored). */
static void test_sun(void)
{
    const ts_time_us_t t = tt_jd(2448908.5);
    double s[3], d;
    ts_sun_eci(t, s, &d);
    TS_ASSERT_NEAR(ts_v3_norm(s), 1.0, 1e-12);
    ts_m3_t P;
    ts_precession_mod_from_eci(t, &P);
    double s_mod[3], ra, de;
    ts_m3_mul_v3(s_mod, &P, s);
    radec(s_mod, &ra, &de);
    TS_ASSERT_NEAR(ra, (13.0 + 13.0 / 60 + 31.4 / 3600) * 15.0, 0.01);
    TS_ASSERT_NEAR(de, -(7.0 + 47.0 / 60 + 6.0 / 3600), 0.01);
    TS_ASSERT_NEAR(d / TS_AU_KM, 0.99766, 2e-4);
    /* the Sun lies in the ecliptic of date: orthogonal to its pole */
    double k[3];
    ts_ecliptic_pole_eci(t, true, k);
    TS_ASSERT_NEAR(ts_v3_dot(k, s), 0.0, 2e-5);
}

/* Meeus example 47.a: 1992 April 12, 0h TD: geocentric Moon lambda = 133.162655 deg,
 * beta = -3.229126 deg (mean ecliptic and equinox of date), distance 368409.7 km. */
static void test_moon(void)
{
    const ts_time_us_t t = tt_jd(2448724.5);
    double r[3];
    ts_moon_pos_eci(t, r);
    ts_m3_t P;
    ts_precession_mod_from_eci(t, &P);
    double r_mod[3];
    ts_m3_mul_v3(r_mod, &P, r);
    const double eps = ts_obliquity_mean_rad(t);
    const double y = cos(eps) * r_mod[1] + sin(eps) * r_mod[2];
    const double z = -sin(eps) * r_mod[1] + cos(eps) * r_mod[2];
    const double lam = ts_wrap_two_pi(atan2(y, r_mod[0])) * TS_RAD2DEG;
    const double bet = atan2(z, hypot(r_mod[0], y)) * TS_RAD2DEG;
    TS_ASSERT_NEAR(lam, 133.162655, 0.1);
    TS_ASSERT_NEAR(bet, -3.229126, 0.1);
    TS_ASSERT_NEAR(ts_v3_norm(r), 368409.7, 300.0);
}

/* Ecliptic pole: J2000 one by definition; of date moves by the precession of the ecliptic
 * (47"/century, Lieske 1977 pi_A), i.e. ~0.0033 deg by 2025. */
static void test_ecliptic_pole(void)
{
    double k0[3], k1[3];
    ts_ecliptic_pole_eci(utc(2025, 1, 1, 0, 0, 0.0), false, k0);
    TS_ASSERT_NEAR(k0[0], 0.0, 1e-15);
    TS_ASSERT_NEAR(k0[1], -sin(23.4392911 * TS_DEG2RAD), 1e-9);
    TS_ASSERT_NEAR(k0[2], cos(23.4392911 * TS_DEG2RAD), 1e-9);
    ts_ecliptic_pole_eci(utc(2025, 1, 1, 0, 0, 0.0), true, k1);
    TS_ASSERT_NEAR(ts_v3_angle(k0, k1) * TS_RAD2DEG, 47.0029 * 0.25 / 3600, 2e-4);
}

/* GMST-only vs J2000-consistent Earth rotation differ by the accumulated general precession,
 * 50.29"/yr: 0.363 deg on 2026-01-01 (the INTERBALL 0.4-0.6 deg issue). */
static void test_earth_rotation_paths(void)
{
    const ts_time_us_t t = utc(2026, 1, 1, 0, 0, 0.0);
    ts_m3_t A, B, D;
    CU_ASSERT_EQUAL(ts_dcm_ecef_from_eci(t, TS_EARTH_ROT_J2000, &A), TS_OK);
    CU_ASSERT_EQUAL(ts_dcm_ecef_from_eci(t, TS_EARTH_ROT_GMST_ONLY, &B), TS_OK);
    ts_m3_mul_bt(&D, &A, &B);
    const double ang = acos(0.5 * (D.m[0][0] + D.m[1][1] + D.m[2][2] - 1.0)) * TS_RAD2DEG;
    TS_ASSERT_NEAR(ang, 50.29 * 26.0 / 3600, 0.01);
    CU_ASSERT_EQUAL(ts_dcm_ecef_from_eci(t, (ts_earth_rot_t)7, &A), TS_ERR_ARG);
}

/* WGS-84: a point on the equator at lon 0, h 0 is (a, 0, 0); the pole is (0, 0, b);
 * the inverse round-trips to < 1 mm. */
static void test_geodetic(void)
{
    double r[3];
    ts_geodetic_to_ecef(0.0, 0.0, 0.0, r);
    TS_ASSERT_NEAR(r[0], 6378.137, 1e-9);
    ts_geodetic_to_ecef(TS_PI / 2, 0.0, 0.0, r);
    TS_ASSERT_NEAR(r[2], 6356.752314245, 1e-6);
    for (int i = 0; i < 50; i++) {
        const double lat = -1.5707 + 0.0641 * i, lon = -3.1 + 0.12 * i, h = -50.0 + 900.0 * i;
        double p[3], la, lo, hh;
        ts_geodetic_to_ecef(lat, lon, h, p);
        CU_ASSERT_EQUAL(ts_ecef_to_geodetic(p, &la, &lo, &hh), TS_OK);
        TS_ASSERT_NEAR(la, lat, 1e-10);
        TS_ASSERT_NEAR(ts_wrap_pi(lo - lon), 0.0, 1e-12);
        TS_ASSERT_NEAR(hh, h, 1e-6);
    }
    const double z[3] = {0, 0, 0};
    double la, lo, hh;
    CU_ASSERT_EQUAL(ts_ecef_to_geodetic(z, &la, &lo, &hh), TS_ERR_SINGULAR);
}

/* Eclipse by hand: Sun along +x at 1 au. Behind the Earth on the axis: umbra; in front:
 * sunlit; on the geometric limb (c = b) half the nearly straight-edged Sun is hidden. */
static void test_eclipse(void)
{
    const double sun[3] = {TS_AU_KM, 0.0, 0.0};
    const double behind[3] = {-7000.0, 0.0, 0.0}, front[3] = {7000.0, 0.0, 0.0};
    double nu;
    ts_shadow_t k;
    for (int m = 0; m < 2; m++) {
        CU_ASSERT_EQUAL(ts_eclipse(behind, sun, (ts_shadow_model_t)m, &nu, &k), TS_OK);
        TS_ASSERT_NEAR(nu, 0.0, 0.0);
        CU_ASSERT_EQUAL(k, TS_UMBRA);
        CU_ASSERT_EQUAL(ts_eclipse(front, sun, (ts_shadow_model_t)m, &nu, &k), TS_OK);
        TS_ASSERT_NEAR(nu, 1.0, 0.0);
        CU_ASSERT_EQUAL(k, TS_SUNLIT);
    }
    /* satellite at distance 7000 km with the Earth's limb exactly on the Sun's centre:
     * angle between -r and (sun - r) equals asin(R/r) */
    const double rr = 7000.0, b = asin(TS_R_EARTH_KM / rr);
    double phi = TS_PI - b, pos[3] = {0.0, 0.0, 0.0};
    for (int it = 0; it < 5; it++) { /* adjust the position angle until c = b exactly */
        ts_v3_set(pos, rr * cos(phi), rr * sin(phi), 0.0);
        double to_sun[3], to_earth[3];
        ts_v3_sub(to_sun, sun, pos);
        ts_v3_scale(to_earth, -1.0, pos);
        phi += ts_v3_angle(to_sun, to_earth) - b;
    }
    CU_ASSERT_EQUAL(ts_eclipse(pos, sun, TS_SHADOW_CONICAL, &nu, &k), TS_OK);
    TS_ASSERT_NEAR(nu, 0.5, 0.01);
    CU_ASSERT_EQUAL(k, TS_PENUMBRA);
    const double inside[3] = {100.0, 0.0, 0.0}, bad[3] = {NAN, 0.0, 0.0};
    CU_ASSERT_EQUAL(ts_eclipse(inside, sun, TS_SHADOW_CONICAL, &nu, &k), TS_ERR_SINGULAR);
    CU_ASSERT_EQUAL(ts_eclipse(bad, sun, TS_SHADOW_CONICAL, &nu, &k), TS_ERR_ARG);
}

/* Null outputs and non-finite angles are refused with nothing written; the series flag the
 * years outside 1950-2050 but still answer. */
static void test_bad_input(void)
{
    double v[3] = {1, 2, 3};
    ts_m3_t A;
    memset(&A, 0, sizeof A);
    CU_ASSERT_EQUAL(ts_sun_eci(0, NULL, NULL), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_sun_pos_eci(0, NULL), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_moon_pos_eci(0, NULL), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_ecliptic_pole_eci(0, true, NULL), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_precession_mod_from_eci(0, NULL), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_geodetic_to_ecef(NAN, 0.0, 0.0, v), TS_ERR_RANGE);
    CU_ASSERT(v[0] == 1 && v[1] == 2 && v[2] == 3);
    CU_ASSERT_EQUAL(ts_dcm_ned_from_ecef(0.1, INFINITY, &A), TS_ERR_RANGE);
    CU_ASSERT(A.m[0][0] == 0.0);
    const ts_time_us_t y2100 = utc(2100, 6, 1, 0, 0, 0.0), y2026 = utc(2026, 6, 1, 0, 0, 0.0);
    CU_ASSERT_EQUAL(ts_sun_eci(y2026, v, NULL), TS_OK);
    CU_ASSERT_EQUAL(ts_sun_eci(y2100, v, NULL), TS_ERR_LIMIT);
    CU_ASSERT(ts_v3_is_finite(v));
    CU_ASSERT_EQUAL(ts_moon_pos_eci(y2100, v), TS_ERR_LIMIT);
    CU_ASSERT(ts_v3_is_finite(v));
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"GMST and ERA (Meeus 12.a, 12.b)", test_gmst},
        {"IAU 1976 precession (Meeus 21.b)", test_precession},
        {"Sun (Meeus 25.a)", test_sun},
        {"Moon (Meeus 47.a)", test_moon},
        {"ecliptic pole J2000 and of date", test_ecliptic_pole},
        {"GMST-only vs J2000-consistent rotation", test_earth_rotation_paths},
        {"WGS-84 geodetic round trip", test_geodetic},
        {"eclipse cylindrical and conical", test_eclipse},
        {"bad input and series span", test_bad_input},
    };
    return TS_RUN_SUITE("ephem", cases);
}
