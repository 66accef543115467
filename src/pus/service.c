/* PUS-C services on the executive (pus_services.h). */
#include <string.h>
#include "topspin/pus_services.h"

static size_t app_values(const void *ops, const void *mem, double *values, size_t max)
{
    const ts_app_ops_t *o = (const ts_app_ops_t *)ops;
    ts_tm_field_t f[TS_PUS_MAX_APP_FIELDS];
    const size_t n =
        o->tm_fields(mem, f, max < TS_PUS_MAX_APP_FIELDS ? max : TS_PUS_MAX_APP_FIELDS);
    for (size_t i = 0; i < n; i++)
        values[i] = f[i].value;
    return n;
}

ts_status_t ts_pus_app_attach(ts_exec_t *ex, const ts_app_ops_t *ops, const void *mem)
{
    if (!ex || !ops || !mem || !ops->tm_fields)
        return TS_ERR_ARG;
    const ts_pus_app_hk_t *d = ts_pus_app_hk(ops->name);
    if (!d)
        return TS_ERR_ARG;
    ts_tm_field_t f[TS_PUS_MAX_APP_FIELDS + 1u];
    if (ops->tm_fields(mem, f, TS_PUS_MAX_APP_FIELDS + 1u) != d->n_fields)
        return TS_ERR_ARG;
    for (size_t i = 0; i < d->n_fields; i++)
        if (strcmp(f[i].name, d->fields[i]) != 0)
            return TS_ERR_ARG;
    ex->app_hk = d;
    ex->app_hk_values = app_values;
    ex->app_hk_ops = ops;
    ex->app_hk_mem = mem;
    return TS_OK;
}

/* Definition index of the ST[03,25] report with structure ID sid; -1 if none. */
static int hk_index(uint16_t sid)
{
    for (size_t i = 0; i < TS_PUS_N_TM_DEFS; i++)
        if (ts_pus_tm_defs[i].service == 3u && ts_pus_tm_defs[i].id == sid)
            return (int)i;
    return -1;
}

static ts_status_t hk_control(ts_exec_t *ex, uint8_t subtype, const uint8_t *d)
{
    const uint16_t sid = ts_get_u16(d);
    const int k = hk_index(sid);
    if (k < 0)
        return TS_ERR_RANGE;
    if (subtype == 5u) {
        ex->tm.disabled &= ~(UINT32_C(1) << (unsigned)k);
        return TS_OK;
    }
    if (subtype == 6u) {
        ex->tm.disabled |= UINT32_C(1) << (unsigned)k;
        return TS_OK;
    }
    const uint16_t frames = ts_get_u16(&d[2]);
    if (frames < 1u || frames > TS_PUS_HK_MAX_FRAMES)
        return TS_ERR_RANGE;
    if (sid == TS_PUS_SID_EXEC_HK)
        ex->hk_divisor = frames;
    else if (ex->app_hk && sid == ex->app_hk->sid)
        ex->app_hk_divisor = frames;
    else
        return TS_ERR_RANGE; /* reports made by the applications keep their own rate */
    return TS_OK;
}

/* ST[11,4] with one activity: release time, then a complete mission TC packet. */
static ts_status_t sched_insert(ts_exec_t *ex, const ts_pus_tc_info_t *in)
{
    if (in->data_len <= TS_PUS_CUC_BYTES)
        return TS_ERR_ARG;
    ts_pus_tc_info_t e;
    uint16_t code;
    const uint8_t *pkt = &in->data[TS_PUS_CUC_BYTES];
    const size_t len = in->data_len - TS_PUS_CUC_BYTES;
    if (ts_pus_tc_decode(pkt, len, &e, &code) != TS_OK || e.def->service != 128u ||
        e.data_len > TS_TC_MAX_DATA)
        return TS_ERR_ARG;
    ts_tc_t tc;
    memset(&tc, 0, sizeof tc);
    tc.t_us = ts_pus_cuc_get(in->data);
    tc.opcode = e.def->opcode;
    tc.len = (uint8_t)e.data_len;
    memcpy(tc.data, e.data, e.data_len);
    const ts_status_t st = ts_exec_tc_timetag(ex, &tc);
    if (st == TS_OK)
        ts_ttq_set_last_req(&ex->ttq, &tc, e.seq_ctrl);
    return st;
}

static ts_status_t standard(ts_exec_t *ex, const ts_pus_tc_info_t *in)
{
    switch (in->service) {
    case 17u:
        return ts_tm_push(&ex->tm, TS_TM_EXEC_ALIVE, 2, ex->t_us, NULL, 0);
    case 3u:
        return hk_control(ex, in->subtype, in->data);
    case 11u:
        if (in->subtype == 1u || in->subtype == 2u) {
            ex->ttq_disabled = in->subtype == 2u;
            return TS_OK;
        }
        if (in->subtype == 3u) {
            ex->ttq.count = 0;
            return TS_OK;
        }
        return sched_insert(ex, in);
    default:
        return TS_ERR_UNKNOWN_OPCODE;
    }
}

static ts_status_t accept(ts_exec_t *ex, const ts_pus_tc_info_t *in, ts_status_t st, uint16_t code)
{
    if (st != TS_OK) {
        ex->tc_rejected++;
        ts_exec_verify(ex, 2u, 0u, code);
        return st;
    }
    ts_exec_verify(ex, 1u, 0u, 0u);
    if (in->def->service == 128u) {
        ts_tc_t tc;
        memset(&tc, 0, sizeof tc);
        tc.opcode = in->def->opcode;
        if (in->data_len > TS_TC_MAX_DATA) { /* defined longer than the executive takes */
            ex->tc_rejected++;
            ts_exec_verify(ex, 8u, tc.opcode, (uint16_t)TS_ERR_ARG);
            return TS_ERR_ARG;
        }
        tc.len = (uint8_t)in->data_len;
        memcpy(tc.data, in->data, in->data_len);
        return ts_exec_tc_immediate(ex, &tc);
    }
    const uint16_t op = (uint16_t)(0xFF00u | in->service); /* reported in a failure */
    ts_exec_verify(ex, 3u, op, 0u);
    st = standard(ex, in);
    if (st == TS_OK)
        ex->tc_accepted++;
    else
        ex->tc_rejected++;
    ts_exec_verify(ex, st == TS_OK ? 7u : 8u, op, (uint16_t)st);
    return st;
}

ts_status_t ts_pus_tc_accept(ts_exec_t *ex, const uint8_t *pkt, size_t len)
{
    if (!ex || !pkt)
        return TS_ERR_ARG;
    ts_pus_tc_info_t in;
    uint16_t code;
    const ts_status_t st = ts_pus_tc_decode(pkt, len, &in, &code);
    ex->req_packet_id = in.packet_id;
    ex->req_seq_ctrl = in.seq_ctrl;
    const ts_status_t r = accept(ex, &in, st, code);
    ex->req_packet_id = 0;
    ex->req_seq_ctrl = 0;
    return r;
}
