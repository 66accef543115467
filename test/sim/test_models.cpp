// Built-in models through the registry (the same path as sim/models/*.cpp): hand-calculated
// torques, eclipse geometry, sensor codes and error sources, damper and wheel dynamics.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "check.hpp"
#include "model_fixture.hpp"
#include "simulation.hpp"

using namespace tsim;

namespace
{
using Fixture = ModelFixture;

Vec3 torque_of(const SimModel *m, const Env &env, const Spacecraft &sc, const Vec4 &q,
               const Vec3 &w, const ts_actuators_t &act)
{
    DynCtx c{env, sc, act, 0.0, q, w, quat_to_dcm(q)};
    Vec3 t = Vec3::Zero();
    double x[8] = {}, dx[8] = {};
    m->dynamics(c, x, dx, t);
    return t;
}
} // namespace

TEST(registry_has_builtin_models_sorted)
{
    auto m = make_models();
    CHECK(m.size() >= 10);
    for (size_t i = 1; i < m.size(); i++)
        CHECK(m[i - 1]->order() <= m[i]->order());
}

TEST(gravity_gradient_hand_value)
{
    Fixture f;
    SimModel *gg = f.get("gravity_gradient", {"torques.gravity_gradient=1"});
    f.sc.set_inertia(Vec3(30, 20, 10).asDiagonal());
    Env env;
    const double r = 7000.0;
    env.r_eci_km = Vec3(r * std::sqrt(0.5), 0, r * std::sqrt(0.5)); // 45 deg in the x-z plane
    ts_actuators_t act{};
    Vec3 t = torque_of(gg, env, f.sc, Vec4(1, 0, 0, 0), Vec3::Zero(), act);
    // u x I u = (0, s c (Ix - Iz), 0) with s = c = sqrt(1/2): T_y = 3 mu/r^3 * 0.5 * (30 - 10)
    const double ty = 3 * 398600.4418e9 / std::pow(r * 1e3, 3) * 0.5 * 20.0;
    CHECK_NEAR(t.y(), ty, 1e-12 * ty);
    CHECK_NEAR(t.x(), 0, 1e-20);
    CHECK_NEAR(t.z(), 0, 1e-20);
}

TEST(magnetic_dipole_coils_and_eddy_hand_values)
{
    Fixture f;
    SimModel *m = f.get("magnetic", {"torques.magnetic=1", "coils.n=2", "coils.axes=0 0 1 1 0 0",
                                     "coils.max_dipole_Am2=5 5 5 5", "coils.polarity=1 -1 1 1",
                                     "torques.residual_dipole_Am2=0 0.5 0", "torques.eddy_p=1000"});
    Env env;
    env.b_eci_nT = Vec3(20000, 0, 0); // body = eci (identity attitude)
    ts_actuators_t act{};
    act.coil_on[0] = true;
    act.coil_dipole_Am2[0] = 8.0; // limited to 5
    act.coil_on[1] = false;
    act.coil_dipole_Am2[1] = 3.0; // off: no moment
    const double B = 20000e-9;
    Vec3 t = torque_of(m, env, f.sc, Vec4(1, 0, 0, 0), Vec3::Zero(), act);
    // m = (0, 0.5, 5): m x B = (0, 5 B, -0.5 B)
    CHECK_NEAR(t.x(), 0, 1e-18);
    CHECK_NEAR(t.y(), 5 * B, 1e-15);
    CHECK_NEAR(t.z(), -0.5 * B, 1e-15);
    // coil 1 on with polarity -1: m_x = -3 -> m x B gains nothing along x (parallel to B)
    act.coil_on[1] = true;
    Vec3 t1 = torque_of(m, env, f.sc, Vec4(1, 0, 0, 0), Vec3::Zero(), act);
    CHECK_NEAR((t1 - t).norm(), 0, 1e-18);
    // eddy current: w = (0, 0, 2), B along x: (w x B) x B = (0, 0, -w B^2) -> T_z = -p w B^2
    act = ts_actuators_t{};
    Vec3 te = torque_of(m, env, f.sc, Vec4(1, 0, 0, 0), Vec3(0, 0, 2.0), act);
    CHECK_NEAR(te.z() - (-0.5 * B), -1000 * 2.0 * B * B, 1e-18);
}

TEST(eclipse_umbra_sunlit_and_half_disc_at_the_limb)
{
    const Vec3 sun(1.496e8, 0, 0);
    CHECK_NEAR(illumination(Vec3(7000, 0, 0), sun), 1.0, 0);
    CHECK_NEAR(illumination(Vec3(-7000, 0, 0), sun), 0.0, 0);
    // Sun centre exactly on the Earth limb: about half the (small) solar disc is hidden
    const double r = 7000, b = std::asin(6378.137 / r);
    const Vec3 p = r * Vec3(-std::cos(b), std::sin(b), 0);
    const double f = illumination(p, sun);
    CHECK_NEAR(f, 0.5, 0.01);
    // monotonic through the penumbra
    double prev = 0;
    for (int k = 0; k <= 20; k++) {
        const double a = b - 0.01 + 0.001 * k;
        const double fk = illumination(r * Vec3(-std::cos(a), std::sin(a), 0), sun);
        CHECK(fk >= prev - 1e-12);
        prev = fk;
    }
    CHECK_NEAR(prev, 1.0, 0);
}

TEST(sun2_codes_hand_value_and_roundtrip)
{
    Fixture f;
    SimModel *s2 = f.get("sun2", {"sun2.enabled=1", "sun2.noise_arcmin=0"});
    std::mt19937_64 rng(1);
    Env env;
    env.sun_eci_unit = Vec3::UnitX();
    Attitude att;
    ts_actuators_t act{};
    ts_sensors_t s{};
    SenseCtx c{env, att, f.sc, act, rng};
    s2->sense(c, s);
    // Sun on +X: d1 = d2 = 0 -> K2 = -psi / 0.5 = 32768, K1 = -theta/0.5 - K2/2 = 16384
    CHECK(s.sun2.valid);
    CHECK(s.sun2.k2 == 32768);
    CHECK(s.sun2.k1 == 16384);
    // a general direction: reconstruct with the INTERBALL equations; error below 1 LSB
    const Vec3 d = Vec3(0.9, 0.3, -0.2).normalized();
    env.sun_eci_unit = d;
    env.t_s = 1.0;
    s2->sense(c, s);
    CHECK(s.sun2.valid);
    const double am = kPi / (180 * 60);
    const double d1 = (0.5 * (s.sun2.k1 + 0.5 * s.sun2.k2) - 16384) * am,
                 d2 = (0.5 * s.sun2.k2 - 16384) * am;
    const Vec3 S(std::cos(d1) * std::cos(d2),
                 std::sqrt(0.5) * (-std::sin(d2) + std::sin(d1) * std::cos(d2)),
                 std::sqrt(0.5) * (-std::sin(d2) - std::sin(d1) * std::cos(d2)));
    CHECK_LT(std::acos(std::min(1.0, S.dot(d))), 0.5 * am);
    CHECK_NEAR(s.sun2.alpha_rad, std::atan2(S.y(), S.x()), 1e-15);
    CHECK_NEAR(s.sun2.beta_rad, std::atan2(S.z(), S.x()), 1e-15);
    // outside the field of view or in umbra: no sample
    ts_sensors_t s3{};
    env.t_s = 2.0;
    env.sun_eci_unit = -Vec3::UnitX();
    s2->sense(c, s3);
    CHECK(!s3.sun2.valid);
    env.t_s = 3.0;
    env.sun_eci_unit = Vec3::UnitX();
    env.illumination = 0.0;
    s2->sense(c, s3);
    CHECK(!s3.sun2.valid);
}

TEST(dss_crossings_toggle_bit_and_aspect)
{
    Fixture f;
    SimModel *d = f.get("dss", {"dss.enabled=1", "dss.aspect_noise_deg=0", "dss.timing_noise_s=0",
                                "spacecraft.spin_axis=z"});
    std::mt19937_64 rng(1);
    Env env;
    const double aspect = 73.4 * kDeg, w = 2 * kPi * 30 / 60; // 30 rpm
    env.sun_eci_unit = Vec3(std::sin(aspect), 0, std::cos(aspect));
    ts_actuators_t act{};
    int crossings = 0, toggles = 0, last_bit = 0;
    double t_prev_cross = -1, dt_cross = 0;
    for (int k = 0; k <= 640; k++) { // 64 s at 10 Hz: 32 revolutions
        const double t = 0.1 * k;
        env.t_s = t;
        env.t_us = static_cast<ts_time_us_t>(std::llround(t * 1e6));
        Attitude a;
        a.q_body_eci = Vec4(std::cos(0.5 * (w * t + 0.3)), 0, 0, std::sin(0.5 * (w * t + 0.3)));
        ts_sensors_t s{};
        SenseCtx c{env, a, f.sc, act, rng};
        d->sense(c, s);
        if (s.dss.crossing) {
            crossings++;
            CHECK(s.dss.aspect_code == 73);
            const double tc = static_cast<double>(s.dss.t_crossing_us) * 1e-6;
            if (t_prev_cross >= 0)
                dt_cross = tc - t_prev_cross;
            t_prev_cross = tc;
            if (s.dss.toggle_bit != last_bit)
                toggles++;
            last_bit = s.dss.toggle_bit;
        }
    }
    CHECK(crossings == 32);
    CHECK(toggles == 2); // after the 16th and 32nd crossing
    // crossing interval = spin period (linear interpolation in phase is exact at constant rate)
    CHECK_NEAR(dt_cross, 2.0, 1e-6);
}

TEST(magnetometer_bias_saturation_quantisation_coupling)
{
    Fixture f;
    SimModel *m = f.get("mag", {"mag.enabled=1", "mag.noise_nT=0", "mag.lsb_nT=10",
                                "mag.range_nT=30000", "mag.bias_nT=100 0 -7", "coils.n=1",
                                "coils.axes=0 0 1", "coils.max_dipole_Am2=5 5 5 5",
                                "mag.coil_coupling_nT_per_Am2=0 0 40 0 0 0 0 0 0 0 0 0"});
    std::mt19937_64 rng(1);
    Env env;
    env.b_eci_nT = Vec3(12345, -45000, 2000);
    Attitude a;
    ts_actuators_t act{};
    act.coil_on[0] = true;
    act.coil_dipole_Am2[0] = 2.0;
    ts_sensors_t s{};
    SenseCtx c{env, a, f.sc, act, rng};
    m->sense(c, s);
    CHECK(s.mag.valid);
    CHECK_NEAR(s.mag.b_body_nT[0], 12450, 0);  // 12345 + 100 -> quantised to 10 nT
    CHECK_NEAR(s.mag.b_body_nT[1], -30000, 0); // saturated
    CHECK_NEAR(s.mag.b_body_nT[2], 2070, 0);   // 2000 - 7 + 40 * 2 = 2073 -> 2070
}

TEST(damper_decays_nutation_conserves_momentum)
{
    Fixture f;
    SimModel *dmp =
        f.get("damper", {"damper.enabled=1", "damper.inertia_kgm2=0.5", "damper.c_Nms=0.5"});
    Spacecraft sc;
    sc.set_inertia(Vec3(120, 100, 80).asDiagonal());
    InitialAttitude ia;
    ia.spin_axis = 0;
    ia.spin_radps = 1.0;
    ia.nutation_rad = 1.5 * kDeg;
    Attitude a0 = initial_attitude(sc, Mat3::Identity(), Vec3(120, 100, 80), ia);
    AttitudeTruth at;
    at.init(sc, a0, {dmp}, 1e-12);
    const Vec3 h0 = at.momentum_eci(sc);
    Env env;
    ts_actuators_t act{};
    double e_prev = at.kinetic_energy(sc) + 1e9;
    bool monotone = true;
    for (int k = 0; k < 3000; k++) {
        at.step(env, sc, act, k * 1.0, 1.0);
        const StateVec &x = at.x();
        const Vec3 W = x.segment<3>(7);
        const double e = at.kinetic_energy(sc) + 0.5 * 0.5 * W.squaredNorm();
        monotone = monotone && e <= e_prev + 1e-9;
        e_prev = e;
    }
    const Vec3 h1 = at.momentum_eci(sc);
    const Vec3 wp = at.att().w_body_radps;
    const double nut = std::atan2(std::hypot(100 * wp[1], 80 * wp[2]), 120 * wp[0]) / kDeg;
    std::printf("    damper: nutation 1.5 -> %.4f deg in 3000 s, |dH|/|H| = %.2g\n", nut,
                (h1 - h0).norm() / h0.norm());
    CHECK(monotone);
    CHECK_LT(nut, 0.5);
    CHECK_LT((h1 - h0).norm() / h0.norm(), 1e-9);
}

TEST(wheels_exchange_momentum_and_respect_limits)
{
    Fixture f;
    SimModel *wh = f.get("wheels", {"wheels.n=1", "wheels.axes=0 0 1", "wheels.inertia_kgm2=0.01",
                                    "wheels.max_torque_Nm=0.01", "wheels.max_speed_radps=50"});
    Spacecraft sc;
    sc.set_inertia(Vec3(10, 12, 8).asDiagonal());
    Attitude a0;
    a0.w_body_radps = Vec3(0.01, 0.02, 0.1);
    AttitudeTruth at;
    at.init(sc, a0, {wh}, 1e-12);
    const Vec3 h0 = at.momentum_eci(sc);
    Env env;
    ts_actuators_t act{};
    act.wheel_torque_Nm[0] = 0.05; // limited to 0.01
    for (int k = 0; k < 100; k++)
        at.step(env, sc, act, k * 1.0, 1.0);
    const Vec3 h1 = at.momentum_eci(sc);
    CHECK_LT((h1 - h0).norm() / h0.norm(), 1e-10);
    // 0.01 N m / 0.01 kg m^2 = 1 rad/s^2 until the 50 rad/s limit at t = 50 s
    // (the cut at the limit is a discontinuity resolved within one adaptive step)
    CHECK_NEAR(at.x()[7], 50.0, 0.01);
}

TEST(star_tracker_blocked_by_earth)
{
    Fixture f;
    SimModel *st = f.get("star", {"star.enabled=1", "star.boresight=0 0 1"});
    std::mt19937_64 rng(1);
    Env env;
    env.r_eci_km = Vec3(0, 0, -7000); // Earth centre is along +z from the spacecraft
    env.sun_eci_unit = Vec3::UnitX();
    Attitude a;
    ts_actuators_t act{};
    ts_sensors_t s{};
    SenseCtx c{env, a, f.sc, act, rng};
    st->sense(c, s);
    CHECK(!s.star.valid);
    env.r_eci_km = Vec3(0, 0, 7000); // boresight to zenith
    env.t_s = 1.0;
    st->sense(c, s);
    CHECK(s.star.valid);
    CHECK_LT(quat_angle_between(Vec4(s.star.q_body_eci[0], s.star.q_body_eci[1],
                                     s.star.q_body_eci[2], s.star.q_body_eci[3]),
                                a.q_body_eci),
             5 * 60.0 / 3600 * kDeg); // 5 sigma of the roll noise
}

TEST(gyro_scale_bias_and_stuck_failure)
{
    Fixture f;
    SimModel *g = f.get("gyro", {"gyro.n=2", "gyro.axes=1 0 0 0 1 0", "gyro.bias_radps=0.001 0 0 0",
                                 "gyro.scale_ppm=1000 0 0 0", "gyro.arw_rad_per_sqrts=0",
                                 "gyro.rrw_radps_per_sqrts=0", "gyro.fail_index=1",
                                 "gyro.fail_time_s=1", "gyro.fail_mode=stuck"});
    std::mt19937_64 rng(1);
    Env env;
    Attitude a;
    a.w_body_radps = Vec3(0.5, 0.2, 0);
    ts_actuators_t act{};
    ts_sensors_t s{};
    SenseCtx c{env, a, f.sc, act, rng};
    g->sense(c, s);
    CHECK_NEAR(s.gyro.rate_radps[0], 1.001 * 0.5 + 0.001, 1e-15);
    CHECK_NEAR(s.gyro.rate_radps[1], 0.2, 1e-15);
    a.w_body_radps = Vec3(0.5, 0.7, 0);
    env.t_s = 1.0;
    g->sense(c, s);
    CHECK_NEAR(s.gyro.rate_radps[1], 0.2, 1e-15); // stuck at the last good output
}

TEST(interball_scenario_damper_decay_1_to_4_days)
{
    // sim/scenarios/interball_nutation.ini: nutation 1.5 deg -> 0.2 deg within 1 to 4 days
    // (INTERBALL paper). Attitude-only run of the scenario's body and damper.
    Fixture f;
    f.sim.scenario().load_file("sim/scenarios/interball_nutation.ini");
    SimModel *dmp = f.get("damper", {});
    const Scenario &sc = f.sim.scenario();
    const Vec3 Ip = sc.vec3("spacecraft.inertia_kgm2");
    const Mat3 R = misalignment_rotation(sc.num("spacecraft.axis_misalignment_deg") * kDeg,
                                         sc.vec3("spacecraft.misalignment_axis"));
    Spacecraft body;
    body.set_inertia(R * Ip.asDiagonal() * R.transpose());
    InitialAttitude ia;
    ia.spin_axis = 0;
    ia.spin_radps = sc.num("spacecraft.spin_rate_rpm") * 2 * kPi / 60;
    ia.nutation_rad = sc.num("attitude.nutation_deg") * kDeg;
    AttitudeTruth at;
    at.init(body, initial_attitude(body, R, Ip, ia), {dmp}, 1e-10);
    Env env;
    ts_actuators_t act{};
    double t_cross = -1, window_max = 0;
    for (int k = 0; k < 4 * 1440 && t_cross < 0; k++) {
        at.step(env, body, act, k * 60.0, 60.0);
        // nutation: angle between the spin principal axis and H, max over each hour
        const Vec3 h_b = body.inertia_body * at.att().w_body_radps;
        const double nut = std::acos(std::fabs(R.col(0).dot(h_b.normalized()))) / kDeg;
        window_max = std::max(window_max, nut);
        if (k % 60 == 59) {
            if (window_max < 0.2)
                t_cross = (k + 1) * 60.0;
            window_max = 0;
        }
    }
    std::printf("    INTERBALL scenario: nutation below 0.2 deg after %.2f days\n",
                t_cross / 86400);
    CHECK(t_cross > 86400.0);
    CHECK(t_cross < 4 * 86400.0);
}
