/* ROSAT mission application (include/topspin/app.h): the gyro-degraded AMCS of Bollner et al.
 * 1994 (seed 002 L3198) built from the rosat_* modules. One 10 Hz task runs, in this order:
 * gyro drift compensation -> magnetometer rate (coil-blanked schedule) -> sun/star rates ->
 * rate-source selection and composition -> strapdown + sun/magnetometer updates -> wheel
 * controller + unloading -> actuators; a 1 Hz task sends housekeeping, and every rate-source
 * switch is telemetered (TS_TM_ROSAT subtype 1). Sensor FDIR (rosat_fdir.h) checks every
 * magnetometer sample before it is used, watches the sun sensor and checks the gyros against the
 * magnetometer rate; a flag that comes up is an ST[05,2] event (TS_TM_ROSAT subtype 3), a gyro
 * it excludes is dropped from the rate selection as a failed one (docs/rosat.md s9).
 *
 * Modes (exec modes): SURVIVAL (point -x at the sun with the sun sensor alone; in shadow no
 * control and no unloading, wheels at constant speed), SURVEILLANCE (normal-mode attitude
 * surveillance: inertial hold, sun-sensor updates in sunlight, magnetometer in eclipse), STAR_ACQ
 * (star-acquisition support: as SURVEILLANCE, and reports when the combined sun + magnetometer
 * update holds the attitude within the ~2 deg star-identification gate). SURVEILLANCE and STAR_ACQ
 * fall back to SURVIVAL when the sun sensor disagrees with the estimate by more than
 * fdir_sun_deg (solar-array constraint 15 deg).
 *
 * Reference vectors: from the data pool (sensors.ref: sun_eci, b_eci_nT, r_eci_km) when the
 * platform supplies them; otherwise, given the position, the app fills them itself from the
 * onboard IGRF at refs.field_degree (ROSAT: 8th order), evaluated once per second and extrapolated
 * linearly in between (second-order error ~0.1 nT, vs ~33 nT for a held value, which would put
 * 0.006 deg/s into the magnetometer rate), and from the onboard solar ephemeris (every 10 s).
 * Shadow is computed onboard from r and the sun (cylindrical Earth shadow), or taken as "sun
 * sensor invalid" without a position.
 */
#ifndef TOPSPIN_APP_ROSAT_H
#define TOPSPIN_APP_ROSAT_H

#include <stdbool.h>
#include <stdint.h>
#include "topspin/app.h"
#include "topspin/exec.h"
#include "topspin/refs.h"
#include "topspin/rosat_att.h"
#include "topspin/rosat_ctrl.h"
#include "topspin/rosat_fdir.h"
#include "topspin/rosat_magrate.h"
#include "topspin/rosat_ratesel.h"

enum {
    TS_ROSAT_MODE_SURVIVAL = 0,
    TS_ROSAT_MODE_SURVEILLANCE,
    TS_ROSAT_MODE_STAR_ACQ,
    TS_ROSAT_MODE_COUNT
};

/* Telecommands 0x05xx: one table (rosat.c) maps each opcode to its module's handler, with the
 * length and the range checked before it runs (ts_app_tc_dispatch): TS_TC_ROSAT_GYRO_MASK
 * (rosat_ratesel.h), TS_TC_ROSAT_SET_ATT and TS_TC_ROSAT_UPDATE_LIMIT (rosat_att.h),
 * TS_TC_ROSAT_UNLOAD_SHADOW (rosat_ctrl.h) and the application's own inertial-hold target: */
#define TS_TC_ROSAT_SET_TARGET 0x0503u /* 4 x f64 q_target_eci (normalised) */

typedef struct {
    double fdir_sun_rad;           /* SURVEILLANCE -> SURVIVAL when sun disagrees by more */
    double star_gate_rad;          /* star-identification gate (~2 deg) */
    ts_time_us_t star_gate_age_us; /* combined update must be this recent */
    ts_time_us_t sun_rate_dt_us;   /* sun-rate differencing interval */
    ts_time_us_t sun_lost_us;      /* no sun sample this long: the sun-rate pair is dropped */
    ts_time_us_t mag_age_us;       /* magnetometer rate stays "available" this long */
    bool euler_coil_torque;        /* model the coil torque in the Euler prior (not as flown) */
    double earth_mu_km3s2;
    double sun_fov_rad;    /* sun expected in the sensor when within this of -x (FDIR) */
    unsigned field_degree; /* onboard IGRF degree when the pool has no field (0: none) */
    /* gyro mounting: unit sensitive axis of gyro i in body axes (configuration, not a sample;
     * ROSAT: x and the skewed s gyro; parameters rosat.gyro<i>_axis_x/_y/_z) */
    double gyro_axis_body[TS_MAX_GYROS][3];
} ts_rosat_app_config_t;

typedef struct {
    ts_exec_t exec;
    ts_sensors_t sensors;
    ts_actuators_t actuators;
    ts_rosat_app_config_t cfg;
    ts_rosat_magrate_config_t mag_cfg;
    ts_rosat_ratesel_config_t rs_cfg;
    ts_rosat_att_config_t att_cfg;
    ts_rosat_ctrl_config_t ctrl_cfg;
    ts_rosat_fdir_config_t fdir_cfg;
    ts_rosat_magrate_state_t mag;
    ts_rosat_ratesel_state_t rs;
    ts_rosat_att_state_t att;
    ts_rosat_ctrl_state_t ctrl;
    ts_rosat_fdir_state_t fdir;
    ts_rosat_magrate_output_t mag_out;
    ts_rosat_ratesel_output_t rs_out;
    ts_rosat_att_output_t att_out;
    ts_rosat_ctrl_output_t ctrl_out;
    double q_target_eci[4];
    double q0_eci[4]; /* initial estimate (parameters rosat.q0_*), installed by init and reset */
    uint8_t mode0;    /* initial mode (rosat.mode) */
    /* sun and star rate differencing */
    bool have_sun_prev, have_star_prev;
    ts_time_us_t t_sun_prev_us, t_star_prev_us, t_sun_seen_us;
    double sun_prev_body[3], sun_prev_eci[3], q_star_prev[4];
    ts_rosat_ratesel_meas_t sun_rate, star_rate;
    ts_time_us_t t_mag_rate_us; /* last magnetometer rate */
    ts_time_us_t t_combined_us; /* last combined sun + magnetometer evaluation */
    /* reference vectors: the platform's reference block, else the onboard models (refs.h) */
    ts_refs_config_t refs_cfg;
    ts_refs_state_t refs;
    ts_refs_output_t ref;
    bool in_shadow, star_gate_ok;
    uint32_t switches_sent, frames, status_errors;
    uint32_t fdir_sent[TS_ROSAT_FDIR_FLAG_COUNT]; /* FDIR events telemetered per flag */
} ts_rosat_app_t;

ts_status_t ts_rosat_app_init(ts_rosat_app_t *app, ts_time_us_t t0_us, const ts_app_param_t *params,
                              size_t n_params);
ts_status_t ts_rosat_app_step(ts_rosat_app_t *app, ts_time_us_t t_us);
/* ts_app_ops_t reset (app.h): init at t_us again with the configuration the app holds. */
ts_status_t ts_rosat_app_reset(ts_rosat_app_t *app, ts_time_us_t t_us);
/* Default configuration of every module (ROSAT-like: x and s gyros, 4 pyramid wheels). */
void ts_rosat_app_defaults(ts_rosat_app_t *app);

extern const ts_app_ops_t ts_app_rosat_ops;

#endif
