/* PUS-C services on the executive (pus_services.h). */
#include <math.h>
#include <string.h>
#include "topspin/math.h"
#include "topspin/pus_services.h"

static size_t app_values(const void *ops, const void *mem, double *values, size_t max)
{
    const ts_app_ops_t *o = (const ts_app_ops_t *)ops;
    ts_tm_field_t f[TS_PUS_MAX_APP_FIELDS];
    const size_t n =
        o->tm_fields(mem, f, max < TS_PUS_MAX_APP_FIELDS ? max : TS_PUS_MAX_APP_FIELDS);
    for (size_t i = 0; i < n; i++) {
        values[i] = f[i].value;
    }
    return n;
}

ts_status_t ts_pus_app_attach(ts_exec_t *ex, const ts_app_ops_t *ops, void *mem)
{
    if (!ex || !ops || !mem || !ops->tm_fields) {
        return TS_ERR_ARG;
    }
    const ts_pus_app_hk_t *d = ts_pus_app_hk(ops->name);
    if (!d) {
        return TS_ERR_ARG;
    }
    ts_tm_field_t f[TS_PUS_MAX_APP_FIELDS + 1u];
    if (ops->tm_fields(mem, f, TS_PUS_MAX_APP_FIELDS + 1u) != d->n_fields) {
        return TS_ERR_ARG;
    }
    uint32_t crc = 0u; /* the names in order, each with its NUL (pus_gen.h names_crc32) */
    for (size_t i = 0; i < d->n_fields; i++) {
        crc = ts_crc32(crc, f[i].name, strlen(f[i].name) + 1u);
    }
    if (crc != d->names_crc32) {
        return TS_ERR_ARG;
    }
    ex->app_hk = d;
    ex->app_hk_values = app_values;
    ex->app_hk_ops = ops;
    ex->app_hk_mem = mem;
    return TS_OK;
}

/* Definition index of the ST[03,25] report with structure ID sid; -1 if none. */
static int hk_index(uint16_t sid)
{
    for (size_t i = 0; i < TS_PUS_N_TM_DEFS; i++) {
        if (ts_pus_tm_defs[i].service == 3u && ts_pus_tm_defs[i].id == sid) {
            return (int)i;
        }
    }
    return -1;
}

static ts_status_t hk_control(ts_exec_t *ex, uint8_t subtype, const uint8_t *d)
{
    const uint16_t sid = ts_get_u16(d);
    const int k = hk_index(sid);
    if (k < 0) {
        return TS_ERR_RANGE;
    }
    if (subtype == 5u) {
        ex->tm.disabled &= ~(UINT32_C(1) << (unsigned)k);
        return TS_OK;
    }
    if (subtype == 6u) {
        ex->tm.disabled |= UINT32_C(1) << (unsigned)k;
        return TS_OK;
    }
    const uint16_t frames = ts_get_u16(&d[2]);
    if (frames < 1u || frames > TS_PUS_HK_MAX_FRAMES) {
        return TS_ERR_RANGE;
    }
    if (sid == TS_PUS_SID_EXEC_HK) {
        ex->hk_divisor = frames;
    } else if (ex->app_hk && sid == ex->app_hk->sid) {
        ex->app_hk_divisor = frames;
    } else {
        return TS_ERR_RANGE; /* reports made by the applications keep their own rate */
    }
    return TS_OK;
}

/* ---- ST[20] on-board parameters (of the attached application) ---- */
static const ts_pus_param_def_t *param_def(const ts_exec_t *ex, uint16_t id)
{
    const ts_app_ops_t *o = (const ts_app_ops_t *)ex->app_hk_ops;
    if (o == NULL || ex->app_hk_mem == NULL) {
        return NULL;
    }
    for (size_t i = 0; i < TS_PUS_N_PARAMS; i++) {
        const ts_pus_param_def_t *d = &ts_pus_param_defs[i];
        if (d->id == id && strcmp(d->app, o->name) == 0) {
            return d;
        }
    }
    return NULL;
}

static void *param_ptr(const ts_exec_t *ex, const ts_pus_param_def_t *d)
{
    return (void *)((unsigned char *)ex->app_hk_mem + d->offset);
}

/* A value in range, and a whole number for the integer (u8 wire) parameters. */
static bool param_ok(const ts_pus_param_def_t *d, double v)
{
    return isfinite(v) && v >= d->min && v <= d->max &&
           (d->wire == (uint8_t)TS_PUS_PARAM_WIRE_F64 || v == floor(v));
}

ts_status_t ts_pus_param_get(const ts_exec_t *ex, uint16_t id, double *value)
{
    const ts_pus_param_def_t *d = ex && value ? param_def(ex, id) : NULL;
    if (!d) {
        return TS_ERR_ARG;
    }
    const void *m = param_ptr(ex, d);
    double v;
    switch (d->store) {
    case TS_PUS_PARAM_STORE_U8:
        v = (double)*(const uint8_t *)m;
        break;
    case TS_PUS_PARAM_STORE_U32:
        v = (double)*(const uint32_t *)m;
        break;
    case TS_PUS_PARAM_STORE_BOOL:
        v = *(const bool *)m ? 1.0 : 0.0;
        break;
    default:
        v = *(const double *)m;
        break;
    }
    *value = d->deg2rad != 0u ? v / TS_DEG2RAD : v;
    return TS_OK;
}

ts_status_t ts_pus_param_set(ts_exec_t *ex, uint16_t id, double value)
{
    const ts_pus_param_def_t *d = ex ? param_def(ex, id) : NULL;
    if (!d) {
        return TS_ERR_ARG;
    }
    if (!param_ok(d, value)) {
        return TS_ERR_RANGE;
    }
    void *m = param_ptr(ex, d);
    switch (d->store) {
    case TS_PUS_PARAM_STORE_U8:
        *(uint8_t *)m = (uint8_t)value;
        break;
    case TS_PUS_PARAM_STORE_U32:
        *(uint32_t *)m = (uint32_t)value;
        break;
    case TS_PUS_PARAM_STORE_BOOL:
        *(bool *)m = value != 0.0;
        break;
    default:
        *(double *)m = d->deg2rad != 0u ? value * TS_DEG2RAD : value;
        break;
    }
    return TS_OK;
}

/* N entries of `size` bytes after the u8 N: TS_PUS_FAIL_COUNT unless the data is exactly that. */
static uint16_t count_check(const ts_pus_tc_info_t *in, size_t size, size_t *n)
{
    *n = in->data_len > 0u ? in->data[0] : 0u;
    return (*n == 0u || in->data_len != 1u + *n * size) ? (uint16_t)TS_PUS_FAIL_COUNT : 0u;
}

/* The value of a [20,3] entry (ID then the value in the parameter's wire type); its size. */
static size_t param_wire_get(const ts_pus_param_def_t *d, const uint8_t *p, double *v)
{
    if (d->wire == (uint8_t)TS_PUS_PARAM_WIRE_U8) {
        *v = (double)p[0];
        return 1u;
    }
    *v = ts_get_f64(p);
    return 8u;
}

/* [20,3]: N (u8), N x (ID u16, value): every entry checked first (its size follows from its ID),
 * then all set. */
static uint16_t param_set_request(ts_exec_t *ex, const ts_pus_tc_info_t *in)
{
    const size_t n = in->data_len > 0u ? in->data[0] : 0u;
    size_t k = 1u;
    for (size_t i = 0; i < n; i++) { /* N whole entries of known IDs */
        if (k + 2u > in->data_len) {
            return TS_PUS_FAIL_COUNT;
        }
        const ts_pus_param_def_t *d = param_def(ex, ts_get_u16(&in->data[k]));
        if (!d) {
            return TS_PUS_FAIL_PARAM_ID;
        }
        k += d->wire == (uint8_t)TS_PUS_PARAM_WIRE_U8 ? 3u : 10u;
    }
    if (n == 0u || k != in->data_len) {
        return TS_PUS_FAIL_COUNT;
    }
    for (int pass = 0; pass < 2; pass++) { /* every value in range, then all set */
        k = 1u;
        for (size_t i = 0; i < n; i++) {
            const uint16_t id = ts_get_u16(&in->data[k]);
            const ts_pus_param_def_t *d = param_def(ex, id);
            double v;
            k += 2u + param_wire_get(d, &in->data[k + 2u], &v);
            if (pass == 0 && !param_ok(d, v)) {
                return TS_PUS_FAIL_PARAM_RANGE;
            }
            if (pass == 1) {
                (void)ts_pus_param_set(ex, id, v);
            }
        }
    }
    return 0u;
}

/* [20,1] report: every ID checked first, then one [20,2] per ID (its value in its wire type). */
static uint16_t param_request(ts_exec_t *ex, const ts_pus_tc_info_t *in)
{
    if (in->subtype == 3u) {
        return param_set_request(ex, in);
    }
    size_t n;
    const uint16_t code = count_check(in, 2u, &n);
    if (code != 0u) {
        return code;
    }
    for (size_t i = 0; i < n; i++) {
        if (!param_def(ex, ts_get_u16(&in->data[1u + i * 2u]))) {
            return TS_PUS_FAIL_PARAM_ID;
        }
    }
    for (size_t i = 0; i < n; i++) {
        const uint16_t id = ts_get_u16(&in->data[1u + i * 2u]);
        const bool u8 = param_def(ex, id)->wire == (uint8_t)TS_PUS_PARAM_WIRE_U8;
        uint8_t p[11];
        double v = 0.0;
        p[0] = 1u;
        (void)ts_pus_param_get(ex, id, &v);
        (void)ts_put_u16(&p[1], id);
        if (u8) {
            p[3] = (uint8_t)v;
        } else {
            (void)ts_put_f64(&p[3], v);
        }
        (void)ts_tm_push(&ex->tm, TS_PUS_TM_PARAM, u8 ? 3u : 2u, ex->t_us, p, u8 ? 4u : 11u);
    }
    return 0u;
}

/* ---- ST[11] time-based schedule: list and delete by request ID ---- */
/* The request ID (packet ID, sequence control) of queued item i; 0, 0 when not from a packet. */
static const ts_pus_tc_def_t *sched_item(const ts_ttq_t *q, uint16_t i, uint16_t *packet_id)
{
    const ts_pus_tc_def_t *d =
        q->req_seq[i] != 0u ? ts_pus_tc_opcode_def(q->items[i].opcode) : NULL;
    *packet_id = d ? (uint16_t)(0x1800u | d->apid) : 0u;
    return d;
}

static int sched_find(const ts_ttq_t *q, uint16_t packet_id, uint16_t seq_ctrl)
{
    for (uint16_t i = 0; i < q->count; i++) {
        uint16_t pid;
        (void)sched_item(q, i, &pid);
        if (pid != 0u && pid == packet_id && q->req_seq[i] == seq_ctrl) {
            return (int)i;
        }
    }
    return -1;
}

/* [11,5]: every request ID must be queued, then all are deleted (an ID given twice once). */
static uint16_t sched_delete(ts_exec_t *ex, const ts_pus_tc_info_t *in)
{
    size_t n;
    const uint16_t code = count_check(in, 4u, &n);
    if (code != 0u) {
        return code;
    }
    for (size_t i = 0; i < n; i++) {
        const uint8_t *e = &in->data[1u + i * 4u];
        if (sched_find(&ex->ttq, ts_get_u16(e), ts_get_u16(&e[2])) < 0) {
            return TS_PUS_FAIL_SCHED_ID;
        }
    }
    for (size_t i = 0; i < n; i++) {
        const uint8_t *e = &in->data[1u + i * 4u];
        const int k = sched_find(&ex->ttq, ts_get_u16(e), ts_get_u16(&e[2]));
        if (k >= 0) {
            (void)ts_ttq_remove_at(&ex->ttq, (uint16_t)k);
        }
    }
    return 0u;
}

/* [11,16] -> one [11,10] detail report, [11,17] -> one [11,13] summary report (release time as
 * CUC, request ID) per queued activity, in release order. */
static void sched_list(ts_exec_t *ex, bool summary)
{
    for (uint16_t i = 0; i < ex->ttq.count; i++) {
        const ts_tc_t *tc = &ex->ttq.items[i];
        uint16_t pid;
        const ts_pus_tc_def_t *d = sched_item(&ex->ttq, i, &pid);
        uint8_t p[16];
        size_t k = 1u;
        p[0] = 1u;
        if (summary) {
            ts_pus_cuc_put(&p[k], tc->t_us);
            k += TS_PUS_CUC_BYTES;
        } else {
            k += ts_put_i64(&p[k], tc->t_us);
        }
        k += ts_put_u16(&p[k], pid);
        k += ts_put_u16(&p[k], pid != 0u ? ex->ttq.req_seq[i] : 0u);
        if (!summary) {
            p[k++] = d ? d->service : 0u;
            p[k++] = d ? d->subtype : 0u;
            p[k++] = tc->len;
        }
        (void)ts_tm_push(&ex->tm, TS_PUS_TM_SCHED, summary ? 13u : 10u, ex->t_us, p, k);
    }
}

/* ST[11,4] with one activity: release time, then a complete mission TC packet. */
static ts_status_t sched_insert(ts_exec_t *ex, const ts_pus_tc_info_t *in)
{
    if (in->data_len <= TS_PUS_CUC_BYTES) {
        return TS_ERR_ARG;
    }
    ts_pus_tc_info_t e;
    uint16_t code;
    const uint8_t *pkt = &in->data[TS_PUS_CUC_BYTES];
    const size_t len = in->data_len - TS_PUS_CUC_BYTES;
    if (ts_pus_tc_decode(pkt, len, &e, &code) != TS_OK || e.def->service != 128u ||
        e.data_len > TS_TC_MAX_DATA) {
        return TS_ERR_ARG;
    }
    ts_tc_t tc;
    (void)memset(&tc, 0, sizeof tc);
    tc.t_us = ts_pus_cuc_get(in->data);
    tc.opcode = e.def->opcode;
    tc.len = (uint8_t)e.data_len;
    (void)memcpy(tc.data, e.data, e.data_len);
    const ts_status_t st = ts_exec_tc_timetag(ex, &tc);
    if (st == TS_OK) {
        ts_ttq_set_last_req(&ex->ttq, &tc, e.seq_ctrl);
    }
    return st;
}

/* A standard-service request; *code: the ST[01,8] failure code when it is a packet-layer one
 * (pus.h TS_PUS_FAIL_*), else 0 (the status is reported). */
static ts_status_t standard(ts_exec_t *ex, const ts_pus_tc_info_t *in, uint16_t *code)
{
    *code = 0u;
    switch (in->service) {
    case 17u:
        return ts_tm_push(&ex->tm, TS_TM_EXEC_ALIVE, 2, ex->t_us, NULL, 0);
    case 3u:
        return hk_control(ex, in->subtype, in->data);
    case 20u:
        *code = param_request(ex, in);
        break;
    case 11u:
        if (in->subtype == 1u || in->subtype == 2u) {
            ex->ttq_disabled = in->subtype == 2u;
            return TS_OK;
        }
        if (in->subtype == 3u) {
            ex->ttq.count = 0;
            return TS_OK;
        }
        if (in->subtype == 16u || in->subtype == 17u) {
            sched_list(ex, in->subtype == 17u);
            return TS_OK;
        }
        if (in->subtype == 5u) {
            *code = sched_delete(ex, in);
            break;
        }
        return sched_insert(ex, in);
    default:
        return TS_ERR_UNKNOWN_OPCODE;
    }
    return *code == 0u ? TS_OK : TS_ERR_RANGE;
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
        (void)memset(&tc, 0, sizeof tc);
        tc.opcode = in->def->opcode;
        if (in->data_len > TS_TC_MAX_DATA) { /* defined longer than the executive takes */
            ex->tc_rejected++;
            ts_exec_verify(ex, 8u, tc.opcode, (uint16_t)TS_ERR_ARG);
            return TS_ERR_ARG;
        }
        tc.len = (uint8_t)in->data_len;
        (void)memcpy(tc.data, in->data, in->data_len);
        return ts_exec_tc_immediate(ex, &tc);
    }
    const uint16_t op = (uint16_t)(0xFF00u | in->service); /* reported in a failure */
    ts_exec_verify(ex, 3u, op, 0u);
    uint16_t fail;
    st = standard(ex, in, &fail);
    if (st == TS_OK) {
        ex->tc_accepted++;
    } else {
        ex->tc_rejected++;
    }
    ts_exec_verify(ex, st == TS_OK ? 7u : 8u, op, fail != 0u ? fail : (uint16_t)st);
    return st;
}

ts_status_t ts_pus_tc_accept(ts_exec_t *ex, const uint8_t *pkt, size_t len)
{
    if (!ex || !pkt) {
        return TS_ERR_ARG;
    }
    ts_pus_tc_info_t in;
    uint16_t code;
    ts_status_t st = ts_pus_tc_decode(pkt, len, &in, &code);
    if (st == TS_OK) {
        if (in.packet_id == ex->last_tc_packet_id && in.seq_ctrl == ex->last_tc_seq_ctrl &&
            in.source_id == ex->last_tc_source_id) {
            st = TS_ERR_STATE; /* the same packet again (a link or ground repetition) */
            code = TS_PUS_FAIL_DUPLICATE;
        } else {
            ex->last_tc_packet_id = in.packet_id;
            ex->last_tc_seq_ctrl = in.seq_ctrl;
            ex->last_tc_source_id = in.source_id;
        }
    }
    ex->req_packet_id = in.packet_id;
    ex->req_seq_ctrl = in.seq_ctrl;
    const ts_status_t r = accept(ex, &in, st, code);
    ex->req_packet_id = 0;
    ex->req_seq_ctrl = 0;
    return r;
}
