// USSP truth dynamics: rigid body with a deploying boom, ECD float (own inertia) coupled by the
// damper and the magnetic spring, optional annular damper modes; circular orbit and dipole field.
// Integrated by fixed-step RK4 (state: q_eci_body, w_body, float dipole direction, float rate,
// annular damper modes).
#ifndef TOPSPIN_SIM_USSP_DYNAMICS_HPP
#define TOPSPIN_SIM_USSP_DYNAMICS_HPP

#include <Eigen/Geometry>
#include "ussp_devices.hpp"

namespace ussp
{

constexpr double kReM = 6378137.0;
constexpr double kIgrfRefM = 6371200.0;
constexpr double kOmegaEarth = 7.2921150e-5; // rad/s
constexpr double kJ2 = 1.08262668e-3;

// Circular orbit (the USSP orbits are circular; paper s"ACS parameter choice") with optional
// J2 secular node drift.
struct Orbit {
    double sma_m = kReM + 800e3;
    double inc_rad = 90.0 * 3.14159265358979323846 / 180.0;
    double raan_rad = 0.0, u0_rad = 0.0;
    bool j2_node_drift = true;
    double mean_motion() const;
    void state(double t_s, Vec3 &r_eci_m, Vec3 &v_eci_mps) const;
};

// Dipole field B = (a/r)^3 [3 (d.r^) r^ - d] nT with d = (g11, h11, g10) in Earth-fixed axes
// rotating with the Earth from era0_rad; "paper" mode: the dipole along the Earth axis and no
// Earth rotation (the magnetopolar-orbit model of both papers).
struct Field {
    double g10_nT = -29350.0, g11_nT = -1410.3, h11_nT = 4545.5;
    bool rotate = true;
    double era0_rad = 0.0;
    Vec3 b_eci_T(const Vec3 &r_eci_m, double t_s) const;
};

struct Config {
    EcdParams ecd;
    BoomParams boom;
    AeroParams aero;
    AnnularParams annular;
    bool ecd_on = true;
    bool aero_on = false;
    bool annular_on = false;
    bool gg_on = true;
    Vec3 m_residual_body_Am2{0, 0, 0};
    Orbit orbit;
    Field field;
};

// Device states commanded by the flight software.
struct Devices {
    bool caged = true;
    bool spring_on = false;
    bool deploying = false;  // deploy line seen at least once
    double t_deploy_s = 0.0; // when it was first seen
};

struct State {
    Eigen::Quaterniond q_eci_body{1, 0, 0, 0}; // v_eci = q v_body
    Vec3 w_body{0, 0, 0};                      // body rate, body axes (rad/s)
    Vec3 m_hat_eci{0, 0, 1};                   // float dipole direction
    Vec3 w_float_eci{0, 0, 0};
    std::array<double, kAnnularModes> Y{};
};

class Dynamics
{
  public:
    explicit Dynamics(const Config &c);
    // Advance by dt from t_s (RK4). Devices are constant over the step.
    void step(State &s, double t_s, double dt_s, const Devices &d) const;
    // Uncaged float starts where the cage held it: along the spring axis.
    void cage_float(State &s) const;
    double boom_length(double t_s, const Devices &d) const;
    Mat3 inertia(double t_s, const Devices &d) const;
    // Angle between the boom axis and the local vertical (nadir), rad.
    double alpha_rad(const State &s, double t_s) const;
    const Config &config() const
    {
        return c_;
    }

  private:
    using Vec = Eigen::Matrix<double, 13 + kAnnularModes, 1>;
    Vec pack(const State &s) const;
    void unpack(const Vec &x, State &s) const;
    Vec deriv(const Vec &x, double t_s, const Devices &d) const;
    Config c_;
    std::array<double, kAnnularModes> lam_;
};

} // namespace ussp

#endif
