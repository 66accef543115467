/* Spin-rate measurement for spinners with a one-axis digital sun sensor (DSS) and a three-axis
 * magnetometer (SCD1/SCD2 heritage; Lopes et al., "Attitude Determination of the Brazilian
 * Satellite SCD1", seed002 digest s6).
 *
 * Two estimators share one core, the gated pulse-train estimator (sc_pulse_*):
 * - DSS meridian crossings: one event per revolution;
 * - the SCD1 DSS extra bit that toggles every 16th crossing (Lopes eqs 1-2): one event per
 *   toggle = 16 revolutions.
 * The "magnetometer gyro" (Lopes PROBLEM 8) uses the zero crossings of both spin-plane
 * magnetometer axes (both signs) in a window of its own (below), unfolded with a coarse
 * reference rate and refused near aliasing.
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

/* ---- magnetometer gyro with aliasing detection and sub-harmonic refusal (issue 19) ----
 * Every crossing of the measured spin-plane field through a quarter angle (x = 0 or y = 0, both
 * signs: four per apparent revolution) enters a window of crossings. A window is cleared (a
 * "break") by a sample below b_min, a sample gap, a phase step near pi per sample, a reversal
 * of the apparent rotation or a crossing overdue by more than three quarter turns; a rate is
 * reported only from a full window (re-acquisition waits for a full clean window) when
 * - of the hypotheses "true period = P0 / k", k = 1, 2, 3 (P0: median interval between
 *   crossings of the same quarter), exactly one explains every crossing of the window as the
 *   next quarter turn (no unexplained crossing, no unexplained gap);
 * - the crossing phases fit one uniform rotation (residual <= resid_tol quarter turns), the two
 *   axes agree in rate (axis_rate_tol) and are 90 deg apart in phase (axis_phase_tol_rad);
 * - the rate differs from the last valid estimate, and from the last reference rate (held
 *   through eclipse), by at most max_accel * elapsed + step_margin (coil torque / I_z with a
 *   margin: a configured constant);
 * - it unfolds outside the aliasing bands (and agrees with a current reference within ref_tol).
 * Otherwise the output is "no rate" (valid false, rate 0) with the reason. */
#define SC_MAGGYRO_MAX_CROSS 64 /* crossings held in the window */

typedef enum {
    SC_MAG_OK = 0,
    SC_MAG_NO_DATA,      /* no usable sample pair yet, a sample gap, or an invalid sample */
    SC_MAG_LOW_FIELD,    /* spin-plane field below b_min: window cleared */
    SC_MAG_FILLING,      /* window not full since the last break */
    SC_MAG_AMBIGUOUS,    /* none, or more than one, of the k = 1, 2, 3 hypotheses explains it */
    SC_MAG_NONUNIFORM,   /* crossing phases do not fit one uniform rotation */
    SC_MAG_AXES,         /* the two axes disagree in rate or are not 90 deg apart */
    SC_MAG_RATE_STEP,    /* rate change since the last valid estimate beyond the physics bound */
    SC_MAG_REF_BOUND,    /* outside the bound around the held sun-sensor / toggle-bit rate */
    SC_MAG_REF_MISMATCH, /* unfolded rate disagrees with the current reference (ref_tol) */
    SC_MAG_ALIASING,     /* spin near a multiple of half the sampling rate */
    SC_MAG_NO_REF,       /* require_ref and no current reference */
    SC_MAG_REASON_COUNT
} sc_maggyro_reason_t;

typedef struct {
    ts_time_us_t sample_us;    /* nominal magnetometer sample period (> 0) */
    ts_time_us_t max_gap_us;   /* two samples further apart break the window (> 0) */
    double b_min_nT;           /* smallest spin-plane field for a usable sample pair (>= 0) */
    double min_perp_ratio;     /* and smallest spin-plane / total field, [0, 1): the gyro sees
                                  the spin against the in-plane field direction, whose azimuth
                                  turns at up to ~2 w_orbit |B| / |B_perp| */
    double alias_margin_rad;   /* refuse when the spin phase per sample is within this of
                                  0 or pi (mod 2 pi), (0, pi/2) */
    double ref_tol;            /* unfolded rate within this fraction of a current reference (> 0) */
    bool require_ref;          /* true: no rate without a current reference; false: assume the
                                  spin is below the Nyquist rate pi / sample */
    uint8_t axis_x, axis_y;    /* the two spin-plane magnetometer axes (0..2, distinct) */
    uint8_t window;            /* crossings of a full window, 8..SC_MAGGYRO_MAX_CROSS */
    double slot_tol;           /* hypothesis test: advance within this of a whole number of
                                  quarter turns, (0, 0.5) */
    double resid_tol;          /* uniform-rotation fit: largest residual, quarter turns, (0, 0.5) */
    double axis_rate_tol;      /* x and y rates agree within this fraction, > 0 */
    double axis_phase_tol_rad; /* x and y phases 90 deg apart within this, (0, pi/4) */
    double max_accel_radps2;   /* physics bound on the spin acceleration (>= 0) */
    double step_margin_radps;  /* measurement margin of the rate bounds (> 0) */
} sc_maggyro_config_t;

typedef struct {
    ts_time_us_t t_us[SC_MAGGYRO_MAX_CROSS]; /* ring of crossing times */
    uint8_t quarter[SC_MAGGYRO_MAX_CROSS];   /* their quarter angle along the apparent rotation */
    uint8_t head, n;
    int8_t dir; /* apparent rotation sense of the window (+1/-1) */
    double prev_b_nT[3];
    ts_time_us_t prev_us;
    bool have_prev;
    bool window_ok;          /* the full window passed every check at its last crossing */
    uint8_t reason;          /* sc_maggyro_reason_t of the last evaluation */
    uint8_t hypotheses;      /* hypotheses that explained the last full window */
    double window_radps;     /* unfolded rate of the last passed window */
    double apparent_radps;   /* apparent rate of the last fitted window */
    ts_time_us_t overdue_us; /* the window breaks when no crossing comes by this time */
    bool have_last;          /* last valid estimate (rate-step bound) */
    double last_radps;
    ts_time_us_t last_us;
    bool have_held_ref; /* last reference rate, held through eclipse */
    double held_ref_radps;
    ts_time_us_t held_ref_us;
    uint32_t breaks, refused[SC_MAG_REASON_COUNT];
} sc_maggyro_state_t;

typedef struct {
    bool valid;
    ts_time_us_t t_us;
    double b_body_nT[3];
    bool ref_valid; /* a coarse reference rate (DSS) is available */
    double ref_rate_radps;
} sc_maggyro_input_t;

/* Crossings of one step, for the crossing level of the gyro (sc_maggyro_cross_step). */
typedef struct {
    bool field_ok;  /* the step's sample pair was usable (else: break, with reason) */
    uint8_t reason; /* sc_maggyro_reason_t of the break when !field_ok */
    int8_t dir;     /* apparent rotation sense of the field, +1 / -1 */
    uint8_t n;      /* crossings in this step, 0..2, in time order */
    ts_time_us_t t_cross_us[2];
    uint8_t angle_quarter[2]; /* field angle at the crossing / (pi/2): 0 (y = 0, x > 0),
                                 1 (x = 0, y > 0), 2 (y = 0, x < 0), 3 (x = 0, y < 0) */
    bool ref_valid;
    double ref_rate_radps;
} sc_maggyro_cross_input_t;

typedef struct {
    bool valid;            /* a rate is reported */
    bool aliasing;         /* spin near a multiple of half the sampling rate: no rate reported */
    bool apparent_valid;   /* apparent (folded) rate of a fitted full window available */
    double apparent_radps; /* folded rate seen through the sampling, [0, pi/sample] */
    double rate_radps;     /* unfolded spin rate; 0 when not valid (never an old one) */
    uint8_t reason;        /* sc_maggyro_reason_t: SC_MAG_OK when valid */
    uint8_t hypotheses;    /* of k = 1, 2, 3, how many explained the last full window */
    uint8_t n_cross;       /* crossings in the window */
    ts_status_t status;
} sc_maggyro_output_t;

ts_status_t sc_maggyro_init(sc_maggyro_state_t *s, const sc_maggyro_config_t *c);
void sc_maggyro_reset(sc_maggyro_state_t *s);
/* One magnetometer sample: detect the quarter-angle crossings since the previous sample and run
 * the crossing level. */
ts_status_t sc_maggyro_step(sc_maggyro_state_t *s, const sc_maggyro_config_t *c, ts_time_us_t t_us,
                            const sc_maggyro_input_t *in, sc_maggyro_output_t *out);
/* The crossing level alone (tests build crossing sequences with it; the sample level calls it).
 * TS_ERR_INVALID_INPUT (and a break) for a crossing that does not advance in time or a bad
 * quarter/direction. */
ts_status_t sc_maggyro_cross_step(sc_maggyro_state_t *s, const sc_maggyro_config_t *c,
                                  ts_time_us_t t_us, const sc_maggyro_cross_input_t *in,
                                  sc_maggyro_output_t *out);
/* Aliasing test used by the gyro: spin phase per sample, wrapped to [0, pi], within margin of 0
 * or pi. Exposed for tests and the ground tools. */
bool sc_alias_risk(double rate_radps, ts_time_us_t sample_us, double margin_rad);
/* Unfold an apparent rate in [0, pi/sample] with a reference: the candidate n*ws +/- apparent
 * nearest to the reference (ws = 2 pi / sample). */
double sc_unfold_rate(double apparent_radps, double ref_radps, ts_time_us_t sample_us);

#endif
