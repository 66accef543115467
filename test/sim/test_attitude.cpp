// Rigid-body truth: conservation without torques, nutation rate of INTERBALL eq (3),
// quaternion conventions identical to the flight library.
#include <cmath>

#include "check.hpp"
#include "simulation.hpp"

extern "C" {
#include "topspin/math.h"
}

using namespace tsim;

namespace
{
struct Body {
    Spacecraft sc;
    Mat3 R;
    Vec3 Ip;
};
Body make_body(const Vec3 &Ip, double mis_deg)
{
    Body b;
    b.Ip = Ip;
    b.R = misalignment_rotation(mis_deg * kDeg, Vec3(0, 1, 1));
    b.sc.set_inertia(b.R * Ip.asDiagonal() * b.R.transpose());
    return b;
}
} // namespace

TEST(quaternion_convention_matches_flight_library)
{
    Vec4 q = Vec4(0.3, -0.5, 0.7, 0.2).normalized();
    Mat3 A = quat_to_dcm(q);
    ts_m3_t Af;
    ts_quat_to_dcm(&Af, q.data());
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            CHECK_NEAR(A(i, j), Af.m[i][j], 1e-15);
    CHECK_NEAR(quat_angle_between(dcm_to_quat(A), q), 0.0, 1e-7);
    // kinematics: the truth's q' = 1/2 q (x) (0, w) agrees with ts_quat_propagate
    const double w[3] = {0.01, -0.02, 0.3};
    double qf[4];
    ts_quat_propagate(qf, q.data(), w, 0.1);
    Vec4 dq(std::cos(0.05 * Vec3(w[0], w[1], w[2]).norm()), 0, 0, 0);
    const double k = std::sin(0.05 * Vec3(w[0], w[1], w[2]).norm()) / Vec3(w[0], w[1], w[2]).norm();
    dq.tail<3>() = k * Vec3(w[0], w[1], w[2]);
    Vec4 qt = quat_mul(q, dq);
    for (int i = 0; i < 4; i++)
        CHECK_NEAR(qt[i], qf[i], 1e-15);
}

TEST(torque_free_conserves_momentum_and_energy_one_day)
{
    Body b = make_body(Vec3(120, 100, 80), 1.5);
    InitialAttitude ia;
    ia.spin_axis = 0;
    ia.spin_radps = 10.0 * 2 * kPi / 60.0; // 10 rpm
    ia.nutation_rad = 1.5 * kDeg;
    ia.h_dir_eci = Vec3(0.3, 0.4, 0.8).normalized();
    Attitude a0 = initial_attitude(b.sc, b.R, b.Ip, ia);
    AttitudeTruth at;
    at.init(b.sc, a0, {}, 1e-13);
    const Vec3 h0 = at.momentum_eci(b.sc);
    const double e0 = at.kinetic_energy(b.sc);
    Env env;
    ts_actuators_t act{};
    for (int k = 0; k < 8640; k++)
        at.step(env, b.sc, act, k * 10.0, 10.0);
    const Vec3 h1 = at.momentum_eci(b.sc);
    const double e1 = at.kinetic_energy(b.sc);
    std::printf("    1 day, 10 rpm: |dH|/|H| = %.3g, dE/E = %.3g, %d steps\n",
                (h1 - h0).norm() / h0.norm(), std::fabs(e1 - e0) / e0, at.steps());
    CHECK_LT((h1 - h0).norm() / h0.norm(), 1e-10);
    CHECK_LT(std::fabs(e1 - e0) / e0, 1e-10);
}

namespace
{
// Body nutation rate: mean frequency of the transverse principal rate from upward zero crossings.
double nutation_rate(const Body &b, double spin, double nut_rad, double &omega1)
{
    InitialAttitude ia;
    ia.spin_axis = 0;
    ia.spin_radps = spin;
    ia.nutation_rad = nut_rad;
    AttitudeTruth at;
    at.init(b.sc, initial_attitude(b.sc, b.R, b.Ip, ia), {}, 1e-13);
    Env env;
    ts_actuators_t act{};
    const double dt = 0.02;
    double prev = 0, t_first = -1, t_last = 0, wx_sum = 0;
    int crossings = 0, n = 0;
    for (int k = 0; k <= 150000; k++) {
        const Vec3 wp = b.R.transpose() * at.att().w_body_radps; // principal axes
        const double y = wp[1];
        if (k > 0 && prev < 0 && y >= 0) {
            const double tc = (k - 1) * dt + dt * prev / (prev - y);
            if (t_first < 0)
                t_first = tc;
            else
                crossings++;
            t_last = tc;
        }
        prev = y;
        wx_sum += wp[0];
        n++;
        at.step(env, b.sc, act, k * dt, dt);
    }
    omega1 = wx_sum / n;
    return 2 * kPi * crossings / (t_last - t_first);
}
} // namespace

TEST(nutation_rate_is_c_omega1_interball_eq3)
{
    // INTERBALL eq (3): omega2 = c omega1, c = sqrt((Jx-Jy)(Jx-Jz)/(Jy Jz)), Jx > Jy > Jz,
    // the small-amplitude (linearised Euler) result; here with 1.5 deg principal-axis
    // misalignment and 1e-4 rad nutation (finite-amplitude terms ~ 1e-8).
    Body b = make_body(Vec3(120, 100, 80), 1.5);
    const double c = std::sqrt((120.0 - 100.0) * (120.0 - 80.0) / (100.0 * 80.0));
    double w1;
    const double w2 = nutation_rate(b, 1.0, 1e-4, w1);
    std::printf("    omega2/omega1 = %.10f, c = %.10f, rel %.3g\n", w2 / w1, c, w2 / w1 / c - 1);
    CHECK_NEAR(w2 / (c * w1), 1.0, 1e-6);
    // at 1.5 deg nutation eq (3) is no longer exact: report the deviation (docs/sim.md)
    double w1b;
    const double w2b = nutation_rate(b, 1.0, 1.5 * kDeg, w1b);
    std::printf("    at 1.5 deg nutation: omega2/(c omega1) - 1 = %.3g\n", w2b / (c * w1b) - 1);
    CHECK_NEAR(w2b / (c * w1b), 1.0, 1e-3);
}
