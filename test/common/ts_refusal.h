/* "A refused telecommand changes nothing": compare an application's state block with a copy
 * taken before the telecommand, except the refusal bookkeeping a refusal may update (the
 * executive's tc_rejected and telemetry buffer with the TC_ACK, the time-tag queue's refusal
 * counters, the INTERBALL orbit's uplinks_refused). Shared by the unit sweep
 * (test_app_tc_sweep.c) and the fuzz target app_tc. */
#ifndef TS_REFUSAL_H
#define TS_REFUSAL_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include "topspin/app.h"
#include "topspin/app_interball.h"

/* Offset of the first byte of mem that differs from before outside the bookkeeping, or
 * SIZE_MAX when none does. before is modified (the bookkeeping is copied into it). */
static inline size_t ts_refusal_changed_byte(const ts_app_ops_t *app, void *mem,
                                             unsigned char *before)
{
    const unsigned char *now = (const unsigned char *)mem;
    ts_exec_t *ex = app->exec(mem);
    struct {
        const void *p;
        size_t len;
    } keep[4] = {{&ex->tm, sizeof ex->tm},
                 {&ex->tc_rejected, sizeof ex->tc_rejected},
                 {&ex->ttq.rejected_full, 3 * sizeof ex->ttq.rejected_full},
                 {NULL, 0}};
    if (strcmp(app->name, "interball") == 0) {
        keep[3].p = &((const ts_interball_app_t *)mem)->orbit.state.uplinks_refused;
        keep[3].len = sizeof(uint32_t);
    }
    for (size_t i = 0; i < 4 && keep[i].p; i++) {
        size_t off = (size_t)((const unsigned char *)keep[i].p - now);
        memcpy(&before[off], &now[off], keep[i].len);
    }
    if (memcmp(before, now, app->mem_bytes) == 0)
        return SIZE_MAX;
    for (size_t i = 0; i < app->mem_bytes; i++)
        if (before[i] != now[i])
            return i;
    return SIZE_MAX;
}

#endif
