// USSP truth dynamics (ussp_dynamics.hpp).
#include "ussp_dynamics.hpp"

#include <cmath>

namespace ussp
{

double Orbit::mean_motion() const
{
    return std::sqrt(kMuEarth / (sma_m * sma_m * sma_m));
}

void Orbit::state(double t_s, Vec3 &r_eci_m, Vec3 &v_eci_mps) const
{
    const double n = mean_motion();
    const double p = kReM / sma_m;
    const double raan_dot = j2_node_drift ? -1.5 * n * kJ2 * p * p * std::cos(inc_rad) : 0.0;
    const double raan = raan_rad + raan_dot * t_s, u = u0_rad + n * t_s;
    const Vec3 P(std::cos(raan), std::sin(raan), 0.0);
    const Vec3 Q(-std::sin(raan) * std::cos(inc_rad), std::cos(raan) * std::cos(inc_rad),
                 std::sin(inc_rad));
    r_eci_m = sma_m * (std::cos(u) * P + std::sin(u) * Q);
    // velocity of the circular motion; the slow node drift adds raan_dot z x r
    v_eci_mps =
        sma_m * n * (-std::sin(u) * P + std::cos(u) * Q) + raan_dot * Vec3(0, 0, 1).cross(r_eci_m);
}

Vec3 Field::b_eci_T(const Vec3 &r_eci_m, double t_s) const
{
    const double th = rotate ? era0_rad + kOmegaEarth * t_s : 0.0;
    const Eigen::AngleAxisd R(th, Vec3::UnitZ()); // Earth-fixed -> eci
    const Vec3 d = rotate ? Vec3(g11_nT, h11_nT, g10_nT) : Vec3(0, 0, g10_nT);
    const Vec3 d_eci = R * d;
    const double r = r_eci_m.norm();
    const Vec3 u = r_eci_m / r;
    return 1e-9 * std::pow(kIgrfRefM / r, 3) * (3.0 * d_eci.dot(u) * u - d_eci);
}

Dynamics::Dynamics(const Config &c) : c_(c), lam_(bessel_j0_zeros()) {}

double Dynamics::boom_length(double t_s, const Devices &d) const
{
    return d.deploying ? boom_length_m(c_.boom, t_s - d.t_deploy_s, nullptr) : 0.0;
}

Mat3 Dynamics::inertia(double t_s, const Devices &d) const
{
    return boom_inertia(c_.boom, boom_length(t_s, d), nullptr);
}

void Dynamics::cage_float(State &s) const
{
    s.m_hat_eci = s.q_eci_body * c_.ecd.spring_axis_body.normalized();
    s.w_float_eci = s.q_eci_body * s.w_body;
}

double Dynamics::alpha_rad(const State &s, double t_s) const
{
    Vec3 r, v;
    c_.orbit.state(t_s, r, v);
    const Vec3 boom_eci = s.q_eci_body * c_.boom.axis_body.normalized();
    return std::acos(std::clamp(boom_eci.dot(-r.normalized()), -1.0, 1.0));
}

Dynamics::Vec Dynamics::pack(const State &s) const
{
    Vec x;
    x.segment<4>(0) << s.q_eci_body.w(), s.q_eci_body.x(), s.q_eci_body.y(), s.q_eci_body.z();
    x.segment<3>(4) = s.w_body;
    x.segment<3>(7) = s.m_hat_eci;
    x.segment<3>(10) = s.w_float_eci;
    for (int k = 0; k < kAnnularModes; k++)
        x(13 + k) = s.Y[static_cast<size_t>(k)];
    return x;
}

void Dynamics::unpack(const Vec &x, State &s) const
{
    s.q_eci_body = Eigen::Quaterniond(x(0), x(1), x(2), x(3)).normalized();
    s.w_body = x.segment<3>(4);
    s.m_hat_eci = x.segment<3>(7).normalized();
    s.w_float_eci = x.segment<3>(10);
    for (int k = 0; k < kAnnularModes; k++)
        s.Y[static_cast<size_t>(k)] = x(13 + k);
}

Dynamics::Vec Dynamics::deriv(const Vec &x, double t_s, const Devices &d) const
{
    const Eigen::Quaterniond q = Eigen::Quaterniond(x(0), x(1), x(2), x(3)).normalized();
    const Vec3 w = x.segment<3>(4), m_hat = x.segment<3>(7).normalized(), wf = x.segment<3>(10);
    Vec3 r, v;
    c_.orbit.state(t_s, r, v);
    const Vec3 b = c_.field.b_eci_T(r, t_s);
    const Mat3 Rbe = q.conjugate().toRotationMatrix(); // eci -> body
    // inertia and its rate during deployment
    double dl = 0.0, l = 0.0;
    if (d.deploying)
        l = boom_length_m(c_.boom, t_s - d.t_deploy_s, &dl);
    Mat3 dI_dl;
    const Mat3 I = boom_inertia(c_.boom, l, &dI_dl);
    // torques on the body (body axes)
    Vec3 T = c_.m_residual_body_Am2.cross(Rbe * b);
    Vec dx = Vec::Zero();
    if (c_.gg_on)
        T += gg_torque_body(I, Rbe * r);
    if (c_.aero_on) {
        const Vec3 v_rel = v - Vec3(0, 0, kOmegaEarth).cross(r);
        T += aero_torque_body(c_.aero, Rbe * v_rel);
    }
    const Vec3 w_eci = q * w;
    if (c_.ecd_on && d.caged) {
        T += (c_.ecd.m_d_Am2 * (Rbe * m_hat)).cross(Rbe * b); // float rigid in the body
        dx.segment<3>(7) = w_eci.cross(m_hat);
    } else if (c_.ecd_on) {
        const EcdTorques et =
            ecd_torques(c_.ecd, m_hat, b, q * c_.ecd.spring_axis_body, d.spring_on, wf, w_eci);
        T += Rbe * et.on_body_eci;
        dx.segment<3>(7) = wf.cross(m_hat);
        dx.segment<3>(10) = et.on_float_eci / c_.ecd.J_float_kgm2;
    }
    std::array<double, kAnnularModes> Y{}, Ydot{};
    const Vec3 ax = c_.annular.axis_body.normalized();
    if (c_.annular_on) {
        for (int k = 0; k < kAnnularModes; k++)
            Y[static_cast<size_t>(k)] = x(13 + k);
        T += annular_torque(c_.annular, Y) * ax;
    }
    // Euler with variable inertia: I w' = T - I' w - w x I w
    const Vec3 wdot = I.ldlt().solve(T - dl * dI_dl * w - w.cross(I * w));
    if (c_.annular_on) {
        annular_ydot(c_.annular, lam_, Y, ax.dot(wdot), Ydot);
        for (int k = 0; k < kAnnularModes; k++)
            dx(13 + k) = Ydot[static_cast<size_t>(k)];
    }
    // dq/dt = 0.5 q (x) (0, w)
    const Eigen::Quaterniond qd = q * Eigen::Quaterniond(0, w.x(), w.y(), w.z());
    dx.segment<4>(0) << 0.5 * qd.w(), 0.5 * qd.x(), 0.5 * qd.y(), 0.5 * qd.z();
    dx.segment<3>(4) = wdot;
    return dx;
}

void Dynamics::step(State &s, double t_s, double dt_s, const Devices &d) const
{
    const Vec x = pack(s);
    const Vec k1 = deriv(x, t_s, d);
    const Vec k2 = deriv(x + 0.5 * dt_s * k1, t_s + 0.5 * dt_s, d);
    const Vec k3 = deriv(x + 0.5 * dt_s * k2, t_s + 0.5 * dt_s, d);
    const Vec k4 = deriv(x + dt_s * k3, t_s + dt_s, d);
    unpack(x + dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4), s);
    if (c_.ecd_on && d.caged)
        s.w_float_eci = s.q_eci_body * s.w_body;
}

} // namespace ussp
