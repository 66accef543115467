/* Platform contract of every registered application (include/topspin/app.h): the application
 * never drains its own telemetry; every packet it produces reaches the platform's downlink, in
 * process and through the bus node, with a continuous sequence count (issue 20 defect: the SCD,
 * ROSAT and demo applications drained their buffer inside step, so nothing reached the bus peer
 * or the simulator). */
#include <string.h>
#include "topspin/app.h"
#include "topspin/bus.h"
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

int main(void)
{
    const ts_test_case_t cases[] = {
        {"every application's telemetry reaches the platform", test_every_app_downlinks_in_process},
        {"every application's telemetry reaches the bus peer",
         test_every_app_downlinks_over_the_bus},
        {"the downlink sink counts gaps and damage", test_sink_counts_gaps},
    };
    return TS_RUN_SUITE("app", cases);
}
