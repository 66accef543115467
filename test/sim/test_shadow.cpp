// Sun-sensor shadowing by spacecraft parts (sim/builtin/shadow.cpp, libccd GJK): analytic
// line-of-sight cases for box, sphere and cylinder parts, the sensors' handling of a shadowed
// sample or crossing, and the closed loop of sim/scenarios/interball-shadow.ini (the shadowed
// fraction of the samples against the boom's analytic angular fraction, each sample against the
// truth geometry, and the INTERBALL TS estimator's targets with the shadowed samples missing).
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "builtin/shadow.hpp"
#include "check.hpp"
#include "model_fixture.hpp"
#include "simulation.hpp"

using namespace tsim;

namespace
{
ShadowPart box(const Vec3 &c, const Vec3 &edges, const Vec3 &axis = Vec3::UnitZ())
{
    ShadowPart p;
    p.type = ShadowPart::Type::Box;
    p.center_m = c;
    p.half_m = 0.5 * edges;
    p.R_body_part = part_frame(axis);
    return p;
}

// Bisection on a one-parameter family of directions: the parameter where blocked() switches,
// given one blocked and one clear end.
template <class F> double boundary(const Shadow &s, const Vec3 &p, F dir, double in, double out)
{
    CHECK(s.blocked(p, dir(in)));
    CHECK(!s.blocked(p, dir(out)));
    for (int i = 0; i < 200 && in != out; i++) {
        const double m = 0.5 * (in + out);
        if (m == in || m == out)
            break;
        (s.blocked(p, dir(m)) ? in : out) = m;
    }
    return 0.5 * (in + out);
}

double summary_value(const Summary &sm, const std::string &key, double missing = -1.0)
{
    for (const auto &kv : sm.items())
        if (kv.first == key)
            return std::stod(kv.second);
    return missing;
}

// CSV as columns by header name
std::map<std::string, std::vector<double>> read_csv(const std::string &path)
{
    std::ifstream is(path);
    std::string line;
    std::getline(is, line);
    std::vector<std::string> names;
    std::stringstream hs(line);
    for (std::string c; std::getline(hs, c, ',');)
        names.push_back(c);
    std::map<std::string, std::vector<double>> cols;
    while (std::getline(is, line)) {
        std::stringstream ls(line);
        size_t i = 0;
        for (std::string c; std::getline(ls, c, ',') && i < names.size(); i++)
            cols[names[i]].push_back(c.empty() ? NAN : std::stod(c));
    }
    return cols;
}

// The interball-shadow.ini boom, analytically: a cylinder of radius r about the line
// {x = x0, z = 0}, y in [y1, y2], seen from the origin along the unit vector d. The ray's
// projection on the x-z plane meets the circle of radius r about (x0, 0) between the projected
// path lengths s_c -/+ h; the ray hits the finite boom when its y over that interval overlaps
// [y1, y2].
bool boom_blocks(const Vec3 &d, double x0, double r, double y1, double y2)
{
    const double m = std::hypot(d.x(), d.z());
    if (d.x() <= 0.0 || m == 0.0)
        return false;
    const double dperp = std::fabs(x0 * d.z()) / m, sc = x0 * d.x() / m;
    if (dperp > r)
        return false;
    const double h = std::sqrt(r * r - dperp * dperp);
    const double ya = (sc - h) / m * d.y(), yb = (sc + h) / m * d.y();
    return std::max(ya, yb) >= y1 && std::min(ya, yb) <= y2;
}

using Fixture = ModelFixture;

// Tolerance of the shadow edges. libccd's GJK takes the origin as touching a simplex segment or
// triangle when the squared distance is below CCD_EPS (DBL_EPSILON, in m^2 here): contact is
// declared up to sqrt(DBL_EPSILON) = 1.5e-8 m from the part. Allowed: 1e-7 m (0.1 um, 5 orders
// below any part dimension), i.e. an angle of 1e-7 m / range at an edge seen at that range
// (the random-direction checks skip directions that close to an edge).
constexpr double kEdgeTol_m = 1e-7;
double edge_tol(double range_m)
{
    return kEdgeTol_m / range_m;
}
constexpr double kBoundaryTol = kEdgeTol_m / 1.0; // tan-space margin at the 1.9 m box face
} // namespace

TEST(shadow_box_covers_its_analytic_cone)
{
    // box 0.2 x 0.6 x 0.4 m centred 2 m along +X of the sensor: the rays that hit it cross its
    // front face x = 1.9 (the only face visible from the sensor): |y/x| <= 0.3/1.9, |z/x| <=
    // 0.2/1.9
    Shadow s;
    s.add(box(Vec3(2, 0, 0), Vec3(0.2, 0.6, 0.4)));
    const Vec3 p = Vec3::Zero();
    const double ty = 0.3 / 1.9, tz = 0.2 / 1.9;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    int n_in = 0, n_out = 0, wrong = 0;
    for (int i = 0; i < 20000; i++) {
        const double a = u(rng), b = u(rng);
        if (std::fabs(std::fabs(a) - ty) < kBoundaryTol ||
            std::fabs(std::fabs(b) - tz) < kBoundaryTol)
            continue;
        const bool in = std::fabs(a) <= ty && std::fabs(b) <= tz;
        (in ? n_in : n_out)++;
        wrong += s.blocked(p, Vec3(1, a, b).normalized()) != in;
        wrong += s.blocked(p, Vec3(-1, a, b).normalized()); // behind the sensor: never
    }
    std::printf("    box: %d directions inside the cone, %d outside, %d misclassified\n", n_in,
                n_out, wrong);
    CHECK(n_in > 3000 && n_out > 3000);
    CHECK(wrong == 0);
    // the cone's edges by bisection against atan(0.3/1.9) (azimuth) and atan(0.2/1.9) (elevation)
    const double az = boundary(
        s, p, [](double t) { return Vec3(std::cos(t), std::sin(t), 0); }, 0.0, 0.5);
    const double el = boundary(
        s, p, [](double t) { return Vec3(std::cos(t), 0, std::sin(t)); }, 0.0, 0.5);
    std::printf("    box edges: azimuth %.12f (analytic %.12f), elevation %.12f (%.12f) rad\n", az,
                std::atan(ty), el, std::atan(tz));
    CHECK_NEAR(az, std::atan(ty), edge_tol(std::hypot(1.9, 0.3)));
    CHECK_NEAR(el, std::atan(tz), edge_tol(std::hypot(1.9, 0.2)));
    // the same box turned upside down (axis -Z: a half turn about X) covers the same cone
    Shadow s2;
    s2.add(box(Vec3(2, 0, 0), Vec3(0.2, 0.6, 0.4), -Vec3::UnitZ()));
    CHECK(s2.blocked(p, Vec3(1, 0.99 * ty, 0.99 * tz).normalized()));
    CHECK(!s2.blocked(p, Vec3(1, 1.01 * ty, 0).normalized()));
    // a box turned by its axis: axis +X maps body z to x, so its 0.4 m edge lies along x and the
    // 0.2 m edge along -z: front face at x = 1.8, half widths 0.3 (y) and 0.1 (z)
    Shadow s3;
    s3.add(box(Vec3(2, 0, 0), Vec3(0.2, 0.6, 0.4), Vec3::UnitX()));
    const double el3 = boundary(
        s3, p, [](double t) { return Vec3(std::cos(t), 0, std::sin(t)); }, 0.0, 0.5);
    CHECK_NEAR(el3, std::atan(0.1 / 1.8), edge_tol(std::hypot(1.8, 0.1)));
}

TEST(shadow_sphere_and_cylinder_analytic_edges)
{
    // sphere of radius 0.5 m, 3 m from a sensor off the origin: shadow cone half angle asin(1/6)
    const Vec3 p(0.3, -0.2, 1.0);
    Shadow s;
    ShadowPart sp;
    sp.type = ShadowPart::Type::Sphere;
    sp.center_m = p + Vec3(0, 0, 3);
    sp.half_m = Vec3::Constant(0.5);
    s.add(sp);
    const double th = boundary(
        s, p, [](double t) { return Vec3(std::sin(t), 0, std::cos(t)); }, 0.0, 1.0);
    // the tangent rays touch the sphere at range sqrt(3^2 - 0.5^2)
    CHECK_NEAR(th, std::asin(0.5 / 3.0), edge_tol(std::sqrt(8.75)));
    const double th2 = boundary(
        s, p, [](double t) { return Vec3(-std::sin(t) * 0.6, std::sin(t) * 0.8, std::cos(t)); },
        0.0, 1.0);
    CHECK_NEAR(th2, std::asin(0.5 / 3.0), edge_tol(std::sqrt(8.75)));
    CHECK(!s.blocked(p, -Vec3::UnitZ()));

    // the interball-shadow.ini boom (cylinder along body Y, 1 m ahead): at Sun aspect a from +X,
    // the shadowed spin phases are |sin phi| <= tan(beta) / tan(a), beta = asin(r / x0)
    ShadowPart cy;
    cy.type = ShadowPart::Type::Cylinder;
    cy.center_m = Vec3(1.0, 1.01, 0);
    cy.half_m = Vec3(0.025, 0.025, 0.99);
    cy.R_body_part = part_frame(Vec3::UnitY());
    Shadow b;
    b.add(cy);
    const double a = 3.6 * kDeg, beta = std::asin(0.025);
    auto sun = [a](double phi) {
        return Vec3(std::cos(a), std::sin(a) * std::cos(phi), std::sin(a) * std::sin(phi));
    };
    const double phib = boundary(b, Vec3::Zero(), sun, 0.0, 1.0);
    // the edge is the boom's silhouette ~1 m away; a spin-phase error dphi moves the direction
    // by dphi sin(a)
    CHECK_NEAR(phib * std::sin(a), std::asin(std::tan(beta) / std::tan(a)) * std::sin(a),
               edge_tol(1.0));
    CHECK(!b.blocked(Vec3::Zero(), sun(kPi))); // the other side of the spin: y < 0, no boom
    // a 2-D scan against the exact ray-cylinder test
    int wrong = 0, hits = 0;
    for (int i = 0; i < 200; i++)
        for (int j = 0; j < 200; j++) {
            const Vec3 d = Vec3(1.0, -0.1 + 2.2 * i / 199.0, -0.05 + 0.1 * j / 199.0).normalized();
            const bool want = boom_blocks(d, 1.0, 0.025, 0.02, 2.0);
            hits += want;
            wrong += b.blocked(Vec3::Zero(), d) != want;
        }
    std::printf("    boom scan: %d of 40000 directions shadowed, %d misclassified\n", hits, wrong);
    CHECK(hits > 1000);
    CHECK(wrong == 0);
}

TEST(shadow_keys_default_off_and_errors)
{
    {
        Fixture f;
        bool active = true;
        for (auto &m : f.models)
            if (std::strcmp(m->name(), "shadow") == 0)
                active = m->configure(f.sim.scenario(), f.sc);
        CHECK(!active); // no parts by default: the model stays out of every existing scenario
    }
    auto err = [](std::initializer_list<const char *> sets) {
        Fixture f;
        f.sim.scenario().set("sun2.enabled=1");
        try {
            f.get("sun2", sets);
        } catch (const ConfigError &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    CHECK(err({"shadow.parts=1", "shadow.part1_type=cone", "shadow.part1_size_m=1"})
              .find("shadow.part1_type") == 0);
    CHECK(err({"shadow.parts=2", "shadow.part2_type=cylinder", "shadow.part1_size_m=1 1 1",
               "shadow.part2_size_m=1"})
              .find("shadow.part2_size_m: a cylinder needs 2") == 0);
    CHECK(err({"shadow.parts=9"}).find("shadow.parts") == 0);
    CHECK(err({"shadow.parts=1", "shadow.part1_size_m=1 1 -1"}).find("shadow.part1_size_m") == 0);
    CHECK(err({"shadow.parts=1", "shadow.part1_size_m=1", "shadow.part1_type=sphere",
               "shadow.part1_center_m=0.2 0 0"})
              .find("sun2.position_m: the sensor lies inside or on shadow part 1") == 0);
    // on the surface (a box face through the origin) is refused too
    CHECK(err({"shadow.parts=1", "shadow.part1_size_m=1 1 1", "shadow.part1_center_m=0.5 0 0"})
              .find("sun2.position_m: the sensor lies inside or on shadow part 1") == 0);
    CHECK(err({"shadow.parts=1", "shadow.part1_size_m=1", "shadow.part1_type=sphere",
               "shadow.part1_center_m=0.2 0 0", "sun2.position_m=1 0 0"})
              .empty());
}

TEST(shadow_sun2_sample_invalid_and_counted)
{
    Fixture f;
    SimModel *m = f.get("sun2", {"sun2.enabled=1", "sun2.noise_arcmin=0", "shadow.parts=1",
                                 "shadow.part1_type=sphere", "shadow.part1_size_m=1",
                                 "shadow.part1_center_m=3 0.5 0.5", "sun2.position_m=0 0.5 0.5"});
    Env env;
    Attitude att;
    ts_actuators_t act{};
    std::mt19937_64 rng(1);
    SenseCtx c{env, att, f.sc, act, rng};
    ts_sensors_t s{};
    env.sun_eci_unit = Vec3::UnitX(); // behind the sphere as seen from the sensor
    m->sense(c, s);
    CHECK(!s.sun2.valid);
    env.t_s = 0.2;
    env.sun_eci_unit = Vec3(1, 0.3, 0).normalized(); // 16.7 deg off: the cone is 9.6 deg
    s = {};
    m->sense(c, s);
    CHECK(s.sun2.valid);
    Summary sm;
    m->summary(sm);
    CHECK(summary_value(sm, "sun2.samples_shadowed") == 1.0);
    CHECK(summary_value(sm, "sun2.samples") == 1.0);
    CHECK(summary_value(sm, "sun2.samples_dark_or_out_of_fov") == 0.0);
}

TEST(shadow_dss_crossing_suppressed_and_counted)
{
    // spin axis z, slit plane x-z; the Sun at aspect 60 deg sweeps from azimuth +20 to -20 deg
    // between two frames: the crossing direction (sin 60, 0, cos 60) is inside the 9.6 deg shadow
    // cone of a sphere 3 m away along it, the two frames' directions (17 deg away) are not
    for (int with_part = 0; with_part < 2; with_part++) {
        Fixture f;
        SimModel *m = f.get("dss", {"dss.enabled=1", "spacecraft.spin_axis=z"});
        if (with_part)
            m = f.get("dss", {"shadow.parts=1", "shadow.part1_type=sphere", "shadow.part1_size_m=1",
                              "shadow.part1_center_m=2.598076 0 1.5"});
        Env env;
        Attitude att;
        ts_actuators_t act{};
        std::mt19937_64 rng(1);
        SenseCtx c{env, att, f.sc, act, rng};
        const double e = 60 * kDeg;
        ts_sensors_t s{};
        env.sun_eci_unit =
            Vec3(std::sin(e) * std::cos(20 * kDeg), std::sin(e) * std::sin(20 * kDeg), std::cos(e));
        m->sense(c, s);
        env.t_s = 0.1;
        env.t_us = 100000;
        env.sun_eci_unit.y() = -env.sun_eci_unit.y();
        s = {};
        m->sense(c, s);
        Summary sm;
        m->summary(sm);
        if (with_part) {
            CHECK(!s.dss.crossing && !s.dss.valid);
            CHECK(summary_value(sm, "dss.crossings") == 0.0);
            CHECK(summary_value(sm, "dss.crossings_shadowed") == 1.0);
        } else {
            CHECK(s.dss.crossing && s.dss.valid);
            CHECK(summary_value(sm, "dss.crossings") == 1.0);
            CHECK(summary_value(sm, "dss.crossings_shadowed") == -1.0); // key absent without parts
        }
    }
}

TEST(shadow_interball_boom_fraction_and_estimator)
{
    // closed loop, 80 min (40 spins): every sun-sensor sample (0.2 s) against the truth geometry,
    // the shadowed fraction against the analytic one, and the TS estimator's targets
    const std::string out = "/tmp/tsim_shadow_ib";
    Simulation sim;
    sim.scenario().load_file("sim/scenarios/interball-shadow.ini");
    sim.scenario().set("sim.output_interval_s=0.2");
    sim.scenario().set("sim.duration_s=4800"); // the TS gate opens at 1800 s (issue 21)
    sim.configure();
    sim.run(out, false);
    const Summary &sm = sim.summary();
    auto truth = read_csv(out + "/truth.csv");
    auto sens = read_csv(out + "/sensors.csv");
    const size_t n = truth["t_s"].size();
    CHECK(n == sens["sun2.valid"].size() && n > 17000);
    const double beta = std::asin(0.025 / 1.0);
    long lit = 0, shadowed = 0, disagree = 0;
    double f_sum = 0.0;
    for (size_t i = 0; i < n; i++) {
        const Vec4 q(truth["q0"][i], truth["q1"][i], truth["q2"][i], truth["q3"][i]);
        const Vec3 sb = quat_to_dcm(q) *
                        Vec3(truth["sun_eci_x"][i], truth["sun_eci_y"][i], truth["sun_eci_z"][i]);
        if (truth["illumination"][i] < 0.5 || sb.x() < std::cos(30 * kDeg))
            continue;
        lit++;
        const bool valid = sens["sun2.valid"][i] > 0.5;
        const bool want = boom_blocks(sb.normalized(), 1.0, 0.025, 0.02, 2.0);
        shadowed += !valid;
        disagree += valid == want;
        const double a = std::acos(std::min(1.0, sb.normalized().x()));
        f_sum += std::asin(std::tan(beta) / std::tan(a)) / kPi;
    }
    const double f_meas = static_cast<double>(shadowed) / static_cast<double>(lit),
                 f_ana = f_sum / static_cast<double>(lit);
    std::printf("    boom: %ld of %ld samples shadowed: %.5f, analytic angular fraction %.5f; "
                "%ld samples disagree with the truth geometry\n",
                shadowed, lit, f_meas, f_ana, disagree);
    CHECK(disagree == 0);
    CHECK(summary_value(sm, "tos.sun_samples_shadowed") == static_cast<double>(shadowed));
    // 600 samples per spin at fixed phases: each of the two edges of the shadowed arc may gain
    // or lose one sample per spin: |f_meas - f_ana| <= 2/600
    CHECK_NEAR(f_meas, f_ana, 2.0 / 600.0);
    CHECK(f_ana > 0.1);
    // the estimator treats the shadowed samples as missing data: the targets
    // (test/py/test_tos_sim.py) hold
    // issue 21 honest gate: pulses once the predicted 3 sigma is <= 0.25 deg, by the third window
    // of this perigee start (degree-8 field 0.16 deg off at 500 km; docs/tos.md)
    CHECK(summary_value(sm, "tos.lock_time_s") >= 599.0);
    CHECK(summary_value(sm, "tos.lock_time_s") <= 1801.0);
    CHECK(summary_value(sm, "tos.pulses_scored") >= 20);
    CHECK(summary_value(sm, "tos.phase_err_rms_deg") <= 0.2);
    CHECK(summary_value(sm, "tos.phase_err_max_deg") <= 0.5);
    CHECK(summary_value(sm, "tos.omega_rel_err") < 1e-4);
    CHECK(summary_value(sm, "tos.pulses_doubled") == 0.0);
}

TEST(shadow_interball_auroral_with_boom_meets_targets)
{
    // the full INTERBALL Auroral scenario (1.5 deg misalignment and nutation, torques) with the
    // same boom, 2 h: the TS targets hold with the shadowed samples missing
    Simulation sim;
    sim.scenario().load_file("sim/scenarios/interball-auroral.ini");
    for (const char *s : {"sim.duration_s=7200", "sim.output_interval_s=0", "shadow.parts=1",
                          "shadow.part1_type=cylinder", "shadow.part1_center_m=1.0 1.01 0",
                          "shadow.part1_size_m=0.05 1.98", "shadow.part1_axis=0 1 0"})
        sim.scenario().set(s);
    sim.configure();
    sim.run("/tmp/tsim_shadow_aur", false);
    const Summary &sm = sim.summary();
    const double sh = summary_value(sm, "tos.sun_samples_shadowed");
    std::printf("    auroral + boom: %.0f of 36000 samples shadowed, phase rms %.3f max %.3f deg\n",
                sh, summary_value(sm, "tos.phase_err_rms_deg"),
                summary_value(sm, "tos.phase_err_max_deg"));
    CHECK(sh > 0.05 * 36000);
    CHECK(summary_value(sm, "tos.lock_time_s") >= 599.0); // as above (issue 21)
    CHECK(summary_value(sm, "tos.lock_time_s") <= 1801.0);
    CHECK(summary_value(sm, "tos.phase_err_rms_deg") <= 0.2);
    CHECK(summary_value(sm, "tos.phase_err_max_deg") <= 0.5);
    CHECK(summary_value(sm, "tos.omega_rel_err") < 1e-4);
    CHECK(summary_value(sm, "tos.pulses_doubled") == 0.0);
}

TEST(shadow_cost_per_line_of_sight)
{
    // CPU per test: one sensor sample against 1 and 8 parts (libccd GJK per part)
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<Vec3> dirs(20000);
    for (Vec3 &d : dirs)
        d = Vec3(g(rng), g(rng), g(rng)).normalized();
    for (int np : {1, 8}) {
        Shadow s;
        for (int k = 0; k < np; k++)
            s.add(box(Vec3(2.0 + k, 0.3 * k, -0.2 * k), Vec3(0.2, 0.6, 0.4), Vec3(1, k, 1)));
        long hits = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (const Vec3 &d : dirs)
            hits += s.blocked(Vec3::Zero(), d);
        const double us =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count() /
            static_cast<double>(dirs.size());
        std::printf("    %d part(s): %.2f us per line-of-sight test (%ld of %zu shadowed)\n", np,
                    us, hits, dirs.size());
        CHECK(hits > 0);
        CHECK_LT(us, 100.0);
    }
}

TEST(shadow_scd_dss_crossings_above_the_spin_plane)
{
    // SCD spinner (leo_spinner.ini, 32 rpm about z, Sun ~90 deg from the spin axis with ~1 deg of
    // nutation, 600 s) with a 0.1 x 0.4 x 1 m box 1.5 m along the DSS slit (+X), from z = 0 to
    // z = 1: it shadows the crossings whose Sun elevation above the spin plane is in (0, 34.6 deg)
    // and none below. Each crossing found in the truth (the Sun azimuth about z changing sign from
    // + to -, elevation interpolated between the frames) is checked against sensors.csv, except
    // within 0.05 deg of the edge (second-order interpolation error of the elevation: < 0.02 deg).
    const std::string out = "/tmp/tsim_shadow_scd";
    Simulation sim;
    sim.scenario().load_file("sim/scenarios/leo_spinner.ini");
    for (const char *s :
         {"sim.duration_s=600", "sim.output_interval_s=0.1", "sim.sensors_every_frame=1",
          "shadow.parts=1", "shadow.part1_center_m=1.5 0 0.5", "shadow.part1_size_m=0.1 0.4 1.0"})
        sim.scenario().set(s);
    sim.configure();
    sim.run(out, false);
    const Summary &sm = sim.summary();
    auto truth = read_csv(out + "/truth.csv");
    auto sens = read_csv(out + "/sensors.csv");
    const size_t n = truth["t_s"].size();
    CHECK(n == sens["dss.crossing"].size() && n > 5000);
    const double edge = 0.05 * kDeg;
    long above = 0, below = 0, edge_n = 0, wrong = 0, total = 0;
    double prev_az = 0.0, prev_z = 0.0;
    for (size_t i = 0; i < n; i++) {
        const Vec4 q(truth["q0"][i], truth["q1"][i], truth["q2"][i], truth["q3"][i]);
        const Vec3 sb = (quat_to_dcm(q) *
                         Vec3(truth["sun_eci_x"][i], truth["sun_eci_y"][i], truth["sun_eci_z"][i]))
                            .normalized();
        const double az = std::atan2(sb.y(), sb.x());
        if (i > 0 && truth["illumination"][i] >= 0.5 && prev_az > 0 && az <= 0 &&
            prev_az - az < kPi) {
            total++;
            const double e = std::asin(prev_z + prev_az / (prev_az - az) * (sb.z() - prev_z));
            const bool seen = sens["dss.crossing"][i] > 0.5;
            if (e > edge) {
                above++;
                wrong += seen;
            } else if (e < -edge) {
                below++;
                wrong += !seen;
            } else {
                edge_n++;
            }
        }
        prev_az = az;
        prev_z = sb.z();
    }
    const double n_seen = summary_value(sm, "dss.crossings"),
                 n_sh = summary_value(sm, "dss.crossings_shadowed");
    std::printf("    SCD DSS: %ld crossings in the truth, %ld above the spin plane, %ld below, %ld "
                "within 0.05 deg; sensor: %.0f seen, %.0f shadowed, %ld wrong\n",
                total, above, below, edge_n, n_seen, n_sh, wrong);
    CHECK(above > 30 && below > 30);
    CHECK(wrong == 0);
    CHECK(n_seen + n_sh == static_cast<double>(total));
    CHECK(n_sh >= static_cast<double>(above) && n_sh <= static_cast<double>(above + edge_n));
}
