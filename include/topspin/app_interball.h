/* INTERBALL mission application (issue 6): the TS estimator in the executive at 10 Hz, sun
 * sensor codes decoded onboard, reference vectors from the data pool's reference block when
 * present (replay), else the onboard Sun series and IGRF at the block's position, the J2000
 * ecliptic pole, the TS pulse to the platform timer, the
 * 10-min telemetry packet and the 0x03xx telecommands. */
#ifndef TOPSPIN_APP_INTERBALL_H
#define TOPSPIN_APP_INTERBALL_H

#include <stdbool.h>
#include <stdint.h>
#include "topspin/app.h"
#include "topspin/exec.h"
#include "topspin/tos.h"

typedef struct {
    ts_exec_t exec;
    ts_sensors_t sensors;
    ts_actuators_t actuators;
    tos_config_t cfg;
    tos_state_t tos;
    tos_output_t out;
    double sun_lsb_arcmin, sun_theta_arcmin, sun_psi_arcmin; /* code decoding constants */
    double n_ref[3];                                         /* ecliptic pole, J2000 */
    unsigned field_degree; /* onboard IGRF degree when the reference block has no field */
    uint32_t tm_windows, step_errors;
    ts_status_t last_status;
    bool use_codes; /* decode K1/K2 (else take sun2.s_body) */
} ts_interball_app_t;

/* Parameters (scenario [fsw], all numeric): tos.sample_step_s, tos.window_s, tos.extrap_s,
 * tos.shadow_extrap_s, tos.eps_deg, tos.period_min_s, tos.period_max_s, tos.c_ratio,
 * tos.harmonics (bits: 1 spin, 2 nutation), tos.min_sun_field_deg, tos.max_resid_deg,
 * tos.outlier_deg, tos.alg1_alt_max_km, tos.l0_alt_min_km, tos.search_alt_min_km,
 * tos.alg2_step_s, tos.mode (tos_mode_t), tos.use_codes, tos.sun_lsb_arcmin,
 * tos.sun_theta_arcmin, tos.sun_psi_arcmin, tos.field_degree (1..13, default 8),
 * tos.max_phase_unc_deg. Unknown key or bad value: refused. */
ts_status_t ts_interball_app_init(ts_interball_app_t *app, ts_time_us_t t0_us,
                                  const ts_app_param_t *params, size_t n_params);
ts_status_t ts_interball_app_step(ts_interball_app_t *app, ts_time_us_t t_us);

#endif
