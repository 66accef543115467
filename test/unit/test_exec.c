/* Unit tests of the executive: rate groups, time checks, modes, telecommands, TTQ rules, telemetry
 * packets and CRCs. Expected values are counted by hand from the documented rules in exec.h. */
#include <string.h>
#include "topspin/codec.h"
#include "topspin/exec.h"
#include "ts_test.h"

typedef struct {
    uint32_t runs;
    uint64_t frames[64];
} counter_t;

static ts_status_t count_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    counter_t *c = (counter_t *)ctx;
    (void)t_us;
    if (c->runs < 64)
        c->frames[c->runs] = ex->frame;
    c->runs++;
    return TS_OK;
}

static ts_status_t failing_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    (void)ctx;
    (void)ex;
    (void)t_us;
    return TS_ERR_INVALID_INPUT;
}

typedef struct {
    int calls;
    uint16_t last_opcode;
    uint8_t last_byte;
    ts_time_us_t last_t;
} tc_log_t;

static ts_status_t log_tc(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                          const uint8_t *data, size_t len)
{
    tc_log_t *l = (tc_log_t *)ctx;
    (void)ex;
    l->calls++;
    l->last_opcode = opcode;
    l->last_byte = len ? data[0] : 0;
    l->last_t = t_us;
    return len <= 2 ? TS_OK : TS_ERR_RANGE;
}

static ts_exec_t g_ex; /* large: keep off the stack */
static const ts_time_us_t T0 = INT64_C(1000000000);
#define FR INT64_C(100000)

static void test_rate_groups(void)
{
    counter_t c1 = {0}, c2 = {0}, c5 = {0};
    CU_ASSERT_EQUAL_FATAL(ts_exec_init(&g_ex, FR, 2, 0), TS_OK);
    ts_task_t t1 = {"every", 1, 0, count_task, &c1}, t2 = {"half", 2, 1, count_task, &c2},
              t5 = {"fifth", 5, 3, count_task, &c5};
    CU_ASSERT_EQUAL(ts_exec_add_task(&g_ex, &t1), TS_OK);
    CU_ASSERT_EQUAL(ts_exec_add_task(&g_ex, &t2), TS_OK);
    CU_ASSERT_EQUAL(ts_exec_add_task(&g_ex, &t5), TS_OK);
    ts_task_t bad = {"bad", 3, 3, count_task, &c1};
    CU_ASSERT_EQUAL(ts_exec_add_task(&g_ex, &bad), TS_ERR_ARG);
    for (int k = 0; k < 100; k++)
        CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0 + k * FR), TS_OK);
    CU_ASSERT_EQUAL(c1.runs, 100);
    CU_ASSERT_EQUAL(c2.runs, 50);
    CU_ASSERT_EQUAL(c5.runs, 20);
    CU_ASSERT_EQUAL(c2.frames[0], 1);
    CU_ASSERT_EQUAL(c5.frames[0], 3);
    CU_ASSERT_EQUAL(c5.frames[1], 8);
    /* time must advance; a refused frame runs nothing and is counted */
    CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0 + 99 * FR), TS_ERR_TIME);
    CU_ASSERT_EQUAL(c1.runs, 100);
    CU_ASSERT_EQUAL(g_ex.time_errors, 1);
    /* a failing task is counted and its status reported */
    ts_task_t tf = {"fail", 1, 0, failing_task, NULL};
    CU_ASSERT_EQUAL(ts_exec_add_task(&g_ex, &tf), TS_OK);
    CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0 + 100 * FR), TS_ERR_INVALID_INPUT);
    CU_ASSERT_EQUAL(g_ex.task_stats[3].errors, 1);
    CU_ASSERT_EQUAL(g_ex.task_stats[3].last, TS_ERR_INVALID_INPUT);
}

static void test_modes(void)
{
    CU_ASSERT_EQUAL_FATAL(ts_exec_init(&g_ex, FR, 3, 0), TS_OK);
    CU_ASSERT_EQUAL(ts_exec_init(&g_ex, FR, 3, 3), TS_ERR_ARG);
    CU_ASSERT_EQUAL_FATAL(ts_exec_init(&g_ex, FR, 3, 0), TS_OK);
    ts_exec_step(&g_ex, T0);
    CU_ASSERT_EQUAL(ts_exec_set_mode(&g_ex, 2, 77), TS_OK);
    CU_ASSERT_EQUAL(ts_exec_set_mode(&g_ex, 2, 78), TS_OK); /* same mode: not logged */
    CU_ASSERT_EQUAL(ts_exec_set_mode(&g_ex, 3, 79), TS_ERR_RANGE);
    ts_tc_t tc = {0, TS_TC_EXEC_SET_MODE, 1, {1}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&g_ex, &tc), TS_OK);
    CU_ASSERT_EQUAL(g_ex.mode, 1);
    CU_ASSERT_EQUAL(g_ex.mode_transitions, 2);
    ts_mode_transition_t tr;
    CU_ASSERT_EQUAL(ts_exec_mode_log_get(&g_ex, 0, &tr), TS_OK);
    CU_ASSERT_EQUAL(tr.from, 2);
    CU_ASSERT_EQUAL(tr.to, 1);
    CU_ASSERT_EQUAL(tr.reason, TS_TC_EXEC_SET_MODE);
    CU_ASSERT_EQUAL(ts_exec_mode_log_get(&g_ex, 1, &tr), TS_OK);
    CU_ASSERT_EQUAL(tr.from, 0);
    CU_ASSERT_EQUAL(tr.reason, 77);
    CU_ASSERT_EQUAL(ts_exec_mode_log_get(&g_ex, 2, &tr), TS_ERR_EMPTY);
    /* 20 more transitions: the log keeps the newest 16 */
    for (int i = 0; i < 20; i++)
        ts_exec_set_mode(&g_ex, (uint8_t)(i % 2), (uint16_t)(100 + i));
    CU_ASSERT_EQUAL(ts_exec_mode_log_get(&g_ex, 0, &tr), TS_OK);
    CU_ASSERT_EQUAL(tr.reason, 119);
    CU_ASSERT_EQUAL(ts_exec_mode_log_get(&g_ex, 15, &tr), TS_OK);
    CU_ASSERT_EQUAL(tr.reason, 104);
    CU_ASSERT_EQUAL(ts_exec_mode_log_get(&g_ex, 16, &tr), TS_ERR_EMPTY);
    /* bad telecommands are refused and counted */
    ts_tc_t bad_len = {0, TS_TC_EXEC_SET_MODE, 2, {1, 1}}, unknown = {0, 0x7F00, 0, {0}};
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&g_ex, &bad_len), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_exec_tc_immediate(&g_ex, &unknown), TS_ERR_UNKNOWN_OPCODE);
    CU_ASSERT_EQUAL(g_ex.tc_rejected, 2);
}

static void test_ttq_rules(void)
{
    static ts_ttq_t q;
    ts_ttq_init(&q);
    ts_tc_t tc = {0};
    tc.opcode = 0x0400;
    tc.len = 1;
    /* past time tag refused */
    tc.t_us = 99;
    CU_ASSERT_EQUAL(ts_ttq_insert(&q, &tc, 100), TS_ERR_TIME);
    CU_ASSERT_EQUAL(q.rejected_past, 1);
    /* insert out of order: 300, 200, 200 (different data), 100 -> chronological, stable */
    tc.t_us = 300, tc.data[0] = 1;
    CU_ASSERT_EQUAL(ts_ttq_insert(&q, &tc, 100), TS_OK);
    tc.t_us = 200, tc.data[0] = 2;
    CU_ASSERT_EQUAL(ts_ttq_insert(&q, &tc, 100), TS_OK);
    tc.t_us = 200, tc.data[0] = 3;
    CU_ASSERT_EQUAL(ts_ttq_insert(&q, &tc, 100), TS_OK);
    tc.t_us = 200, tc.data[0] = 2; /* identical to a queued one */
    CU_ASSERT_EQUAL(ts_ttq_insert(&q, &tc, 100), TS_ERR_DUPLICATE);
    tc.t_us = 100, tc.data[0] = 4; /* time tag == now is allowed */
    CU_ASSERT_EQUAL(ts_ttq_insert(&q, &tc, 100), TS_OK);
    CU_ASSERT_EQUAL(q.count, 4);
    ts_tc_t out;
    const uint8_t order[4] = {4, 2, 3, 1};
    CU_ASSERT_EQUAL(ts_ttq_pop_due(&q, 150, &out), TS_OK);
    CU_ASSERT_EQUAL(out.data[0], order[0]);
    CU_ASSERT_EQUAL(ts_ttq_pop_due(&q, 150, &out), TS_ERR_EMPTY); /* next is at 200 */
    for (int i = 1; i < 4; i++) {
        CU_ASSERT_EQUAL(ts_ttq_pop_due(&q, 1000, &out), TS_OK);
        CU_ASSERT_EQUAL(out.data[0], order[i]);
    }
    /* overflow: capacity accepted, the next refused, nothing dropped */
    for (int i = 0; i < TS_TTQ_CAPACITY; i++) {
        tc.t_us = 1000 + i;
        CU_ASSERT_EQUAL(ts_ttq_insert(&q, &tc, 0), TS_OK);
    }
    tc.t_us = 5;
    CU_ASSERT_EQUAL(ts_ttq_insert(&q, &tc, 0), TS_ERR_FULL);
    CU_ASSERT_EQUAL(q.rejected_full, 1);
    CU_ASSERT_EQUAL(q.count, TS_TTQ_CAPACITY);
    CU_ASSERT_EQUAL(q.items[0].t_us, 1000);
    /* removal by opcode range (abort of a manoeuvre) */
    q.items[3].opcode = 0x0500;
    CU_ASSERT_EQUAL(ts_ttq_remove_opcodes(&q, 0x0400, 0x04FF), TS_TTQ_CAPACITY - 1);
    CU_ASSERT_EQUAL(q.count, 1);
    CU_ASSERT_EQUAL(q.items[0].t_us, 1003);
}

static void test_timetag_execution(void)
{
    tc_log_t log = {0};
    CU_ASSERT_EQUAL_FATAL(ts_exec_init(&g_ex, FR, 2, 0), TS_OK);
    ts_tc_handler_t h = {0x0400, 0x04FF, log_tc, &log}, overlap = {0x04F0, 0x0500, log_tc, &log};
    CU_ASSERT_EQUAL(ts_exec_add_tc_handler(&g_ex, &h), TS_OK);
    CU_ASSERT_EQUAL(ts_exec_add_tc_handler(&g_ex, &overlap), TS_ERR_DUPLICATE);
    ts_exec_step(&g_ex, T0);
    /* due between frames 5 and 6: runs at frame 6 (t = T0 + 6 FR), before the tasks */
    ts_tc_t tc = {T0 + 5 * FR + 1, 0x0401, 1, {42}};
    CU_ASSERT_EQUAL(ts_exec_tc_timetag(&g_ex, &tc), TS_OK);
    ts_tc_t fails = {T0 + 7 * FR, 0x0402, 3, {1, 2, 3}};
    CU_ASSERT_EQUAL(ts_exec_tc_timetag(&g_ex, &fails), TS_OK);
    for (int k = 1; k <= 5; k++)
        ts_exec_step(&g_ex, T0 + k * FR);
    CU_ASSERT_EQUAL(log.calls, 0);
    ts_exec_step(&g_ex, T0 + 6 * FR);
    CU_ASSERT_EQUAL(log.calls, 1);
    CU_ASSERT_EQUAL(log.last_byte, 42);
    CU_ASSERT_EQUAL(log.last_t, T0 + 6 * FR);
    ts_exec_step(&g_ex, T0 + 7 * FR);
    CU_ASSERT_EQUAL(log.calls, 2);
    CU_ASSERT_EQUAL(g_ex.ttq.executed, 1);
    CU_ASSERT_EQUAL(g_ex.ttq.failed, 1);
    /* the queue refuses a tag before the current frame */
    tc.t_us = T0;
    CU_ASSERT_EQUAL(ts_exec_tc_timetag(&g_ex, &tc), TS_ERR_TIME);
}

static void test_tm_packets(void)
{
    static ts_tm_buf_t tm;
    ts_tm_init(&tm);
    uint8_t pay[4] = {0xAA, 0xBB, 0xCC, 0xDD}, pkt[600];
    size_t len;
    /* mode_event (type 2/0): APID 0x012, ST[05,1], event ID 1; t = J2000.0 TT = 1958+
     * 1325419167.816 s TAI: coarse 0x4F004A9F, fine floor(0.816 * 2^24) = 0xD0E560 */
    CU_ASSERT_EQUAL(ts_tm_push(&tm, 2, 0, 0, pay, 4), TS_OK);
    CU_ASSERT_EQUAL(ts_tm_pop(&tm, pkt, sizeof pkt, &len), TS_OK);
    CU_ASSERT_EQUAL(len, 6 + 14 + 2 + 4 + 2);
    const uint8_t hdr[22] = {0x08, 0x12, 0xC0, 0x00, 0x00, 21,   0x20, 5,    1,    0,    0,
                             0,    0,    0x4F, 0x00, 0x4A, 0x9F, 0xD0, 0xE5, 0x60, 0x00, 0x01};
    CU_ASSERT_EQUAL(memcmp(pkt, hdr, sizeof hdr), 0);
    CU_ASSERT_EQUAL(memcmp(&pkt[22], pay, 4), 0);
    CU_ASSERT_EQUAL(ts_get_u16(&pkt[26]), ts_crc16_ccitt(0xFFFF, pkt, 26));
    CU_ASSERT_EQUAL(ts_tm_check(pkt, len), TS_OK);
    pkt[23] ^= 1;
    CU_ASSERT_EQUAL(ts_tm_check(pkt, len), TS_ERR_CRC);
    CU_ASSERT_EQUAL(ts_tm_pop(&tm, pkt, sizeof pkt, &len), TS_ERR_EMPTY);
    /* not in the definition table, or another length: refused */
    CU_ASSERT_EQUAL(ts_tm_push(&tm, 0x30, 2, 0, pay, 3), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_tm_push(&tm, 2, 0, 0, pay, 3), TS_ERR_ARG);
    /* fill: interball_fields (n x f64 payload; packet = 6 primary + 14 secondary + 2 structure
     * ID + n + 2 CRC bytes): floor(TS_TM_BUF_BYTES / packet) fit, the next is dropped and its
     * sequence number is consumed so ground sees the gap */
    const size_t big_len = ts_pus_tm_def(0x09, 1)->data_len;
    const int fit = (int)(TS_TM_BUF_BYTES / (6u + 14u + 2u + big_len + 2u));
    static uint8_t big[TS_TM_MAX_PAYLOAD];
    int accepted = 0;
    for (int i = 0; i <= fit; i++)
        accepted += ts_tm_push(&tm, 0x09, 1, i, big, big_len) == TS_OK;
    CU_ASSERT_EQUAL(accepted, fit);
    CU_ASSERT_EQUAL(tm.dropped, 1);
    CU_ASSERT_EQUAL(ts_tm_pop(&tm, pkt, 100, &len), TS_ERR_ARG); /* too small: kept */
    for (int i = 0; i < fit; i++) {
        CU_ASSERT_EQUAL(ts_tm_pop(&tm, pkt, sizeof pkt, &len), TS_OK);
        CU_ASSERT_EQUAL(ts_get_u16(&pkt[2]), 0xC000 | i); /* own APID 0x091: from 0 */
        CU_ASSERT_EQUAL(ts_get_u16(&pkt[0]), 0x0800 | 0x091);
    }
    CU_ASSERT_EQUAL(ts_tm_push(&tm, 0x09, 1, 0, big, big_len), TS_OK);
    CU_ASSERT_EQUAL(ts_tm_pop(&tm, pkt, sizeof pkt, &len), TS_OK);
    CU_ASSERT_EQUAL(ts_get_u16(&pkt[2]), 0xC000 | (fit + 1)); /* fit was the dropped one */
    /* wrap-around: many small packets through the ring keep their CRC; the APID 0x012
     * sequence count continues from 1 and wraps at 2^14 */
    for (int i = 0; i < 20000; i++) {
        pay[0] = (uint8_t)i;
        CU_ASSERT_EQUAL(ts_tm_push(&tm, 2, 0, i, pay, 4), TS_OK);
        CU_ASSERT_EQUAL(ts_tm_pop(&tm, pkt, sizeof pkt, &len), TS_OK);
        CU_ASSERT_EQUAL(ts_tm_check(pkt, len), TS_OK);
        CU_ASSERT_EQUAL(pkt[22], (uint8_t)i);
        CU_ASSERT_EQUAL(ts_get_u16(&pkt[2]) & 0x3FFF, (i + 1) % 16384);
    }
    CU_ASSERT_EQUAL(ts_tm_push(&tm, 1, 0, 0, big, 513), TS_ERR_ARG);
}

static void test_codec(void)
{
    uint8_t b[8];
    ts_put_f64(b, -1.5); /* IEEE 754: 0xBFF8000000000000 */
    CU_ASSERT_EQUAL(b[0], 0xBF);
    CU_ASSERT_EQUAL(b[1], 0xF8);
    TS_ASSERT_NEAR(ts_get_f64(b), -1.5, 0);
    ts_put_f32(b, 0.15625f); /* 0x3E200000 */
    CU_ASSERT_EQUAL(ts_get_u32(b), 0x3E200000u);
    ts_put_i64(b, -2);
    CU_ASSERT_EQUAL(ts_get_i64(b), -2);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"rate groups and time checks", test_rate_groups},
        {"modes and transition log", test_modes},
        {"time-tag queue rules", test_ttq_rules},
        {"time-tagged execution", test_timetag_execution},
        {"telemetry packets", test_tm_packets},
        {"payload codec", test_codec},
    };
    return TS_RUN_SUITE("exec", cases);
}
