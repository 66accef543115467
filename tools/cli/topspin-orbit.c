/* topspin-orbit: propagate one state with the onboard propagator and print the final state.
 *
 * topspin-orbit --epoch ISO8601 --r0 X Y Z --v0 VX VY VZ --duration S --step S
 *               --method rk4|dp54 [--regularized] [--force twobody,j2,j3,j4,sun,moon,drag]
 *               [--mu KM3S2] [--re KM] [--j2 VALUE] [--err-limit KM] [--body-update S]
 *               [--sundman 1|1.5|2] [--ephem onboard|mean] [--stats] [--print-constants]
 * prints "x y z vx vy vz" (km, km/s, GCRF/J2000) on one line. The step count is
 * round(duration/step) (the step is then duration/count); with --regularized it is the number
 * of fictitious-time steps (the step is the mean step in time), clock dt = (r/a)^p ds with
 * p = --sundman (default 1.5). Default forces: twobody.
 * Sun and Moon come from the onboard ephemeris (ephem.h), or with --ephem mean from the simple
 * model ts_orbit_bodies_mean that the Python reference re-implements (docs/orbit.md s2). --stats
 * adds a second line on stderr: steps and the largest DP5(4) monitor value. Exit 0; 2 usage; 1
 * refused state; 3 the DP5(4) monitor exceeded --err-limit (the state is still printed). */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "topspin/orbit.h"

static ts_orbit_state_t g_state;

static int usage(const char *msg)
{
    fprintf(stderr, "topspin-orbit: %s\n", msg);
    fprintf(stderr, "usage: topspin-orbit --epoch ISO8601 --r0 X Y Z --v0 VX VY VZ --duration S "
                    "--step S --method rk4|dp54 [--regularized] "
                    "[--force twobody,j2,j3,j4,sun,moon,drag] [--mu KM3S2] [--re KM] "
                    "[--j2 VALUE] [--err-limit KM] [--body-update S] [--sundman 1|1.5|2] "
                    "[--ephem onboard|mean] "
                    "[--stats] "
                    "[--print-constants]\n");
    return 2;
}

static int parse_double(const char *s, double *out)
{
    char *end;
    *out = strtod(s, &end);
    return (end != s && *end == '\0' && isfinite(*out)) ? 0 : -1;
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
    if (*i + need >= argc)
        return "missing option value";
    const char *v = argv[*i + 1];
    double x = 0.0;
    int bad = 0;
    if (!strcmp(o, "--epoch")) {
        bad = ts_time_parse_iso8601(v, &a->u0.t_us) != TS_OK;
    } else if (!strcmp(o, "--r0") || !strcmp(o, "--v0")) {
        double *dst = (o[2] == 'r') ? a->u0.r_eci_km : a->u0.v_eci_kmps;
        for (int k = 0; k < 3; k++)
            bad |= parse_double(argv[*i + 1 + k], &dst[k]);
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
        bad = parse_double(v, &x);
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
        else
            return "unknown option";
    }
    *i += need;
    return bad ? "bad option value" : NULL;
}

int main(int argc, char **argv)
{
    cli_args_t a;
    memset(&a, 0, sizeof a);
    ts_orbit_config_default(&a.cfg);
    a.cfg.forces.flags = 0;
    a.cfg.min_radius_km = 0.0; /* the CLI checks any bound orbit (the validation is tested) */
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
    const double n = floor(a.duration_s / a.step_s + 0.5);
    if (n < 1.0 || n > 1e8)
        return usage("duration/step must be 1..1e8");
    double r[3], v[3], err_max = 0.0;
    uint32_t steps = 0;
    const ts_status_t st = ts_orbit_propagate(&g_state, &a.cfg, &a.u0, a.duration_s, (uint32_t)n, r,
                                              v, &steps, &err_max);
    if (st != TS_OK && st != TS_ERR_LIMIT) {
        fprintf(stderr, "topspin-orbit: refused: %s\n", ts_status_name(st));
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
