/* Gated pulse-train rate estimator (Lopes et al. eq 2, with the dt_min/dt_max gate and
 * re-initialisation of PROBLEM 3) and the SCD1 toggle-bit estimator built on it (eq 1). */
#include <string.h>
#include "topspin/spincoil.h"

static bool config_ok(const ts_spincoil_pulse_config_t *c)
{
    return c && c->revs_per_event > 0.0 && c->dt_min_us > 0 && c->dt_max_us > c->dt_min_us &&
           c->adapt_tol >= 0.0 && c->adapt_tol <= 0.5 && c->window >= 1u &&
           c->window <= TS_SPINCOIL_PULSE_WINDOW && c->min_intervals >= 1u &&
           c->min_intervals <= c->window && c->max_rejects >= 1u && c->timeout_us > 0;
}

void ts_spincoil_pulse_reset(ts_spincoil_pulse_state_t *s)
{
    (void)memset(s, 0, sizeof *s);
}

ts_status_t ts_spincoil_pulse_init(ts_spincoil_pulse_state_t *s,
                                   const ts_spincoil_pulse_config_t *c)
{
    if (!s || !config_ok(c)) {
        return TS_ERR_ARG;
    }
    ts_spincoil_pulse_reset(s);
    return TS_OK;
}

/* Clear the window but keep the counters (re-initialisation, Lopes PROBLEM 3). */
static void clear_window(ts_spincoil_pulse_state_t *s)
{
    s->head = 0;
    s->n = 0;
    s->sum_us = 0;
    s->consecutive_rejects = 0;
    s->ever_accepted = false;
}

void ts_spincoil_pulse_gate(const ts_spincoil_pulse_state_t *s, const ts_spincoil_pulse_config_t *c,
                            ts_time_us_t *lo_us, ts_time_us_t *hi_us)
{
    ts_time_us_t lo = c->dt_min_us, hi = c->dt_max_us;
    if (c->adapt_tol > 0.0 && s->n >= c->min_intervals) {
        double mean = (double)s->sum_us / (double)s->n;
        ts_time_us_t a_lo = (ts_time_us_t)(mean * (1.0 - c->adapt_tol));
        ts_time_us_t a_hi = (ts_time_us_t)(mean * (1.0 + c->adapt_tol));
        lo = a_lo > lo ? a_lo : lo;
        hi = a_hi < hi ? a_hi : hi;
    }
    *lo_us = lo;
    *hi_us = hi;
}

/* With adaptive gates, a window is trusted only when every interval in it lies within
 * (1 -/+ tol) of the mean: after a re-initialisation the window refills through the wide fixed
 * gates, and a missed event (a double interval) must not be averaged in. */
static bool window_consistent(const ts_spincoil_pulse_state_t *s,
                              const ts_spincoil_pulse_config_t *c)
{
    if (c->adapt_tol <= 0.0 || s->n == 0u) {
        return true;
    }
    double mean = (double)s->sum_us / (double)s->n;
    for (uint8_t i = 0; i < s->n; i++) {
        double d = (double)s->intervals_us[(s->head + TS_SPINCOIL_PULSE_WINDOW - 1u - i) %
                                           TS_SPINCOIL_PULSE_WINDOW];
        if (d < mean * (1.0 - c->adapt_tol) || d > mean * (1.0 + c->adapt_tol)) {
            return false;
        }
    }
    return true;
}

static void push_interval(ts_spincoil_pulse_state_t *s, const ts_spincoil_pulse_config_t *c,
                          ts_time_us_t dt)
{
    if (s->n == c->window) {
        uint8_t oldest =
            (uint8_t)((s->head + TS_SPINCOIL_PULSE_WINDOW - s->n) % TS_SPINCOIL_PULSE_WINDOW);
        s->sum_us -= s->intervals_us[oldest];
        s->n--;
    }
    s->intervals_us[s->head] = dt;
    s->head = (uint8_t)((s->head + 1u) % TS_SPINCOIL_PULSE_WINDOW);
    s->n++;
    s->sum_us += dt;
}

/* A rejected event: count it and re-initialise after max_rejects in a row. */
static ts_spincoil_event_class_t reject(ts_spincoil_pulse_state_t *s,
                                        const ts_spincoil_pulse_config_t *c,
                                        ts_spincoil_event_class_t cls, ts_time_us_t t_ev)
{
    if (cls == TS_SPINCOIL_EVENT_EARLY) {
        s->rejected_early++;
    } else {
        s->restarted_late++;
    }
    s->consecutive_rejects++;
    if (cls == TS_SPINCOIL_EVENT_LATE) {
        s->ref_us = t_ev; /* a late event starts a new segment */
    }
    if (s->consecutive_rejects >= c->max_rejects) {
        clear_window(s);
        s->ref_us = t_ev;
        s->reinits++;
        return TS_SPINCOIL_EVENT_REINIT;
    }
    return cls;
}

static ts_spincoil_event_class_t classify(ts_spincoil_pulse_state_t *s,
                                          const ts_spincoil_pulse_config_t *c, ts_time_us_t t_ev)
{
    if (!s->have_ref) {
        s->have_ref = true;
        s->ref_us = t_ev;
        return TS_SPINCOIL_EVENT_FIRST;
    }
    ts_time_us_t lo, hi, dt = t_ev - s->ref_us;
    ts_spincoil_pulse_gate(s, c, &lo, &hi);
    if (dt < lo) {
        return reject(s, c, TS_SPINCOIL_EVENT_EARLY, t_ev);
    }
    if (dt > hi) {
        return reject(s, c, TS_SPINCOIL_EVENT_LATE, t_ev);
    }
    push_interval(s, c, dt);
    s->ref_us = t_ev;
    s->last_accept_us = t_ev;
    s->ever_accepted = true;
    s->consecutive_rejects = 0;
    s->accepted++;
    return TS_SPINCOIL_EVENT_ACCEPTED;
}

ts_status_t ts_spincoil_pulse_step(ts_spincoil_pulse_state_t *s,
                                   const ts_spincoil_pulse_config_t *c, ts_time_us_t t_us,
                                   const ts_spincoil_pulse_input_t *in,
                                   ts_spincoil_pulse_output_t *out)
{
    if (!s || !config_ok(c) || !in || !out) {
        return TS_ERR_ARG;
    }
    ts_status_t st = TS_OK;
    out->last_event = TS_SPINCOIL_EVENT_NONE;
    if (in->event) {
        if (s->have_ref && in->t_event_us <= s->ref_us) {
            st = TS_ERR_INVALID_INPUT; /* time does not advance: ignore the event */
        } else {
            out->last_event = classify(s, c, in->t_event_us);
        }
    }
    bool fresh = s->ever_accepted && t_us - s->last_accept_us <= c->timeout_us;
    out->n_intervals = s->n;
    out->valid = fresh && s->n >= c->min_intervals && s->sum_us > 0 && window_consistent(s, c);
    if (out->valid) {
        s->rate_radps =
            6.28318530717958647692 * c->revs_per_event * (double)s->n / ((double)s->sum_us * 1e-6);
    }
    out->rate_radps = s->rate_radps;
    out->status = st;
    return st;
}

/* ---- toggle bit ---- */
void ts_spincoil_toggle_reset(ts_spincoil_toggle_state_t *s)
{
    (void)memset(s, 0, sizeof *s);
}

ts_status_t ts_spincoil_toggle_init(ts_spincoil_toggle_state_t *s,
                                    const ts_spincoil_toggle_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    ts_spincoil_toggle_reset(s);
    return ts_spincoil_pulse_init(&s->pulse, &c->pulse);
}

ts_status_t ts_spincoil_toggle_step(ts_spincoil_toggle_state_t *s,
                                    const ts_spincoil_toggle_config_t *c, ts_time_us_t t_us,
                                    const ts_spincoil_toggle_input_t *in,
                                    ts_spincoil_toggle_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    ts_spincoil_pulse_input_t ev = {false, in->t_us};
    ts_status_t st = TS_OK;
    if (in->valid && in->bit <= 1u) {
        /* every change of the bit marks 16 revolutions (the first reading only sets the level) */
        ev.event = s->have_bit && in->bit != s->prev_bit;
        s->prev_bit = in->bit;
        s->have_bit = true;
    } else if (in->valid) {
        st = TS_ERR_INVALID_INPUT; /* a bit is 0 or 1 */
    } else {
        /* no other case: nothing to do */
    }
    ts_spincoil_pulse_output_t po;
    (void)memset(&po, 0, sizeof po);
    ts_status_t st2 = ts_spincoil_pulse_step(&s->pulse, &c->pulse, t_us, &ev, &po);
    if (st == TS_OK) {
        st = st2;
    }
    out->valid = po.valid;
    out->rate_radps = po.rate_radps;
    out->n_intervals = po.n_intervals;
    out->toggled = ev.event;
    out->status = st;
    return st;
}
