/* Fixed-step executive: rate groups, modes, telecommand dispatch, time-tag queue, housekeeping. */
#include <string.h>
#include "topspin/exec.h"

static ts_status_t exec_tc_handler(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                                   const uint8_t *data, size_t len)
{
    (void)ctx;
    (void)t_us;
    switch (opcode) {
    case TS_TC_EXEC_NOOP:
        return TS_OK;
    case TS_TC_EXEC_SET_MODE:
        if (len != 1u) {
            return TS_ERR_ARG;
        }
        return ts_exec_set_mode(ex, data[0], opcode);
    case TS_TC_EXEC_TTQ_CLEAR:
        ex->ttq.count = 0;
        return TS_OK;
    default:
        return TS_ERR_UNKNOWN_OPCODE;
    }
}

ts_status_t ts_exec_init(ts_exec_t *ex, ts_time_us_t frame_us, uint8_t mode_count,
                         uint8_t initial_mode)
{
    if (!ex || frame_us <= 0 || mode_count == 0u || initial_mode >= mode_count) {
        return TS_ERR_ARG;
    }
    (void)memset(ex, 0, sizeof *ex);
    ex->frame_us = frame_us;
    ex->mode_count = mode_count;
    ex->mode = initial_mode;
    ex->hk_divisor = (uint16_t)(TS_US_PER_S / frame_us > 0 ? TS_US_PER_S / frame_us : 1);
    ex->app_hk_divisor = ex->hk_divisor;
    ts_ttq_init(&ex->ttq);
    ts_tm_init(&ex->tm);
    ts_tc_handler_t h = {0x0000, 0x00FF, exec_tc_handler, NULL};
    return ts_exec_add_tc_handler(ex, &h);
}

ts_status_t ts_exec_add_task(ts_exec_t *ex, const ts_task_t *task)
{
    if (!ex || !task || !task->fn || task->divisor == 0u || task->offset >= task->divisor) {
        return TS_ERR_ARG;
    }
    if (ex->n_tasks >= TS_EXEC_MAX_TASKS) {
        return TS_ERR_FULL;
    }
    ex->tasks[ex->n_tasks++] = *task;
    return TS_OK;
}

ts_status_t ts_exec_add_tc_handler(ts_exec_t *ex, const ts_tc_handler_t *h)
{
    if (!ex || !h || !h->fn || h->opcode_last < h->opcode_first) {
        return TS_ERR_ARG;
    }
    for (uint8_t i = 0; i < ex->n_tc_handlers; i++) {
        const ts_tc_handler_t *o = &ex->tc_handlers[i];
        if (h->opcode_first <= o->opcode_last && o->opcode_first <= h->opcode_last) {
            return TS_ERR_DUPLICATE;
        }
    }
    if (ex->n_tc_handlers >= TS_EXEC_MAX_TC_HANDLERS) {
        return TS_ERR_FULL;
    }
    ex->tc_handlers[ex->n_tc_handlers++] = *h;
    return TS_OK;
}

ts_status_t ts_exec_set_mode(ts_exec_t *ex, uint8_t mode, uint16_t reason)
{
    if (!ex || mode >= ex->mode_count) {
        return TS_ERR_RANGE;
    }
    if (mode == ex->mode) {
        return TS_OK;
    }
    ts_mode_transition_t tr = {ex->t_us, ex->mode, mode, reason};
    ex->mode_log[ex->mode_transitions % TS_MODE_LOG_LEN] = tr;
    ex->mode_transitions++;
    ex->mode = mode;
    uint8_t p[4] = {tr.from, tr.to, 0, 0}; /* ST[05,1] mode_event */
    (void)ts_put_u16(&p[2], reason);
    (void)ts_tm_push(&ex->tm, TS_TM_EXEC_MODE, 0, ex->t_us, p, sizeof p);
    return TS_OK;
}

ts_status_t ts_exec_mode_log_get(const ts_exec_t *ex, uint32_t i, ts_mode_transition_t *out)
{
    if (!ex || !out) {
        return TS_ERR_ARG;
    }
    if (i >= ex->mode_transitions || i >= TS_MODE_LOG_LEN) {
        return TS_ERR_EMPTY;
    }
    *out = ex->mode_log[(ex->mode_transitions - 1u - i) % TS_MODE_LOG_LEN];
    return TS_OK;
}

void ts_exec_verify(ts_exec_t *ex, uint8_t subtype, uint16_t opcode, uint16_t code)
{
    uint8_t p[8];
    size_t n = ts_put_u16(p, ex->req_packet_id);
    n += ts_put_u16(&p[n], ex->req_seq_ctrl);
    if (subtype == 2u || subtype == 8u) {
        n += ts_put_u16(&p[n], code);
    }
    if (subtype == 8u) {
        n += ts_put_u16(&p[n], opcode);
    }
    (void)ts_tm_push(&ex->tm, TS_TM_EXEC_TC_ACK, subtype, ex->t_us, p, n);
    if (subtype == 2u || subtype == 8u) {
        uint8_t e[3];
        (void)ts_put_u16(e, opcode);
        e[2] = (uint8_t)code;
        (void)ts_tm_push(&ex->tm, TS_TM_EXEC_MODE, 1, ex->t_us, e, sizeof e);
    }
}

/* Dispatch to the handler of the opcode; ST[01] start, then completion or failure reports. */
static ts_status_t dispatch(ts_exec_t *ex, const ts_tc_t *tc)
{
    ts_status_t st = TS_ERR_UNKNOWN_OPCODE;
    ts_exec_verify(ex, 3u, tc->opcode, 0u);
    if (tc->len <= TS_TC_MAX_DATA) {
        for (uint8_t i = 0; i < ex->n_tc_handlers; i++) {
            const ts_tc_handler_t *h = &ex->tc_handlers[i];
            if (tc->opcode >= h->opcode_first && tc->opcode <= h->opcode_last) {
                st = h->fn(h->ctx, ex, ex->t_us, tc->opcode, tc->data, tc->len);
                break;
            }
        }
    } else {
        st = TS_ERR_ARG;
    }
    if (st == TS_OK) {
        ex->tc_accepted++;
    } else {
        ex->tc_rejected++;
    }
    ts_exec_verify(ex, st == TS_OK ? 7u : 8u, tc->opcode, (uint16_t)st);
    return st;
}

ts_status_t ts_exec_tc_immediate(ts_exec_t *ex, const ts_tc_t *tc)
{
    if (!ex || !tc) {
        return TS_ERR_ARG;
    }
    return dispatch(ex, tc);
}

ts_status_t ts_exec_tc_timetag(ts_exec_t *ex, const ts_tc_t *tc)
{
    if (!ex || !tc) {
        return TS_ERR_ARG;
    }
    return ts_ttq_insert(&ex->ttq, tc, ex->t_us);
}

static void housekeeping(ts_exec_t *ex)
{
    uint8_t p[40];
    size_t n = 0;
    uint32_t task_errors = 0;
    for (uint8_t i = 0; i < ex->n_tasks; i++) {
        task_errors += ex->task_stats[i].errors;
    }
    n += ts_put_u32(&p[n], (uint32_t)ex->frame);
    p[n++] = ex->mode;
    p[n++] = (uint8_t)ex->ttq.count;
    n += ts_put_u32(&p[n], ex->mode_transitions);
    n += ts_put_u32(&p[n], ex->tc_accepted);
    n += ts_put_u32(&p[n], ex->tc_rejected);
    n += ts_put_u32(&p[n], ex->ttq.executed);
    n += ts_put_u32(&p[n],
                    ex->ttq.rejected_full + ex->ttq.rejected_past + ex->ttq.rejected_duplicate);
    n += ts_put_u32(&p[n], task_errors);
    n += ts_put_u32(&p[n], ex->tm.dropped);
    n += ts_put_u32(&p[n], ex->time_errors);
    (void)ts_tm_push(&ex->tm, TS_TM_EXEC_HK, 0, ex->t_us, p, n);
}

/* ST[03,25] of the application's telemetry fields (attached by ts_pus_app_attach). */
static void app_housekeeping(ts_exec_t *ex)
{
    const ts_pus_app_hk_t *d = ex->app_hk;
    double v[TS_PUS_MAX_APP_FIELDS];
    uint8_t p[TS_PUS_MAX_APP_FIELDS * 8u];
    if (ex->app_hk_values(ex->app_hk_ops, ex->app_hk_mem, v, d->n_fields) != d->n_fields) {
        return;
    }
    size_t n = 0;
    for (size_t i = 0; i < d->n_fields; i++) {
        n += ts_put_f64(&p[n], v[i]);
    }
    (void)ts_tm_push(&ex->tm, d->type, d->subtype, ex->t_us, p, n);
}

ts_status_t ts_exec_step(ts_exec_t *ex, ts_time_us_t t_us)
{
    if (!ex) {
        return TS_ERR_ARG;
    }
    if (ex->started && t_us <= ex->t_us) {
        ex->time_errors++;
        return TS_ERR_TIME;
    }
    ex->started = true;
    ex->t_us = t_us;
    ts_tc_t tc;
    while (!ex->ttq_disabled && ts_ttq_pop_due(&ex->ttq, t_us, &tc) == TS_OK) {
        /* a TC queued by ST[11,4] is verified under its own packet's request ID */
        const uint16_t seq = ts_ttq_popped_req(&ex->ttq);
        const ts_pus_tc_def_t *d = seq ? ts_pus_tc_opcode_def(tc.opcode) : NULL;
        ex->req_packet_id = d ? (uint16_t)(0x1800u | d->apid) : 0u;
        ex->req_seq_ctrl = d ? seq : 0u;
        if (dispatch(ex, &tc) == TS_OK) {
            ex->ttq.executed++;
        } else {
            ex->ttq.failed++;
        }
    }
    ex->req_packet_id = 0;
    ex->req_seq_ctrl = 0;
    ts_status_t worst = TS_OK;
    for (uint8_t i = 0; i < ex->n_tasks; i++) {
        const ts_task_t *tk = &ex->tasks[i];
        if ((ex->frame + tk->divisor - tk->offset) % tk->divisor != 0u) {
            continue;
        }
        const uint32_t i0 = (ex->icount != NULL) ? ex->icount() : 0u;
        ts_status_t st = tk->fn(tk->ctx, ex, t_us);
        if (ex->icount != NULL) {
            const uint32_t d = ex->icount() - i0;
            ex->task_instr_sum[i] += d;
            if (d > ex->task_instr_max[i]) {
                ex->task_instr_max[i] = d;
            }
        }
        ts_task_stats_t *s = &ex->task_stats[i];
        s->runs++;
        s->last = st;
        if (st != TS_OK) {
            s->errors++;
            worst = st;
        }
    }
    if (ex->hk_divisor && ex->frame % ex->hk_divisor == 0u) {
        housekeeping(ex);
    }
    if (ex->app_hk && ex->app_hk_divisor && ex->frame % ex->app_hk_divisor == 0u) {
        app_housekeeping(ex);
    }
    ex->frame++;
    return worst;
}
