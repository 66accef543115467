/* Time-tagged command queue: fixed capacity, chronological, stable (rules in exec.h). */
#include <string.h>
#include "topspin/exec.h"

void ts_ttq_init(ts_ttq_t *q)
{
    (void)memset(q, 0, sizeof *q);
}

static bool tc_equal(const ts_tc_t *a, const ts_tc_t *b)
{
    return a->t_us == b->t_us && a->opcode == b->opcode && a->len == b->len &&
           memcmp(a->data, b->data, a->len) == 0;
}

ts_status_t ts_ttq_insert(ts_ttq_t *q, const ts_tc_t *tc, ts_time_us_t now_us)
{
    if (!q || !tc || tc->len > TS_TC_MAX_DATA) {
        return TS_ERR_ARG;
    }
    if (tc->t_us < now_us) {
        q->rejected_past++;
        return TS_ERR_TIME;
    }
    for (uint16_t i = 0; i < q->count; i++) {
        if (tc_equal(&q->items[i], tc)) {
            q->rejected_duplicate++;
            return TS_ERR_DUPLICATE;
        }
    }
    if (q->count >= TS_TTQ_CAPACITY) {
        q->rejected_full++;
        return TS_ERR_FULL;
    }
    /* insert after every item with t <= tc->t (stable for equal tags) */
    uint16_t pos = q->count;
    while (pos > 0u && q->items[pos - 1u].t_us > tc->t_us) {
        q->items[pos] = q->items[pos - 1u];
        q->req_seq[pos] = q->req_seq[pos - 1u];
        pos--;
    }
    q->items[pos] = *tc;
    q->req_seq[pos] = 0;
    q->count++;
    q->accepted++;
    return TS_OK;
}

ts_status_t ts_ttq_pop_due(ts_ttq_t *q, ts_time_us_t now_us, ts_tc_t *out)
{
    if (!q || !out) {
        return TS_ERR_ARG;
    }
    if (q->count == 0u || q->items[0].t_us > now_us) {
        return TS_ERR_EMPTY;
    }
    *out = q->items[0];
    q->popped_req = q->req_seq[0];
    (void)memmove(&q->items[0], &q->items[1], ((size_t)q->count - 1u) * sizeof q->items[0]);
    (void)memmove(&q->req_seq[0], &q->req_seq[1], ((size_t)q->count - 1u) * sizeof q->req_seq[0]);
    q->count--;
    return TS_OK;
}

ts_status_t ts_ttq_remove_at(ts_ttq_t *q, uint16_t i)
{
    if (!q || i >= q->count) {
        return TS_ERR_ARG;
    }
    const size_t n = (size_t)(q->count - i - 1u);
    (void)memmove(&q->items[i], &q->items[i + 1u], n * sizeof q->items[0]);
    (void)memmove(&q->req_seq[i], &q->req_seq[i + 1u], n * sizeof q->req_seq[0]);
    q->count--;
    return TS_OK;
}

uint16_t ts_ttq_remove_opcodes(ts_ttq_t *q, uint16_t first, uint16_t last)
{
    uint16_t kept = 0, removed = 0;
    for (uint16_t i = 0; i < q->count; i++) {
        if (q->items[i].opcode >= first && q->items[i].opcode <= last) {
            removed++;
        } else {
            q->req_seq[kept] = q->req_seq[i];
            q->items[kept++] = q->items[i];
        }
    }
    q->count = kept;
    return removed;
}

void ts_ttq_set_last_req(ts_ttq_t *q, const ts_tc_t *tc, uint16_t seq_ctrl)
{
    /* the inserted item is the last one equal to tc (stable order for equal time tags) */
    for (uint16_t i = q->count; i > 0u; i--) {
        if (tc_equal(&q->items[i - 1u], tc)) {
            q->req_seq[i - 1u] = seq_ctrl;
            return;
        }
    }
}

uint16_t ts_ttq_popped_req(const ts_ttq_t *q)
{
    return q->popped_req;
}
