/* INTERBALL TS estimator: internals shared by the parts of src/adcs/tos/ (not a public header).
 * tos.c: module contract and step; tos_sample.c: sampling and unwrapping; tos_window.c: window
 * management and results; tos_l0.c: L0 estimate and precession; tos_hist.c: rate/phase history;
 * tos_fit.c: window fit and TS instants; tos_pulse.c: pulse scheduling. */
#ifndef TOPSPIN_TOS_INT_H
#define TOPSPIN_TOS_INT_H

#include "topspin/tos.h"

#define ALG_NONE 0u
#define ALG_1 1u     /* Sun + field */
#define ALG_2 2u     /* Sun + fitted L */
#define ALG_SUN_L 3u /* Sun + given L (L_m = +X) */
#define ALG_FLD_L 4u /* given L (L_m = +X) + field */
#define L0_WEIGHT_CAP 10.0
/* L0 error that no averaging removes (the L_m model error of eqs 1-2 at slow spins: 4-5 times
 * its formal sigma in the Tail Monte Carlo, docs/tos.md), added to the L0 sigma of the gate */
#define L0_FLOOR_RAD (0.003 * TS_DEG2RAD)
#define L0_MIN_ATT 4u         /* attitudes per L0 window: the scatter needs 3 degrees of freedom */
#define ALG2_LOCKED_TRIAL 0.1 /* Algorithm II trial spacing factor once the rate is locked */
#define TS_TOS_R_EARTH_KM 6378.137
#define WINDOW_FLAGS                                                                               \
    (TS_TOS_F_POOR_GEOM | TS_TOS_F_AMBIGUOUS | TS_TOS_F_ILLCOND | TS_TOS_F_RESIDUAL |              \
     TS_TOS_F_OMEGA_CLAMPED | TS_TOS_F_SHORT | TS_TOS_F_HIST_REJECT)

void ts_tos_open_windows(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us);
void ts_tos_commit_pending(ts_tos_accum_t *a, const ts_tos_config_t *c);
void ts_tos_set_pending(ts_tos_accum_t *a, ts_time_us_t t_us, double g, double w);
void ts_tos_close_gamma_window(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us);
double ts_tos_gg_k(const ts_tos_config_t *c);
double ts_tos_spin_rate(const ts_tos_state_t *s);
void ts_tos_propagate_l0(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                         const ts_tos_input_t *in);
void ts_tos_update_l0(ts_tos_state_t *s, const ts_tos_config_t *c, const ts_tos_alg2_fit_t *fit,
                      ts_time_us_t t_us, const ts_tos_input_t *in);
void ts_tos_close_windows(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                          const ts_tos_input_t *in);
void ts_tos_reacquire(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us);
void ts_tos_gamma_sample(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                         const ts_tos_input_t *in, unsigned alg);
void ts_tos_sun_sample(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                       const ts_tos_input_t *in);
/* sin and cos of x with +, -, *, / only: identical on the host and the target (tos_alg2.c). */
void ts_tos_dsincos(double x, double *s_out, double *c_out);
/* atan2(y, x), x > 0, with +, -, *, /, sqrt only (tos_alg2.c). */
double ts_tos_datan2_pos(double y, double x);
/* atan2(y, x), all quadrants, with +, -, *, /, sqrt only (tos_alg2.c). */
double ts_tos_datan2(double y, double x);
/* ts_tos_gamma with ts_tos_datan2 and no attitude (tos_fit.c). */
ts_status_t ts_tos_gamma_det(const double v1_b[3], const double v2_b[3], const double v1_r[3],
                             const double v2_r[3], const double n_r[3], double *gamma_rad,
                             double *sin_out);

#endif
