/* Telemetry packet FIFO of CCSDS / PUS-C packets (layout in pus.h, rules in exec.h). */
#include <string.h>
#include "topspin/codec.h"
#include "topspin/exec.h"

_Static_assert(TS_PUS_N_TM_APIDS <= 32u, "ts_tm_sink_t.apid_seen has one bit per APID");

_Static_assert(TS_PUS_N_TM_DEFS <= 32u, "ts_tm_buf_t.disabled has one bit per definition");

void ts_tm_init(ts_tm_buf_t *tm)
{
    (void)memset(tm, 0, sizeof *tm);
}

static void ring_write(ts_tm_buf_t *tm, size_t pos, const uint8_t *src, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        tm->bytes[(pos + i) % TS_TM_BUF_BYTES] = src[i];
    }
}

static void ring_read(const ts_tm_buf_t *tm, size_t pos, uint8_t *dst, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        dst[i] = tm->bytes[(pos + i) % TS_TM_BUF_BYTES];
    }
}

ts_status_t ts_tm_push(ts_tm_buf_t *tm, uint8_t type, uint8_t subtype, ts_time_us_t t_us,
                       const void *payload, size_t len)
{
    if (!tm || (len > 0u && !payload) || len > TS_TM_MAX_PAYLOAD) {
        return TS_ERR_ARG;
    }
    const ts_pus_tm_def_t *def = ts_pus_tm_def(type, subtype);
    if (!def || def->data_len != len) {
        return TS_ERR_ARG;
    }
    const size_t k = (size_t)(def - ts_pus_tm_defs);
    if ((tm->disabled & (UINT32_C(1) << k)) != 0u) {
        return TS_OK;
    }
    tm->seq++;
    const uint16_t seq = tm->apid_seq[def->apid_index];
    tm->apid_seq[def->apid_index] = (uint16_t)((seq + 1u) & TS_PUS_SEQ_MASK);
    const uint16_t count = tm->msg_count[k]++;
    uint8_t hdr[TS_TM_HEADER_BYTES];
    const size_t nh = ts_pus_tm_header(hdr, def, seq, count, t_us, len);
    const size_t total = nh + len + TS_PUS_CRC_BYTES;
    if (tm->used + total > TS_TM_BUF_BYTES) {
        tm->dropped++;
        return TS_ERR_FULL;
    }
    uint16_t crc = ts_crc16_ccitt(0xFFFF, hdr, nh);
    crc = ts_crc16_ccitt(crc, payload, len);
    uint8_t crc_be[2];
    (void)ts_put_u16(crc_be, crc);
    size_t tail = (tm->head + tm->used) % TS_TM_BUF_BYTES;
    ring_write(tm, tail, hdr, nh);
    ring_write(tm, tail + nh, (const uint8_t *)payload, len);
    ring_write(tm, tail + nh + len, crc_be, 2);
    tm->used += total;
    tm->produced++;
    return TS_OK;
}

ts_status_t ts_tm_pop(ts_tm_buf_t *tm, uint8_t *out, size_t cap, size_t *len)
{
    if (!tm || !out || !len) {
        return TS_ERR_ARG;
    }
    if (tm->used == 0u) {
        return TS_ERR_EMPTY;
    }
    uint8_t hdr[TS_PUS_PRIMARY_BYTES];
    ring_read(tm, tm->head, hdr, sizeof hdr);
    size_t total = ts_pus_packet_len(hdr);
    if (cap < total) {
        return TS_ERR_ARG;
    }
    ring_read(tm, tm->head, out, total);
    tm->head = (tm->head + total) % TS_TM_BUF_BYTES;
    tm->used -= total;
    *len = total;
    return TS_OK;
}

ts_status_t ts_tm_check(const uint8_t *pkt, size_t len)
{
    ts_pus_tm_info_t info;
    const ts_status_t st = ts_pus_tm_decode(pkt, len, &info);
    return st == TS_ERR_CRC ? TS_ERR_CRC : (st == TS_OK ? TS_OK : TS_ERR_ARG);
}

bool ts_tm_is(const uint8_t *pkt, size_t len, uint8_t type, uint8_t subtype)
{
    ts_pus_tm_info_t info;
    return ts_pus_tm_decode(pkt, len, &info) == TS_OK && info.def && info.def->type == type &&
           info.def->subtype == subtype;
}

void ts_tm_sink_feed(ts_tm_sink_t *sink, const uint8_t *pkt, size_t len)
{
    if (!sink || !pkt) {
        return;
    }
    sink->packets++;
    sink->crc32 = ts_crc32(sink->crc32, pkt, len);
    ts_pus_tm_info_t info;
    if (ts_pus_tm_decode(pkt, len, &info) != TS_OK) {
        sink->bad++; /* a damaged header carries no trustworthy sequence count */
        return;
    }
    if (!info.def) {
        return;
    }
    const unsigned k = info.def->apid_index;
    const uint32_t bit = UINT32_C(1) << k;
    if ((sink->apid_seen & bit) && info.seq != sink->next_seq[k]) {
        sink->seq_gaps++;
    }
    sink->next_seq[k] = (uint16_t)((info.seq + 1u) & TS_PUS_SEQ_MASK);
    sink->apid_seen |= bit;
}

void ts_tm_drain(ts_tm_buf_t *tm, ts_tm_sink_t *sink)
{
    uint8_t pkt[TS_TM_HEADER_BYTES + TS_TM_MAX_PAYLOAD + 2];
    size_t len;
    while (ts_tm_pop(tm, pkt, sizeof pkt, &len) == TS_OK) {
        ts_tm_sink_feed(sink, pkt, len);
    }
}
