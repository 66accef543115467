/* Spin-rate measurement for spinners with a one-axis digital sun sensor (DSS) and a three-axis
 * magnetometer (SCD1/SCD2 heritage; Lopes et al., "Attitude Determination of the Brazilian
 * Satellite SCD1", seed002 digest s6).
 *
 * Three estimators share one core, the gated pulse-train estimator (sc_pulse_*):
 * - DSS meridian crossings: one event per revolution;
 * - the SCD1 DSS extra bit that toggles every 16th crossing (Lopes eqs 1-2): one event per
 *   toggle = 16 revolutions;
 * - the "magnetometer gyro" (Lopes PROBLEM 8): rising zero crossings of each spin-plane
 *   magnetometer axis, interpolated between the two samples of opposite sign: one event per
 *   apparent revolution, unfolded with a coarse reference rate and refused near aliasing.
 *
 * Pulse-train estimator (Lopes eq 2): an event is accepted only when dt_min <= t_i - t_ref <=
 * dt_max, t_ref being the last accepted event. Early events are spurious and rejected (t_ref
 * kept); a late event (missed events, signal loss) restarts a segment (t_ref = t_i, no interval).
 * Eq 2, w = K sum_j (N_j - 1) / sum_j (t_Nj - t_1j), equals K * (number of accepted intervals) /
 * (sum of their durations), so the estimator keeps a sliding window of the last accepted
 * intervals. Within a segment the sum telescopes, so a single jittered event time cancels.
 * Re-initialisation: after max_rejects consecutive rejected events (gates no longer fit the
 * spin) the window is cleared and the next events rebuild it. Adaptive gates (adapt_tol > 0)
 * re-centre [dt_min, dt_max] on the current estimate, which the paper had to do by hand as the
 * spin decayed ("dt_min and dt_max must be retuned").
 *
 * Units: time in onboard microseconds (int64), rates in rad/s (rpm only in telemetry/CLI).
 */
#ifndef TOPSPIN_SPINRATE_H
#define TOPSPIN_SPINRATE_H

#include <stdbool.h>
#include <stdint.h>
#include "topspin/status.h"
#include "topspin/time.h"

#define SC_PULSE_WINDOW 32 /* maximum number of intervals in the averaging window */
#define SC_RPM_TO_RADPS (6.28318530717958647692 / 60.0)

/* ---- gated pulse-train estimator (Lopes eq 2) ---- */
typedef struct {
    double revs_per_event;   /* K: 1 (meridian crossing), 16 (SCD1 toggle bit) */
    ts_time_us_t dt_min_us;  /* fixed gate: shortest accepted interval (> 0) */
    ts_time_us_t dt_max_us;  /* fixed gate: longest accepted interval (> dt_min_us) */
    double adapt_tol;        /* 0: fixed gates; else gates (1 -/+ tol) * mean interval, [0, 0.5] */
    uint8_t window;          /* intervals averaged, 1..SC_PULSE_WINDOW */
    uint8_t min_intervals;   /* intervals needed before a rate is reported, 1..window */
    uint8_t max_rejects;     /* consecutive rejected events before re-initialisation, >= 1 */
    ts_time_us_t timeout_us; /* rate invalid when no event was accepted for this long (> 0) */
} sc_pulse_config_t;

typedef struct {
    ts_time_us_t intervals_us[SC_PULSE_WINDOW]; /* ring of accepted intervals */
    uint8_t head, n;
    int64_t sum_us;      /* sum of the n intervals held */
    ts_time_us_t ref_us; /* last accepted event (segment reference) */
    bool have_ref;       /* a reference exists */
    bool ever_accepted;  /* at least one interval since the last (re-)initialisation */
    ts_time_us_t last_accept_us;
    double rate_radps; /* last reported rate (held while not valid) */
    uint8_t consecutive_rejects;
    uint32_t accepted, rejected_early, restarted_late, reinits;
} sc_pulse_state_t;

typedef struct {
    bool event;              /* an event happened */
    ts_time_us_t t_event_us; /* its time */
} sc_pulse_input_t;

typedef enum {
    SC_EVENT_NONE = 0,
    SC_EVENT_FIRST,    /* first event: segment reference only */
    SC_EVENT_ACCEPTED, /* inside the gate: interval added */
    SC_EVENT_EARLY,    /* before dt_min: rejected as spurious */
    SC_EVENT_LATE,     /* after dt_max: new segment */
    SC_EVENT_REINIT    /* too many rejects: window cleared, this event is the new reference */
} sc_event_class_t;

typedef struct {
    bool valid;          /* a rate is reported */
    double rate_radps;   /* K * 2 pi * n / sum (held at the last value when not valid) */
    uint8_t n_intervals; /* intervals in the window */
    sc_event_class_t last_event;
    ts_status_t status;
} sc_pulse_output_t;

ts_status_t sc_pulse_init(sc_pulse_state_t *s, const sc_pulse_config_t *c);
void sc_pulse_reset(sc_pulse_state_t *s);
/* One step: feed an event (if any) and evaluate validity at t_us. An event time that does not
 * advance (t_event <= t_ref) is refused with TS_ERR_INVALID_INPUT and changes nothing. */
ts_status_t sc_pulse_step(sc_pulse_state_t *s, const sc_pulse_config_t *c, ts_time_us_t t_us,
                          const sc_pulse_input_t *in, sc_pulse_output_t *out);
/* Gate [lo, hi] in force for the next event (fixed or adapted). */
void sc_pulse_gate(const sc_pulse_state_t *s, const sc_pulse_config_t *c, ts_time_us_t *lo_us,
                   ts_time_us_t *hi_us);

/* ---- DSS toggle-bit estimator (SCD1 extra bit, Lopes eqs 1-2) ---- */
typedef struct {
    sc_pulse_state_t pulse; /* K = 16 */
    uint8_t prev_bit;
    bool have_bit;
} sc_toggle_state_t;

typedef struct {
    bool valid;        /* a DSS sample with a bit reading exists */
    uint8_t bit;       /* the extra bit (0/1) */
    ts_time_us_t t_us; /* time of the sample (or of the crossing that carried it) */
} sc_toggle_input_t;

ts_status_t sc_toggle_init(sc_toggle_state_t *s, const sc_pulse_config_t *c);
void sc_toggle_reset(sc_toggle_state_t *s);
ts_status_t sc_toggle_step(sc_toggle_state_t *s, const sc_pulse_config_t *c, ts_time_us_t t_us,
                           const sc_toggle_input_t *in, sc_pulse_output_t *out);

/* ---- magnetometer gyro with aliasing detection ---- */
typedef struct {
    sc_pulse_config_t pulse; /* gates on APPARENT intervals; revs_per_event = 1 */
    ts_time_us_t sample_us;  /* nominal magnetometer sample period (> 0) */
    ts_time_us_t max_gap_us; /* two samples further apart are not interpolated (> 0) */
    double b_min_nT;         /* smallest spin-plane field for a usable crossing (>= 0) */
    double alias_margin_rad; /* refuse when the spin phase per sample is within this of
                                0 or pi (mod 2 pi), (0, pi/2) */
    double ref_tol;          /* unfolded rate must be within this fraction of the reference */
    bool require_ref;        /* true: no rate without a reference; false: assume the spin is
                                below the Nyquist rate pi / sample when no reference */
    uint8_t axis_x, axis_y;  /* the two spin-plane magnetometer axes (0..2, distinct) */
} sc_maggyro_config_t;

typedef struct {
    sc_pulse_state_t px, py; /* rising zero crossings of each axis */
    double prev_b_nT[3];
    ts_time_us_t prev_us;
    bool have_prev;
    double rate_radps; /* last reported rate (held while not valid) */
} sc_maggyro_state_t;

typedef struct {
    bool valid;
    ts_time_us_t t_us;
    double b_body_nT[3];
    bool ref_valid; /* a coarse reference rate (DSS) is available */
    double ref_rate_radps;
} sc_maggyro_input_t;

typedef struct {
    bool valid;            /* a rate is reported */
    bool aliasing;         /* spin near a multiple of half the sampling rate: no rate reported */
    bool apparent_valid;   /* apparent (folded) rate available */
    double apparent_radps; /* folded rate seen through the sampling, [0, pi/sample] */
    double rate_radps;     /* unfolded spin rate (held when not valid) */
    ts_status_t status;
} sc_maggyro_output_t;

ts_status_t sc_maggyro_init(sc_maggyro_state_t *s, const sc_maggyro_config_t *c);
void sc_maggyro_reset(sc_maggyro_state_t *s);
ts_status_t sc_maggyro_step(sc_maggyro_state_t *s, const sc_maggyro_config_t *c, ts_time_us_t t_us,
                            const sc_maggyro_input_t *in, sc_maggyro_output_t *out);
/* Aliasing test used by the gyro: spin phase per sample, wrapped to [0, pi], within margin of 0
 * or pi. Exposed for tests and the ground tools. */
bool sc_alias_risk(double rate_radps, ts_time_us_t sample_us, double margin_rad);
/* Unfold an apparent rate in [0, pi/sample] with a reference: the candidate n*ws +/- apparent
 * nearest to the reference (ws = 2 pi / sample). */
double sc_unfold_rate(double apparent_radps, double ref_radps, ts_time_us_t sample_us);

#endif
