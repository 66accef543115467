/* ROSAT strapdown attitude with gyro drift estimation and sun/magnetometer attitude updates
 * (Bollner et al. 1994, seed 002 L3198; digest s2(d)). The paper prints no equations; the ones
 * below are derived in docs/rosat.md s4.
 *
 * Strapdown: q_body_eci(t+dt) = q (x) exp(w dt / 2) with the composed body rate (math.h).
 *
 * Attitude error: the true attitude is A_true = (I - [d x]) A_est for a small rotation vector d
 * (body axes). A direction with reference v_r, predicted p = A_est v_r and measured m obeys
 *     m - p = p x d                                                                   (A1)
 * Least squares over the sun (weight 1/ss^2) and the field direction (1/sb^2) plus a small
 * regulariser e I (directions no sensor observes get d = 0):
 *     [sum_k (|p_k|^2 I - p_k p_k^T) / s_k^2 + e I] d = sum_k (m_k x p_k) / s_k^2     (A2)
 * With the two-axis sun sensor on -x the sun fixes the two axes perpendicular to the sun line
 * (y, z) and the field the third (x) -- the ROSAT split. The correction q <- dq(d) (x) q is applied
 * (times gain) when the predicted attitude deviates beyond update_limit_rad ("when deviations ...
 * exceed certain limits").
 *
 * A prior term I / sigma_prior^2 (the current estimate) keeps poorly observed directions (B close
 * to the sun line) from amplifying the ~1 deg field-model error.
 *
 * Drift: a rate error e over an interval T produces the correction d = -e T (propagate
 * (I - [(w+e) dt x]) against (I - [w dt x])). The applied corrections are summed over a window
 * of at least drift_window_us; gyro i (axis g_i, reading m_i = g_i.w + b_i) then gets
 *     b_i <- b_i - k_drift (g_i . sum d) / T
 * for the gyros in use throughout the window; |b_i| is clamped to drift_max_radps. The long
 * window is needed because a single magnetometer correction carries the field-model error.
 */
#ifndef TOPSPIN_ROSAT_ATT_H
#define TOPSPIN_ROSAT_ATT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "topspin/base.h"
#include "topspin/status.h"
#include "topspin/time.h"

typedef struct {
    double update_limit_rad;      /* apply a correction only when |d| exceeds this */
    double gain;                  /* fraction of d applied, (0, 1] */
    double drift_gain;            /* k_drift, [0, 1] */
    double drift_max_radps;       /* clamp of every drift estimate */
    ts_time_us_t drift_window_us; /* corrections are summed this long before a drift update */
    double sigma_sun_rad, sigma_mag_rad; /* direction accuracies (sun ~0.5 deg, model ~1 deg) */
    double sigma_prior_rad; /* accuracy of the propagated estimate in (A2); 0: no prior */
} ts_rosat_att_config_t;

typedef struct {
    double q_body_eci[4];
    double drift_radps[TS_MAX_GYROS]; /* estimated gyro drift, subtract from readings */
    ts_time_us_t t_us;
    ts_time_us_t t_last_update_us;
    ts_time_us_t t_window_us; /* start of the drift window */
    double drift_sum_rad[3];  /* corrections applied in the window */
    bool started;
    uint8_t gyros_used_mask; /* gyros in use throughout the interval since the last update */
    uint32_t updates, rejected;
    double last_residual_rad; /* |d| of the last evaluation */
} ts_rosat_att_state_t;

typedef struct {
    double w_body_radps[3]; /* composed rate over the step */
    uint8_t gyros_used_mask;
    uint8_t n_gyro;
    double gyro_axis_body[TS_MAX_GYROS][3];
    bool sun_valid;
    double sun_body[3], sun_eci[3]; /* measured and reference sun direction (any length) */
    bool mag_valid;
    double b_body_nT[3], b_eci_nT[3];
    bool drift_hold; /* FDIR: no drift update (corrections of the window discarded) */
} ts_rosat_att_input_t;

typedef struct {
    double q_body_eci[4];
    double d_body_rad[3]; /* estimated attitude error of this step (0 when no measurement) */
    bool measured;        /* at least one direction measurement was evaluated */
    bool applied;         /* a correction was applied */
    bool sun_used, mag_used;
} ts_rosat_att_output_t;

/* Telecommands of this module (validated before anything changes; ts_..._tc_check alone checks):
 * TS_TC_ROSAT_SET_ATT, 4 x f64 q_body_eci (normalised; zero or non-finite refused): ground
 * quaternion update at t_us; TS_TC_ROSAT_UPDATE_LIMIT, f64 rad in [0, 0.2]: c->update_limit_rad. */
#define TS_TC_ROSAT_SET_ATT 0x0502u
#define TS_TC_ROSAT_UPDATE_LIMIT 0x0505u
ts_status_t ts_rosat_att_tc_check(uint16_t opcode, const uint8_t *data, size_t len);
ts_status_t ts_rosat_att_tc(ts_rosat_att_state_t *s, ts_rosat_att_config_t *c, ts_time_us_t t_us,
                            uint16_t opcode, const uint8_t *data, size_t len);
/* Check the configuration and reset (TS_ERR_RANGE when it is out of range). The attitude is
 * unknown until ts_rosat_att_set gives it (initial estimate or ground update); step refuses
 * (TS_ERR_TIME) until then. */
ts_status_t ts_rosat_att_init(ts_rosat_att_state_t *s, const ts_rosat_att_config_t *c);
void ts_rosat_att_reset(ts_rosat_att_state_t *s);
/* Propagate from the previous step to t_us with in->w_body_radps, then evaluate the updates.
 * TS_ERR_TIME when t_us does not advance, TS_ERR_INVALID_INPUT for a non-finite rate (state
 * kept); invalid or non-finite directions are ignored. */
ts_status_t ts_rosat_att_step(ts_rosat_att_state_t *s, const ts_rosat_att_config_t *c,
                              ts_time_us_t t_us, const ts_rosat_att_input_t *in,
                              ts_rosat_att_output_t *out);
/* Eq (A2) alone: small-angle error d from n direction pairs (p predicted, m measured, both
 * unit, body axes, packed 3 per pair) with weights wt and prior weight wt_prior (>= 0).
 * TS_ERR_SINGULAR when n == 0. */
ts_status_t ts_rosat_att_error(double d_body[3], const double *p, const double *m, const double *wt,
                               size_t n, double wt_prior);
/* Set the attitude at t_us (initial estimate, ground quaternion update): normalised;
 * TS_ERR_INVALID_INPUT when q cannot be. */
ts_status_t ts_rosat_att_set(ts_rosat_att_state_t *s, ts_time_us_t t_us, const double q[4]);

#endif
