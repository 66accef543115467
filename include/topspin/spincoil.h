/* Module spincoil (src/adcs/spincoil/, docs/spincoil.md): SCD spin-rate measurement (below,
 * "spin-rate measurement"), SCD2 spin-rate control and SCD spin-axis coil manoeuvres (Carrara &
 * Guedes, "Attitude Control Aspects for SCD1 and SCD2", seed002 digest s3).
 *
 * 1. Spin-plane coil switching (ts_spincoil_switch_*): the software version of the SCD2 switching
 *    electronics. Each spin-plane coil (main, backup: selected by telecommand) with unit axis c
 *    in the spin plane is driven by the magnetometer component b = B . (s x c) along the axis
 *    orthogonal to the coil axis and to the spin axis s (the direction of the spin angular
 *    velocity). With m = nu m_s c the spin torque is T . s = nu m_s (c x B) . s =
 *    nu m_s B . (s x c) = nu m_s b, so Table 1 of the paper reduces to nu = +sign(b) (spin up) /
 * -sign(b) (spin down) while the hysteresis gate is open: on when |b| >= B_on (120 mG), off when
 * |b| < B_off (60 mG). The gate gives theta_on = asin(B_on/B_x), theta_off = asin(B_off/B_x) of eqs
 * 9a-b. Sampled at period dt, a decision holds for the whole sample; with lead = true the decision
 *    uses b half a sample ahead, which centres the switching delay on zero (torque loss second
 *    order in w dt instead of first order; docs/spincoil.md s3): the field vector turned by
 *    -w dt/2 about the spin axis when the spin rate is known (exact for the rotating field),
 *    else b extrapolated linearly from the previous sample (overshoots near a peak). A sign flip of
 * b while on (possible when w dt is large) is treated as the passage through zero that the
 *    continuous electronics would have seen.
 * 2. Spin-rate autonomy (ts_spincoil_auto_*): enable the electronics (spin up) below 28 rpm,
 * disable at 32 rpm (thresholds by telecommand), from the sun-sensor rate; while the rate is
 * invalid the electronics are inhibited (the hysteresis memory is kept).
 * 3. Spin-axis manoeuvre executor (ts_spincoil_mnv_*): a segment (manoeuvre id, polarity u in
 * {-1,0,1}, duration) drives the axial coil with dipole u m_c along s (eq 2: T = (m_r + u m_c) s x
 * B) from its execution time for its duration. Segments arrive as time-tagged telecommands through
 * the executive's TTQ, singly or as blocks of up to 10 contiguous segments (a 18 h manoeuvre
 * switches ~45 times, more than the 32 TTQ slots hold as single commands); an abort telecommand
 * removes the queued ones and releases the coil.
 */
#ifndef TOPSPIN_SPINCOIL_H
#define TOPSPIN_SPINCOIL_H

#include <stdbool.h>
#include <stdint.h>
#include "topspin/status.h"
#include "topspin/time.h"

/* ==== spin-rate measurement (formerly spinrate.h) ====
 * Spin-rate measurement for spinners with a one-axis digital sun sensor (DSS) and a three-axis
 * magnetometer (SCD1/SCD2 heritage; Lopes et al., "Attitude Determination of the Brazilian
 * Satellite SCD1", seed002 digest s6).
 *
 * Two estimators share one core, the gated pulse-train estimator (ts_spincoil_pulse_*):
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
#define TS_SPINCOIL_PULSE_WINDOW 32 /* maximum number of intervals in the averaging window */
#define TS_SPINCOIL_RPM_TO_RADPS (6.28318530717958647692 / 60.0)

/* ---- gated pulse-train estimator (Lopes eq 2) ---- */
typedef struct {
    double revs_per_event;   /* K: 1 (meridian crossing), 16 (SCD1 toggle bit) */
    ts_time_us_t dt_min_us;  /* fixed gate: shortest accepted interval (> 0) */
    ts_time_us_t dt_max_us;  /* fixed gate: longest accepted interval (> dt_min_us) */
    double adapt_tol;        /* 0: fixed gates; else gates (1 -/+ tol) * mean interval, [0, 0.5] */
    uint8_t window;          /* intervals averaged, 1..TS_SPINCOIL_PULSE_WINDOW */
    uint8_t min_intervals;   /* intervals needed before a rate is reported, 1..window */
    uint8_t max_rejects;     /* consecutive rejected events before re-initialisation, >= 1 */
    ts_time_us_t timeout_us; /* rate invalid when no event was accepted for this long (> 0) */
} ts_spincoil_pulse_config_t;

typedef struct {
    ts_time_us_t intervals_us[TS_SPINCOIL_PULSE_WINDOW]; /* ring of accepted intervals */
    uint8_t head, n;
    int64_t sum_us;      /* sum of the n intervals held */
    ts_time_us_t ref_us; /* last accepted event (segment reference) */
    bool have_ref;       /* a reference exists */
    bool ever_accepted;  /* at least one interval since the last (re-)initialisation */
    ts_time_us_t last_accept_us;
    double rate_radps; /* last reported rate (held while not valid) */
    uint8_t consecutive_rejects;
    uint32_t accepted, rejected_early, restarted_late, reinits;
} ts_spincoil_pulse_state_t;

typedef struct {
    bool event;              /* an event happened */
    ts_time_us_t t_event_us; /* its time */
} ts_spincoil_pulse_input_t;

typedef enum {
    TS_SPINCOIL_EVENT_NONE = 0,
    TS_SPINCOIL_EVENT_FIRST,    /* first event: segment reference only */
    TS_SPINCOIL_EVENT_ACCEPTED, /* inside the gate: interval added */
    TS_SPINCOIL_EVENT_EARLY,    /* before dt_min: rejected as spurious */
    TS_SPINCOIL_EVENT_LATE,     /* after dt_max: new segment */
    TS_SPINCOIL_EVENT_REINIT /* too many rejects: window cleared, this event is the new reference */
} ts_spincoil_event_class_t;

typedef struct {
    bool valid;          /* a rate is reported */
    double rate_radps;   /* K * 2 pi * n / sum (held at the last value when not valid) */
    uint8_t n_intervals; /* intervals in the window */
    ts_spincoil_event_class_t last_event;
    ts_status_t status;
} ts_spincoil_pulse_output_t;

ts_status_t ts_spincoil_pulse_init(ts_spincoil_pulse_state_t *s,
                                   const ts_spincoil_pulse_config_t *c);
void ts_spincoil_pulse_reset(ts_spincoil_pulse_state_t *s);
/* One step: feed an event (if any) and evaluate validity at t_us. An event time that does not
 * advance (t_event <= t_ref) is refused with TS_ERR_INVALID_INPUT and changes nothing. */
ts_status_t ts_spincoil_pulse_step(ts_spincoil_pulse_state_t *s,
                                   const ts_spincoil_pulse_config_t *c, ts_time_us_t t_us,
                                   const ts_spincoil_pulse_input_t *in,
                                   ts_spincoil_pulse_output_t *out);
/* Gate [lo, hi] in force for the next event (fixed or adapted). */
void ts_spincoil_pulse_gate(const ts_spincoil_pulse_state_t *s, const ts_spincoil_pulse_config_t *c,
                            ts_time_us_t *lo_us, ts_time_us_t *hi_us);

/* ---- DSS toggle-bit estimator (SCD1 extra bit, Lopes eqs 1-2) ---- */
typedef struct {
    ts_spincoil_pulse_state_t pulse; /* K = 16 */
    uint8_t prev_bit;
    bool have_bit;
} ts_spincoil_toggle_state_t;

typedef struct {
    bool valid;        /* a DSS sample with a bit reading exists */
    uint8_t bit;       /* the extra bit (0/1) */
    ts_time_us_t t_us; /* time of the sample (or of the crossing that carried it) */
} ts_spincoil_toggle_input_t;

/* The toggle estimator's own config and output (issue 20): the pulse-train gates on toggle
 * intervals (revs_per_event 16 for the SCD1 bit). */
typedef struct {
    ts_spincoil_pulse_config_t pulse;
} ts_spincoil_toggle_config_t;

typedef struct {
    bool valid;          /* a rate is reported */
    double rate_radps;   /* held at the last value when not valid (as the pulse estimator) */
    uint8_t n_intervals; /* toggle intervals in the window */
    bool toggled;        /* the bit changed at this step */
    ts_status_t status;
} ts_spincoil_toggle_output_t;

ts_status_t ts_spincoil_toggle_init(ts_spincoil_toggle_state_t *s,
                                    const ts_spincoil_toggle_config_t *c);
void ts_spincoil_toggle_reset(ts_spincoil_toggle_state_t *s);
ts_status_t ts_spincoil_toggle_step(ts_spincoil_toggle_state_t *s,
                                    const ts_spincoil_toggle_config_t *c, ts_time_us_t t_us,
                                    const ts_spincoil_toggle_input_t *in,
                                    ts_spincoil_toggle_output_t *out);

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
#define TS_SPINCOIL_MAGGYRO_MAX_CROSS 64 /* crossings held in the window */

typedef enum {
    TS_SPINCOIL_MAG_OK = 0,
    TS_SPINCOIL_MAG_NO_DATA,    /* no usable sample pair yet, a sample gap, or an invalid sample */
    TS_SPINCOIL_MAG_LOW_FIELD,  /* spin-plane field below b_min: window cleared */
    TS_SPINCOIL_MAG_FILLING,    /* window not full since the last break */
    TS_SPINCOIL_MAG_AMBIGUOUS,  /* none, or more than one, of the k = 1, 2, 3 hypotheses explains it
                                 */
    TS_SPINCOIL_MAG_NONUNIFORM, /* crossing phases do not fit one uniform rotation */
    TS_SPINCOIL_MAG_AXES,       /* the two axes disagree in rate or are not 90 deg apart */
    TS_SPINCOIL_MAG_RATE_STEP, /* rate change since the last valid estimate beyond the physics bound
                                */
    TS_SPINCOIL_MAG_REF_BOUND, /* outside the bound around the held sun-sensor / toggle-bit rate */
    TS_SPINCOIL_MAG_REF_MISMATCH, /* unfolded rate disagrees with the current reference (ref_tol) */
    TS_SPINCOIL_MAG_ALIASING,     /* spin near a multiple of half the sampling rate */
    TS_SPINCOIL_MAG_NO_REF,       /* require_ref and no current reference */
    TS_SPINCOIL_MAG_REASON_COUNT
} ts_spincoil_maggyro_reason_t;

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
    uint8_t window;            /* crossings of a full window, 8..TS_SPINCOIL_MAGGYRO_MAX_CROSS */
    double slot_tol;           /* hypothesis test: advance within this of a whole number of
                                  quarter turns, (0, 0.5) */
    double resid_tol;          /* uniform-rotation fit: largest residual, quarter turns, (0, 0.5) */
    double axis_rate_tol;      /* x and y rates agree within this fraction, > 0 */
    double axis_phase_tol_rad; /* x and y phases 90 deg apart within this, (0, pi/4) */
    double max_accel_radps2;   /* physics bound on the spin acceleration (>= 0) */
    double step_margin_radps;  /* measurement margin of the rate bounds (> 0) */
} ts_spincoil_maggyro_config_t;

typedef struct {
    ts_time_us_t t_us[TS_SPINCOIL_MAGGYRO_MAX_CROSS]; /* ring of crossing times */
    uint8_t quarter[TS_SPINCOIL_MAGGYRO_MAX_CROSS];   /* their quarter angle along the apparent
                                                         rotation */
    uint8_t head, n;
    int8_t dir; /* apparent rotation sense of the window (+1/-1) */
    double prev_b_nT[3];
    ts_time_us_t prev_us;
    bool have_prev;
    bool window_ok;          /* the full window passed every check at its last crossing */
    uint8_t reason;          /* ts_spincoil_maggyro_reason_t of the last evaluation */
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
    uint32_t breaks, refused[TS_SPINCOIL_MAG_REASON_COUNT];
} ts_spincoil_maggyro_state_t;

typedef struct {
    bool valid;
    ts_time_us_t t_us;
    double b_body_nT[3];
    bool ref_valid; /* a coarse reference rate (DSS) is available */
    double ref_rate_radps;
} ts_spincoil_maggyro_input_t;

/* Crossings of one step, for the crossing level of the gyro (ts_spincoil_maggyro_cross_step). */
typedef struct {
    bool field_ok;  /* the step's sample pair was usable (else: break, with reason) */
    uint8_t reason; /* ts_spincoil_maggyro_reason_t of the break when !field_ok */
    int8_t dir;     /* apparent rotation sense of the field, +1 / -1 */
    uint8_t n;      /* crossings in this step, 0..2, in time order */
    ts_time_us_t t_cross_us[2];
    uint8_t angle_quarter[2]; /* field angle at the crossing / (pi/2): 0 (y = 0, x > 0),
                                 1 (x = 0, y > 0), 2 (y = 0, x < 0), 3 (x = 0, y < 0) */
    bool ref_valid;
    double ref_rate_radps;
} ts_spincoil_maggyro_cross_input_t;

typedef struct {
    bool valid;            /* a rate is reported */
    bool aliasing;         /* spin near a multiple of half the sampling rate: no rate reported */
    bool apparent_valid;   /* apparent (folded) rate of a fitted full window available */
    double apparent_radps; /* folded rate seen through the sampling, [0, pi/sample] */
    double rate_radps;     /* unfolded spin rate; 0 when not valid (never an old one) */
    uint8_t reason;        /* ts_spincoil_maggyro_reason_t: TS_SPINCOIL_MAG_OK when valid */
    uint8_t hypotheses;    /* of k = 1, 2, 3, how many explained the last full window */
    uint8_t n_cross;       /* crossings in the window */
    ts_status_t status;
} ts_spincoil_maggyro_output_t;

ts_status_t ts_spincoil_maggyro_init(ts_spincoil_maggyro_state_t *s,
                                     const ts_spincoil_maggyro_config_t *c);
void ts_spincoil_maggyro_reset(ts_spincoil_maggyro_state_t *s);
/* One magnetometer sample: detect the quarter-angle crossings since the previous sample and run
 * the crossing level. */
ts_status_t ts_spincoil_maggyro_step(ts_spincoil_maggyro_state_t *s,
                                     const ts_spincoil_maggyro_config_t *c, ts_time_us_t t_us,
                                     const ts_spincoil_maggyro_input_t *in,
                                     ts_spincoil_maggyro_output_t *out);
/* The crossing level alone (tests build crossing sequences with it; the sample level calls it).
 * TS_ERR_INVALID_INPUT (and a break) for a crossing that does not advance in time or a bad
 * quarter/direction. */
ts_status_t ts_spincoil_maggyro_cross_step(ts_spincoil_maggyro_state_t *s,
                                           const ts_spincoil_maggyro_config_t *c, ts_time_us_t t_us,
                                           const ts_spincoil_maggyro_cross_input_t *in,
                                           ts_spincoil_maggyro_output_t *out);
/* Aliasing test used by the gyro: spin phase per sample, wrapped to [0, pi], within margin of 0
 * or pi. Exposed for tests and the ground tools. */
bool ts_spincoil_alias_risk(double rate_radps, ts_time_us_t sample_us, double margin_rad);
/* Unfold an apparent rate in [0, pi/sample] with a reference: the candidate n*ws +/- apparent
 * nearest to the reference (ws = 2 pi / sample). */
double ts_spincoil_unfold_rate(double apparent_radps, double ref_radps, ts_time_us_t sample_us);

/* ==== spin-plane coil, bias, autonomy, manoeuvres ==== */
#define TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS 100.0 /* 1 mG = 1e-7 T = 100 nT */

/* ---- spin-plane coil switching electronics ---- */
enum { TS_SPINCOIL_COIL_MAIN = 0, TS_SPINCOIL_COIL_BACKUP = 1, TS_SPINCOIL_N_PLANE_COILS = 2 };

typedef struct {
    double spin_axis_body[3]; /* unit direction of the spin angular velocity */
    double coil_axis_body[TS_SPINCOIL_N_PLANE_COILS][3]; /* unit coil axes, in the spin plane */
    double m_s_Am2;                                      /* coil moment (SCD2: 4 A m^2), > 0 */
    double b_on_nT;         /* activation threshold (120 mG = 12000 nT) */
    double b_off_nT;        /* release threshold (60 mG = 6000 nT), < b_on */
    bool lead;              /* half-sample lead compensation */
    ts_time_us_t sample_us; /* decision period (> 0) */
} ts_spincoil_switch_config_t;

typedef struct {
    uint8_t coil;     /* selected coil (TS_SPINCOIL_COIL_MAIN / TS_SPINCOIL_COIL_BACKUP) */
    bool on;          /* gate open */
    int8_t polarity;  /* nu of the open gate, 0 when closed */
    double prev_b_nT; /* previous control-axis sample (lead) */
    bool have_prev;
    uint32_t activations;
    ts_time_us_t t_last_us; /* time of the last step */
} ts_spincoil_switch_state_t;

typedef struct {
    bool valid;          /* magnetometer sample valid */
    double b_body_nT[3]; /* field in body axes */
    bool enable;         /* electronics enabled (autonomy or telecommand) */
    int8_t direction;    /* +1 spin up, -1 spin down */
    bool rate_valid;     /* spin rate known (for the rotation lead) */
    double rate_radps;   /* spin rate about spin_axis_body */
} ts_spincoil_switch_input_t;

typedef struct {
    double dipole_Am2[TS_SPINCOIL_N_PLANE_COILS]; /* signed moment along each coil axis */
    int8_t polarity;                              /* nu */
    double b_ctrl_nT;                             /* control-axis field of the selected coil */
    ts_status_t status;
} ts_spincoil_switch_output_t;

ts_status_t ts_spincoil_switch_init(ts_spincoil_switch_state_t *s,
                                    const ts_spincoil_switch_config_t *c);
void ts_spincoil_switch_reset(ts_spincoil_switch_state_t *s);
/* Select the main or the backup coil (gate closed, the other coil off). */
ts_status_t ts_spincoil_switch_select(ts_spincoil_switch_state_t *s, uint8_t coil);
/* Invalid field, or disabled: both coils off, gate closed, TS_ERR_INVALID_INPUT for bad input. */
ts_status_t ts_spincoil_switch_step(ts_spincoil_switch_state_t *s,
                                    const ts_spincoil_switch_config_t *c, ts_time_us_t t_us,
                                    const ts_spincoil_switch_input_t *in,
                                    ts_spincoil_switch_output_t *out);

/* ---- spin-plane magnetometer bias (for the switch and the magnetometer gyro) ----
 * While the body spins, the spin-plane components of the field in body axes turn at -w and
 * average to zero over whole turns, so a first-order low-pass of the spin-plane components is
 * the axis bias (Lopes et al. estimate the same offsets with a sinusoid fit; SCD1 flew with
 * x -16 mG, y +55 mG, comparable with the 60/120 mG gate). Ripple: B_perp / (w tau). The
 * estimate is frozen while the spin is below min_rate or unknown. */
typedef struct {
    double tau_s;           /* low-pass time constant, > 0 */
    ts_time_us_t sample_us; /* update period, > 0 */
    double min_rate_radps;  /* no update below this spin rate, > 0 */
    double spin_axis_body[3];
} ts_spincoil_bias_config_t;

typedef struct {
    double bias_nT[3];      /* spin-plane bias estimate (no component along the spin axis) */
    double age_s;           /* time integrated so far */
    ts_time_us_t t_last_us; /* time of the last step */
} ts_spincoil_bias_state_t;

typedef struct {
    bool valid;
    double b_body_nT[3];
    bool rate_valid;
    double rate_radps;
} ts_spincoil_bias_input_t;

typedef struct {
    bool converged;      /* age >= 3 tau: the estimate is applied */
    double bias_nT[3];   /* applied correction (zero until converged) */
    double b_corr_nT[3]; /* corrected sample */
} ts_spincoil_bias_output_t;

ts_status_t ts_spincoil_bias_init(ts_spincoil_bias_state_t *s, const ts_spincoil_bias_config_t *c);
void ts_spincoil_bias_reset(ts_spincoil_bias_state_t *s);
ts_status_t ts_spincoil_bias_step(ts_spincoil_bias_state_t *s, const ts_spincoil_bias_config_t *c,
                                  ts_time_us_t t_us, const ts_spincoil_bias_input_t *in,
                                  ts_spincoil_bias_output_t *out);

/* ---- spin-rate autonomy ---- */
typedef enum {
    TS_SPINCOIL_AUTO_OFF = 0,  /* electronics disabled */
    TS_SPINCOIL_AUTO_AUTO = 1, /* 28/32 rpm autonomy */
    TS_SPINCOIL_AUTO_UP = 2,   /* spin up by telecommand (no rate condition) */
    TS_SPINCOIL_AUTO_DOWN = 3, /* spin down by telecommand (no rate condition) */
    TS_SPINCOIL_AUTO_MODE_COUNT
} ts_spincoil_auto_mode_t;

typedef struct {
    double on_below_radps;  /* enable below this rate (28 rpm) */
    double off_above_radps; /* disable at or above this rate (32 rpm), > on_below */
} ts_spincoil_auto_config_t;

typedef struct {
    uint8_t mode; /* ts_spincoil_auto_mode_t */
    bool active;  /* hysteresis memory of the AUTO mode */
    uint32_t enables, disables;
    ts_time_us_t t_last_us; /* time of the last step */
} ts_spincoil_auto_state_t;

typedef struct {
    bool rate_valid;
    double rate_radps;
} ts_spincoil_auto_input_t;

typedef struct {
    bool enable;
    int8_t direction; /* +1 up, -1 down */
    bool inhibited;   /* AUTO active but the rate is invalid */
} ts_spincoil_auto_output_t;

ts_status_t ts_spincoil_auto_init(ts_spincoil_auto_state_t *s, const ts_spincoil_auto_config_t *c);
void ts_spincoil_auto_reset(ts_spincoil_auto_state_t *s);
ts_status_t ts_spincoil_auto_step(ts_spincoil_auto_state_t *s, const ts_spincoil_auto_config_t *c,
                                  ts_time_us_t t_us, const ts_spincoil_auto_input_t *in,
                                  ts_spincoil_auto_output_t *out);
/* Range check used by the telecommand: 0 < on < off <= 600 rpm. */
ts_status_t ts_spincoil_auto_config_check(const ts_spincoil_auto_config_t *c);

/* ---- spin-axis manoeuvre executor ---- */
#define TS_SPINCOIL_MNV_BLOCK_MAX 10 /* contiguous segments carried by one block telecommand */

typedef struct {
    double m_c_Am2;              /* axial coil moment (SCD1 6, SCD2 12 A m^2), > 0 */
    ts_time_us_t max_segment_us; /* longest accepted segment (> 0) */
} ts_spincoil_mnv_config_t;

typedef struct {
    int8_t polarity;     /* u: -1, 0 (coil off: a gap), +1 */
    uint32_t duration_s; /* > 0 */
} ts_spincoil_mnv_entry_t;

typedef struct {
    bool active;     /* a segment is driving (or, with u = 0, holding off) the coil */
    uint16_t id;     /* manoeuvre id of the last block */
    int8_t polarity; /* u of the active segment */
    ts_time_us_t t_end_us;
    ts_spincoil_mnv_entry_t block[TS_SPINCOIL_MNV_BLOCK_MAX]; /* the current block */
    uint8_t n, next; /* its entries; the next one to start */
    uint32_t segments_done, segments_started, aborts;
} ts_spincoil_mnv_state_t;

typedef struct {
    double dipole_Am2; /* signed moment along the spin axis */
    int8_t polarity;
    bool active;
} ts_spincoil_mnv_output_t;

ts_status_t ts_spincoil_mnv_init(ts_spincoil_mnv_state_t *s, const ts_spincoil_mnv_config_t *c);
void ts_spincoil_mnv_reset(ts_spincoil_mnv_state_t *s);
/* Commands reach the executor through its input (issue 20), applied at t_us before the step:
 * BLOCK starts a block of n (1..TS_SPINCOIL_MNV_BLOCK_MAX) contiguous segments (entry 0 now, each
 * next one when its predecessor ends; a single segment is a block of one). Every entry is checked
 * first (polarity -1/0/+1, duration in (0, max_segment_us]); a refused block changes nothing
 * (TS_ERR_RANGE). A new block replaces the active one. ABORT releases the coil now and drops the
 * rest of the block. */
typedef enum {
    TS_SPINCOIL_MNV_CMD_NONE = 0,
    TS_SPINCOIL_MNV_CMD_BLOCK = 1,
    TS_SPINCOIL_MNV_CMD_ABORT = 2
} ts_spincoil_mnv_cmd_t;

typedef struct {
    uint8_t cmd; /* ts_spincoil_mnv_cmd_t */
    uint16_t id; /* manoeuvre id (BLOCK) */
    uint8_t n;   /* entries (BLOCK) */
    ts_spincoil_mnv_entry_t entries[TS_SPINCOIL_MNV_BLOCK_MAX];
} ts_spincoil_mnv_input_t;

ts_status_t ts_spincoil_mnv_step(ts_spincoil_mnv_state_t *s, const ts_spincoil_mnv_config_t *c,
                                 ts_time_us_t t_us, const ts_spincoil_mnv_input_t *in,
                                 ts_spincoil_mnv_output_t *out);
/* Entries of the current block not started yet. */
uint8_t ts_spincoil_mnv_remaining(const ts_spincoil_mnv_state_t *s);

/* ---- telecommands (0x04xx) ---- */
enum {
    TS_SPINCOIL_TC_SET_MODE = 0x0401,        /* u8 ts_spincoil_auto_mode_t */
    TS_SPINCOIL_TC_SELECT_COIL = 0x0402,     /* u8 0 main, 1 backup */
    TS_SPINCOIL_TC_SET_RATE_LIMITS = 0x0403, /* f32 on_below_rpm, f32 off_above_rpm */
    TS_SPINCOIL_TC_SET_GATE = 0x0404,        /* f32 b_on_mG, f32 b_off_mG */
    TS_SPINCOIL_TC_MNV_SEGMENT = 0x0410, /* u16 id, i8 polarity, u32 duration_s  (time-tagged) */
    TS_SPINCOIL_TC_MNV_ABORT = 0x0411,   /* no data: remove queued segments, release the coil */
    TS_SPINCOIL_TC_MNV_BLOCK = 0x0412    /* u16 id, u8 n, n x (i8 polarity, u32 duration_s) */
};
#define TS_SPINCOIL_TC_MNV_SEGMENT_LEN 7
#define TS_SPINCOIL_TC_MNV_BLOCK_LEN(n) (3u + 5u * (unsigned)(n))

/* Encode/decode the manoeuvre segment telecommand data (big-endian). */
void ts_spincoil_tc_mnv_segment_encode(uint8_t data[TS_SPINCOIL_TC_MNV_SEGMENT_LEN], uint16_t id,
                                       int8_t polarity, uint32_t duration_s);
ts_status_t ts_spincoil_tc_mnv_segment_decode(const uint8_t *data, size_t len, uint16_t *id,
                                              int8_t *polarity, uint32_t *duration_s);
/* Block data: returns the length written, TS_SPINCOIL_TC_MNV_BLOCK_LEN(n) (<= TS_TC_MAX_DATA), or 0
 * when n is not 1..TS_SPINCOIL_MNV_BLOCK_MAX. */
size_t ts_spincoil_tc_mnv_block_encode(uint8_t *data, uint16_t id,
                                       const ts_spincoil_mnv_entry_t *entries, uint8_t n);
ts_status_t
ts_spincoil_tc_mnv_block_decode(const uint8_t *data, size_t len, uint16_t *id,
                                ts_spincoil_mnv_entry_t entries[TS_SPINCOIL_MNV_BLOCK_MAX],
                                uint8_t *n);

/* Telecommand handlers, one per part (issue 20). The application's table (app.h
 * ts_app_tc_dispatch) checks each opcode's length, then its values with the part's _tc_check
 * (TS_ERR_RANGE), and only then calls the handler; d holds the length the table allows.
 * - autonomy: SET_MODE (mode < TS_SPINCOIL_AUTO_MODE_COUNT; the AUTO hysteresis restarts off),
 *   SET_RATE_LIMITS (ts_spincoil_auto_config_check on the new limits);
 * - switch: SELECT_COIL (0 main, 1 backup; the switch state restarts), SET_GATE (b_on <= 1000 mG
 *   and a configuration ts_spincoil_switch_init accepts: 0 < b_off < b_on);
 * - manoeuvre executor: MNV_SEGMENT, MNV_BLOCK (decoded and checked entry by entry by the
 *   executor: a refused block changes nothing, TS_ERR_RANGE), MNV_ABORT; out as from the step.
 *   The queued segments of an abort are the executive's: the application removes them.
 * Any other opcode: TS_ERR_UNKNOWN_OPCODE. */
ts_status_t ts_spincoil_auto_tc_check(uint16_t opcode, const uint8_t *d, size_t len);
ts_status_t ts_spincoil_auto_tc(ts_spincoil_auto_state_t *s, ts_spincoil_auto_config_t *c,
                                ts_time_us_t t_us, uint16_t opcode, const uint8_t *d, size_t len);
ts_status_t ts_spincoil_switch_tc_check(const ts_spincoil_switch_config_t *c, uint16_t opcode,
                                        const uint8_t *d, size_t len);
ts_status_t ts_spincoil_switch_tc(ts_spincoil_switch_state_t *s, ts_spincoil_switch_config_t *c,
                                  ts_time_us_t t_us, uint16_t opcode, const uint8_t *d, size_t len);
ts_status_t ts_spincoil_mnv_tc(ts_spincoil_mnv_state_t *s, const ts_spincoil_mnv_config_t *c,
                               ts_time_us_t t_us, uint16_t opcode, const uint8_t *d, size_t len,
                               ts_spincoil_mnv_output_t *out);

#endif
