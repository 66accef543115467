/* topspin-ephem: the onboard ephemerides and Earth frames from the command line.
 *
 *   topspin-ephem --time ISO8601_UTC          one line for that instant (UTC, e.g.
 * 2026-03-20T12:00:00Z) topspin-ephem --batch                     stdin: one onboard time (TT us
 * since J2000) a line topspin-ephem --eclipse                   stdin: "t_us x y z" (ECI km) a line
 *
 * --time/--batch print: t_us sun_eci(3) sun_dist_km moon_eci_km(3) gmst_rad era_rad
 *   A_ecef_eci(9, row-major, J2000-consistent) A_ecef_eci(9, GMST only) pole_j2000(3)
 *   pole_of_date(3) decimal_year
 * --eclipse prints: t_us nu_conical kind_conical nu_cylindrical */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "topspin/ephem.h"

static void print_m3(const ts_m3_t *A)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            printf(" %.15e", A->m[i][j]);
}

static void line(ts_time_us_t t)
{
    double s[3], d, m[3], k0[3], k1[3];
    ts_m3_t A, B;
    ts_sun_eci(t, s, &d);
    ts_moon_pos_eci(t, m);
    ts_dcm_ecef_from_eci(t, TS_EARTH_ROT_J2000, &A);
    ts_dcm_ecef_from_eci(t, TS_EARTH_ROT_GMST_ONLY, &B);
    ts_ecliptic_pole_eci(t, false, k0);
    ts_ecliptic_pole_eci(t, true, k1);
    printf("%" PRId64 " %.15e %.15e %.15e %.6f %.6f %.6f %.6f %.15e %.15e", t, s[0], s[1], s[2], d,
           m[0], m[1], m[2], ts_gmst_rad(t), ts_era_rad(t));
    print_m3(&A);
    print_m3(&B);
    printf(" %.15e %.15e %.15e %.15e %.15e %.15e %.12f\n", k0[0], k0[1], k0[2], k1[0], k1[1], k1[2],
           ts_time_decimal_year(t));
}

static int eclipse_batch(void)
{
    char buf[256];
    while (fgets(buf, sizeof buf, stdin)) {
        long long t;
        double r[3], sun[3], nu_c, nu_y;
        ts_shadow_t kc, ky;
        if (sscanf(buf, "%lld %lf %lf %lf", &t, &r[0], &r[1], &r[2]) != 4)
            continue;
        ts_sun_pos_eci((ts_time_us_t)t, sun);
        if (ts_eclipse(r, sun, TS_SHADOW_CONICAL, &nu_c, &kc) != TS_OK ||
            ts_eclipse(r, sun, TS_SHADOW_CYLINDRICAL, &nu_y, &ky) != TS_OK) {
            printf("%lld nan -1 nan\n", t);
            continue;
        }
        printf("%lld %.12f %d %.1f\n", t, nu_c, (int)kc, nu_y);
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "--time") == 0) {
        ts_time_us_t t;
        if (ts_time_parse_iso8601(argv[2], &t) != TS_OK) {
            fprintf(stderr, "topspin-ephem: bad time %s\n", argv[2]);
            return 2;
        }
        line(t);
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "--batch") == 0) {
        char buf[128];
        while (fgets(buf, sizeof buf, stdin))
            line((ts_time_us_t)strtoll(buf, NULL, 10));
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "--eclipse") == 0)
        return eclipse_batch();
    fprintf(stderr, "usage: topspin-ephem --time ISO8601 | --batch | --eclipse\n");
    return 2;
}
