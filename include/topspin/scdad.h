/* Onboard spin-axis attitude determination for SCD-class spinners (issue 18).
 *
 * Parts (each config/state/input/output, init/reset/step):
 * - att: Shuster's direction-and-angle attitude (seed 002 L650, digest s7): eqs (25)-(36) in HIS
 *   convention, both solutions, ambiguity resolved by continuity, covariance of eq (42).
 * - mag: magnetometer preprocessing of one 32-sample set (15.5 s at 2 Hz, Lopes et al., seed 002
 *   L331, digest s6): joint least-squares sinusoid fit of x and y (amplitude, bias, phase, one
 *   common frequency), one worst point rejected per iteration, z for the sign only, resonance flag.
 * - sun: sun aspect angle from 1-degree DSS words per pass, held through eclipse.
 * - est: sequential estimator (EKF, 5 states: spin-axis RA/Dec, spin rate, drift and decay).
 * - drv: the per-set chain on a platform's samples, one stage per call (the SCD app's task).
 * Plus the magnetic aspect angle by Newton-Raphson (ts_scdad_mag_aspect), one telecommand handler
 * (ts_scdad_tc) on the whole module state and its telemetry packet (ts_scdad_tm_payload).
 *
 * SIGN TRAP (digest s7(e)): Shuster's skew matrix is [[v]] = -[v x], the NEGATIVE of the usual
 * cross-product matrix: [[v]] x = -v x x. His rotation (3) R(n, t) = cos t I + (1 - cos t) n n^T
 * + sin t [[n]] is therefore the PASSIVE matrix (the math core's A_b_a convention). Building (3)
 * with the usual [v x] gives R^T, and (36) then yields attitudes that violate the measurements
 * (test_scdad "sign trap"). ts_scdad_skew returns HIS [[v]].
 * Frames: "r" = the reference frame of the model field and Sun (ECI), "b" = body. A = A_b_r.
 * Units: field in any one unit per call (the tests use mG), angles in radians, time in us. */
#ifndef TOPSPIN_SCDAD_H
#define TOPSPIN_SCDAD_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "topspin/math.h"
#include "topspin/status.h"
#include "topspin/time.h"

/* ---------------- Shuster's equations (pure) ---------------- */
/* Shuster's [[v]] of eq (4): [0 v3 -v2; -v3 0 v1; v2 -v1 0] (= -[v x]). */
void ts_scdad_skew(ts_m3_t *out, const double v[3]);
/* Eq (3): R(n, theta) = cos I + (1 - cos) n n^T + sin [[n]] (n unit). */
void ts_scdad_rot(ts_m3_t *R, const double n_unit[3], double theta_rad);
/* Eq (27) (eq (56)-(59) when W1 ~ -V1): A0 with A0 V1 = W1. */
void ts_scdad_a0(ts_m3_t *A0, const double w1[3], const double v1[3]);
/* Eqs (28)-(36): the two rotation angles theta[0] = beta + arccos(.), theta[1] = beta - arccos(.)
 * and the attitudes A[k] = R(W1, theta[k]) A0. B_out (may be NULL) = B of eq (32).
 * TS_ERR_ARG non-unit/non-finite input or |d| > 1; TS_ERR_SINGULAR S2 ~ +-W1 or W1 ~ +-W3
 * (B < 1e-9); TS_ERR_RANGE when (35) fails (no real solution; outputs untouched). */
ts_status_t ts_scdad_shuster(const double w1[3], const double v1[3], const double v2[3],
                             const double s2[3], double d, double theta[2], ts_m3_t A[2],
                             double *B_out);
/* Eq (42): P = [(I - W1 W1^T)/s1^2 + (W2 x S2)(W2 x S2)^T/sd^2]^-1, W2 = A V2 (body-frame error
 * rotation covariance, rad^2). TS_ERR_SINGULAR when (45) fails: W1 . (W2 x S2) ~ 0. */
ts_status_t ts_scdad_shuster_cov(ts_m3_t *P, const ts_m3_t *A, const double w1[3],
                                 const double v2[3], const double s2[3], double sigma1_rad,
                                 double sigma_d);
/* Eq (54): P = [[[W1]]^T P_W1^# [[W1]] + (W2 x S2)(W2 x S2)^T/sd^2]^-1 with a general direction
 * covariance P_W1 (P_W1 W1 = 0; its pseudo-inverse is formed on the plane normal to W1). */
ts_status_t ts_scdad_shuster_cov_general(ts_m3_t *P, const ts_m3_t *A, const double w1[3],
                                         const ts_m3_t *P_w1, const double v2[3],
                                         const double s2[3], double sigma_d);
/* The direct method, eqs (65)-(68): the two candidates W2[k] = a W1 + b S2 + c_k (W1 x S2)/|.|,
 * c_0 = +sqrt(.), c_1 = -sqrt(.). TS_ERR_SINGULAR W1 ~ +-S2; TS_ERR_RANGE negative root argument.
 */
ts_status_t ts_scdad_direct(const double w1[3], const double v1[3], const double v2[3],
                            const double s2[3], double d, double w2[2][3]);

/* ---------------- att: direction-and-angle spin-axis attitude ---------------- */
typedef struct {
    double
        sun_b_guard_rad;  /* refuse when angle(Sun, B) < guard or > pi - guard (SAC-B 15-30 deg) */
    double coplanar_min;  /* refuse when |S2 . (W1 x W2)| < this for the solutions (eq 45) */
    double sigma_dir_rad; /* sigma1 of eq (42): field direction */
    double sigma_cos;     /* sigma_d of eq (42): measured cosine */
    double ambig_margin_rad; /* the two solutions must differ by > this in distance to the prior */
} ts_scdad_att_config_t;

typedef struct {
    bool have_axis;   /* a previous chosen solution exists */
    double axis_r[3]; /* its spin axis (S2 in the reference frame) */
    ts_time_us_t t_axis_us;
} ts_scdad_att_state_t;

typedef struct {
    double w1_b[3];  /* measured field direction, body (unit) */
    double v1_r[3];  /* model field direction, reference (unit) */
    double v2_r[3];  /* Sun direction, reference (unit) */
    double s2_b[3];  /* sun-sensor reference axis = spin axis, body (unit) */
    double d;        /* cos(sun aspect angle) */
    bool have_prior; /* prior_axis_r valid (propagated spin axis, e.g. the estimator's) */
    double prior_axis_r[3];
} ts_scdad_att_input_t;

typedef struct {
    ts_status_t status;  /* TS_OK chosen >= 0; TS_ERR_STATE both solutions, no prior to choose */
    uint8_t n_solutions; /* 0 or 2 */
    int8_t chosen;       /* 0/1, -1 none */
    double theta_rad[2];
    ts_m3_t A[2];
    double axis_r[2][3];   /* spin axis of each solution: A^T S2 */
    double sep_rad;        /* angle between the two solutions' spin axes */
    ts_m3_t P;             /* eq (42) for the chosen solution (zero when none) */
    double sigma_axis_rad; /* sqrt of the spin-axis part of P (trace of the S2-normal block) */
    double sun_b_angle_rad;
    double coplanarity; /* |S2 . (W1 x W2)| of the chosen (or first) solution */
} ts_scdad_att_output_t;

void ts_scdad_att_config_default(ts_scdad_att_config_t *c);
ts_status_t ts_scdad_att_init(ts_scdad_att_state_t *s, const ts_scdad_att_config_t *c);
void ts_scdad_att_reset(ts_scdad_att_state_t *s);
ts_status_t ts_scdad_att_step(ts_scdad_att_state_t *s, const ts_scdad_att_config_t *c,
                              ts_time_us_t t_us, const ts_scdad_att_input_t *in,
                              ts_scdad_att_output_t *out);

/* ---------------- mag: one 32-sample set ---------------- */
#define TS_SCDAD_SET_N 32
typedef struct {
    double dt_s;                /* sample period (0.5 s) */
    double gate_sigma;          /* a point is rejected when |r| > gate * sigma (3) */
    double sigma_floor;         /* lower bound of the residual sigma (field units) */
    uint8_t min_points;         /* per axis: fewer left -> TS_ERR_RANK */
    uint8_t max_gn_iter;        /* Gauss-Newton iterations for the frequency */
    double freq_tol_rel;        /* fitted frequency within this of the seed, else refused */
    double resonance_guard_rad; /* apparent rotation over the set below this -> flagged (pi/2) */
} ts_scdad_mag_config_t;

typedef struct {
    double x[TS_SCDAD_SET_N], y[TS_SCDAD_SET_N], z[TS_SCDAD_SET_N];
    uint32_t valid_mask;     /* bit k: sample k valid (all three axes) */
    double omega_seed_radps; /* spin-rate seed: MAG "gyro" or the pass's constant frequency */
    bool freq_fixed;         /* one constant frequency per pass: use the seed, fit only the rest */
} ts_scdad_mag_input_t;

typedef struct {
    ts_status_t status; /* TS_ERR_SINGULAR resonance; TS_ERR_RANK too few points; TS_ERR_LIMIT
                         * frequency left the seed's tolerance; TS_ERR_NOT_CONVERGED */
    bool resonance;     /* 2 Hz / 120 rpm resonance (problem 9): the set is refused */
    double amp[2], bias[2], phase_rad[2]; /* x, y: a cos(w t + phase) + bias, t from sample 0 */
    double sigma_amp[2], resid_rms[2];
    double omega_radps;
    double b_perp, sigma_b_perp; /* weighted mean of the two amplitude estimates */
    double z_mean;
    int8_t z_sign;           /* sign of the field along the spin axis (problem 11) */
    uint32_t rejected[2];    /* bit masks of the rejected samples, x and y */
    uint8_t n_iter;          /* fit/reject iterations */
    double apparent_rot_rad; /* min(|phi|, pi - |phi|) * (N - 1), phi = wrap(w dt) */
} ts_scdad_mag_output_t;

typedef struct {
    bool have_good;
    ts_scdad_mag_output_t last_good;
} ts_scdad_mag_state_t;

void ts_scdad_mag_config_default(ts_scdad_mag_config_t *c);
ts_status_t ts_scdad_mag_init(ts_scdad_mag_state_t *s, const ts_scdad_mag_config_t *c);
void ts_scdad_mag_reset(ts_scdad_mag_state_t *s);
/* Refused sets (status != TS_OK) leave the state's last good fit untouched. */
ts_status_t ts_scdad_mag_step(ts_scdad_mag_state_t *s, const ts_scdad_mag_config_t *c,
                              ts_time_us_t t_us, const ts_scdad_mag_input_t *in,
                              ts_scdad_mag_output_t *out);

/* Magnetic aspect angle (field to spin axis) from the two B-perp estimates, Bz (sigma_z <= 0:
 * sign only, SCD1 problem 11) and the model field magnitude b_model +- sigma_model: the
 * no-a-priori linearised filter on (theta, |B|), iterated by Newton(-Gauss)-Raphson from
 * theta_seed (mirrored to the Bz sign's half). TS_ERR_RANGE when B-perp exceeds the model by
 * more than 3 sigma (no real angle), TS_ERR_NOT_CONVERGED after max_iter, TS_ERR_SINGULAR when
 * the angle is unobservable (theta ~ 90 deg with z for the sign only). */
ts_status_t ts_scdad_mag_aspect(const double b_perp[2], const double sigma_perp[2], double bz,
                                double sigma_z, double b_model, double sigma_model,
                                double theta_seed, uint8_t max_iter, double tol_rad, double *theta,
                                double *sigma_theta, uint8_t *n_iter);

/* Sign of the field along the spin axis for ts_scdad_mag_aspect (problem 11: z for the sign
 * only): the z mean's sign when |z_mean| >= z_sign_min (the z-bias uncertainty, several sigma),
 * else the sign of cos(predicted magnetic aspect) when a prediction exists (the propagated
 * axis), else 0: unresolved, the set gives no magnetic aspect. */
int ts_scdad_aspect_sign(double z_mean, double z_sign_min, bool have_pred, double pred_aspect_rad);

/* ---------------- sun: aspect per pass ---------------- */
typedef struct {
    double lsb_rad;    /* 1 deg */
    double offset_rad; /* aspect = (word + 0.5) * lsb + offset */
    uint8_t word_max;  /* largest valid word (180 for a 180 deg FOV) */
} ts_scdad_sun_config_t;

typedef struct {
    bool new_pass; /* this set opens a new pass (the running mean restarts) */
    uint8_t n;     /* words in this set (<= TS_SCDAD_SET_N) */
    uint8_t word[TS_SCDAD_SET_N];
    uint32_t valid_mask; /* bit k: word k valid (Sun seen) */
} ts_scdad_sun_input_t;

typedef struct {
    ts_status_t status; /* TS_OK fresh; TS_ERR_EMPTY no value at all yet */
    bool held;          /* eclipse / no valid word this pass: last pass value ("evening") */
    double aspect_rad, sigma_rad;
    uint32_t n_words; /* valid words in the value's pass */
    bool pass_closed; /* this step's new_pass closed a pass with valid words: its final */
    double closed_rad, closed_sigma_rad; /* value (feed an estimator once per pass) */
    ts_time_us_t age_us;
} ts_scdad_sun_output_t;

typedef struct {
    double sum, sum2;
    uint32_t n;
    bool have_held;
    double held_rad, held_sigma_rad;
    uint32_t held_n;
    ts_time_us_t t_held_us;
} ts_scdad_sun_state_t;

void ts_scdad_sun_config_default(ts_scdad_sun_config_t *c);
ts_status_t ts_scdad_sun_init(ts_scdad_sun_state_t *s, const ts_scdad_sun_config_t *c);
void ts_scdad_sun_reset(ts_scdad_sun_state_t *s);
ts_status_t ts_scdad_sun_step(ts_scdad_sun_state_t *s, const ts_scdad_sun_config_t *c,
                              ts_time_us_t t_us, const ts_scdad_sun_input_t *in,
                              ts_scdad_sun_output_t *out);

/* ---------------- est: spin-axis EKF ---------------- */
/* State x = [RA, Dec, omega (rad/s), p_drift, p_decay]:
 *   da/dt = (p_drift / omega) (a x B)       (residual moment along the spin axis / inertia)
 *   d omega/dt = -p_decay |a x B|^2 omega   (eddy-current parameter / inertia)
 * B = model field in the reference frame (tesla). Measurements: sun aspect acos(a . S),
 * magnetic aspect acos(a . B/|B|), the magnetometer's spin rate ts_scdad_apparent_rate. */
#define TS_SCDAD_EST_N 5
typedef struct {
    double q_axis_rad2ps; /* process noise of RA and Dec (rad^2/s) */
    double q_rate;        /* of omega ((rad/s)^2/s) */
    double q_drift, q_decay;
    double gate_chi2;          /* scalar innovation gate (nu^2 / S), e.g. 25 */
    double max_dt_s;           /* longest propagation sub-step */
    double p0[TS_SCDAD_EST_N]; /* initial variances */
} ts_scdad_est_config_t;

typedef struct {
    bool seeded;
    ts_time_us_t t_us;
    double x[TS_SCDAD_EST_N];
    double P[TS_SCDAD_EST_N][TS_SCDAD_EST_N];
    uint32_t n_update, n_gated;
} ts_scdad_est_state_t;

typedef struct {
    double b_ref_t[3];   /* model field at t_us, reference frame, tesla */
    double b_dot_tps[3]; /* its rate of change (tesla/s): the MAG "gyro" measures the spin
                          * relative to the field's rotation about the axis */
    double sun_r[3];     /* Sun direction, reference (unit) */
    bool have_sun, have_mag, have_rate;
    double sun_aspect_rad, sigma_sun_rad;
    double mag_aspect_rad, sigma_mag_rad;
    double rate_radps, sigma_rate_radps;
    double p_cmd; /* known commanded axial dipole / I_z over the propagation (coil manoeuvre),
                   * added to p_drift in da/dt; 0 without a manoeuvre */
} ts_scdad_est_input_t;

typedef struct {
    ts_status_t status; /* TS_ERR_STATE not seeded; TS_ERR_INVALID_INPUT (state kept) */
    double x[TS_SCDAD_EST_N];
    double sigma[TS_SCDAD_EST_N];
    double axis_r[3];
    double sigma_axis_rad;   /* sqrt(P_dec,dec + cos^2(dec) P_ra,ra) */
    uint8_t accepted, gated; /* measurements of this step */
} ts_scdad_est_output_t;

/* Spin rate the magnetometer sees (the fitted frequency of a set): omega minus the rotation rate
 * of the field about the axis, a . (B x Bdot) / |B_perp|^2. Seed ts_scdad_mag_step with it. */
double ts_scdad_apparent_rate(const double axis_r[3], const double b[3], const double b_dot[3],
                              double omega_radps);
void ts_scdad_est_config_default(ts_scdad_est_config_t *c);
ts_status_t ts_scdad_est_init(ts_scdad_est_state_t *s, const ts_scdad_est_config_t *c);
void ts_scdad_est_reset(ts_scdad_est_state_t *s);
/* Seed the spin axis (unit, reference frame) and rate; drift/decay start at 0. */
ts_status_t ts_scdad_est_seed(ts_scdad_est_state_t *s, const ts_scdad_est_config_t *c,
                              ts_time_us_t t_us, const double axis_r[3], double omega_radps);
ts_status_t ts_scdad_est_step(ts_scdad_est_state_t *s, const ts_scdad_est_config_t *c,
                              ts_time_us_t t_us, const ts_scdad_est_input_t *in,
                              ts_scdad_est_output_t *out);

/* ---------------- module: telecommands and telemetry ---------------- */
typedef struct {
    ts_scdad_att_config_t att;
    ts_scdad_mag_config_t mag;
    ts_scdad_sun_config_t sun;
    ts_scdad_est_config_t est;
} ts_scdad_config_t;

typedef struct {
    ts_scdad_att_state_t att;
    ts_scdad_mag_state_t mag;
    ts_scdad_sun_state_t sun;
    ts_scdad_est_state_t est;
    /* last outputs, for telemetry */
    ts_scdad_att_output_t att_out;
    ts_scdad_sun_output_t sun_out;
    ts_scdad_est_output_t est_out;
    double mag_aspect_rad, sigma_mag_rad;
} ts_scdad_state_t;

void ts_scdad_config_default(ts_scdad_config_t *c);
ts_status_t ts_scdad_init(ts_scdad_state_t *s, const ts_scdad_config_t *c);
void ts_scdad_reset(ts_scdad_state_t *s);

/* Telecommand opcodes; payload fields big endian (ts_put_f64). */
#define TS_SCDAD_TC_RESET 0x1801u      /* no data */
#define TS_SCDAD_TC_SEED_AXIS 0x1802u  /* f64 RA, f64 Dec (rad), f64 omega (rad/s) */
#define TS_SCDAD_TC_SET_GUARDS 0x1803u /* f64 sun_b_guard_rad, f64 coplanar_min */
/* The one telecommand handler. Guards are validated (0 <= guard < pi/2, 0 <= coplanar < 1) and
 * written to the config; TS_ERR_RANGE names nothing written. */
ts_status_t ts_scdad_tc(ts_scdad_state_t *s, ts_scdad_config_t *c, ts_time_us_t t_us,
                        uint16_t opcode, const uint8_t *data, size_t len);

/* Telemetry (big-endian f32, ts_put_f32): sun aspect + sigma, mag aspect + sigma, both solutions'
 * axes (RA, Dec each), the estimate (5) and its sigmas (5) = 18 f32, then i8 chosen, u8 att status,
 * u8 est status, u8 sun held. */
#define TS_SCDAD_TM_PAYLOAD_BYTES 76u
size_t ts_scdad_tm_payload(const ts_scdad_state_t *s, uint8_t *buf, size_t cap);

/* ---------------- drv: the per-set chain on a platform's samples ---------------- */
/* What an application calls every frame (docs/scdad.md s6): it collects one 32-sample set of the
 * magnetometer at cfg.m.mag.dt_s (a faster magnetometer is decimated: a sample is taken when it
 * falls within dt/8 of its slot) and the DSS words of the crossings inside the set, every
 * set_period_s; then runs the chain one stage per call, so that no frame carries all of it:
 *   stage 1 the sinusoid fit at the estimator's apparent rate (ts_scdad_apparent_rate: one
 *           constant frequency, the flight's final choice), 2 the field sign, the Newton-Raphson
 *           magnetic aspect, the sun aspect of the pass and Shuster's solution (prior = the
 *           estimator's axis), 3 the estimator step (magnetic aspect, the closed pass's sun
 *           aspect, the DSS spin rate as an apparent-rate measurement).
 * The model field (nT) and Sun (unit) of the reference layer are given with every call; the set
 * keeps them at slots 14 and 17 (its middle and the field's rate). A set without them, or whose
 * fit is refused (resonance: TS_ERR_SINGULAR, problem 9), gives the estimator no measurement and
 * is counted with its status. */
typedef struct {
    ts_scdad_config_t m;
    double set_period_s;      /* a set starts every this (>= 32 samples) */
    double pass_s;            /* the sun aspect restarts its mean every this */
    double z_sign_min_mG;     /* |z mean| beyond which z gives the field sign (problem 11) */
    double model_rel_sigma;   /* field model magnitude uncertainty (relative) */
    double sigma_mag_min_rad; /* floor of the magnetic aspect sigma */
    double sigma_sun_rad;     /* sigma of a pass's sun aspect for the estimator */
    double sigma_rate_radps;  /* sigma of the DSS spin rate */
    double meas_max_age_s;    /* the estimate is valid only this long after a magnetic aspect */
    double inertia_z_kgm2;    /* spin-axis inertia: the commanded axial dipole's p_cmd */
} ts_scdad_drv_config_t;

typedef struct {
    bool mag_valid;
    ts_time_us_t mag_t_us;
    double b_body_nT[3];
    bool dss_crossing; /* a crossing in this frame, with its 1-degree word */
    uint16_t dss_word;
    bool ref_valid; /* model field and Sun of the reference layer at this call's time */
    double b_ref_nT[3], sun_r[3];
    bool rate_valid; /* DSS spin rate */
    double rate_radps;
    double coil_axial_Am2; /* commanded axial coil dipole along the spin axis in this frame */
} ts_scdad_drv_input_t;

typedef struct {
    ts_scdad_state_t m;
    ts_scdad_mag_input_t set; /* the set being collected (mG) */
    ts_scdad_mag_output_t mo; /* its fit */
    ts_scdad_sun_input_t sun;
    uint8_t stage, n_slots;
    bool collecting, have_ref[2], have_mag_meas, rate_valid;
    bool started; /* the first step set the set, pass and estimator clocks to its time */
    ts_time_us_t t_set0_us, t_next_set_us, t_next_pass_us, t_mid_us;
    bool have_mag_used;         /* the estimator took a magnetic aspect ... */
    ts_time_us_t t_mag_used_us; /* ... at this time */
    double b_ref_nT[2][3], sun_r[3], rate_radps;
    ts_status_t set_status, att_status, est_status; /* of the last set */
    uint32_t n_sets, n_fitted, n_resonance, n_no_ref, n_aspect, n_att_ok, n_att_refused;
    uint32_t n_est_ok;
    ts_time_us_t t_prev_us, t_est_us; /* last call; last estimator step (the dipole's mean) */
    double coil_Am2, coil_int_Am2s;   /* this frame's dipole; its integral since t_est_us */
} ts_scdad_drv_state_t;

typedef struct {
    bool valid;         /* ts_scdad_drv_valid at this step's time */
    double axis_r[3];   /* the estimated spin axis (inertial), as s->m.est_out */
    double omega_radps; /* the estimated spin rate */
} ts_scdad_drv_output_t;

void ts_scdad_drv_config_default(ts_scdad_drv_config_t *c);
/* The module contract (issue 20): init(state, config); the first step after init or reset starts
 * the set, pass and estimator clocks at its time. reset keeps the estimator (its own reset is
 * TS_SCDAD_TC_RESET). */
ts_status_t ts_scdad_drv_init(ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c);
void ts_scdad_drv_reset(ts_scdad_drv_state_t *s);
/* TS_OK; TS_ERR_ARG NULL pointers. The whole estimate is s->m.est_out. */
ts_status_t ts_scdad_drv_step(ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c,
                              ts_time_us_t t_us, const ts_scdad_drv_input_t *in,
                              ts_scdad_drv_output_t *out);
/* The estimate is valid at t_us: the estimator runs and took a magnetic aspect within
 * meas_max_age_s (a seed propagated with the sun aspect alone, e.g. through the 2 Hz resonance
 * where every set is refused, is not an estimate of the axis). */
bool ts_scdad_drv_valid(const ts_scdad_drv_state_t *s, const ts_scdad_drv_config_t *c,
                        ts_time_us_t t_us);

#endif
