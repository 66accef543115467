/* INTERBALL TS pulse scheduler: the next "top of spin" instant (eq 11) for the platform's
 * microsecond timer, at most one per spin: after a pulse, the next one is searched at least half a
 * period later, so a corrected solution can neither double a pulse nor (beyond half a period)
 * drop one. A correction larger than jump_rad of spin phase is reported (re-acquisition). */
#include <math.h>
#include "topspin/tos.h"

void ts_tos_pulse_update(ts_tos_pulse_t *p, const ts_tos_solution_t *sol, ts_time_us_t t_us,
                         bool usable, double jump_rad, bool *jumped)
{
    *jumped = false;
    if (p->armed && t_us >= p->next_us) { /* the platform timer fired at next_us */
        p->last_us = p->next_us;
        p->have_last = true;
        p->fired++;
        p->armed = false;
    }
    if (!usable || !sol->valid || !(sol->x[1] < 0.0)) {
        p->armed = false;
        return;
    }
    double w = -sol->x[1];
    ts_time_us_t after = t_us;
    if (p->have_last) {
        ts_time_us_t half_us = (ts_time_us_t)(TS_PI / w * 1e6);
        if (p->last_us + half_us > after) {
            after = p->last_us + half_us;
        }
    }
    ts_time_us_t t_next;
    if (ts_tos_next_ts(sol, after, &t_next) != TS_OK) {
        p->armed = false;
        return;
    }
    if (p->armed && fabs((double)(t_next - p->next_us)) * 1e-6 * w > jump_rad) {
        *jumped = true;
        p->jumps++;
    }
    p->next_us = t_next;
    p->armed = true;
}
