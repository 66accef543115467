/* IGRF synthesis: reference values, poles, degree, secular variation, bad input, float build. */
#include <math.h>
#include <string.h>
#include "topspin/ephem.h"
#include "topspin/igrf.h"
#include "ts_test.h"

/* Reference values computed by the IAGA/BGS reference program igrf14syn (Fortran) with the
 * IGRF-14 coefficients, as published in the test files IGRF14_test_geocentric.txt and
 * IGRF14_test_geodetic.txt of JuliaSpace/SatelliteToolboxGeomagneticField.jl (generator
 * JuliaSpace/IGRF_Test). Columns: decimal year, r km (geocentric) or height km (geodetic),
 * colatitude deg, east longitude deg, X, Y, Z nT. Dates after 2030 exercise the SV
 * extrapolation the reference code allows up to 2035. */
static const double k_ref_gc[][7] = {
    {1900.0, 6610.46, 68.00, 165.11, 27405.59329, 3074.66838, 17132.54518},
    {1971.9, 6750.33, 4.23, 244.39, -1045.63966, 128.93455, 48340.11401},
    {1991.7, 7895.51, 34.52, 186.99, 9961.03296, 1855.53539, 25360.82131},
    {2012.2, 6455.32, 4.81, 190.69, 716.25521, 404.85533, 54898.32179},
    {1990.6, 6412.32, 34.51, 24.06, 16463.66462, 1223.60691, 46293.60423},
    {1956.4, 7498.84, 53.01, 334.96, 14106.28273, -4195.64922, 22882.02175},
    {2014.2, 7243.09, 8.28, 235.41, 1133.91854, 444.47877, 39764.65023},
    {1985.4, 7610.26, 89.19, 131.52, 21665.00649, 807.74391, -6604.88493},
    {2022.1, 7207.24, 46.47, 114.85, 17343.43338, -1717.75319, 33139.75721},
    {2033.2, 7190.36, 23.95, 32.66, 8342.29093, 1792.93586, 37807.77776},
    {2027.9, 6518.00, 45.06, 138.29, 23401.96250, -4296.86589, 42525.97951},
    {2027.0, 6480.13, 68.54, 277.27, 24526.15584, -2284.08774, 29399.38466},
    {2011.8, 6600.58, 1.43, 247.84, -728.39332, -1017.99188, 51187.03492},
    {2017.2, 7407.27, 66.26, 261.15, 16312.66199, 1103.83976, 21300.87362},
    {2034.9, 7821.72, 20.99, 110.28, 4914.09259, -463.74019, 32140.65530},
    {1912.3, 6839.34, 0.27, 149.15, 26.65968, 2844.70560, 46631.13190},
    {1949.3, 6738.43, 89.92, 55.30, 28321.59739, -1639.20107, -9689.29713},
    {1985.1, 7386.16, 0.05, 0.32, 664.68242, -1268.46751, 37518.62935},
    {2004.4, 7563.74, 28.73, 150.38, 9825.46148, -799.00284, 31867.71489},
    {1995.7, 7725.93, 8.51, 29.43, 3282.77802, -172.02416, 32276.24132},
    {1997.3, 7911.60, 41.46, 338.46, 10567.48280, -2281.86920, 22974.72303},
    {2019.6, 7239.98, 41.70, 23.47, 14510.71642, 1050.50604, 30315.14930},
    {2030.1, 6614.46, 71.63, 340.58, 28585.11737, -2822.58924, 8646.91533},
    {2009.8, 7836.66, 22.01, 273.82, 3402.94343, -661.57724, 31278.36437},
};
static const double k_ref_gd[][7] = {
    {1900.0, 232.32, 68.00, 165.11, 27505.75351, 3089.91355, 16985.87684},
    {1971.9, 372.19, 4.23, 244.39, -1032.48029, 117.36753, 48759.11091},
    {1991.7, 1517.37, 34.52, 186.99, 10117.52040, 1868.69273, 25416.40305},
    {2012.2, 77.18, 4.81, 190.69, 750.03774, 394.68103, 55395.16588},
    {2022.1, 829.10, 46.47, 114.85, 17590.40262, -1731.07191, 33147.28408},
    {2033.2, 812.22, 23.95, 32.66, 8521.38373, 1820.76747, 38032.79714},
    {2027.0, 101.99, 68.54, 277.27, 24647.90876, -2283.98317, 29268.17197},
    {1949.3, 360.29, 89.92, 55.30, 28321.31444, -1639.25832, -9690.11452},
    {1985.1, 1008.02, 0.05, 0.32, 678.99083, -1271.85929, 37824.89930},
    {2011.9, 45.78, 24.68, 231.47, 8603.16958, 3793.56733, 56280.34670},
    {2015.6, 68.83, 33.98, 176.27, 19582.39973, 543.18508, 46322.39044},
    {1926.2, 39.97, 17.26, 353.96, 9103.92056, -3990.87427, 50222.73073},
};
#define NROWS(a) (sizeof(a) / sizeof((a)[0]))

static ts_igrf_model_t model_at(double year)
{
    ts_igrf_model_t m;
    CU_ASSERT_EQUAL_FATAL(ts_igrf_model_from_table(&ts_igrf14_table, year, &m), TS_OK);
    return m;
}

static void test_reference_geocentric(void)
{
    for (size_t i = 0; i < NROWS(k_ref_gc); i++) {
        const double *r = k_ref_gc[i];
        ts_igrf_model_t m = model_at(r[0]);
        ts_igrf_field_t f;
        ts_status_t st = ts_igrf_geocentric(&m, r[0], 13, (90.0 - r[2]) * TS_DEG2RAD,
                                            r[3] * TS_DEG2RAD, r[1], &f);
        CU_ASSERT(st == TS_OK || (st == TS_ERR_LIMIT && r[0] > 2030.0));
        TS_ASSERT_NEAR(f.b_ned_nT[0], r[4], 0.01);
        TS_ASSERT_NEAR(f.b_ned_nT[1], r[5], 0.01);
        TS_ASSERT_NEAR(f.b_ned_nT[2], r[6], 0.01);
    }
}

/* The geodetic file agrees with our double-precision synthesis, and with ppigrf, only to
 * ~0.06 nT in Z (both of us agree with each other to < 0.02 nT there): the reference program
 * runs the ellipsoid conversion in single precision. 0.1 nT here; docs/env.md s5. */
static void test_reference_geodetic(void)
{
    for (size_t i = 0; i < NROWS(k_ref_gd); i++) {
        const double *r = k_ref_gd[i];
        ts_igrf_model_t m = model_at(r[0]);
        ts_igrf_field_t f;
        ts_status_t st =
            ts_igrf_geodetic(&m, r[0], 13, (90.0 - r[2]) * TS_DEG2RAD, r[3] * TS_DEG2RAD, r[1], &f);
        CU_ASSERT(st == TS_OK || (st == TS_ERR_LIMIT && r[0] > 2030.0));
        TS_ASSERT_NEAR(f.b_ned_nT[0], r[4], 0.1);
        TS_ASSERT_NEAR(f.b_ned_nT[1], r[5], 0.1);
        TS_ASSERT_NEAR(f.b_ned_nT[2], r[6], 0.1);
    }
}

/* Degree 1 is a tilted dipole; its field follows by hand from V = a (a/r)^2 (g10 cos th +
 * (g11 cos l + h11 sin l) sin th):
 *   B_r = 2 (a/r)^3 (g10 cos th + (g11 cos l + h11 sin l) sin th)
 *   B_th = (a/r)^3 (g10 sin th - (g11 cos l + h11 sin l) cos th)
 *   B_ph = (a/r)^3 (g11 sin l - h11 cos l) */
static void test_degree1_dipole(void)
{
    const ts_igrf_model_t *m = &ts_igrf14_model;
    const double g10 = m->g_nT[1], g11 = m->g_nT[2], h11 = m->h_nT[2];
    const double lat = 0.3, lon = -1.1, r = 7000.0, th = TS_PI / 2 - lat;
    const double k = pow(TS_IGRF_A_KM / r, 3), q = g11 * cos(lon) + h11 * sin(lon);
    const double br = 2 * k * (g10 * cos(th) + q * sin(th));
    const double bth = k * (g10 * sin(th) - q * cos(th));
    const double bph = k * (g11 * sin(lon) - h11 * cos(lon));
    ts_igrf_field_t f;
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, m->epoch_yr, 1, lat, lon, r, &f), TS_OK);
    TS_ASSERT_NEAR(f.b_ned_nT[0], -bth, 1e-8);
    TS_ASSERT_NEAR(f.b_ned_nT[1], bph, 1e-8);
    TS_ASSERT_NEAR(f.b_ned_nT[2], -br, 1e-8);
}

/* The table reproduces the coefficient file's columns and its linear interpolation: the file
 * gives g10 = -29404.8 (2020), -29350.0 (2025), -29287.0 (2030), h11 = 4653.35 (2020). */
static void test_table_interpolation(void)
{
    ts_igrf_model_t m = model_at(2025.0);
    TS_ASSERT_NEAR(m.g_nT[TS_IGRF_IDX(1, 0)], -29350.0, 1e-9);
    TS_ASSERT_NEAR(m.gdot_nTpyr[TS_IGRF_IDX(1, 0)], (-29287.0 + 29350.0) / 5.0, 1e-9);
    m = model_at(2022.5);
    TS_ASSERT_NEAR(m.h_nT[TS_IGRF_IDX(1, 1)], 4653.35, 1e-9);
    TS_ASSERT_NEAR(m.epoch_yr, 2020.0, 0.0);
    CU_ASSERT_EQUAL(ts_igrf14_model.nmax, 13);
    TS_ASSERT_NEAR(ts_igrf14_model.g_nT[TS_IGRF_IDX(1, 0)], -29350.0, 1e-9);
    ts_igrf_model_t bad;
    CU_ASSERT_EQUAL(ts_igrf_model_from_table(&ts_igrf14_table, 1899.9, &bad), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_model_from_table(&ts_igrf14_table, 2040.1, &bad), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_model_from_table(&ts_igrf14_table, NAN, &bad), TS_ERR_RANGE);
}

/* Secular variation: the field from the 2025 model at 2027.5 equals the one synthesised from
 * coefficients advanced by hand (g + 2.5 gdot), and is continuous across an epoch. */
static void test_secular_variation(void)
{
    ts_igrf_model_t adv = ts_igrf14_model;
    for (int k = 0; k < TS_IGRF_NCOEF; k++) {
        adv.g_nT[k] += 2.5 * adv.gdot_nTpyr[k];
        adv.h_nT[k] += 2.5 * adv.hdot_nTpyr[k];
    }
    adv.epoch_yr = 2027.5;
    ts_igrf_field_t a, b;
    CU_ASSERT_EQUAL(ts_igrf_geocentric(&ts_igrf14_model, 2027.5, 13, 0.5, 2.0, 6900.0, &a), TS_OK);
    CU_ASSERT_EQUAL(ts_igrf_geocentric(&adv, 2027.5, 13, 0.5, 2.0, 6900.0, &b), TS_OK);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(a.b_ned_nT[i], b.b_ned_nT[i], 1e-6);
    ts_igrf_model_t m1 = model_at(2019.999999), m2 = model_at(2020.0);
    ts_igrf_geocentric(&m1, 2019.999999, 13, -0.7, 4.0, 6600.0, &a);
    ts_igrf_geocentric(&m2, 2020.0, 13, -0.7, 4.0, 6600.0, &b);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(a.b_ned_nT[i], b.b_ned_nT[i], 1e-3);
}

/* Poles: finite, equal to the limit from just off the pole, ECEF field independent of the
 * longitude passed in; the ECEF entry on the polar axis. */
static void test_poles(void)
{
    const ts_igrf_model_t *m = &ts_igrf14_model;
    for (int s = -1; s <= 1; s += 2) {
        ts_igrf_field_t at, near, other;
        const double lat = s * TS_PI / 2;
        CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 13, lat, 0.3, 6800.0, &at), TS_OK);
        CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 13, lat - s * 1e-9, 0.3, 6800.0, &near),
                        TS_OK);
        CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 13, lat, 2.1, 6800.0, &other), TS_OK);
        for (int i = 0; i < 3; i++) {
            CU_ASSERT(isfinite(at.b_ned_nT[i]));
            TS_ASSERT_NEAR(at.b_ned_nT[i], near.b_ned_nT[i], 1e-3);
            TS_ASSERT_NEAR(at.b_ecef_nT[i], other.b_ecef_nT[i], 1e-6);
        }
        const double r[3] = {0.0, 0.0, s * 6800.0};
        double b[3];
        CU_ASSERT_EQUAL(ts_igrf_ecef(m, 2026.0, 13, r, b), TS_OK);
        for (int i = 0; i < 3; i++)
            TS_ASSERT_NEAR(b[i], at.b_ecef_nT[i], 1e-6);
        ts_igrf_field_t gd;
        CU_ASSERT_EQUAL(ts_igrf_geodetic(m, 2026.0, 13, lat, 0.3, 400.0, &gd), TS_OK);
        CU_ASSERT(isfinite(gd.b_ned_nT[0]) && isfinite(gd.b_ned_nT[2]));
    }
}

/* ECEF and ECI entries agree with the geocentric one rotated by hand. */
static void test_frames(void)
{
    const ts_igrf_model_t *m = &ts_igrf14_model;
    const double lat = 0.4, lon = -2.5, rr = 6900.0;
    ts_igrf_field_t f;
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 13, lat, lon, rr, &f), TS_OK);
    ts_m3_t A;
    ts_dcm_ned_from_ecef(lat, lon, &A);
    double ned[3];
    ts_m3_mul_v3(ned, &A, f.b_ecef_nT);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(ned[i], f.b_ned_nT[i], 1e-6);
    const double r[3] = {rr * cos(lat) * cos(lon), rr * cos(lat) * sin(lon), rr * sin(lat)};
    double b[3];
    CU_ASSERT_EQUAL(ts_igrf_ecef(m, 2026.0, 13, r, b), TS_OK);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(b[i], f.b_ecef_nT[i], 1e-6);
    /* ECI: rotate the ECEF position to ECI at t, evaluate, rotate back */
    ts_time_us_t t;
    ts_utc_t u = {2026, 3, 1, 6, 0, 0.0};
    CU_ASSERT_EQUAL_FATAL(ts_time_from_utc(&u, &t), TS_OK);
    ts_m3_t E;
    ts_dcm_ecef_from_eci(t, TS_EARTH_ROT_J2000, &E);
    double r_eci[3], b_eci[3], b_back[3];
    ts_m3_tmul_v3(r_eci, &E, r);
    CU_ASSERT_EQUAL(ts_igrf_eci(m, t, 13, r_eci, b_eci), TS_OK);
    ts_m3_mul_v3(b_back, &E, b_eci);
    double b_t[3];
    ts_igrf_ecef(m, ts_time_decimal_year(t), 13, r, b_t);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(b_back[i], b_t[i], 1e-6);
}

static void test_bad_input(void)
{
    const ts_igrf_model_t *m = &ts_igrf14_model;
    ts_igrf_field_t f, ref;
    memset(&f, 0x5a, sizeof f);
    ref = f;
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 0, 0.1, 0.1, 7000.0, &f), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 14, 0.1, 0.1, 7000.0, &f), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 13, NAN, 0.1, 7000.0, &f), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 13, 0.1, INFINITY, 7000.0, &f), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 13, 0.1, 0.1, 10.0, &f), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, NAN, 13, 0.1, 0.1, 7000.0, &f), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 13, 2.0, 0.1, 7000.0, &f), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_geodetic(m, 2026.0, 13, 0.1, 0.1, -500.0, &f), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_geocentric(NULL, 2026.0, 13, 0.1, 0.1, 7000.0, &f), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2026.0, 13, 0.1, 0.1, 7000.0, NULL), TS_ERR_ARG);
    CU_ASSERT(memcmp(&f, &ref, sizeof f) == 0);
    const double r_nan[3] = {NAN, 0.0, 7000.0}, r_in[3] = {10.0, 0.0, 0.0};
    double b[3] = {1, 2, 3};
    CU_ASSERT_EQUAL(ts_igrf_ecef(m, 2026.0, 13, r_nan, b), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_ecef(m, 2026.0, 13, r_in, b), TS_ERR_RANGE);
    CU_ASSERT(b[0] == 1 && b[1] == 2 && b[2] == 3);
    /* stale table: computed, flagged */
    CU_ASSERT_EQUAL(ts_igrf_geocentric(m, 2031.0, 13, 0.1, 0.1, 7000.0, &f), TS_ERR_LIMIT);
    CU_ASSERT(isfinite(f.b_ned_nT[2]));
}

/* Float build: within 2 nT of the double build over a grid of points and degrees. */
static void test_float_build(void)
{
    ts_igrf_model_f_t mf;
    ts_igrf_model_to_float(&ts_igrf14_model, &mf);
    double worst = 0.0;
    for (int i = 0; i < 200; i++) {
        const double lat = -1.5 + 0.015 * i, lon = -3.0 + 0.03 * i, rr = 6400.0 + 10.0 * i;
        const unsigned deg = 1U + (unsigned)(i % 13);
        const double r[3] = {rr * cos(lat) * cos(lon), rr * cos(lat) * sin(lon), rr * sin(lat)};
        const float rf[3] = {(float)r[0], (float)r[1], (float)r[2]};
        double b[3];
        float bf[3], bn[3];
        CU_ASSERT_EQUAL(ts_igrf_ecef(&ts_igrf14_model, 2027.3, deg, r, b), TS_OK);
        CU_ASSERT_EQUAL(ts_igrf_ecef_f(&mf, 2027.3f, deg, rf, bf), TS_OK);
        ts_igrf_field_t f;
        ts_igrf_geocentric(&ts_igrf14_model, 2027.3, deg, lat, lon, rr, &f);
        CU_ASSERT_EQUAL(
            ts_igrf_geocentric_f(&mf, 2027.3f, deg, (float)lat, (float)lon, (float)rr, bn), TS_OK);
        for (int k = 0; k < 3; k++) {
            worst = fmax(worst, fabs(bf[k] - b[k]));
            worst = fmax(worst, fabs(bn[k] - f.b_ned_nT[k]));
        }
    }
    printf("  float vs double worst %.3f nT\n", worst);
    CU_ASSERT(worst < 2.0);
    float b[3] = {1, 2, 3};
    const float bad[3] = {NAN, 0.0f, 7000.0f};
    CU_ASSERT_EQUAL(ts_igrf_ecef_f(&mf, 2027.0f, 13, bad, b), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_igrf_ecef_f(&mf, 2027.0f, 14, bad, b), TS_ERR_RANGE);
    CU_ASSERT(b[0] == 1.0f);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"reference values geocentric (igrf14syn) 0.01 nT", test_reference_geocentric},
        {"reference values geodetic (igrf14syn) 0.1 nT", test_reference_geodetic},
        {"degree 1 equals the hand-derived dipole", test_degree1_dipole},
        {"table epochs and interpolation", test_table_interpolation},
        {"secular variation", test_secular_variation},
        {"geographic poles", test_poles},
        {"NED/ECEF/ECI frames", test_frames},
        {"bad input refused, stale table flagged", test_bad_input},
        {"float build within 2 nT", test_float_build},
    };
    return TS_RUN_SUITE("igrf", cases);
}
