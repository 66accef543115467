/* SCD2 spin-rate control and SCD spin-axis coil manoeuvres (Carrara & Guedes, "Attitude Control
 * Aspects for SCD1 and SCD2", seed002 digest s3).
 *
 * 1. Spin-plane coil switching (sc_switch_*): the software version of the SCD2 switching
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
 * 2. Spin-rate autonomy (sc_auto_*): enable the electronics (spin up) below 28 rpm, disable at
 *    32 rpm (thresholds by telecommand), from the sun-sensor rate; while the rate is invalid the
 *    electronics are inhibited (the hysteresis memory is kept).
 * 3. Spin-axis manoeuvre executor (sc_mnv_*): a segment (manoeuvre id, polarity u in {-1,0,1},
 *    duration) drives the axial coil with dipole u m_c along s (eq 2: T = (m_r + u m_c) s x B)
 *    from its execution time for its duration. Segments arrive as time-tagged telecommands
 *    through the executive's TTQ, singly or as blocks of up to 10 contiguous segments (a
 *    18 h manoeuvre switches ~45 times, more than the 32 TTQ slots hold as single commands);
 *    an abort telecommand removes the queued ones and releases the coil.
 */
#ifndef TOPSPIN_SPINCOIL_H
#define TOPSPIN_SPINCOIL_H

#include <stdbool.h>
#include <stdint.h>
#include "topspin/exec.h" /* ts_ttq_t: layering exception, see tools/lint_layers.py */
#include "topspin/status.h"
#include "topspin/time.h"

#define SC_NANOTESLA_PER_MILLIGAUSS 100.0 /* 1 mG = 1e-7 T = 100 nT */

/* ---- spin-plane coil switching electronics ---- */
enum { SC_COIL_MAIN = 0, SC_COIL_BACKUP = 1, SC_N_PLANE_COILS = 2 };

typedef struct {
    double spin_axis_body[3];                   /* unit direction of the spin angular velocity */
    double coil_axis_body[SC_N_PLANE_COILS][3]; /* unit coil axes, in the spin plane */
    double m_s_Am2;                             /* coil moment (SCD2: 4 A m^2), > 0 */
    double b_on_nT;                             /* activation threshold (120 mG = 12000 nT) */
    double b_off_nT;                            /* release threshold (60 mG = 6000 nT), < b_on */
    bool lead;                                  /* half-sample lead compensation */
    ts_time_us_t sample_us;                     /* decision period (> 0) */
} sc_switch_config_t;

typedef struct {
    uint8_t coil;     /* selected coil (SC_COIL_MAIN / SC_COIL_BACKUP) */
    bool on;          /* gate open */
    int8_t polarity;  /* nu of the open gate, 0 when closed */
    double prev_b_nT; /* previous control-axis sample (lead) */
    bool have_prev;
    uint32_t activations;
} sc_switch_state_t;

typedef struct {
    bool valid;          /* magnetometer sample valid */
    double b_body_nT[3]; /* field in body axes */
    bool enable;         /* electronics enabled (autonomy or telecommand) */
    int8_t direction;    /* +1 spin up, -1 spin down */
    bool rate_valid;     /* spin rate known (for the rotation lead) */
    double rate_radps;   /* spin rate about spin_axis_body */
} sc_switch_input_t;

typedef struct {
    double dipole_Am2[SC_N_PLANE_COILS]; /* signed moment along each coil axis */
    int8_t polarity;                     /* nu */
    double b_ctrl_nT;                    /* control-axis field of the selected coil */
    ts_status_t status;
} sc_switch_output_t;

ts_status_t sc_switch_init(sc_switch_state_t *s, const sc_switch_config_t *c);
void sc_switch_reset(sc_switch_state_t *s);
/* Select the main or the backup coil (gate closed, the other coil off). */
ts_status_t sc_switch_select(sc_switch_state_t *s, uint8_t coil);
/* Invalid field, or disabled: both coils off, gate closed, TS_ERR_INVALID_INPUT for bad input. */
ts_status_t sc_switch_step(sc_switch_state_t *s, const sc_switch_config_t *c,
                           const sc_switch_input_t *in, sc_switch_output_t *out);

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
} sc_bias_config_t;

typedef struct {
    double bias_nT[3]; /* spin-plane bias estimate (no component along the spin axis) */
    double age_s;      /* time integrated so far */
} sc_bias_state_t;

typedef struct {
    bool valid;
    double b_body_nT[3];
    bool rate_valid;
    double rate_radps;
} sc_bias_input_t;

typedef struct {
    bool converged;      /* age >= 3 tau: the estimate is applied */
    double bias_nT[3];   /* applied correction (zero until converged) */
    double b_corr_nT[3]; /* corrected sample */
} sc_bias_output_t;

ts_status_t sc_bias_init(sc_bias_state_t *s, const sc_bias_config_t *c);
void sc_bias_reset(sc_bias_state_t *s);
ts_status_t sc_bias_step(sc_bias_state_t *s, const sc_bias_config_t *c, const sc_bias_input_t *in,
                         sc_bias_output_t *out);

/* ---- spin-rate autonomy ---- */
typedef enum {
    SC_AUTO_OFF = 0,  /* electronics disabled */
    SC_AUTO_AUTO = 1, /* 28/32 rpm autonomy */
    SC_AUTO_UP = 2,   /* spin up by telecommand (no rate condition) */
    SC_AUTO_DOWN = 3, /* spin down by telecommand (no rate condition) */
    SC_AUTO_MODE_COUNT
} sc_auto_mode_t;

typedef struct {
    double on_below_radps;  /* enable below this rate (28 rpm) */
    double off_above_radps; /* disable at or above this rate (32 rpm), > on_below */
} sc_auto_config_t;

typedef struct {
    uint8_t mode; /* sc_auto_mode_t */
    bool active;  /* hysteresis memory of the AUTO mode */
    uint32_t enables, disables;
} sc_auto_state_t;

typedef struct {
    bool rate_valid;
    double rate_radps;
} sc_auto_input_t;

typedef struct {
    bool enable;
    int8_t direction; /* +1 up, -1 down */
    bool inhibited;   /* AUTO active but the rate is invalid */
} sc_auto_output_t;

ts_status_t sc_auto_init(sc_auto_state_t *s, const sc_auto_config_t *c);
void sc_auto_reset(sc_auto_state_t *s);
ts_status_t sc_auto_step(sc_auto_state_t *s, const sc_auto_config_t *c, const sc_auto_input_t *in,
                         sc_auto_output_t *out);
/* Range check used by the telecommand: 0 < on < off <= 600 rpm. */
ts_status_t sc_auto_config_check(const sc_auto_config_t *c);

/* ---- spin-axis manoeuvre executor ---- */
#define SC_MNV_BLOCK_MAX 10 /* contiguous segments carried by one block telecommand */

typedef struct {
    double m_c_Am2;              /* axial coil moment (SCD1 6, SCD2 12 A m^2), > 0 */
    ts_time_us_t max_segment_us; /* longest accepted segment (> 0) */
} sc_mnv_config_t;

typedef struct {
    int8_t polarity;     /* u: -1, 0 (coil off: a gap), +1 */
    uint32_t duration_s; /* > 0 */
} sc_mnv_entry_t;

typedef struct {
    bool active;     /* a segment is driving (or, with u = 0, holding off) the coil */
    uint16_t id;     /* manoeuvre id of the last block */
    int8_t polarity; /* u of the active segment */
    ts_time_us_t t_end_us;
    sc_mnv_entry_t block[SC_MNV_BLOCK_MAX]; /* the current block */
    uint8_t n, next;                        /* its entries; the next one to start */
    uint32_t segments_done, segments_started, aborts;
} sc_mnv_state_t;

typedef struct {
    double dipole_Am2; /* signed moment along the spin axis */
    int8_t polarity;
    bool active;
} sc_mnv_output_t;

ts_status_t sc_mnv_init(sc_mnv_state_t *s, const sc_mnv_config_t *c);
void sc_mnv_reset(sc_mnv_state_t *s);
/* Start a block of n (1..SC_MNV_BLOCK_MAX) contiguous segments at t_us: entry 0 now, each next
 * one when its predecessor ends. Every entry is checked first (polarity -1/0/+1, duration in
 * (0, max_segment_us]); a refused block changes nothing. A new block replaces the active one. */
ts_status_t sc_mnv_block(sc_mnv_state_t *s, const sc_mnv_config_t *c, ts_time_us_t t_us,
                         uint16_t id, const sc_mnv_entry_t *entries, uint8_t n);
/* One segment: a block of one entry. */
ts_status_t sc_mnv_segment(sc_mnv_state_t *s, const sc_mnv_config_t *c, ts_time_us_t t_us,
                           uint16_t id, int8_t polarity, uint32_t duration_s);
/* Release the coil now and drop the rest of the block. */
void sc_mnv_abort(sc_mnv_state_t *s);
ts_status_t sc_mnv_step(sc_mnv_state_t *s, const sc_mnv_config_t *c, ts_time_us_t t_us,
                        sc_mnv_output_t *out);
/* Entries of the current block not started yet. */
uint8_t sc_mnv_remaining(const sc_mnv_state_t *s);

/* ---- telecommands (0x04xx) ---- */
enum {
    SC_TC_SET_MODE = 0x0401,        /* u8 sc_auto_mode_t */
    SC_TC_SELECT_COIL = 0x0402,     /* u8 0 main, 1 backup */
    SC_TC_SET_RATE_LIMITS = 0x0403, /* f32 on_below_rpm, f32 off_above_rpm */
    SC_TC_SET_GATE = 0x0404,        /* f32 b_on_mG, f32 b_off_mG */
    SC_TC_MNV_SEGMENT = 0x0410,     /* u16 id, i8 polarity, u32 duration_s  (time-tagged) */
    SC_TC_MNV_ABORT = 0x0411,       /* no data: remove queued segments, release the coil */
    SC_TC_MNV_BLOCK = 0x0412        /* u16 id, u8 n, n x (i8 polarity, u32 duration_s) */
};
#define SC_TC_MNV_SEGMENT_LEN 7
#define SC_TC_MNV_BLOCK_LEN(n) (3u + 5u * (unsigned)(n))

/* Encode/decode the manoeuvre segment telecommand data (big-endian). */
void sc_tc_mnv_segment_encode(uint8_t data[SC_TC_MNV_SEGMENT_LEN], uint16_t id, int8_t polarity,
                              uint32_t duration_s);
ts_status_t sc_tc_mnv_segment_decode(const uint8_t *data, size_t len, uint16_t *id,
                                     int8_t *polarity, uint32_t *duration_s);
/* Block data: returns the length written, SC_TC_MNV_BLOCK_LEN(n) (<= TS_TC_MAX_DATA), or 0 when
 * n is not 1..SC_MNV_BLOCK_MAX. */
size_t sc_tc_mnv_block_encode(uint8_t *data, uint16_t id, const sc_mnv_entry_t *entries, uint8_t n);
ts_status_t sc_tc_mnv_block_decode(const uint8_t *data, size_t len, uint16_t *id,
                                   sc_mnv_entry_t entries[SC_MNV_BLOCK_MAX], uint8_t *n);
/* Queued segment and block telecommands in the TTQ (a manoeuvre is in progress when this, the
 * active flag or the remaining entries are not zero). */
uint16_t sc_mnv_pending(const ts_ttq_t *q);

#endif
