/* Fixed-step executive (ARCHITECTURE.md s3): minor frame, rate groups, modes with logged
 * transitions, immediate and time-tagged telecommands, telemetry packet buffer.
 *
 * The platform calls ts_exec_step() once per minor frame with the frame's onboard time; nothing
 * here reads a clock. All storage is inside ts_exec_t (caller-owned, statically allocated).
 *
 * Time-tagged command queue (TTQ) rules:
 * - capacity TS_TTQ_CAPACITY; a command arriving when full is refused (TS_ERR_FULL) and counted,
 *   nothing already queued is dropped;
 * - a time tag earlier than the current frame time is refused (TS_ERR_TIME) and counted;
 * - a command identical to a queued one (same time, opcode, length and data) is refused
 *   (TS_ERR_DUPLICATE); different commands with the same time tag are kept and executed in the
 *   order they arrived;
 * - at each frame, every command with time tag <= frame time is executed before the tasks run.
 *
 * Telemetry packet: a CCSDS Space Packet with a PUS-C TM secondary header and CRC-16 (layout
 * in pus.h). ts_tm_push(type, subtype) looks the packet up in the generated definition table
 * (tools/tmtc/packets.yaml: APID, PUS service/subtype, structure or event ID, payload length)
 * and refuses a (type, subtype) that is not defined or a payload of another length. The
 * 14-bit sequence count is per APID and is incremented for every packet produced, also for
 * dropped ones, so a gap on ground reveals a loss; the message type counter is per packet
 * definition. A report disabled by ST[03,6] is not produced (and does not count).
 * The buffer is a FIFO of packets; a packet that does not fit is dropped and counted
 * (older packets are never overwritten).
 */
#ifndef TOPSPIN_EXEC_H
#define TOPSPIN_EXEC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "topspin/codec.h" /* payload byte codec (base layer) */
#include "topspin/status.h"
#include "topspin/time.h"
#include "topspin/pus.h"

#define TS_EXEC_MAX_TASKS 16
#define TS_EXEC_MAX_TC_HANDLERS 16
#define TS_TTQ_CAPACITY 32
#define TS_TC_MAX_DATA 64
#define TS_MODE_LOG_LEN 16
/* 7 KiB: the platform drains every frame, and the largest frame (an INTERBALL window end: 3
 * packets, < 1 KiB) fits seven times; 8 KiB pushed the INTERBALL image 128 B over the 24 KiB
 * RAM budget once the packet layer, the reference layer and the issue-21 history were in */
#define TS_TM_BUF_BYTES 7168
/* Offset of the payload of an ST[03]/ST[05] packet (primary + PUS-C TM secondary header +
 * 16-bit structure/event ID); other packets have no ID (payload at TS_PUS_TM_HEADER_BYTES). */
#define TS_TM_HEADER_BYTES (TS_PUS_TM_HEADER_BYTES + 2u)
#define TS_TM_MAX_PAYLOAD 512
#define TS_EXEC_DEFAULT_FRAME_US INT64_C(100000) /* 10 Hz minor frame */

/* Telemetry packet types (one range per module family). */
enum {
    TS_TM_EXEC_HK = 0x01,     /* executive housekeeping */
    TS_TM_EXEC_MODE = 0x02,   /* mode transition event */
    TS_TM_EXEC_TC_ACK = 0x03, /* ST[01] request verification, subtype = PUS subtype */
    TS_TM_EXEC_ALIVE = 0x04,  /* ST[17,2] */
    TS_TM_APP_FIELDS = 0x09,  /* ST[03,25] application fields (pus.h ts_pus_app_hks) */
    TS_TM_APP = 0x08,         /* application summary (trivial/test apps) */
    TS_TM_ENV = 0x10,
    TS_TM_ORBIT = 0x20,
    TS_TM_TOS = 0x30,
    TS_TM_SPINCOIL = 0x40,
    TS_TM_ROSAT = 0x50,
    TS_TM_GGACS = 0x60,
    TS_TM_BUS = 0x70
};

/* Telecommand opcode ranges: 0x00xx executive, 0x01xx env, 0x02xx orbit, 0x03xx tos,
 * 0x04xx spincoil, 0x05xx rosat, 0x06xx ggacs, 0x07xx bus. */
enum {
    TS_TC_EXEC_NOOP = 0x0001,
    TS_TC_EXEC_SET_MODE = 0x0002,  /* data: u8 mode */
    TS_TC_EXEC_TTQ_CLEAR = 0x0003, /* no data */
};

typedef struct ts_exec ts_exec_t;

/* A periodic task: runs when (frame - offset) % divisor == 0. */
typedef ts_status_t (*ts_task_fn)(void *ctx, ts_exec_t *ex, ts_time_us_t t_us);
/* A telecommand handler for an opcode range. Must validate data before applying anything. */
typedef ts_status_t (*ts_tc_fn)(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                                const uint8_t *data, size_t len);

typedef struct {
    const char *name;
    uint16_t divisor; /* >= 1 */
    uint16_t offset;  /* < divisor */
    ts_task_fn fn;
    void *ctx;
} ts_task_t;

typedef struct {
    uint32_t runs;
    uint32_t errors; /* runs that returned a status other than TS_OK */
    ts_status_t last;
} ts_task_stats_t;

typedef struct {
    uint16_t opcode_first, opcode_last;
    ts_tc_fn fn;
    void *ctx;
} ts_tc_handler_t;

typedef struct {
    ts_time_us_t t_us; /* execution time (time-tagged) or 0 (immediate) */
    uint16_t opcode;
    uint8_t len;
    uint8_t data[TS_TC_MAX_DATA];
} ts_tc_t;

typedef struct {
    ts_tc_t items[TS_TTQ_CAPACITY]; /* sorted by t_us, stable */
    /* sequence control word of the TC packet each item came in (ST[11,4]; 0: not a packet) */
    uint16_t req_seq[TS_TTQ_CAPACITY];
    uint16_t count;
    uint32_t accepted, executed, failed;
    uint32_t rejected_full, rejected_past, rejected_duplicate;
    uint16_t popped_req;
} ts_ttq_t;

typedef struct {
    ts_time_us_t t_us;
    uint8_t from, to;
    uint16_t reason; /* opcode or module-defined cause */
} ts_mode_transition_t;

typedef struct {
    uint8_t bytes[TS_TM_BUF_BYTES];
    size_t head, used; /* ring buffer of whole packets */
    uint16_t seq;      /* packets produced or dropped, all APIDs */
    uint32_t produced, dropped;
    uint16_t apid_seq[TS_PUS_N_TM_APIDS]; /* sequence count per APID (ts_pus_tm_apids) */
    uint16_t msg_count[TS_PUS_N_TM_DEFS]; /* message type counter per definition */
    uint32_t disabled;                    /* bit i: definition i disabled (ST[03,6]) */
} ts_tm_buf_t;

struct ts_exec {
    ts_time_us_t frame_us;
    ts_time_us_t t_us; /* time of the current / last frame */
    uint64_t frame;    /* frames run so far */
    bool started;
    uint8_t mode;
    uint8_t mode_count; /* modes allowed: 0 .. mode_count-1 */
    ts_mode_transition_t mode_log[TS_MODE_LOG_LEN];
    uint32_t mode_transitions;
    uint16_t hk_divisor; /* housekeeping packet every hk_divisor frames (0 = off) */
    /* ST[03] application fields report (ts_pus_app_attach): every app_hk_divisor frames */
    uint16_t app_hk_divisor;
    const ts_pus_app_hk_t *app_hk;
    size_t (*app_hk_values)(const void *ops, const void *mem, double *values, size_t max);
    const void *app_hk_ops;
    void *app_hk_mem;  /* the application's state block (ST[20] parameters live in it) */
    bool ttq_disabled; /* ST[11,2]: due time-tagged TCs are held */
    /* request ID (first two words of the TC packet) of the TC being executed; 0, 0 when it
     * did not come in a packet. Set by the packet layer around its dispatch. */
    uint16_t req_packet_id, req_seq_ctrl;
    /* request ID + source ID of the last TC packet accepted (0: none): the same again is a
     * duplicate, refused (pus_services.h ts_pus_tc_accept) */
    uint16_t last_tc_packet_id, last_tc_seq_ctrl, last_tc_source_id;
    ts_task_t tasks[TS_EXEC_MAX_TASKS];
    ts_task_stats_t task_stats[TS_EXEC_MAX_TASKS];
    uint8_t n_tasks;
    ts_tc_handler_t tc_handlers[TS_EXEC_MAX_TC_HANDLERS];
    uint8_t n_tc_handlers;
    uint32_t tc_accepted, tc_rejected;
    uint32_t time_errors; /* frames refused because time did not advance */
    ts_ttq_t ttq;
    ts_tm_buf_t tm;
    /* Optional per-task instruction counter (PIL: QEMU -icount, tsp_icount_read). NULL after
     * ts_exec_init: ts_exec_step behaves as without it. When set, every task run is bracketed
     * by two reads and the difference accumulated per task (same index as tasks[]). */
    uint32_t (*icount)(void);
    uint64_t task_instr_sum[TS_EXEC_MAX_TASKS];
    uint32_t task_instr_max[TS_EXEC_MAX_TASKS];
};

/* Initialise: frame period (> 0, us), number of modes (1..255), initial mode. */
ts_status_t ts_exec_init(ts_exec_t *ex, ts_time_us_t frame_us, uint8_t mode_count,
                         uint8_t initial_mode);
ts_status_t ts_exec_add_task(ts_exec_t *ex, const ts_task_t *task);
/* Register a handler for [first, last]; overlapping an existing range is TS_ERR_DUPLICATE. */
ts_status_t ts_exec_add_tc_handler(ts_exec_t *ex, const ts_tc_handler_t *h);
/* Run one minor frame at onboard time t_us (must be later than the previous frame). */
ts_status_t ts_exec_step(ts_exec_t *ex, ts_time_us_t t_us);

/* Mode change, logged in the transition log and telemetered. Same mode: no-op, TS_OK. */
ts_status_t ts_exec_set_mode(ts_exec_t *ex, uint8_t mode, uint16_t reason);
/* Transition i counted from the newest (0) back; TS_ERR_EMPTY if not held. */
ts_status_t ts_exec_mode_log_get(const ts_exec_t *ex, uint32_t i, ts_mode_transition_t *out);

/* Telecommand now (t_us ignored) or time-tagged (queued). */
ts_status_t ts_exec_tc_immediate(ts_exec_t *ex, const ts_tc_t *tc);
ts_status_t ts_exec_tc_timetag(ts_exec_t *ex, const ts_tc_t *tc);

/* ST[01] report of subtype 1 (accepted), 2 (acceptance failure, code), 3 (started), 7 (completed)
 * or 8 (execution failure, code = ts_status_t) for the request ID in ex->req_packet_id /
 * req_seq_ctrl; a failure also raises the
 * ST[05,2] tc_refused event. */
void ts_exec_verify(ts_exec_t *ex, uint8_t subtype, uint16_t opcode, uint16_t code);

/* Time-tag queue primitives (used by the executive; public for tests and tools). */
void ts_ttq_init(ts_ttq_t *q);
ts_status_t ts_ttq_insert(ts_ttq_t *q, const ts_tc_t *tc, ts_time_us_t now_us);
/* Pop the earliest command if its time tag <= now_us; TS_ERR_EMPTY otherwise. */
ts_status_t ts_ttq_pop_due(ts_ttq_t *q, ts_time_us_t now_us, ts_tc_t *out);
/* The request sequence control of the last inserted item (ts_ttq_insert returned TS_OK) and of
 * the last popped one. */
void ts_ttq_set_last_req(ts_ttq_t *q, const ts_tc_t *tc, uint16_t seq_ctrl);
uint16_t ts_ttq_popped_req(const ts_ttq_t *q);
/* Remove item i (0 = the earliest); TS_ERR_ARG if there is none. */
ts_status_t ts_ttq_remove_at(ts_ttq_t *q, uint16_t i);
/* Remove all queued commands with an opcode in [first, last]; returns how many. */
uint16_t ts_ttq_remove_opcodes(ts_ttq_t *q, uint16_t first, uint16_t last);

/* Telemetry. */
void ts_tm_init(ts_tm_buf_t *tm);
ts_status_t ts_tm_push(ts_tm_buf_t *tm, uint8_t type, uint8_t subtype, ts_time_us_t t_us,
                       const void *payload, size_t len);
/* Copy the oldest packet (header + payload + CRC) into out; *len = its size.
 * TS_ERR_EMPTY when none; TS_ERR_ARG when cap is too small (packet kept). */
ts_status_t ts_tm_pop(ts_tm_buf_t *tm, uint8_t *out, size_t cap, size_t *len);
/* What the receiving end of a downlink (a platform, the bus peer, the simulator) counts of
 * the packets it gets: packets, packets failing ts_tm_check, sequence-count gaps (a packet whose
 * 14-bit sequence count is not the previous one of its APID + 1) and a CRC-32 over all their
 * bytes. Applications never drain their own telemetry (app.h): the platform feeds every packet it
 * takes out of the executive's buffer to a sink. Zero-initialise before the first packet. */
typedef struct {
    uint32_t packets, bad, seq_gaps;
    uint32_t crc32;
    uint32_t apid_seen;                   /* bit per index of ts_pus_tm_apids */
    uint16_t next_seq[TS_PUS_N_TM_APIDS]; /* expected sequence count per APID */
} ts_tm_sink_t;
void ts_tm_sink_feed(ts_tm_sink_t *sink, const uint8_t *pkt, size_t len);
/* Pop every packet of tm into sink (the platform's downlink stand-in; sink may be NULL). */
void ts_tm_drain(ts_tm_buf_t *tm, ts_tm_sink_t *sink);
/* True when pkt is a valid packet of the definition (type, subtype) of ts_tm_push. */
bool ts_tm_is(const uint8_t *pkt, size_t len, uint8_t type, uint8_t subtype);
/* Validate a packet: primary/secondary header fields, length and CRC. */
ts_status_t ts_tm_check(const uint8_t *pkt, size_t len);

#endif
