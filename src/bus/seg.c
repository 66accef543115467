/* Segmentation of long messages into CAN frames and their reassembly.
 *
 * Frame layout (all segments): byte 0 message sequence number, byte 1 segment index, bytes 2..7
 * payload. Segment 0 carries u16 total length, u16 CRC-16/CCITT-FALSE of the message (both
 * little-endian) and the first 2 message bytes; segment i > 0 carries bytes 2 + 6 (i - 1) ...
 * Every segment is a full 8-byte frame, the last one zero padded. A message is identified by
 * (frame id, sequence number): reordering and duplicates are tolerated, a message is handed out
 * only complete and with a good CRC, and an incomplete one is dropped and counted when its slot is
 * reused or after the timeout. */
#include <string.h>
#include "topspin/bus.h"
#include "topspin/codec.h"

#define SEG_MAX_COUNT (1u + (TS_SEG_MAX_BYTES - TS_SEG_FIRST_BYTES + 5u) / 6u)

size_t ts_seg_count(size_t len)
{
    if (len == 0u || len > TS_SEG_MAX_BYTES) {
        return 0;
    }
    if (len <= TS_SEG_FIRST_BYTES) {
        return 1;
    }
    return 1u + (len - TS_SEG_FIRST_BYTES + TS_SEG_NEXT_BYTES - 1u) / TS_SEG_NEXT_BYTES;
}

static void seg_make(uint32_t id, uint8_t seq, const uint8_t *msg, size_t len, uint16_t crc,
                     size_t i, ts_can_frame_t *f)
{
    (void)memset(f, 0, sizeof *f);
    f->id = id;
    f->flags = TS_CAN_FLAG_EFF;
    f->data[0] = seq;
    f->data[1] = (uint8_t)i;
    if (i == 0u) {
        size_t n = len < TS_SEG_FIRST_BYTES ? len : TS_SEG_FIRST_BYTES;
        f->data[2] = (uint8_t)(len & 0xFFu);
        f->data[3] = (uint8_t)(len >> 8);
        f->data[4] = (uint8_t)(crc & 0xFFu);
        f->data[5] = (uint8_t)(crc >> 8);
        (void)memcpy(&f->data[6], msg, n);
    } else {
        size_t off = TS_SEG_FIRST_BYTES + (i - 1u) * TS_SEG_NEXT_BYTES;
        size_t n = len - off < TS_SEG_NEXT_BYTES ? len - off : TS_SEG_NEXT_BYTES;
        (void)memcpy(&f->data[2], &msg[off], n);
    }
    f->dlc = 8u; /* always full frames (zero padded): one fixed layout, as in topspin.dbc */
}

size_t ts_seg_split(uint32_t id, uint8_t seq, const uint8_t *msg, size_t len, ts_can_frame_t *out,
                    size_t max)
{
    size_t n = ts_seg_count(len);
    if (!msg || !out || n == 0u || n > max) {
        return 0;
    }
    uint16_t crc = ts_crc16_ccitt(0xFFFFu, msg, len);
    for (size_t i = 0; i < n; i++) {
        seg_make(id, seq, msg, len, crc, i, &out[i]);
    }
    return n;
}

void ts_seg_rx_init(ts_seg_rx_t *rx)
{
    if (rx != NULL) {
        (void)memset(rx, 0, sizeof *rx);
    }
}

static ts_seg_slot_t *slot_lookup(ts_seg_rx_t *rx, uint32_t id, uint8_t seq)
{
    for (unsigned i = 0; i < TS_SEG_SLOTS; i++) {
        ts_seg_slot_t *sl = &rx->slots[i];
        if (sl->used && sl->id == id && sl->seq == seq) {
            return sl;
        }
    }
    return NULL;
}

static ts_seg_slot_t *slot_open(ts_seg_rx_t *rx, uint32_t id, uint8_t seq, ts_time_us_t t_us)
{
    ts_seg_slot_t *fr = NULL, *oldest = NULL;
    for (unsigned i = 0; i < TS_SEG_SLOTS; i++) {
        ts_seg_slot_t *sl = &rx->slots[i];
        if (!sl->used && !fr) {
            fr = sl;
        }
        if (sl->used && (!oldest || sl->t_first_us < oldest->t_first_us)) {
            oldest = sl;
        }
    }
    if (!fr) { /* all busy: the oldest incomplete message is given up */
        fr = oldest;
        rx->dropped_incomplete++;
    }
    (void)memset(fr, 0, sizeof *fr - sizeof fr->buf);
    fr->used = true;
    fr->id = id;
    fr->seq = seq;
    fr->t_first_us = t_us;
    return fr;
}

static bool bit_get(const uint32_t *b, unsigned i)
{
    return (b[i / 32u] >> (i % 32u)) & 1u;
}

static void bit_set(uint32_t *b, unsigned i)
{
    b[i / 32u] |= UINT32_C(1) << (i % 32u);
}

/* Check a segment against what the slot knows (its expected count once segment 0 is in). */
static bool seg_fits(const ts_seg_slot_t *sl, unsigned idx, uint8_t dlc)
{
    return dlc == 8u && idx < SEG_MAX_COUNT && (!sl->have_first || idx < sl->n_segs);
}

static ts_status_t take_first(ts_seg_slot_t *sl, const ts_can_frame_t *f)
{
    size_t len = (size_t)f->data[2] | ((size_t)f->data[3] << 8);
    size_t n = ts_seg_count(len);
    size_t n0 = len < TS_SEG_FIRST_BYTES ? len : TS_SEG_FIRST_BYTES;
    if (n == 0u) {
        return TS_ERR_RANGE;
    }
    sl->len = (uint16_t)len;
    sl->crc = (uint16_t)(f->data[4] | (f->data[5] << 8));
    sl->n_segs = (uint16_t)n;
    sl->have_first = true;
    (void)memcpy(sl->buf, &f->data[6], n0);
    /* segments that arrived before segment 0 must agree with the now known size */
    for (unsigned i = 1; i < SEG_MAX_COUNT; i++) {
        if (bit_get(sl->got, i) && i >= n) {
            return TS_ERR_RANGE;
        }
    }
    return TS_OK;
}

/* Bytes of the message carried by segment idx > 0 (the slot's buffer is the full size, so a
 * segment that arrives before segment 0 is copied in full; the padding is never read). */
static size_t seg_bytes(const ts_seg_slot_t *sl, unsigned idx)
{
    size_t off = TS_SEG_FIRST_BYTES + (idx - 1u) * TS_SEG_NEXT_BYTES;
    if (!sl->have_first) {
        return off + TS_SEG_NEXT_BYTES <= TS_SEG_MAX_BYTES ? TS_SEG_NEXT_BYTES
                                                           : TS_SEG_MAX_BYTES - off;
    }
    return sl->len - off < TS_SEG_NEXT_BYTES ? sl->len - off : TS_SEG_NEXT_BYTES;
}

static void slot_free(ts_seg_slot_t *sl)
{
    sl->used = false;
}

/* Has message (id, seq) completed within the timeout (any time without one)? */
static bool done_recently(const ts_seg_rx_t *rx, const ts_seg_rx_config_t *c, uint32_t id,
                          uint8_t seq, ts_time_us_t t_us)
{
    for (unsigned i = 0; i < TS_SEG_DONE_IDS; i++) {
        const ts_seg_done_t *d = &rx->done[i];
        if (d->used && d->id == id && d->seq == seq) {
            return c->timeout_us <= 0 || ts_time_diff_us(t_us, d->t_us) <= c->timeout_us;
        }
    }
    return false;
}

/* Remember the completed message (id, seq): in the entry of its identifier, else a free one,
 * else the oldest. */
static void done_record(ts_seg_rx_t *rx, uint32_t id, uint8_t seq, ts_time_us_t t_us)
{
    ts_seg_done_t *same = NULL, *fr = NULL, *oldest = &rx->done[0];
    for (unsigned i = 0; i < TS_SEG_DONE_IDS; i++) {
        ts_seg_done_t *d = &rx->done[i];
        if (d->used && d->id == id && !same) {
            same = d;
        }
        if (!d->used && !fr) {
            fr = d;
        }
        if (d->used && d->t_us < oldest->t_us) {
            oldest = d;
        }
    }
    ts_seg_done_t *e = same ? same : (fr ? fr : oldest);
    e->used = true;
    e->id = id;
    e->seq = seq;
    e->t_us = t_us;
}

ts_status_t ts_seg_rx_feed(ts_seg_rx_t *rx, const ts_seg_rx_config_t *c, ts_time_us_t t_us,
                           const ts_can_frame_t *f, uint8_t *out, size_t cap, size_t *len)
{
    if (!rx || !c || !f || !out || !len || f->dlc > 8u) {
        return TS_ERR_ARG;
    }
    *len = 0;
    (void)ts_seg_rx_expire(rx, c, t_us);
    unsigned idx = f->data[1];
    if (f->dlc < 3u || idx >= SEG_MAX_COUNT) {
        rx->bad_segments++;
        return TS_ERR_RANGE;
    }
    ts_seg_slot_t *sl = slot_lookup(rx, f->id, f->data[0]);
    if (!sl && done_recently(rx, c, f->id, f->data[0], t_us)) {
        rx->duplicates++; /* a late copy of a segment of a message already handed out */
        return TS_OK;
    }
    if (!sl) {
        sl = slot_open(rx, f->id, f->data[0], t_us);
    }
    if (bit_get(sl->got, idx)) {
        rx->duplicates++;
        return TS_OK;
    }
    if (!seg_fits(sl, idx, f->dlc) || (idx == 0u && take_first(sl, f) != TS_OK)) {
        rx->bad_segments++;
        rx->dropped_incomplete++;
        slot_free(sl);
        return TS_ERR_RANGE;
    }
    if (idx > 0u) {
        (void)memcpy(&sl->buf[TS_SEG_FIRST_BYTES + (idx - 1u) * TS_SEG_NEXT_BYTES], &f->data[2],
                     seg_bytes(sl, idx));
    }
    bit_set(sl->got, idx);
    sl->n_got++;
    if (!sl->have_first || sl->n_got < sl->n_segs) {
        return TS_OK;
    }
    /* complete: check the CRC, then hand it out */
    slot_free(sl);
    done_record(rx, sl->id, sl->seq, t_us);
    if (ts_crc16_ccitt(0xFFFFu, sl->buf, sl->len) != sl->crc) {
        rx->crc_errors++;
        return TS_ERR_CRC;
    }
    if (sl->len > cap) {
        rx->dropped_incomplete++;
        return TS_ERR_FULL;
    }
    (void)memcpy(out, sl->buf, sl->len);
    *len = sl->len;
    rx->delivered++;
    return TS_OK;
}

uint32_t ts_seg_rx_expire(ts_seg_rx_t *rx, const ts_seg_rx_config_t *c, ts_time_us_t t_us)
{
    if (!rx || !c || c->timeout_us <= 0) {
        return 0;
    }
    uint32_t n = 0;
    for (unsigned i = 0; i < TS_SEG_SLOTS; i++) {
        ts_seg_slot_t *sl = &rx->slots[i];
        if (sl->used && ts_time_diff_us(t_us, sl->t_first_us) > c->timeout_us) {
            slot_free(sl);
            n++;
        }
    }
    rx->dropped_incomplete += n;
    return n;
}

uint32_t ts_seg_rx_drop_before(ts_seg_rx_t *rx, ts_time_us_t t_us)
{
    if (!rx) {
        return 0;
    }
    uint32_t n = 0;
    for (unsigned i = 0; i < TS_SEG_SLOTS; i++) {
        ts_seg_slot_t *sl = &rx->slots[i];
        if (sl->used && sl->t_first_us < t_us) {
            slot_free(sl);
            n++;
        }
    }
    rx->dropped_incomplete += n;
    return n;
}

size_t ts_seg_send(const ts_can_transport_t *tp, uint32_t id, uint8_t seq, const uint8_t *msg,
                   size_t len)
{
    size_t n = ts_seg_count(len);
    if (!tp || !tp->send || !msg || n == 0u) {
        return 0;
    }
    uint16_t crc = ts_crc16_ccitt(0xFFFFu, msg, len);
    size_t sent = 0;
    for (size_t i = 0; i < n; i++) {
        ts_can_frame_t f;
        seg_make(id, seq, msg, len, crc, i, &f);
        if (tp->send(tp->ctx, &f) == TS_OK) {
            sent++;
        }
    }
    return sent;
}
