/* Onboard time: epoch, leap seconds, Julian dates and decimal years against hand-derived values
 * (J2000.0 = 2000-01-01T11:58:55.816 UTC; TAI-UTC = 37 s since 2017-01-01; IGRF decimal year). */
#include "topspin/time.h"
#include "ts_test.h"

static ts_time_us_t from(int y, int mo, int d, int h, int mi, double s)
{
    ts_utc_t u = {y, mo, d, h, mi, s};
    ts_time_us_t t = 0;
    CU_ASSERT_EQUAL(ts_time_from_utc(&u, &t), TS_OK);
    return t;
}

static void test_epoch(void)
{
    CU_ASSERT_EQUAL(from(2000, 1, 1, 11, 58, 55.816), 0);
    TS_ASSERT_NEAR(ts_time_jd_tt(0), 2451545.0, 0);
    /* 2026-01-01T00:00:00 UTC = JD 2461041.5 UTC; TT = UTC + 37 + 32.184 s */
    ts_time_us_t t = from(2026, 1, 1, 0, 0, 0);
    TS_ASSERT_NEAR(ts_time_jd_tt(t), 2461041.5 + 69.184 / 86400.0, 1e-9);
    TS_ASSERT_NEAR(ts_time_days_ut1(t), 2461041.5 - 2451545.0, 1e-9);
    CU_ASSERT_EQUAL(ts_time_tai_minus_utc(t), 37);
    CU_ASSERT_EQUAL(ts_time_tai_minus_utc(from(1995, 6, 1, 0, 0, 0)), 29);
}

static void test_leap_second(void)
{
    /* 2016-12-31T23:59:60 exists: 23:59:59 -> 23:59:60 -> 00:00:00 are one second apart */
    ts_time_us_t a = from(2016, 12, 31, 23, 59, 59), b = from(2016, 12, 31, 23, 59, 60.0),
                 c = from(2017, 1, 1, 0, 0, 0);
    CU_ASSERT_EQUAL(b - a, TS_US_PER_S);
    CU_ASSERT_EQUAL(c - b, TS_US_PER_S);
    ts_utc_t u;
    CU_ASSERT_EQUAL(ts_time_to_utc(b + 500000, &u), TS_OK);
    CU_ASSERT_EQUAL(u.year, 2016);
    CU_ASSERT_EQUAL(u.hour, 23);
    CU_ASSERT_EQUAL(u.minute, 59);
    TS_ASSERT_NEAR(u.second, 60.5, 1e-9);
    CU_ASSERT_EQUAL(ts_time_to_utc(c, &u), TS_OK);
    CU_ASSERT_EQUAL(u.year, 2017);
    CU_ASSERT_EQUAL(u.day, 1);
    TS_ASSERT_NEAR(u.second, 0, 1e-9);
}

static void test_roundtrip(void)
{
    /* every 7.3 days from 1972 to 2050 at an odd time of day */
    ts_time_us_t t = from(1972, 1, 1, 0, 0, 0);
    for (int i = 0; i < 4000; i++, t += (ts_time_us_t)(7.3 * 86400e6) + 123457) {
        ts_utc_t u;
        CU_ASSERT_EQUAL(ts_time_to_utc(t, &u), TS_OK);
        ts_time_us_t back = 0;
        CU_ASSERT_EQUAL(ts_time_from_utc(&u, &back), TS_OK);
        CU_ASSERT_EQUAL(back, t);
    }
}

static void test_decimal_year_and_parse(void)
{
    /* 2020 is a leap year: 2 July 12:00 = day 184 -> 2020 + (183 + 0.5)/366 */
    TS_ASSERT_NEAR(ts_time_decimal_year(from(2020, 7, 2, 12, 0, 0)), 2020.5013661202186, 1e-12);
    TS_ASSERT_NEAR(ts_time_decimal_year(from(2025, 1, 1, 0, 0, 0)), 2025.0, 1e-12);
    ts_time_us_t t;
    CU_ASSERT_EQUAL(ts_time_parse_iso8601("2020-07-02T12:00:00Z", &t), TS_OK);
    CU_ASSERT_EQUAL(t, from(2020, 7, 2, 12, 0, 0));
    CU_ASSERT_EQUAL(ts_time_parse_iso8601("2020-07-02T12:00:00.25", &t), TS_OK);
    CU_ASSERT_EQUAL(t, from(2020, 7, 2, 12, 0, 0) + 250000);
    CU_ASSERT_EQUAL(ts_time_parse_iso8601("2020-02-30T00:00:00", &t), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_time_parse_iso8601("2020-07-02T12:00:00X", &t), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_time_parse_iso8601("1969-07-20T20:17:00", &t), TS_ERR_ARG);
    ts_utc_t bad = {2021, 13, 1, 0, 0, 0};
    CU_ASSERT_EQUAL(ts_time_from_utc(&bad, &t), TS_ERR_RANGE);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"epoch and Julian dates", test_epoch},
        {"leap second", test_leap_second},
        {"UTC round trip 1972-2050", test_roundtrip},
        {"decimal year and ISO 8601", test_decimal_year_and_parse},
    };
    return TS_RUN_SUITE("time", cases);
}
