/* topspin-busdrv: a pure bus exerciser on the lockstep link (no physics: the closed loop is
 * topspin-sim --bus): a fixed sensor pattern (attitude turning at a constant rate in a constant
 * inertial field and Sun, perfect sensors) goes out frame by frame, whatever the flight side
 * commands; the commands and telemetry fields are recorded and digested.
 *
 * Usage: topspin-busdrv (--loopback [--app NAME] | --can IFACE | --slcan PATH)
 *                       [--frames N] [--csv FILE] [--timeout-ms T] [--tc-frame K] [--log FILE]
 *                       [--no-end]
 * --loopback runs the flight application in this process over the in-process loopback
 * transport (SIL through the same codec); otherwise the flight side is topspin-fsw or the PIL
 * image at the other end of the link. At frame K (default N/2) a time-tagged telecommand
 * (segmented) switches the application to mode 1 one second later, and an immediate NO-OP goes as
 * a single frame. Writes one CSV row per frame (truth, commands, every telemetry field) and a
 * key=value summary on stdout; exit status 3 when the flight side stopped answering. */
#include <inttypes.h>
#include <math.h>
#include <stdalign.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "topspin/port_host.h"
#include "topspin/codec.h"
#include "topspin/math.h"

static const double B_ECI_NT[3] = {20000.0, -5000.0, 30000.0};
static const double SUN_ECI[3] = {0.6, 0.8, 0.0};
static const double W0_RADPS[3] = {0.02, -0.01, 0.05};
static const ts_time_us_t T0_US = INT64_C(820497600000000); /* 2026-01-01T12:00:00 TT */

typedef struct {
    double q[4], w[3];
} plant_t; /* the sensor pattern's attitude and rate */

static alignas(max_align_t) unsigned char g_mem[1u << 18];
static ts_loop_t g_loop;
static ts_bus_fsw_t g_fsw;
static ts_bus_fsw_config_t g_fsw_cfg;
static ts_bus_sim_t g_sim;
static int64_t g_wall_max_us;     /* slowest lockstep exchange */
static unsigned long g_wall_slow; /* exchanges slower than 0.5 s (stalls) */

/* The sensor pattern: the attitude turns at the constant rate W0 (kinematics only). The
 * commands are recorded, never fed back: there is no plant here (topspin-sim is the one plant). */
static void pattern_step(plant_t *p, double dt)
{
    ts_quat_propagate(p->q, p->q, p->w, dt);
}

static void make_sensors(const plant_t *p, ts_time_us_t t, ts_sensors_t *s)
{
    memset(s, 0, sizeof *s);
    s->mag.valid = true;
    s->mag.t_us = t;
    ts_quat_rotate_frame(s->mag.b_body_nT, p->q, B_ECI_NT);
    s->gyro.n = 3;
    s->gyro.t_us = t;
    for (int i = 0; i < 3; i++) {
        s->gyro.valid[i] = true;
        s->gyro.rate_radps[i] = p->w[i];
    }
    double sb[3];
    ts_quat_rotate_frame(sb, p->q, SUN_ECI);
    s->sun2.valid = sb[2] > 0.2;
    s->sun2.t_us = t;
    ts_v3_copy(s->sun2.s_body, sb);
    s->sun2.alpha_rad = atan2(sb[1], sb[2]);
    s->sun2.beta_rad = asin(sb[0] > 1.0 ? 1.0 : (sb[0] < -1.0 ? -1.0 : sb[0]));
    s->sun2.k1 = (uint16_t)(fabs(s->sun2.alpha_rad) * 6875.49354); /* 0.5 arcmin LSB */
    s->sun2.k2 = (uint16_t)(fabs(s->sun2.beta_rad) * 6875.49354);
    s->dss.valid = true;
    s->dss.aspect_code = 90;
    s->star.valid = true;
    s->star.t_us = t;
    memcpy(s->star.q_body_eci, p->q, sizeof p->q);
    s->ref.sun_valid = s->ref.field_valid = s->ref.pos_valid = true;
    ts_v3_copy(s->ref.sun_eci, SUN_ECI);
    ts_v3_copy(s->ref.b_eci_nT, B_ECI_NT);
    ts_v3_set(s->ref.r_eci_km, 7000.0, 0.0, 0.0);
}

static void pump(void *ctx, unsigned end)
{
    ts_can_transport_t *tp = (ts_can_transport_t *)ctx;
    ts_can_frame_t f;
    if (end != 1u)
        return;
    while (tp->recv(tp->ctx, &f, 0) == TS_OK)
        (void)ts_bus_fsw_on_frame(&g_fsw, &g_fsw_cfg, &f);
}

typedef struct {
    ts_host_link_args_t link;
    bool loopback, end;
    const char *app, *csv;
    unsigned long frames;
    long tc_frame;
    long timeout_ms;
} args_t;

static int parse_args(args_t *a, int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        int r = ts_host_link_arg(&a->link, argc, argv, &i);
        char *end = NULL;
        if (r < 0)
            return -1;
        if (r > 0)
            continue;
        bool v = i + 1 < argc;
        if (strcmp(argv[i], "--loopback") == 0)
            a->loopback = true;
        else if (strcmp(argv[i], "--no-end") == 0)
            a->end = false;
        else if (strcmp(argv[i], "--app") == 0 && v)
            a->app = argv[++i];
        else if (strcmp(argv[i], "--csv") == 0 && v)
            a->csv = argv[++i];
        else if (strcmp(argv[i], "--frames") == 0 && v)
            a->frames = strtoul(argv[++i], &end, 10);
        else if (strcmp(argv[i], "--tc-frame") == 0 && v)
            a->tc_frame = strtol(argv[++i], &end, 10);
        else if (strcmp(argv[i], "--timeout-ms") == 0 && v)
            a->timeout_ms = strtol(argv[++i], &end, 10);
        else
            return -1;
        if (end && *end)
            return -1;
    }
    return a->frames > 0 && a->timeout_ms > 0 ? 0 : -1;
}

static int open_loopback(const args_t *a, ts_can_transport_t *sim_tp, ts_can_transport_t *fsw_tp)
{
    const ts_app_ops_t *app = ts_app_find(a->app);
    if (!app || app->mem_bytes > sizeof g_mem) {
        fprintf(stderr, "topspin-busdrv: unknown application '%s'\n", a->app);
        return -1;
    }
    ts_loop_init(&g_loop);
    *sim_tp = ts_loop_transport(&g_loop, 0);
    *fsw_tp = ts_loop_transport(&g_loop, 1);
    g_loop.pump = pump;
    g_loop.pump_ctx = fsw_tp;
    g_fsw_cfg = (ts_bus_fsw_config_t){app, g_mem, *fsw_tp, 1, NULL, NULL, 0};
    return ts_bus_fsw_init(&g_fsw, &g_fsw_cfg) == TS_OK ? 0 : -1;
}

static void csv_header(FILE *fp)
{
    fprintf(fp, "frame,t_us,w_x_radps,w_y_radps,w_z_radps,q0,q1,q2,q3,m0_Am2,m1_Am2,m2_Am2");
    for (size_t i = 0; i < g_sim.n_fields; i++) {
        char name[64];
        if (ts_bus_sim_field_name(&g_sim, i, name, sizeof name) != TS_OK)
            snprintf(name, sizeof name, "field%zu", i);
        fprintf(fp, ",%s", name);
    }
    fputs(",instr\n", fp);
}

/* One CSV row; the row text also feeds a CRC-32 digest of the whole run. */
static void csv_row(FILE *fp, uint32_t *crc, unsigned long k, ts_time_us_t t, const plant_t *p)
{
    char row[4096];
    int n = snprintf(row, sizeof row, "%lu,%" PRId64, k, t);
    const double v[] = {p->w[0],
                        p->w[1],
                        p->w[2],
                        p->q[0],
                        p->q[1],
                        p->q[2],
                        p->q[3],
                        g_sim.act.coil_dipole_Am2[0],
                        g_sim.act.coil_dipole_Am2[1],
                        g_sim.act.coil_dipole_Am2[2]};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        n += snprintf(row + n, sizeof row - (size_t)n, ",%.17g", v[i]);
    for (size_t i = 0; i < g_sim.n_fields && n < (int)sizeof row - 32; i++)
        n += snprintf(row + n, sizeof row - (size_t)n, ",%.17g", g_sim.fields[i]);
    /* the instruction count differs between host and target: it stays out of the digest */
    *crc = ts_crc32(*crc, row, (size_t)n);
    if (fp)
        fprintf(fp, "%s,%" PRIu32 "\n", row, g_sim.done_instr);
}

static void send_tcs(const ts_bus_sim_config_t *c, ts_time_us_t t)
{
    ts_tc_t noop = {0, TS_TC_EXEC_NOOP, 0, {0}};
    ts_tc_t mode = {t + TS_US_PER_S, TS_TC_EXEC_SET_MODE, 1, {1}};
    (void)ts_bus_sim_send_tc(&g_sim, c, &noop, false);
    (void)ts_bus_sim_send_tc(&g_sim, c, &mode, true);
}

static void print_summary(unsigned long frames, uint32_t crc, const plant_t *p, double wall_s,
                          uint64_t instr_sum, uint32_t instr_max, const ts_can_stats_t *st)
{
    printf("frames=%lu\ntm_packets=%" PRIu32 "\ntm_bad=%" PRIu32 "\ntm_crc32=%08" PRIx32
           "\nrun_crc32=%08" PRIx32 "\n",
           frames, g_sim.tm.packets, g_sim.tm.bad, g_sim.tm.crc32, crc);
    printf("w_final_radps=%.17g,%.17g,%.17g\nmode=%.0f\n", p->w[0], p->w[1], p->w[2],
           g_sim.n_fields ? g_sim.fields[0] : -1.0);
    printf("timeouts=%" PRIu32 "\ndecode_errors=%" PRIu32 "\nunknown_ids=%" PRIu32 "\n",
           g_sim.timeouts, g_sim.decode_errors, g_sim.unknown_ids);
    printf("frame_instr_mean=%" PRIu64 "\nframe_instr_max=%" PRIu32 "\n",
           frames ? instr_sum / frames : 0, instr_max);
    printf("exchange_wall_max_ms=%.1f\nexchanges_over_500ms=%lu\n", (double)g_wall_max_us * 1e-3,
           g_wall_slow);
    printf("wall_s=%.3f\nspeed_x_realtime=%.2f\n", wall_s,
           wall_s > 0 ? (double)frames * 0.1 / wall_s : 0.0);
    ts_host_link_print_stats(st, stdout);
}

int main(int argc, char **argv)
{
    args_t a = {.app = "busloop", .frames = 600, .tc_frame = -2, .timeout_ms = 5000, .end = true};
    if (parse_args(&a, argc, argv) != 0) {
        fprintf(stderr, "usage: topspin-busdrv (--loopback [--app NAME] | --can IFACE | --slcan "
                        "PATH) [--frames N] [--csv FILE] [--timeout-ms T] [--tc-frame K] "
                        "[--log FILE] [--no-end]\n");
        return 2;
    }
    if (a.tc_frame == -2)
        a.tc_frame = (long)(a.frames / 2);
    ts_host_link_t link;
    ts_can_transport_t tp, fsw_tp;
    memset(&link, 0, sizeof link);
    if (a.loopback ? open_loopback(&a, &tp, &fsw_tp) != 0
                   : ts_host_link_open(&link, &a.link, false, "topspin-busdrv") != TS_OK)
        return 1;
    if (!a.loopback)
        tp = link.tp;
    FILE *csv = a.csv ? fopen(a.csv, "w") : NULL;
    ts_bus_sim_init(&g_sim);
    ts_bus_sim_config_t c = {tp, a.timeout_ms * 1000, NULL, NULL, TS_BUS_FIELDS_DEFAULT};
    plant_t p = {{1, 0, 0, 0}, {W0_RADPS[0], W0_RADPS[1], W0_RADPS[2]}};
    uint32_t crc = 0, instr_max = 0;
    uint64_t instr_sum = 0;
    int rc = 0;
    unsigned long k = 0;
    int64_t wall0 = ts_host_monotonic_us();
    for (; k < a.frames; k++) {
        ts_time_us_t t = T0_US + (ts_time_us_t)k * TS_EXEC_DEFAULT_FRAME_US;
        ts_sensors_t s;
        make_sensors(&p, t, &s);
        if ((long)k == a.tc_frame)
            send_tcs(&c, t);
        int64_t w0 = ts_host_monotonic_us();
        ts_status_t xst = ts_bus_sim_exchange(&g_sim, &c, t, &s);
        int64_t dw = ts_host_monotonic_us() - w0;
        g_wall_max_us = dw > g_wall_max_us ? dw : g_wall_max_us;
        g_wall_slow += dw > 500000;
        if (xst != TS_OK) {
            fprintf(stderr,
                    "topspin-busdrv: flight side silent for %ld ms at frame %lu: target "
                    "hung or crashed, stopping\n",
                    a.timeout_ms, k);
            rc = 3;
            break;
        }
        if (k == 0 && csv)
            csv_header(csv);
        instr_sum += g_sim.done_instr;
        instr_max = g_sim.done_instr > instr_max ? g_sim.done_instr : instr_max;
        csv_row(csv, &crc, k, t, &p);
        pattern_step(&p, 0.1);
    }
    double wall_s = (double)(ts_host_monotonic_us() - wall0) * 1e-6;
    if (a.end && rc == 0)
        printf("end_acked=%d\n", ts_bus_sim_send_end(&g_sim, &c, 0) == TS_OK);
    print_summary(k, crc, &p, wall_s, instr_sum, instr_max, tp.stats);
    if (csv)
        fclose(csv);
    ts_host_link_close(&link);
    return rc;
}
