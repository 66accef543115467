/* Bus link error paths and the full data pool (issue 15 coverage): every decoder's refusal
 * (null arguments, wrong identifier / length, malformed segments and PARAMS, out-of-sequence
 * frames), the full sensor and actuator pools through frames and back (tolerance: half the
 * signal's LSB as published in tools/can/topspin.dbc), values that do not fit sent invalid, and
 * the simulator side's refusals and decode errors. */
#include <string.h>
#include "topspin/app_busloop.h"
#include "topspin/bus.h"
#include "topspin/math.h"
#include "ts_test.h"

static const ts_time_us_t T0 = INT64_C(820497600000000);

static void test_frame_and_codec_refusals(void)
{
    ts_can_frame_t f = {0x800, 1, 0, {0}}; /* 12-bit id without EFF */
    CU_ASSERT_EQUAL(ts_can_frame_check(&f), TS_ERR_RANGE);
    f.flags = TS_CAN_FLAG_EFF;
    CU_ASSERT_EQUAL(ts_can_frame_check(&f), TS_OK);
    f.id = 0x20000000u;
    CU_ASSERT_EQUAL(ts_can_frame_check(&f), TS_ERR_RANGE);
    f.id = 1;
    f.dlc = 9;
    CU_ASSERT_EQUAL(ts_can_frame_check(&f), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_can_frame_check(NULL), TS_ERR_ARG);
    CU_ASSERT_PTR_NULL(ts_can_msg_find(0x1234));
    const ts_can_msg_t *time = ts_can_msg_find(TS_CAN_ID_TIME);
    int64_t raw[TS_CAN_MAX_SIGNALS] = {0};
    double phys[TS_CAN_MAX_SIGNALS] = {0};
    CU_ASSERT_EQUAL(ts_can_pack_raw(NULL, raw, &f), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_can_pack(time, NULL, &f), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_can_pack(time, phys, NULL), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(NULL, 1.0, raw), TS_ERR_ARG);
    /* 64-bit signed signal: 2^63 is out of range, -2^63 is the minimum */
    const ts_can_signal_t s64 = {"t", 0, 64, true, 1.0};
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(&s64, 9.2233720368547758e18, raw), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_can_phys_to_raw(&s64, -9.2233720368547758e18, raw), TS_OK);
    CU_ASSERT_EQUAL(raw[0], INT64_MIN);
    /* unpack: identifier or length mismatch, no output */
    phys[0] = 1.0;
    CU_ASSERT_EQUAL(ts_can_pack(time, phys, &f), TS_OK);
    f.dlc = 7;
    CU_ASSERT_EQUAL(ts_can_unpack_raw(time, &f, raw), TS_ERR_ARG);
    f.dlc = 8;
    CU_ASSERT_EQUAL(ts_can_unpack(ts_can_msg_find(TS_CAN_ID_STEP), &f, phys), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_can_unpack(time, &f, NULL), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_can_unpack(time, &f, phys), TS_OK);
    CU_ASSERT_EQUAL(phys[0], 1.0);
    /* bit fields outside the 64-bit payload are ignored / read as 0 */
    uint8_t d[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
    CU_ASSERT_EQUAL(ts_can_get_bits(d, 60, 8), 0u);
    CU_ASSERT_EQUAL(ts_can_get_bits(d, 0, 0), 0u);
    ts_can_put_bits(d, 60, 8, 0);
    CU_ASSERT_EQUAL(d[7], 0xFF);
}

static void test_slcan_refusals(void)
{
    ts_can_frame_t f = {0x123, 2, 0, {1, 2}}, g;
    char line[TS_SLCAN_MAX_LINE];
    CU_ASSERT_EQUAL(ts_slcan_encode(&f, line, 8), 0u); /* "t12320102\r" needs 11 */
    CU_ASSERT_EQUAL(ts_slcan_encode(NULL, line, sizeof line), 0u);
    f.dlc = 9;
    CU_ASSERT_EQUAL(ts_slcan_encode(&f, line, sizeof line), 0u);
    f = (ts_can_frame_t){0x123, 3, TS_CAN_FLAG_RTR, {0}};
    CU_ASSERT_EQUAL(ts_slcan_encode(&f, line, sizeof line), 6u);
    CU_ASSERT_STRING_EQUAL(line, "r1233\r");
    CU_ASSERT_EQUAL(ts_slcan_decode("r1233", 5, &g), TS_OK);
    CU_ASSERT(g.dlc == 3 && (g.flags & TS_CAN_FLAG_RTR) && !(g.flags & TS_CAN_FLAG_EFF));
    const char *bad[] = {"t12", "t1G34DEADBEEF", "t1234DEADBEEG", "t123", "T1234567", "t1231AAB",
                         "",    "T123456789"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        CU_ASSERT_NOT_EQUAL(ts_slcan_decode(bad[i], strlen(bad[i]), &g), TS_OK);
    CU_ASSERT_EQUAL(ts_slcan_decode(NULL, 3, &g), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_slcan_decode("V", 1, &g), TS_ERR_EMPTY);
    CU_ASSERT_EQUAL(ts_hex_digit('g'), -1);
    CU_ASSERT_EQUAL(ts_hex_digit('f'), 15);
    /* receiver: an empty line and a line too long are skipped; the next frame still decodes */
    ts_slcan_rx_t rx;
    ts_slcan_rx_init(&rx);
    int frames = 0;
    const char *stream = "\r\rT00000000000000000000000000000000000000000\rt1230\r";
    for (const char *p = stream; *p; p++)
        frames += ts_slcan_rx_byte(&rx, (uint8_t)*p, &g) == TS_OK;
    CU_ASSERT_EQUAL(frames, 1);
    CU_ASSERT(g.id == 0x123 && g.dlc == 0);
    CU_ASSERT_EQUAL(rx.errors, 1u);
}

static void test_seg_refusals(void)
{
    uint8_t msg[TS_SEG_MAX_BYTES + 1] = {0}, out[TS_SEG_MAX_BYTES];
    ts_can_frame_t f[200];
    CU_ASSERT_EQUAL(ts_seg_split(1, 0, msg, 0, f, 200), 0u);
    CU_ASSERT_EQUAL(ts_seg_split(1, 0, msg, TS_SEG_MAX_BYTES + 1, f, 200), 0u);
    CU_ASSERT_EQUAL(ts_seg_split(1, 0, msg, 100, f, 3), 0u);
    CU_ASSERT_EQUAL(ts_seg_split(1, 0, NULL, 100, f, 200), 0u);
    CU_ASSERT_EQUAL(ts_seg_split(1, 0, msg, TS_SEG_MAX_BYTES, f, 200), 172u);
    CU_ASSERT_EQUAL(ts_seg_send(NULL, 1, 0, msg, 10), 0u);
    ts_seg_rx_t rx;
    ts_seg_rx_init(&rx);
    ts_seg_rx_init(NULL);
    const ts_seg_rx_config_t c = {1000000};
    size_t len = 99;
    CU_ASSERT_EQUAL(ts_seg_rx_feed(NULL, &c, 0, &f[0], out, sizeof out, &len), TS_ERR_ARG);
    ts_can_frame_t g = f[1];
    g.dlc = 9;
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &c, 0, &g, out, sizeof out, &len), TS_ERR_ARG);
    g.dlc = 2;
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &c, 0, &g, out, sizeof out, &len), TS_ERR_RANGE);
    g = f[1];
    g.data[1] = 200; /* index beyond any message */
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &c, 0, &g, out, sizeof out, &len), TS_ERR_RANGE);
    g = f[0];
    g.data[2] = g.data[3] = 0; /* segment 0 announcing length 0 */
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &c, 0, &g, out, sizeof out, &len), TS_ERR_RANGE);
    /* a late segment 0 announcing fewer segments than already arrived: the slot is refused */
    ts_seg_split(TS_CAN_ID_SEG_TM, 7, msg, 100, f, 200);
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &c, 0, &f[17], out, sizeof out, &len), TS_OK);
    g = f[0];
    g.data[2] = 20; /* 20 bytes: 4 segments */
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &c, 0, &g, out, sizeof out, &len), TS_ERR_RANGE);
    /* a short frame once segment 0 is in */
    ts_seg_rx_init(&rx);
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &c, 0, &f[0], out, sizeof out, &len), TS_OK);
    g = f[1];
    g.dlc = 5;
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &c, 0, &g, out, sizeof out, &len), TS_ERR_RANGE);
    /* complete, but larger than the caller's buffer: dropped and counted, not truncated */
    ts_seg_rx_init(&rx);
    size_t n = ts_seg_split(TS_CAN_ID_SEG_TM, 8, msg, 100, f, 200);
    ts_status_t st = TS_OK;
    for (size_t k = 0; k < n; k++)
        st = ts_seg_rx_feed(&rx, &c, 0, &f[k], out, 50, &len);
    CU_ASSERT_EQUAL(st, TS_ERR_FULL);
    CU_ASSERT_EQUAL(len, 0u);
    CU_ASSERT_EQUAL(rx.dropped_incomplete, 1u);
    const ts_seg_rx_config_t none = {0};
    CU_ASSERT_EQUAL(ts_seg_rx_expire(&rx, &none, INT64_MAX), 0u);
    CU_ASSERT_EQUAL(ts_seg_rx_expire(NULL, &c, 0), 0u);
    CU_ASSERT_EQUAL(ts_seg_rx_drop_before(NULL, 0), 0u);
    /* the memory of completed messages holds TS_SEG_DONE_IDS identifiers, the oldest goes */
    ts_seg_rx_init(&rx);
    uint8_t two[2] = {1, 2};
    for (uint32_t id = 0; id <= TS_SEG_DONE_IDS; id++) {
        ts_seg_split(TS_CAN_ID_SEG_TM + id, 1, two, 2, f, 1);
        CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &none, (ts_time_us_t)id, &f[0], out, 4, &len), TS_OK);
        CU_ASSERT_EQUAL(len, 2u);
    }
    ts_seg_split(TS_CAN_ID_SEG_TM, 1, two, 2, f, 1); /* the first identifier was forgotten */
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &none, 9, &f[0], out, 4, &len), TS_OK);
    CU_ASSERT_EQUAL(len, 2u);
    ts_seg_split(TS_CAN_ID_SEG_TM + TS_SEG_DONE_IDS, 1, two, 2, f, 1); /* the last one was not */
    CU_ASSERT_EQUAL(ts_seg_rx_feed(&rx, &none, 9, &f[0], out, 4, &len), TS_OK);
    CU_ASSERT_EQUAL(len, 0u);
}

/* The full sensor pool through frames and back. */
static void test_sensor_pool_round_trip(void)
{
    ts_sensors_t s, r;
    memset(&s, 0, sizeof s);
    s.sun2.valid = true;
    s.sun2.t_us = T0 - 12345;
    s.sun2.k1 = 4321;
    s.sun2.k2 = 65535;
    s.sun2.alpha_rad = 0.7;
    s.sun2.beta_rad = -1.2;
    ts_v3_set(s.sun2.s_body, 0.6, -0.8, 0.0);
    s.dss.crossing = s.dss.valid = true;
    s.dss.t_crossing_us = T0 - 54321;
    s.dss.aspect_code = 87;
    s.dss.toggle_bit = 1;
    s.mag.valid = true;
    ts_v3_set(s.mag.b_body_nT, -12345.6, 23456.7, 50000.0);
    s.gyro.n = TS_MAX_GYROS;
    s.gyro.t_us = T0 - 1000;
    for (unsigned i = 0; i < TS_MAX_GYROS; i++) {
        s.gyro.valid[i] = true;
        s.gyro.rate_radps[i] = 0.01 * (i + 1.0) - 0.025;
    }
    s.star.valid = true;
    const double q[4] = {-0.5, 0.5, -0.5, 0.5}; /* q0 < 0: the other hemisphere is sent */
    memcpy(s.star.q_body_eci, q, sizeof q);
    s.wheels.valid = true;
    s.wheels.n = TS_MAX_WHEELS;
    for (unsigned i = 0; i < TS_MAX_WHEELS; i++)
        s.wheels.speed_radps[i] = 100.0 * i - 150.0;
    s.ref.sun_valid = s.ref.field_valid = s.ref.pos_valid = true;
    ts_v3_set(s.ref.sun_eci, 0.0, 0.6, 0.8);
    ts_v3_set(s.ref.b_eci_nT, 1000.0, -2000.0, 3000.0);
    ts_v3_set(s.ref.r_eci_km, 7000.0, -123.456, 1000.0);
    ts_can_frame_t f[TS_BUS_MAX_SENSOR_FRAMES];
    uint32_t bad = 0;
    size_t n = ts_bus_encode_sensors(&s, T0, f, TS_BUS_MAX_SENSOR_FRAMES, &bad);
    CU_ASSERT_EQUAL(bad, 0u);
    /* one frame per gyro (its rate): the mounting axes are configuration, not sampled */
    CU_ASSERT_EQUAL(n, 3u + 1u + 1u + TS_MAX_GYROS + 1u + TS_MAX_WHEELS + 4u);
    CU_ASSERT_EQUAL(n, TS_BUS_MAX_SENSOR_FRAMES);
    memset(&r, 0, sizeof r);
    for (size_t i = 0; i < n; i++)
        CU_ASSERT_EQUAL(ts_bus_decode_sensor(&f[i], T0, &r), TS_OK);
    CU_ASSERT(r.sun2.valid && r.sun2.k1 == 4321 && r.sun2.k2 == 65535);
    CU_ASSERT_EQUAL(r.sun2.t_us, T0 - 12345);
    TS_ASSERT_NEAR(r.sun2.alpha_rad, 0.7, 0.5e-9);
    TS_ASSERT_NEAR(r.sun2.beta_rad, -1.2, 0.5e-9);
    TS_ASSERT_NEAR(r.sun2.s_body[1], -0.8, 0.5e-6);
    CU_ASSERT(r.dss.crossing && r.dss.valid && r.dss.aspect_code == 87 && r.dss.toggle_bit == 1);
    CU_ASSERT_EQUAL(r.dss.t_crossing_us, T0 - 54321);
    CU_ASSERT_TRUE(r.mag.valid);
    for (int k = 0; k < 3; k++)
        TS_ASSERT_NEAR(r.mag.b_body_nT[k], s.mag.b_body_nT[k], 0.05 + 1e-9);
    CU_ASSERT_EQUAL(r.gyro.n, TS_MAX_GYROS);
    CU_ASSERT_EQUAL(r.gyro.t_us, T0 - 1000);
    for (unsigned i = 0; i < TS_MAX_GYROS; i++) {
        CU_ASSERT_TRUE(r.gyro.valid[i]);
        TS_ASSERT_NEAR(r.gyro.rate_radps[i], s.gyro.rate_radps[i], 0.5e-10);
    }
    CU_ASSERT_TRUE(r.star.valid);
    for (int k = 0; k < 4; k++) /* the same rotation: -q */
        TS_ASSERT_NEAR(r.star.q_body_eci[k], -q[k], 1e-6);
    CU_ASSERT(r.wheels.valid && r.wheels.n == TS_MAX_WHEELS);
    for (unsigned i = 0; i < TS_MAX_WHEELS; i++)
        TS_ASSERT_NEAR(r.wheels.speed_radps[i], s.wheels.speed_radps[i], 0.5e-7);
    CU_ASSERT(r.ref.sun_valid && r.ref.field_valid && r.ref.pos_valid);
    TS_ASSERT_NEAR(r.ref.sun_eci[2], 0.8, 0.5e-6);
    TS_ASSERT_NEAR(r.ref.b_eci_nT[1], -2000.0, 0.05);
    TS_ASSERT_NEAR(r.ref.r_eci_km[1], -123.456, 0.5e-3);
    TS_ASSERT_NEAR(r.ref.r_eci_km[2], 1000.0, 0.5e-3);
    /* invalidation clears every valid flag */
    ts_bus_sensors_invalidate(&r);
    ts_bus_sensors_invalidate(NULL);
    CU_ASSERT(!r.sun2.valid && !r.dss.valid && !r.dss.crossing && !r.mag.valid &&
              !r.gyro.valid[3] && !r.star.valid && !r.wheels.valid && !r.ref.sun_valid &&
              !r.ref.field_valid && !r.ref.pos_valid);
}

/* Values a signal cannot carry: that sensor goes out invalid (counted), the others are intact. */
static void test_sensor_values_that_do_not_fit(void)
{
    ts_sensors_t s, r;
    memset(&s, 0, sizeof s);
    s.sun2.valid = true;
    s.sun2.t_us = T0;
    s.sun2.alpha_rad = 3.0; /* 32-bit at 1e-9 rad: +/- 2.147 rad */
    s.gyro.n = 2;
    s.gyro.t_us = T0;
    s.gyro.valid[0] = s.gyro.valid[1] = true;
    s.gyro.rate_radps[0] = 60.0; /* 40-bit at 1e-10: +/- 54.98 rad/s */
    s.gyro.rate_radps[1] = 0.1;
    s.ref.pos_valid = true;
    ts_v3_set(s.ref.r_eci_km, 3.0e6, 0.0, 0.0); /* 32-bit at 1e-3 km: +/- 2.1e6 km */
    s.star.valid = true;
    s.star.q_body_eci[1] = NAN;
    ts_can_frame_t f[TS_BUS_MAX_SENSOR_FRAMES];
    uint32_t bad = 0;
    size_t n = ts_bus_encode_sensors(&s, T0, f, TS_BUS_MAX_SENSOR_FRAMES, &bad);
    CU_ASSERT_EQUAL(bad, 4u);
    memset(&r, 0xFF, sizeof r);
    for (size_t i = 0; i < n; i++)
        CU_ASSERT_EQUAL(ts_bus_decode_sensor(&f[i], T0, &r), TS_OK);
    CU_ASSERT_FALSE(r.sun2.valid);
    CU_ASSERT_FALSE(r.gyro.valid[0]);
    CU_ASSERT_TRUE(r.gyro.valid[1]); /* the other gyro is intact */
    TS_ASSERT_NEAR(r.gyro.rate_radps[1], 0.1, 0.5e-10);
    CU_ASSERT_FALSE(r.ref.pos_valid);
    CU_ASSERT_FALSE(r.star.valid);
    CU_ASSERT_EQUAL(ts_bus_encode_sensors(&s, T0, f, TS_BUS_MAX_SENSOR_FRAMES - 1u, NULL), 0u);
    CU_ASSERT_EQUAL(ts_bus_encode_sensors(NULL, T0, f, TS_BUS_MAX_SENSOR_FRAMES, NULL), 0u);
    CU_ASSERT_EQUAL(ts_bus_decode_sensor(NULL, T0, &r), TS_ERR_ARG);
    ts_can_frame_t g = f[0];
    g.dlc = 3;
    CU_ASSERT_EQUAL(ts_bus_decode_sensor(&g, T0, &r), TS_ERR_ARG);
    g.id = TS_CAN_ID_COIL01; /* an actuator frame is no sensor */
    CU_ASSERT_EQUAL(ts_bus_decode_sensor(&g, T0, &r), TS_ERR_UNKNOWN_OPCODE);
    /* the retired GYRO_AXIS0-3 identifiers (issue 20) are no frame any more */
    g.dlc = 8;
    for (uint32_t id = 0x04000048u; id < 0x0400004Cu; id++) {
        g.id = id;
        CU_ASSERT_PTR_NULL(ts_can_msg_find(id));
        CU_ASSERT_EQUAL(ts_bus_decode_sensor(&g, T0, &r), TS_ERR_UNKNOWN_OPCODE);
    }
}

static void test_actuator_pool_round_trip(void)
{
    ts_actuators_t a, r;
    memset(&a, 0, sizeof a);
    const double dip[4] = {-400.0, 12.5, 0.0, 399.9};
    const double tq[4] = {0.2, -0.2, 0.05, 0.0};
    for (int i = 0; i < 4; i++) {
        a.coil_dipole_Am2[i] = dip[i];
        a.coil_on[i] = i != 2;
        a.wheel_torque_Nm[i] = tq[i];
    }
    a.ts_pulse_armed = a.ts_pulse_extrapolating = a.spring_on = true;
    a.ts_pulse_t_us = T0 + 123456;
    ts_can_frame_t f[TS_BUS_MAX_ACT_FRAMES];
    uint32_t bad = 0;
    size_t n = ts_bus_encode_actuators(&a, T0, f, TS_BUS_MAX_ACT_FRAMES, &bad);
    CU_ASSERT_EQUAL(n, 5u);
    CU_ASSERT_EQUAL(bad, 0u);
    memset(&r, 0, sizeof r);
    for (size_t i = 0; i < n; i++)
        CU_ASSERT_EQUAL(ts_bus_decode_actuator(&f[i], T0, &r), TS_OK);
    for (int i = 0; i < 4; i++) {
        TS_ASSERT_NEAR(r.coil_dipole_Am2[i], dip[i], 0.01);
        CU_ASSERT_EQUAL(r.coil_on[i], a.coil_on[i]);
        TS_ASSERT_NEAR(r.wheel_torque_Nm[i], tq[i], 1e-6);
    }
    CU_ASSERT(r.ts_pulse_armed && r.ts_pulse_extrapolating && r.spring_on && !r.float_caged &&
              !r.boom_deploy);
    CU_ASSERT_EQUAL(r.ts_pulse_t_us, T0 + 123456);
    /* a dipole that does not fit: that frame zeroed and counted */
    a.coil_dipole_Am2[0] = INFINITY;
    bad = 0;
    n = ts_bus_encode_actuators(&a, T0, f, TS_BUS_MAX_ACT_FRAMES, &bad);
    CU_ASSERT_EQUAL(bad, 1u);
    CU_ASSERT_EQUAL(ts_bus_decode_actuator(&f[0], T0, &r), TS_OK);
    CU_ASSERT_EQUAL(r.coil_dipole_Am2[1], 0.0);
    CU_ASSERT_EQUAL(ts_bus_encode_actuators(&a, T0, f, 4, NULL), 0u);
    CU_ASSERT_EQUAL(ts_bus_encode_actuators(NULL, T0, f, 5, NULL), 0u);
    CU_ASSERT_EQUAL(ts_bus_decode_actuator(NULL, T0, &r), TS_ERR_ARG);
    ts_can_frame_t g = f[1];
    g.dlc = 2;
    CU_ASSERT_EQUAL(ts_bus_decode_actuator(&g, T0, &r), TS_ERR_ARG);
    g.id = TS_CAN_ID_MAG;
    CU_ASSERT_EQUAL(ts_bus_decode_actuator(&g, T0, &r), TS_ERR_UNKNOWN_OPCODE);
}

/* ---- flight node driven directly, its frames captured ---- */
static ts_busloop_app_t g_app;
static ts_bus_fsw_t g_node;
static ts_bus_fsw_config_t g_cfg;
static ts_can_frame_t g_out[256];
static size_t g_n_out;
static bool g_refuse_tx;

static ts_status_t capture(void *ctx, const ts_can_frame_t *f)
{
    (void)ctx;
    if (g_refuse_tx)
        return TS_ERR_FULL;
    if (g_n_out < 256u)
        g_out[g_n_out++] = *f;
    return TS_OK;
}

static uint32_t g_icount;
static uint32_t icount(void)
{
    return g_icount += 1000u;
}

static void node_init(void)
{
    ts_can_transport_t tp = {NULL, capture, NULL, NULL};
    g_cfg = (ts_bus_fsw_config_t){&ts_app_busloop_ops, &g_app, tp, 1, NULL, NULL, 0};
    CU_ASSERT_EQUAL_FATAL(ts_bus_fsw_init(&g_node, &g_cfg), TS_OK);
    g_n_out = 0;
    g_refuse_tx = false;
}

static ts_status_t feed(uint32_t id, const int64_t *raw)
{
    ts_can_frame_t f;
    CU_ASSERT_EQUAL(ts_can_pack_raw(ts_can_msg_find(id), raw, &f), TS_OK);
    return ts_bus_fsw_on_frame(&g_node, &g_cfg, &f);
}

static ts_status_t frame(ts_time_us_t t, uint32_t n_sensor)
{
    const int64_t tt[] = {t};
    (void)feed(TS_CAN_ID_TIME, tt);
    const int64_t st[] = {g_node.frame, n_sensor, TS_BUS_FIELDS_DEFAULT};
    return feed(TS_CAN_ID_STEP, st);
}

/* Feed a segmented message into the node. */
static void feed_msg(uint32_t id, uint8_t seq, const uint8_t *msg, size_t len)
{
    ts_can_frame_t f[200];
    size_t n = ts_seg_split(id, seq, msg, len, f, 200);
    for (size_t i = 0; i < n; i++)
        (void)ts_bus_fsw_on_frame(&g_node, &g_cfg, &f[i]);
}

static void test_node_refusals(void)
{
    ts_bus_fsw_config_t c = {0};
    CU_ASSERT_EQUAL(ts_bus_fsw_init(&g_node, &c), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_bus_fsw_init(NULL, &g_cfg), TS_ERR_ARG);
    node_init();
    CU_ASSERT_EQUAL(ts_bus_fsw_on_frame(&g_node, &g_cfg, NULL), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_bus_fsw_step(NULL, &g_cfg, T0), TS_ERR_ARG);
    /* a telecommand before the application runs is refused */
    const int64_t tc[TS_CAN_MAX_SIGNALS] = {TS_TC_EXEC_NOOP, 0};
    (void)feed(TS_CAN_ID_TC, tc);
    CU_ASSERT_EQUAL(g_node.tc_rejected, 1u);
    /* a TIME with the wrong length, an unknown identifier, a sensor frame with a wrong length */
    ts_can_frame_t f = {TS_CAN_ID_TIME, 7, TS_CAN_FLAG_EFF, {0}};
    CU_ASSERT_EQUAL(ts_bus_fsw_on_frame(&g_node, &g_cfg, &f), TS_ERR_ARG);
    f.id = 0x1ABCDEF;
    CU_ASSERT_EQUAL(ts_bus_fsw_on_frame(&g_node, &g_cfg, &f), TS_ERR_UNKNOWN_OPCODE);
    f.id = TS_CAN_ID_MAG;
    f.dlc = 4;
    CU_ASSERT_EQUAL(ts_bus_fsw_on_frame(&g_node, &g_cfg, &f), TS_ERR_ARG);
    f.id = TS_CAN_ID_STEP;
    CU_ASSERT_EQUAL(ts_bus_fsw_on_frame(&g_node, &g_cfg, &f), TS_ERR_ARG);
    CU_ASSERT_EQUAL(g_node.decode_errors, 2u);
    CU_ASSERT_EQUAL(g_node.unknown_ids, 1u);
    CU_ASSERT_EQUAL(g_node.seq_errors, 1u);
    /* frames run; a STEP with the wrong frame number or more sensor frames than arrived is
     * counted, the frame still runs */
    CU_ASSERT_EQUAL(frame(T0, 0), TS_OK);
    const int64_t tt[] = {T0 + 100000};
    (void)feed(TS_CAN_ID_TIME, tt);
    const int64_t st[] = {77, 3, TS_BUS_FIELDS_SKIP};
    CU_ASSERT_EQUAL(feed(TS_CAN_ID_STEP, st), TS_OK);
    CU_ASSERT_EQUAL(g_node.seq_errors, 2u);
    CU_ASSERT_EQUAL(g_node.missing_sensor_frames, 3u);
    CU_ASSERT_EQUAL(g_node.steps, 2u);
    /* a single-frame TC announcing more than 5 data bytes */
    const int64_t tc6[TS_CAN_MAX_SIGNALS] = {TS_TC_EXEC_NOOP, 6};
    (void)feed(TS_CAN_ID_TC, tc6);
    CU_ASSERT_EQUAL(g_node.tc_rejected, 2u);
    /* segmented TCs: too short, bad time-tag flag, length field not the message's, corrupt */
    uint8_t m[16] = {0};
    feed_msg(TS_CAN_ID_SEG_TC, 1, m, 11);
    m[10] = 2;
    feed_msg(TS_CAN_ID_SEG_TC, 2, m, 12);
    m[10] = 0;
    m[11] = 3;
    feed_msg(TS_CAN_ID_SEG_TC, 3, m, 12);
    CU_ASSERT_EQUAL(g_node.tc_rejected, 5u);
    ts_can_frame_t bad = {TS_CAN_ID_SEG_TC, 2, TS_CAN_FLAG_EFF, {4, 0}};
    (void)ts_bus_fsw_on_frame(&g_node, &g_cfg, &bad);
    CU_ASSERT_EQUAL(g_node.tc_rejected, 6u);
    /* a valid segmented immediate TC (6 data bytes) is accepted */
    m[11] = 6;
    m[8] = 0;
    m[9] = TS_TC_EXEC_NOOP;
    feed_msg(TS_CAN_ID_SEG_TC, 5, m, 18 > sizeof m ? 16 : 18);
    CU_ASSERT_EQUAL(g_node.tc_accepted, 0u); /* 16 bytes sent for a declared 18: refused */
    uint8_t m18[18] = {0};
    m18[9] = TS_TC_EXEC_NOOP;
    m18[11] = 6;
    feed_msg(TS_CAN_ID_SEG_TC, 6, m18, 18);
    CU_ASSERT_EQUAL(g_node.tc_accepted, 1u);
    /* transmit failures are counted */
    g_refuse_tx = true;
    CU_ASSERT_EQUAL(frame(T0 + 200000, 0), TS_OK);
    CU_ASSERT_TRUE(g_node.tx_errors >= 2u);
}

static void test_node_params_malformed(void)
{
    /* PARAMS: u8 n, name, u8 flags, u8 count, count x (u8 n, key, f64) */
    const uint8_t ok[] = {7,   'b',  'u',  's',  'l',  'o',  'o',  'p',  1,   1,   12,
                          'b', 'u',  's',  'l',  'o',  'o',  'p',  '.',  'g', 'a', 'i',
                          'n', 0x3F, 0x50, 0x62, 0x4D, 0xD2, 0xF1, 0xA9, 0xFC};
    uint8_t m[sizeof ok + 1];
    struct {
        size_t len;
        size_t at;
        uint8_t value;
    } cases[] = {
        {sizeof ok, 0, 0},  /* empty name */
        {sizeof ok, 0, 64}, /* name longer than TS_BUS_MAX_KEY */
        {sizeof ok, 9, TS_BUS_MAX_PARAMS + 1},
        {sizeof ok, 10, 0},     /* empty key */
        {sizeof ok - 1u, 0, 7}, /* value cut short */
        {sizeof ok + 1u, 0, 7}, /* a trailing byte */
        {9, 0, 7},              /* ends after the flags */
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        node_init();
        memset(m, 0, sizeof m);
        memcpy(m, ok, sizeof ok);
        m[cases[k].at] = cases[k].value;
        feed_msg(TS_CAN_ID_SEG_PARAMS, (uint8_t)k, m, cases[k].len);
        CU_ASSERT_EQUAL(g_node.config_status, TS_ERR_RANGE);
        CU_ASSERT_EQUAL(g_node.params_rejected, 1u);
        CU_ASSERT_EQUAL(frame(T0, 0), TS_ERR_RANGE); /* the run is refused, DONE says Idle */
        CU_ASSERT_FALSE(g_node.started);
    }
    /* the well-formed message configures the node (gain 1e-3: 0x3F50624DD2F1A9FC) */
    node_init();
    feed_msg(TS_CAN_ID_SEG_PARAMS, 1, ok, sizeof ok);
    CU_ASSERT_EQUAL(g_node.config_status, TS_OK);
    CU_ASSERT_EQUAL(frame(T0, 0), TS_OK);
    TS_ASSERT_NEAR(g_app.cfg.gain, 1e-3, 0.0);
    /* a corrupted PARAMS segment is counted and changes nothing */
    ts_can_frame_t bad = {TS_CAN_ID_SEG_PARAMS, 2, TS_CAN_FLAG_EFF, {9, 0}};
    (void)ts_bus_fsw_on_frame(&g_node, &g_cfg, &bad);
    CU_ASSERT_EQUAL(g_node.params_rejected, 1u);
}

static void test_node_instruction_count(void)
{
    node_init();
    g_cfg.icount = icount;
    CU_ASSERT_EQUAL(frame(T0, 0), TS_OK);
    CU_ASSERT_EQUAL(g_node.last_instr, 1000u);
    CU_ASSERT_EQUAL(g_node.max_instr, 1000u);
    /* DONE carries it: the last frame sent */
    ts_can_frame_t *d = &g_out[g_n_out - 1u];
    int64_t raw[TS_CAN_MAX_SIGNALS];
    CU_ASSERT_EQUAL_FATAL(ts_can_unpack_raw(ts_can_msg_find(TS_CAN_ID_DONE), d, raw), TS_OK);
    CU_ASSERT_EQUAL(raw[2], 1000);
    CU_ASSERT_EQUAL(raw[3], 0);
    /* a frame time that does not advance: the application refuses the step, DONE carries it */
    CU_ASSERT_EQUAL(frame(T0, 0), TS_ERR_TIME);
    CU_ASSERT_EQUAL(g_node.step_errors, 1u);
}

/* ---- simulator side ---- */
static ts_status_t refuse(void *ctx, const ts_can_frame_t *f)
{
    (void)ctx;
    (void)f;
    return TS_ERR_FULL;
}

static ts_can_frame_t g_rx[64];
static size_t g_rx_n, g_rx_k;
static ts_status_t from_list(void *ctx, ts_can_frame_t *f, int64_t timeout_us)
{
    (void)ctx;
    (void)timeout_us;
    if (g_rx_k >= g_rx_n)
        return TS_ERR_EMPTY;
    *f = g_rx[g_rx_k++];
    return TS_OK;
}

static ts_status_t sink(void *ctx, const ts_can_frame_t *f)
{
    (void)ctx;
    (void)f;
    return TS_OK;
}

static void push_done(uint32_t frame_no, bool idle)
{
    const int64_t d[] = {frame_no, TS_OK, 0, idle};
    (void)ts_can_pack_raw(ts_can_msg_find(TS_CAN_ID_DONE), d, &g_rx[g_rx_n++]);
}

static void test_sim_refusals_and_decode_errors(void)
{
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    ts_bus_sim_init(NULL);
    ts_can_transport_t tp = {NULL, refuse, from_list, NULL};
    ts_bus_sim_config_t c = {tp, 0, NULL, NULL, TS_BUS_FIELDS_DEFAULT};
    ts_tc_t tc = {0, TS_TC_EXEC_NOOP, 0, {0}};
    CU_ASSERT_EQUAL(ts_bus_sim_exchange(&sim, &c, T0, NULL), TS_ERR_FULL); /* TIME refused */
    CU_ASSERT_EQUAL(ts_bus_sim_exchange_tc(&sim, &c, T0, NULL, NULL, 1), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_bus_sim_exchange(NULL, &c, T0, NULL), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_bus_sim_send_tc(&sim, &c, NULL, false), TS_ERR_ARG);
    tc.len = TS_TC_MAX_DATA + 1;
    CU_ASSERT_EQUAL(ts_bus_sim_send_tc(&sim, &c, &tc, false), TS_ERR_ARG);
    tc.len = 10; /* segmented, refused by the transport */
    CU_ASSERT_EQUAL(ts_bus_sim_send_tc(&sim, &c, &tc, false), TS_ERR_FULL);
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(NULL, &c, "busloop", NULL, 0), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "", NULL, 0), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "busloop", NULL, 0), TS_ERR_FULL);
    char key[TS_BUS_MAX_KEY + 2];
    memset(key, 'k', sizeof key - 1u);
    key[sizeof key - 1u] = '\0';
    const ts_app_param_t longkey[] = {{key, 1.0}};
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "busloop", longkey, 1), TS_ERR_RANGE);
    /* 16 keys of 30 characters: 496 bytes of key text > TS_BUS_PARAMS_TEXT */
    static char keys[TS_BUS_MAX_PARAMS][31];
    ts_app_param_t many[TS_BUS_MAX_PARAMS];
    for (size_t i = 0; i < TS_BUS_MAX_PARAMS; i++) {
        memset(keys[i], 'a' + (int)i, 30);
        many[i] = (ts_app_param_t){keys[i], 1.0};
    }
    CU_ASSERT_EQUAL(ts_bus_sim_send_params(&sim, &c, "busloop", many, TS_BUS_MAX_PARAMS),
                    TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_bus_sim_send_end(NULL, &c, 0), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_bus_sim_send_end(&sim, &c, 0), TS_ERR_FULL);
    char name[8];
    CU_ASSERT_EQUAL(ts_bus_sim_field_name(&sim, 0, name, 0), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_bus_sim_field_name(&sim, 0, name, sizeof name), TS_ERR_EMPTY);
    /* receive side: a DONE with a wrong length, an unknown frame, a FIELDS message whose count
     * does not match its length, NAMES, then the DONE; then silence (timeout) at END */
    c.tp.send = sink;
    g_rx_n = g_rx_k = 0;
    g_rx[g_rx_n++] = (ts_can_frame_t){TS_CAN_ID_DONE, 4, TS_CAN_FLAG_EFF, {0}};
    g_rx[g_rx_n++] = (ts_can_frame_t){0x1ABCDEF, 1, TS_CAN_FLAG_EFF, {0}};
    uint8_t fields[1 + 8] = {2}; /* says 2 values, carries 1 */
    g_rx_n += ts_seg_split(TS_CAN_ID_SEG_FIELDS, 0, fields, sizeof fields, &g_rx[g_rx_n], 8);
    const uint8_t names[] = "a.b\nlong.name\n";
    g_rx_n += ts_seg_split(TS_CAN_ID_SEG_NAMES, 0, names, sizeof names - 1u, &g_rx[g_rx_n], 8);
    g_rx[g_rx_n] = g_rx[g_rx_n - 1u];
    g_rx[g_rx_n++].data[1] = 200; /* a malformed segment (index beyond any message) */
    push_done(0, false);
    CU_ASSERT_EQUAL(ts_bus_sim_exchange(&sim, &c, T0, NULL), TS_OK);
    CU_ASSERT_EQUAL(sim.decode_errors, 3u);
    CU_ASSERT_EQUAL(sim.unknown_ids, 1u);
    CU_ASSERT_EQUAL(sim.n_fields, 0u);
    CU_ASSERT_EQUAL(ts_bus_sim_field_name(&sim, 1, name, sizeof name), TS_OK);
    CU_ASSERT_STRING_EQUAL(name, "long.na"); /* cut to the buffer */
    CU_ASSERT_EQUAL(ts_bus_sim_field_name(&sim, 2, name, sizeof name), TS_ERR_EMPTY);
    CU_ASSERT_EQUAL(ts_bus_sim_send_end(&sim, &c, 0), TS_ERR_TIME);
    CU_ASSERT_EQUAL(sim.timeouts, 1u);
    /* a DONE of an older frame is not this frame's */
    g_rx_n = g_rx_k = 0;
    push_done(0, false);
    push_done(1, true);
    CU_ASSERT_EQUAL(ts_bus_sim_exchange(&sim, &c, T0 + 100000, NULL), TS_OK);
    CU_ASSERT_EQUAL(g_rx_k, 2u);
    CU_ASSERT_TRUE(sim.done_idle);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"frame and codec refusals", test_frame_and_codec_refusals},
        {"slcan refusals", test_slcan_refusals},
        {"segment refusals", test_seg_refusals},
        {"sensor pool round trip", test_sensor_pool_round_trip},
        {"sensor values that do not fit", test_sensor_values_that_do_not_fit},
        {"actuator pool round trip", test_actuator_pool_round_trip},
        {"node refusals", test_node_refusals},
        {"node PARAMS malformed", test_node_params_malformed},
        {"node instruction count", test_node_instruction_count},
        {"simulator refusals and decode errors", test_sim_refusals_and_decode_errors},
    };
    return TS_RUN_SUITE("bus_errors", cases);
}
