/* Bus link unit tests: bit fields and signal codec (vector from cantools), SLCAN lines (hand
 * encoded from the Lawicel format), segmentation under loss / reordering / duplication /
 * corruption, loopback, and the flight node in lockstep with the busloop application. */
#include <string.h>
#include "topspin/app_busloop.h"
#include "topspin/bus.h"
#include "topspin/math.h"
#include "ts_test.h"

static void hex_to_bytes(const char *hex, uint8_t *out)
{
    for (size_t i = 0; hex[2 * i]; i++) {
        unsigned v;
        sscanf(&hex[2 * i], "%2x", &v);
        out[i] = (uint8_t)v;
    }
}

static void test_mag_frame_matches_cantools(void)
{
    /* cantools 45.1 encode_message('MAG', Valid=1, BxNT=-12345.6, ByNT=0, BzNT=50000) */
    uint8_t ref[8];
    hex_to_bytes("813b3c000000093d", ref);
    const double phys[] = {1.0, -12345.6, 0.0, 50000.0};
    ts_can_frame_t f;
    CU_ASSERT_EQUAL(ts_can_pack(ts_can_msg_find(TS_CAN_ID_MAG), phys, &f), TS_OK);
    CU_ASSERT_EQUAL(f.dlc, 8);
    CU_ASSERT_EQUAL(memcmp(f.data, ref, 8), 0);
    double back[4];
    CU_ASSERT_EQUAL(ts_can_unpack(ts_can_msg_find(TS_CAN_ID_MAG), &f, back), TS_OK);
    TS_ASSERT_NEAR(back[1], -12345.6, 1e-9);
    TS_ASSERT_NEAR(back[3], 50000.0, 1e-9);
}

static void test_bits_and_ranges(void)
{
    uint8_t d[8] = {0};
    ts_can_put_bits(d, 60, 4, 0xF);
    CU_ASSERT_EQUAL(d[7], 0xF0);
    CU_ASSERT_EQUAL(ts_can_get_bits(d, 60, 4), 0xFu);
    ts_can_put_bits(d, 0, 64, UINT64_C(0x0123456789ABCDEF));
    CU_ASSERT_EQUAL(d[0], 0xEF);
    CU_ASSERT_EQUAL(d[7], 0x01);
    const ts_can_signal_t s21 = {"x", 1, 21, true, 0.1};
    int64_t raw = 7;
    /* 21-bit signed at 0.1: raw -2^20 .. 2^20 - 1, i.e. -104857.6 .. 104857.5 */
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(&s21, 104857.56, &raw), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(raw, 7);
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(&s21, 104857.4, &raw), TS_OK);
    CU_ASSERT_EQUAL(raw, 1048574);
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(&s21, -104857.6, &raw), TS_OK);
    CU_ASSERT_EQUAL(raw, -1048576);
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(&s21, -0.05, &raw), TS_OK); /* half away from zero */
    CU_ASSERT_EQUAL(raw, -1);
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(&s21, NAN, &raw), TS_ERR_INVALID_INPUT);
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(&s21, INFINITY, &raw), TS_ERR_INVALID_INPUT);
    const ts_can_signal_t u3 = {"n", 1, 3, false, 1.0};
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(&u3, -1.0, &raw), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(&u3, 8.0, &raw), TS_ERR_RANGE);
}

static void test_out_of_range_sensor_is_sent_invalid(void)
{
    ts_sensors_t s;
    memset(&s, 0, sizeof s);
    s.mag.valid = true;
    s.mag.b_body_nT[0] = 2e5; /* beyond the +/- 104857 nT of the signal */
    ts_can_frame_t f[TS_BUS_MAX_SENSOR_FRAMES];
    uint32_t bad = 0;
    size_t n = ts_bus_encode_sensors(&s, 0, f, TS_BUS_MAX_SENSOR_FRAMES, &bad);
    CU_ASSERT_EQUAL(bad, 1u);
    ts_sensors_t r;
    memset(&r, 0, sizeof r);
    r.mag.valid = true;
    for (size_t i = 0; i < n; i++)
        (void)ts_bus_decode_sensor(&f[i], 0, &r);
    CU_ASSERT_FALSE(r.mag.valid);
    s.mag.b_body_nT[0] = NAN;
    bad = 0;
    (void)ts_bus_encode_sensors(&s, 0, f, TS_BUS_MAX_SENSOR_FRAMES, &bad);
    CU_ASSERT_EQUAL(bad, 1u);
}

static void test_slcan_lines(void)
{
    ts_can_frame_t f = {0x04000030, 8, TS_CAN_FLAG_EFF, {0x81, 0x3b, 0x3c, 0, 0, 0, 0x09, 0x3d}};
    char line[TS_SLCAN_MAX_LINE];
    CU_ASSERT_EQUAL(ts_slcan_encode(&f, line, sizeof line), 27u);
    CU_ASSERT_STRING_EQUAL(line, "T040000308813B3C000000093D\r");
    ts_can_frame_t s = {0x123, 4, 0, {0xDE, 0xAD, 0xBE, 0xEF}};
    CU_ASSERT_EQUAL(ts_slcan_encode(&s, line, sizeof line), 14u);
    CU_ASSERT_STRING_EQUAL(line, "t1234DEADBEEF\r");
    ts_can_frame_t g;
    CU_ASSERT_EQUAL(ts_slcan_decode("t1234deadbeef", 13, &g), TS_OK);
    CU_ASSERT(g.id == 0x123 && g.dlc == 4 && g.data[3] == 0xEF && g.flags == 0);
    CU_ASSERT_EQUAL(ts_slcan_decode("R1FFFFFFF0", 10, &g), TS_OK);
    CU_ASSERT(g.id == 0x1FFFFFFF && (g.flags & TS_CAN_FLAG_RTR));
    CU_ASSERT_EQUAL(ts_slcan_decode("T2000000010", 11, &g), TS_ERR_ARG); /* id > 29 bits */
    CU_ASSERT_EQUAL(ts_slcan_decode("t1239", 5, &g), TS_ERR_ARG);        /* dlc 9 */
    CU_ASSERT_EQUAL(ts_slcan_decode("t1232AA", 7, &g), TS_ERR_ARG);      /* short data */
    CU_ASSERT_EQUAL(ts_slcan_decode("S6", 2, &g), TS_ERR_EMPTY);         /* command */
    /* byte stream: command, garbage, frame with CR LF, overlong line */
    ts_slcan_rx_t rx;
    ts_slcan_rx_init(&rx);
    const char *stream = "O\rt12x0\rt1234DEADBEEF\r\nT0000000000000000000000000000000000\r";
    int frames = 0;
    for (const char *p = stream; *p; p++)
        frames += ts_slcan_rx_byte(&rx, (uint8_t)*p, &g) == TS_OK;
    CU_ASSERT_EQUAL(frames, 1);
    CU_ASSERT_EQUAL(rx.commands, 1u);
    CU_ASSERT_EQUAL(rx.errors, 2u);
}

#define MSG_LEN 100u
static const ts_seg_rx_config_t RX_CFG = {1000000};

static void make_msg(uint8_t *m, size_t n, uint8_t salt)
{
    for (size_t i = 0; i < n; i++)
        m[i] = (uint8_t)(i * 7u + salt);
}

static void test_seg_reorder_and_duplicates(void)
{
    uint8_t msg[MSG_LEN], out[TS_SEG_MAX_BYTES];
    make_msg(msg, MSG_LEN, 3);
    ts_can_frame_t f[32];
    size_t n = ts_seg_split(TS_CAN_ID_SEG_TM, 9, msg, MSG_LEN, f, 32);
    CU_ASSERT_EQUAL(n, 18u); /* 2 bytes in segment 0, then ceil(98 / 6) = 17 */
    CU_ASSERT_EQUAL(ts_seg_count(TS_SEG_MAX_BYTES + 1u), 0u);
    CU_ASSERT_EQUAL(ts_seg_count(2), 1u);
    ts_seg_rx_t rx;
    ts_seg_rx_init(&rx);
    size_t len = 0;
    int done = 0;
    for (size_t k = n; k-- > 0;) { /* reversed, every segment twice */
        for (int rep = 0; rep < 2; rep++) {
            CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &RX_CFG, 0, &f[k], out, sizeof out, &len), TS_OK);
            if (len) {
                done++;
                CU_ASSERT_EQUAL(len, MSG_LEN);
                CU_ASSERT_EQUAL(memcmp(out, msg, MSG_LEN), 0);
            }
        }
    }
    CU_ASSERT_EQUAL(done, 1);
    CU_ASSERT_EQUAL(rx.delivered, 1u);
    /* the duplicate of segment 0 comes after completion: a duplicate too, no slot reopened
     * (issue 15: it opened one that never completed) */
    CU_ASSERT_EQUAL(rx.duplicates, (uint32_t)n);
    for (unsigned i = 0; i < TS_SEG_SLOTS; i++)
        CU_ASSERT_FALSE(rx.slots[i].used);
}

static void test_seg_loss_is_dropped_and_counted(void)
{
    uint8_t msg[MSG_LEN], out[TS_SEG_MAX_BYTES];
    make_msg(msg, MSG_LEN, 1);
    ts_can_frame_t f[32];
    size_t n = ts_seg_split(TS_CAN_ID_SEG_TM, 1, msg, MSG_LEN, f, 32);
    ts_seg_rx_t rx;
    ts_seg_rx_init(&rx);
    size_t len = 0;
    for (size_t k = 0; k < n; k++)
        if (k != 5u)
            CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &RX_CFG, 0, &f[k], out, sizeof out, &len), TS_OK);
    CU_ASSERT_EQUAL(len, 0u);
    CU_ASSERT_EQUAL(ts_seg_rx_expire(&rx, &RX_CFG, 500000), 0u);
    CU_ASSERT_EQUAL(ts_seg_rx_expire(&rx, &RX_CFG, 1000001), 1u);
    CU_ASSERT_EQUAL(rx.dropped_incomplete, 1u);
    CU_ASSERT_EQUAL(rx.delivered, 0u);
    /* corrupted payload: complete but CRC fails, nothing delivered */
    f[7].data[4] ^= 0x10u;
    ts_status_t last = TS_OK;
    for (size_t k = 0; k < n; k++)
        last = ts_seg_rx_feed(&rx, &RX_CFG, 2000000, &f[k], out, sizeof out, &len);
    CU_ASSERT_EQUAL(last, TS_ERR_CRC);
    CU_ASSERT_EQUAL(len, 0u);
    CU_ASSERT_EQUAL(rx.crc_errors, 1u);
    /* a segment beyond the announced length is refused (a new message: sequence 2) */
    f[7].data[4] ^= 0x10u;
    (void)ts_seg_split(TS_CAN_ID_SEG_TM, 2, msg, MSG_LEN, f, 32);
    ts_can_frame_t bad = f[3];
    bad.data[1] = 40;
    (void)ts_seg_rx_feed(&rx, &RX_CFG, 3000000, &f[0], out, sizeof out, &len);
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &RX_CFG, 3000000, &bad, out, sizeof out, &len),
                    TS_ERR_RANGE);
}

static void test_seg_interleaved_and_slot_eviction(void)
{
    uint8_t a[MSG_LEN], b[40], out[TS_SEG_MAX_BYTES];
    make_msg(a, sizeof a, 5);
    make_msg(b, sizeof b, 77);
    ts_can_frame_t fa[32], fb[16];
    size_t na = ts_seg_split(TS_CAN_ID_SEG_TM, 1, a, sizeof a, fa, 32);
    size_t nb = ts_seg_split(TS_CAN_ID_SEG_TM, 2, b, sizeof b, fb, 16);
    ts_seg_rx_t rx;
    ts_seg_rx_init(&rx);
    size_t len;
    int got_a = 0, got_b = 0;
    for (size_t k = 0; k < na || k < nb; k++) {
        if (k < nb && ts_seg_rx_feed(&rx, &RX_CFG, 0, &fb[k], out, sizeof out, &len) == TS_OK &&
            len)
            got_b += len == sizeof b && memcmp(out, b, sizeof b) == 0;
        if (k < na && ts_seg_rx_feed(&rx, &RX_CFG, 0, &fa[k], out, sizeof out, &len) == TS_OK &&
            len)
            got_a += len == sizeof a && memcmp(out, a, sizeof a) == 0;
    }
    CU_ASSERT(got_a == 1 && got_b == 1);
    /* TS_SEG_SLOTS + 1 incomplete messages: the oldest is evicted and counted */
    for (uint8_t seq = 10; seq < 10 + TS_SEG_SLOTS + 1; seq++) {
        ts_can_frame_t f[32];
        (void)ts_seg_split(TS_CAN_ID_SEG_TM, seq, a, sizeof a, f, 32);
        (void)ts_seg_rx_feed(&rx, &RX_CFG, seq, &f[0], out, sizeof out, &len);
    }
    CU_ASSERT_EQUAL(rx.dropped_incomplete, 1u);
}

/* issue 15: a duplicate of the last segment after completion reopened a slot: a 1-segment
 * message was delivered twice; without a timeout (simulator) the stale slot survived and the next
 * message with that sequence number failed its CRC. */
static void test_seg_duplicate_after_completion(void)
{
    uint8_t m1[2] = {0xA5, 0x5A}, out[TS_SEG_MAX_BYTES];
    ts_can_frame_t f[32];
    CU_ASSERT_EQUAL_FATAL(ts_seg_split(TS_CAN_ID_SEG_TM, 4, m1, 2, f, 32), 1u);
    static const ts_seg_rx_config_t no_timeout = {0};
    ts_seg_rx_t rx;
    ts_seg_rx_init(&rx);
    size_t len = 0;
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &no_timeout, 0, &f[0], out, sizeof out, &len), TS_OK);
    CU_ASSERT_EQUAL(len, 2u);
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &no_timeout, 0, &f[0], out, sizeof out, &len), TS_OK);
    CU_ASSERT_EQUAL(len, 0u); /* not delivered a second time */
    CU_ASSERT_EQUAL(rx.delivered, 1u);
    CU_ASSERT_EQUAL(rx.duplicates, 1u);
    /* 100-byte message with sequence 5, its last frame repeated after completion */
    uint8_t a[MSG_LEN], b[MSG_LEN];
    make_msg(a, MSG_LEN, 11);
    make_msg(b, MSG_LEN, 99);
    size_t n = ts_seg_split(TS_CAN_ID_SEG_TM, 5, a, MSG_LEN, f, 32);
    for (size_t k = 0; k < n; k++)
        (void)ts_seg_rx_feed(&rx, &no_timeout, 0, &f[k], out, sizeof out, &len);
    CU_ASSERT_EQUAL(len, MSG_LEN);
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &no_timeout, 0, &f[n - 1u], out, sizeof out, &len), TS_OK);
    CU_ASSERT_EQUAL(len, 0u);
    for (unsigned i = 0; i < TS_SEG_SLOTS; i++)
        CU_ASSERT_FALSE(rx.slots[i].used);
    /* 255 further messages, then sequence 5 again with other content: delivered intact */
    int good = 0;
    for (unsigned k = 1; k < 256u; k++) {
        size_t nk = ts_seg_split(TS_CAN_ID_SEG_TM, (uint8_t)(5u + k), a, MSG_LEN, f, 32);
        for (size_t j = 0; j < nk; j++)
            (void)ts_seg_rx_feed(&rx, &no_timeout, 0, &f[j], out, sizeof out, &len);
        good += len == MSG_LEN;
    }
    CU_ASSERT_EQUAL(good, 255);
    n = ts_seg_split(TS_CAN_ID_SEG_TM, 5, b, MSG_LEN, f, 32);
    ts_status_t st = TS_OK;
    for (size_t k = 0; k < n; k++)
        st = ts_seg_rx_feed(&rx, &no_timeout, 0, &f[k], out, sizeof out, &len);
    CU_ASSERT_EQUAL(st, TS_OK);
    CU_ASSERT_EQUAL(len, MSG_LEN);
    CU_ASSERT_EQUAL(memcmp(out, b, MSG_LEN), 0);
    CU_ASSERT_EQUAL(rx.crc_errors, 0u);
    /* with a timeout the memory of a completed message ends with it */
    ts_seg_rx_init(&rx);
    n = ts_seg_split(TS_CAN_ID_SEG_TM, 6, m1, 2, f, 32);
    (void)ts_seg_rx_feed(&rx, &RX_CFG, 0, &f[0], out, sizeof out, &len);
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &RX_CFG, 2000000, &f[0], out, sizeof out, &len), TS_OK);
    CU_ASSERT_EQUAL(len, 2u); /* 2 s later, beyond the 1 s timeout: a new message */
}

/* ---- flight node over the loopback, driven frame by frame ---- */
static ts_busloop_app_t g_app;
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

static const ts_app_param_t PARAMS[] = {{"busloop.gain", 1e-3}, {"busloop.m_max_Am2", 5.0}};

static void node_setup(void)
{
    ts_loop_init(&g_loop);
    g_sim_tp = ts_loop_transport(&g_loop, 0);
    g_fsw_tp = ts_loop_transport(&g_loop, 1);
    g_loop.pump = pump;
    g_cfg = (ts_bus_fsw_config_t){&ts_app_busloop_ops, &g_app, g_fsw_tp, 1, NULL, PARAMS, 2};
    CU_ASSERT_EQUAL_FATAL(ts_bus_fsw_init(&g_fsw, &g_cfg), TS_OK);
}

static ts_status_t exchange(ts_bus_sim_t *sim, ts_time_us_t t, double bx, bool mag_valid)
{
    ts_sensors_t s;
    memset(&s, 0, sizeof s);
    s.mag.valid = mag_valid;
    ts_v3_set(s.mag.b_body_nT, bx, 2000.0, -3000.0);
    ts_bus_sim_config_t c = {g_sim_tp, 1000, NULL, NULL, TS_BUS_FIELDS_DEFAULT};
    return ts_bus_sim_exchange(sim, &c, t, &s);
}

static void test_node_closes_the_loop(void)
{
    node_setup();
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    const ts_time_us_t t0 = INT64_C(820497600000000);
    CU_ASSERT_EQUAL(exchange(&sim, t0, 1000.0, true), TS_OK);
    CU_ASSERT_EQUAL(exchange(&sim, t0 + 100000, 1010.0, true), TS_OK);
    /* dB/dt = (10, 0, 0) nT / 0.1 s = 100 nT/s; m = -1e-3 * 100 = -0.1 A m^2 */
    TS_ASSERT_NEAR(sim.act.coil_dipole_Am2[0], -0.1, 1e-6);
    TS_ASSERT_NEAR(sim.act.coil_dipole_Am2[1], 0.0, 1e-6);
    CU_ASSERT_TRUE(sim.act.coil_on[0]);
    CU_ASSERT_EQUAL(sim.done_frame, 1u);
    CU_ASSERT_EQUAL(sim.done_status, TS_OK);
    /* names and field values came through the segmented messages */
    char name[48];
    CU_ASSERT_EQUAL(ts_bus_sim_field_name(&sim, 4, name, sizeof name), TS_OK);
    CU_ASSERT_STRING_EQUAL(name, "busloop.m_x_Am2");
    TS_ASSERT_NEAR(sim.fields[4], -0.1, 1e-12);
    /* a frame without a valid magnetometer: the law restarts, coils at zero, never stale */
    CU_ASSERT_EQUAL(exchange(&sim, t0 + 200000, 1020.0, false), TS_OK);
    TS_ASSERT_NEAR(sim.act.coil_dipole_Am2[0], 0.0, 1e-12);
    TS_ASSERT_NEAR(sim.fields[8], 1.0, 0.0); /* busloop.mag_invalid */
    CU_ASSERT_EQUAL(g_fsw.steps, 3u);
    CU_ASSERT_EQUAL(g_fsw.missing_sensor_frames, 0u);
}

static void test_node_telecommands(void)
{
    node_setup();
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    ts_bus_sim_config_t c = {g_sim_tp, 1000, NULL, NULL, TS_BUS_FIELDS_DEFAULT};
    const ts_time_us_t t0 = INT64_C(820497600000000);
    CU_ASSERT_EQUAL(exchange(&sim, t0, 1000.0, true), TS_OK);
    /* time-tagged SET_MODE(IDLE) at t0 + 0.3 s, segmented; a corrupted copy must not apply */
    ts_tc_t tc = {t0 + 300000, TS_TC_EXEC_SET_MODE, 1, {TS_BUSLOOP_MODE_IDLE}};
    uint8_t msg[13] = {0};
    size_t k = ts_put_i64(msg, tc.t_us);
    k += ts_put_u16(&msg[k], tc.opcode);
    msg[k++] = 1;
    msg[k++] = 1;
    msg[k++] = TS_BUSLOOP_MODE_IDLE;
    ts_can_frame_t f[4];
    size_t n = ts_seg_split(TS_CAN_ID_SEG_TC, 200, msg, k, f, 4);
    f[1].data[2] ^= 0xFFu; /* time tag corrupted: CRC must catch it */
    for (size_t i = 0; i < n; i++)
        (void)g_sim_tp.send(g_sim_tp.ctx, &f[i]);
    CU_ASSERT_EQUAL(exchange(&sim, t0 + 100000, 1000.0, true), TS_OK);
    CU_ASSERT_EQUAL(g_fsw.tc_accepted, 0u);
    CU_ASSERT_EQUAL(g_fsw.tc_rejected, 1u);
    CU_ASSERT_EQUAL(ts_bus_sim_send_tc(&sim, &c, &tc, true), TS_OK);
    ts_tc_t noop = {0, TS_TC_EXEC_NOOP, 0, {0}};
    CU_ASSERT_EQUAL(ts_bus_sim_send_tc(&sim, &c, &noop, false), TS_OK);
    CU_ASSERT_EQUAL(exchange(&sim, t0 + 200000, 1000.0, true), TS_OK);
    CU_ASSERT_EQUAL(g_fsw.tc_accepted, 2u);
    CU_ASSERT_EQUAL(g_app.exec.mode, TS_BUSLOOP_MODE_DETUMBLE);
    CU_ASSERT_EQUAL(exchange(&sim, t0 + 300000, 1000.0, true), TS_OK);
    CU_ASSERT_EQUAL(g_app.exec.mode, TS_BUSLOOP_MODE_IDLE);
    CU_ASSERT_FALSE(sim.act.coil_on[0]);
}

static ts_status_t exchange_fields(ts_bus_sim_t *sim, ts_time_us_t t, uint8_t fields)
{
    ts_bus_sim_config_t c = {g_sim_tp, 1000, NULL, NULL, fields};
    return ts_bus_sim_exchange(sim, &c, t, NULL);
}

static void test_params_configure_the_node(void)
{
    node_setup();
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    ts_bus_sim_config_t c = {g_sim_tp, 1000, NULL, NULL, TS_BUS_FIELDS_DEFAULT};
    /* the PARAMS gain (2e-3) replaces the node's own (PARAMS[], 1e-3) */
    const ts_app_param_t p[] = {{"busloop.gain", 2e-3}, {"busloop.m_max_Am2", 5.0}};
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "busloop", p, 2), TS_OK);
    const ts_time_us_t t0 = INT64_C(820497600000000);
    CU_ASSERT_EQUAL(exchange(&sim, t0, 1000.0, true), TS_OK);
    CU_ASSERT_EQUAL(exchange(&sim, t0 + 100000, 1010.0, true), TS_OK);
    TS_ASSERT_NEAR(sim.act.coil_dipole_Am2[0], -0.2, 1e-6); /* -2e-3 * 100 nT/s */
    CU_ASSERT_FALSE(sim.done_idle);
    CU_ASSERT_EQUAL(g_fsw.n_rx_params, 2u);
    /* too late: the running configuration stays, the message is counted */
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "busloop", PARAMS, 2), TS_OK);
    CU_ASSERT_EQUAL(exchange(&sim, t0 + 200000, 1020.0, true), TS_OK);
    TS_ASSERT_NEAR(sim.act.coil_dipole_Am2[0], -0.2, 1e-6);
    CU_ASSERT_EQUAL(g_fsw.params_rejected, 1u);
    /* more parameters or key text than the node holds: refused before anything is sent */
    ts_app_param_t many[TS_BUS_MAX_PARAMS + 1];
    for (size_t i = 0; i < TS_BUS_MAX_PARAMS + 1u; i++)
        many[i] = (ts_app_param_t){"busloop.gain", 1e-3};
    const uint32_t sent = sim.frames_sent;
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "busloop", many, TS_BUS_MAX_PARAMS + 1u),
                    TS_ERR_RANGE);
    CU_ASSERT_EQUAL(sim.frames_sent, sent);
}

static void test_params_for_another_app_refuse_the_run(void)
{
    node_setup();
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    ts_bus_sim_config_t c = {g_sim_tp, 1000, NULL, NULL, TS_BUS_FIELDS_DEFAULT};
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "interball", NULL, 0), TS_OK);
    CU_ASSERT_EQUAL(exchange(&sim, INT64_C(820497600000000), 1000.0, true), TS_OK);
    CU_ASSERT_TRUE(sim.done_idle);
    CU_ASSERT_EQUAL(sim.done_status, TS_ERR_ARG);
    CU_ASSERT_EQUAL(g_fsw.steps, 0u);
    CU_ASSERT_FALSE(g_fsw.started);
    /* an unknown parameter: init refuses, the DONE says so, the app never runs */
    node_setup();
    ts_bus_sim_init(&sim);
    const ts_app_param_t bad[] = {{"busloop.no_such_key", 1.0}};
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "busloop", bad, 1), TS_OK);
    CU_ASSERT_EQUAL(exchange(&sim, INT64_C(820497600000000), 1000.0, true), TS_OK);
    CU_ASSERT_TRUE(sim.done_idle);
    CU_ASSERT_EQUAL(sim.done_status, TS_ERR_ARG);
    CU_ASSERT_EQUAL(g_fsw.steps, 0u);
}

/* issue 15: END to a fresh node built DONE from 3 values (4 signals: stack over-read) */
static void test_end_before_and_after_init(void)
{
    node_setup();
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    ts_bus_sim_config_t c = {g_sim_tp, 1000, NULL, NULL, TS_BUS_FIELDS_DEFAULT};
    sim.done_idle = false;
    sim.done_instr = 77;
    CU_ASSERT_EQUAL(ts_bus_sim_send_end(&sim, &c, 3), TS_OK);
    CU_ASSERT_TRUE(g_fsw.end);
    CU_ASSERT_EQUAL(g_fsw.end_code, 3);
    CU_ASSERT_EQUAL(sim.done_frame, 0u);
    CU_ASSERT_TRUE(sim.done_idle); /* the application never started */
    CU_ASSERT_EQUAL(sim.done_status, TS_OK);
    CU_ASSERT_EQUAL(sim.done_refused_param, 0u);
    /* STEP before any TIME: refused as out of sequence, no application frame */
    const int64_t step[] = {0, 0, 0};
    ts_can_frame_t f;
    CU_ASSERT_EQUAL(ts_can_pack_raw(ts_can_msg_find(TS_CAN_ID_STEP), step, &f), TS_OK);
    CU_ASSERT_EQUAL(ts_bus_fsw_on_frame(&g_fsw, &g_cfg, &f), TS_ERR_STATE);
    CU_ASSERT_EQUAL(g_fsw.steps, 0u);
    /* a running node acknowledges END with Idle clear */
    node_setup();
    ts_bus_sim_init(&sim);
    CU_ASSERT_EQUAL(exchange(&sim, INT64_C(820497600000000), 1000.0, true), TS_OK);
    CU_ASSERT_EQUAL(ts_bus_sim_send_end(&sim, &c, 0), TS_OK);
    CU_ASSERT_EQUAL(sim.done_frame, 1u);
    CU_ASSERT_FALSE(sim.done_idle);
}

/* issue 15: a TIME near INT64_MAX overflowed the applications' time differences: refused */
static void test_time_beyond_limit_refused(void)
{
    node_setup();
    const int64_t far[] = {TS_BUS_TIME_LIMIT_US + 1};
    ts_can_frame_t f;
    CU_ASSERT_EQUAL(ts_can_pack_raw(ts_can_msg_find(TS_CAN_ID_TIME), far, &f), TS_OK);
    CU_ASSERT_EQUAL(ts_bus_fsw_on_frame(&g_fsw, &g_cfg, &f), TS_ERR_RANGE);
    CU_ASSERT_FALSE(g_fsw.started);
    const int64_t step[] = {0, 0, 0};
    CU_ASSERT_EQUAL(ts_can_pack_raw(ts_can_msg_find(TS_CAN_ID_STEP), step, &f), TS_OK);
    CU_ASSERT_EQUAL(ts_bus_fsw_on_frame(&g_fsw, &g_cfg, &f), TS_ERR_STATE);
    CU_ASSERT_EQUAL(g_fsw.steps, 0u);
    CU_ASSERT_EQUAL(ts_bus_fsw_step(&g_fsw, &g_cfg, INT64_MIN), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(g_fsw.decode_errors, 2u);
    /* the limit itself is accepted and runs */
    CU_ASSERT_EQUAL(ts_bus_fsw_step(&g_fsw, &g_cfg, -TS_BUS_TIME_LIMIT_US), TS_OK);
    CU_ASSERT_EQUAL(g_fsw.steps, 1u);
}

/* The simulator side (no timeout) drops a message that is still incomplete one frame later. */
static void test_sim_drops_stale_incomplete_message(void)
{
    node_setup();
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    const ts_time_us_t t0 = INT64_C(820497600000000);
    uint8_t msg[MSG_LEN];
    make_msg(msg, MSG_LEN, 2);
    ts_can_frame_t f[32];
    size_t n = ts_seg_split(TS_CAN_ID_SEG_TM, 200, msg, MSG_LEN, f, 32);
    for (size_t k = 0; k + 1u < n; k++) /* the last segment is lost */
        (void)g_fsw_tp.send(g_fsw_tp.ctx, &f[k]);
    CU_ASSERT_EQUAL(exchange(&sim, t0, 1000.0, true), TS_OK);
    CU_ASSERT_EQUAL(sim.rx.dropped_incomplete, 0u); /* one more frame to complete */
    CU_ASSERT_EQUAL(exchange(&sim, t0 + 100000, 1000.0, true), TS_OK);
    CU_ASSERT_EQUAL(sim.rx.dropped_incomplete, 1u);
    for (unsigned i = 0; i < TS_SEG_SLOTS; i++)
        CU_ASSERT_FALSE(sim.rx.slots[i].used);
}

/* issue 15: an unknown or refused parameter is named: DONE (Idle) carries 1 + its index */
static void test_refused_parameter_named_in_done(void)
{
    node_setup();
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    ts_bus_sim_config_t c = {g_sim_tp, 1000, NULL, NULL, TS_BUS_FIELDS_DEFAULT};
    const ts_app_param_t bad[] = {
        {"busloop.gain", 1e-3}, {"busloop.m_max_Am2", 2.0}, {"busloop.no_such_key", 1.0}};
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "busloop", bad, 3), TS_OK);
    CU_ASSERT_EQUAL(exchange(&sim, INT64_C(820497600000000), 1000.0, true), TS_OK);
    CU_ASSERT_TRUE(sim.done_idle);
    CU_ASSERT_EQUAL(sim.done_status, TS_ERR_ARG);
    CU_ASSERT_EQUAL(sim.done_refused_param, 3u);
    CU_ASSERT_EQUAL(g_fsw.refused_param, 3u);
    CU_ASSERT_EQUAL(sim.done_instr, 0u);
    /* a refused value (negative gain) is named the same way */
    node_setup();
    ts_bus_sim_init(&sim);
    const ts_app_param_t neg[] = {{"busloop.gain", -1.0}};
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "busloop", neg, 1), TS_OK);
    CU_ASSERT_EQUAL(exchange(&sim, INT64_C(820497600000000), 1000.0, true), TS_OK);
    CU_ASSERT_EQUAL(sim.done_refused_param, 1u);
    /* the node's own parameters refused: named too (index into its configuration) */
    node_setup();
    g_cfg.params = bad;
    g_cfg.n_params = 3;
    ts_bus_sim_init(&sim);
    CU_ASSERT_EQUAL(exchange(&sim, INT64_C(820497600000000), 1000.0, true), TS_OK);
    CU_ASSERT_TRUE(sim.done_idle);
    CU_ASSERT_EQUAL(sim.done_refused_param, 3u);
}

static void test_fields_on_request(void)
{
    node_setup();
    g_cfg.fields_divisor = 0; /* the node would never send fields on its own */
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    const ts_time_us_t t0 = INT64_C(820497600000000);
    CU_ASSERT_EQUAL(exchange_fields(&sim, t0, TS_BUS_FIELDS_DEFAULT), TS_OK);
    CU_ASSERT_EQUAL(sim.n_fields, 0u);
    CU_ASSERT_EQUAL(exchange_fields(&sim, t0 + 100000, TS_BUS_FIELDS_SEND), TS_OK);
    CU_ASSERT_TRUE(sim.n_fields > 4u);
    char name[48]; /* names come with the first fields, even when that is not frame 0 */
    CU_ASSERT_EQUAL(ts_bus_sim_field_name(&sim, 4, name, sizeof name), TS_OK);
    CU_ASSERT_STRING_EQUAL(name, "busloop.m_x_Am2");
    g_cfg.fields_divisor = 1; /* SKIP overrides the node's divisor */
    sim.n_fields = 0;
    CU_ASSERT_EQUAL(exchange_fields(&sim, t0 + 200000, TS_BUS_FIELDS_SKIP), TS_OK);
    CU_ASSERT_EQUAL(sim.n_fields, 0u);
    CU_ASSERT_EQUAL(exchange_fields(&sim, t0 + 300000, TS_BUS_FIELDS_DEFAULT), TS_OK);
    CU_ASSERT_TRUE(sim.n_fields > 4u);
}

static void test_silent_peer_times_out(void)
{
    ts_loop_t lp;
    ts_loop_init(&lp); /* nobody answers */
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    ts_bus_sim_config_t c = {ts_loop_transport(&lp, 0), 1000, NULL, NULL, TS_BUS_FIELDS_DEFAULT};
    CU_ASSERT_EQUAL(ts_bus_sim_exchange(&sim, &c, 0, NULL), TS_ERR_TIME);
    CU_ASSERT_EQUAL(sim.timeouts, 1u);
    /* loopback queue full: refused and counted, nothing overwritten */
    ts_can_transport_t tp = ts_loop_transport(&lp, 1);
    ts_can_frame_t f = {1, 0, TS_CAN_FLAG_EFF, {0}};
    size_t ok = 0;
    for (size_t i = 0; i < TS_LOOP_CAPACITY + 3u; i++)
        ok += tp.send(tp.ctx, &f) == TS_OK;
    /* end 1 sends into queue 0, which is empty: capacity accepted, 3 refused */
    CU_ASSERT_EQUAL(ok, TS_LOOP_CAPACITY);
    CU_ASSERT_EQUAL(lp.ends[1].stats.dropped, 3u);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"mag frame matches cantools", test_mag_frame_matches_cantools},
        {"bit fields and signal ranges", test_bits_and_ranges},
        {"out-of-range sensor sent invalid", test_out_of_range_sensor_is_sent_invalid},
        {"slcan lines", test_slcan_lines},
        {"segments reordered and duplicated", test_seg_reorder_and_duplicates},
        {"segment loss dropped and counted", test_seg_loss_is_dropped_and_counted},
        {"interleaved messages, slot eviction", test_seg_interleaved_and_slot_eviction},
        {"flight node closes the loop", test_node_closes_the_loop},
        {"telecommands over the bus", test_node_telecommands},
        {"silent peer times out", test_silent_peer_times_out},
        {"PARAMS configure the node", test_params_configure_the_node},
        {"PARAMS for another app refuse the run", test_params_for_another_app_refuse_the_run},
        {"fields on request", test_fields_on_request},
        {"segment duplicate after completion", test_seg_duplicate_after_completion},
        {"END before and after init", test_end_before_and_after_init},
        {"TIME beyond the limit refused", test_time_beyond_limit_refused},
        {"simulator drops a stale incomplete message", test_sim_drops_stale_incomplete_message},
        {"refused parameter named in DONE", test_refused_parameter_named_in_done},
    };
    return TS_RUN_SUITE("bus", cases);
}
