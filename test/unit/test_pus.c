/* Packet layer (pus.h) and PUS services on the executive (pus_services.h). Expected header bytes
 * are written out by hand from CCSDS 133.0-B-2 / ECSS-E-ST-70-41C, not from the encoder. */
#include <math.h>
#include <string.h>
#include "topspin/app_interball.h"
#include "topspin/app_rosat.h"
#include "topspin/app_scd.h"
#include "topspin/codec.h"
#include "topspin/exec.h"
#include "topspin/pus_services.h"
#include "ts_test.h"

#define T0 INT64_C(820497600000000) /* 2026-01-01T00:00:00 TT */
#define FR INT64_C(100000)

static ts_exec_t g_ex;
static int g_mode_tc_data = -1;

static ts_status_t app_tc(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                          const uint8_t *data, size_t len)
{
    (void)ctx;
    (void)ex;
    (void)t_us;
    if (opcode != 0x0306 || len != 1) /* tos_set_mode: u8 */
        return TS_ERR_ARG;
    if (data[0] > 3)
        return TS_ERR_RANGE;
    g_mode_tc_data = data[0];
    return TS_OK;
}

typedef struct {
    int n;
    uint8_t service[64], subtype[64];
    uint16_t w[64][4];    /* first four 16-bit words of the source data */
    uint8_t data[64][24]; /* the source data's first bytes */
} reports_t;

static void drain_ex(ts_exec_t *ex, reports_t *r)
{
    uint8_t pkt[600];
    size_t len;
    memset(r, 0, sizeof *r);
    while (ts_tm_pop(&ex->tm, pkt, sizeof pkt, &len) == TS_OK) {
        ts_pus_tm_info_t in;
        CU_ASSERT_EQUAL_FATAL(ts_pus_tm_decode(pkt, len, &in), TS_OK);
        if (r->n >= 64)
            continue;
        r->service[r->n] = in.service;
        r->subtype[r->n] = in.subtype;
        for (size_t k = 0; k < 4 && 2 * k + 1 < in.data_len; k++)
            r->w[r->n][k] = ts_get_u16(&in.data[2 * k]);
        memcpy(r->data[r->n], in.data, in.data_len < 24 ? in.data_len : 24);
        r->n++;
    }
}

static void drain(reports_t *r)
{
    drain_ex(&g_ex, r);
}

static int find(const reports_t *r, uint8_t service, uint8_t subtype)
{
    for (int i = 0; i < r->n; i++)
        if (r->service[i] == service && r->subtype[i] == subtype)
            return i;
    return -1;
}

static void setup(void)
{
    CU_ASSERT_EQUAL_FATAL(ts_exec_init(&g_ex, FR, 3, 0), TS_OK);
    const ts_tc_handler_t h = {0x0300, 0x03FF, app_tc, NULL};
    CU_ASSERT_EQUAL_FATAL(ts_exec_add_tc_handler(&g_ex, &h), TS_OK);
    CU_ASSERT_EQUAL_FATAL(ts_exec_step(&g_ex, T0), TS_OK);
    reports_t r;
    drain(&r);
    g_mode_tc_data = -1;
}

static void test_cuc(void)
{
    uint8_t p[7];
    ts_pus_cuc_put(p, 0); /* J2000.0 TT = 1958-01-01 + 1325419167.816 s TAI */
    const uint8_t want[7] = {0x4F, 0x00, 0x4A, 0x9F, 0xD0, 0xE5, 0x60};
    CU_ASSERT_EQUAL(memcmp(p, want, 7), 0);
    /* every microsecond round-trips (fine resolution 2^-24 s < 1 us) */
    for (int64_t us = 0; us < 2000000; us += 7) {
        ts_pus_cuc_put(p, T0 + us);
        CU_ASSERT_EQUAL(ts_pus_cuc_get(p), T0 + us);
    }
}

static void test_tc_encode_layout(void)
{
    uint8_t d[1] = {2}, p[32];
    size_t n = ts_pus_tc_encode(p, sizeof p, 0x030, 5, 128, 6, 0x0042, d, 1);
    CU_ASSERT_EQUAL(n, 6 + 5 + 1 + 2);
    /* 0x1830: version 0, type 1 (TC), sec hdr 1, APID 0x030; 0xC005 standalone, count 5;
     * length 14 - 7 = 7; PUS version 2 + ack 0xF; service 128, subtype 6; source 0x0042 */
    const uint8_t want[12] = {0x18, 0x30, 0xC0, 0x05, 0x00, 0x07, 0x2F, 128, 6, 0x00, 0x42, 2};
    CU_ASSERT_EQUAL(memcmp(p, want, 12), 0);
    CU_ASSERT_EQUAL(ts_get_u16(&p[12]), ts_crc16_ccitt(0xFFFF, p, 12));
    CU_ASSERT_EQUAL(ts_pus_tc_encode(p, 13, 0x030, 5, 128, 6, 0, d, 1), 0u); /* no room */
}

/* A fresh executive accepts tos_set_mode(2) (APID 0x030, count 9, source 0), packet in p. */
static size_t accept_set_mode2(uint8_t *p, size_t cap, uint8_t *d)
{
    setup();
    d[0] = 2;
    const size_t n = ts_pus_tc_encode(p, cap, 0x030, 9, 128, 6, 0, d, 1);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_OK);
    CU_ASSERT_EQUAL(g_mode_tc_data, 2);
    return n;
}

static void test_mission_tc_verified(void)
{
    uint8_t d[1], p[32];
    size_t n = accept_set_mode2(p, sizeof p, d);
    reports_t r;
    drain(&r);
    /* acceptance, start, completion in this order, each with the request ID 0x1830 / 0xC009 */
    const int a = find(&r, 1, 1), s = find(&r, 1, 3), c = find(&r, 1, 7);
    CU_ASSERT(a >= 0 && s > a && c > s);
    CU_ASSERT_EQUAL(find(&r, 1, 8), -1);
    CU_ASSERT_EQUAL(r.w[c][0], 0x1830);
    CU_ASSERT_EQUAL(r.w[c][1], 0xC009);
    /* a refused value: ST[01,8] with the handler's code (TS_ERR_RANGE), nothing applied,
     * and the ST[05,2] event */
    d[0] = 9;
    n = ts_pus_tc_encode(p, sizeof p, 0x030, 10, 128, 6, 0, d, 1);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(g_mode_tc_data, 2);
    drain(&r);
    const int f = find(&r, 1, 8);
    CU_ASSERT(f >= 0);
    CU_ASSERT_EQUAL(r.w[f][1], 0xC00A);
    CU_ASSERT_EQUAL(r.w[f][2], TS_ERR_RANGE);
    CU_ASSERT_EQUAL(r.w[f][3], 0x0306);
    CU_ASSERT(find(&r, 5, 2) >= 0);
}

static void test_malformed_refused(void)
{
    setup();
    uint8_t d[1] = {1}, p[32];
    const size_t n = ts_pus_tc_encode(p, sizeof p, 0x030, 3, 128, 6, 0, d, 1);
    struct {
        int byte;
        uint8_t xor_mask;
        size_t len;
        uint16_t code;
    } cases[] = {
        {11, 0x01, n, TS_PUS_FAIL_CRC},      /* data bit flipped: CRC fails */
        {0, 0x00, n - 1, TS_PUS_FAIL_LENGTH} /* datagram shorter than its length field */
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        uint8_t q[32];
        memcpy(q, p, n);
        q[cases[k].byte] ^= cases[k].xor_mask;
        CU_ASSERT_NOT_EQUAL(ts_pus_tc_accept(&g_ex, q, cases[k].len), TS_OK);
        reports_t r;
        drain(&r);
        const int f = find(&r, 1, 2);
        CU_ASSERT(f >= 0);
        CU_ASSERT_EQUAL(r.w[f][2], cases[k].code);
        CU_ASSERT_EQUAL(find(&r, 1, 1), -1);
        CU_ASSERT_EQUAL(g_mode_tc_data, -1);
    }
    /* right CRC, wrong definition: unknown APID, unknown subtype, wrong data length */
    const struct {
        uint16_t apid;
        uint8_t sub;
        size_t dlen;
        uint16_t code;
    } defs[] = {{0x077, 6, 1, TS_PUS_FAIL_APID},
                {0x030, 99, 1, TS_PUS_FAIL_SERVICE},
                {0x030, 6, 2, TS_PUS_FAIL_DATA}};
    for (size_t k = 0; k < sizeof defs / sizeof defs[0]; k++) {
        uint8_t dd[2] = {1, 1};
        const size_t m =
            ts_pus_tc_encode(p, sizeof p, defs[k].apid, 4, 128, defs[k].sub, 0, dd, defs[k].dlen);
        CU_ASSERT_NOT_EQUAL(ts_pus_tc_accept(&g_ex, p, m), TS_OK);
        reports_t r;
        drain(&r);
        const int f = find(&r, 1, 2);
        CU_ASSERT(f >= 0);
        CU_ASSERT_EQUAL(r.w[f][2], defs[k].code);
        CU_ASSERT_EQUAL(g_mode_tc_data, -1);
    }
}

static void test_alive_and_hk(void)
{
    setup();
    uint8_t p[32];
    size_t n = ts_pus_tc_encode(p, sizeof p, 0x010, 1, 17, 1, 0, NULL, 0);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_OK);
    reports_t r;
    drain(&r);
    CU_ASSERT(find(&r, 17, 2) >= 0);
    CU_ASSERT(find(&r, 1, 7) >= 0);
    /* ST[03,6] SID 1: no executive housekeeping any more; ST[03,5]: back; ST[03,31]: interval */
    uint8_t sid[4] = {0, 1, 0, 0};
    n = ts_pus_tc_encode(p, sizeof p, 0x010, 2, 3, 6, 0, sid, 2);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_OK);
    for (int k = 1; k <= 20; k++)
        CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0 + k * FR), TS_OK);
    drain(&r);
    CU_ASSERT_EQUAL(find(&r, 3, 25), -1);
    n = ts_pus_tc_encode(p, sizeof p, 0x010, 3, 3, 5, 0, sid, 2);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_OK);
    sid[3] = 5; /* every 5 frames */
    n = ts_pus_tc_encode(p, sizeof p, 0x010, 4, 3, 31, 0, sid, 4);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_OK);
    int hk = 0;
    for (int k = 21; k <= 40; k++) {
        CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0 + k * FR), TS_OK);
        drain(&r);
        hk += find(&r, 3, 25) >= 0;
    }
    CU_ASSERT_EQUAL(hk, 4);
    sid[3] = 0; /* interval 0: out of range 1..600, refused */
    n = ts_pus_tc_encode(p, sizeof p, 0x010, 5, 3, 31, 0, sid, 4);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(g_ex.hk_divisor, 5);
}

static void test_schedule(void)
{
    setup();
    uint8_t inner[32], outer[64], d[1] = {3};
    const size_t ni = ts_pus_tc_encode(inner, sizeof inner, 0x030, 77, 128, 6, 0, d, 1);
    uint8_t act[7 + 32];
    ts_pus_cuc_put(act, T0 + 5 * FR);
    memcpy(&act[7], inner, ni);
    size_t n = ts_pus_tc_encode(outer, sizeof outer, 0x010, 1, 11, 4, 0, act, 7 + ni);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, outer, n), TS_OK);
    CU_ASSERT_EQUAL(g_ex.ttq.count, 1);
    reports_t r;
    drain(&r);
    /* ST[11,2] holds it past its time, ST[11,1] releases it, verified as the inner packet */
    n = ts_pus_tc_encode(outer, sizeof outer, 0x010, 2, 11, 2, 0, NULL, 0);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, outer, n), TS_OK);
    for (int k = 1; k <= 6; k++)
        CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0 + k * FR), TS_OK);
    CU_ASSERT_EQUAL(g_mode_tc_data, -1);
    n = ts_pus_tc_encode(outer, sizeof outer, 0x010, 3, 11, 1, 0, NULL, 0);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, outer, n), TS_OK);
    drain(&r);
    CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0 + 7 * FR), TS_OK);
    CU_ASSERT_EQUAL(g_mode_tc_data, 3);
    drain(&r);
    const int c = find(&r, 1, 7);
    CU_ASSERT(c >= 0);
    CU_ASSERT_EQUAL(r.w[c][0], 0x1830);
    CU_ASSERT_EQUAL(r.w[c][1], 0xC000 | 77);
    /* an embedded packet with a bad CRC is refused at insertion: ST[01,8], queue unchanged */
    act[7 + ni - 1] ^= 0xFF;
    n = ts_pus_tc_encode(outer, sizeof outer, 0x010, 4, 11, 4, 0, act, 7 + ni);
    CU_ASSERT_NOT_EQUAL(ts_pus_tc_accept(&g_ex, outer, n), TS_OK);
    CU_ASSERT_EQUAL(g_ex.ttq.count, 0);
}

/* Queue a time-tagged tos_set_mode in a TC packet of sequence count seq, released at t_us. */
static void sched_insert_at(uint16_t seq, ts_time_us_t t_us, uint8_t mode)
{
    uint8_t inner[32], outer[64], act[7 + 32];
    const size_t ni = ts_pus_tc_encode(inner, sizeof inner, 0x030, seq, 128, 6, 0, &mode, 1);
    ts_pus_cuc_put(act, t_us);
    memcpy(&act[7], inner, ni);
    const size_t n = ts_pus_tc_encode(outer, sizeof outer, 0x010, seq, 11, 4, 0, act, 7 + ni);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, outer, n), TS_OK);
}

/* Send a standard-service TC to ex; returns the ST[01,8] failure code (0: completed). */
static uint16_t std_tc(ts_exec_t *ex, uint8_t service, uint8_t subtype, const uint8_t *d,
                       size_t len, reports_t *r)
{
    static uint16_t seq = 900; /* the ground's count: a new one per request (same = repeat) */
    uint8_t p[TS_PUS_TC_MAX_BYTES];
    const size_t n = ts_pus_tc_encode(p, sizeof p, 0x010, seq++, service, subtype, 0, d, len);
    CU_ASSERT_FATAL(n > 0u);
    const ts_status_t st = ts_pus_tc_accept(ex, p, n);
    drain_ex(ex, r);
    const int f = find(r, 1, 8);
    CU_ASSERT_EQUAL(st == TS_OK, f < 0);
    CU_ASSERT_EQUAL(st == TS_OK, find(r, 1, 7) >= 0);
    return f < 0 ? 0u : r->w[f][2];
}

static void test_schedule_list_delete(void)
{
    setup();
    /* inserted out of order: the list comes in release order */
    sched_insert_at(78, T0 + 30 * FR, 2);
    sched_insert_at(77, T0 + 20 * FR, 1);
    sched_insert_at(79, T0 + 40 * FR, 3);
    reports_t r;
    drain(&r);
    CU_ASSERT_EQUAL(std_tc(&g_ex, 11, 16, NULL, 0, &r), 0u);
    const uint16_t want_seq[3] = {0xC000 | 77, 0xC000 | 78, 0xC000 | 79};
    int k = 0;
    for (int i = 0; i < r.n; i++) {
        if (r.service[i] != 11 || r.subtype[i] != 10)
            continue;
        const uint8_t *d = r.data[i];
        CU_ASSERT_EQUAL(d[0], 1);                                      /* N */
        CU_ASSERT_EQUAL(ts_get_i64(&d[1]), T0 + (20 + 10 * k) * FR);   /* release time */
        CU_ASSERT_EQUAL(ts_get_u16(&d[9]), 0x1830);                    /* request packet ID */
        CU_ASSERT_EQUAL(ts_get_u16(&d[11]), k < 3 ? want_seq[k] : 0u); /* sequence control */
        CU_ASSERT_EQUAL(d[13], 128);
        CU_ASSERT_EQUAL(d[14], 6);
        CU_ASSERT_EQUAL(d[15], 1);
        k++;
    }
    CU_ASSERT_EQUAL(k, 3);
    /* delete the middle one by request ID */
    uint8_t del[1 + 3 * 4] = {1, 0x18, 0x30, 0xC0, 78};
    CU_ASSERT_EQUAL(std_tc(&g_ex, 11, 5, del, 5, &r), 0u);
    CU_ASSERT_EQUAL(g_ex.ttq.count, 2);
    CU_ASSERT_EQUAL(g_ex.ttq.items[0].t_us, T0 + 20 * FR);
    CU_ASSERT_EQUAL(g_ex.ttq.items[1].t_us, T0 + 40 * FR);
    /* refused as a whole: an ID not queued (78 is gone), even with a queued one beside it */
    const uint8_t two[9] = {2, 0x18, 0x30, 0xC0, 77, 0x18, 0x30, 0xC0, 78};
    CU_ASSERT_EQUAL(std_tc(&g_ex, 11, 5, two, 9, &r), TS_PUS_FAIL_SCHED_ID);
    CU_ASSERT_EQUAL(g_ex.ttq.count, 2);
    const uint8_t other_apid[5] = {1, 0x18, 0x40, 0xC0, 77}; /* same count, another APID */
    CU_ASSERT_EQUAL(std_tc(&g_ex, 11, 5, other_apid, 5, &r), TS_PUS_FAIL_SCHED_ID);
    const uint8_t zero[5] = {0, 0x18, 0x30, 0xC0, 77};
    CU_ASSERT_EQUAL(std_tc(&g_ex, 11, 5, zero, 5, &r), TS_PUS_FAIL_COUNT);
    CU_ASSERT_EQUAL(std_tc(&g_ex, 11, 5, two, 5, &r), TS_PUS_FAIL_COUNT); /* N = 2, one entry */
    CU_ASSERT_EQUAL(g_ex.ttq.count, 2);
    /* the rest still runs at its time: 77 (mode 1) at frame 20, 79 (mode 3) at frame 40 */
    for (int f = 1; f <= 40; f++) {
        CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0 + f * FR), TS_OK);
        if (f == 30)
            CU_ASSERT_EQUAL(g_mode_tc_data, 1); /* 78 (mode 2) did not run */
    }
    CU_ASSERT_EQUAL(g_mode_tc_data, 3);
    CU_ASSERT_EQUAL(std_tc(&g_ex, 11, 16, NULL, 0, &r), 0u);
    CU_ASSERT_EQUAL(find(&r, 11, 10), -1); /* empty queue: no report */
}

/* The same TC packet again (request ID and source ID) is refused at acceptance with 0x0107 and
 * not run twice; another source ID or the next sequence count is a new request. */
static void test_duplicate_refused(void)
{
    uint8_t d[1], p[32];
    size_t n = accept_set_mode2(p, sizeof p, d);
    reports_t r;
    drain(&r);
    g_mode_tc_data = -1;
    CU_ASSERT_NOT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_OK);
    CU_ASSERT_EQUAL(g_mode_tc_data, -1); /* not run again */
    drain(&r);
    const int f = find(&r, 1, 2);
    CU_ASSERT(f >= 0 && find(&r, 1, 1) < 0 && find(&r, 1, 7) < 0);
    CU_ASSERT(f >= 0 && r.w[f][0] == 0x1830 && r.w[f][1] == 0xC009 &&
              r.w[f][2] == TS_PUS_FAIL_DUPLICATE);
    n = ts_pus_tc_encode(p, sizeof p, 0x030, 9, 128, 6, 7, d, 1); /* another source */
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_OK);
    CU_ASSERT_EQUAL(g_mode_tc_data, 2);
    g_mode_tc_data = -1;
    n = ts_pus_tc_encode(p, sizeof p, 0x030, 10, 128, 6, 7, d, 1); /* the next count */
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_OK);
    CU_ASSERT_EQUAL(g_mode_tc_data, 2);
}

/* [11,17] -> one [11,13] per queued activity in release order: N = 1, release time CUC 4+3,
 * request ID; nothing when the queue is empty. */
static void test_schedule_summary(void)
{
    setup();
    sched_insert_at(78, T0 + 30 * FR, 2);
    sched_insert_at(77, T0 + 20 * FR, 1);
    reports_t r;
    drain(&r);
    CU_ASSERT_EQUAL(std_tc(&g_ex, 11, 17, NULL, 0, &r), 0u);
    int k = 0;
    for (int i = 0; i < r.n; i++) {
        if (r.service[i] != 11 || r.subtype[i] != 13)
            continue;
        const uint8_t *d = r.data[i];
        CU_ASSERT_EQUAL(d[0], 1);
        CU_ASSERT_EQUAL(ts_pus_cuc_get(&d[1]), T0 + (20 + 10 * k) * FR);
        CU_ASSERT_EQUAL(ts_get_u16(&d[8]), 0x1830);
        CU_ASSERT_EQUAL(ts_get_u16(&d[10]), k == 0 ? 0xC000 | 77 : 0xC000 | 78);
        k++;
    }
    CU_ASSERT_EQUAL(k, 2);
    CU_ASSERT_EQUAL(find(&r, 11, 10), -1);                  /* the summary, not the detail report */
    CU_ASSERT_EQUAL(std_tc(&g_ex, 11, 3, NULL, 0, &r), 0u); /* reset: empty */
    CU_ASSERT_EQUAL(std_tc(&g_ex, 11, 17, NULL, 0, &r), 0u);
    CU_ASSERT_EQUAL(find(&r, 11, 13), -1);
}

/* A [20,1] report request or [20,3] set of (id, value) pairs. */
static size_t param_tc(uint8_t *d, uint8_t n, const uint16_t *ids, const double *values)
{
    size_t k = 0;
    d[k++] = n;
    for (uint8_t i = 0; i < n; i++) {
        k += ts_put_u16(&d[k], ids[i]);
        if (values)
            k += ts_put_f64(&d[k], values[i]);
    }
    return k;
}

/* [20,3] of one parameter, its value in the parameter's wire type (f64 for an unknown ID). */
static uint16_t param_set1(ts_exec_t *ex, uint16_t id, double v)
{
    uint8_t d[16];
    reports_t r;
    size_t n = param_tc(d, 1, &id, &v);
    for (size_t i = 0; i < TS_PUS_N_PARAMS; i++)
        if (ts_pus_param_defs[i].id == id && ts_pus_param_defs[i].wire == TS_PUS_PARAM_WIRE_U8) {
            d[3] = (uint8_t)v;
            n = 4;
        }
    return std_tc(ex, 20, 3, d, n, &r);
}

/* Application `name` initialised in mem at T0 with its fields report attached: its executive. */
static ts_exec_t *attached_app(const char *name, uint64_t *mem, size_t cap)
{
    const ts_app_ops_t *o = ts_app_find(name);
    CU_ASSERT_FATAL(o != NULL && o->mem_bytes <= cap);
    CU_ASSERT_EQUAL_FATAL(o->init(mem, T0, NULL, 0), TS_OK);
    ts_exec_t *ex = o->exec(mem);
    CU_ASSERT_EQUAL_FATAL(ts_pus_app_attach(ex, o, mem), TS_OK);
    return ex;
}

static void test_parameters(void)
{
    static uint64_t mem[(1u << 18) / 8];
    ts_exec_t *ex = attached_app("interball", mem, sizeof mem);
    ts_interball_app_t *a = (ts_interball_app_t *)(void *)mem;
    reports_t r;
    /* report two: one [20,2] each, N = 1, the values of the configuration members */
    const uint16_t ids[2] = {1, 4};
    uint8_t d[64];
    size_t n = param_tc(d, 2, ids, NULL);
    CU_ASSERT_EQUAL(std_tc(ex, 20, 1, d, n, &r), 0u);
    int k = 0;
    for (int i = 0; i < r.n; i++) {
        if (r.service[i] != 20 || r.subtype[i] != 2)
            continue;
        CU_ASSERT_EQUAL(r.data[i][0], 1);
        CU_ASSERT_EQUAL(ts_get_u16(&r.data[i][1]), k < 2 ? ids[k] : 0u);
        const double want = k == 0 ? a->cfg.c_ratio : a->cfg.max_resid_rad / TS_DEG2RAD;
        CU_ASSERT_EQUAL(ts_get_f64(&r.data[i][3]), want);
        k++;
    }
    CU_ASSERT_EQUAL(k, 2);
    CU_ASSERT_EQUAL(a->cfg.c_ratio, 0.2); /* the module default (tos.c) */
    /* set: in the member, in its stored unit (deg -> rad) */
    CU_ASSERT_EQUAL(param_set1(ex, 1, 0.5), 0u);
    CU_ASSERT_EQUAL(a->cfg.c_ratio, 0.5);
    CU_ASSERT_EQUAL(param_set1(ex, 4, 3.0), 0u);
    CU_ASSERT_DOUBLE_EQUAL(a->cfg.max_resid_rad, 0.05235987755982989, 1e-17); /* 3 deg */
    /* refused, with the reason, nothing changed: range, NaN, another application's, unknown */
    CU_ASSERT_EQUAL(param_set1(ex, 1, 2.000001), TS_PUS_FAIL_PARAM_RANGE);
    CU_ASSERT_EQUAL(param_set1(ex, 1, 1e-7), TS_PUS_FAIL_PARAM_RANGE);
    CU_ASSERT_EQUAL(param_set1(ex, 1, NAN), TS_PUS_FAIL_PARAM_RANGE);
    CU_ASSERT_EQUAL(param_set1(ex, 1, INFINITY), TS_PUS_FAIL_PARAM_RANGE);
    CU_ASSERT_EQUAL(param_set1(ex, 20, 0.5), TS_PUS_FAIL_PARAM_ID); /* an SCD parameter */
    CU_ASSERT_EQUAL(param_set1(ex, 999, 0.5), TS_PUS_FAIL_PARAM_ID);
    CU_ASSERT_EQUAL(a->cfg.c_ratio, 0.5);
    /* two entries, the second out of range: the first is not applied either */
    const uint16_t two[2] = {1, 6};
    const double vals[2] = {0.7, 100.5};
    n = param_tc(d, 2, two, vals);
    CU_ASSERT_EQUAL(std_tc(ex, 20, 3, d, n, &r), TS_PUS_FAIL_PARAM_RANGE);
    CU_ASSERT_EQUAL(a->cfg.c_ratio, 0.5);
    /* N disagrees with the data: refused */
    n = param_tc(d, 2, two, vals);
    d[0] = 3;
    CU_ASSERT_EQUAL(std_tc(ex, 20, 3, d, n, &r), TS_PUS_FAIL_COUNT);
    d[0] = 0; /* N = 0 with one ID after it */
    CU_ASSERT_EQUAL(std_tc(ex, 20, 1, d, 3, &r), TS_PUS_FAIL_COUNT);
    const uint16_t bad[2] = {1, 999};
    n = param_tc(d, 2, bad, NULL);
    CU_ASSERT_EQUAL(std_tc(ex, 20, 1, d, n, &r), TS_PUS_FAIL_PARAM_ID);
    CU_ASSERT_EQUAL(find(&r, 20, 2), -1); /* nothing reported */
    /* the ranges lie inside the module's own check: every parameter at its min, then max */
    for (int end = 0; end < 2; end++) {
        for (size_t i = 0; i < TS_PUS_N_PARAMS; i++) {
            const ts_pus_param_def_t *p = &ts_pus_param_defs[i];
            if (strcmp(p->app, "interball") == 0)
                CU_ASSERT_EQUAL(param_set1(ex, p->id, end ? p->max : p->min), 0u);
        }
        CU_ASSERT_EQUAL(ts_tos_config_check(&a->cfg), TS_OK);
    }
    /* and the application keeps running on them */
    for (int f = 1; f <= 20; f++)
        CU_ASSERT_EQUAL(ts_app_find("interball")->step(mem, T0 + f * FR), TS_OK);
}

/* ROSAT and SCD: their parameters, in their members; the other application's are unknown. */
static void test_parameters_rosat_scd(void)
{
    static uint64_t mem[(1u << 18) / 8];
    ts_exec_t *ex = attached_app("rosat", mem, sizeof mem);
    ts_rosat_app_t *a = (ts_rosat_app_t *)(void *)mem;
    CU_ASSERT_EQUAL(param_set1(ex, 41, 2.5), 0u);
    CU_ASSERT_EQUAL(a->ctrl_cfg.kp_Nm_per_rad, 2.5);
    CU_ASSERT_EQUAL(param_set1(ex, 40, 11.46), TS_PUS_FAIL_PARAM_RANGE); /* > 0.2 rad */
    CU_ASSERT_EQUAL(param_set1(ex, 1, 0.5), TS_PUS_FAIL_PARAM_ID);
    double v = 0;
    CU_ASSERT_EQUAL(ts_pus_param_get(ex, 42, &v), TS_OK);
    CU_ASSERT_EQUAL(v, a->ctrl_cfg.kd_Nms_per_rad);
    ex = attached_app("scd", mem, sizeof mem);
    ts_scd_app_t *s = (ts_scd_app_t *)(void *)mem;
    CU_ASSERT_EQUAL(param_set1(ex, 22, 20.0), 0u);
    CU_ASSERT_EQUAL(s->mnv_cfg.m_c_Am2, 20.0);
    CU_ASSERT_EQUAL(param_set1(ex, 20, 0.99), 0u);
    CU_ASSERT_EQUAL(s->gyro_cfg.min_perp_ratio, 0.99);
    CU_ASSERT_EQUAL(param_set1(ex, 20, 1.0), TS_PUS_FAIL_PARAM_RANGE); /* gyro check: < 1 */
    CU_ASSERT_EQUAL(param_set1(ex, 41, 1.0), TS_PUS_FAIL_PARAM_ID);
    /* no application attached (bare executive): no parameters */
    setup();
    CU_ASSERT_EQUAL(param_set1(&g_ex, 1, 0.5), TS_PUS_FAIL_PARAM_ID);
}

/* ST[20] beyond f64: enum (u32 member), bool, u8 integer (u32 member); u8 on the wire, the
 * range enforced, mixed entries in one [20,3], the report's u8 value. */
static void test_parameters_typed(void)
{
    static uint64_t mem[(1u << 18) / 8];
    ts_exec_t *ex = attached_app("interball", mem, sizeof mem);
    ts_interball_app_t *a = (ts_interball_app_t *)(void *)mem;
    reports_t r;
    CU_ASSERT_EQUAL(a->cfg.harmonics, 0u);
    CU_ASSERT(a->use_codes);
    /* tos.harmonics (8) = 3, tos.c_ratio (1) = 0.3, tos.use_codes (9) = 0 in one request */
    const uint8_t mixed[] = {3,    0,    8,    3,    0,    1, 0x3F, 0xD3, 0x33,
                             0x33, 0x33, 0x33, 0x33, 0x33, 0, 9,    0};
    CU_ASSERT_EQUAL(std_tc(ex, 20, 3, mixed, sizeof mixed, &r), 0u);
    CU_ASSERT_EQUAL(a->cfg.harmonics, 3u);
    CU_ASSERT_EQUAL(a->cfg.c_ratio, 0.3);
    CU_ASSERT(!a->use_codes);
    CU_ASSERT_EQUAL(ts_tos_config_check(&a->cfg), TS_OK);
    /* out of range: harmonics 4, use_codes 2; nothing set, the first entry neither */
    const uint8_t bad[] = {2, 0, 8, 1, 0, 9, 2};
    CU_ASSERT_EQUAL(std_tc(ex, 20, 3, bad, sizeof bad, &r), TS_PUS_FAIL_PARAM_RANGE);
    const uint8_t bad2[] = {1, 0, 8, 4};
    CU_ASSERT_EQUAL(std_tc(ex, 20, 3, bad2, sizeof bad2, &r), TS_PUS_FAIL_PARAM_RANGE);
    CU_ASSERT_EQUAL(a->cfg.harmonics, 3u);
    CU_ASSERT(!a->use_codes);
    /* an f64-sized value for a u8 parameter: not one whole entry */
    const uint8_t wide[] = {1, 0, 8, 0x3F, 0xF0, 0, 0, 0, 0, 0, 0};
    CU_ASSERT_EQUAL(std_tc(ex, 20, 3, wide, sizeof wide, &r), TS_PUS_FAIL_COUNT);
    CU_ASSERT_EQUAL(a->cfg.harmonics, 3u);
    /* report: [20,2] with a u8 value (4 bytes of data) */
    const uint8_t rep[] = {2, 0, 8, 0, 9};
    CU_ASSERT_EQUAL(std_tc(ex, 20, 1, rep, sizeof rep, &r), 0u);
    int k = 0;
    for (int i = 0; i < r.n; i++)
        if (r.service[i] == 20 && r.subtype[i] == 2) {
            CU_ASSERT_EQUAL(r.data[i][0], 1);
            CU_ASSERT_EQUAL(ts_get_u16(&r.data[i][1]), k == 0 ? 8u : 9u);
            CU_ASSERT_EQUAL(r.data[i][3], k == 0 ? 3u : 0u);
            k++;
        }
    CU_ASSERT_EQUAL(k, 2);
    for (int f = 1; f <= 20; f++) /* runs on them */
        CU_ASSERT_EQUAL(ts_app_find("interball")->step(mem, T0 + f * FR), TS_OK);
    /* ROSAT: refs.field_degree (46, u8 into an unsigned member), a bool */
    ex = attached_app("rosat", mem, sizeof mem);
    ts_rosat_app_t *ra = (ts_rosat_app_t *)(void *)mem;
    CU_ASSERT_EQUAL(param_set1(ex, 46, 6), 0u);
    CU_ASSERT_EQUAL(ra->cfg.field_degree, 6u);
    CU_ASSERT_EQUAL(param_set1(ex, 46, 14), TS_PUS_FAIL_PARAM_RANGE); /* TS_IGRF_NMAX 13 */
    CU_ASSERT_EQUAL(ra->cfg.field_degree, 6u);
    const bool inh = ra->ctrl_cfg.inhibit_in_shadow;
    CU_ASSERT_EQUAL(param_set1(ex, 44, inh ? 0 : 1), 0u);
    CU_ASSERT_EQUAL(ra->ctrl_cfg.inhibit_in_shadow, !inh);
    double v = -1;
    CU_ASSERT_EQUAL(ts_pus_param_get(ex, 44, &v), TS_OK);
    CU_ASSERT_EQUAL(v, inh ? 0.0 : 1.0);
    CU_ASSERT_EQUAL(param_set1(ex, 8, 1), TS_PUS_FAIL_PARAM_ID); /* INTERBALL's */
}

/* Every application housekeeping definition of packets.yaml matches the application's own field
 * names (ts_pus_app_attach compares them), and the report carries the field values. */
static void test_app_fields_match(void)
{
    static uint64_t mem[(1u << 18) / 8];
    for (size_t i = 0; i < TS_PUS_N_APP_HK; i++) {
        const ts_pus_app_hk_t *d = &ts_pus_app_hks[i];
        const ts_app_ops_t *ops = ts_app_find(d->app);
        CU_ASSERT_PTR_NOT_NULL_FATAL(ops);
        CU_ASSERT_FATAL(ops->mem_bytes <= sizeof mem);
        CU_ASSERT_EQUAL_FATAL(ops->init(mem, T0, NULL, 0), TS_OK);
        ts_exec_t *ex = ops->exec(mem);
        CU_ASSERT_EQUAL(ts_pus_app_attach(ex, ops, mem), TS_OK);
        CU_ASSERT_EQUAL(ex->app_hk, d);
    }
    const ts_app_ops_t *ib = ts_app_find("interball");
    CU_ASSERT_EQUAL_FATAL(ib->init(mem, T0, NULL, 0), TS_OK);
    ts_exec_t *ex = ib->exec(mem);
    CU_ASSERT_EQUAL(ts_pus_app_attach(ex, ib, mem), TS_OK);
    ts_app_ops_t renamed = *ib; /* interball's fields under the name of another definition */
    renamed.name = "scd";
    CU_ASSERT_EQUAL(ts_pus_app_attach(ex, &renamed, mem), TS_ERR_ARG);
    renamed.name = "no-such-app";
    CU_ASSERT_EQUAL(ts_pus_app_attach(ex, &renamed, mem), TS_ERR_ARG);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"CUC 4+3 time", test_cuc},
        {"TC packet layout", test_tc_encode_layout},
        {"mission TC: ST[01] acceptance, start, completion, failure", test_mission_tc_verified},
        {"malformed TC refused with ST[01,2], nothing applied", test_malformed_refused},
        {"ST[17] and ST[03] enable/disable/interval", test_alive_and_hk},
        {"ST[11] insert, disable/enable", test_schedule},
        {"application field lists = packets.yaml", test_app_fields_match},
        {"ST[11] list (detail report) and delete by request ID", test_schedule_list_delete},
        {"ST[20] report and set, ranges enforced, refusal codes", test_parameters},
        {"ST[20] ROSAT and SCD parameters", test_parameters_rosat_scd},
        {"ST[20] enum, bool and integer parameters", test_parameters_typed},
        {"duplicate TC packet refused (0x0107), not run twice", test_duplicate_refused},
        {"ST[11,17] summary report [11,13]", test_schedule_summary},
    };
    return TS_RUN_SUITE("pus", cases);
}
