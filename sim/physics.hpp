// Truth physics: orbit force model and truth propagator, environment, attitude dynamics.
#ifndef TSIM_PHYSICS_HPP
#define TSIM_PHYSICS_HPP

#include <vector>

#include "core.hpp"
#include "rkf78.hpp"

namespace tsim
{

// Constants (EGM96 / WGS-84 / IERS 2010 values, used by the truth only).
constexpr double kMuEarth = 398600.4418; // km^3/s^2
constexpr double kReEarth = 6378.137;    // km
constexpr double kJ2 = 1.08262668e-3;    // EGM96 unnormalised zonals
constexpr double kJ3 = -2.53265649e-6;
constexpr double kJ4 = -1.61962159e-6;
constexpr double kMuSun = 1.32712440018e11; // km^3/s^2
constexpr double kMuMoon = 4902.800066;
constexpr double kWEarth = 7.292115e-5; // rad/s
constexpr double kRSun = 696000.0;      // km
constexpr double kAU = 149597870.7;     // km

// ---- frames and ephemerides (ERFA, GeographicLib: sim/truth.hpp) ----
// Low-precision Montenbruck & Gill (2000) series: an independent cross-check of the ERFA truth.
Vec3 sun_eci_km(ts_time_us_t t_us);
Vec3 moon_eci_km(ts_time_us_t t_us);
// Fraction of the solar disc visible from r (conical Earth shadow, disc overlap area).
double illumination(const Vec3 &r_eci_km, const Vec3 &sun_km);
double density_kgm3(double alt_km); // exponential atmosphere, Vallado (2013) Table 8-4
// Truth field (IGRF-14 via GeographicLib, degree 1..13) in ECI = GCRS, A_ecef_eci = the truth
// GCRS -> ITRS rotation at t_us (Env::A_ecef_eci).
Vec3 field_eci_nT(ts_time_us_t t_us, const Vec3 &r_eci_km, int degree, const Mat3 &A_ecef_eci);
// Truth Sun/Moon, geometric and geocentric (ERFA eraEpv00 / eraMoon98, interpolated).
Vec3 sun_truth_eci_km(ts_time_us_t t_us);
Vec3 moon_truth_eci_km(ts_time_us_t t_us);

// ---- orbit ----
struct Kepler {
    double a_km, e, i_rad, raan_rad, argp_rad, ma_rad;
};
void kepler_to_rv(const Kepler &k, double mu, Vec3 &r, Vec3 &v);
Kepler rv_to_kepler(const Vec3 &r, const Vec3 &v, double mu);

struct ForceModel {
    int zonal_degree = 4; // 0 (two-body), 2, 3 or 4
    bool sun = true, moon = true, drag = false;
    double cd_area_over_mass_m2kg = 0.0; // Cd A / m
    ts_time_us_t t0_us = 0;              // onboard time at t = 0
};
Vec3 zonal_accel(const Vec3 &r_km, int degree);
Vec3 orbit_accel(const ForceModel &fm, double t_s, const Vec3 &r, const Vec3 &v);

// Truth orbit: RKF7(8) adaptive between nodes every node_s, quintic Hermite in between.
class OrbitTruth
{
  public:
    void init(const ForceModel &fm, const Vec3 &r0, const Vec3 &v0, double node_s = 30.0,
              double tol = 1e-13);
    void state(double t_s, Vec3 &r, Vec3 &v); // t_s non-decreasing for efficiency
    int steps() const
    {
        return steps_;
    }

  private:
    void advance();
    void integrate_node();
    ForceModel fm_;
    double node_s_ = 30.0, h_ = 10.0;
    Rkf78Options opt_;
    double t0_ = 0.0;
    Eigen::Matrix<double, 6, 1> x0_, x1_;
    Vec3 a0_, a1_;
    int steps_ = 0;
};

// ---- attitude ----
struct RigidBodyState {
    Attitude att;
    std::vector<double> x; // models' internal states, concatenated
};

} // namespace tsim

#endif
