/* Onboard time conversions (definitions in include/topspin/time.h). */
#include <math.h>
#include <stddef.h>
#include <stdbool.h>
#include "topspin/time.h"

/* Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil). */
static int64_t days_from_civil(int64_t y, int64_t m, int64_t d)
{
    y -= (m <= 2) ? 1 : 0;
    int64_t era = (y >= 0 ? y : y - 399) / 400;
    int64_t yoe = y - era * 400;
    int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + doe - 719468;
}

static void civil_from_days(int64_t z, int *y, int *m, int *d)
{
    z += 719468;
    int64_t era = (z >= 0 ? z : z - 146096) / 146097;
    int64_t doe = z - era * 146097;
    int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    int64_t yy = yoe + era * 400;
    int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    int64_t mp = (5 * doy + 2) / 153;
    *d = (int)(doy - (153 * mp + 2) / 5 + 1);
    *m = (int)(mp < 10 ? mp + 3 : mp - 9);
    *y = (int)(yy + (*m <= 2));
}

/* Leap-second table: from this UTC day (days since 1970) on, TAI-UTC = value. */
static const struct {
    int32_t day;
    uint8_t tai_utc;
} k_leap[] = {
    {730, 10},   {912, 11},   {1096, 12},  {1461, 13},  {1826, 14},  {2191, 15},  {2557, 16},
    {2922, 17},  {3287, 18},  {3652, 19},  {4199, 20},  {4564, 21},  {4929, 22},  {5660, 23},
    {6574, 24},  {7305, 25},  {7670, 26},  {8217, 27},  {8582, 28},  {8947, 29},  {9496, 30},
    {10043, 31}, {10592, 32}, {13149, 33}, {14245, 34}, {15522, 35}, {16617, 36}, {17167, 37},
};
#define N_LEAP (sizeof k_leap / sizeof k_leap[0])
#define J2000_UNIX_S INT64_C(946728000) /* 2000-01-01T12:00:00 as naive seconds since 1970 */

static int tai_utc_for_utc_day(int64_t day)
{
    int v = 10;
    for (size_t i = 0; i < N_LEAP; i++) {
        if (day >= k_leap[i].day) {
            v = k_leap[i].tai_utc;
        }
    }
    return v;
}

static int days_in_month(int y, int m)
{
    static const int dm[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    return (m == 2 && leap) ? 29 : dm[m - 1];
}

ts_status_t ts_time_from_utc(const ts_utc_t *u, ts_time_us_t *t_us)
{
    if (!u || !t_us) {
        return TS_ERR_ARG;
    }
    if (u->year < 1972 || u->year > 9999 || u->month < 1 || u->month > 12 || u->day < 1 ||
        u->day > days_in_month(u->year, u->month) || u->hour < 0 || u->hour > 23 || u->minute < 0 ||
        u->minute > 59 || !(u->second >= 0.0) || !(u->second < 61.0)) {
        return TS_ERR_RANGE;
    }
    int64_t day = days_from_civil(u->year, u->month, u->day);
    int64_t naive_s =
        day * 86400 + (int64_t)u->hour * 3600 + (int64_t)u->minute * 60 - J2000_UNIX_S;
    int64_t sec_us = (int64_t)llround(u->second * 1e6);
    int dat = tai_utc_for_utc_day(day);
    *t_us = (naive_s + dat) * TS_US_PER_S + sec_us + INT64_C(32184000);
    return TS_OK;
}

ts_status_t ts_time_to_utc(ts_time_us_t t_us, ts_utc_t *u)
{
    if (!u) {
        return TS_ERR_ARG;
    }
    int64_t tai_us = t_us - INT64_C(32184000);
    /* find TAI-UTC: the largest table entry whose change instant (in TAI) is <= tai */
    int dat = 10;
    int in_leap = 0;
    for (size_t i = 0; i < N_LEAP; i++) {
        int64_t change_tai_us =
            ((int64_t)k_leap[i].day * 86400 - J2000_UNIX_S + k_leap[i].tai_utc) * TS_US_PER_S;
        if (tai_us >= change_tai_us) {
            dat = k_leap[i].tai_utc;
        } else if (i > 0u && tai_us >= change_tai_us - TS_US_PER_S) {
            in_leap = 1; /* inside the inserted second 23:59:60 */
        } else {
            /* no other case: nothing to do */
        }
    }
    int64_t naive_us =
        tai_us - ((int64_t)dat + (int64_t)in_leap) * TS_US_PER_S + J2000_UNIX_S * TS_US_PER_S;
    int64_t day = naive_us >= 0 ? naive_us / TS_US_PER_DAY : -((-naive_us - 1) / TS_US_PER_DAY) - 1;
    int64_t us_of_day = naive_us - day * TS_US_PER_DAY;
    if (in_leap != 0) {
        day -= 0; /* naive time is 23:59:59.x; shown as 23:59:60.x below */
    }
    civil_from_days(day, &u->year, &u->month, &u->day);
    u->hour = (int)(us_of_day / INT64_C(3600000000));
    u->minute = (int)((us_of_day / INT64_C(60000000)) % 60);
    u->second = (double)(us_of_day % INT64_C(60000000)) / 1e6 + (in_leap ? 1.0 : 0.0);
    return (u->year < 1972) ? TS_ERR_RANGE : TS_OK;
}

int ts_time_tai_minus_utc(ts_time_us_t t_us)
{
    ts_utc_t u;
    if (ts_time_to_utc(t_us, &u) != TS_OK) {
        return 10;
    }
    return tai_utc_for_utc_day(days_from_civil(u.year, u.month, u.day));
}

double ts_time_jd_tt(ts_time_us_t t_us)
{
    return TS_JD_J2000 + (double)t_us / (double)TS_US_PER_DAY;
}

double ts_time_centuries_tt(ts_time_us_t t_us)
{
    return (double)t_us / (double)TS_US_PER_DAY / 36525.0;
}

double ts_time_days_ut1(ts_time_us_t t_us)
{
    int64_t utc_us = t_us - INT64_C(32184000) - (int64_t)ts_time_tai_minus_utc(t_us) * TS_US_PER_S;
    return (double)utc_us / (double)TS_US_PER_DAY;
}

double ts_time_decimal_year(ts_time_us_t t_us)
{
    ts_utc_t u;
    (void)ts_time_to_utc(t_us, &u);
    int64_t d0 = days_from_civil(u.year, 1, 1);
    int64_t d = days_from_civil(u.year, u.month, u.day);
    double ndays = (double)(days_from_civil(u.year + 1, 1, 1) - d0);
    double frac = (u.hour * 3600.0 + u.minute * 60.0 + fmin(u.second, 59.999999)) / 86400.0;
    return u.year + ((double)(d - d0) + frac) / ndays;
}

static int parse_uint(const char **p, int ndig, int *out)
{
    int v = 0;
    for (int i = 0; i < ndig; i++) {
        char c = (*p)[i];
        if (c < '0' || c > '9') {
            return 0;
        }
        v = (v * 10) + ((int)c - (int)'0');
    }
    *p += ndig;
    *out = v;
    return 1;
}

ts_status_t ts_time_parse_iso8601(const char *s, ts_time_us_t *t_us)
{
    if (!s || !t_us) {
        return TS_ERR_ARG;
    }
    ts_utc_t u = {0, 0, 0, 0, 0, 0.0};
    int sec = 0;
    const char *p = s;
    if (!parse_uint(&p, 4, &u.year) || *p++ != '-' || !parse_uint(&p, 2, &u.month) || *p++ != '-' ||
        !parse_uint(&p, 2, &u.day)) {
        return TS_ERR_ARG;
    }
    if (*p == 'T' || *p == ' ') {
        p++;
        if (!parse_uint(&p, 2, &u.hour) || *p++ != ':' || !parse_uint(&p, 2, &u.minute)) {
            return TS_ERR_ARG;
        }
        if (*p == ':') {
            p++;
            if (!parse_uint(&p, 2, &sec)) {
                return TS_ERR_ARG;
            }
        }
    }
    double frac = 0.0, scale = 0.1;
    if (*p == '.') {
        p++;
        if (*p < '0' || *p > '9') {
            return TS_ERR_ARG;
        }
        while (*p >= '0' && *p <= '9') {
            const int digit = (int)*p - (int)'0';
            frac += (double)digit * scale;
            scale *= 0.1;
            p++;
        }
    }
    if (*p == 'Z') {
        p++;
    }
    if (*p != '\0') {
        return TS_ERR_ARG;
    }
    u.second = (double)sec + frac;
    ts_status_t st = ts_time_from_utc(&u, t_us);
    return st == TS_OK ? TS_OK : TS_ERR_ARG;
}
