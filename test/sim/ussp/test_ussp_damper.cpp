// Viscous annular damper of Magion-2/3 (Pivovarov, Triska & Voita, eqs 17-22): Bessel zeros
// against the Abramowitz & Stegun table 9.5, the identity sum 1/lambda_k^2 = 1/4 (eq 20), the
// printed optimum nu0 = 0.158, the simulated decay of a pendulum with the modal damper against
// the averaged law F = F0 exp(-2 (B/A) f w t), its optimum in simulation, angular momentum.
#include <cmath>

#include "ussp_check.hpp"
#include "models/ussp_devices.hpp"

using namespace ussp;
static const double kPi = 3.14159265358979323846;

static void zeros()
{
    auto z = bessel_j0_zeros();
    CHECK_NEAR("j0,1 (A&S 9.5)", z[0], 2.404825557695773, 1e-12);
    CHECK_NEAR("j0,2 (A&S 9.5)", z[1], 5.520078110286311, 1e-12);
    CHECK_NEAR("j0,3 (A&S 9.5)", z[2], 8.653727912911012, 1e-12);
    double s = 0;
    for (double l : z)
        s += 1 / (l * l);
    for (int k = kAnnularModes + 1; k < 200000; k++) // McMahon tail
        s += 1 / std::pow((k - 0.25) * kPi, 2);
    CHECK_NEAR("sum 1/lambda_k^2 = 1/4 (eq 20)", s, 0.25, 1e-6);
}

static double argmax_f(double lo, double hi)
{
    for (int it = 0; it < 200; it++) { // golden section on the unimodal f
        double a = hi - 0.618033988749895 * (hi - lo), b = lo + 0.618033988749895 * (hi - lo);
        (annular_f(a) < annular_f(b) ? lo : hi) = (annular_f(a) < annular_f(b) ? a : b);
    }
    return 0.5 * (lo + hi);
}

// 1-dof pendulum A phi'' = -M phi + N with the modal damper; returns the simulated decay rate
// of the amplitude, per unit of w t, fitted over n_periods.
static double simulated_decay(double nu0, double B_over_A, int n_periods)
{
    AnnularParams p;
    p.a_m = 1.0;
    p.rho_kgm3 = 1.0;
    p.R_m = std::cbrt(B_over_A / (2 * kPi * kPi)); // B = 2 pi^2 R^3 a^2 rho, A = 1
    p.nu_m2ps = nu0;                               // w = 1, a = 1: nu0 = nu / (w a^2)
    auto lam = bessel_j0_zeros();
    std::array<double, kAnnularModes> Y{}, k1{}, k2{}, k3{}, k4{}, Yt{};
    double phi = 0.1, w = 0.0;
    auto acc = [&](double ph, const std::array<double, kAnnularModes> &y) {
        return -ph + annular_torque(p, y);
    };
    // RK4 stability for the fastest mode: dt lambda_N^2 nu0 < 2.78
    const double dt = std::min(1e-3, 2.0 / (lam.back() * lam.back() * nu0));
    const int steps = static_cast<int>(n_periods * 2 * kPi / dt);
    double a_start = 0, a_end = 0, t_start = 0, t_end = 0;
    for (int i = 0; i < steps; i++) { // RK4 on (phi, w, Y)
        double p1 = w, w1 = acc(phi, Y);
        annular_ydot(p, lam, Y, w1, k1);
        for (int k = 0; k < kAnnularModes; k++)
            Yt[k] = Y[k] + 0.5 * dt * k1[k];
        double p2 = w + 0.5 * dt * w1, w2 = acc(phi + 0.5 * dt * p1, Yt);
        annular_ydot(p, lam, Yt, w2, k2);
        for (int k = 0; k < kAnnularModes; k++)
            Yt[k] = Y[k] + 0.5 * dt * k2[k];
        double p3 = w + 0.5 * dt * w2, w3 = acc(phi + 0.5 * dt * p2, Yt);
        annular_ydot(p, lam, Yt, w3, k3);
        for (int k = 0; k < kAnnularModes; k++)
            Yt[k] = Y[k] + dt * k3[k];
        double p4 = w + dt * w3, w4 = acc(phi + dt * p3, Yt);
        annular_ydot(p, lam, Yt, w4, k4);
        phi += dt / 6 * (p1 + 2 * p2 + 2 * p3 + p4);
        w += dt / 6 * (w1 + 2 * w2 + 2 * w3 + w4);
        for (int k = 0; k < kAnnularModes; k++)
            Y[k] += dt / 6 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
        const double t = (i + 1) * dt, amp = std::hypot(phi, w); // amplitude of a w = 1 pendulum
        if (t > 20 * 2 * kPi && a_start == 0) {                  // skip the start-up of the fluid
            a_start = amp;
            t_start = t;
        }
        a_end = amp;
        t_end = t;
    }
    return std::log(a_start / a_end) / (t_end - t_start);
}

static void optimum()
{
    const double nu_opt = argmax_f(0.01, 2.0);
    CHECK_NEAR("optimum nu0 of f (paper: 0.158)", nu_opt, 0.158, 0.0015);
    CHECK_NEAR("f at the optimum (digest s5d: 0.0944)", annular_f(nu_opt), 0.0944, 0.0005);
    const double BA = 0.002;
    for (double nu0 : {0.05, 0.158, 0.5}) {
        const double want = 2 * BA * annular_f(nu0);
        CHECK_NEAR("simulated decay rate vs 2 (B/A) f(nu0) (rel)",
                   simulated_decay(nu0, BA, 150) / want, 1.0, 0.01);
    }
    const double d_opt = simulated_decay(0.158, BA, 120);
    CHECK_TRUE("simulated decay is faster at 0.158 than at 0.10",
               d_opt > simulated_decay(0.10, BA, 120));
    CHECK_TRUE("simulated decay is faster at 0.158 than at 0.25",
               d_opt > simulated_decay(0.25, BA, 120));
    // paper s5: torus 20 cm, tube 1 cm, period 4 min, mercury: nu0 "very close" to the optimum
    AnnularParams hg;
    const double nu0_hg = hg.nu_m2ps / (2 * kPi / 240.0 * hg.a_m * hg.a_m);
    CHECK_NEAR("mercury nu0 for the Magion torus (close to 0.158)", nu0_hg, 0.158, 0.03);
    CHECK_TRUE("mercury f within 2% of the optimum", annular_f(nu0_hg) > 0.98 * annular_f(nu_opt));
}

// Free body spinning in a liquid at rest (Y_k(0) = w0): the final common rate conserves
// A w0 = (A + B_N) w, with B_N the liquid inertia carried by the N modes.
static void momentum()
{
    AnnularParams p;
    auto lam = bessel_j0_zeros();
    double s = 0;
    for (double l : lam)
        s += 1 / (l * l);
    const double A = 0.05,
                 BN = 8 * kPi * kPi * std::pow(p.R_m, 3) * p.rho_kgm3 * std::pow(p.a_m, 2) * s;
    std::array<double, kAnnularModes> Y{}, Yd{};
    Y.fill(1.0);
    double w = 1.0;
    const double dt = 0.01;
    for (int i = 0; i < 200000; i++) { // semi-implicit: modes decay exactly per step
        const double wd = annular_torque(p, Y) / A;
        w += dt * wd;
        annular_ydot(p, lam, Y, wd, Yd);
        for (int k = 0; k < kAnnularModes; k++) {
            const double g = lam[k] * lam[k] * p.nu_m2ps / (p.a_m * p.a_m);
            Y[k] = (Y[k] + dt * wd) / (1 + g * dt);
        }
    }
    CHECK_NEAR("final rate = A w0 / (A + B_N) (rel)", w / (A / (A + BN)), 1.0, 2e-3);
    CHECK_NEAR("B_N / B (modes carry the liquid inertia)", BN / annular_B(p), 1.0, 0.02);
}

TEST(ussp_damper)
{
    zeros();
    optimum();
    momentum();
}
