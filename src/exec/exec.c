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
        if (len != 1)
            return TS_ERR_ARG;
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
    if (!ex || frame_us <= 0 || mode_count == 0 || initial_mode >= mode_count)
        return TS_ERR_ARG;
    memset(ex, 0, sizeof *ex);
    ex->frame_us = frame_us;
    ex->mode_count = mode_count;
    ex->mode = initial_mode;
    ex->hk_divisor = (uint16_t)(TS_US_PER_S / frame_us > 0 ? TS_US_PER_S / frame_us : 1);
    ts_ttq_init(&ex->ttq);
    ts_tm_init(&ex->tm);
    ts_tc_handler_t h = {0x0000, 0x00FF, exec_tc_handler, NULL};
    return ts_exec_add_tc_handler(ex, &h);
}

ts_status_t ts_exec_add_task(ts_exec_t *ex, const ts_task_t *task)
{
    if (!ex || !task || !task->fn || task->divisor == 0 || task->offset >= task->divisor)
        return TS_ERR_ARG;
    if (ex->n_tasks >= TS_EXEC_MAX_TASKS)
        return TS_ERR_FULL;
    ex->tasks[ex->n_tasks++] = *task;
    return TS_OK;
}

ts_status_t ts_exec_add_tc_handler(ts_exec_t *ex, const ts_tc_handler_t *h)
{
    if (!ex || !h || !h->fn || h->opcode_last < h->opcode_first)
        return TS_ERR_ARG;
    for (uint8_t i = 0; i < ex->n_tc_handlers; i++) {
        const ts_tc_handler_t *o = &ex->tc_handlers[i];
        if (h->opcode_first <= o->opcode_last && o->opcode_first <= h->opcode_last)
            return TS_ERR_DUPLICATE;
    }
    if (ex->n_tc_handlers >= TS_EXEC_MAX_TC_HANDLERS)
        return TS_ERR_FULL;
    ex->tc_handlers[ex->n_tc_handlers++] = *h;
    return TS_OK;
}

ts_status_t ts_exec_set_mode(ts_exec_t *ex, uint8_t mode, uint16_t reason)
{
    if (!ex || mode >= ex->mode_count)
        return TS_ERR_RANGE;
    if (mode == ex->mode)
        return TS_OK;
    ts_mode_transition_t tr = {ex->t_us, ex->mode, mode, reason};
    ex->mode_log[ex->mode_transitions % TS_MODE_LOG_LEN] = tr;
    ex->mode_transitions++;
    ex->mode = mode;
    uint8_t p[4] = {tr.from, tr.to, 0, 0};
    ts_put_u16(&p[2], reason);
    (void)ts_tm_push(&ex->tm, TS_TM_EXEC_MODE, 0, ex->t_us, p, sizeof p);
    return TS_OK;
}

ts_status_t ts_exec_mode_log_get(const ts_exec_t *ex, uint32_t i, ts_mode_transition_t *out)
{
    if (!ex || !out)
        return TS_ERR_ARG;
    if (i >= ex->mode_transitions || i >= TS_MODE_LOG_LEN)
        return TS_ERR_EMPTY;
    *out = ex->mode_log[(ex->mode_transitions - 1 - i) % TS_MODE_LOG_LEN];
    return TS_OK;
}

/* Dispatch to the handler of the opcode and report the result in a TC_ACK packet. */
static ts_status_t dispatch(ts_exec_t *ex, const ts_tc_t *tc)
{
    ts_status_t st = TS_ERR_UNKNOWN_OPCODE;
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
    if (st == TS_OK)
        ex->tc_accepted++;
    else
        ex->tc_rejected++;
    uint8_t p[3];
    ts_put_u16(p, tc->opcode);
    p[2] = (uint8_t)st;
    (void)ts_tm_push(&ex->tm, TS_TM_EXEC_TC_ACK, 0, ex->t_us, p, sizeof p);
    return st;
}

ts_status_t ts_exec_tc_immediate(ts_exec_t *ex, const ts_tc_t *tc)
{
    if (!ex || !tc)
        return TS_ERR_ARG;
    return dispatch(ex, tc);
}

ts_status_t ts_exec_tc_timetag(ts_exec_t *ex, const ts_tc_t *tc)
{
    if (!ex || !tc)
        return TS_ERR_ARG;
    return ts_ttq_insert(&ex->ttq, tc, ex->t_us);
}

static void housekeeping(ts_exec_t *ex)
{
    uint8_t p[40];
    size_t n = 0;
    uint32_t task_errors = 0;
    for (uint8_t i = 0; i < ex->n_tasks; i++)
        task_errors += ex->task_stats[i].errors;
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

ts_status_t ts_exec_step(ts_exec_t *ex, ts_time_us_t t_us)
{
    if (!ex)
        return TS_ERR_ARG;
    if (ex->started && t_us <= ex->t_us) {
        ex->time_errors++;
        return TS_ERR_TIME;
    }
    ex->started = true;
    ex->t_us = t_us;
    ts_tc_t tc;
    while (ts_ttq_pop_due(&ex->ttq, t_us, &tc) == TS_OK) {
        if (dispatch(ex, &tc) == TS_OK)
            ex->ttq.executed++;
        else
            ex->ttq.failed++;
    }
    ts_status_t worst = TS_OK;
    for (uint8_t i = 0; i < ex->n_tasks; i++) {
        const ts_task_t *tk = &ex->tasks[i];
        if ((ex->frame + tk->divisor - tk->offset) % tk->divisor != 0)
            continue;
        const uint32_t i0 = ex->icount ? ex->icount() : 0u;
        ts_status_t st = tk->fn(tk->ctx, ex, t_us);
        if (ex->icount) {
            const uint32_t d = ex->icount() - i0;
            ex->task_instr_sum[i] += d;
            if (d > ex->task_instr_max[i])
                ex->task_instr_max[i] = d;
        }
        ts_task_stats_t *s = &ex->task_stats[i];
        s->runs++;
        s->last = st;
        if (st != TS_OK) {
            s->errors++;
            worst = st;
        }
    }
    if (ex->hk_divisor && ex->frame % ex->hk_divisor == 0)
        housekeeping(ex);
    ex->frame++;
    return worst;
}
