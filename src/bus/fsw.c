/* Flight side of the bus link: decodes the simulator's TIME / sensor / STEP frames and
 * telecommands into the application, runs one application frame per STEP (lockstep) or per
 * ts_bus_fsw_step() call (real time), and transmits actuators, telemetry and the DONE
 * handshake. */
#include <string.h>
#include "topspin/app_param.h"
#include "topspin/bus.h"
#include "topspin/pus_services.h"

static const ts_seg_rx_config_t TC_RX = {TS_BUS_TC_SLOTS_TIMEOUT_US};

static ts_status_t send_msg(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, uint32_t id,
                            const int64_t *raw)
{
    ts_can_frame_t f;
    ts_status_t st = ts_can_pack_raw(ts_can_msg_find(id), raw, &f);
    if (st == TS_OK) {
        st = c->tp.send(c->tp.ctx, &f);
    }
    if (st != TS_OK) {
        s->tx_errors++;
    }
    return st;
}

ts_status_t ts_bus_fsw_init(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c)
{
    if (!s || !c || !c->app || !c->app_mem || !c->tp.send) {
        return TS_ERR_ARG;
    }
    (void)memset(s, 0, sizeof *s);
    ts_seg_rx_init(&s->tc_rx);
    return TS_OK;
}

void ts_bus_fsw_set_tm_tap(ts_bus_fsw_t *s, void (*fn)(void *ctx, const uint8_t *pkt, size_t len),
                           void *ctx)
{
    if (s != NULL) {
        s->tm_tap = fn;
        s->tm_tap_ctx = ctx;
    }
}

static void apply_tc(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, const ts_tc_t *tc, bool timetag)
{
    ts_exec_t *ex = c->app->exec(c->app_mem);
    ts_status_t st = TS_ERR_STATE;
    if (s->started && ex) {
        st = timetag ? ts_exec_tc_timetag(ex, tc) : ts_exec_tc_immediate(ex, tc);
    }
    if (st == TS_OK) {
        s->tc_accepted++;
    } else {
        s->tc_rejected++;
    }
}

static void on_tc_frame(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, const ts_can_frame_t *f)
{
    int64_t raw[TS_CAN_MAX_SIGNALS];
    if (ts_can_unpack_raw(ts_can_msg_find(TS_CAN_ID_TC), f, raw) != TS_OK || raw[1] > 5) {
        s->tc_rejected++;
        return;
    }
    ts_tc_t tc;
    (void)memset(&tc, 0, sizeof tc);
    tc.opcode = (uint16_t)raw[0];
    tc.len = (uint8_t)raw[1];
    for (unsigned i = 0; i < tc.len; i++) {
        tc.data[i] = (uint8_t)raw[2u + i];
    }
    apply_tc(s, c, &tc, false);
}

/* Segmented telecommand: i64 t_us, u16 opcode, u8 timetag flag, u8 len, len data bytes. */
static void on_tc_segment(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, const ts_can_frame_t *f)
{
    uint8_t msg[12 + TS_TC_MAX_DATA];
    size_t len;
    ts_status_t st = ts_seg_rx_feed(&s->tc_rx, &TC_RX, s->t_next_us, f, msg, sizeof msg, &len);
    if (st != TS_OK) {
        s->tc_rejected++;
        return;
    }
    if (len == 0u) {
        return;
    }
    if (len < 12u || msg[10] > 1u || (size_t)msg[11] + 12u != len) {
        s->tc_rejected++;
        return;
    }
    ts_tc_t tc;
    (void)memset(&tc, 0, sizeof tc);
    tc.t_us = ts_get_i64(msg);
    tc.opcode = ts_get_u16(&msg[8]);
    tc.len = msg[11];
    (void)memcpy(tc.data, &msg[12], tc.len);
    apply_tc(s, c, &tc, msg[10] == 1u);
}

/* SEG_TC_PKT: a PUS TC packet for the packet layer (verified in the downlink, ST[01]). */
static void on_tc_packet(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, const ts_can_frame_t *f)
{
    uint8_t pkt[TS_PUS_TC_MAX_BYTES];
    size_t len;
    const ts_status_t st =
        ts_seg_rx_feed(&s->tc_rx, &TC_RX, s->t_next_us, f, pkt, sizeof pkt, &len);
    if (st != TS_OK) {
        s->tc_rejected++;
        return;
    }
    if (len == 0u) {
        return;
    }
    ts_exec_t *ex = c->app->exec(c->app_mem);
    if (s->started && ex != NULL && ts_pus_tc_accept(ex, pkt, len) == TS_OK) {
        s->tc_accepted++;
    } else {
        s->tc_rejected++;
    }
}

static void send_actuators(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, ts_time_us_t t_us)
{
    ts_can_frame_t f[TS_BUS_MAX_ACT_FRAMES];
    uint32_t bad = 0;
    size_t n = ts_bus_encode_actuators(c->app->actuators(c->app_mem), t_us, f,
                                       TS_BUS_MAX_ACT_FRAMES, &bad);
    s->tx_errors += bad;
    for (size_t i = 0; i < n; i++) {
        if (c->tp.send(c->tp.ctx, &f[i]) != TS_OK) {
            s->tx_errors++;
        }
    }
}

static void send_tm(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c)
{
    ts_exec_t *ex = c->app->exec(c->app_mem);
    uint8_t pkt[TS_TM_HEADER_BYTES + TS_TM_MAX_PAYLOAD + 2];
    size_t len;
    while (ex && ts_tm_pop(&ex->tm, pkt, sizeof pkt, &len) == TS_OK) {
        size_t n = ts_seg_send(&c->tp, TS_CAN_ID_SEG_TM, s->tm_seq++, pkt, len);
        s->tm_sent++;
        if (s->tm_tap != NULL) {
            s->tm_tap(s->tm_tap_ctx, pkt, len);
        }
        if (n != ts_seg_count(len)) {
            s->tx_errors++;
        }
    }
}

static void send_names(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, const ts_tm_field_t *fl,
                       size_t n)
{
    uint8_t msg[TS_SEG_MAX_BYTES];
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        size_t m = strlen(fl[i].name);
        if (k + m + 1u > sizeof msg) {
            break;
        }
        (void)memcpy(&msg[k], fl[i].name, m);
        k += m;
        msg[k++] = '\n';
    }
    if (ts_seg_send(&c->tp, TS_CAN_ID_SEG_NAMES, 0, msg, k) != ts_seg_count(k)) {
        s->tx_errors++;
    }
}

static void send_fields(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c)
{
    ts_tm_field_t fl[TS_BUS_MAX_FIELDS];
    size_t n = c->app->tm_fields ? c->app->tm_fields(c->app_mem, fl, TS_BUS_MAX_FIELDS) : 0u;
    if (n == 0u) {
        return;
    }
    if (!s->names_sent) {
        send_names(s, c, fl, n);
    }
    s->names_sent = true;
    uint8_t msg[1 + 8 * TS_BUS_MAX_FIELDS];
    size_t k = 0;
    msg[k++] = (uint8_t)n;
    for (size_t i = 0; i < n; i++) {
        k += ts_put_f64(&msg[k], fl[i].value);
    }
    if (ts_seg_send(&c->tp, TS_CAN_ID_SEG_FIELDS, s->fields_seq++, msg, k) != ts_seg_count(k)) {
        s->tx_errors++;
    }
}

/* The application is initialised at the first frame time it is given (TIME or a real-time
 * step), before that frame's inputs are decoded into its data pool. */
static ts_status_t ensure_started(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, ts_time_us_t t_us)
{
    if (s->started || s->config_status != TS_OK) {
        return s->config_status;
    }
    for (size_t i = 0; i < (size_t)TS_SEG_SLOTS; i++) {
        if (s->tc_rx.slots[i].used && s->tc_rx.slots[i].id == (uint32_t)TS_CAN_ID_SEG_PARAMS) {
            s->config_status = TS_ERR_CRC; /* PARAMS lost in part: never run on defaults */
            return s->config_status;
        }
    }
    const ts_app_param_t *p = s->have_rx_params ? s->rx_params : c->params;
    const size_t n = s->have_rx_params ? s->n_rx_params : c->n_params;
    ts_status_t st = c->app->init(c->app_mem, t_us, p, n);
    s->started = st == TS_OK;
    if (s->started) { /* ST[03] report of the fields (issue 16); an app without one has none */
        (void)ts_pus_app_attach(c->app->exec(c->app_mem), c->app, c->app_mem);
    }
    s->config_status = st;
    if (st != TS_OK && p != NULL && n <= (size_t)TS_BUS_MAX_PARAMS) {
        /* name the refused parameter (DONE Instr while Idle); the search reorders its list for a
         * while, so the node's own (const) parameters are searched in the PARAMS buffer */
        if (!s->have_rx_params) {
            (void)memcpy(s->rx_params, c->params, n * sizeof s->rx_params[0]);
        }
        size_t k = ts_app_param_refused(c->app, c->app_mem, t_us, s->rx_params, n);
        s->refused_param = k < n ? (uint32_t)(k + 1u) : 0u;
    }
    return st;
}

/* Copy a length-prefixed string of the PARAMS message at msg[k] into dst (cap bytes with its
 * NUL); returns the bytes consumed, 0 when it is empty, does not fit or runs past the message. */
static size_t get_str(const uint8_t *msg, size_t len, size_t k, char *dst, size_t cap)
{
    if (k >= len || msg[k] == 0u || msg[k] > TS_BUS_MAX_KEY || (size_t)msg[k] + 1u > cap ||
        k + 1u + msg[k] > len) {
        return 0u;
    }
    (void)memcpy(dst, &msg[k + 1u], msg[k]);
    dst[msg[k]] = '\0';
    return 1u + msg[k];
}

/* PARAMS (bus.h ts_bus_sim_send_params). A message for another application, or a malformed
 * one, refuses the run (config_status); nothing of it is applied. */
static ts_status_t parse_params(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, const uint8_t *msg,
                                size_t len)
{
    char name[TS_BUS_MAX_KEY + 1];
    size_t k = get_str(msg, len, 0u, name, sizeof name);
    if (k == 0u || k + 2u > len || msg[k + 1u] > TS_BUS_MAX_PARAMS) {
        return TS_ERR_RANGE;
    }
    if (strcmp(name, c->app->name) != 0) {
        return TS_ERR_ARG;
    }
    s->have_rx_params = (msg[k] & 1u) != 0u;
    size_t n = msg[k + 1u], text = 0;
    k += 2u;
    for (size_t i = 0; i < n; i++) {
        size_t m = get_str(msg, len, k, &s->rx_text[text], sizeof s->rx_text - text);
        if (m == 0u || k + m + 8u > len) {
            return TS_ERR_RANGE;
        }
        s->rx_params[i].key = &s->rx_text[text];
        s->rx_params[i].value = ts_get_f64(&msg[k + m]);
        text += m; /* key characters + NUL = m bytes */
        k += m + 8u;
    }
    s->n_rx_params = n;
    return k == len ? TS_OK : TS_ERR_RANGE;
}

static void on_params_segment(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c,
                              const ts_can_frame_t *f)
{
    uint8_t msg[TS_SEG_MAX_BYTES];
    size_t len;
    ts_status_t st = ts_seg_rx_feed(&s->tc_rx, &TC_RX, s->t_next_us, f, msg, sizeof msg, &len);
    if (st == TS_OK && len == 0u) {
        return;
    }
    if (st != TS_OK || s->started) { /* corrupt, or too late: the running configuration stays */
        s->params_rejected++;
        if (!s->started) {
            s->config_status = st; /* a damaged PARAMS refuses the run (not the defaults) */
        }
        return;
    }
    st = parse_params(s, c, msg, len);
    if (st != TS_OK) {
        s->have_rx_params = false;
    }
    s->config_status = st;
    if (st != TS_OK) {
        s->params_rejected++;
    }
}

/* DONE: Instr is the instruction count while the application runs; while it is not running
 * (Idle) the same field holds 1 + the index of the PARAMS entry its init refused (0: none). */
static ts_status_t send_done(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, ts_status_t st)
{
    const int64_t instr = s->last_instr > 0x7FFFFFu ? 0x7FFFFF : (int64_t)s->last_instr;
    const int64_t done[4] = {s->frame, (int64_t)st, s->started ? instr : s->refused_param,
                             s->started ? 0 : 1};
    return send_msg(s, c, TS_CAN_ID_DONE, done);
}

static bool time_ok(ts_time_us_t t_us)
{
    return t_us >= -TS_BUS_TIME_LIMIT_US && t_us <= TS_BUS_TIME_LIMIT_US;
}

static bool fields_wanted(const ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c)
{
    if (s->fields_request == TS_BUS_FIELDS_SEND) {
        return true;
    }
    if (s->fields_request == TS_BUS_FIELDS_SKIP) {
        return false;
    }
    return c->fields_divisor && s->frame % c->fields_divisor == 0u;
}

ts_status_t ts_bus_fsw_step(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, ts_time_us_t t_us)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    if (!time_ok(t_us)) {
        s->decode_errors++;
        return TS_ERR_RANGE;
    }
    ts_status_t st = ensure_started(s, c, t_us);
    if (s->started) {
        uint32_t i0 = c->icount != NULL ? c->icount() : 0u;
        st = c->app->step(c->app_mem, t_us);
        s->last_instr = c->icount != NULL ? c->icount() - i0 : 0u;
        s->sum_instr += s->last_instr;
        if (s->last_instr > s->max_instr) {
            s->max_instr = s->last_instr;
        }
        s->steps++;
        send_actuators(s, c, t_us);
        send_tm(s, c);
        if (fields_wanted(s, c)) {
            send_fields(s, c);
        }
    }
    if (st != TS_OK) {
        s->step_errors++;
    }
    s->last_step = st;
    (void)send_done(s, c, st);
    s->frame++;
    s->have_time = false;
    s->fields_request = TS_BUS_FIELDS_DEFAULT;
    return st;
}

static ts_status_t on_step(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, const ts_can_frame_t *f)
{
    int64_t raw[TS_CAN_MAX_SIGNALS];
    ts_status_t st = ts_can_unpack_raw(ts_can_msg_find(TS_CAN_ID_STEP), f, raw);
    if (st != TS_OK || !s->have_time) {
        s->seq_errors++;
        return st != TS_OK ? st : TS_ERR_STATE;
    }
    if ((uint32_t)raw[0] != s->frame) {
        s->seq_errors++;
    }
    if ((uint32_t)raw[1] > s->sensor_frames) {
        s->missing_sensor_frames += (uint32_t)raw[1] - s->sensor_frames;
    }
    s->fields_request = (uint8_t)raw[2];
    return ts_bus_fsw_step(s, c, s->t_next_us);
}

static ts_status_t on_time(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, const ts_can_frame_t *f)
{
    int64_t raw[TS_CAN_MAX_SIGNALS];
    ts_status_t st = ts_can_unpack_raw(ts_can_msg_find(TS_CAN_ID_TIME), f, raw);
    if (st == TS_OK && !time_ok(raw[0])) {
        st = TS_ERR_RANGE; /* the frame does not run: have_time stays false, STEP is refused */
    }
    if (st != TS_OK) {
        s->decode_errors++;
        s->have_time = false;
        return st;
    }
    s->t_next_us = raw[0];
    s->have_time = true;
    st = ensure_started(s, c, s->t_next_us);
    if (st != TS_OK) {
        return st;
    }
    s->sensor_frames = 0;
    ts_bus_sensors_invalidate(c->app->sensors(c->app_mem));
    return TS_OK;
}

ts_status_t ts_bus_fsw_on_frame(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c,
                                const ts_can_frame_t *f)
{
    if (!s || !c || !f) {
        return TS_ERR_ARG;
    }
    s->rx_frames++;
    switch (f->id) {
    case TS_CAN_ID_TIME:
        return on_time(s, c, f);
    case TS_CAN_ID_STEP:
        return on_step(s, c, f);
    case TS_CAN_ID_END: {
        /* acknowledged with a DONE of the next frame number, so the simulator knows it arrived */
        s->end = true;
        s->end_code = f->dlc >= 1u ? f->data[0] : 0u;
        return send_done(s, c, TS_OK);
    }
    case TS_CAN_ID_TC:
        on_tc_frame(s, c, f);
        return TS_OK;
    case TS_CAN_ID_SEG_TC:
        on_tc_segment(s, c, f);
        return TS_OK;
    case TS_CAN_ID_SEG_TC_PKT:
        on_tc_packet(s, c, f);
        return TS_OK;
    case TS_CAN_ID_SEG_PARAMS:
        on_params_segment(s, c, f);
        return TS_OK;
    default:
        break;
    }
    ts_status_t st = ts_bus_decode_sensor(f, s->t_next_us, c->app->sensors(c->app_mem));
    if (st == TS_OK) {
        s->sensor_frames++;
    } else if (st == TS_ERR_UNKNOWN_OPCODE) {
        s->unknown_ids++;
    } else {
        s->decode_errors++;
    }
    return st;
}
