/* ROSAT magnetometer-derived body rate (Bollner et al. 1994, seed 002 L3198; digest s2(e)).
 *
 * Derivation (the paper prints no equation; docs/rosat.md s2). With B_b = A_b_r B_r and the
 * kinematics dA_b_r/dt = -[w x] A_b_r (w = body rate in body axes, math.h conventions):
 *     dB_b/dt = -w x B_b + A_b_r dB_r/dt                                          (R1)
 * so  w x B_b = d,  d := A_b_r dB_r/dt - dB_b/dt.  Crossing with B_b from the left and using
 * B x (w x B) = w |B|^2 - B (B.w):
 *     w_perp = B_b x d / |B_b|^2,  w_perp = w - B^(B^.w)                          (R2)
 * The component of w along B is unobservable from the field alone.
 * Discrete form used here (two usable samples 1, 2, dt apart; second-order accurate at the
 * midpoint): B_b ~ (B_b1 + B_b2)/2, dB_b/dt ~ (B_b2 - B_b1)/dt,
 * A dB_r/dt ~ (A_1 + A_2)/2 (B_r2 - B_r1)/dt, with A_1, A_2 the attitude estimates at the samples.
 *
 * Sampling schedule: the unloading coils disturb the magnetometer (ROSAT: one usable reading
 * every 2 min), so a reading is usable only when the coils have been off for settle_us and at
 * least period_us after the previous usable one.
 *
 * Unobservability: with usable gyro axes g_i the rate is fully observed unless B is (nearly)
 * perpendicular to every gyro axis, i.e. B lies along an axis no gyro covers (for the x and s
 * gyros: along x cross s). Flag when max_i |B^.g_i| < sin(unobs_angle_rad). No gyro: always
 * flagged (only two axes are observed).
 */
#ifndef TOPSPIN_ROSAT_MAGRATE_H
#define TOPSPIN_ROSAT_MAGRATE_H

#include <stdbool.h>
#include <stdint.h>
#include "topspin/base.h"
#include "topspin/status.h"
#include "topspin/time.h"

typedef struct {
    ts_time_us_t
        period_us; /* minimum spacing of usable samples (ROSAT 120 s; 10 s when coils off) */
    ts_time_us_t settle_us;  /* coils must have been off this long before a sample is usable */
    ts_time_us_t max_gap_us; /* a pair further apart than this is not differenced */
    double min_field_nT;     /* |B| below this: sample refused */
    double max_field_nT;     /* |B| above this (saturation, coil field): refused */
    double unobs_angle_rad;  /* flag when B is within this angle of an uncovered axis */
} ts_rosat_magrate_config_t;

typedef struct {
    bool have_prev;
    ts_time_us_t t_prev_us;
    double b_prev_body_nT[3];
    double b_prev_ref_nT[3];
    double q_prev_body_ref[4];
    bool coils_were_on;
    ts_time_us_t t_coils_off_us; /* time the coils were last seen switching off */
    bool unobservable;           /* of the last usable sample */
    double obs_metric;
    double b_unit_body[3];
    uint32_t samples, refused, rates;
} ts_rosat_magrate_state_t;

typedef struct {
    bool mag_valid;
    double b_body_nT[3]; /* measured field, body axes */
    bool ref_valid;
    double b_ref_nT[3];   /* onboard model field in the reference (ECI) frame at t */
    double q_body_ref[4]; /* current attitude estimate q_body_eci */
    bool coils_on;        /* any unloading coil energised in this frame */
    uint8_t n_gyro;       /* usable gyro axes */
    double gyro_axis_body[TS_MAX_GYROS][3]; /* unit sensitive axes */
} ts_rosat_magrate_input_t;

typedef struct {
    bool sampled;  /* a usable sample was taken this step */
    bool new_rate; /* a new w_perp was produced this step */
    double w_perp_body_radps[3];
    ts_time_us_t t_rate_us; /* time tag of w_perp (midpoint of the pair) */
    double b_unit_body[3];  /* direction of the last usable sample */
    bool unobservable;      /* B near an axis no usable gyro covers */
    double obs_metric;      /* max_i |B^.g_i| (0: unobservable, 1: along a gyro) */
} ts_rosat_magrate_output_t;

ts_status_t ts_rosat_magrate_init(ts_rosat_magrate_state_t *s, const ts_rosat_magrate_config_t *c);
void ts_rosat_magrate_reset(ts_rosat_magrate_state_t *s);
/* TS_OK with or without a new rate; TS_ERR_INVALID_INPUT for a non-finite or refused sample
 * (state kept); TS_ERR_ARG for NULL. */
ts_status_t ts_rosat_magrate_step(ts_rosat_magrate_state_t *s, const ts_rosat_magrate_config_t *c,
                                  ts_time_us_t t_us, const ts_rosat_magrate_input_t *in,
                                  ts_rosat_magrate_output_t *out);

/* Rate perpendicular to a measured direction v from two samples (eq R2, discrete form):
 * v1_b, v2_b measured in body at t1, t2 = t1 + dt_s; dvref_b = A (v_r2 - v_r1) already rotated
 * into body axes. Works for any vector (field in nT, unit sun vector). TS_ERR_SINGULAR when
 * |v| is ~0; TS_ERR_ARG when dt_s <= 0. */
ts_status_t ts_rosat_magrate_vector_rate(double w_perp_b[3], const double v1_b[3],
                                         const double v2_b[3], const double dvref_b[3],
                                         double dt_s);
/* Observability metric max_i |v^.g_i| over n unit axes (0 when n == 0). */
double ts_rosat_magrate_obs_metric(const double v_unit_b[3], const double axes_b[][3], uint8_t n);

#endif
