/* Fuzz target fsw_node: CAN frames into the flight node (src/bus/fsw.c) running any registered
 * application: every frame type in any order, END / PARAMS / STEP / TC before the first TIME,
 * raw frames with any identifier and length, well-formed TIME/STEP sequences so frames run,
 * PARAMS and telecommands through the simulator side's encoders (segmented or not).
 * Properties: every frame the node sends passes ts_can_frame_check and a DONE unpacks with the
 * node's frame number; a node whose application is not running says so (Idle); actuator
 * commands stay finite; the node's counters only grow. */
#include <string.h>
#include "fuzz_common.h"

static ts_bus_fsw_t g_node;
static ts_bus_fsw_config_t g_cfg;
static uint32_t g_sent, g_done;

static ts_status_t node_send(void *ctx, const ts_can_frame_t *f)
{
    (void)ctx;
    FZ_CHECK(ts_can_frame_check(f) == TS_OK);
    g_sent++;
    if (f->id == TS_CAN_ID_DONE) {
        int64_t raw[TS_CAN_MAX_SIGNALS];
        FZ_CHECK(ts_can_unpack_raw(ts_can_msg_find(TS_CAN_ID_DONE), f, raw) == TS_OK);
        FZ_CHECK((uint32_t)raw[0] == g_node.frame);
        FZ_CHECK((raw[3] != 0) == !g_node.started);
        g_done++;
    }
    return TS_OK;
}

/* The simulator side's encoders deliver straight into the node. */
static ts_status_t to_node(void *ctx, const ts_can_frame_t *f)
{
    (void)ctx;
    (void)ts_bus_fsw_on_frame(&g_node, &g_cfg, f);
    return TS_OK;
}

static ts_status_t no_recv(void *ctx, ts_can_frame_t *f, int64_t timeout_us)
{
    (void)ctx;
    (void)f;
    (void)timeout_us;
    return TS_ERR_EMPTY;
}

static void raw_frame(fz_in_t *in, ts_can_frame_t *f)
{
    static const uint32_t seg_ids[] = {TS_CAN_ID_SEG_TM, TS_CAN_ID_SEG_TC, TS_CAN_ID_SEG_FIELDS,
                                       TS_CAN_ID_SEG_NAMES, TS_CAN_ID_SEG_PARAMS};
    memset(f, 0, sizeof *f);
    uint8_t sel = fz_u8(in);
    if (sel < ts_can_n_msgs)
        f->id = ts_can_msgs[sel].id;
    else if (sel < ts_can_n_msgs + 5u)
        f->id = seg_ids[sel - ts_can_n_msgs];
    else
        f->id = fz_u32(in); /* anything, valid or not */
    uint8_t d = fz_u8(in);
    f->dlc = (uint8_t)(d & 0x0Fu); /* 9..15 too: the node must refuse them */
    f->flags = (uint8_t)((d >> 4) ^ TS_CAN_FLAG_EFF);
    fz_bytes(in, f->data, 8);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_in_t in = {data, size, 0};
    const ts_app_ops_t *app = fz_pick_app(&in);
    ts_can_transport_t node_tp = {NULL, node_send, no_recv, NULL};
    g_cfg =
        (ts_bus_fsw_config_t){app, fz_app_mem, node_tp, (uint16_t)(fz_u8(&in) % 4u), NULL, NULL, 0};
    FZ_CHECK(ts_bus_fsw_init(&g_node, &g_cfg) == TS_OK);
    g_sent = g_done = 0;
    static ts_bus_sim_t sim;
    ts_bus_sim_init(&sim);
    ts_can_transport_t sim_tp = {NULL, to_node, no_recv, NULL};
    ts_bus_sim_config_t sc = {sim_tp, 0, NULL, NULL, TS_BUS_FIELDS_DEFAULT};
    ts_time_us_t t = INT64_C(820497600000000);
    for (int ops = 0; fz_more(&in) && ops < 128; ops++) {
        const uint32_t rx0 = g_node.rx_frames, steps0 = g_node.steps;
        ts_can_frame_t f;
        switch (fz_u8(&in) % 8u) {
        case 0: /* any frame */
            raw_frame(&in, &f);
            (void)ts_bus_fsw_on_frame(&g_node, &g_cfg, &f);
            break;
        case 1: { /* TIME, usually later than the last one, sometimes anything */
            uint8_t how = fz_u8(&in);
            int64_t tt = (int64_t)fz_u64(&in); /* anything: beyond the limit it is refused */
            if (how < 200u)
                tt = t = t + 1 + (int64_t)(tt & 0xFFFF) * 100;
            const int64_t raw[] = {tt};
            (void)ts_can_pack_raw(ts_can_msg_find(TS_CAN_ID_TIME), raw, &f);
            (void)ts_bus_fsw_on_frame(&g_node, &g_cfg, &f);
            break;
        }
        case 2: { /* STEP matching what the node expects (or not, from the byte) */
            uint8_t how = fz_u8(&in);
            const int64_t raw[] = {how & 1u ? (int64_t)g_node.frame : (int64_t)fz_u32(&in),
                                   how & 2u ? (int64_t)g_node.sensor_frames : fz_u16(&in),
                                   fz_u8(&in) % 4u};
            (void)ts_can_pack_raw(ts_can_msg_find(TS_CAN_ID_STEP), raw, &f);
            (void)ts_bus_fsw_on_frame(&g_node, &g_cfg, &f);
            break;
        }
        case 3: /* a sensor frame with any signal values */
            fz_sensor_frame(&in, &f);
            (void)ts_bus_fsw_on_frame(&g_node, &g_cfg, &f);
            break;
        case 4: { /* PARAMS, for this application or another name */
            ts_app_param_t p[TS_BUS_MAX_PARAMS];
            char text[TS_BUS_PARAMS_TEXT];
            size_t n = fz_params(&in, p, TS_BUS_MAX_PARAMS, text, sizeof text, FZ_FSW_NODE_KEY_MOD);
            uint8_t how = fz_u8(&in);
            const char *name = how & 1u ? app->name : (how & 2u ? "busloop" : "nosuchapp");
            (void)ts_bus_sim_send_params(&sim, &sc, name, how & 4u ? NULL : p, n);
            break;
        }
        case 5: { /* a telecommand, immediate (single frame or segmented) or time-tagged */
            ts_bus_tc_t tc;
            fz_tc(&in, &tc.tc);
            tc.timetag = fz_u8(&in) & 1u;
            tc.tc.t_us = t + (int64_t)(int16_t)fz_u16(&in) * 1000;
            (void)ts_bus_sim_send_tc(&sim, &sc, &tc.tc, tc.timetag);
            break;
        }
        case 6: { /* END with any length */
            memset(&f, 0, sizeof f);
            f.id = TS_CAN_ID_END;
            f.flags = TS_CAN_FLAG_EFF;
            f.dlc = fz_u8(&in) % 9u;
            fz_bytes(&in, f.data, f.dlc);
            (void)ts_bus_fsw_on_frame(&g_node, &g_cfg, &f);
            break;
        }
        default: /* real-time step at a later time */
            t += 1 + (int64_t)fz_u16(&in) * 100;
            (void)ts_bus_fsw_step(&g_node, &g_cfg, t);
            break;
        }
        FZ_CHECK(g_node.rx_frames >= rx0 && g_node.steps >= steps0);
        if (g_node.started)
            fz_check_actuators(app, fz_app_mem);
    }
    return 0;
}
