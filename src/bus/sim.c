/* Simulator / ground side of the bus link: one lockstep exchange per flight minor frame
 * (TIME, sensors, STEP out; actuators, telemetry, fields, DONE in) and telecommand uplink. */
#include <string.h>
#include "topspin/bus.h"
#include "topspin/codec.h"

static const ts_seg_rx_config_t SIM_RX = {0}; /* lockstep: a message is complete within a frame */

void ts_bus_sim_init(ts_bus_sim_t *s)
{
    if (!s) {
        return;
    }
    (void)memset(s, 0, sizeof *s);
    ts_seg_rx_init(&s->rx);
}

static ts_status_t send_raw(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, uint32_t id,
                            const int64_t *raw)
{
    ts_can_frame_t f;
    ts_status_t st = ts_can_pack_raw(ts_can_msg_find(id), raw, &f);
    if (st == TS_OK) {
        st = c->tp.send(c->tp.ctx, &f);
    }
    if (st == TS_OK) {
        s->frames_sent++;
    }
    return st;
}

typedef struct {
    const ts_bus_tc_t *tcs;
    size_t n_tc;
    const ts_bus_tc_packet_t *pkts;
    size_t n_pkt;
} uplink_t;

static ts_status_t send_inputs(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, ts_time_us_t t_us,
                               const ts_sensors_t *sens, const uplink_t *up)
{
    const int64_t t[] = {t_us};
    ts_status_t st = send_raw(s, c, TS_CAN_ID_TIME, t);
    /* after TIME: the node has started its application, so even frame 0's telecommands apply */
    for (size_t i = 0; i < up->n_tc && st == TS_OK; i++) {
        st = ts_bus_sim_send_tc(s, c, &up->tcs[i].tc, up->tcs[i].timetag);
    }
    for (size_t i = 0; i < up->n_pkt && st == TS_OK; i++) {
        const ts_bus_tc_packet_t *p = &up->pkts[i];
        const size_t n =
            (p->pkt != NULL && p->len <= (size_t)TS_SEG_MAX_BYTES)
                ? ts_seg_send(&c->tp, TS_CAN_ID_SEG_TC_PKT, s->tc_seq++, p->pkt, p->len)
                : 0u;
        st = n == ts_seg_count(p->len) ? TS_OK : TS_ERR_FULL;
    }
    ts_can_frame_t f[TS_BUS_MAX_SENSOR_FRAMES];
    uint32_t bad = 0;
    size_t n = sens ? ts_bus_encode_sensors(sens, t_us, f, TS_BUS_MAX_SENSOR_FRAMES, &bad) : 0u;
    s->decode_errors += bad;
    for (size_t i = 0; i < n && st == TS_OK; i++) {
        st = c->tp.send(c->tp.ctx, &f[i]);
        if (st == TS_OK) {
            s->frames_sent++;
        }
    }
    const int64_t step[] = {s->frame, (int64_t)n, c->fields};
    return st == TS_OK ? send_raw(s, c, TS_CAN_ID_STEP, step) : st;
}

static void on_fields(ts_bus_sim_t *s, const uint8_t *msg, size_t len)
{
    size_t n = msg[0];
    if (n > TS_BUS_MAX_FIELDS || len != 1u + 8u * n) {
        s->decode_errors++;
        return;
    }
    for (size_t i = 0; i < n; i++) {
        s->fields[i] = ts_get_f64(&msg[1u + 8u * i]);
    }
    s->n_fields = n;
}

static void on_message(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, uint32_t id,
                       const uint8_t *msg, size_t len)
{
    if (id == TS_CAN_ID_SEG_TM) {
        ts_tm_sink_feed(&s->tm, msg, len);
        if (c->on_tm != NULL) {
            c->on_tm(c->tm_ctx, msg, len);
        }
    } else if (id == TS_CAN_ID_SEG_FIELDS) {
        on_fields(s, msg, len);
    } else if (id == TS_CAN_ID_SEG_NAMES) {
        (void)memcpy(s->names, msg, len);
        s->names_len = len;
    } else {
        /* the segmented identifiers the simulator does not receive (TC, PARAMS): ignored */
    }
}

static void on_segment(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, ts_time_us_t t_us,
                       const ts_can_frame_t *f)
{
    uint8_t msg[TS_SEG_MAX_BYTES];
    size_t len;
    ts_status_t st = ts_seg_rx_feed(&s->rx, &SIM_RX, t_us, f, msg, sizeof msg, &len);
    if (st != TS_OK) {
        s->decode_errors++;
    } else if (len > 0u) {
        on_message(s, c, f->id, msg, len);
    } else {
        /* accepted, message not complete yet */
    }
}

/* Handle one frame from the flight side; true when it was this frame's DONE. */
static bool on_frame(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, ts_time_us_t t_us,
                     const ts_can_frame_t *f)
{
    if (f->id == TS_CAN_ID_DONE) {
        int64_t raw[TS_CAN_MAX_SIGNALS];
        if (ts_can_unpack_raw(ts_can_msg_find(TS_CAN_ID_DONE), f, raw) != TS_OK) {
            s->decode_errors++;
            return false;
        }
        s->done_frame = (uint32_t)raw[0];
        s->done_status = (ts_status_t)raw[1];
        s->done_idle = raw[3] != 0;
        s->done_refused_param = s->done_idle ? (uint32_t)raw[2] : 0u;
        s->done_instr = s->done_idle ? 0u : (uint32_t)raw[2];
        return s->done_frame == s->frame;
    }
    if (f->id >= TS_CAN_ID_SEG_TM && f->id <= TS_CAN_ID_SEG_NAMES) {
        on_segment(s, c, t_us, f);
    } else if (ts_bus_decode_actuator(f, t_us, &s->act) == TS_ERR_UNKNOWN_OPCODE) {
        s->unknown_ids++;
    } else {
        /* an actuator frame, decoded into s->act (a malformed one is left out) */
    }
    return false;
}

ts_status_t ts_bus_sim_exchange(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, ts_time_us_t t_us,
                                const ts_sensors_t *sens)
{
    return ts_bus_sim_exchange_tc(s, c, t_us, sens, NULL, 0);
}

ts_status_t ts_bus_sim_exchange_tc(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, ts_time_us_t t_us,
                                   const ts_sensors_t *sens, const ts_bus_tc_t *tcs, size_t n_tc)
{
    return ts_bus_sim_exchange_pkts(s, c, t_us, sens, tcs, n_tc, NULL, 0);
}

ts_status_t ts_bus_sim_exchange_pkts(ts_bus_sim_t *s, const ts_bus_sim_config_t *c,
                                     ts_time_us_t t_us, const ts_sensors_t *sens,
                                     const ts_bus_tc_t *tcs, size_t n_tc,
                                     const ts_bus_tc_packet_t *pkts, size_t n_pkt)
{
    if (!s || !c || !c->tp.send || !c->tp.recv || (n_tc > 0u && !tcs) || (n_pkt > 0u && !pkts)) {
        return TS_ERR_ARG;
    }
    const uplink_t up = {tcs, n_tc, pkts, n_pkt};
    ts_status_t st = send_inputs(s, c, t_us, sens, &up);
    if (st != TS_OK) {
        return st;
    }
    for (;;) {
        ts_can_frame_t f;
        if (c->tp.recv(c->tp.ctx, &f, c->timeout_us) != TS_OK) {
            s->timeouts++;
            return TS_ERR_TIME;
        }
        if (on_frame(s, c, t_us, &f)) {
            break;
        }
    }
    /* lockstep: a message begun in an earlier frame that is still incomplete never completes
     * (its segments were lost); drop it rather than let it occupy a slot until its sequence
     * number comes round again (this frame's, possibly overtaken by DONE, get one more frame) */
    (void)ts_seg_rx_drop_before(&s->rx, t_us);
    s->frame++;
    return TS_OK;
}

ts_status_t ts_bus_sim_send_tc(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, const ts_tc_t *tc,
                               bool timetag)
{
    if (!s || !c || !tc || tc->len > TS_TC_MAX_DATA) {
        return TS_ERR_ARG;
    }
    if (!timetag && tc->len <= 5u) {
        int64_t raw[TS_CAN_MAX_SIGNALS] = {0};
        raw[0] = tc->opcode;
        raw[1] = tc->len;
        for (unsigned i = 0; i < tc->len; i++) {
            raw[2u + i] = tc->data[i];
        }
        return send_raw(s, c, TS_CAN_ID_TC, raw);
    }
    uint8_t msg[12 + TS_TC_MAX_DATA];
    size_t k = ts_put_i64(msg, tc->t_us);
    k += ts_put_u16(&msg[k], tc->opcode);
    msg[k++] = timetag ? 1u : 0u;
    msg[k++] = tc->len;
    (void)memcpy(&msg[k], tc->data, tc->len);
    k += tc->len;
    size_t n = ts_seg_send(&c->tp, TS_CAN_ID_SEG_TC, s->tc_seq++, msg, k);
    return n == ts_seg_count(k) ? TS_OK : TS_ERR_FULL;
}

/* Append a length-prefixed string; false when it is empty, too long or does not fit. */
static bool put_str(uint8_t *msg, size_t cap, size_t *k, const char *str)
{
    size_t n = str ? strlen(str) : 0u;
    if (n == 0u || n > TS_BUS_MAX_KEY || *k + 1u + n > cap) {
        return false;
    }
    msg[(*k)++] = (uint8_t)n;
    for (size_t i = 0; i < n; i++) { /* length-prefixed, not NUL-terminated */
        msg[(*k)++] = (uint8_t)str[i];
    }
    return true;
}

ts_status_t ts_bus_sim_send_params(ts_bus_sim_t *s, const ts_bus_sim_config_t *c,
                                   const char *app_name, const ts_app_param_t *params, size_t n)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    uint8_t msg[TS_SEG_MAX_BYTES];
    size_t k = 0, text = 0;
    if (!params) {
        n = 0;
    }
    if (n > TS_BUS_MAX_PARAMS || !put_str(msg, sizeof msg, &k, app_name) || k + 2u > sizeof msg) {
        return TS_ERR_RANGE;
    }
    msg[k++] = params != NULL ? 1u : 0u;
    msg[k++] = (uint8_t)n;
    for (size_t i = 0; i < n; i++) {
        if (!put_str(msg, sizeof msg, &k, params[i].key) || k + 8u > sizeof msg) {
            return TS_ERR_RANGE;
        }
        k += ts_put_f64(&msg[k], params[i].value);
        text += strlen(params[i].key) + 1u;
    }
    if (text > TS_BUS_PARAMS_TEXT) {
        return TS_ERR_RANGE;
    }
    size_t sent = ts_seg_send(&c->tp, TS_CAN_ID_SEG_PARAMS, s->tc_seq++, msg, k);
    s->frames_sent += (uint32_t)sent;
    return sent == ts_seg_count(k) ? TS_OK : TS_ERR_FULL;
}

ts_status_t ts_bus_sim_send_end(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, uint8_t code)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    const int64_t raw[] = {code};
    ts_status_t st = send_raw(s, c, TS_CAN_ID_END, raw);
    /* wait for the acknowledgement (a DONE of the next frame number) */
    for (int n = 0; st == TS_OK && n < 10000; n++) {
        ts_can_frame_t f;
        if (c->tp.recv(c->tp.ctx, &f, c->timeout_us) != TS_OK) {
            s->timeouts++;
            return TS_ERR_TIME;
        }
        if (on_frame(s, c, 0, &f)) {
            return TS_OK;
        }
    }
    return st;
}

ts_status_t ts_bus_sim_field_name(const ts_bus_sim_t *s, size_t i, char *out, size_t cap)
{
    if (!s || !out || cap == 0u) {
        return TS_ERR_ARG;
    }
    size_t k = 0, idx = 0, start = 0;
    for (; k < s->names_len; k++) {
        if (s->names[k] != '\n') {
            continue;
        }
        if (idx == i) {
            size_t n = k - start < cap - 1u ? k - start : cap - 1u;
            (void)memcpy(out, &s->names[start], n);
            out[n] = '\0';
            return TS_OK;
        }
        idx++;
        start = k + 1u;
    }
    return TS_ERR_EMPTY;
}
