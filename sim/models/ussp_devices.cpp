// USSP device laws: see ussp_devices.hpp and docs/ggacs.md.
#include "ussp_devices.hpp"

#include <cmath>

namespace ussp
{

namespace
{
constexpr double kPi = 3.14159265358979323846;
}

EcdTorques ecd_torques(const EcdParams &p, const Vec3 &m_hat_eci, const Vec3 &b_earth_eci_T,
                       const Vec3 &spring_axis_eci, bool spring_on, const Vec3 &w_float_eci,
                       const Vec3 &w_body_eci)
{
    const Vec3 m = p.m_d_Am2 * m_hat_eci;
    const Vec3 b_s = spring_on ? Vec3(kMu0 * p.H_c_Apm * spring_axis_eci) : Vec3::Zero();
    const Vec3 damp_on_body = p.k_d_Nms * (w_float_eci - w_body_eci);
    EcdTorques t;
    t.on_float_eci = m.cross(b_earth_eci_T + b_s) - damp_on_body;
    t.on_body_eci = damp_on_body - m.cross(b_s);
    return t;
}

double boom_mass_kg(const BoomParams &p)
{
    const double mu = p.m_tip_kg * (p.m_total_kg - p.m_tip_kg) / p.m_total_kg;
    const double rest = p.I_eq_deployed - p.I_eq_stowed - mu * p.L_m * p.L_m;
    return rest > 0.0 ? 3.0 * rest / (p.L_m * p.L_m) : 0.0;
}

double boom_length_m(const BoomParams &p, double tau_s, double *dl_dt)
{
    double l = 0.0, v = 0.0;
    if (tau_s >= p.T_deploy_s) {
        l = p.L_m;
    } else if (tau_s > 0.0) {
        const double w = kPi / p.T_deploy_s;
        l = 0.5 * p.L_m * (1.0 - std::cos(w * tau_s));
        v = 0.5 * p.L_m * w * std::sin(w * tau_s);
    }
    if (dl_dt)
        *dl_dt = v;
    return l;
}

Mat3 boom_inertia(const BoomParams &p, double l_m, Mat3 *dI_dl)
{
    const double mu = p.m_tip_kg * (p.m_total_kg - p.m_tip_kg) / p.m_total_kg;
    const double k = mu + boom_mass_kg(p) / 3.0; // I_eq(l) = I_eq_stowed + k l^2
    const Vec3 a = p.axis_body.normalized();
    const Mat3 P = Mat3::Identity() - a * a.transpose(); // projector across the boom
    const Mat3 I0 = p.I_eq_stowed * P + p.I_ax * a * a.transpose();
    if (dI_dl)
        *dI_dl = 2.0 * k * l_m * P;
    return I0 + k * l_m * l_m * P;
}

Vec3 gg_torque_body(const Mat3 &I_body, const Vec3 &r_body_m)
{
    const double r = r_body_m.norm();
    return 3.0 * kMuEarth / std::pow(r, 5) * r_body_m.cross(I_body * r_body_m);
}

Vec3 aero_torque_body(const AeroParams &p, const Vec3 &v_rel_body_mps)
{
    const Vec3 f = -0.5 * p.rho_kgm3 * p.cd * p.area_m2 * v_rel_body_mps.norm() * v_rel_body_mps;
    return p.cp_offset_body_m.cross(f);
}

std::array<double, kAnnularModes> bessel_j0_zeros()
{
    std::array<double, kAnnularModes> z{};
    for (int k = 1; k <= kAnnularModes; k++) {
        // McMahon: j_{0,k} ~ beta + 1/(8 beta), beta = (k - 1/4) pi; then Newton with J0' = -J1
        const double beta = (k - 0.25) * kPi;
        double x = beta + 1.0 / (8.0 * beta);
        for (int it = 0; it < 20; it++) {
            const double dx = std::cyl_bessel_j(0.0, x) / std::cyl_bessel_j(1.0, x);
            x += dx;
            if (std::fabs(dx) < 1e-15 * x)
                break;
        }
        z[static_cast<size_t>(k - 1)] = x;
    }
    return z;
}

double annular_f(double nu0)
{
    static const std::array<double, kAnnularModes> lam = bessel_j0_zeros();
    double f = 0.0;
    for (double l : lam)
        f += nu0 / (1.0 + std::pow(l, 4) * nu0 * nu0);
    return f;
}

double annular_B(const AnnularParams &p)
{
    return 2.0 * kPi * kPi * std::pow(p.R_m, 3) * p.a_m * p.a_m * p.rho_kgm3;
}

double annular_torque(const AnnularParams &p, const std::array<double, kAnnularModes> &Y)
{
    double s = 0.0;
    for (double y : Y)
        s += y;
    return -8.0 * kPi * kPi * std::pow(p.R_m, 3) * p.rho_kgm3 * p.nu_m2ps * s;
}

void annular_ydot(const AnnularParams &p, const std::array<double, kAnnularModes> &lam,
                  const std::array<double, kAnnularModes> &Y, double phi_dd,
                  std::array<double, kAnnularModes> &Ydot)
{
    const double g = p.nu_m2ps / (p.a_m * p.a_m);
    for (size_t k = 0; k < Y.size(); k++)
        Ydot[k] = phi_dd - lam[k] * lam[k] * g * Y[k];
}

} // namespace ussp
