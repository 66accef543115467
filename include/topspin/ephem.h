/* Onboard ephemerides and Earth frames: Sun, Moon, ecliptic pole, GMST/ERA, ECI/ECEF/NED,
 * WGS-84 geodetic coordinates, eclipse (cylindrical and conical shadow).
 *
 * Frames (docs/env.md s2):
 * - ECI  = GCRF, realised as the J2000 mean equator and equinox (the 23 mas frame bias is
 *          ignored). Every vector called *_eci here is in that frame.
 * - MOD  = mean equator and equinox of date: r_mod = P(t) r_eci, P the IAU 1976 precession
 *          (Lieske 1977: zeta_A, z_A, theta_A).
 * - ECEF = Earth-fixed (ITRF axes, polar motion ignored).
 * Earth rotation, two paths:
 * - TS_EARTH_ROT_J2000 (default, J2000-consistent): r_ecef = R3(GMST) P(t) r_eci. Nutation and
 *   the equation of the equinoxes are ignored: error <= ~20 arcsec (0.006 deg), measured against
 *   astropy's ITRS<->GCRS in test/py/test_env_ephem.py.
 * - TS_EARTH_ROT_GMST_ONLY (legacy; what many small-satellite codes do): r_ecef = R3(GMST) r_eci,
 *   i.e. the mean-of-date frame is taken for J2000. The error is the accumulated precession,
 *   50.3 arcsec/yr since 2000: 0.36 deg in 2026, 0.5 deg in 2036 -- the 0.4-0.6 deg INTERBALL
 *   discrepancy. Kept for comparison and for matching legacy ground software only.
 * - NED: local north, east, down at a (geodetic or geocentric) latitude and longitude.
 * Time: onboard TT microseconds (time.h); UT1 = UTC for the Earth rotation angles.
 * Units: km, rad, unit vectors for directions. All functions are pure (no state, no heap).
 * Statuses: TS_ERR_ARG for a null output (nothing written), TS_ERR_RANGE for non-finite
 * angles (nothing written); the Sun and Moon series return TS_ERR_LIMIT (result still written)
 * outside 1950-2050, the span over which their accuracy is stated.
 */
#ifndef TOPSPIN_EPHEM_H
#define TOPSPIN_EPHEM_H

#include <stdbool.h>
#include "topspin/math.h"
#include "topspin/status.h"
#include "topspin/time.h"

#define TS_AU_KM 149597870.7
#define TS_WGS84_A_KM 6378.137
#define TS_WGS84_F (1.0 / 298.257223563)
#define TS_R_EARTH_KM TS_WGS84_A_KM /* shadow and limb radius */
#define TS_R_SUN_KM 696000.0
#define TS_R_MOON_KM 1737.4
#define TS_OBLIQUITY_J2000_RAD (84381.448 / 3600.0 * TS_DEG2RAD)

typedef enum { TS_EARTH_ROT_J2000 = 0, TS_EARTH_ROT_GMST_ONLY = 1 } ts_earth_rot_t;

/* Greenwich mean sidereal time, IAU 1982 (Aoki et al. 1982), UT1 = UTC, in [0, 2 pi). */
double ts_gmst_rad(ts_time_us_t t_us);
/* Earth rotation angle (IERS Conventions 2003, eq. 5.15), in [0, 2 pi). */
double ts_era_rad(ts_time_us_t t_us);
/* Precession matrix of date, r_mod = P r_eci (IAU 1976, Lieske et al. 1977). */
ts_status_t ts_precession_mod_from_eci(ts_time_us_t t_us, ts_m3_t *P_mod_eci);
/* Mean obliquity of the ecliptic of date (IAU 1976), rad. */
double ts_obliquity_mean_rad(ts_time_us_t t_us);
/* Earth-fixed from inertial: r_ecef = A_ecef_eci r_eci. TS_ERR_ARG for an unknown mode. */
ts_status_t ts_dcm_ecef_from_eci(ts_time_us_t t_us, ts_earth_rot_t mode, ts_m3_t *A_ecef_eci);
/* Local NED from ECEF at a latitude (geodetic or geocentric: the one the caller's "down" means)
 * and longitude: v_ned = A_ned_ecef v_ecef. */
ts_status_t ts_dcm_ned_from_ecef(double lat_rad, double lon_rad, ts_m3_t *A_ned_ecef);
/* WGS-84 geodetic (lat, lon rad, h km) -> ECEF km. */
ts_status_t ts_geodetic_to_ecef(double lat_gd_rad, double lon_rad, double h_km,
                                double r_ecef_km[3]);
/* ECEF -> WGS-84 geodetic (fixed-point iteration on the latitude, 6 steps: < 1 mm for
 * |h| < 10^5 km). TS_ERR_SINGULAR at the Earth's centre. */
ts_status_t ts_ecef_to_geodetic(const double r_ecef_km[3], double *lat_gd_rad, double *lon_rad,
                                double *h_km);

/* Sun: Astronomical Almanac low-precision series (AA 2019 p. C5: 0.01 deg 1950-2050), mean
 * equinox of date (with aberration), precessed to J2000. sun_eci unit vector (geocentric,
 * apparent); dist_km (may be NULL) Earth-Sun distance. */
ts_status_t ts_sun_eci(ts_time_us_t t_us, double sun_eci[3], double *dist_km);
/* Sun position vector, km (geocentric). */
ts_status_t ts_sun_pos_eci(ts_time_us_t t_us, double r_sun_eci_km[3]);
/* Moon: Brown's lunar theory truncated as in Montenbruck & Gill (2000) eq. 3.47-3.48 (ecliptic
 * and equinox J2000 by construction), a few arcmin; geocentric position, km. */
ts_status_t ts_moon_pos_eci(ts_time_us_t t_us, double r_moon_eci_km[3]);
/* Ecliptic north pole in ECI: of_date = false: J2000 ecliptic (0, -sin eps0, cos eps0);
 * of_date = true: the mean ecliptic of date (IAU 1976 precession of the ecliptic). */
ts_status_t ts_ecliptic_pole_eci(ts_time_us_t t_us, bool of_date, double k_eci[3]);

/* ---- eclipse ---- */
typedef enum { TS_SHADOW_CYLINDRICAL = 0, TS_SHADOW_CONICAL = 1 } ts_shadow_model_t;
typedef enum { TS_SUNLIT = 0, TS_PENUMBRA = 1, TS_UMBRA = 2, TS_ANTUMBRA = 3 } ts_shadow_t;
/* Fraction nu in [0, 1] of the solar disk visible from r_eci_km (1 = full Sun), Earth a sphere
 * of radius TS_R_EARTH_KM. Cylindrical: nu is 0 or 1. Conical: disk-overlap area of the Sun and
 * Earth disks seen from the satellite (Montenbruck & Gill 2000, s3.4.2, eq. 3.85-3.89).
 * TS_ERR_ARG for null or non-finite input, TS_ERR_SINGULAR when r is inside the Earth. */
ts_status_t ts_eclipse(const double r_eci_km[3], const double r_sun_eci_km[3],
                       ts_shadow_model_t model, double *nu, ts_shadow_t *kind);

#endif
