/* Platform contract of every registered application (include/topspin/app.h): the application
 * never drains its own telemetry; every packet it produces reaches the platform's downlink, in
 * process and through the bus node, with a continuous sequence count (issue 20 defect: the SCD,
 * ROSAT and demo applications drained their buffer inside step, so nothing reached the bus peer
 * or the simulator). */
#include <math.h>
#include <string.h>
#include "topspin/app.h"
#include "topspin/app_interball.h"
#include "topspin/app_param.h"
#include "topspin/app_rosat.h"
#include "topspin/app_ussp.h"
#include "topspin/bus.h"
#include "topspin/math.h"
#include "ts_test.h"

#define APP_MEM_BYTES (96u * 1024u)
#define FRAMES 600u /* 60 s: every application's slowest telemetry group (1/10 Hz) runs */
static uint64_t g_mem[APP_MEM_BYTES / sizeof(uint64_t)];

/* 2026-01-01T00:00:00 TT = 9496.5 days after J2000.0 */
static const ts_time_us_t T0 = INT64_C(820497600000000);

static void test_every_app_downlinks_in_process(void)
{
    unsigned n_apps = 0;
    for (size_t i = 0; ts_app_registry[i]; i++, n_apps++) {
        const ts_app_ops_t *app = ts_app_registry[i];
        CU_ASSERT_FATAL(app->mem_bytes <= sizeof g_mem);
        memset(g_mem, 0, sizeof g_mem);
        CU_ASSERT_EQUAL_FATAL(app->init(g_mem, T0, NULL, 0), TS_OK);
        ts_exec_t *ex = app->exec(g_mem);
        ts_tm_sink_t sink = {0};
        for (uint32_t k = 0; k < FRAMES; k++) {
            (void)app->step(g_mem, T0 + (ts_time_us_t)k * ex->frame_us);
            ts_tm_drain(&ex->tm, &sink);
        }
        if (sink.packets == 0 || sink.seq_gaps != 0 || sink.bad != 0)
            fprintf(stderr, "  app %s: %u packets, %u gaps, %u bad, %u produced\n", app->name,
                    (unsigned)sink.packets, (unsigned)sink.seq_gaps, (unsigned)sink.bad,
                    (unsigned)ex->tm.produced);
        CU_ASSERT(sink.packets > 0);
        CU_ASSERT_EQUAL(sink.packets, ex->tm.produced); /* nothing drained behind our back */
        CU_ASSERT_EQUAL(ex->tm.dropped, 0);
        CU_ASSERT_EQUAL(sink.seq_gaps, 0);
        CU_ASSERT_EQUAL(sink.bad, 0);
    }
    CU_ASSERT(n_apps >= 6);
}

/* ---- the same through the flight node and the simulator end of the bus (loopback) ---- */
static ts_loop_t g_loop;
static ts_bus_fsw_t g_fsw;
static ts_bus_fsw_config_t g_cfg;
static ts_can_transport_t g_sim_tp, g_fsw_tp;

static void pump(void *ctx, unsigned end)
{
    (void)ctx;
    ts_can_frame_t f;
    while (end == 1u && g_fsw_tp.recv(g_fsw_tp.ctx, &f, 0) == TS_OK)
        (void)ts_bus_fsw_on_frame(&g_fsw, &g_cfg, &f);
}

static void test_every_app_downlinks_over_the_bus(void)
{
    for (size_t i = 0; ts_app_registry[i]; i++) {
        const ts_app_ops_t *app = ts_app_registry[i];
        memset(g_mem, 0, sizeof g_mem);
        ts_loop_init(&g_loop);
        g_sim_tp = ts_loop_transport(&g_loop, 0);
        g_fsw_tp = ts_loop_transport(&g_loop, 1);
        g_loop.pump = pump;
        g_cfg = (ts_bus_fsw_config_t){app, g_mem, g_fsw_tp, 0, NULL, NULL, 0};
        CU_ASSERT_EQUAL_FATAL(ts_bus_fsw_init(&g_fsw, &g_cfg), TS_OK);
        static ts_bus_sim_t sim;
        ts_bus_sim_init(&sim);
        ts_bus_sim_config_t c = {g_sim_tp, 1000, NULL, NULL, TS_BUS_FIELDS_SKIP};
        ts_sensors_t sensors;
        memset(&sensors, 0, sizeof sensors);
        uint32_t ok_frames = 0;
        for (uint32_t k = 0; k < FRAMES; k++)
            ok_frames +=
                ts_bus_sim_exchange(&sim, &c, T0 + (ts_time_us_t)k * 100000, &sensors) == TS_OK;
        CU_ASSERT_EQUAL(ok_frames, FRAMES);
        const ts_exec_t *ex = app->exec(g_mem);
        if (sim.tm.packets == 0 || sim.tm.packets != ex->tm.produced || sim.tm.seq_gaps != 0)
            fprintf(stderr, "  app %s over the bus: %u packets at the peer, %u produced, %u gaps\n",
                    app->name, (unsigned)sim.tm.packets, (unsigned)ex->tm.produced,
                    (unsigned)sim.tm.seq_gaps);
        CU_ASSERT(sim.tm.packets > 0);
        CU_ASSERT_EQUAL(sim.tm.packets, ex->tm.produced);
        CU_ASSERT_EQUAL(sim.tm.seq_gaps, 0);
        CU_ASSERT_EQUAL(sim.tm.bad, 0);
    }
}

/* The sink itself: a lost packet is a gap, a damaged one is bad, the 14-bit wrap of a CCSDS
 * sequence count is no gap; each APID has its own count. */
static void test_sink_counts_gaps(void)
{
    static ts_tm_buf_t tm;
    ts_tm_init(&tm);
    const ts_pus_tm_def_t *def = &ts_pus_tm_defs[0];     /* any definition of the table */
    tm.apid_seq[def->apid_index] = TS_PUS_SEQ_MASK - 1u; /* 0x3FFE: wraps after two packets */
    ts_tm_sink_t sink = {0};
    uint8_t pkt[TS_TM_HEADER_BYTES + TS_TM_MAX_PAYLOAD + 2];
    static uint8_t payload[TS_TM_MAX_PAYLOAD];
    size_t len = 0;
    for (int k = 0; k < 5; k++)
        CU_ASSERT_EQUAL(ts_tm_push(&tm, def->type, def->subtype, T0, payload, def->data_len),
                        TS_OK);
    for (int k = 0; k < 5; k++) {
        CU_ASSERT_EQUAL_FATAL(ts_tm_pop(&tm, pkt, sizeof pkt, &len), TS_OK);
        if (k == 2)
            continue; /* sequence count 0x0000 lost on the way */
        if (k == 4)
            pkt[len - 3] ^= 0x40u; /* damaged data: the CRC fails */
        ts_tm_sink_feed(&sink, pkt, len);
    }
    CU_ASSERT_EQUAL(sink.packets, 4);
    CU_ASSERT_EQUAL(sink.seq_gaps, 1); /* 0x3FFE, 0x3FFF, (lost 0x0000), 0x0001 */
    CU_ASSERT_EQUAL(sink.bad, 1);
}

/* ---- reset (issue 20): reset then step equals a fresh init then step, bit for bit ---- */
static uint64_t g_mem2[APP_MEM_BYTES / sizeof(uint64_t)];

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * UINT64_C(1099511628211);
    return h;
}

/* A data pool that depends only on the frame time: every sensor valid and moving. */
static void feed(ts_sensors_t *s, ts_time_us_t t_us)
{
    const double t = (double)(t_us - T0) * 1e-6, a = 0.05 * t;
    memset(s, 0, sizeof *s);
    s->sun2.valid = true;
    s->sun2.t_us = t_us;
    s->sun2.k1 = (uint16_t)(1000u + (unsigned)(t_us / 100000 % 500));
    s->sun2.k2 = (uint16_t)(2000u + (unsigned)(t_us / 100000 % 300));
    s->sun2.alpha_rad = 0.3 * sin(a);
    s->sun2.beta_rad = 0.2 * cos(a);
    ts_v3_set(s->sun2.s_body, -cos(0.1 * sin(a)), 0.1 * sin(a), 0.05);
    s->dss.crossing = t_us / 100000 % 20 == 0;
    s->dss.t_crossing_us = t_us - 30000;
    s->dss.aspect_code = 60;
    s->dss.toggle_bit = (uint8_t)(t_us / 2000000 % 2);
    s->dss.valid = true;
    s->mag.valid = true;
    s->mag.t_us = t_us;
    ts_v3_set(s->mag.b_body_nT, 20000.0 * cos(a), 20000.0 * sin(a), 15000.0);
    s->gyro.n = 2;
    s->gyro.t_us = t_us;
    for (int i = 0; i < 2; i++) {
        s->gyro.valid[i] = true;
        s->gyro.rate_radps[i] = 1e-3 * sin(a + i);
    }
    s->wheels.valid = true;
    s->wheels.n = 4;
    for (int j = 0; j < 4; j++)
        s->wheels.speed_radps[j] = 10.0 + j;
    s->boom.valid = true;
}

/* Step n frames from t0 feeding the pool; hash the telemetry fields, actuators and packets. */
static uint64_t run_hash(const ts_app_ops_t *app, void *mem, ts_time_us_t t0, uint32_t n)
{
    uint64_t h = UINT64_C(1469598103934665603);
    ts_exec_t *ex = app->exec(mem);
    for (uint32_t k = 0; k < n; k++) {
        const ts_time_us_t t = t0 + (ts_time_us_t)k * ex->frame_us;
        feed(app->sensors(mem), t);
        const ts_status_t st = app->step(mem, t);
        h = fnv(h, &st, sizeof st);
        ts_tm_field_t f[64];
        const size_t nf = app->tm_fields(mem, f, 64);
        for (size_t i = 0; i < nf; i++)
            h = fnv(h, &f[i].value, sizeof f[i].value);
        const ts_actuators_t *a = app->actuators(mem);
        h = fnv(h, a->coil_dipole_Am2, sizeof a->coil_dipole_Am2);
        h = fnv(h, a->coil_on, sizeof a->coil_on);
        h = fnv(h, a->wheel_torque_Nm, sizeof a->wheel_torque_Nm);
        const bool flags[5] = {a->ts_pulse_armed, a->ts_pulse_extrapolating, a->float_caged,
                               a->spring_on, a->boom_deploy};
        h = fnv(h, flags, sizeof flags);
        h = fnv(h, &a->ts_pulse_t_us, sizeof a->ts_pulse_t_us);
        uint8_t pkt[TS_TM_HEADER_BYTES + TS_TM_MAX_PAYLOAD + 2];
        size_t len;
        while (ts_tm_pop(&ex->tm, pkt, sizeof pkt, &len) == TS_OK)
            h = fnv(h, pkt, len);
    }
    return h;
}

/* One non-default parameter per application (the reset keeps what init was given). */
static size_t reset_params(const char *name, ts_app_param_t *p)
{
    static const ts_app_param_t k[] = {{"rosat.mode", 1},
                                       {"ggacs.uncage_delay_s", 5},
                                       {"spincoil.mode", 0},
                                       {"tos.mode", 1},
                                       {"busloop.gain", 0.05}};
    static const char *const apps[] = {"rosat", "ussp", "scd", "interball", "busloop"};
    for (size_t i = 0; i < sizeof apps / sizeof apps[0]; i++)
        if (strcmp(name, apps[i]) == 0) {
            *p = k[i];
            return 1;
        }
    return 0;
}

/* Issue 20: the data pool is the platform's input; no application writes into it (the ROSAT
 * application wrote its model outputs back into the reference block). */
static void test_no_app_writes_its_input_pool(void)
{
    static ts_sensors_t before;
    for (size_t i = 0; ts_app_registry[i]; i++) {
        const ts_app_ops_t *app = ts_app_registry[i];
        CU_ASSERT_EQUAL_FATAL(app->init(g_mem, T0, NULL, 0), TS_OK);
        unsigned changed = 0;
        for (uint32_t k = 0; k < 300u; k++) {
            const ts_time_us_t t = T0 + (ts_time_us_t)k * app->exec(g_mem)->frame_us;
            feed(app->sensors(g_mem), t);
            if (k % 2u) /* every other frame without the reference block, as on orbit */
                app->sensors(g_mem)->ref.pos_valid = app->sensors(g_mem)->ref.sun_valid = false;
            else {
                app->sensors(g_mem)->ref.pos_valid = true;
                ts_v3_set(app->sensors(g_mem)->ref.r_eci_km, 7000.0, 0.0, 0.0);
            }
            before = *app->sensors(g_mem);
            (void)app->step(g_mem, t);
            changed += memcmp(&before, app->sensors(g_mem), sizeof before) != 0;
        }
        if (changed)
            fprintf(stderr, "  app %s wrote its data pool in %u frames\n", app->name, changed);
        CU_ASSERT_EQUAL(changed, 0);
    }
}

static void test_every_app_reset_equals_fresh_init(void)
{
    const uint32_t n1 = 400, n2 = 300; /* 40 s of history, then 30 s compared */
    for (size_t j = 0; ts_app_registry[j / 2]; j++) {
        const ts_app_ops_t *app = ts_app_registry[j / 2];
        ts_app_param_t p;
        const size_t np = (j % 2u) ? reset_params(app->name, &p) : 0u; /* odd: with parameters */
        CU_ASSERT_PTR_NOT_NULL_FATAL(app->reset);
        CU_ASSERT_FATAL(app->mem_bytes <= sizeof g_mem);
        memset(g_mem, 0xA5, sizeof g_mem); /* reset must not depend on what was there */
        memset(g_mem2, 0, sizeof g_mem2);
        CU_ASSERT_EQUAL_FATAL(app->init(g_mem, T0, &p, np), TS_OK);
        const ts_time_us_t t1 = T0 + (ts_time_us_t)n1 * app->exec(g_mem)->frame_us;
        (void)run_hash(app, g_mem, T0, n1);
        CU_ASSERT_EQUAL_FATAL(app->reset(g_mem, t1), TS_OK);
        const uint64_t h_reset = run_hash(app, g_mem, t1, n2);
        CU_ASSERT_EQUAL_FATAL(app->init(g_mem2, t1, &p, np), TS_OK);
        const uint64_t h_fresh = run_hash(app, g_mem2, t1, n2);
        if (h_reset != h_fresh)
            fprintf(stderr,
                    "  app %s (%zu parameters): reset then step differs from init then step\n",
                    app->name, np);
        CU_ASSERT_EQUAL(h_reset, h_fresh);
        /* the comparison can fail: the run continued without the reset differs */
        CU_ASSERT_EQUAL_FATAL(app->init(g_mem2, T0, &p, np), TS_OK);
        (void)run_hash(app, g_mem2, T0, n1);
        const uint64_t h_cont = run_hash(app, g_mem2, t1, n2);
        if (h_cont == h_fresh)
            fprintf(stderr, "  app %s: history leaves no trace in 30 s\n", app->name);
        CU_ASSERT_NOT_EQUAL(h_cont, h_fresh);
    }
}

/* ---- telecommand tables (issue 20): length and range checked before the handler runs ---- */
static unsigned g_handler_calls;

static ts_status_t spy_range(const void *app, uint16_t op, const uint8_t *d, size_t len)
{
    (void)app;
    (void)op;
    (void)len;
    return d[0] <= 3u ? TS_OK : TS_ERR_RANGE;
}

static ts_status_t spy_handler(void *app, ts_exec_t *ex, ts_time_us_t t, uint16_t op,
                               const uint8_t *d, size_t len)
{
    (void)app;
    (void)ex;
    (void)t;
    (void)op;
    (void)d;
    (void)len;
    g_handler_calls++;
    return TS_OK;
}

static void test_tc_dispatch_checks_before_the_handler(void)
{
    static const ts_app_tc_entry_t table[] = {{0x0A01, 1, 2, spy_range, spy_handler},
                                              {0x0A02, 0, 0, NULL, spy_handler}};
    const uint8_t ok[2] = {3, 0}, big[1] = {4};
    g_handler_calls = 0;
    CU_ASSERT_EQUAL(ts_app_tc_dispatch(table, 2, NULL, NULL, T0, 0x0A01, ok, 0), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_app_tc_dispatch(table, 2, NULL, NULL, T0, 0x0A01, ok, 3), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_app_tc_dispatch(table, 2, NULL, NULL, T0, 0x0A01, NULL, 1), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_app_tc_dispatch(table, 2, NULL, NULL, T0, 0x0A01, big, 1), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_app_tc_dispatch(table, 2, NULL, NULL, T0, 0x0A02, ok, 1), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_app_tc_dispatch(table, 2, NULL, NULL, T0, 0x0A03, ok, 1),
                    TS_ERR_UNKNOWN_OPCODE);
    CU_ASSERT_EQUAL(g_handler_calls, 0); /* no refused command reached the handler */
    CU_ASSERT_EQUAL(ts_app_tc_dispatch(table, 2, NULL, NULL, T0, 0x0A01, ok, 2), TS_OK);
    CU_ASSERT_EQUAL(ts_app_tc_dispatch(table, 2, NULL, NULL, T0, 0x0A02, NULL, 0), TS_OK);
    CU_ASSERT_EQUAL(g_handler_calls, 2);
}

/* Every application's table: a command of the wrong length, or with a value out of range, is
 * refused with its status and changes nothing outside the executive's counters. */
static void test_app_tc_refused_changes_nothing(void)
{
    uint8_t f64_03[8], zeros[64] = {0};
    ts_put_f64(f64_03, 0.3);
    const uint8_t two = 2, sixteen = 16, phase_count = (uint8_t)TS_GGACS_PH_COUNT,
                  mode_count = (uint8_t)TS_TOS_MODE_COUNT;
    static const uint8_t one = 1;
    const struct {
        const char *app;
        uint16_t opcode;
        const uint8_t *d;
        size_t len;
        ts_status_t want;
    } C[] = {
        {"rosat", TS_TC_ROSAT_GYRO_MASK, &one, 0, TS_ERR_ARG},
        {"rosat", TS_TC_ROSAT_GYRO_MASK, zeros, 1, TS_ERR_RANGE},
        {"rosat", TS_TC_ROSAT_GYRO_MASK, &sixteen, 1, TS_ERR_RANGE},
        {"rosat", TS_TC_ROSAT_SET_ATT, zeros, 31, TS_ERR_ARG},
        {"rosat", TS_TC_ROSAT_SET_ATT, zeros, 32, TS_ERR_RANGE},
        {"rosat", TS_TC_ROSAT_SET_TARGET, zeros, 33, TS_ERR_ARG},
        {"rosat", TS_TC_ROSAT_SET_TARGET, zeros, 32, TS_ERR_RANGE},
        {"rosat", TS_TC_ROSAT_UNLOAD_SHADOW, &two, 1, TS_ERR_RANGE},
        {"rosat", TS_TC_ROSAT_UNLOAD_SHADOW, zeros, 2, TS_ERR_ARG},
        {"rosat", TS_TC_ROSAT_UPDATE_LIMIT, f64_03, 8, TS_ERR_RANGE},
        {"rosat", TS_TC_ROSAT_UPDATE_LIMIT, f64_03, 7, TS_ERR_ARG},
        {"ussp", TS_GGACS_TC_NEXT, &one, 1, TS_ERR_ARG},
        {"ussp", TS_GGACS_TC_SET_PHASE, &phase_count, 1, TS_ERR_RANGE},
        {"ussp", TS_GGACS_TC_SET_PHASE, zeros, 2, TS_ERR_ARG},
        {"ussp", TS_GGACS_TC_AUTONOMY, &two, 1, TS_ERR_RANGE},
        {"ussp", TS_GGACS_TC_SPRING, &two, 1, TS_ERR_RANGE},
        {"ussp", TS_GGACS_TC_CAGE, &two, 1, TS_ERR_RANGE},
        {"ussp", TS_GGACS_TC_DEPLOY, &one, 1, TS_ERR_ARG},
        {"ussp", TS_GGACS_TC_RELEASE, &one, 1, TS_ERR_ARG},
        {"interball", TS_TOS_TC_SET_MODE, &mode_count, 1, TS_ERR_RANGE},
        {"interball", TS_TOS_TC_SET_MODE, zeros, 0, TS_ERR_ARG},
        {"interball", TS_TOS_TC_SET_L0, zeros, 23, TS_ERR_ARG},
        {"interball", TS_TOS_TC_SET_L0, zeros, 24, TS_ERR_RANGE},
        {"interball", TS_TOS_TC_SET_C, zeros, 8, TS_ERR_RANGE},
        {"interball", TS_TOS_TC_SET_TS, zeros, 15, TS_ERR_ARG},
        {"interball", TS_TOS_TC_SET_ORBIT, zeros, 55, TS_ERR_ARG},
        {"interball", TS_TC_ORBIT_UPLINK, zeros, 57, TS_ERR_ARG},
    };
    for (size_t i = 0; i < sizeof C / sizeof C[0]; i++) {
        const ts_app_ops_t *app = ts_app_find(C[i].app);
        CU_ASSERT_FATAL(app != NULL && app->mem_bytes <= sizeof g_mem);
        CU_ASSERT_EQUAL_FATAL(app->init(g_mem, T0, NULL, 0), TS_OK);
        (void)run_hash(app, g_mem, T0, 20);
        memcpy(g_mem2, g_mem, app->mem_bytes);
        ts_exec_t *ex = app->exec(g_mem);
        ts_tc_t t;
        memset(&t, 0, sizeof t);
        t.opcode = C[i].opcode;
        t.len = (uint8_t)C[i].len;
        memcpy(t.data, C[i].d, C[i].len);
        const ts_status_t st = ts_exec_tc_immediate(ex, &t);
        if (st != C[i].want)
            fprintf(stderr, "  %s opcode 0x%04x len %zu: %s\n", C[i].app, C[i].opcode, C[i].len,
                    ts_status_name(st));
        CU_ASSERT_EQUAL(st, C[i].want);
        /* the executive is the first member of every application: the rest is unchanged */
        const size_t off = sizeof(ts_exec_t);
        CU_ASSERT(memcmp((const unsigned char *)g_mem + off, (const unsigned char *)g_mem2 + off,
                         app->mem_bytes - off) == 0);
    }
}

/* Issue 20: ROSAT and USSP parameter keys are <module>.<key>. The new key is accepted by its
 * application (a value it accepts: the default), the old bare key is refused, and the platform
 * can name the new key (ts_app_param_renamed). The list is written here, not taken from the
 * code under test. */
static void test_old_parameter_keys_refused_and_named(void)
{
    static const struct {
        const char *app, *new_key;
        double value;
    } K[] = {
        {"rosat", "rosat.mode", 1},
        {"rosat", "rosat.gyro_mask", 15},
        {"rosat", "rosat.mag_period_s", 10},
        {"rosat", "rosat.unload_period_s", 120},
        {"rosat", "rosat.blank_s", 3},
        {"rosat", "rosat.settle_s", 5},
        {"rosat", "refs.field_degree", 8},
        {"rosat", "rosat.unload_inhibit_shadow", 1},
        {"rosat", "rosat.update_limit_deg", 0.2},
        {"rosat", "rosat.unobs_angle_deg", 15},
        {"rosat", "rosat.euler_coil_torque", 0},
        {"rosat", "rosat.kp", 1.5},
        {"rosat", "rosat.kd", 120},
        {"rosat", "rosat.unload_gain", 0.002},
        {"rosat", "rosat.coil_max_Am2", 400},
        {"rosat", "rosat.h_bias_Nms", 0},
        {"rosat", "rosat.wheel_inertia_kgm2", 0.2},
        {"rosat", "rosat.Jxx", 2000},
        {"rosat", "rosat.Jyy", 6500},
        {"rosat", "rosat.Jzz", 6800},
        {"rosat", "rosat.q0_w", 1},
        {"rosat", "rosat.q0_x", 0},
        {"rosat", "rosat.q0_y", 0},
        {"rosat", "rosat.q0_z", 0},
        {"rosat", "rosat.qt_w", 1},
        {"rosat", "rosat.qt_x", 0},
        {"rosat", "rosat.qt_y", 0},
        {"rosat", "rosat.qt_z", 0},
        {"ussp", "ggacs.alt_km", 650},
        {"ussp", "ggacs.inc_deg", 98},
        {"ussp", "ggacs.raan_deg", 30},
        {"ussp", "ggacs.u0_deg", 0},
        {"ussp", "ggacs.use_ref", 0},
        {"ussp", "ggacs.spring_sign", 1},
        {"ussp", "ggacs.uncage_delay_s", 10},
        {"ussp", "ggacs.mag_hold_s", 1200},
        {"ussp", "ggacs.mag_timeout_s", 28800},
        {"ussp", "ggacs.pole_cone_deg", 15},
        {"ussp", "ggacs.pole_timeout_s", 21600},
        {"ussp", "ggacs.gg_window_s", 6000},
        {"ussp", "ggacs.gg_capture_deg", 20},
        {"ussp", "ggacs.gg_timeout_s", 172800},
    };
    for (size_t i = 0; i < sizeof K / sizeof K[0]; i++) {
        const ts_app_ops_t *app = ts_app_find(K[i].app);
        CU_ASSERT_FATAL(app != NULL && app->mem_bytes <= sizeof g_mem);
        const ts_app_param_t new_p = {K[i].new_key, K[i].value};
        /* the old key is the part after the module prefix (written so, not as a literal, so that
         * tools/rename_keys_20.sed, re-applied at a merge, leaves this test alone) */
        const char *old_key = strchr(K[i].new_key, '.') + 1;
        const ts_app_param_t old_p = {old_key, K[i].value};
        if (app->init(g_mem, T0, &new_p, 1) != TS_OK)
            fprintf(stderr, "  %s refused %s = %g\n", K[i].app, K[i].new_key, K[i].value);
        CU_ASSERT_EQUAL(app->init(g_mem, T0, &new_p, 1), TS_OK);
        CU_ASSERT_EQUAL(app->init(g_mem, T0, &old_p, 1), TS_ERR_ARG);
        const char *named = ts_app_param_renamed(old_key);
        CU_ASSERT_PTR_NOT_NULL_FATAL(named);
        CU_ASSERT_STRING_EQUAL(named, K[i].new_key);
    }
    /* keys that were never renamed have no new name */
    CU_ASSERT_PTR_NULL(ts_app_param_renamed("tos.mode"));
    CU_ASSERT_PTR_NULL(ts_app_param_renamed("refs.field_degree")); /* already the new key */
    CU_ASSERT_PTR_NULL(ts_app_param_renamed("no_such_key"));
    CU_ASSERT_PTR_NULL(ts_app_param_renamed(""));
    CU_ASSERT_PTR_NULL(ts_app_param_renamed(NULL));
    /* the other applications refuse the bare ROSAT/USSP keys as well (they never had them) */
    const ts_app_param_t bare = {strchr("rosat.mode", '.') + 1, 1};
    CU_ASSERT_EQUAL(ts_app_find("interball")->init(g_mem, T0, &bare, 1), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_app_find("scd")->init(g_mem, T0, &bare, 1), TS_ERR_ARG);
}

int main(void)
{
    const ts_test_case_t cases[] = {
        {"every application's telemetry reaches the platform", test_every_app_downlinks_in_process},
        {"every application's telemetry reaches the bus peer",
         test_every_app_downlinks_over_the_bus},
        {"the downlink sink counts gaps and damage", test_sink_counts_gaps},
        {"old parameter keys refused, new name given", test_old_parameter_keys_refused_and_named},
        {"every application: reset then step = init then step",
         test_every_app_reset_equals_fresh_init},
        {"no application writes its input pool", test_no_app_writes_its_input_pool},
        {"tc table: length and range checked before the handler",
         test_tc_dispatch_checks_before_the_handler},
        {"every tc table: refused commands change nothing", test_app_tc_refused_changes_nothing},
    };
    return TS_RUN_SUITE("app", cases);
}
