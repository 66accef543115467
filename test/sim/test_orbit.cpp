// Orbit truth: integrator order, two-body against Kepler, zonal accelerations against the
// potential gradient, J2 secular node and perigee rates against the closed-form rates.
#include <algorithm>
#include <cmath>
#include <random>

#include "check.hpp"
#include "physics.hpp"
#include "truth.hpp"

using namespace tsim;

TEST(rkf78_tableau_consistent)
{
    // row sums equal the nodes; 8th-order weights sum to 1 (consistency conditions)
    const auto &T = rkf78_tableau();
    double bsum = 0;
    for (int i = 0; i < 13; i++) {
        double s = 0;
        for (int j = 0; j < 12; j++)
            s += T.a[i][j];
        CHECK_NEAR(s, T.c[i], 1e-14); // rounding of up to 12 terms
        bsum += T.b8[i];
    }
    CHECK_NEAR(bsum, 1.0, 1e-15);
}

TEST(rkf78_is_eighth_order)
{
    // x' = [x2, -x1] (harmonic oscillator), exact x = (sin t, cos t); fixed steps h and h/2:
    // global error ratio ~ 2^8 = 256 for an 8th-order method.
    auto f = [](double, const Eigen::Vector2d &x, Eigen::Vector2d &dx) { dx << x[1], -x[0]; };
    double err[2];
    for (int k = 0; k < 2; k++) {
        const int n = 20 << k;
        const double h = 10.0 / n;
        Eigen::Vector2d x(0.0, 1.0);
        for (int i = 0; i < n; i++)
            rkf78_fixed_step(f, i * h, x, h);
        err[k] = std::hypot(x[0] - std::sin(10.0), x[1] - std::cos(10.0));
    }
    const double order = std::log2(err[0] / err[1]);
    CHECK_NEAR(order, 8.0, 0.5);
}

TEST(two_body_one_day_leo_below_1mm)
{
    Kepler k{6378.137 + 550.0, 0.001, 51.6 * kDeg, 30 * kDeg, 40 * kDeg, 10 * kDeg};
    Vec3 r0, v0;
    kepler_to_rv(k, kMuEarth, r0, v0);
    ForceModel fm;
    fm.zonal_degree = 0;
    fm.sun = fm.moon = false;
    OrbitTruth o;
    o.init(fm, r0, v0);
    const double t = 86400.0;
    Vec3 r, v;
    o.state(t, r, v);
    // analytic two-body: same elements, mean anomaly advanced by n t
    Kepler k1 = k;
    k1.ma_rad = std::fmod(k.ma_rad + std::sqrt(kMuEarth / std::pow(k.a_km, 3)) * t, 2 * kPi);
    Vec3 re, ve;
    kepler_to_rv(k1, kMuEarth, re, ve);
    std::printf("    two-body 1 day: |dr| = %.3g mm, orbit steps %d\n", (r - re).norm() * 1e6,
                o.steps());
    CHECK_LT((r - re).norm(), 1e-6); // 1 mm
    // interpolated state between nodes also matches Kepler
    Kepler k2 = k;
    const double t2 = 86400.0 + 13.7;
    k2.ma_rad = std::fmod(k.ma_rad + std::sqrt(kMuEarth / std::pow(k.a_km, 3)) * t2, 2 * kPi);
    kepler_to_rv(k2, kMuEarth, re, ve);
    o.state(t2, r, v);
    CHECK_LT((r - re).norm(), 1e-6);
    CHECK_LT((v - ve).norm(), 1e-9);
}

TEST(kepler_roundtrip)
{
    Kepler k{7000.0, 0.1, 63.4 * kDeg, 200 * kDeg, 270 * kDeg, 123 * kDeg};
    Vec3 r, v;
    kepler_to_rv(k, kMuEarth, r, v);
    // energy fixes a: v^2/2 - mu/r = -mu/(2a)
    CHECK_NEAR(0.5 * v.squaredNorm() - kMuEarth / r.norm(), -kMuEarth / (2 * k.a_km), 1e-12);
    Kepler b = rv_to_kepler(r, v, kMuEarth);
    CHECK_NEAR(b.a_km, k.a_km, 1e-8);
    CHECK_NEAR(b.e, k.e, 1e-12);
    CHECK_NEAR(b.i_rad, k.i_rad, 1e-12);
    CHECK_NEAR(std::remainder(b.raan_rad - k.raan_rad, 2 * kPi), 0, 1e-12);
    CHECK_NEAR(std::remainder(b.argp_rad - k.argp_rad, 2 * kPi), 0, 1e-10);
    CHECK_NEAR(std::remainder(b.ma_rad - k.ma_rad, 2 * kPi), 0, 1e-10);
}

namespace
{
// Zonal potential (without the central term): U = -mu/r sum_n Jn (Re/r)^n Pn(z/r)
double zonal_potential(const Vec3 &r, int deg)
{
    const double rn = r.norm(), s = r.z() / rn;
    const double P2 = 0.5 * (3 * s * s - 1), P3 = 0.5 * (5 * s * s * s - 3 * s),
                 P4 = (35 * s * s * s * s - 30 * s * s + 3) / 8.0;
    const double q = kReEarth / rn;
    double u = 0;
    if (deg >= 2)
        u += kJ2 * q * q * P2;
    if (deg >= 3)
        u += kJ3 * q * q * q * P3;
    if (deg >= 4)
        u += kJ4 * q * q * q * q * P4;
    return -kMuEarth / rn * u;
}
} // namespace

TEST(zonal_acceleration_is_potential_gradient)
{
    const Vec3 r(4100.0, -3300.0, 4800.0);
    for (int deg = 2; deg <= 4; deg++) {
        Vec3 g;
        const double h = 1e-3;
        for (int i = 0; i < 3; i++) {
            Vec3 d = Vec3::Zero();
            d[i] = h;
            g[i] = (zonal_potential(r + d, deg) - zonal_potential(r - d, deg)) / (2 * h);
        }
        const Vec3 a = zonal_accel(r, deg);
        CHECK_LT((a - g).norm(), 1e-8 * a.norm());
    }
}

namespace
{
struct Mean {
    double raan = 0, argp = 0, a = 0, e = 0, i = 0;
};
// average of osculating elements over one orbit starting at t (unwrapped angles)
Mean orbit_average(OrbitTruth &o, double t, double period, double ref_raan, double ref_argp)
{
    Mean m;
    const int n = 360;
    for (int k = 0; k < n; k++) {
        Vec3 r, v;
        o.state(t + period * k / n, r, v);
        Kepler el = rv_to_kepler(r, v, kMuEarth);
        m.raan += ref_raan + std::remainder(el.raan_rad - ref_raan, 2 * kPi);
        m.argp += ref_argp + std::remainder(el.argp_rad - ref_argp, 2 * kPi);
        m.a += el.a_km;
        m.e += el.e;
        m.i += el.i_rad;
    }
    m.raan /= n, m.argp /= n, m.a /= n, m.e /= n, m.i /= n;
    return m;
}
} // namespace

TEST(j2_secular_node_and_perigee_rates)
{
    // Closed-form first-order secular rates (e.g. Vallado 2013 eq 9-41, 9-39):
    //   dRAAN/dt = -3/2 n J2 (Re/p)^2 cos i,  dargp/dt = 3/4 n J2 (Re/p)^2 (5 cos^2 i - 1)
    const double rp = kReEarth + 500.0, ra = kReEarth + 2500.0;
    Kepler k{0.5 * (rp + ra), (ra - rp) / (ra + rp), 40 * kDeg, 20 * kDeg, 60 * kDeg, 0.0};
    Vec3 r0, v0;
    kepler_to_rv(k, kMuEarth, r0, v0);
    ForceModel fm;
    fm.zonal_degree = 2;
    fm.sun = fm.moon = false;
    fm.t0_us = 0; // J2000: precession of the pole is zero
    OrbitTruth o;
    o.init(fm, r0, v0, 30.0, 1e-12);
    const double P = 2 * kPi * std::sqrt(std::pow(k.a_km, 3) / kMuEarth);
    const int orbits = 30;
    Mean m0 = orbit_average(o, 0.0, P, k.raan_rad, k.argp_rad);
    Mean m1 = orbit_average(o, orbits * P, P, m0.raan, m0.argp);
    const double dt = orbits * P;
    const double raan_rate = (m1.raan - m0.raan) / dt, argp_rate = (m1.argp - m0.argp) / dt;
    const double a = 0.5 * (m0.a + m1.a), e = 0.5 * (m0.e + m1.e), inc = 0.5 * (m0.i + m1.i);
    const double n = std::sqrt(kMuEarth / (a * a * a)), p = a * (1 - e * e);
    const double f = n * kJ2 * (kReEarth / p) * (kReEarth / p);
    const double raan_th = -1.5 * f * std::cos(inc);
    const double argp_th = 0.75 * f * (5 * std::cos(inc) * std::cos(inc) - 1);
    std::printf("    node rate %.6f deg/day (theory %.6f), perigee %.6f deg/day (theory %.6f)\n",
                raan_rate * 86400 / kDeg, raan_th * 86400 / kDeg, argp_rate * 86400 / kDeg,
                argp_th * 86400 / kDeg);
    // first-order theory: residual terms are O(J2) ~ 1e-3 relative (orbit-averaged osculating
    // a, e, i differ from Brouwer mean elements by O(J2))
    CHECK_NEAR(raan_rate / raan_th, 1.0, 3e-3);
    CHECK_NEAR(argp_rate / argp_th, 1.0, 3e-3);
}

TEST(erfa_sun_moon_agree_with_independent_series)
{
    // The truth Sun and Moon are ERFA's (eraEpv00, eraMoon98, interpolated between nodes); the
    // simulator's own Montenbruck & Gill low-precision series check them at the level of the
    // series' stated accuracy (Sun ~0.1 deg; Moon "a few arcmin": 0.1 deg).
    double worst_sun = 0, worst_moon = 0;
    for (int d = 0; d < 400; d += 7) {
        const ts_time_us_t t = 827280069184000LL + d * 86400000000LL;
        const Vec3 a = sun_truth_eci_km(t), b = sun_eci_km(t);
        worst_sun = std::max(worst_sun, std::acos(a.normalized().dot(b.normalized())) / kDeg);
        CHECK_NEAR(a.norm() / b.norm(), 1.0, 1e-3);
        const Vec3 m = moon_truth_eci_km(t), n = moon_eci_km(t);
        worst_moon = std::max(worst_moon, std::acos(m.normalized().dot(n.normalized())) / kDeg);
        CHECK_NEAR(m.norm() / n.norm(), 1.0, 2e-3);
    }
    std::printf("    ERFA vs M&G series: Sun %.4f deg, Moon %.4f deg worst\n", worst_sun,
                worst_moon);
    CHECK_LT(worst_sun, 0.12);
    CHECK_LT(worst_moon, 0.1);
}

TEST(truth_field_is_igrf_degree_13)
{
    // Field magnitude at 500 km over the South Atlantic anomaly is far below the dipole value;
    // at the same altitude over Siberia it is stronger (IGRF maps: ~23000 nT vs ~55000 nT).
    const ts_time_us_t t = 827280069184000LL;
    const Mat3 A = EarthOrientation().itrs_from_gcrs(t);
    auto at = [&](double lat, double lon, int deg) {
        Vec3 r_ecef = (kReEarth + 500) * Vec3(std::cos(lat * kDeg) * std::cos(lon * kDeg),
                                              std::cos(lat * kDeg) * std::sin(lon * kDeg),
                                              std::sin(lat * kDeg));
        return field_eci_nT(t, A.transpose() * r_ecef, deg, A).norm();
    };
    const double saa = at(-26, -50, 13), sib = at(60, 100, 13);
    std::printf("    |B| 500 km: SAA %.0f nT, Siberia %.0f nT, SAA dipole %.0f nT\n", saa, sib,
                at(-26, -50, 1));
    CHECK(saa > 18000 && saa < 26000);
    CHECK(sib > 45000 && sib < 60000);
    CHECK(at(-26, -50, 1) > saa + 3000);
}

TEST(truth_field_single_series_matches_magneticmodel)
{
    // The truth field sums one series with the coefficients interpolated to a time node
    // (sim/field.cpp) instead of MagneticModel's two series on every call. Bar: 0.1 nT, the
    // issue's ppigrf bar; the expected error is the secular variation (IGRF: <= ~200 nT/yr at the
    // surface, ~100 nT/yr in LEO) over half a node spacing. Sampled at the worst place in the
    // node cell (half a spacing away) and at random offsets, LEO to GEO, in the interpolated
    // (1995-2025, degree 10 -> 13 in 2000) and secular-variation (2025-2030) spans.
    for (int deg : {13, 10, 1}) {
        const TruthField &f = truth_field(deg);
        const double h = f.node_years();
        CHECK(h > 1e-4 && h < 1.2e-4); // 1.0 h for IGRF's 5-year snapshots
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        double worst = 0.0, worst_rel = 0.0;
        for (int i = 0; i < 4000; i++) {
            double y = 1995.0 + 35.0 * u(rng);
            y = 1900.0 + (std::round((y - 1900.0) / h) + (i % 2 ? 0.4999 : u(rng) - 0.5)) * h;
            const double r = kReEarth + 300.0 + (i % 4 < 2 ? 1500.0 : 36000.0) * u(rng);
            const double lat = std::asin(2.0 * u(rng) - 1.0), lon = 2.0 * kPi * u(rng);
            const Vec3 p = r * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                                    std::sin(lat));
            const Vec3 a = f.itrs_nT(y, p), b = f.itrs_nT_every_call(y, p);
            worst = std::max(worst, (a - b).norm());
            worst_rel = std::max(worst_rel, (a - b).norm() / b.norm());
        }
        std::printf("    degree %d: single series vs MagneticModel %.2e nT worst (%.1e rel)\n", deg,
                    worst, worst_rel);
        CHECK_LT(worst, 0.1);
        CHECK(worst > 0.0); // the comparison compares two different computations
    }
}
