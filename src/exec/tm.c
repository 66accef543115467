/* Telemetry packet FIFO (packet layout in exec.h). */
#include <string.h>
#include "topspin/codec.h"
#include "topspin/exec.h"

void ts_tm_init(ts_tm_buf_t *tm)
{
    memset(tm, 0, sizeof *tm);
}

static void ring_write(ts_tm_buf_t *tm, size_t pos, const uint8_t *src, size_t n)
{
    for (size_t i = 0; i < n; i++)
        tm->bytes[(pos + i) % TS_TM_BUF_BYTES] = src[i];
}

static void ring_read(const ts_tm_buf_t *tm, size_t pos, uint8_t *dst, size_t n)
{
    for (size_t i = 0; i < n; i++)
        dst[i] = tm->bytes[(pos + i) % TS_TM_BUF_BYTES];
}

ts_status_t ts_tm_push(ts_tm_buf_t *tm, uint8_t type, uint8_t subtype, ts_time_us_t t_us,
                       const void *payload, size_t len)
{
    if (!tm || (len > 0 && !payload) || len > TS_TM_MAX_PAYLOAD)
        return TS_ERR_ARG;
    uint8_t hdr[TS_TM_HEADER_BYTES];
    uint16_t seq = tm->seq++;
    size_t total = TS_TM_HEADER_BYTES + len + 2;
    if (tm->used + total > TS_TM_BUF_BYTES) {
        tm->dropped++;
        return TS_ERR_FULL;
    }
    hdr[0] = type;
    hdr[1] = subtype;
    ts_put_u16(&hdr[2], seq);
    ts_put_i64(&hdr[4], t_us);
    ts_put_u16(&hdr[12], (uint16_t)len);
    uint16_t crc = ts_crc16_ccitt(0xFFFF, hdr, sizeof hdr);
    crc = ts_crc16_ccitt(crc, payload, len);
    uint8_t crc_be[2];
    ts_put_u16(crc_be, crc);
    size_t tail = (tm->head + tm->used) % TS_TM_BUF_BYTES;
    ring_write(tm, tail, hdr, sizeof hdr);
    ring_write(tm, tail + sizeof hdr, (const uint8_t *)payload, len);
    ring_write(tm, tail + sizeof hdr + len, crc_be, 2);
    tm->used += total;
    tm->produced++;
    return TS_OK;
}

ts_status_t ts_tm_pop(ts_tm_buf_t *tm, uint8_t *out, size_t cap, size_t *len)
{
    if (!tm || !out || !len)
        return TS_ERR_ARG;
    if (tm->used == 0)
        return TS_ERR_EMPTY;
    uint8_t hdr[TS_TM_HEADER_BYTES];
    ring_read(tm, tm->head, hdr, sizeof hdr);
    size_t total = TS_TM_HEADER_BYTES + ts_get_u16(&hdr[12]) + 2;
    if (cap < total)
        return TS_ERR_ARG;
    ring_read(tm, tm->head, out, total);
    tm->head = (tm->head + total) % TS_TM_BUF_BYTES;
    tm->used -= total;
    *len = total;
    return TS_OK;
}

ts_status_t ts_tm_check(const uint8_t *pkt, size_t len)
{
    if (!pkt || len < TS_TM_HEADER_BYTES + 2)
        return TS_ERR_ARG;
    size_t n = ts_get_u16(&pkt[12]);
    if (len != TS_TM_HEADER_BYTES + n + 2)
        return TS_ERR_ARG;
    uint16_t crc = ts_crc16_ccitt(0xFFFF, pkt, TS_TM_HEADER_BYTES + n);
    return crc == ts_get_u16(&pkt[TS_TM_HEADER_BYTES + n]) ? TS_OK : TS_ERR_CRC;
}

void ts_tm_sink_feed(ts_tm_sink_t *sink, const uint8_t *pkt, size_t len)
{
    if (!sink || !pkt)
        return;
    sink->packets++;
    if (ts_tm_check(pkt, len) != TS_OK) {
        sink->bad++; /* a damaged header carries no trustworthy sequence count */
    } else {
        uint16_t seq = ts_get_u16(&pkt[2]);
        if (sink->started && seq != sink->next_seq)
            sink->seq_gaps++;
        sink->next_seq = (uint16_t)(seq + 1u);
        sink->started = true;
    }
    sink->crc32 = ts_crc32(sink->crc32, pkt, len);
}

void ts_tm_drain(ts_tm_buf_t *tm, ts_tm_sink_t *sink)
{
    uint8_t pkt[TS_TM_HEADER_BYTES + TS_TM_MAX_PAYLOAD + 2];
    size_t len;
    while (ts_tm_pop(tm, pkt, sizeof pkt, &len) == TS_OK)
        ts_tm_sink_feed(sink, pkt, len);
}
