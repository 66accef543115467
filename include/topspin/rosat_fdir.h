/* ROSAT sensor FDIR (issue 15): magnetometer liveness and range, sun-sensor liveness, gyro
 * consistency with the magnetometer-derived rate. The paper (Bollner et al. 1994, seed 002
 * L3198) gives the flight reaction (rate source selection by availability; gyros selectable
 * 3/2/1) but no detector or threshold: the ones here are ours, derived in docs/rosat.md s9.
 *
 * Magnetometer sample check (ts_rosat_fdir_mag, every frame, before the magnetometer rate):
 *   DEAD   no valid sample for mag_dead_us;
 *   STUCK  the last frozen_n samples are identical on all three axes (5 nT noise, 1 nT LSB:
 *          a live sensor repeats one axis with p ~ 0.06 per sample, three axes ~ 2e-4);
 *   CLAMP  an axis within clamp_margin_nT of the range: the configured range mag_range_nT, or a
 *          lower one learned when one axis alone sits frozen for frozen_n samples at
 *          >= pin_min_nT (a range switch stuck low); from then every sample reaching it is one;
 *   NORM   | |B_meas| - |B_model| | > norm_tol_nT (attitude-free: the norm needs no estimate).
 * A sample that is not DEAD/STUCK/CLAMP/NORM is usable; a refused one never reaches the
 * magnetometer rate or the attitude update.
 *
 * Sun-sensor liveness (ts_rosat_fdir_step): SUN_DEAD when no sun sample came for sun_dead_us
 * while the onboard geometry says sunlight and the predicted sun is inside the field of view.
 *
 * Frozen gyro (ts_rosat_fdir_step): a valid reading that repeats exactly for frozen_n samples
 * (angle random walk 0.05 arcsec/sqrt(s) = 7.7e-7 rad/s per 0.1 s sample in a double: a live
 * gyro never repeats) excludes the gyro at once, as (F1) does.
 *
 * Gyro consistency (ts_rosat_fdir_step): between two usable magnetometer samples the gyro
 * readings m_i (drift-corrected) and the composed rate are averaged; when the magnetometer rate
 * w_perp (perpendicular to B^, the same interval) arrives, gyro i with axis g_i gets
 *     r_i = mean(m_i) - g_i . w_perp - (g_i . B^)(B^ . mean(w))                        (F1)
 * (the part of g_i along B^ taken from the composed rate, which w_perp cannot give), evaluated
 * only when |g_i x B^| >= min_perp. |r_i| > gyro_tol_radps for gyro_n evaluations in a row
 * excludes gyro i (latched; the gyro-mask telecommand clears it): the rate source selection then
 * runs as with a failed gyro. Flags of the last evaluation are kept in the state; every flag
 * that comes up is counted in events (the application telemeters it). */
#ifndef TOPSPIN_ROSAT_FDIR_H
#define TOPSPIN_ROSAT_FDIR_H

#include <stdbool.h>
#include <stdint.h>
#include "topspin/base.h"
#include "topspin/status.h"
#include "topspin/time.h"

enum {
    TS_ROSAT_FDIR_MAG_DEAD = 1u << 0,
    TS_ROSAT_FDIR_MAG_STUCK = 1u << 1,
    TS_ROSAT_FDIR_MAG_CLAMP = 1u << 2,
    TS_ROSAT_FDIR_MAG_NORM = 1u << 3,
    TS_ROSAT_FDIR_SUN_DEAD = 1u << 4,
    TS_ROSAT_FDIR_GYRO_FAIL = 1u << 5, /* a gyro excluded by (F1) (gyro_failed_mask) */
    TS_ROSAT_FDIR_GYRO_LOST = 1u << 6, /* a configured gyro flags its samples invalid */
    TS_ROSAT_FDIR_FLAG_COUNT = 7
};

typedef struct {
    ts_time_us_t mag_dead_us; /* rosat.fdir_mag_dead_s */
    uint8_t frozen_n;         /* rosat.fdir_frozen_n, >= 2 (magnetometer and gyros) */
    double mag_range_nT;      /* rosat.mag_range_nT: sensor range per axis */
    double clamp_margin_nT;   /* rosat.fdir_mag_clamp_margin_nT */
    double pin_min_nT;        /* rosat.fdir_mag_pin_min_nT: a frozen axis this large is a clamp */
    double norm_tol_nT;       /* rosat.fdir_mag_norm_nT */
    ts_time_us_t sun_dead_us; /* rosat.fdir_sun_dead_s */
    double gyro_tol_radps;    /* rosat.fdir_gyro_dps */
    uint8_t gyro_n;           /* rosat.fdir_gyro_n, >= 1 */
    double min_perp;          /* |g x B^| below this: (F1) not evaluated */
} ts_rosat_fdir_config_t;

typedef struct {
    uint8_t flags;
    uint8_t gyro_failed_mask;
    uint32_t events[TS_ROSAT_FDIR_FLAG_COUNT]; /* rising edges per flag */
    /* magnetometer */
    bool mag_seen, have_prev;
    ts_time_us_t t_mag_seen_us;
    double b_prev_nT[3];
    uint8_t same_axis[3], same_all; /* consecutive repeats (saturating) */
    double clamp_nT;                /* the lowest range seen (configured or learned) */
    uint32_t mag_refused;
    /* sun sensor */
    bool sun_expected;
    ts_time_us_t t_sun_seen_us, t_expect_us;
    /* gyro consistency accumulators since the last usable magnetometer sample */
    double gyro_sum[TS_MAX_GYROS], w_sum[3];
    uint32_t n_acc;
    uint8_t acc_mask; /* gyros usable over the whole interval */
    uint8_t bad[TS_MAX_GYROS];
    double gyro_prev[TS_MAX_GYROS];   /* raw reading of the previous frame */
    uint8_t gyro_same[TS_MAX_GYROS];  /* consecutive exact repeats */
    double resid_radps[TS_MAX_GYROS]; /* last (F1) residual (0 when not evaluated) */
    uint32_t checks;
} ts_rosat_fdir_state_t;

typedef struct {
    bool valid;
    double b_body_nT[3];
    bool ref_valid;
    double b_ref_nT[3]; /* onboard model field (any frame: only its norm is used) */
} ts_rosat_fdir_mag_input_t;

typedef struct {
    bool sun_sample;   /* a sun-sensor sample arrived this frame */
    bool sun_expected; /* onboard geometry: sunlit and the predicted sun within the field of view */
    uint8_t n_gyro;
    bool gyro_valid[TS_MAX_GYROS]; /* the sensor's own flag */
    uint8_t gyro_used_mask;        /* usable gyros before the FDIR exclusion */
    double gyro_axis_body[TS_MAX_GYROS][3];
    double gyro_rate_radps[TS_MAX_GYROS]; /* drift-corrected */
    double gyro_raw_radps[TS_MAX_GYROS];  /* as read (frozen-output check) */
    double w_body_radps[3];               /* composed rate of this frame */
    bool mag_sampled;                     /* a usable magnetometer sample was taken */
    bool mag_new_rate;                    /* and it produced w_perp */
    double w_perp_body_radps[3];
    double b_unit_body[3];
} ts_rosat_fdir_input_t;

/* What one step decided (also kept in the state: the magnetometer check between steps reads it) */
typedef struct {
    uint8_t flags;            /* TS_ROSAT_FDIR_* */
    uint8_t gyro_failed_mask; /* gyros excluded (latched until the gyro-mask telecommand) */
} ts_rosat_fdir_output_t;

ts_status_t ts_rosat_fdir_init(ts_rosat_fdir_state_t *s, const ts_rosat_fdir_config_t *c);
void ts_rosat_fdir_reset(ts_rosat_fdir_state_t *s, const ts_rosat_fdir_config_t *c);
/* Check one frame's magnetometer sample; true when it is usable (flags updated). */
bool ts_rosat_fdir_mag(ts_rosat_fdir_state_t *s, const ts_rosat_fdir_config_t *c, ts_time_us_t t_us,
                       const ts_rosat_fdir_mag_input_t *in);
/* Sun liveness and gyro consistency for one frame; TS_ERR_ARG for NULL or n_gyro too big. */
ts_status_t ts_rosat_fdir_step(ts_rosat_fdir_state_t *s, const ts_rosat_fdir_config_t *c,
                               ts_time_us_t t_us, const ts_rosat_fdir_input_t *in,
                               ts_rosat_fdir_output_t *out);
/* Ground re-enables the gyros (gyro-mask telecommand): the exclusions are cleared. */
void ts_rosat_fdir_clear_gyros(ts_rosat_fdir_state_t *s);

#endif
