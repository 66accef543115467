/* CAN bus link between the flight executive and the simulator / ground (ARCHITECTURE.md s4).
 *
 * Frames are CAN 2.0B: 29-bit identifiers, 0..8 data bytes. The frame set is described in
 * tools/can/topspin.dbc (test/py/test_bus_dbc.py decodes C-encoded frames with cantools and
 * compares every signal). Signals are little-endian ("Intel", DBC @1) bit fields of the 64-bit
 * payload, unsigned or two's complement, physical = raw * scale.
 *
 * Every time-critical message fits in one frame (time, sensors, actuators, lockstep handshake,
 * short telecommand). Longer telemetry and telecommands are segmented (ts_seg_*): 6 payload
 * bytes per frame after a (message sequence, segment index) pair, the first segment carrying the
 * total length and a CRC-16/CCITT-FALSE of the whole message; every segment is a full 8-byte frame.
 * Segments may arrive in any order; a message is delivered only when complete with a good CRC,
 * incomplete ones are dropped and counted after a timeout or when their slot is needed (never
 * half-applied).
 *
 * Before frame 0 the simulator may send PARAMS (application name + parameters, segmented).
 * One lockstep minor frame (sim -> fsw, then fsw -> sim):
 *   TIME (t_us)  -> sensor frames -> STEP (frame number, sensor frame count)
 *   actuator frames -> segmented TM packets / FIELDS -> DONE (frame, status, instructions)
 * The flight side clears every sensor valid flag before a frame, so a lost sensor frame reads as
 * an invalid sample, never as a stale one.
 *
 * All state is in caller-owned structs; nothing here reads a clock, allocates or blocks: the
 * transports (src/port/host, src/port/cortex-m) implement the ts_can_transport_t interface.
 */
#ifndef TOPSPIN_BUS_H
#define TOPSPIN_BUS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "topspin/app.h"
#include "topspin/exec.h"
#include "topspin/status.h"
#include "topspin/time.h"

/* ---- frames ---- */
#define TS_CAN_EFF_MASK UINT32_C(0x1FFFFFFF)
#define TS_CAN_SFF_MASK UINT32_C(0x7FF)
enum { TS_CAN_FLAG_EFF = 1u, TS_CAN_FLAG_RTR = 2u, TS_CAN_FLAG_ERR = 4u };

typedef struct {
    uint32_t id; /* 29-bit (flags & EFF) or 11-bit identifier */
    uint8_t dlc; /* 0..8 */
    uint8_t flags;
    uint8_t data[8];
} ts_can_frame_t;

/* Check a frame's identifier range and length. */
ts_status_t ts_can_frame_check(const ts_can_frame_t *f);

/* ---- message identifiers (29-bit; lower = higher bus priority) ---- */
enum {
    TS_CAN_ID_TIME = 0x01000000,     /* sim -> fsw: onboard time of the next frame */
    TS_CAN_ID_STEP = 0x01000001,     /* sim -> fsw: all inputs sent, run the frame */
    TS_CAN_ID_DONE = 0x01000002,     /* fsw -> sim: frame done */
    TS_CAN_ID_END = 0x01000003,      /* sim -> fsw: end of run (flight process / image exits) */
    TS_CAN_ID_TC = 0x02000000,       /* ground -> fsw: immediate telecommand, <= 5 data bytes */
    TS_CAN_ID_SUN2_RAW = 0x04000010, /* two-axis sun sensor codes */
    TS_CAN_ID_SUN2_ANG = 0x04000011, /* alpha, beta */
    TS_CAN_ID_SUN2_VEC = 0x04000012, /* unit sun vector, body */
    TS_CAN_ID_DSS = 0x04000020,      /* one-axis digital sun sensor crossing */
    TS_CAN_ID_MAG = 0x04000030,      /* magnetometer */
    TS_CAN_ID_GYRO0 = 0x04000040,    /* + i, i < TS_MAX_GYROS: rate of gyro i */
    TS_CAN_ID_STAR = 0x04000050,     /* star tracker quaternion */
    TS_CAN_ID_WHEEL0 = 0x04000060,   /* + i: wheel tachometer i */
    TS_CAN_ID_REF_SUN = 0x04000070,  /* reference vectors (replay / external) */
    TS_CAN_ID_REF_B = 0x04000071,
    TS_CAN_ID_REF_R_XY = 0x04000072,
    TS_CAN_ID_REF_R_Z = 0x04000073,
    TS_CAN_ID_COIL01 = 0x05000010,     /* fsw -> sim: coil dipoles 0, 1 */
    TS_CAN_ID_COIL23 = 0x05000011,     /* coil dipoles 2, 3 */
    TS_CAN_ID_WHEEL_TQ01 = 0x05000020, /* wheel torques 0, 1 */
    TS_CAN_ID_WHEEL_TQ23 = 0x05000021, /* wheel torques 2, 3 */
    TS_CAN_ID_ACT_FLAGS = 0x05000030,  /* coil on bits, TS pulse, USSP devices */
    TS_CAN_ID_SEG_TM = 0x06000000,     /* fsw -> ground: segmented telemetry packet */
    TS_CAN_ID_SEG_TC = 0x06000001,     /* ground -> fsw: segmented telecommand */
    TS_CAN_ID_SEG_FIELDS = 0x06000002, /* fsw -> sim: telemetry field values (f64 each) */
    TS_CAN_ID_SEG_NAMES = 0x06000003,  /* fsw -> sim: telemetry field names, '\n' separated */
    TS_CAN_ID_SEG_PARAMS = 0x06000004, /* sim -> fsw: application name and parameters */
    TS_CAN_ID_SEG_TC_PKT = 0x06000005  /* ground -> fsw: a PUS TC packet, unchanged (pus.h) */
};

/* ---- table-driven signal codec ---- */
#define TS_CAN_MAX_SIGNALS 8

typedef struct {
    const char *name; /* as in topspin.dbc */
    uint8_t start;    /* little-endian start bit (DBC @1) */
    uint8_t len;      /* 1..64 */
    bool is_signed;
    double scale; /* physical = raw * scale */
} ts_can_signal_t;

typedef struct {
    const char *name;
    const ts_can_signal_t *signals; /* n_signals (<= TS_CAN_MAX_SIGNALS) entries */
    uint32_t id;
    uint8_t dlc;
    uint8_t n_signals;
} ts_can_msg_t;

/* The frame set (same order as topspin.dbc), and lookup by identifier (NULL if unknown). */
extern const ts_can_msg_t ts_can_msgs[];
extern const size_t ts_can_n_msgs;
const ts_can_msg_t *ts_can_msg_find(uint32_t id);

/* Raw bit-field access on a little-endian 64-bit payload. */
void ts_can_put_bits(uint8_t data[8], unsigned start, unsigned len, uint64_t raw);
uint64_t ts_can_get_bits(const uint8_t data[8], unsigned start, unsigned len);
/* Physical value -> raw integer, rounded to nearest; TS_ERR_INVALID_INPUT for non-finite,
 * TS_ERR_RANGE when it does not fit the signal (raw left unchanged). */
ts_status_t ts_can_phys_to_raw(const ts_can_signal_t *sig, double v, int64_t *raw);
/* Pack raw signal values (n_signals of them, in table order) into a frame with the message id. */
ts_status_t ts_can_pack_raw(const ts_can_msg_t *m, const int64_t *raw, ts_can_frame_t *f);
/* Pack physical values; on a range/invalid error no frame is produced. */
ts_status_t ts_can_pack(const ts_can_msg_t *m, const double *phys, ts_can_frame_t *f);
/* Unpack raw (sign-extended) and physical values; TS_ERR_ARG on id or dlc mismatch. */
ts_status_t ts_can_unpack_raw(const ts_can_msg_t *m, const ts_can_frame_t *f, int64_t *raw);
ts_status_t ts_can_unpack(const ts_can_msg_t *m, const ts_can_frame_t *f, double *phys);

/* ---- data pool <-> frames ---- */
/* sun2 3 + dss 1 + mag 1 + gyros 4 + star 1 + wheels 4 + reference vectors 4 */
#define TS_BUS_MAX_SENSOR_FRAMES 18
#define TS_BUS_MAX_ACT_FRAMES 5

/* Encode the valid/active parts of the sensor pool for a frame at t_frame_us (time tags are sent
 * relative to it). Returns the number of frames written (<= max). Values that do not fit their
 * signal are sent with the valid flag cleared and counted in *n_bad (may be NULL). */
size_t ts_bus_encode_sensors(const ts_sensors_t *s, ts_time_us_t t_frame_us, ts_can_frame_t *out,
                             size_t max, uint32_t *n_bad);
/* Apply one sensor frame to the pool. TS_ERR_UNKNOWN_OPCODE for a non-sensor id. */
ts_status_t ts_bus_decode_sensor(const ts_can_frame_t *f, ts_time_us_t t_frame_us, ts_sensors_t *s);
/* Mark every sensor sample invalid (before a frame's inputs are decoded). */
void ts_bus_sensors_invalidate(ts_sensors_t *s);
size_t ts_bus_encode_actuators(const ts_actuators_t *a, ts_time_us_t t_frame_us,
                               ts_can_frame_t *out, size_t max, uint32_t *n_bad);
ts_status_t ts_bus_decode_actuator(const ts_can_frame_t *f, ts_time_us_t t_frame_us,
                                   ts_actuators_t *a);

/* ---- segmentation ---- */
#define TS_SEG_MAX_BYTES 1024 /* largest message; 1 + ceil((1024 - 2) / 6) = 172 segments */
#define TS_SEG_SLOTS 3        /* messages reassembled at once per receiver (1.1 KB each) */
#define TS_SEG_FIRST_BYTES 2  /* payload bytes in segment 0 */
#define TS_SEG_NEXT_BYTES 6   /* payload bytes in later segments */

/* Number of frames for a message of len bytes (0 if len is 0 or too long). */
size_t ts_seg_count(size_t len);
/* Split msg into frames with identifier id and message sequence number seq. Returns the number
 * of frames written, 0 when len is 0, too long, or max is too small. */
size_t ts_seg_split(uint32_t id, uint8_t seq, const uint8_t *msg, size_t len, ts_can_frame_t *out,
                    size_t max);

/* Transmit a message as segments on a transport, one frame at a time (no frame buffer).
 * Returns the number of frames accepted by the transport. Defined after ts_can_transport_t. */
struct ts_can_transport;
size_t ts_seg_send(const struct ts_can_transport *tp, uint32_t id, uint8_t seq, const uint8_t *msg,
                   size_t len);

typedef struct {
    bool used;
    uint32_t id;
    uint8_t seq;
    uint16_t len, crc, n_segs, n_got;
    bool have_first;
    ts_time_us_t t_first_us;
    uint32_t got[(TS_SEG_MAX_BYTES / TS_SEG_NEXT_BYTES + 2 + 31) / 32];
    uint8_t buf[TS_SEG_MAX_BYTES];
} ts_seg_slot_t;

typedef struct {
    ts_time_us_t timeout_us; /* incomplete message older than this is dropped */
} ts_seg_rx_config_t;

/* The last completed message per identifier: a late duplicate of one of its segments is counted
 * as a duplicate instead of opening a slot (which would deliver a 1-segment message twice and
 * leave a slot that never completes). Forgotten after the timeout, or when a message with another
 * sequence number completes on that identifier: consecutive messages of one identifier must carry
 * different sequence numbers (every sender counts them up). */
#define TS_SEG_DONE_IDS 4

typedef struct {
    bool used;
    uint8_t seq;
    uint32_t id;
    ts_time_us_t t_us;
} ts_seg_done_t;

typedef struct {
    ts_seg_slot_t slots[TS_SEG_SLOTS];
    ts_seg_done_t done[TS_SEG_DONE_IDS];
    uint32_t delivered, dropped_incomplete, crc_errors, duplicates, bad_segments;
} ts_seg_rx_t;

void ts_seg_rx_init(ts_seg_rx_t *rx);
/* Feed one segment received at t_us. TS_OK with *len > 0: a complete message is in out (cap
 * bytes); TS_OK with *len == 0: accepted, message not complete yet; TS_ERR_CRC: the message was
 * complete but its CRC failed (dropped); TS_ERR_ARG / TS_ERR_RANGE: malformed segment. */
ts_status_t ts_seg_rx_feed(ts_seg_rx_t *rx, const ts_seg_rx_config_t *c, ts_time_us_t t_us,
                           const ts_can_frame_t *f, uint8_t *out, size_t cap, size_t *len);
/* Drop (and count) incomplete messages older than the timeout. Returns how many. */
uint32_t ts_seg_rx_expire(ts_seg_rx_t *rx, const ts_seg_rx_config_t *c, ts_time_us_t t_us);
/* Drop (and count) incomplete messages whose first segment came before t_us (a receiver without
 * a timeout: the simulator drops at each DONE what began before that frame). Returns how many. */
uint32_t ts_seg_rx_drop_before(ts_seg_rx_t *rx, ts_time_us_t t_us);

/* ---- SLCAN (Lawicel ASCII) line codec ---- */
/* Value of one hexadecimal digit (either case), -1 for any other character (SLCAN, candump). */
int ts_hex_digit(char c);
#define TS_SLCAN_MAX_LINE 32 /* "T" + 8 id + 1 dlc + 16 data + "\r" = 27 */

/* Encode a data frame as "tIIILDD..\r" / "TIIIIIIIILDD..\r" (RTR: r/R). Returns the number of
 * characters (without NUL), 0 on a bad frame or short buffer. */
size_t ts_slcan_encode(const ts_can_frame_t *f, char *out, size_t cap);
/* Decode one line (without the terminating '\r'). TS_ERR_ARG for malformed input;
 * TS_ERR_EMPTY for a command line (O, C, S6, V, ...) that is not a frame. */
ts_status_t ts_slcan_decode(const char *line, size_t n, ts_can_frame_t *f);

typedef struct {
    char line[TS_SLCAN_MAX_LINE];
    size_t n;
    bool overflow;
    uint32_t frames, commands, errors;
} ts_slcan_rx_t;

void ts_slcan_rx_init(ts_slcan_rx_t *rx);
/* Feed one received character; TS_OK when a frame completed (in *f), TS_ERR_EMPTY otherwise
 * (more characters needed, or a command/malformed line was skipped and counted). */
ts_status_t ts_slcan_rx_byte(ts_slcan_rx_t *rx, uint8_t c, ts_can_frame_t *f);

/* ---- transport interface ---- */
typedef struct {
    uint32_t tx_frames, rx_frames;
    uint32_t tx_errors, rx_errors; /* frames refused / malformed */
    uint32_t timeouts;             /* receive timeouts, blocked sends */
    uint32_t enobufs;              /* transmit queue full (SocketCAN ENOBUFS), retried */
    uint32_t error_frames;         /* bus error frames seen */
    uint32_t dropped;              /* frames lost (queue full after retries, overrun) */
} ts_can_stats_t;

typedef struct ts_can_transport {
    void *ctx;
    /* Send one frame; TS_ERR_FULL when it could not be queued (counted). */
    ts_status_t (*send)(void *ctx, const ts_can_frame_t *f);
    /* Receive one frame within timeout_us (0: poll, < 0: wait forever); TS_ERR_EMPTY on
     * timeout. Error frames are counted and skipped. */
    ts_status_t (*recv)(void *ctx, ts_can_frame_t *f, int64_t timeout_us);
    ts_can_stats_t *stats;
} ts_can_transport_t;

/* In-process loopback: a FIFO in each direction. End 0 sends into q[1] and receives from q[0]. */
#define TS_LOOP_CAPACITY 1024

typedef struct {
    ts_can_frame_t frames[TS_LOOP_CAPACITY];
    size_t head, used;
} ts_loop_queue_t;

typedef struct ts_loop ts_loop_t;
typedef struct {
    ts_loop_t *loop;
    unsigned end; /* 0 or 1 */
    ts_can_stats_t stats;
} ts_loop_end_t;

struct ts_loop {
    ts_loop_queue_t q[2];
    ts_loop_end_t ends[2];
    /* Called by a receive on an empty queue so a single-threaded peer can run (may be NULL). */
    void (*pump)(void *ctx, unsigned end);
    void *pump_ctx;
};

void ts_loop_init(ts_loop_t *lp);
/* Transport of one end (0 or 1). */
ts_can_transport_t ts_loop_transport(ts_loop_t *lp, unsigned end);

/* ---- flight side: the executive on a bus ---- */
#define TS_BUS_MAX_FIELDS 64
#define TS_BUS_TC_SLOTS_TIMEOUT_US INT64_C(5000000)
#define TS_BUS_MAX_PARAMS 16   /* application parameters in the PARAMS message */
#define TS_BUS_PARAMS_TEXT 384 /* their keys, NUL-terminated, in the flight node */
#define TS_BUS_MAX_KEY 63      /* longest application name or parameter key */
/* Largest |onboard time| a node accepts (TIME frame, real-time step): 2^62 - 1 us (146,000
 * years), so that the difference of any two accepted times fits int64 (issue 15: a TIME near
 * INT64_MAX overflowed the applications' time differences). Beyond it: TS_ERR_RANGE, counted in
 * decode_errors, and the frame does not run. */
#define TS_BUS_TIME_LIMIT_US INT64_C(0x3FFFFFFFFFFFFFFF)

/* STEP Fields signal: which telemetry fields the simulator wants with this frame. */
enum { TS_BUS_FIELDS_DEFAULT = 0, TS_BUS_FIELDS_SEND = 1, TS_BUS_FIELDS_SKIP = 2 };

typedef struct {
    const ts_app_ops_t *app;
    void *app_mem;
    ts_can_transport_t tp;
    uint16_t fields_divisor; /* FIELDS message every n frames (0: never) */
    /* Optional instruction counter read around the application step (target: QEMU -icount). */
    uint32_t (*icount)(void);
    const ts_app_param_t *params;
    size_t n_params;
} ts_bus_fsw_config_t;

typedef struct {
    bool started, have_time;
    ts_time_us_t t_next_us;
    uint32_t frame;
    uint32_t sensor_frames;
    uint8_t tm_seq, fields_seq;
    ts_seg_rx_t tc_rx;
    ts_status_t last_step;
    uint32_t last_instr, max_instr;
    uint64_t sum_instr;
    /* counters */
    uint32_t steps, step_errors, rx_frames, unknown_ids, decode_errors, missing_sensor_frames;
    uint32_t tc_accepted, tc_rejected, tx_errors, tm_sent, seq_errors;
    bool end;         /* END received: the platform loop should stop */
    uint8_t end_code; /* code carried by END */
    /* run configuration from a PARAMS message (replaces the config's params at init) */
    bool have_rx_params;
    ts_status_t config_status; /* TS_OK, or why the configuration / init was refused */
    uint32_t refused_param;    /* 1 + index of the parameter init refused (0: none), sent in DONE */
    uint32_t params_rejected;
    size_t n_rx_params;
    ts_app_param_t rx_params[TS_BUS_MAX_PARAMS];
    char rx_text[TS_BUS_PARAMS_TEXT];
    uint8_t fields_request; /* Fields signal of the current STEP */
    bool names_sent;        /* NAMES goes out with the first FIELDS message */
    /* optional (ts_bus_fsw_set_tm_tap): every TM packet sent (SEG_TM) also goes to tm_tap */
    void (*tm_tap)(void *ctx, const uint8_t *pkt, size_t len);
    void *tm_tap_ctx;
} ts_bus_fsw_t;

ts_status_t ts_bus_fsw_init(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c);
/* After init: give every TM packet the node sends also to fn (e.g. the flight process's own
 * downlink file); fn NULL: none. */
void ts_bus_fsw_set_tm_tap(ts_bus_fsw_t *s, void (*fn)(void *ctx, const uint8_t *pkt, size_t len),
                           void *ctx);
/* Process one received frame; a STEP runs the application frame and transmits its outputs. */
ts_status_t ts_bus_fsw_on_frame(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c,
                                const ts_can_frame_t *f);
/* Real-time mode: run a frame at t_us with the inputs received so far, transmit outputs. */
ts_status_t ts_bus_fsw_step(ts_bus_fsw_t *s, const ts_bus_fsw_config_t *c, ts_time_us_t t_us);

/* ---- simulator / ground side ---- */
typedef void (*ts_bus_tm_fn)(void *ctx, const uint8_t *pkt, size_t len);

typedef struct {
    ts_can_transport_t tp;
    int64_t timeout_us; /* per lockstep frame; a silent target ends the run with TS_ERR_TIME */
    ts_bus_tm_fn on_tm;
    void *tm_ctx;
    uint8_t fields; /* TS_BUS_FIELDS_*: the Fields request sent with every STEP */
} ts_bus_sim_config_t;

typedef struct {
    uint32_t frame;
    uint8_t tc_seq;
    ts_seg_rx_t rx;
    ts_actuators_t act;
    /* telemetry fields of the last FIELDS message, names from the NAMES message */
    double fields[TS_BUS_MAX_FIELDS];
    size_t n_fields;
    char names[TS_SEG_MAX_BYTES];
    size_t names_len;
    /* DONE of the last frame */
    uint32_t done_frame, done_instr;
    ts_status_t done_status;
    bool done_idle; /* the flight application is not running (done_status says why) */
    /* while done_idle: 1 + index of the PARAMS entry the node's init refused (0: none, or the
     * node's own parameters were used) */
    uint32_t done_refused_param;
    ts_tm_sink_t tm; /* the telemetry packets received: counts, sequence gaps, CRC-32 */
    uint32_t frames_sent, unknown_ids, decode_errors, timeouts;
} ts_bus_sim_t;

void ts_bus_sim_init(ts_bus_sim_t *s);
/* One lockstep frame: send TIME, sensors and STEP; receive until DONE. Actuator commands are
 * in s->act. TS_ERR_TIME when no DONE came within the timeout. */
ts_status_t ts_bus_sim_exchange(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, ts_time_us_t t_us,
                                const ts_sensors_t *sens);
/* One telecommand of a frame (ts_bus_sim_exchange_tc). */
typedef struct {
    ts_tc_t tc;
    bool timetag;
} ts_bus_tc_t;

/* ts_bus_sim_exchange with n_tc telecommands sent right after TIME (before the sensors and STEP):
 * the node has then started its application, so they apply before this frame's step, frame 0
 * included (a TC sent before the first TIME finds no running application and is refused). */
ts_status_t ts_bus_sim_exchange_tc(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, ts_time_us_t t_us,
                                   const ts_sensors_t *sens, const ts_bus_tc_t *tcs, size_t n_tc);
/* One PUS TC packet (pus.h) for the flight node's packet layer (SEG_TC_PKT, bytes unchanged). */
typedef struct {
    const uint8_t *pkt;
    size_t len; /* <= TS_SEG_MAX_BYTES */
} ts_bus_tc_packet_t;

/* ts_bus_sim_exchange_tc with, after the telecommands, n_pkt TC packets: the node accepts each
 * with ts_pus_tc_accept before this frame's step (ST[01] reports in its downlink). */
ts_status_t ts_bus_sim_exchange_pkts(ts_bus_sim_t *s, const ts_bus_sim_config_t *c,
                                     ts_time_us_t t_us, const ts_sensors_t *sens,
                                     const ts_bus_tc_t *tcs, size_t n_tc,
                                     const ts_bus_tc_packet_t *pkts, size_t n_pkt);
/* Send a telecommand: single frame when immediate with <= 5 data bytes, else segmented
 * (payload: i64 t_us, u16 opcode, u8 timetag flag, u8 len, data). */
ts_status_t ts_bus_sim_send_tc(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, const ts_tc_t *tc,
                               bool timetag);
/* Send the run configuration before the first frame: the application the flight node must run
 * and, when params is not NULL, its parameters (<= TS_BUS_MAX_PARAMS, keys <= TS_BUS_MAX_KEY
 * characters, <= TS_BUS_PARAMS_TEXT bytes of keys with their NULs); params NULL: the node keeps
 * its own parameters (ts_bus_fsw_config_t). The node initialises its application at the first
 * TIME; when its application has another name, or init refuses the parameters, every DONE comes
 * back with Idle set, the reason in the status and, in place of the instruction count, 1 + the
 * index of the refused parameter (0: none; done_refused_param). TS_ERR_RANGE when they do not fit
 * (nothing sent). Message: u8 n, app name, u8 flags (bit 0: parameters follow), u8 count, count x
 * (u8 n, key, f64 big-endian). */
ts_status_t ts_bus_sim_send_params(ts_bus_sim_t *s, const ts_bus_sim_config_t *c,
                                   const char *app_name, const ts_app_param_t *params, size_t n);
/* Tell the flight side that the run is over; waits for its acknowledgement (a DONE of the next
 * frame number), TS_ERR_TIME without one. The flight side then reports and exits. */
ts_status_t ts_bus_sim_send_end(ts_bus_sim_t *s, const ts_bus_sim_config_t *c, uint8_t code);
/* Name of telemetry field i (from the NAMES message) into out; TS_ERR_EMPTY if unknown. */
ts_status_t ts_bus_sim_field_name(const ts_bus_sim_t *s, size_t i, char *out, size_t cap);

#endif
