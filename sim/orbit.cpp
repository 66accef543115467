// Truth orbit: force model (two-body, zonal J2-J4, Sun and Moon, drag), RKF7(8) propagation,
// Keplerian element conversions.
#include <cmath>

#include "physics.hpp"
#include "truth.hpp"

namespace tsim
{

void kepler_to_rv(const Kepler &k, double mu, Vec3 &r, Vec3 &v)
{
    // Solve Kepler's equation M = E - e sin E by Newton iteration.
    double E = k.e < 0.8 ? k.ma_rad : kPi;
    for (int it = 0; it < 50; it++) {
        double d = (E - k.e * std::sin(E) - k.ma_rad) / (1.0 - k.e * std::cos(E));
        E -= d;
        if (std::fabs(d) < 1e-15)
            break;
    }
    double cE = std::cos(E), sE = std::sin(E);
    double fac = std::sqrt(1.0 - k.e * k.e);
    Vec3 r_pf(k.a_km * (cE - k.e), k.a_km * fac * sE, 0.0);
    double rn = k.a_km * (1.0 - k.e * cE);
    double nv = std::sqrt(mu / k.a_km) / rn * k.a_km;
    Vec3 v_pf(-nv * sE, nv * fac * cE, 0.0);
    Mat3 R =
        (Eigen::AngleAxisd(k.raan_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(k.i_rad, Vec3::UnitX()) *
         Eigen::AngleAxisd(k.argp_rad, Vec3::UnitZ()))
            .toRotationMatrix();
    r = R * r_pf;
    v = R * v_pf;
}

Kepler rv_to_kepler(const Vec3 &r, const Vec3 &v, double mu)
{
    Kepler k{};
    Vec3 h = r.cross(v);
    Vec3 n = Vec3::UnitZ().cross(h);
    Vec3 ev = ((v.squaredNorm() - mu / r.norm()) * r - r.dot(v) * v) / mu;
    k.e = ev.norm();
    double energy = 0.5 * v.squaredNorm() - mu / r.norm();
    k.a_km = -mu / (2.0 * energy);
    k.i_rad = std::acos(h.z() / h.norm());
    k.raan_rad = std::atan2(n.y(), n.x());
    k.argp_rad = std::atan2(h.normalized().dot(n.cross(ev)) / n.norm(), n.dot(ev) / n.norm());
    double nu = std::atan2(h.normalized().dot(ev.cross(r)), ev.dot(r));
    double E = 2.0 * std::atan(std::sqrt((1.0 - k.e) / (1.0 + k.e)) * std::tan(0.5 * nu));
    k.ma_rad = E - k.e * std::sin(E);
    return k;
}

Vec3 zonal_accel(const Vec3 &r, int degree)
{
    // Gradient of U = mu/r [1 - sum_n Jn (Re/r)^n Pn(z/r)], n = 2..4 (Vallado 2013 eq 8-30).
    Vec3 a = Vec3::Zero();
    const double x = r.x(), y = r.y(), z = r.z();
    const double r2 = r.squaredNorm(), rn = std::sqrt(r2);
    const double z2r2 = z * z / r2;
    if (degree >= 2) {
        double k = -1.5 * kJ2 * kMuEarth * kReEarth * kReEarth / (r2 * r2 * rn);
        a += k * Vec3(x * (1.0 - 5.0 * z2r2), y * (1.0 - 5.0 * z2r2), z * (3.0 - 5.0 * z2r2));
    }
    if (degree >= 3) {
        double k = -2.5 * kJ3 * kMuEarth * std::pow(kReEarth, 3) / (r2 * r2 * r2 * rn);
        double f = 3.0 * z - 7.0 * z * z2r2;
        a += k * Vec3(x * f, y * f, 6.0 * z * z - 7.0 * z * z * z2r2 - 0.6 * r2);
    }
    if (degree >= 4) {
        double k = 1.875 * kJ4 * kMuEarth * std::pow(kReEarth, 4) / (r2 * r2 * r2 * rn);
        double f = 1.0 - 14.0 * z2r2 + 21.0 * z2r2 * z2r2;
        a += k * Vec3(x * f, y * f, z * (5.0 - 70.0 / 3.0 * z2r2 + 21.0 * z2r2 * z2r2));
    }
    return a;
}

namespace
{
Vec3 third_body(double mu, const Vec3 &r, const Vec3 &s)
{
    Vec3 d = s - r;
    return mu * (d / std::pow(d.norm(), 3) - s / std::pow(s.norm(), 3));
}
} // namespace

Vec3 orbit_accel(const ForceModel &fm, double t_s, const Vec3 &r, const Vec3 &v)
{
    Vec3 a = -kMuEarth / std::pow(r.norm(), 3) * r;
    ts_time_us_t t_us = fm.t0_us + static_cast<ts_time_us_t>(std::llround(t_s * 1e6));
    if (fm.zonal_degree >= 2) {
        // zonal harmonics about the pole of date (the CIP, IAU 2006/2000A: ERFA, interpolated)
        thread_local const EarthOrientation eo;
        const Mat3 P = eo.cirs_from_gcrs(t_us);
        a += P.transpose() * zonal_accel(P * r, fm.zonal_degree);
    }
    if (fm.sun)
        a += third_body(kMuSun, r, sun_truth_eci_km(t_us));
    if (fm.moon)
        a += third_body(kMuMoon, r, moon_truth_eci_km(t_us));
    if (fm.drag && fm.cd_area_over_mass_m2kg > 0.0) {
        double alt = r.norm() - kReEarth;
        Vec3 vrel = v - Vec3(0, 0, kWEarth).cross(r); // co-rotating atmosphere, km/s
        // a [km/s^2] = -1/2 rho Cd A/m |v| v with v in m/s, / 1000
        a += -0.5 * density_kgm3(alt) * fm.cd_area_over_mass_m2kg * 1e3 * vrel.norm() * vrel;
    }
    return a;
}

void OrbitTruth::init(const ForceModel &fm, const Vec3 &r0, const Vec3 &v0, double node_s,
                      double tol)
{
    fm_ = fm;
    node_s_ = node_s;
    opt_.rtol = tol;
    opt_.atol = tol * 1e-3; // km and km/s: 1e-16 km absolute floor at tol 1e-13
    opt_.h_max = node_s;
    t0_ = 0.0;
    x0_ << r0, v0;
    a0_ = orbit_accel(fm_, 0.0, r0, v0);
    steps_ = 0;
    h_ = 10.0;
    integrate_node();
}

void OrbitTruth::advance()
{
    t0_ += node_s_;
    x0_ = x1_;
    a0_ = a1_;
    integrate_node();
}

void OrbitTruth::integrate_node()
{
    auto f = [this](double t, const Eigen::Matrix<double, 6, 1> &x,
                    Eigen::Matrix<double, 6, 1> &dx) {
        Vec3 r = x.head<3>(), v = x.tail<3>();
        dx << v, orbit_accel(fm_, t, r, v);
    };
    x1_ = x0_;
    steps_ += rkf78_integrate(f, t0_, x1_, t0_ + node_s_, h_, opt_);
    a1_ = orbit_accel(fm_, t0_ + node_s_, x1_.head<3>(), x1_.tail<3>());
}

void OrbitTruth::state(double t_s, Vec3 &r, Vec3 &v)
{
    while (t_s > t0_ + node_s_)
        advance();
    if (t_s < t0_)
        throw std::logic_error("OrbitTruth::state: time went backwards");
    // Quintic Hermite through (r, v, a) at both nodes.
    const double h = node_s_, s = (t_s - t0_) / h;
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    const double H0 = 1 - 10 * s3 + 15 * s4 - 6 * s5, H5 = 1 - H0;
    const double H1 = s - 6 * s3 + 8 * s4 - 3 * s5, H4 = -4 * s3 + 7 * s4 - 3 * s5;
    const double H2 = 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5, H3 = 0.5 * s3 - s4 + 0.5 * s5;
    const double D0 = (-30 * s2 + 60 * s3 - 30 * s4) / h, D5 = -D0;
    const double D1 = (1 - 18 * s2 + 32 * s3 - 15 * s4), D4 = (-12 * s2 + 28 * s3 - 15 * s4);
    const double D2 = (s - 4.5 * s2 + 6 * s3 - 2.5 * s4) * h,
                 D3 = (1.5 * s2 - 4 * s3 + 2.5 * s4) * h;
    const Vec3 p0 = x0_.head<3>(), v0 = x0_.tail<3>(), p1 = x1_.head<3>(), v1 = x1_.tail<3>();
    r = H0 * p0 + H1 * h * v0 + H2 * h * h * a0_ + H3 * h * h * a1_ + H4 * h * v1 + H5 * p1;
    v = D0 * p0 + D1 * v0 + D2 * a0_ + D3 * a1_ + D4 * v1 + D5 * p1;
}

} // namespace tsim
