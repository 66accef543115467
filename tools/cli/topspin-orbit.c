/* topspin-orbit: propagate one state with the onboard propagator and print the final state.
 *
 * topspin-orbit [--epoch ISO8601] --r0 X Y Z --v0 VX VY VZ --duration S --step S
 *               --method rk4|dp54 [--regularized] [--force twobody,j2,j3,j4,sun,moon,drag]
 *               [--mu KM3S2] [--re KM] [--j2 VALUE] [--err-limit KM] [--body-update S]
 *               [--sundman 1|1.5|2] [--ephem onboard|mean] [--stats] [--print-constants]
 * prints "x y z vx vy vz" (km, km/s, GCRF/J2000) on one line. The step count is
 * round(duration/step) (the step is then duration/count); with --regularized it is the number
 * of fictitious-time steps (the step is the mean step in time), clock dt = (r/a)^p ds with
 * p = --sundman (default 1.5). Default forces: twobody.
 * Sun and Moon come from the onboard ephemeris (ephem.h), or with --ephem mean from the simple
 * model ts_orbit_bodies_mean that the Python reference re-implements (docs/orbit.md s2). --stats
 * adds a second line on stderr: steps and the largest DP5(4) monitor value. --epoch defaults to
 * J2000.0 (2000-01-01T12:00:00 TT, onboard time 0). Numbers are parsed strictly (cli_num.h): a
 * bad or out-of-range value names the option and its range. A state whose conic (two-body, --mu)
 * dips below --re (--v0 0 0 0 falls through the centre) is refused. --help prints the usage
 * (exit 0). Exit 0; 2 usage; 1 refused state; 3 the DP5(4) monitor exceeded --err-limit (the
 * state is still printed). */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "topspin/orbit.h"
#include "cli_num.h"

static ts_orbit_state_t g_state;

static void print_usage(FILE *f)
{
    fprintf(f, "usage: topspin-orbit [--epoch ISO8601] --r0 X Y Z --v0 VX VY VZ --duration S "
               "--step S --method rk4|dp54\n"
               "         [--regularized] [--force twobody,j2,j3,j4,sun,moon,drag] [--mu KM3/S2] "
               "[--re KM] [--j2 VALUE]\n"
               "         [--err-limit KM] [--body-update S] [--sundman 1|1.5|2] "
               "[--ephem onboard|mean] [--stats] [--print-constants] [--help]\n"
               "  --r0 km, --v0 km/s (GCRF/J2000); --duration, --step s; --epoch UTC, default "
               "J2000.0 = 2000-01-01T12:00:00 TT\n"
               "  prints \"x y z vx vy vz\" (km, km/s); exit 0 ok, 1 refused state, 2 usage, 3 "
               "DP5(4) monitor above --err-limit\n");
}

static int usage(const char *msg)
{
    if (msg[0])
        fprintf(stderr, "topspin-orbit: %s\n", msg);
    print_usage(stderr);
    return 2;
}

/* Strict numbers with the allowed range of each option (cli_num.h prints the message). */
static int opt_num(const char *opt, const char *v, double *out)
{
    static const struct {
        const char *opt;
        double lo, hi;
        const char *unit;
    } ranges[] = {
        {"--r0", -1e7, 1e7, "km"},         {"--v0", -1e3, 1e3, "km/s"},
        {"--duration", 1e-6, 1e10, "s"},   {"--step", 1e-6, 1e10, "s"},
        {"--mu", 1e-12, 1e12, "km^3/s^2"}, {"--re", 0.0, 1e6, "km"},
        {"--j2", -1.0, 1.0, ""},           {"--err-limit", 0.0, 1e9, "km"},
        {"--body-update", 0.0, 1e7, "s"},
    };
    for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++)
        if (!strcmp(opt, ranges[i].opt))
            return ts_cli_num(opt, v, ranges[i].lo, ranges[i].hi, ranges[i].unit, out);
    return -1;
}

/* Radius of the closest approach of the two-body conic through (r, v), km (0 for a radial or
 * zero-velocity state: it falls through the centre). */
static double periapsis_km(const double r[3], const double v[3], double mu)
{
    const double h[3] = {r[1] * v[2] - r[2] * v[1], r[2] * v[0] - r[0] * v[2],
                         r[0] * v[1] - r[1] * v[0]};
    const double h2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
    const double rn = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    const double rv = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
    if (!(h2 > 1e-12 * rn * rn * v2) || !(rn > 0.0))
        return 0.0; /* radial (or at rest): falls through the centre */
    double e[3];
    for (int k = 0; k < 3; k++)
        e[k] = ((v2 - mu / rn) * r[k] - rv * v[k]) / mu;
    const double en = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    const double rp = h2 / (mu * (1.0 + en));
    /* moving away from periapsis on an open orbit: the closest point is now */
    if (en >= 1.0 && rv >= 0.0)
        return rn;
    return rp < rn ? rp : rn;
}

static int parse_forces(const char *list, uint32_t *flags)
{
    static const struct {
        const char *name;
        uint32_t flag;
    } names[] = {{"twobody", 0},           {"j2", TS_ORBIT_F_J2},   {"j3", TS_ORBIT_F_J3},
                 {"j4", TS_ORBIT_F_J4},    {"sun", TS_ORBIT_F_SUN}, {"moon", TS_ORBIT_F_MOON},
                 {"drag", TS_ORBIT_F_DRAG}};
    char buf[128];
    if (strlen(list) >= sizeof buf)
        return -1;
    strcpy(buf, list);
    *flags = 0;
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        size_t i = 0;
        while (i < sizeof names / sizeof names[0] && strcmp(tok, names[i].name) != 0)
            i++;
        if (i == sizeof names / sizeof names[0])
            return -1;
        *flags |= names[i].flag;
    }
    return 0;
}

static void print_constants(const ts_orbit_config_t *c)
{
    const ts_orbit_forces_t *f = &c->forces;
    printf("mu_km3s2=%.17g\nre_km=%.17g\nj2=%.17g\nj3=%.17g\nj4=%.17g\n", f->mu_km3s2, f->re_km,
           f->j2, f->j3, f->j4);
    printf("mu_sun_km3s2=%.17g\nmu_moon_km3s2=%.17g\n", f->mu_sun_km3s2, f->mu_moon_km3s2);
    printf("drag_rho0_kgm3=%.17g\ndrag_h0_km=%.17g\ndrag_scale_km=%.17g\n", f->drag_rho0_kgm3,
           f->drag_h0_km, f->drag_scale_km);
    printf("drag_cda_m_m2kg=%.17g\nw_earth_radps=%.17g\nbody_update_s=%.17g\n", f->drag_cda_m_m2kg,
           f->w_earth_radps, c->body_update_s);
}

typedef struct {
    ts_orbit_config_t cfg;
    ts_orbit_uplink_t u0;
    double duration_s, step_s;
    int have_r, have_v, stats, print_const;
} cli_args_t;

/* Parses one option at argv[*i]; returns 0, or a usage message. */
static const char *parse_opt(cli_args_t *a, int argc, char **argv, int *i)
{
    const char *o = argv[*i];
    int need = 1;
    if (!strcmp(o, "--r0") || !strcmp(o, "--v0"))
        need = 3;
    else if (!strcmp(o, "--regularized") || !strcmp(o, "--stats") ||
             !strcmp(o, "--print-constants"))
        need = 0;
    if (*i + need >= argc) {
        fprintf(stderr, "topspin-orbit: %s: missing value%s\n", o,
                need == 3 ? "s (3 numbers)" : "");
        return "";
    }
    const char *v = argv[*i + 1];
    double x = 0.0;
    int bad = 0;
    if (!strcmp(o, "--epoch")) {
        bad = ts_time_parse_iso8601(v, &a->u0.t_us) != TS_OK;
    } else if (!strcmp(o, "--r0") || !strcmp(o, "--v0")) {
        double *dst = (o[2] == 'r') ? a->u0.r_eci_km : a->u0.v_eci_kmps;
        for (int k = 0; k < 3; k++)
            bad |= opt_num(o, argv[*i + 1 + k], &dst[k]);
        *(o[2] == 'r' ? &a->have_r : &a->have_v) = 1;
    } else if (!strcmp(o, "--method")) {
        bad = strcmp(v, "rk4") && strcmp(v, "dp54");
        a->cfg.method = strcmp(v, "dp54") ? TS_ORBIT_RK4 : TS_ORBIT_DP54;
    } else if (!strcmp(o, "--sundman")) {
        bad = strcmp(v, "1") && strcmp(v, "1.5") && strcmp(v, "2");
        a->cfg.sundman = !strcmp(v, "1")   ? TS_ORBIT_SUNDMAN_1
                         : !strcmp(v, "2") ? TS_ORBIT_SUNDMAN_2
                                           : TS_ORBIT_SUNDMAN_3_2;
    } else if (!strcmp(o, "--ephem")) {
        bad = strcmp(v, "onboard") && strcmp(v, "mean");
        a->cfg.ephem = strcmp(v, "mean") ? ts_orbit_bodies_onboard : ts_orbit_bodies_mean;
    } else if (!strcmp(o, "--force")) {
        bad = parse_forces(v, &a->cfg.forces.flags);
    } else if (!strcmp(o, "--regularized")) {
        a->cfg.regularized = true;
    } else if (!strcmp(o, "--stats")) {
        a->stats = 1;
    } else if (!strcmp(o, "--print-constants")) {
        a->print_const = 1;
    } else {
        if (!strcmp(o, "--duration") || !strcmp(o, "--step") || !strcmp(o, "--mu") ||
            !strcmp(o, "--re") || !strcmp(o, "--j2") || !strcmp(o, "--err-limit") ||
            !strcmp(o, "--body-update"))
            bad = opt_num(o, v, &x);
        if (!strcmp(o, "--duration"))
            a->duration_s = x;
        else if (!strcmp(o, "--step"))
            a->step_s = x;
        else if (!strcmp(o, "--mu"))
            a->cfg.forces.mu_km3s2 = x;
        else if (!strcmp(o, "--re"))
            a->cfg.forces.re_km = x;
        else if (!strcmp(o, "--j2"))
            a->cfg.forces.j2 = x;
        else if (!strcmp(o, "--err-limit"))
            a->cfg.err_limit_km = x;
        else if (!strcmp(o, "--body-update"))
            a->cfg.body_update_s = x;
        else {
            fprintf(stderr, "topspin-orbit: unknown option '%s'\n", o);
            return "";
        }
    }
    *i += need;
    if (bad && (!strcmp(o, "--method") || !strcmp(o, "--sundman") || !strcmp(o, "--ephem") ||
                !strcmp(o, "--force") || !strcmp(o, "--epoch")))
        fprintf(stderr, "topspin-orbit: %s: bad value '%s' (see the usage)\n", o, v);
    return bad ? "" : NULL;
}

int main(int argc, char **argv)
{
    cli_args_t a;
    memset(&a, 0, sizeof a);
    ts_orbit_config_default(&a.cfg);
    a.cfg.forces.flags = 0;
    a.cfg.min_radius_km = 0.0; /* the CLI checks any bound orbit (the validation is tested) */
    ts_cli_prog = "topspin-orbit";
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            print_usage(stdout);
            return 0;
        }
    }
    for (int i = 1; i < argc; i++) {
        const char *msg = parse_opt(&a, argc, argv, &i);
        if (msg)
            return usage(msg);
    }
    if (a.print_const) {
        print_constants(&a.cfg);
        if (!a.have_r)
            return 0;
    }
    if (!a.have_r || !a.have_v || !(a.duration_s > 0.0) || !(a.step_s > 0.0))
        return usage("--r0, --v0, --duration > 0 and --step > 0 are required");
    const double rp = periapsis_km(a.u0.r_eci_km, a.u0.v_eci_kmps, a.cfg.forces.mu_km3s2);
    if (!(rp >= a.cfg.forces.re_km)) {
        fprintf(stderr,
                "topspin-orbit: refused: the orbit through --r0/--v0 intersects the Earth "
                "(closest approach %.1f km < --re %.1f km)\n",
                rp, a.cfg.forces.re_km);
        return 1;
    }
    const double n = floor(a.duration_s / a.step_s + 0.5);
    if (n < 1.0 || n > 1e8)
        return usage("duration/step must be 1..1e8");
    double r[3], v[3], err_max = 0.0;
    uint32_t steps = 0;
    const ts_status_t st = ts_orbit_propagate(&g_state, &a.cfg, &a.u0, a.duration_s, (uint32_t)n, r,
                                              v, &steps, &err_max);
    if (st != TS_OK && st != TS_ERR_LIMIT) {
        fprintf(stderr,
                "topspin-orbit: refused --r0/--v0 (%s: the propagator takes a bound orbit above "
                "--re)\n",
                ts_status_name(st));
        return 1;
    }
    printf("%.17g %.17g %.17g %.17g %.17g %.17g\n", r[0], r[1], r[2], v[0], v[1], v[2]);
    if (a.stats)
        fprintf(stderr, "steps=%" PRIu32 " err_est_max_km=%.3e\n", steps, err_max);
    if (st == TS_ERR_LIMIT) {
        fprintf(stderr, "topspin-orbit: DP5(4) error monitor exceeded %.3g km\n",
                a.cfg.err_limit_km);
        return 3;
    }
    return 0;
}
