/* Onboard orbit propagation (issue 5): force model (two-body, zonal J2..J4, Sun and Moon point
 * masses, exponential drag) and fixed-step integrators (classic RK4, Dormand-Prince 5(4) with the
 * embedded difference kept as a run-time error monitor, a Sundman-regularised mode for very
 * eccentric orbits) with Hermite interpolation between steps, state uplink by telecommand and
 * propagation spread over minor frames. See docs/orbit.md for equations and measured figures.
 *
 * Frames and units: position r_eci_km and velocity v_eci_kmps in GCRF/J2000 equatorial (the
 * zonal field is taken symmetric about its z axis: precession/nutation of the pole neglected),
 * time in onboard microseconds (time.h) at the interface, seconds since the state's epoch inside.
 *
 * Third bodies: the propagator never calls an ephemeris per force evaluation. It keeps a table
 * of Sun and Moon positions at the two ends of an interval [t0, t1] (ts_orbit_bodies_t) filled
 * from a provider callback (the onboard ephemeris, or ts_orbit_bodies_mean for tests) every
 * body_update_s seconds, and interpolates linearly inside it. The interpolation error over 600 s
 * is ~0.12 km for the Moon, a relative error of 3e-7 in its tidal acceleration.
 *
 * All storage is in the caller's structs (workspace included); no heap, no static state.
 */
#ifndef TOPSPIN_ORBIT_H
#define TOPSPIN_ORBIT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "topspin/codec.h"
#include "topspin/status.h"
#include "topspin/time.h"

/* ---- constants table (docs/orbit.md s1 lists the sources) ---- */
#define TS_ORBIT_MU_EARTH_KM3S2 398600.4418    /* EGM96 / WGS84 GM */
#define TS_ORBIT_RE_KM 6378.137                /* WGS84 / EGM96 equatorial radius */
#define TS_ORBIT_J2 1.08262668355e-3           /* EGM96: -sqrt(5) C20 */
#define TS_ORBIT_J3 (-2.53265648533e-6)        /* EGM96: -sqrt(7) C30 */
#define TS_ORBIT_J4 (-1.61962159137e-6)        /* EGM96: -3 C40 */
#define TS_ORBIT_MU_SUN_KM3S2 1.32712440018e11 /* DE405 GM_sun */
#define TS_ORBIT_MU_MOON_KM3S2 4902.800066     /* DE430 GM_moon */
#define TS_ORBIT_W_EARTH_RADPS 7.292115e-5     /* Earth rotation rate (for the drag wind) */

/* ---- force model ---- */
enum {
    TS_ORBIT_F_J2 = 1u << 0,
    TS_ORBIT_F_J3 = 1u << 1,
    TS_ORBIT_F_J4 = 1u << 2,
    TS_ORBIT_F_SUN = 1u << 3,
    TS_ORBIT_F_MOON = 1u << 4,
    TS_ORBIT_F_DRAG = 1u << 5,
    /* zonal harmonics about the mean pole of date (IAU 1976 precession, evaluated at each
     * third-body table refresh: needs SUN or MOON) instead of the J2000 z axis: 0.36 deg in 2026,
     * 3 km per day on a 500 km perigee (docs/orbit.md s3) */
    TS_ORBIT_F_POLE_OF_DATE = 1u << 6
}; /* the central two-body term is always on */

typedef struct {
    uint32_t flags; /* TS_ORBIT_F_* */
    double mu_km3s2, re_km, j2, j3, j4;
    double mu_sun_km3s2, mu_moon_km3s2;
    /* exponential atmosphere rho = rho0 exp(-(h - h0)/H), h = |r| - re (spherical Earth),
     * co-rotating with the Earth; drag a = -1/2 (Cd A/m) rho |v_rel| v_rel */
    double drag_rho0_kgm3, drag_h0_km, drag_scale_km, drag_cda_m_m2kg, w_earth_radps;
} ts_orbit_forces_t;

/* Third-body table over [t0, t1] (seconds since the propagator epoch), exact at both ends:
 * Sun r0 + dt dr (the chord; its 0.27 km sag over 600 s is 2e-9 of the Sun distance), Moon
 * r0 + dt (dr + dt c) with c = half its geocentric Kepler acceleration at t0 (the chord alone
 * sags 0.12 km over 600 s, which cost metres over an INTERBALL Tail revolution). */
typedef struct {
    double t0_s, t1_s;
    double r_sun_km[3], dr_sun_kmps[3];
    double r_moon_km[3], dr_moon_kmps[3], c_moon_kms2[3];
    bool valid;
    double pole_eci[3]; /* mean pole of date at t0 (unit, GCRF), with TS_ORBIT_F_POLE_OF_DATE */
    bool pole_valid;
} ts_orbit_bodies_t;

/* Provider of Sun and Moon geocentric positions (GCRF, km) at onboard time t_us. */
typedef ts_status_t (*ts_orbit_ephem_fn)(void *ctx, ts_time_us_t t_us, double r_sun_eci_km[3],
                                         double r_moon_eci_km[3]);

/* Defaults of the constants table with the given force flags. */
void ts_orbit_forces_default(ts_orbit_forces_t *f, uint32_t flags);
/* Acceleration (km/s^2) at position r, velocity v and time t_s (bodies may be NULL when neither
 * Sun nor Moon is on). Pure function of its arguments. */
void ts_orbit_accel(const ts_orbit_forces_t *f, const ts_orbit_bodies_t *b, double t_s,
                    const double r_eci_km[3], const double v_eci_kmps[3], double a_eci_kms2[3]);
/* Geopotential U (km^2/s^2, a = grad U) of the central term and the zonals that are on. */
double ts_orbit_potential(const ts_orbit_forces_t *f, const double r_eci_km[3]);
/* Energy v^2/2 - U: conserved by the two-body + zonal field (time-invariant, axisymmetric). */
double ts_orbit_energy(const ts_orbit_forces_t *f, const double r_eci_km[3],
                       const double v_eci_kmps[3]);

/* Fill the table for [t0_s, t1_s] from the provider (at epoch_us + t seconds). On a provider
 * error (or non-finite output) the table is left unchanged. */
ts_status_t ts_orbit_bodies_fill(ts_orbit_bodies_t *b, ts_orbit_ephem_fn fn, void *ctx,
                                 ts_time_us_t epoch_us, double t0_s, double t1_s);
/* Interpolated positions at t_s (linear; extrapolates outside [t0, t1]). */
void ts_orbit_bodies_at(const ts_orbit_bodies_t *b, double t_s, double r_sun_km[3],
                        double r_moon_km[3]);
/* Test/fallback provider (NOT the flight ephemeris: the Moon is off by degrees): the Sun from the
 * Astronomical Almanac low-precision series (about 0.01 deg), the Moon on a circular orbit of
 * 384,400 km at the mean longitude, inclined 5.145 deg to the ecliptic with a regressing node.
 * Definition in docs/orbit.md s2 (re-implemented independently by the Python reference).
 * ctx is unused (may be NULL). */
ts_status_t ts_orbit_bodies_mean(void *ctx, ts_time_us_t t_us, double r_sun_eci_km[3],
                                 double r_moon_eci_km[3]);
/* Flight provider: the onboard ephemeris of ephem.h (ts_sun_pos_eci: AA series, 0.01 deg;
 * ts_moon_pos_eci: Brown/Montenbruck-Gill, a few arcmin). ctx is unused (may be NULL).
 * TS_ERR_ARG for a null output; outside the series' span (1950-2050) the positions are written
 * and the status is TS_OK (less accurate, still used). */
ts_status_t ts_orbit_bodies_onboard(void *ctx, ts_time_us_t t_us, double r_sun_eci_km[3],
                                    double r_moon_eci_km[3]);

/* ---- integrators ---- */
#define TS_ORBIT_NY 7 /* y = [r (km), v (km/s), t (s since epoch)] */
#define TS_ORBIT_MAX_STAGES 7

typedef enum { TS_ORBIT_RK4 = 0, TS_ORBIT_DP54 = 1 } ts_orbit_method_t;

/* Sundman clock dt = (r / L)^p ds: p = 1 makes s the eccentric anomaly (over n), p = 3/2 the
 * "intermediate" anomaly, p = 2 follows the true anomaly (docs/orbit.md s4). */
typedef enum {
    TS_ORBIT_SUNDMAN_1 = 0,
    TS_ORBIT_SUNDMAN_3_2 = 1,
    TS_ORBIT_SUNDMAN_2 = 2
} ts_orbit_sundman_t;

/* Right-hand side: physical time (dy/dt) or Sundman fictitious time s with dt = (r / L)^p ds
 * (docs/orbit.md s4): dy/ds = (r / L)^p [v, a, 1], L = the osculating semi-major axis. With
 * p = 1, ds = dE / n (E eccentric anomaly): uniform steps in s are uniform in E, and an
 * s-revolution lasts one period. */
typedef struct {
    const ts_orbit_forces_t *forces;
    const ts_orbit_bodies_t *bodies; /* may be NULL without Sun and Moon */
    bool regularized;
    double sundman_len_km; /* L */
    ts_orbit_sundman_t sundman;
} ts_orbit_rhs_t;

typedef struct {
    double k[TS_ORBIT_MAX_STAGES][TS_ORBIT_NY];
    double ytmp[TS_ORBIT_NY];
    double f0[TS_ORBIT_NY]; /* derivative at the step's start (FSAL cache) */
    bool f0_valid;
} ts_orbit_work_t;

void ts_orbit_rhs(const ts_orbit_rhs_t *rhs, const double y[TS_ORBIT_NY], double dy[TS_ORBIT_NY]);
/* One fixed step of size h (seconds, or fictitious seconds when regularised), in place.
 * The derivative at the start is w->f0 when w->f0_valid, else evaluated; on return w->f0 holds
 * the derivative at the new point (so each step costs 4 evaluations for RK4, 6 for DP5(4)).
 * ts_orbit_dp54_step returns the position norm (km) of the embedded 5th - 4th order difference. */
void ts_orbit_rk4_step(const ts_orbit_rhs_t *rhs, double y[TS_ORBIT_NY], double h,
                       ts_orbit_work_t *w);
double ts_orbit_dp54_step(const ts_orbit_rhs_t *rhs, double y[TS_ORBIT_NY], double h,
                          ts_orbit_work_t *w);

/* Hermite interpolation between two nodes (t, r, v, a at each): position by the quintic that
 * matches r, v, a at both ends (error O(h^6)), velocity by its derivative. TS_ERR_ARG when the
 * nodes coincide; t may lie outside [t0, t1] (extrapolation, not recommended). */
typedef struct {
    double t_s;
    double r_km[3], v_kmps[3], a_kms2[3];
} ts_orbit_node_t;
ts_status_t ts_orbit_hermite(const ts_orbit_node_t *n0, const ts_orbit_node_t *n1, double t_s,
                             double r_km[3], double v_kmps[3]);

/* ---- elements helpers ---- */
/* Sundman clock rate dt/ds = q^p for q = r / L. */
double ts_orbit_sundman_rate(ts_orbit_sundman_t p, double q);
/* Osculating two-body semi-major axis (km); <= 0 or non-finite for non-elliptic states. */
double ts_orbit_sma_km(double mu_km3s2, const double r_km[3], const double v_kmps[3]);
/* Semi-major axis (km) from the energy with the zonal potential that f has on:
 * a = -GM / (2 (v^2/2 - U)). It is the one that sets the mean motion: at a 500 km perigee of a
 * 0.94 orbit the J2 term moves the two-body osculating a by 10 % (and the step count with it). */
double ts_orbit_energy_sma_km(const ts_orbit_forces_t *f, const double r_km[3],
                              const double v_kmps[3]);
/* Fictitious-time span (s) of a duration dt_s for the Sundman clock p with L = a (energy a
 * above), on the Kepler orbit of (r, v) with that a: (1/n) int_{E0}^{E1} (1 - e cos E)^(1 - p) dE
 * (exact for p = 1; whole revolutions by the periodic trapezoid rule, the rest by Simpson, 128
 * intervals). TS_ERR_RANGE if not elliptic. */
ts_status_t ts_orbit_sundman_span(const ts_orbit_forces_t *f, const double r_km[3],
                                  const double v_kmps[3], double dt_s, ts_orbit_sundman_t p,
                                  double *ds_s);
/* Fictitious per physical time over one revolution of that Kepler orbit (1 for p = 1): the s
 * step that makes the mean time step step_s is step_s times this. 64 cosines: ~10k instructions
 * on the M7, paid at uplink in regularised mode only. */
ts_status_t ts_orbit_sundman_s_per_t(const ts_orbit_forces_t *f, const double r_km[3],
                                     const double v_kmps[3], ts_orbit_sundman_t p, double *ratio);

/* ---- onboard propagator (module contract) ---- */
typedef struct {
    ts_orbit_forces_t forces;
    ts_orbit_method_t method;
    bool regularized;
    ts_orbit_sundman_t sundman;  /* clock exponent when regularised (default 3/2) */
    double step_s;               /* fixed step (mean time step when regularised), > 0 */
    double err_limit_km;         /* DP5(4) monitor: limit on the per-step embedded difference */
    double body_update_s;        /* third-body table interval (>= step), used with Sun/Moon */
    uint16_t max_steps_per_call; /* frame budget: integration steps per ts_orbit_step call */
    double min_radius_km;        /* uplink refused below this radius (the Earth's surface) */
    ts_orbit_ephem_fn ephem;     /* required with Sun or Moon */
    void *ephem_ctx;
} ts_orbit_config_t;

typedef struct {
    ts_time_us_t epoch_us;      /* time origin of the integration (last uplink) */
    double y[TS_ORBIT_NY];      /* current node */
    ts_orbit_node_t node, prev; /* current and previous nodes (Hermite) */
    bool has_state, has_prev;
    double sundman_len_km;
    double sundman_s_per_t; /* fictitious per physical time over a Kepler revolution */
    ts_orbit_bodies_t bodies;
    ts_orbit_work_t work;
    uint32_t steps, monitor_trips, uplinks, uplinks_refused;
    double err_est_km, err_est_max_km; /* DP5(4) monitor: last and largest */
} ts_orbit_state_t;

/* State uplink: time + 6 Cartesian elements (telecommand TS_TC_ORBIT_UPLINK). */
typedef struct {
    ts_time_us_t t_us;
    double r_eci_km[3], v_eci_kmps[3];
} ts_orbit_uplink_t;

typedef struct {
    bool uplink_valid; /* apply uplink before propagating */
    ts_orbit_uplink_t uplink;
} ts_orbit_input_t;

typedef struct {
    ts_status_t status;
    bool valid;       /* r, v are the state at t_us */
    bool catching_up; /* the frame budget ran out before t_us was reached: call again */
    ts_time_us_t t_us;
    double r_eci_km[3], v_eci_kmps[3];
    uint16_t steps_this_call;
    double err_est_km; /* DP5(4) monitor value of the last step (0 with RK4) */
} ts_orbit_output_t;

/* Telecommand: opcode 0x0201, data = i64 t_us, then x y z (km) vx vy vz (km/s) as big-endian
 * IEEE-754 doubles: 56 bytes. */
#define TS_TC_ORBIT_UPLINK 0x0201
#define TS_ORBIT_UPLINK_LEN 56u

/* Defaults: RK4, 10 s, J2 + Sun + Moon from ts_orbit_bodies_onboard, 600 s body table,
 * 8 steps per call, r_min = Re. */
void ts_orbit_config_default(ts_orbit_config_t *c);
ts_status_t ts_orbit_init(ts_orbit_state_t *s, const ts_orbit_config_t *c);
void ts_orbit_reset(ts_orbit_state_t *s);
/* Validate a state: TS_ERR_INVALID_INPUT (non-finite), TS_ERR_RANGE (|r| < min_radius_km: under
 * the surface; or v^2/2 - mu/r >= 0: parabolic/hyperbolic). */
ts_status_t ts_orbit_check_state(const ts_orbit_config_t *c, const double r_eci_km[3],
                                 const double v_eci_kmps[3]);
/* Decode and validate an uplink telecommand payload (nothing applied). */
ts_status_t ts_orbit_tc_decode(const ts_orbit_config_t *c, const uint8_t *data, size_t len,
                               ts_orbit_uplink_t *out);
/* Install a validated state as the new epoch. Refused states keep the previous one. */
ts_status_t ts_orbit_set_state(ts_orbit_state_t *s, const ts_orbit_config_t *c,
                               const ts_orbit_uplink_t *u);
/* Advance towards t_us with at most max_steps_per_call steps and output the state at t_us
 * (Hermite-interpolated between the last two nodes). Status: TS_OK; TS_ERR_LIMIT when the DP5(4)
 * monitor exceeded err_limit_km in this call (result still produced); TS_ERR_STATE before any
 * state; TS_ERR_TIME for t_us before the previous node (no backward propagation); TS_ERR_RANGE
 * (from the uplink) with the previous state kept; TS_ERR_INVALID_INPUT when a step produced a
 * non-finite or sub-surface state (the step is undone and the state kept). */
ts_status_t ts_orbit_step(ts_orbit_state_t *s, const ts_orbit_config_t *c, ts_time_us_t t_us,
                          const ts_orbit_input_t *in, ts_orbit_output_t *out);

/* Ground/test driver: propagate (r, v) over duration_s with n_steps fixed steps (regularised:
 * n_steps steps in fictitious time sized by the Kepler clock, mean time step duration_s / n_steps;
 * perturbations change the clock, so steps are added until the end time is passed (at most
 * n_steps/4 + 8, else TS_ERR_NOT_CONVERGED) and the end state is Hermite-interpolated). Uses
 * c->forces, method, regularized, err_limit_km, body_update_s, ephem; step_s and max_steps_per_call
 * are ignored. *steps_out (may be NULL) = steps taken; *err_max_km (may be NULL) = largest DP5(4)
 * monitor. */
ts_status_t ts_orbit_propagate(ts_orbit_state_t *s, const ts_orbit_config_t *c,
                               const ts_orbit_uplink_t *u0, double duration_s, uint32_t n_steps,
                               double r_km[3], double v_kmps[3], uint32_t *steps_out,
                               double *err_max_km);

#endif
