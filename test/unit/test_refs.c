/* Onboard reference layer (include/topspin/refs.h): sources, validity, ages, rates.
 * Independent references: the official piecewise-linear IGRF synthesis of the whole table
 * (ts_igrf_model_from_table over ts_igrf14_table, itself checked against the official test values
 * and ppigrf in test_igrf.c), the IAU 1976 obliquity for the J2000 ecliptic pole, and hand
 * arithmetic for the extrapolation and the Sun parallax. */
#include <math.h>
#include <string.h>
#include "topspin/ephem.h"
#include "topspin/math.h"
#include "topspin/refs.h"
#include "ts_test.h"

/* 2022-07-02T12:00:00 TT (inside the DGRF 2020 - IGRF 2025 interval) */
static const ts_time_us_t T2022 = INT64_C(710035200000000);

static ts_refs_config_t config(void)
{
    ts_refs_config_t c;
    memset(&c, 0, sizeof c);
    c.field_degree = 13;
    c.max_age_us = 10 * TS_US_PER_S;
    return c;
}

static ts_refs_input_t orbit_input(ts_time_us_t t_us, double x, double y, double z)
{
    ts_refs_input_t in;
    memset(&in, 0, sizeof in);
    in.orbit_valid = true;
    in.orbit_t_us = t_us;
    ts_v3_set(in.orbit_r_eci_km, x, y, z);
    return in;
}

static void test_model_choice_by_date(void)
{
    ts_status_t v;
    double age;
    CU_ASSERT_PTR_EQUAL(ts_refs_field_model(NULL, 2022.5, &v, &age), &ts_igrf14_model_prev);
    CU_ASSERT_EQUAL(v, TS_OK);
    CU_ASSERT_PTR_EQUAL(ts_refs_field_model(NULL, 2027.0, &v, &age), &ts_igrf14_model);
    CU_ASSERT_EQUAL(v, TS_OK);
    CU_ASSERT_PTR_EQUAL(ts_refs_field_model(NULL, 2031.5, &v, &age), &ts_igrf14_model);
    CU_ASSERT_EQUAL(v, TS_ERR_LIMIT); /* beyond the secular-variation range: stale */
    TS_ASSERT_NEAR(age, 1.5, 1e-12);
    CU_ASSERT_PTR_NULL(ts_refs_field_model(NULL, 2019.9, &v, &age)); /* older than carried */
    CU_ASSERT_PTR_NULL(ts_refs_field_model(NULL, NAN, &v, &age));
}

/* A 2022 date gets a valid field equal to the official synthesis of the whole table (issue 20:
 * the INTERBALL app refused any date before 2025). */
static void test_2022_field_equals_official_synthesis(void)
{
    ts_refs_config_t c = config();
    ts_refs_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_refs_init(&s, &c), TS_OK);
    ts_refs_input_t in = orbit_input(T2022, 4000.0, -3000.0, 5000.0);
    ts_refs_output_t out;
    CU_ASSERT_EQUAL(ts_refs_step(&s, &c, T2022, &in, &out), TS_OK);
    CU_ASSERT(out.field_valid && !out.field_stale);
    CU_ASSERT_EQUAL(out.field_source, TS_REFS_SRC_MODEL);
    CU_ASSERT_EQUAL(out.pos_source, TS_REFS_SRC_ORBIT);
    static ts_igrf_model_t m;
    CU_ASSERT_EQUAL_FATAL(
        ts_igrf_model_from_table(&ts_igrf14_table, ts_time_decimal_year(T2022), &m), TS_OK);
    double b_ref[3];
    CU_ASSERT_EQUAL(ts_igrf_eci(&m, T2022, 13, in.orbit_r_eci_km, b_ref), TS_OK);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(out.b_eci_nT[i], b_ref[i], 1e-6);
    TS_ASSERT_NEAR(out.alt_km, sqrt(16.0e6 + 9.0e6 + 25.0e6) - 6378.137, 1e-9);
}

static void test_stale_and_missing_field(void)
{
    ts_refs_config_t c = config();
    ts_refs_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_refs_init(&s, &c), TS_OK);
    /* 2031-07-02: beyond the forecast's end; the field is still given, flagged stale */
    const ts_time_us_t t2031 = T2022 + (ts_time_us_t)(9.0 * 365.25 * 86400.0) * TS_US_PER_S;
    ts_refs_input_t in = orbit_input(t2031, 7000.0, 0.0, 0.0);
    ts_refs_output_t out;
    (void)ts_refs_step(&s, &c, t2031, &in, &out);
    CU_ASSERT(out.field_valid && out.field_stale);
    CU_ASSERT(out.model_age_yr > 1.4 && out.model_age_yr < 1.6);
    /* 2015: no carried interval: no field at all, never the 2020 one pushed backwards */
    ts_refs_reset(&s);
    const ts_time_us_t t2015 = T2022 - (ts_time_us_t)(7.0 * 365.25 * 86400.0) * TS_US_PER_S;
    in = orbit_input(t2015, 7000.0, 0.0, 0.0);
    (void)ts_refs_step(&s, &c, t2015, &in, &out);
    CU_ASSERT(!out.field_valid);
    CU_ASSERT(out.pos_valid);
}

/* Field every 1 s, linearly extrapolated in between from the last two evaluations. */
static void test_field_rate_and_extrapolation(void)
{
    ts_refs_config_t c = config();
    c.field_period_us = TS_US_PER_S;
    c.field_extrapolate = true;
    ts_refs_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_refs_init(&s, &c), TS_OK);
    ts_refs_output_t out0, out1, out15;
    ts_refs_input_t in = orbit_input(T2022, 7000.0, 0.0, 0.0);
    (void)ts_refs_step(&s, &c, T2022, &in, &out0);
    in = orbit_input(T2022 + TS_US_PER_S, 7000.0, 7.5, 0.0);
    (void)ts_refs_step(&s, &c, T2022 + TS_US_PER_S, &in, &out1);
    /* at 1.5 s the position moved on, but the field is not re-evaluated: b1 + 0.5 (b1 - b0) */
    in = orbit_input(T2022 + 3 * TS_US_PER_S / 2, 7000.0, 11.25, 0.0);
    (void)ts_refs_step(&s, &c, T2022 + 3 * TS_US_PER_S / 2, &in, &out15);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(out15.b_eci_nT[i],
                       out1.b_eci_nT[i] + 0.5 * (out1.b_eci_nT[i] - out0.b_eci_nT[i]), 1e-9);
    TS_ASSERT_NEAR(out15.field_age_s, 0.5, 1e-12);
}

/* The reference block wins over the onboard models, item by item; a stale orbit is refused. */
static void test_sources_and_ages(void)
{
    ts_refs_config_t c = config();
    ts_refs_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_refs_init(&s, &c), TS_OK);
    ts_refs_input_t in = orbit_input(T2022, 7000.0, 0.0, 0.0);
    in.block_sun_valid = true;
    ts_v3_set(in.block_sun_eci, 0.0, 2.0, 0.0); /* not unit: normalised */
    ts_refs_output_t out;
    CU_ASSERT_EQUAL(ts_refs_step(&s, &c, T2022, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(out.sun_source, TS_REFS_SRC_BLOCK);
    TS_ASSERT_NEAR(out.sun_eci[1], 1.0, 1e-15);
    CU_ASSERT_EQUAL(out.field_source, TS_REFS_SRC_MODEL);
    in.block_pos_valid = true;
    ts_v3_set(in.block_r_eci_km, 0.0, 8000.0, 0.0);
    (void)ts_refs_step(&s, &c, T2022, &in, &out);
    CU_ASSERT_EQUAL(out.pos_source, TS_REFS_SRC_BLOCK);
    TS_ASSERT_NEAR(out.r_eci_km[1], 8000.0, 0.0);
    /* an orbit position 11 s old (limit 10 s) and no block: no position, no model vectors */
    in = orbit_input(T2022 - 11 * TS_US_PER_S, 7000.0, 0.0, 0.0);
    CU_ASSERT_EQUAL(ts_refs_step(&s, &c, T2022, &in, &out), TS_ERR_INVALID_INPUT);
    CU_ASSERT(!out.pos_valid && !out.field_valid);
    CU_ASSERT(out.sun_valid); /* the geocentric Sun needs no position */
    /* a position tagged in the future is refused too */
    in = orbit_input(T2022 + 1, 7000.0, 0.0, 0.0);
    CU_ASSERT_EQUAL(ts_refs_step(&s, &c, T2022, &in, &out), TS_ERR_INVALID_INPUT);
}

/* Sun from the spacecraft: the geocentric direction shifted by the parallax |r| / AU. */
static void test_sun_parallax(void)
{
    ts_refs_config_t c = config();
    c.field_degree = 0;
    ts_refs_state_t s;
    ts_refs_output_t geo, sc;
    double rs[3], n[3];
    (void)ts_sun_pos_eci(T2022, rs);
    ts_v3_unit(n, rs);
    /* a spacecraft 200,000 km from the Earth at right angles to the Sun line */
    double r[3] = {-n[1], n[0], 0.0};
    ts_v3_unit(r, r);
    ts_v3_scale(r, 2.0e5, r);
    ts_refs_input_t in = orbit_input(T2022, r[0], r[1], r[2]);
    CU_ASSERT_EQUAL_FATAL(ts_refs_init(&s, &c), TS_OK);
    CU_ASSERT_EQUAL(ts_refs_step(&s, &c, T2022, &in, &geo), TS_OK);
    c.sun_from_spacecraft = true;
    CU_ASSERT_EQUAL_FATAL(ts_refs_init(&s, &c), TS_OK);
    CU_ASSERT_EQUAL(ts_refs_step(&s, &c, T2022, &in, &sc), TS_OK);
    TS_ASSERT_NEAR(ts_v3_angle(geo.sun_eci, sc.sun_eci), atan(2.0e5 / ts_v3_norm(rs)), 1e-9);
    CU_ASSERT(!geo.field_valid); /* degree 0: no onboard field model */
}

/* Ecliptic pole: J2000 = (0, -sin eps0, cos eps0), eps0 = 84381.448" (IAU 1976); of date moved. */
static void test_ecliptic_pole(void)
{
    ts_refs_config_t c = config();
    ts_refs_state_t s;
    ts_refs_output_t out;
    ts_refs_input_t in = orbit_input(T2022, 7000.0, 0.0, 0.0);
    CU_ASSERT_EQUAL_FATAL(ts_refs_init(&s, &c), TS_OK);
    (void)ts_refs_step(&s, &c, T2022, &in, &out);
    const double eps0 = 84381.448 / 3600.0 * TS_DEG2RAD;
    TS_ASSERT_NEAR(out.pole_eci[0], 0.0, 1e-15);
    TS_ASSERT_NEAR(out.pole_eci[1], -sin(eps0), 1e-12);
    TS_ASSERT_NEAR(out.pole_eci[2], cos(eps0), 1e-12);
    double j2000[3];
    ts_v3_copy(j2000, out.pole_eci);
    c.pole_of_date = true;
    (void)ts_refs_step(&s, &c, T2022, &in, &out);
    /* 22.5 years of ecliptic motion, 47.0"/century (Lieske et al. 1977): ~10.6" */
    const double moved_arcsec = ts_v3_angle(j2000, out.pole_eci) * TS_RAD2DEG * 3600.0;
    TS_ASSERT_NEAR(moved_arcsec, 47.0 * 0.225, 0.5);
}

static void test_bad_arguments(void)
{
    ts_refs_config_t c = config();
    ts_refs_state_t s;
    c.field_degree = 14;
    CU_ASSERT_EQUAL(ts_refs_init(&s, &c), TS_ERR_RANGE);
    c = config();
    c.field_period_us = -1;
    CU_ASSERT_EQUAL(ts_refs_init(&s, &c), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_refs_init(NULL, &c), TS_ERR_ARG);
    c = config();
    CU_ASSERT_EQUAL_FATAL(ts_refs_init(&s, &c), TS_OK);
    ts_refs_input_t in = orbit_input(T2022, NAN, 0.0, 0.0);
    ts_refs_output_t out;
    CU_ASSERT_EQUAL(ts_refs_step(&s, &c, T2022, &in, &out), TS_ERR_INVALID_INPUT);
    CU_ASSERT(!out.pos_valid && !out.field_valid);
    CU_ASSERT_EQUAL(ts_refs_step(&s, &c, T2022, NULL, &out), TS_ERR_ARG);
}

/* Issue 20, IGRF validity: a date inside the definitive range (DGRF 1900-2020) is valid when its
 * interval is carried (here uplinked: the 1965-1970 interval of the table), never stale; only a
 * date beyond the newest carried interval's secular-variation range is stale. */
static void test_definitive_range_is_valid(void)
{
    static ts_igrf_model_t m1965, m2020;
    CU_ASSERT_EQUAL_FATAL(ts_igrf_model_from_table(&ts_igrf14_table, 1965.5, &m1965), TS_OK);
    CU_ASSERT_EQUAL_FATAL(ts_igrf_model_from_table(&ts_igrf14_table, 2020.5, &m2020), TS_OK);
    CU_ASSERT(m1965.valid_from_yr == 1965.0 && m1965.valid_to_yr == 1970.0);
    const ts_igrf_model_t *const list[] = {&m1965, &m2020, NULL};
    ts_status_t v;
    double age = -1.0;
    CU_ASSERT_PTR_EQUAL(ts_refs_field_model(list, 1967.25, &v, &age), &m1965);
    CU_ASSERT(v == TS_OK && age == 0.0);
    /* between the carried intervals (1970-2020 not carried): no field, not a stale one */
    CU_ASSERT_PTR_NULL(ts_refs_field_model(list, 1990.0, &v, &age));
    CU_ASSERT_EQUAL(v, TS_ERR_RANGE);
    CU_ASSERT_PTR_EQUAL(ts_refs_field_model(list, 2020.0, &v, &age), &m2020);
    CU_ASSERT_EQUAL(v, TS_OK);
    CU_ASSERT_PTR_EQUAL(ts_refs_field_model(list, 2027.0, &v, &age), &m2020);
    CU_ASSERT_EQUAL(v, TS_ERR_LIMIT); /* beyond 2025, the newest carried interval's end */
    TS_ASSERT_NEAR(age, 2.0, 1e-12);
    /* through the module: a 1967 date with that list is a valid field, not stale */
    ts_refs_config_t c = config();
    c.field_models = list;
    ts_refs_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_refs_init(&s, &c), TS_OK);
    const ts_time_us_t t1967 = T2022 - (ts_time_us_t)(55.25 * 365.25 * 86400.0) * TS_US_PER_S;
    ts_refs_input_t in = orbit_input(t1967, 7000.0, 0.0, 0.0);
    ts_refs_output_t out;
    (void)ts_refs_step(&s, &c, t1967, &in, &out);
    CU_ASSERT(out.field_valid && !out.field_stale);
}

int main(void)
{
    const ts_test_case_t cases[] = {
        {"field model chosen by date", test_model_choice_by_date},
        {"2022 field equals the official synthesis", test_2022_field_equals_official_synthesis},
        {"stale and missing field", test_stale_and_missing_field},
        {"definitive range valid, only beyond the SV range stale", test_definitive_range_is_valid},
        {"field rate and extrapolation", test_field_rate_and_extrapolation},
        {"sources and ages", test_sources_and_ages},
        {"Sun parallax", test_sun_parallax},
        {"ecliptic pole J2000 and of date", test_ecliptic_pole},
        {"bad arguments", test_bad_arguments},
    };
    return TS_RUN_SUITE("refs", cases);
}
