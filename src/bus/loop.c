/* In-process loopback transport: two FIFOs of frames, one per direction. A receive on an empty
 * queue first calls the pump hook, so a single-threaded peer (the flight node in SIL) can process
 * what was sent to it and answer. */
#include <string.h>
#include "topspin/bus.h"

void ts_loop_init(ts_loop_t *lp)
{
    if (!lp) {
        return;
    }
    (void)memset(lp, 0, sizeof *lp);
    for (unsigned e = 0; e < 2u; e++) {
        lp->ends[e].loop = lp;
        lp->ends[e].end = e;
    }
}

static ts_status_t loop_send(void *ctx, const ts_can_frame_t *f)
{
    ts_loop_end_t *me = (ts_loop_end_t *)ctx;
    if (ts_can_frame_check(f) != TS_OK) {
        me->stats.tx_errors++;
        return TS_ERR_ARG;
    }
    ts_loop_queue_t *q = &me->loop->q[1u - me->end];
    if (q->used >= TS_LOOP_CAPACITY) {
        me->stats.dropped++;
        return TS_ERR_FULL;
    }
    q->frames[(q->head + q->used) % TS_LOOP_CAPACITY] = *f;
    q->used++;
    me->stats.tx_frames++;
    return TS_OK;
}

static ts_status_t loop_recv(void *ctx, ts_can_frame_t *f, int64_t timeout_us)
{
    ts_loop_end_t *me = (ts_loop_end_t *)ctx;
    ts_loop_queue_t *q = &me->loop->q[me->end];
    (void)timeout_us; /* nothing else can fill the queue: waiting would not help */
    if (q->used == 0u && me->loop->pump) {
        me->loop->pump(me->loop->pump_ctx, 1u - me->end);
    }
    if (q->used == 0u) {
        me->stats.timeouts++;
        return TS_ERR_EMPTY;
    }
    *f = q->frames[q->head];
    q->head = (q->head + 1u) % TS_LOOP_CAPACITY;
    q->used--;
    me->stats.rx_frames++;
    return TS_OK;
}

ts_can_transport_t ts_loop_transport(ts_loop_t *lp, unsigned end)
{
    ts_can_transport_t t = {NULL, loop_send, loop_recv, NULL};
    if (lp && end < 2u) {
        t.ctx = &lp->ends[end];
        t.stats = &lp->ends[end].stats;
    }
    return t;
}
