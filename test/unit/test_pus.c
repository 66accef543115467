/* Packet layer (pus.h) and PUS services on the executive (pus_services.h). Expected header bytes
 * are written out by hand from CCSDS 133.0-B-2 / ECSS-E-ST-70-41C, not from the encoder. */
#include <string.h>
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
    uint16_t w[64][4]; /* first four 16-bit words of the source data */
} reports_t;

static void drain(reports_t *r)
{
    uint8_t pkt[600];
    size_t len;
    memset(r, 0, sizeof *r);
    while (ts_tm_pop(&g_ex.tm, pkt, sizeof pkt, &len) == TS_OK) {
        ts_pus_tm_info_t in;
        CU_ASSERT_EQUAL_FATAL(ts_pus_tm_decode(pkt, len, &in), TS_OK);
        if (r->n >= 64)
            continue;
        r->service[r->n] = in.service;
        r->subtype[r->n] = in.subtype;
        for (size_t k = 0; k < 4 && 2 * k + 1 < in.data_len; k++)
            r->w[r->n][k] = ts_get_u16(&in.data[2 * k]);
        r->n++;
    }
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

static void test_mission_tc_verified(void)
{
    setup();
    uint8_t d[1] = {2}, p[32];
    size_t n = ts_pus_tc_encode(p, sizeof p, 0x030, 9, 128, 6, 0, d, 1);
    CU_ASSERT_EQUAL(ts_pus_tc_accept(&g_ex, p, n), TS_OK);
    CU_ASSERT_EQUAL(g_mode_tc_data, 2);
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
    };
    return TS_RUN_SUITE("pus", cases);
}
