/* Spin-axis manoeuvre executor: time-tagged axial-coil segments (polarity, activation, duration)
 * computed on ground with the switching function of Carrara & Guedes eqs 3-7. */
#include <string.h>
#include "topspin/codec.h"
#include "topspin/spincoil.h"

void ts_spincoil_mnv_reset(ts_spincoil_mnv_state_t *s)
{
    (void)memset(s, 0, sizeof *s);
}

ts_status_t ts_spincoil_mnv_init(ts_spincoil_mnv_state_t *s, const ts_spincoil_mnv_config_t *c)
{
    if (!s || !c || !(c->m_c_Am2 > 0.0) || c->max_segment_us <= 0) {
        return TS_ERR_ARG;
    }
    ts_spincoil_mnv_reset(s);
    return TS_OK;
}

static bool entry_ok(const ts_spincoil_mnv_config_t *c, const ts_spincoil_mnv_entry_t *e)
{
    return e->polarity >= -1 && e->polarity <= 1 && e->duration_s > 0u &&
           (ts_time_us_t)e->duration_s * TS_US_PER_S <= c->max_segment_us;
}

/* Begin entry s->next at t_us. */
static void start_entry(ts_spincoil_mnv_state_t *s, ts_time_us_t t_us)
{
    const ts_spincoil_mnv_entry_t *e = &s->block[s->next++];
    s->active = true;
    s->polarity = e->polarity;
    s->t_end_us = t_us + (ts_time_us_t)e->duration_s * TS_US_PER_S;
    s->segments_started++;
}

static ts_status_t mnv_block(ts_spincoil_mnv_state_t *s, const ts_spincoil_mnv_config_t *c,
                             ts_time_us_t t_us, uint16_t id, const ts_spincoil_mnv_entry_t *entries,
                             uint8_t n)
{
    if (n == 0u || n > TS_SPINCOIL_MNV_BLOCK_MAX) {
        return TS_ERR_RANGE;
    }
    for (uint8_t i = 0; i < n; i++) {
        if (!entry_ok(c, &entries[i])) {
            return TS_ERR_RANGE;
        }
    }
    if (s->active) {
        s->segments_done++; /* replaced by its successor */
    }
    (void)memcpy(s->block, entries, n * sizeof entries[0]);
    s->n = n;
    s->next = 0;
    s->id = id;
    start_entry(s, t_us);
    return TS_OK;
}

static void mnv_abort(ts_spincoil_mnv_state_t *s)
{
    s->active = false;
    s->polarity = 0;
    s->n = 0;
    s->next = 0;
    s->aborts++;
}

uint8_t ts_spincoil_mnv_remaining(const ts_spincoil_mnv_state_t *s)
{
    return s->n > s->next ? (uint8_t)(s->n - s->next) : 0u;
}

ts_status_t ts_spincoil_mnv_step(ts_spincoil_mnv_state_t *s, const ts_spincoil_mnv_config_t *c,
                                 ts_time_us_t t_us, const ts_spincoil_mnv_input_t *in,
                                 ts_spincoil_mnv_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    ts_status_t st = TS_OK;
    if (in->cmd == TS_SPINCOIL_MNV_CMD_BLOCK) {
        st = mnv_block(s, c, t_us, in->id, in->entries, in->n);
    } else if (in->cmd == TS_SPINCOIL_MNV_CMD_ABORT) {
        mnv_abort(s);
    } else if (in->cmd != TS_SPINCOIL_MNV_CMD_NONE) {
        st = TS_ERR_INVALID_INPUT;
    } else {
        /* no other case: nothing to do */
    }
    while (s->active && t_us >= s->t_end_us) {
        s->segments_done++;
        if (s->next < s->n) {
            start_entry(s, s->t_end_us); /* contiguous: from the end of the previous one */
        } else {
            s->active = false;
            s->polarity = 0;
        }
    }
    out->active = s->active;
    out->polarity = 0;
    if (s->active) {
        out->polarity = s->polarity;
    }
    out->dipole_Am2 = (double)out->polarity * c->m_c_Am2;
    return st;
}

void ts_spincoil_tc_mnv_segment_encode(uint8_t data[TS_SPINCOIL_TC_MNV_SEGMENT_LEN], uint16_t id,
                                       int8_t polarity, uint32_t duration_s)
{
    size_t n = ts_put_u16(data, id);
    data[n++] = (uint8_t)polarity;
    (void)ts_put_u32(&data[n], duration_s);
}

ts_status_t ts_spincoil_tc_mnv_segment_decode(const uint8_t *data, size_t len, uint16_t *id,
                                              int8_t *polarity, uint32_t *duration_s)
{
    if (!data || !id || !polarity || !duration_s) {
        return TS_ERR_ARG;
    }
    if (len != TS_SPINCOIL_TC_MNV_SEGMENT_LEN) {
        return TS_ERR_ARG;
    }
    int8_t u = (int8_t)data[2];
    if (u < -1 || u > 1) {
        return TS_ERR_RANGE;
    }
    *id = ts_get_u16(data);
    *polarity = u;
    *duration_s = ts_get_u32(&data[3]);
    return TS_OK;
}

size_t ts_spincoil_tc_mnv_block_encode(uint8_t *data, uint16_t id,
                                       const ts_spincoil_mnv_entry_t *entries, uint8_t n)
{
    if (!data || !entries || n == 0u || n > TS_SPINCOIL_MNV_BLOCK_MAX) {
        return 0;
    }
    size_t k = ts_put_u16(data, id);
    data[k++] = n;
    for (uint8_t i = 0; i < n; i++) {
        data[k++] = (uint8_t)entries[i].polarity;
        k += ts_put_u32(&data[k], entries[i].duration_s);
    }
    return k;
}

ts_status_t
ts_spincoil_tc_mnv_block_decode(const uint8_t *data, size_t len, uint16_t *id,
                                ts_spincoil_mnv_entry_t entries[TS_SPINCOIL_MNV_BLOCK_MAX],
                                uint8_t *n)
{
    if (!data || !id || !entries || !n || len < 3u) {
        return TS_ERR_ARG;
    }
    uint8_t count = data[2];
    if (count == 0u || count > TS_SPINCOIL_MNV_BLOCK_MAX ||
        len != TS_SPINCOIL_TC_MNV_BLOCK_LEN(count)) {
        return TS_ERR_ARG;
    }
    for (uint8_t i = 0; i < count; i++) {
        int8_t u = (int8_t)data[3u + (5u * i)];
        if (u < -1 || u > 1) {
            return TS_ERR_RANGE;
        }
        entries[i].polarity = u;
        entries[i].duration_s = ts_get_u32(&data[4u + (5u * i)]);
    }
    *id = ts_get_u16(data);
    *n = count;
    return TS_OK;
}

ts_status_t ts_spincoil_mnv_tc(ts_spincoil_mnv_state_t *s, const ts_spincoil_mnv_config_t *c,
                               ts_time_us_t t_us, uint16_t opcode, const uint8_t *d, size_t len,
                               ts_spincoil_mnv_output_t *out)
{
    ts_spincoil_mnv_input_t in;
    (void)memset(&in, 0, sizeof in);
    ts_status_t st = TS_OK;
    if (opcode == (uint16_t)TS_SPINCOIL_TC_MNV_SEGMENT) {
        uint32_t dur_s = 0;
        in.cmd = TS_SPINCOIL_MNV_CMD_BLOCK;
        in.n = 1;
        st = ts_spincoil_tc_mnv_segment_decode(d, len, &in.id, &in.entries[0].polarity, &dur_s);
        in.entries[0].duration_s = dur_s;
    } else if (opcode == (uint16_t)TS_SPINCOIL_TC_MNV_BLOCK) {
        in.cmd = TS_SPINCOIL_MNV_CMD_BLOCK;
        st = ts_spincoil_tc_mnv_block_decode(d, len, &in.id, in.entries, &in.n);
    } else if (opcode == (uint16_t)TS_SPINCOIL_TC_MNV_ABORT) {
        in.cmd = TS_SPINCOIL_MNV_CMD_ABORT;
    } else {
        st = TS_ERR_UNKNOWN_OPCODE;
    }
    if (st != TS_OK) {
        return st;
    }
    return ts_spincoil_mnv_step(s, c, t_us, &in, out);
}
