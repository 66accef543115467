/* USSP gravity-gradient ACS (GGACS) and preliminary magnetic ACS (PMACS): onboard sequencing.
 *
 * Source: Ovchinnikov & Dyachenko, "Universal Small Space Platform: Orientation Aspects"
 * (seed002 L5030-L5168, digest s4(d)). The operating sequence is
 *   1. after separation the float is uncaged and the magnetic spring switched on;
 *   2. the float drags the body into rotation with the field H (magnetic orientation mode, the
 *      longitudinal axis along +H, unique because of the spring);
 *   3. near a geomagnetic pole, where H is almost vertical, the spring is switched off and the
 *      boom deployed;
 *   4. after a transient, the longitudinal (boom) axis tracks the local vertical (GG mode).
 * This module decides each step from the magnetometer and an onboard orbit + field model
 * (both supplied as inputs each step: the module never computes an ephemeris itself), with a
 * timeout, a bounded number of retries and a telecommand override for every step. Every phase
 * change is reported in the output (the application telemeters it and logs it as an executive
 * mode transition).
 *
 * Frames and units: body axes; "eci" = GCRF. Field in nT, rates rad/s, angles rad, time us.
 * The boom axis (ECD at its tip, pointing to the Earth in the wanted GG mode) is boom_axis_body.
 * With the spring on, the boom axis settles along +H (spring_sign = +1) or -H (-1).
 */
#ifndef TOPSPIN_GGACS_H
#define TOPSPIN_GGACS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "topspin/status.h"
#include "topspin/time.h"

/* Phases (also the executive modes of the USSP application, same numbers). */
typedef enum {
    TS_GGACS_PH_CAGED = 0, /* after separation: float caged, spring off, waiting uncage delay */
    TS_GGACS_PH_MAG_ACQ,   /* float uncaged, spring on: waiting for the magnetic mode */
    TS_GGACS_PH_MAG_MODE,  /* magnetic mode reached: waiting for a near-pole pass */
    TS_GGACS_PH_DEPLOY,    /* spring off, boom deploying: waiting for the deployed switch */
    TS_GGACS_PH_GG_ACQ,    /* boom out: waiting for GG capture (libration below the limit) */
    TS_GGACS_PH_GG_MODE,   /* gravity-gradient mode, monitored */
    TS_GGACS_PH_HOLD,      /* autonomy stopped (retries exhausted or telecommand): ground acts */
    TS_GGACS_PH_COUNT
} ts_ggacs_phase_t;

/* Why a transition happened (telemetry "reason"; 0x06xx = the telecommand opcode). */
typedef enum {
    TS_GGACS_WHY_NONE = 0,
    TS_GGACS_WHY_DELAY,         /* uncage delay elapsed */
    TS_GGACS_WHY_MAG_SETTLED,   /* magnetometer: field steady in body and along the boom axis */
    TS_GGACS_WHY_POLE_PASS,     /* model near-pole pass confirmed by the magnetometer */
    TS_GGACS_WHY_DEPLOYED,      /* boom deployed switch */
    TS_GGACS_WHY_GG_CAPTURED,   /* libration bound below the capture limit for the hold time */
    TS_GGACS_WHY_GG_LOST,       /* libration bound above the loss limit in GG mode */
    TS_GGACS_WHY_TIMEOUT_RETRY, /* a step timed out: retried */
    TS_GGACS_WHY_TIMEOUT_HOLD,  /* a step timed out with no retry left: HOLD */
    TS_GGACS_WHY_DEPLOY_ASSUMED /* no switch after all deploy pulses: proceed, flagged */
} ts_ggacs_why_t;

/* Telecommands (opcode range 0x06xx). */
enum {
    TS_GGACS_TC_NEXT = 0x0601,      /* force the transition out of the current phase; no data */
    TS_GGACS_TC_SET_PHASE = 0x0602, /* data: u8 phase; enters it with fresh timers */
    TS_GGACS_TC_AUTONOMY = 0x0603,  /* data: u8 0/1: freeze / resume autonomous transitions */
    TS_GGACS_TC_SPRING = 0x0604,    /* data: u8 0/1: direct spring command (overrides phase) */
    TS_GGACS_TC_DEPLOY = 0x0605,    /* no data: deploy now (spring off, boom out) */
    TS_GGACS_TC_CAGE = 0x0606,      /* data: u8 0/1: direct cage command */
    TS_GGACS_TC_RELEASE = 0x0607    /* no data: drop direct device overrides */
};

typedef struct {
    double boom_axis_body[3]; /* unit, boom/longitudinal axis */
    double spring_sign;       /* +1: boom settles along +H with the spring on; -1: along -H */
    /* step 1 */
    double uncage_delay_s; /* separation -> uncage + spring on */
    /* step 2: magnetic mode detection from the magnetometer */
    double mag_rate_max_radps; /* filtered apparent rotation rate of b in body */
    double mag_angle_max_rad;  /* filtered angle between b and spring_sign * boom axis */
    double mag_filter_tau_s;   /* first-order filter of both */
    double mag_hold_s;         /* both below their limits for this long */
    double mag_timeout_s;      /* no magnetic mode in this time: retry (spring cycled) */
    uint8_t mag_retries;       /* then HOLD */
    /* step 3: near-pole pass from the model, confirmed by the magnetometer */
    double pole_cone_rad;  /* model: boom axis (along spring_sign*H) within this of nadir */
    double pole_bmag_tol;  /* |B_meas|/|B_model| - 1 within +/- this */
    double pole_timeout_s; /* no confirmed pass in this time: retry (re-enter MAG_ACQ) */
    uint8_t pole_retries;  /* then HOLD */
    /* step 4: deployment */
    double deploy_timeout_s; /* per deploy pulse, waiting for the switch */
    uint8_t deploy_retries;  /* extra pulses; after them proceed flagged "assumed" */
    /* step 5: GG mode monitor */
    double gg_window_s;    /* libration bound = max over this sliding window (1 revolution) */
    double gg_capture_rad; /* capture: bound below this for gg_window_s */
    double gg_lost_rad;    /* lost / inverted: bound above this in GG mode */
    double gg_timeout_s;   /* no capture in this time: HOLD (a boom cannot be re-stowed) */
    double mag_max_gap_s;  /* magnetometer gap longer than this resets the filters */
} ts_ggacs_config_t;

/* Fill c with the default (USSP) values; boom along +z, spring_sign +1. */
void ts_ggacs_config_default(ts_ggacs_config_t *c);

/* sliding-window maximum of the libration bound, bins of window/32 */
#define TS_GGACS_WIN_BINS 32

typedef struct {
    ts_ggacs_phase_t phase;
    ts_time_us_t t_phase_us; /* entry time of the current phase (timers) */
    ts_time_us_t t_ok_us;    /* start of the current "condition met" interval, or -1 */
    bool started;
    ts_time_us_t t_start_us, t_last_us;
    uint8_t retries; /* used in the current step */
    bool autonomy;   /* false: autonomous transitions frozen (telecommand) */
    /* direct device overrides by telecommand: -1 none, 0 off, 1 on */
    int8_t ovr_spring, ovr_cage;
    bool deploy_cmd;     /* boom deploy line (latched once deployment started) */
    bool deploy_assumed; /* proceeded without the deployed switch */
    /* magnetometer filters */
    bool mag_prev_valid;
    ts_time_us_t t_mag_prev_us;
    double b_prev_unit[3];
    double rate_f_radps, angle_f_rad;
    bool filt_init;
    /* libration bound, sliding-window maximum */
    double win_max_rad[TS_GGACS_WIN_BINS];
    int64_t win_bin;            /* index of the current bin (time / bin length) */
    uint32_t win_filled;        /* bins filled since the window was reset */
    double pole_prev_rad;       /* previous model pole angle (minimum detection), -1 none */
    ts_ggacs_phase_t hold_from; /* phase whose device commands HOLD keeps */
    ts_ggacs_phase_t last_from;
    uint16_t last_reason;
    /* counters for telemetry */
    uint32_t transitions, bad_inputs;
} ts_ggacs_state_t;

typedef struct {
    bool mag_valid;
    double b_body_nT[3];
    bool model_valid; /* onboard orbit + field model */
    double r_eci_km[3];
    double b_model_eci_nT[3];
    bool boom_switch_valid, boom_deployed; /* deployment end switch */
} ts_ggacs_input_t;

typedef struct {
    ts_ggacs_phase_t phase;
    bool transition; /* a phase change happened in this step */
    ts_ggacs_phase_t from;
    uint16_t reason; /* ts_ggacs_why_t or the telecommand opcode */
    /* device commands */
    bool float_caged, spring_on, boom_deploy;
    /* monitors (valid when the inputs allowed them this step) */
    double mag_rate_f_radps, mag_angle_f_rad;
    double pole_angle_rad; /* model: angle of spring_sign*H from nadir (NaN-free, -1 unknown) */
    double lib_bound_rad;  /* this step's lower bound on the boom-to-nadir angle, -1 unknown */
    double lib_window_rad; /* max of the bound over the window (libration amplitude), -1 */
    bool earth_pointing;   /* GG phases: window bound below gg_lost_rad */
    bool deploy_assumed;
    uint8_t retries;
} ts_ggacs_output_t;

ts_status_t ts_ggacs_init(ts_ggacs_state_t *s, const ts_ggacs_config_t *c);
void ts_ggacs_reset(ts_ggacs_state_t *s);
/* One step. Invalid or non-finite inputs: the monitors that need them are skipped, timers still
 * run, TS_ERR_INVALID_INPUT is returned (the outputs stay defined). */
ts_status_t ts_ggacs_step(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                          const ts_ggacs_input_t *in, ts_ggacs_output_t *out);
/* Telecommand (opcode TS_GGACS_TC_*, data as documented). Validates everything before applying. */
ts_status_t ts_ggacs_command(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                             uint16_t opcode, const uint8_t *data, size_t len);

/* Onboard reference model of the USSP application: circular orbit with the J2 node drift and a
 * tilted-dipole field (IGRF degree-1 Gauss coefficients) rotating with the Earth (ERA only; the
 * 0.35 deg of precession since J2000 is far below the 15 deg pole cone). The paper's fast model
 * uses "the first four multipoles" (digest s4(c)); the dipole is the first. */
typedef struct {
    double sma_km, inc_rad, raan_rad, u0_rad; /* argument of latitude u0 at t0 */
    ts_time_us_t t0_us;
    double g10_nT, g11_nT, h11_nT;
} ts_ggacs_model_config_t;
void ts_ggacs_model_default(ts_ggacs_model_config_t *m); /* 800 km polar, IGRF-14 2025 dipole */
ts_status_t ts_ggacs_model_eval(const ts_ggacs_model_config_t *m, ts_time_us_t t_us,
                                double r_eci_km[3], double b_eci_nT[3]);
/* Tilted dipole field at an Earth-fixed position (nT, Earth-fixed axes). */
void ts_ggacs_dipole_ecef(const ts_ggacs_model_config_t *m, const double r_ecef_km[3],
                          double b_ecef_nT[3]);

/* Pieces, public for tests. */
/* Lower bound of the angle between boom axis and nadir from one field measurement:
 * | angle(b_body, boom) - angle(b_model, nadir) | (spherical triangle inequality). */
double ts_ggacs_lib_bound(const double b_body_nT[3], const double boom_axis_body[3],
                          const double b_model_eci_nT[3], const double r_eci_km[3]);
/* Angle between s*b_model and nadir (-r). */
double ts_ggacs_pole_angle(const double b_model_eci_nT[3], const double r_eci_km[3], double sign);

#endif
