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
 * Telemetry packet (all fields big-endian):
 *   off 0  u8  type          off 1 u8 subtype
 *   off 2  u16 sequence count (incremented for every packet produced, also for dropped ones,
 *              so a gap on ground reveals a loss)
 *   off 4  i64 onboard time, microseconds (see time.h)
 *   off 12 u16 payload length N
 *   off 14 N bytes payload
 *   off 14+N u16 CRC-16/CCITT-FALSE over bytes 0 .. 13+N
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

#define TS_EXEC_MAX_TASKS 16
#define TS_EXEC_MAX_TC_HANDLERS 16
#define TS_TTQ_CAPACITY 32
#define TS_TC_MAX_DATA 64
#define TS_MODE_LOG_LEN 16
#define TS_TM_BUF_BYTES 8192
#define TS_TM_HEADER_BYTES 14
#define TS_TM_MAX_PAYLOAD 512
#define TS_EXEC_DEFAULT_FRAME_US INT64_C(100000) /* 10 Hz minor frame */

/* Telemetry packet types (one range per module family). */
enum {
    TS_TM_EXEC_HK = 0x01,     /* executive housekeeping */
    TS_TM_EXEC_MODE = 0x02,   /* mode transition event */
    TS_TM_EXEC_TC_ACK = 0x03, /* telecommand acceptance/execution report */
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
    uint16_t count;
    uint32_t accepted, executed, failed;
    uint32_t rejected_full, rejected_past, rejected_duplicate;
} ts_ttq_t;

typedef struct {
    ts_time_us_t t_us;
    uint8_t from, to;
    uint16_t reason; /* opcode or module-defined cause */
} ts_mode_transition_t;

typedef struct {
    uint8_t bytes[TS_TM_BUF_BYTES];
    size_t head, used; /* ring buffer of whole packets */
    uint16_t seq;
    uint32_t produced, dropped;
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

/* Time-tag queue primitives (used by the executive; public for tests and tools). */
void ts_ttq_init(ts_ttq_t *q);
ts_status_t ts_ttq_insert(ts_ttq_t *q, const ts_tc_t *tc, ts_time_us_t now_us);
/* Pop the earliest command if its time tag <= now_us; TS_ERR_EMPTY otherwise. */
ts_status_t ts_ttq_pop_due(ts_ttq_t *q, ts_time_us_t now_us, ts_tc_t *out);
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
 * sequence count is not the previous one + 1, modulo 2^16) and a CRC-32 over all their bytes.
 * Applications never drain their own telemetry (app.h): the platform feeds every packet it
 * takes out of the executive's buffer to a sink. Zero-initialise before the first packet. */
typedef struct {
    uint32_t packets, bad, seq_gaps;
    uint32_t crc32;
    uint16_t next_seq;
    bool started;
} ts_tm_sink_t;
void ts_tm_sink_feed(ts_tm_sink_t *sink, const uint8_t *pkt, size_t len);
/* Pop every packet of tm into sink (the platform's downlink stand-in). */
void ts_tm_drain(ts_tm_buf_t *tm, ts_tm_sink_t *sink);
/* Validate a packet: length fields and CRC. */
ts_status_t ts_tm_check(const uint8_t *pkt, size_t len);

#endif
