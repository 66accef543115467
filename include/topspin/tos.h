/* INTERBALL "top of spin" (TS) estimator: Algorithms I and II and the TS pulse scheduler.
 *
 * Source: Eismont, Klas & Shimonek, "Onboard algorithm for attitude determination of spin
 * stabilized spacecraft of Interball project...", SCD1 Symposium 1994 (seeds/002, L1155), with
 * the corrections of research/seed002-digest.md s1(i). Equation numbers below are the paper's.
 *
 * Conventions
 * - Body axes: X = structural spin axis (close to the maximum-inertia axis), Y, Z transverse.
 *   The spacecraft spins about +X (omega1 > 0): the ecliptic-pole phase gamma decreases, c2 = -w1.
 * - gamma = atan2(N_bz, N_by): angle from +Y of the projection of the ecliptic north pole N on the
 *   body YZ plane (eq 9 corrected). N_b = M N, M = W_m W_0^T (absolute -> body, eq 8 corrected).
 * - TS instant: gamma = 0 (mod 2 pi), i.e. N's projection passes through +Y (eq 11).
 * - All inertial vectors passed in (Sun, field model, pole, L0) must be in ONE inertial frame
 *   (the project uses GCRF/J2000): mixing J2000 and of-date vectors costs 0.4-0.6 deg.
 * - Time: int64 us of onboard time. Inside a window, tau = seconds since the window start.
 *
 * The module never reads a device or a clock: the app (src/app/interball.c) passes measured and
 * model vectors in, reads the pulse instant out and arms the platform timer with it.
 */
#ifndef TOPSPIN_TOS_H
#define TOPSPIN_TOS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "topspin/math.h"
#include "topspin/status.h"
#include "topspin/time.h"

#define TS_TOS_NPAR_MAX 8           /* gamma model: c1, c2 + up to three sin/cos pairs */
#define TS_TOS_ALG2_MAX_SAMPLES 256 /* Algorithm II grid samples per window (5 s x 20 min) */
#define TS_TOS_ALG2_NTRIAL 3        /* three-point parabolic omega1 search */
#define TS_TOS_ALG2_GAMMA_POINTS 24 /* model points per window for the Algorithm II gamma fit */
#define TS_TOS_L0_ATT_SAMPLES 8     /* attitudes kept per window for L0 = M^T L_m */
#define TS_TOS_HIST 6               /* window phases kept for the long-baseline rate */

/* gamma model harmonics (config.harmonics bits) */
#define TS_TOS_HARM_SPIN 1u /* sin/cos(w1 tau): pole not orthogonal to a tilted spin axis */
#define TS_TOS_HARM_NUT 2u  /* sin/cos(w1 (1 + c) tau), sin/cos(c w1 tau): the nutation */

typedef enum {
    TS_TOS_MODE_AUTO = 0, /* altitude gates choose Algorithm I or II */
    TS_TOS_MODE_ALG1,     /* Sun + magnetometer/field model only */
    TS_TOS_MODE_ALG2,     /* Sun + L (fitted L_m, known L0) only */
    TS_TOS_MODE_SUN_L,    /* non-standard (a): given L0 with the sun sensor, L_m = +X */
    TS_TOS_MODE_FIELD_L,  /* non-standard (b): given L0 with the magnetometer, L_m = +X */
    TS_TOS_MODE_COUNT
} ts_tos_mode_t;

/* Quality flags (output.flags, telemetry). */
enum {
    TS_TOS_F_LOCKED = 1u << 0,    /* a solution is valid now: pulses armed */
    TS_TOS_F_EXTRAP = 1u << 1,    /* pulses extrapolated beyond the nominal interval (shadow) */
    TS_TOS_F_POOR_GEOM = 1u << 2, /* last window refused: Sun-field (or Sun-L) geometry too poor */
    TS_TOS_F_AMBIGUOUS = 1u << 3, /* unwrapping ambiguous (rate prior too wide for the step) */
    TS_TOS_F_REACQ = 1u << 4,     /* re-acquisition after a jump, manoeuvre, gap or outliers */
    TS_TOS_F_ILLCOND = 1u << 5,   /* last window's normal equations ill-conditioned */
    TS_TOS_F_RESIDUAL = 1u << 6,  /* last window's residual above limit */
    TS_TOS_F_ALG2 = 1u << 7,      /* the active solution comes from Algorithm II */
    TS_TOS_F_L_KNOWN = 1u << 8,   /* L0 known (estimated or uplinked) */
    TS_TOS_F_OMEGA_CLAMPED = 1u << 9, /* Algorithm II parabola vertex outside the trial bracket */
    TS_TOS_F_SHORT = 1u << 10,        /* last window's data span or count below the history gate */
    TS_TOS_F_HIST_REJECT = 1u << 11   /* a history phase was voted out of the rate fit */
};

/* Telecommand opcodes (range 0x03xx). Data big-endian. */
enum {
    TS_TOS_TC_SET_L0 = 0x0302, /* 3 x f64: L direction in the inertial frame (unit +/- 1e-3) */
    TS_TOS_TC_SET_C = 0x0303,  /* f64: c of eq (3), 0 < c <= 2 */
    TS_TOS_TC_SET_PHASE_RATE = 0x0304, /* i64 t_us, f64 gamma_rad, f64 omega1_radps */
    TS_TOS_TC_SET_TS = 0x0305,         /* i64 t_ts_us, f64 period_s */
    TS_TOS_TC_SET_MODE = 0x0306,       /* u8 ts_tos_mode_t */
    TS_TOS_TC_SET_STEP = 0x0307        /* f64 Algorithm I sampling step, s (0.2 .. 60) */
};
/* 0x0301 (initial orbit: i64 t_us + 6 x f64 km, km/s) is handled by the application. */
#define TS_TOS_TC_SET_ORBIT 0x0301

typedef struct {
    double sample_step_s;   /* Algorithm I sampling step (paper: 30 s); >= 0.2 */
    double window_s;        /* gamma array length, 600..1200 s (paper: 10-20 min) */
    double extrap_s;        /* nominal extrapolation after the window end */
    double shadow_extrap_s; /* longest extrapolation without new data (paper: 1 h) */
    double eps_rad;         /* paper's epsilon rule while acquiring (pi/4); 0 = centred */
    double omega_min_radps; /* a-priori spin-rate bounds (periods 250 .. 25 s) */
    double omega_max_radps;
    double lock_rate_tol;     /* relative rate uncertainty once locked */
    double c_ratio;           /* eq (3) */
    unsigned harmonics;       /* TS_TOS_HARM_* bits */
    double min_sin_sv;        /* per-sample gate on |S x H| (or |S x L|) */
    double min_mean_weight;   /* window gate on the mean |S x H|^2 weight */
    unsigned min_samples;     /* samples needed to close a window */
    double max_resid_rad;     /* window weighted residual RMS limit */
    double cond_limit;        /* Cholesky condition limit */
    double outlier_rad;       /* sample refused when off the prediction by more */
    unsigned reacq_outliers;  /* consecutive outliers that force a re-acquisition */
    double alg1_alt_max_km;   /* field model usable below (Algorithm I gate) */
    double l0_alt_min_km;     /* L0 = M^T L_m only above (paper: 7,000 km) */
    double search_alt_min_km; /* omega1 parabolic search above (paper: 20,000 km) */
    double alg2_step_s;       /* Algorithm II sun-sample step (paper: 5 s) */
    double alg2_trial_rel;    /* trial spacing as a fraction of 2 pi / window */
    double pulse_jump_rad;    /* pulse correction above this flags a re-acquisition */
    double max_phase_unc_rad; /* lock dropped when the predicted 3-sigma phase exceeds this */
    /* (J_spin - J_transverse) / J_spin of the gravity-gradient precession of L0 (not in the
     * paper); < 0: c / (1 + c) from c_ratio (axisymmetric body); 0: L0 held fixed as in the paper
     */
    double gg_ratio;
    /* Rate/phase history (issue 21): a window enters it only with >= min_samples samples over
     * >= min_span_s of data; each window phase counts with sqrt(formal^2 + phase_floor^2); a
     * phase more than reject_sigma off the line through the others is voted out. */
    double min_span_s;
    double phase_floor_rad;
    double reject_sigma;
    double window_offset_s; /* first window ends this long after the first step (0: window_s) */
    /* Bound of the nutation angle for the honest gate: a gravity-gradient turn dtheta of the
     * nutation changes the mean phase rate by ~ w1 (1 + c) theta dtheta; with gg_ratio = 0 (no
     * torque model) the term is off. Paper: ~1.5 deg after spin-up, decaying. */
    double nut_bound_rad;
    /* Field-model error for the honest gate: direction error field_err_rad (R_E / r)^field_err_pow
     * (truncation of a degree-8 model: 0.3 deg at the surface), divided by sin(S, B). */
    double field_err_rad;
    double field_err_pow;
} ts_tos_config_t;

typedef struct {
    bool sun_valid;
    double s_body[3]; /* measured Sun unit vector, body */
    bool mag_valid;
    double b_body_nT[3]; /* measured field, body */
    bool ref_valid;      /* onboard models at this time */
    double s_ref[3];     /* Sun unit vector, inertial */
    double b_ref_nT[3];  /* field model, inertial */
    double n_ref[3];     /* ecliptic north pole, inertial (same frame) */
    double alt_km;       /* altitude for the gates */
    bool field_ok;       /* the field model is usable here (besides the altitude gate) */
    bool manoeuvre;      /* attitude-control manoeuvre (re-targeting) in progress */
    bool pos_valid;      /* position known (L0 gravity-gradient precession) */
    double r_eci_km[3];  /* position, inertial (same frame as s_ref) */
} ts_tos_input_t;

/* A fitted gamma model (eq 10 plus optional harmonics), valid from t_ref_us. */
typedef struct {
    bool valid;
    bool from_alg2;
    ts_time_us_t t_ref_us; /* tau = 0 */
    ts_time_us_t t_end_us; /* end of the data window: extrapolation starts here */
    uint8_t npar;
    unsigned harm;             /* harmonics in x[2..] */
    double x[TS_TOS_NPAR_MAX]; /* c1, c2 (rad, rad/s), then sin/cos amplitudes */
    double w_harm;             /* omega1 used for the harmonic regressors */
    double c_ratio;
    double resid_rms_rad;
    double cond;
    ts_time_us_t t_mid_us;   /* where the phase is best known (the data's weighted centroid) */
    double sigma_phase_rad;  /* 1-sigma phase at t_mid */
    double sigma_rate_radps; /* 1-sigma rate (one window, or the long-baseline line) */
    double sigma_l0_rad;     /* Algorithm II: phase 1-sigma from L0, common to every window */
    double span_s;           /* real time span of the data (first to last sample) */
    uint16_t n;
} ts_tos_solution_t;

/* Window accumulator of the weighted normal equations for the gamma model. */
typedef struct {
    bool open;
    ts_time_us_t t0_us;
    uint8_t npar;
    unsigned harm;
    double w_harm;
    double N[TS_TOS_NPAR_MAX * TS_TOS_NPAR_MAX]; /* lower triangle used */
    double b[TS_TOS_NPAR_MAX];
    double yy, wsum;
    double ferr_sum; /* sum of (R_E / r)^field_err_pow over the offered samples */
    uint16_t n, n_geom_skipped, n_outliers, consecutive_outliers;
    uint16_t n_ferr;
    bool have_prev;
    bool have_pending;       /* newest sample, committed once the next one confirms it */
    bool rate_locked;        /* rate prior from a solution (else config bounds) */
    ts_time_us_t t_first_us; /* first committed sample */
    ts_time_us_t t_prev_us;
    double gamma_prev; /* last accepted unwrapped gamma */
    ts_time_us_t t_pend_us;
    double g_pend, w_pend;
    double omega_prior;
} ts_tos_accum_t;

/* Algorithm II: sun-only fit of eqs (1)-(2) by eqs (12)-(16). */
typedef struct {
    bool open;
    ts_time_us_t t0_us;
    double dt_s;
    uint16_t n_grid; /* grid indices used so far (last index + 1) */
    uint16_t n;      /* valid samples */
    float alpha[TS_TOS_ALG2_MAX_SAMPLES], beta[TS_TOS_ALG2_MAX_SAMPLES];
    uint8_t valid[TS_TOS_ALG2_MAX_SAMPLES / 8];
    double omega_trial[TS_TOS_ALG2_NTRIAL];
    ts_sincos_gen_t g1[TS_TOS_ALG2_NTRIAL], g2[TS_TOS_ALG2_NTRIAL]; /* eq (16) */
    uint16_t gen_index;                                             /* grid index of g1/g2 */
    double Nm[TS_TOS_ALG2_NTRIAL][25]; /* M_A(w) = M_B(w): same sample times */
    double ba[TS_TOS_ALG2_NTRIAL][5], bb[TS_TOS_ALG2_NTRIAL][5];
    double aa, bbsum; /* sum alpha^2, sum beta^2 */
    double s_ref[3];  /* Sun (inertial) at the window start: fixed over 10 min */
    double n_ref[3];  /* ecliptic pole (inertial) at the window start */
    /* L0 estimation from Algorithm I attitudes inside the window */
    uint8_t n_att;
    bool
        want_sigma; /* the solve forms the phase sigma (Algorithm II pulses only; set after open) */
    double q_att[TS_TOS_L0_ATT_SAMPLES][4];
    ts_time_us_t t_att_us[TS_TOS_L0_ATT_SAMPLES];
    /* each attitude's gamma; at the window's close its residual against the window's fit */
    float g_att[TS_TOS_L0_ATT_SAMPLES];
    ts_time_us_t t_att_next_us;
} ts_tos_alg2_acc_t;

/* Result of one Algorithm II window. */
typedef struct {
    bool valid;
    ts_time_us_t t0_us;
    double A[5], B[5];
    double omega1, omega2;
    double J; /* eq (12) at the minimum, rad^2 */
    double J_trial[TS_TOS_ALG2_NTRIAL];
    double omega_trial[TS_TOS_ALG2_NTRIAL];
    double cond;
    /* formal 1-sigma of the spin phase of the fitted Sun circle (issue 21, honest gate):
     * s0^2 (N^-1_11 + N^-1_22) / 2 / (A2^2 + A3^2 + B2^2 + B3^2), s0^2 = J / (2n - 10) */
    double sigma_phase_rad;
    uint16_t n;
    bool clamped;
} ts_tos_alg2_fit_t;

typedef struct {
    bool armed;
    ts_time_us_t next_us;
    bool have_last;
    ts_time_us_t last_us; /* last pulse instant reached */
    uint32_t fired, jumps;
} ts_tos_pulse_t;

typedef struct {
    double omega_seed;    /* Algorithm II omega1 seed (w13 of the paper: -c2) */
    double l0_weight;     /* information of the L0 estimate, rad^-2 (1 / l0_sigma_rad^2) */
    double l0_sigma_rad;  /* 1-sigma of L0 per axis (0: uplinked, the ground's) */
    double win_sigma_rad; /* phase 1-sigma of the last Algorithm I window (< 0: refused) */
    double omega_long;    /* rate of the line through the history (0: none) */
    ts_time_us_t t_first_us, t_lock_us, t_last_data_us;
    double l0_ref[3]; /* L in the inertial frame */
    double l_body[3]; /* last L_m */
    ts_tos_pulse_t pulse;
    ts_time_us_t hist_t_us[TS_TOS_HIST]; /* phase-connected window centroids (oldest first) */
    double hist_gamma[TS_TOS_HIST];
    float hist_sigma[TS_TOS_HIST];    /* 1-sigma of each phase (formal and floor) */
    ts_time_us_t t_win_end_us;        /* the accumulating window closes here */
    double gg_turn_rad, gg_drift_rad; /* torque bound since the solution: turn, phase drift */
    ts_tos_solution_t sol;            /* solution in use for the pulses */
    ts_tos_alg2_fit_t fit2;           /* last Algorithm II fit */
    ts_tos_accum_t acc;
    ts_tos_alg2_acc_t a2;
    uint32_t flags; /* sticky window flags (cleared when a window succeeds) */
    uint32_t windows_ok, windows_refused, reacq;
    uint16_t windows_short, hist_rejects; /* windows kept out of the history; phases voted out */
    uint16_t l0_refused;                  /* Algorithm I windows kept out of L0 (short, no fit) */
    uint8_t mode;
    uint8_t active_alg; /* 1 or 2 for the accumulating window, 0 none */
    uint8_t n_hist;
    bool l0_known, window_done, have_t_first, ever_locked, in_manoeuvre;
    bool fit2_fresh; /* an Algorithm II fit (L_m) was made at this step */
    bool have_t_gg;  /* l0_ref is propagated to t_gg_us */
    ts_time_us_t t_gg_us;
} ts_tos_state_t;

typedef struct {
    uint32_t flags;
    bool pulse_armed;
    ts_time_us_t pulse_t_us;
    bool pulse_extrapolating;
    double gamma_rad;       /* model gamma at t, wrapped to (-pi, pi] */
    double omega1_radps;    /* -c2 of the solution in use */
    double phase_sigma_rad; /* predicted 1-sigma phase at t (the lock gate uses 3 x this) */
    bool window_done;       /* a window closed at this step: telemetry due */
    uint8_t active_alg;
} ts_tos_output_t;

/* ---- module contract ---- */
void ts_tos_config_default(ts_tos_config_t *c);
ts_status_t ts_tos_config_check(const ts_tos_config_t *c);
ts_status_t ts_tos_init(ts_tos_state_t *s, const ts_tos_config_t *c);
void ts_tos_reset(ts_tos_state_t *s);
ts_status_t ts_tos_step(ts_tos_state_t *s, const ts_tos_config_t *c, ts_time_us_t t_us,
                        const ts_tos_input_t *in, ts_tos_output_t *out);
/* Validate and apply a telecommand (0x0302..0x0307); refused ones change nothing. */
ts_status_t ts_tos_tc(ts_tos_state_t *s, ts_tos_config_t *c, ts_time_us_t t_us, uint16_t opcode,
                      const uint8_t *data, size_t len);
/* Serialise the 10-min telemetry set (interval start, A1..A5, B1..B5, omega1, omega2, L cosines,
 * TS instants, quality); returns the payload length (0 when cap is too small). */
size_t ts_tos_tm_payload(const ts_tos_state_t *s, uint8_t *buf, size_t cap);
#define TS_TOS_TM_PAYLOAD_BYTES 208

/* ---- pieces (public for tests, tools and benchmarks) ---- */
/* Sun-sensor input (paper, "Input of measured parameters"): raw codes K1, K2 to the unit vector
 * S_m, delta1 = lsb (K1 + K2/2) + theta, delta2 = lsb K2 + psi (arcmin; paper: lsb = 0.5),
 * S = (cos d1 cos d2, (-sin d2 + sin d1 cos d2)/sqrt2, (-sin d2 - sin d1 cos d2)/sqrt2). */
void ts_tos_sun_decode(uint16_t k1, uint16_t k2, double lsb_arcmin, double theta_arcmin,
                       double psi_arcmin, double s_body[3]);
/* Eqs (6)-(9): gamma of the pole from a vector pair measured in body (v1 exact, v2 second) and
 * known in the inertial frame. *sin_out = |v1_b x v2_b|. TS_ERR_SINGULAR for parallel pairs or a
 * pole along X. A_b_r (may be NULL) receives M. */
ts_status_t ts_tos_gamma(const double v1_b[3], const double v2_b[3], const double v1_r[3],
                         const double v2_r[3], const double n_r[3], double *gamma_rad,
                         double *sin_out, ts_m3_t *A_b_r);
/* Paper's epsilon rule (s1(c) step 4): the value congruent to gamma_new (mod 2 pi) such that the
 * decrement gamma_prev - result lies in [eps, eps + 2 pi). */
double ts_tos_unwrap_eps(double gamma_prev, double gamma_new, double eps);
/* Window accumulator. */
void ts_tos_accum_open(ts_tos_accum_t *a, ts_time_us_t t0_us, unsigned harm, double w_harm,
                       double c_ratio);
/* Add one unwrapped sample with weight w. */
void ts_tos_accum_add(ts_tos_accum_t *a, ts_time_us_t t_us, double gamma_unwrapped, double w,
                      double c_ratio);
/* Solve the window; TS_ERR_RANK / TS_ERR_ILLCOND as ts_cholesky_solve. */
ts_status_t ts_tos_accum_solve(const ts_tos_accum_t *a, const ts_tos_config_t *c,
                               ts_time_us_t t_end_us, ts_tos_solution_t *sol);
/* Model gamma (unwrapped) and its rate at t. */
double ts_tos_model_gamma(const ts_tos_solution_t *sol, ts_time_us_t t_us, double *rate_out);
/* Eq (11): first TS instant strictly after t_after_us (gamma = 0 mod 2 pi). */
ts_status_t ts_tos_next_ts(const ts_tos_solution_t *sol, ts_time_us_t t_after_us,
                           ts_time_us_t *t_ts_us);
/* Algorithm II. */
void ts_tos_alg2_open(ts_tos_alg2_acc_t *a, ts_time_us_t t0_us, double dt_s, double omega_seed,
                      double trial_step, double c_ratio);
/* Add the sun angles of grid sample t_us (alpha = atan2(Sy,Sx), beta = atan2(Sz,Sx)). */
ts_status_t ts_tos_alg2_add(ts_tos_alg2_acc_t *a, ts_time_us_t t_us, double alpha, double beta,
                            double c_ratio);
ts_status_t ts_tos_alg2_solve(const ts_tos_alg2_acc_t *a, double c_ratio, bool search,
                              double cond_limit, ts_tos_alg2_fit_t *fit);
/* L_m at t from a fit: unit(1, tan alpha_L, tan beta_L). */
void ts_tos_alg2_l_body(const ts_tos_alg2_fit_t *fit, ts_time_us_t t_us, double l_body[3]);
/* Formal 1-sigma (rad, per body angle) of L_m averaged over the times t_us[0..n-1]; -1 if none. */
double ts_tos_alg2_l_sigma(const ts_tos_alg2_acc_t *a, const ts_tos_alg2_fit_t *fit,
                           const ts_time_us_t *t_us, size_t n, double cond_limit);
/* Sun direction in body from the fitted eqs (1)-(2) at t. */
void ts_tos_alg2_s_body(const ts_tos_alg2_fit_t *fit, ts_time_us_t t_us, double s_body[3]);
/* Both at once (s_body may be NULL): the omega2 terms once, as the Algorithm II gamma points. */
void ts_tos_alg2_sl_body(const ts_tos_alg2_fit_t *fit, ts_time_us_t t_us, double s_body[3],
                         double l_body[3]);
/* Gravity-gradient precession of the angular momentum direction l (unit, inertial) over dt_s at
 * position r_eci_km: the spin-averaged torque 3 mu / r^3 (J_s - J_t) (l.r^) (r^ x l) divided by
 * |H| = J_s omega1 turns l about r^ by 3 mu / r^3 (k / omega1) (l.r^) dt, k = (J_s - J_t) / J_s.
 * Exact for a fixed position; TS_ERR_ARG for r = 0 or omega1 <= 0 (l unchanged). */
ts_status_t ts_tos_l0_precess(double l[3], const double r_eci_km[3], double k, double omega1_radps,
                              double dt_s);
/* Rate/phase history: connect the solution's centroid phase to the history, fit the line with
 * residual-based rejection and put its phase, rate and uncertainties into sol. */
void ts_tos_hist_connect(ts_tos_state_t *s, const ts_tos_config_t *c, ts_tos_solution_t *sol);
/* Pulse scheduler: next instant from the solution, once per spin, never doubled. */
void ts_tos_pulse_update(ts_tos_pulse_t *p, const ts_tos_solution_t *sol, ts_time_us_t t_us,
                         bool usable, double jump_rad, bool *jumped);

#endif
