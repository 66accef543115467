// USSP device laws (truth models for the simulator): eddy-current damper float with magnetic
// spring and cage, deployable gravity-gradient boom, gravity-gradient / aerodynamic / residual
// magnetic torques, and the viscous annular (toroidal) damper of Magion-2/3.
//
// Sources: Ovchinnikov & Dyachenko, USSP (seed002 L5030, digest s4); Pivovarov, Triska & Voita,
// viscous annular damper (seed002 L5169, digest s5, eqs 19-23). The laws chosen where the papers
// give none are written down in docs/ggacs.md ("device laws").
//
// Frames: "eci" inertial, "body" spacecraft axes. SI units (T, A m^2, N m, kg m^2, rad/s).
#ifndef TOPSPIN_SIM_USSP_DEVICES_HPP
#define TOPSPIN_SIM_USSP_DEVICES_HPP

#include <Eigen/Dense>
#include <array>

namespace ussp
{

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kMu0 = 4e-7 * 3.14159265358979323846; // vacuum permeability, T m / A
constexpr double kMuEarth = 3.986004418e14;            // m^3/s^2

// ---- eddy-current damper (ECD) float + magnetic spring + cage ----
struct EcdParams {
    double m_d_Am2 = 2.7;           // float dipole (paper)
    double k_d_Nms = 0.0026;        // damping coefficient (paper)
    double J_float_kgm2 = 1e-4;     // float inertia (sphere ~0.3 kg, r ~3 cm): "small"
    double H_c_Apm = 9.0;           // magnetic spring field at the float centre (paper)
    Vec3 spring_axis_body{0, 0, 1}; // direction of the spring field in body axes (boom axis)
};

struct EcdTorques {
    Vec3 on_float_eci; // total torque on the float
    Vec3 on_body_eci;  // reaction of damper + spring on the body
};

// Law (docs/ggacs.md): damping torque on the body k_d (w_float - w_body) (viscous law of the
// digest's reading s4(c)); the spring is a body-fixed field B_s = mu0 H_c s acting on the float
// dipole: float torque m x (B_earth + B_s), body reaction -m x B_s. Equilibrium of the float in
// the body: m parallel to +s only (the antiparallel one is unstable): the "single asymptotic
// equilibrium" of the paper. Caged: see UsspBody (float rigid with the body).
EcdTorques ecd_torques(const EcdParams &p, const Vec3 &m_hat_eci, const Vec3 &b_earth_eci_T,
                       const Vec3 &spring_axis_eci, bool spring_on, const Vec3 &w_float_eci,
                       const Vec3 &w_body_eci);

// ---- deployable boom ----
struct BoomParams {
    double I_eq_stowed = 1.91;   // kg m^2 (paper)
    double I_ax = 1.56;          // kg m^2 (paper), unchanged by the boom
    double I_eq_deployed = 50.0; // kg m^2 (paper design value)
    double m_total_kg = 60.0;    // (paper)
    double m_tip_kg = 1.0;       // ECD at the tip (paper)
    double L_m = 6.0;            // boom length (paper)
    double T_deploy_s = 300.0;   // deployment duration (not printed: chosen)
    Vec3 axis_body{0, 0, 1};
};

// Boom mass that makes the deployed equatorial inertia I_eq_deployed: the point tip mass gives
// mu L^2 with mu = m_tip (M - m_tip) / M, a uniform boom from the centre of mass m_b L^2 / 3.
double boom_mass_kg(const BoomParams &p);
// Extended length at time tau since deployment start: L (1 - cos(pi tau / T)) / 2 (smooth start
// and stop, as a motor-driven boom), L for tau >= T, 0 for tau <= 0. dL/dt through dl_dt.
double boom_length_m(const BoomParams &p, double tau_s, double *dl_dt);
// Body inertia (about the centre of mass, body axes) for an extension l, and its l-derivative.
Mat3 boom_inertia(const BoomParams &p, double l_m, Mat3 *dI_dl);

// ---- environment torques ----
// Gravity gradient: 3 mu / r^5 (r_b x I r_b), r_b the position in body axes (m).
Vec3 gg_torque_body(const Mat3 &I_body, const Vec3 &r_body_m);

struct AeroParams {
    double rho_kgm3 = 1.2e-14; // 800 km, moderate activity (CIRA-72 order of magnitude)
    double cd = 2.2;
    double area_m2 = 0.6; // projected area of body + boom (kept constant)
    Vec3 cp_offset_body_m{0, 0, 0.1};
};
// T = r_cp x F, F = -1/2 rho cd A |v| v (v: velocity relative to the atmosphere, body axes).
Vec3 aero_torque_body(const AeroParams &p, const Vec3 &v_rel_body_mps);

// ---- viscous annular damper (Pivovarov, Triska & Voita, section 3) ----
constexpr int kAnnularModes = 32;
// First n positive zeros of J0 (lambda_k of eq 17), by Newton from McMahon's asymptotic guess.
std::array<double, kAnnularModes> bessel_j0_zeros();
// f(nu0) = sum_k nu0 / (1 + lambda_k^4 nu0^2) (damping factor of section 3; printed optimum
// nu0 = 0.158).
double annular_f(double nu0);

struct AnnularParams {
    double R_m = 0.10;        // torus radius (20 cm diameter, paper s5)
    double a_m = 0.005;       // tube radius (1 cm diameter)
    double rho_kgm3 = 13534;  // mercury
    double nu_m2ps = 1.15e-7; // mercury kinematic viscosity
    Vec3 axis_body{0, 1, 0};
};
// Liquid moment of inertia about the torus axis B = 2 pi^2 R^3 a^2 rho (eq 20).
double annular_B(const AnnularParams &p);
// Modal form of the memory integral (19): the torque about the axis is
//   N = -8 pi^2 R^3 rho nu sum_k Y_k,  dY_k/dt = phi_dd - lambda_k^2 (nu / a^2) Y_k,
// with phi_dd the angular acceleration of the body about the axis (derivation in docs).
double annular_torque(const AnnularParams &p, const std::array<double, kAnnularModes> &Y);
void annular_ydot(const AnnularParams &p, const std::array<double, kAnnularModes> &lam,
                  const std::array<double, kAnnularModes> &Y, double phi_dd,
                  std::array<double, kAnnularModes> &Ydot);

} // namespace ussp

#endif
