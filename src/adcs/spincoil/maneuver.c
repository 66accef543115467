/* Spin-axis manoeuvre executor: time-tagged axial-coil segments (polarity, activation, duration)
 * computed on ground with the switching function of Carrara & Guedes eqs 3-7. */
#include <string.h>
#include "topspin/spincoil.h"

void sc_mnv_reset(sc_mnv_state_t *s)
{
    memset(s, 0, sizeof *s);
}

ts_status_t sc_mnv_init(sc_mnv_state_t *s, const sc_mnv_config_t *c)
{
    if (!s || !c || !(c->m_c_Am2 > 0.0) || c->max_segment_us <= 0)
        return TS_ERR_ARG;
    sc_mnv_reset(s);
    return TS_OK;
}

ts_status_t sc_mnv_segment(sc_mnv_state_t *s, const sc_mnv_config_t *c, ts_time_us_t t_us,
                           uint16_t id, int8_t polarity, ts_time_us_t duration_us)
{
    if (!s || !c)
        return TS_ERR_ARG;
    if (polarity < -1 || polarity > 1 || duration_us <= 0 || duration_us > c->max_segment_us)
        return TS_ERR_RANGE;
    if (s->active)
        s->segments_done++; /* replaced by its successor */
    s->active = true;
    s->id = id;
    s->polarity = polarity;
    s->t_end_us = t_us + duration_us;
    s->segments_started++;
    return TS_OK;
}

void sc_mnv_abort(sc_mnv_state_t *s)
{
    if (!s)
        return;
    s->active = false;
    s->polarity = 0;
    s->aborts++;
}

ts_status_t sc_mnv_step(sc_mnv_state_t *s, const sc_mnv_config_t *c, ts_time_us_t t_us,
                        sc_mnv_output_t *out)
{
    if (!s || !c || !out)
        return TS_ERR_ARG;
    if (s->active && t_us >= s->t_end_us) {
        s->active = false;
        s->polarity = 0;
        s->segments_done++;
    }
    out->active = s->active;
    out->polarity = 0;
    if (s->active)
        out->polarity = s->polarity;
    out->dipole_Am2 = (double)out->polarity * c->m_c_Am2;
    return TS_OK;
}

void sc_tc_mnv_segment_encode(uint8_t data[SC_TC_MNV_SEGMENT_LEN], uint16_t id, int8_t polarity,
                              uint32_t duration_s)
{
    size_t n = ts_put_u16(data, id);
    data[n++] = (uint8_t)polarity;
    (void)ts_put_u32(&data[n], duration_s);
}

ts_status_t sc_tc_mnv_segment_decode(const uint8_t *data, size_t len, uint16_t *id,
                                     int8_t *polarity, uint32_t *duration_s)
{
    if (!data || !id || !polarity || !duration_s)
        return TS_ERR_ARG;
    if (len != SC_TC_MNV_SEGMENT_LEN)
        return TS_ERR_ARG;
    int8_t u = (int8_t)data[2];
    if (u < -1 || u > 1)
        return TS_ERR_RANGE;
    *id = ts_get_u16(data);
    *polarity = u;
    *duration_s = ts_get_u32(&data[3]);
    return TS_OK;
}

uint16_t sc_mnv_pending(const ts_ttq_t *q)
{
    uint16_t n = 0;
    for (uint16_t i = 0; q && i < q->count; i++)
        if (q->items[i].opcode == SC_TC_MNV_SEGMENT)
            n++;
    return n;
}
