// The closed loop and its outputs (truth.csv, sensors.csv, fsw.csv, summary.json).
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstring>
#include <functional>
#include <filesystem>

#include "sensors_csv.hpp"
#include "simulation.hpp"

namespace tsim
{

namespace
{
const char *const kAxisNames[3] = {"x", "y", "z"};

int axis_index(const std::string &s)
{
    for (int i = 0; i < 3; i++)
        if (s == kAxisNames[i])
            return i;
    return -1;
}

// Principal moments of a rigid body: each positive and at most the sum of the other two.
bool inertia_physical(const Vec3 &I)
{
    return I.minCoeff() > 0.0 && I.sum() - 2.0 * I.maxCoeff() >= -1e-12 * I.sum();
}

double cpu_s()
{
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double wall_s()
{
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

FILE *open_out(const std::string &dir, const char *name)
{
    std::string p = dir + "/" + name;
    FILE *f = std::fopen(p.c_str(), "w");
    if (!f)
        throw ConfigError(p + ": cannot write: " + std::strerror(errno));
    return f;
}
} // namespace

Simulation::Simulation()
{
    declare_core_keys();
    all_models_ = make_models();
    for (auto &m : all_models_)
        m->declare(sc_);
}

// The core keys with their allowed ranges: one table (issue 15). Ranges are physical bounds
// (and bounds that keep the integrators from hanging); cross-key rules are in configure().
void Simulation::declare_core_keys()
{
    const auto N = KeyType::Num, V = KeyType::Vec, I = KeyType::Int;
    const Range ang = Range::in(-360, 360), alt = Range::in(100, 1e6), dur = Range::gt(0, 3.2e8);
    sc_.declare("orbit.perigee_alt_km", N, "500", "perigee altitude above 6378.137 km", alt);
    sc_.declare("orbit.apogee_alt_km", N, "500", "apogee altitude above 6378.137 km", alt);
    sc_.declare("orbit.inc_deg", N, "51.6", "inclination to the J2000 equator", Range::in(0, 180));
    sc_.declare("orbit.raan_deg", N, "0", "right ascension of the ascending node (J2000)", ang);
    sc_.declare("orbit.argp_deg", N, "0", "argument of perigee", ang);
    sc_.declare("orbit.ma_deg", N, "0", "mean anomaly at the epoch", ang);
    sc_.declare("orbit.epoch", KeyType::Time, "2026-03-20T12:00:00Z",
                "UTC epoch of the elements and of the run start");
    sc_.declare("orbit.zonal_degree", I, "4", "0 (two-body), 2, 3 or 4 (J2..J4)", Range::in(0, 4));
    sc_.declare("orbit.third_body", KeyType::Bool, "1", "Sun and Moon point-mass gravity");
    sc_.declare("orbit.drag", KeyType::Bool, "0", "exponential-atmosphere drag");
    sc_.declare("orbit.node_s", N, "30", "truth integrator node spacing (Hermite in between)",
                Range::in(1, 600));
    sc_.declare("orbit.tol", N, "1e-13", "truth integrator relative tolerance",
                Range::in(1e-14, 1e-6));
    sc_.declare("spacecraft.inertia_kgm2", V, "100 90 80",
                "principal moments along body x y z before misalignment", Range::in(1e-4, 1e9), 3);
    sc_.declare("spacecraft.products_kgm2", V, "0 0 0",
                "extra products of inertia Ixy Ixz Iyz added in body axes", Range::in(-1e9, 1e9),
                3);
    sc_.declare("spacecraft.axis_misalignment_deg", N, "0",
                "rotation of the principal axes from the body axes", Range::in(-180, 180));
    sc_.declare("spacecraft.misalignment_axis", V, "0 1 1",
                "body axis of that rotation (normalised)", 3);
    sc_.declare("spacecraft.spin_rate_rpm", N, "5", "initial spin rate about the spin axis",
                Range::in(-600, 600));
    sc_.declare_choice("spacecraft.spin_axis", "z",
                       "body axis whose principal axis is the spin axis", {"x", "y", "z"});
    sc_.declare("spacecraft.mass_kg", N, "100", "mass", Range::in(0.01, 1e6));
    sc_.declare("spacecraft.cd", N, "2.2", "drag coefficient", Range::in(0, 10));
    sc_.declare("spacecraft.area_m2", N, "1", "drag reference area", Range::in(0, 1e4));
    sc_.declare("attitude.h_ra_deg", N, "0", "right ascension of the angular momentum (J2000)",
                ang);
    sc_.declare("attitude.h_dec_deg", N, "90", "declination of the angular momentum",
                Range::in(-90, 90));
    sc_.declare("attitude.nutation_deg", N, "0",
                "initial angle between the spin principal axis and the angular momentum",
                Range::in(0, 180));
    sc_.declare("attitude.phase_deg", N, "0", "initial rotation about the angular momentum", ang);
    sc_.declare("attitude.tipoff_rate_dps", V, "0 0 0",
                "body rate added to the spin state at the start (separation tip-off), body axes",
                Range::in(-360, 360), 3);
    sc_.declare("attitude.rtol", N, "1e-12", "attitude integrator tolerance",
                Range::in(1e-14, 1e-3));
    sc_.declare("sim.duration_s", N, "600", "run length (--duration)", dur);
    sc_.declare("sim.seed", I, "1", "random seed (each model has its own stream)");
    sc_.declare("sim.output_interval_s", N, "1", "row spacing of truth/sensors/fsw.csv (0: off)",
                Range::in(0, 1e6));
    sc_.declare("sim.sensors_every_frame", KeyType::Bool, "0",
                "write sensors.csv every frame (needed for an exact replay)");
    sc_.declare("env.field_degree", I, "13", "truth IGRF degree (1 = dipole)", Range::in(1, 13));
    sc_.declare_choice("env.field_model", "igrf",
                       "truth field: igrf (env.field_degree), dipole (IGRF degree 1: tilted, "
                       "rotating with the Earth) or dipole_axial (along the Earth axis, not "
                       "rotating: the USSP paper's model)",
                       {"igrf", "dipole", "dipole_axial"});
    sc_.declare_choice("orbit.model", "full",
                       "full (orbit.zonal_degree, third_body, drag) or twobody (point-mass Earth "
                       "only: a circular orbit stays circular)",
                       {"full", "twobody"});
    sc_.declare("env.density_kgm3", N, "0",
                "atmosphere density of the aerodynamic torque, constant (0: the exponential "
                "model of the altitude; orbit.drag always uses the model)",
                Range::in(0, 1e-3));
    sc_.declare("env.ut1_utc_s", N, "0", "UT1 - UTC of the truth Earth rotation, s",
                Range::in(-0.9, 0.9));
    sc_.declare("env.polar_x_arcsec", N, "0", "truth polar motion x_p, arcsec", Range::in(-2, 2));
    sc_.declare("env.polar_y_arcsec", N, "0", "truth polar motion y_p, arcsec", Range::in(-2, 2));
    sc_.declare("env.orientation_node_s", N, "600",
                "spacing of the ERFA precession-nutation nodes (linear in between), s",
                Range::in(1, 86400));
    sc_.declare("env.flight_field_degree", I, "0",
                "IGRF degree of the flight field judged against the truth (0: the application's)",
                Range::in(0, 13));
    sc_.declare("env.flight_check_interval_s", N, "1",
                "sampling of the flight-model errors env.flight_* (0: off)", Range::in(0, 86400));
    sc_.declare("fsw.app", KeyType::Str, "demo", "flight application (ts_app_registry name)");
    sc_.declare_free_section("fsw", "numeric parameters passed to the flight application");
    sc_.declare_text_section("uplink", "telecommands: KEY = SEND_S OPCODE [DATA_HEX|-] [@TAG_S]");
    sc_.declare_text_section("expect", "expected reaction of a fault scenario (not read by the "
                                       "simulator; test/py/test_faults.py checks it)");
}

void Simulation::configure()
{
    // Orbit
    const double rp = kReEarth + sc_.num("orbit.perigee_alt_km");
    const double ra = kReEarth + sc_.num("orbit.apogee_alt_km");
    if (ra < rp)
        throw sc_.error("orbit.apogee_alt_km", "must be >= orbit.perigee_alt_km");
    Kepler k{0.5 * (rp + ra),
             (ra - rp) / (ra + rp),
             sc_.num("orbit.inc_deg") * kDeg,
             sc_.num("orbit.raan_deg") * kDeg,
             sc_.num("orbit.argp_deg") * kDeg,
             sc_.num("orbit.ma_deg") * kDeg};
    t0_us_ = sc_.time_us("orbit.epoch");
    fm_ = ForceModel{};
    fm_.t0_us = t0_us_;
    fm_.zonal_degree = static_cast<int>(sc_.integer("orbit.zonal_degree"));
    if (fm_.zonal_degree == 1)
        throw sc_.error("orbit.zonal_degree", "must be 0, 2, 3 or 4");
    fm_.sun = fm_.moon = sc_.flag("orbit.third_body");
    fm_.drag = sc_.flag("orbit.drag");
    if (sc_.str("orbit.model") == "twobody")
        fm_.zonal_degree = 0, fm_.sun = fm_.moon = fm_.drag = false;
    else if (sc_.str("orbit.model") != "full")
        throw ConfigError("orbit.model: '" + sc_.str("orbit.model") + "': must be full or twobody");
    craft_.mass_kg = sc_.num("spacecraft.mass_kg");
    fm_.cd_area_over_mass_m2kg =
        sc_.num("spacecraft.cd") * sc_.num("spacecraft.area_m2") / craft_.mass_kg;
    Vec3 r0, v0;
    kepler_to_rv(k, kMuEarth, r0, v0);
    orbit_.init(fm_, r0, v0, sc_.num("orbit.node_s"), sc_.num("orbit.tol"));

    // Mass properties: I_body = R I_p R^T + products
    auto I = sc_.vec3("spacecraft.inertia_kgm2");
    if (!inertia_physical(I))
        throw sc_.error("spacecraft.inertia_kgm2",
                        "principal moments must obey the triangle inequality (each <= the sum "
                        "of the other two)");
    principal_moments_ = I;
    if (sc_.num("spacecraft.axis_misalignment_deg") != 0.0 &&
        !(sc_.vec3("spacecraft.misalignment_axis").norm() > 0.0))
        throw sc_.error("spacecraft.misalignment_axis", "must not be the zero vector");
    R_body_principal_ = misalignment_rotation(sc_.num("spacecraft.axis_misalignment_deg") * kDeg,
                                              sc_.vec3("spacecraft.misalignment_axis"));
    Mat3 J = R_body_principal_ * I.asDiagonal() * R_body_principal_.transpose();
    Vec3 p = sc_.vec3("spacecraft.products_kgm2");
    J(0, 1) = J(1, 0) = J(0, 1) + p[0];
    J(0, 2) = J(2, 0) = J(0, 2) + p[1];
    J(1, 2) = J(2, 1) = J(1, 2) + p[2];
    // the full tensor (moments + products) must be a rigid body's: positive definite, and its
    // own principal moments obey the triangle inequality
    const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(J).eigenvalues();
    if (!(ev.minCoeff() > 0.0) || !inertia_physical(ev))
        throw sc_.error("spacecraft.products_kgm2",
                        "with spacecraft.inertia_kgm2 the inertia tensor is not physical "
                        "(eigenvalues " +
                            std::to_string(ev[0]) + " " + std::to_string(ev[1]) + " " +
                            std::to_string(ev[2]) +
                            " kg m^2: need all > 0 and the triangle inequality)");
    craft_.set_inertia(J);
    spin_axis_ = axis_index(sc_.str("spacecraft.spin_axis"));
    if (spin_axis_ < 0)
        throw sc_.error("spacecraft.spin_axis", "must be x, y or z");

    density_fixed_ = sc_.num("env.density_kgm3");
    field_degree_ = static_cast<int>(sc_.integer("env.field_degree"));
    field_model_ = parse_field_model(sc_.str("env.field_model"));
    EopConfig eop;
    eop.ut1_utc_s = sc_.num("env.ut1_utc_s");
    eop.xp_arcsec = sc_.num("env.polar_x_arcsec");
    eop.yp_arcsec = sc_.num("env.polar_y_arcsec");
    eop.node_s = sc_.num("env.orientation_node_s");
    eo_ = std::make_unique<EarthOrientation>(eop);
    field_ = &truth_field(field_degree_); // loads the model files (ConfigError when missing)

    // Models
    active_.clear();
    rngs_.clear();
    const auto seed = static_cast<uint64_t>(sc_.integer("sim.seed"));
    for (auto &m : all_models_)
        if (m->configure(sc_, craft_)) {
            active_.push_back(m.get());
            std::seed_seq ss{seed, static_cast<uint64_t>(std::hash<std::string>{}(m->name()))};
            rngs_.emplace_back(ss);
        }

    InitialAttitude ia;
    const double hra = sc_.num("attitude.h_ra_deg") * kDeg,
                 hdec = sc_.num("attitude.h_dec_deg") * kDeg;
    ia.h_dir_eci =
        Vec3(std::cos(hdec) * std::cos(hra), std::cos(hdec) * std::sin(hra), std::sin(hdec));
    ia.nutation_rad = sc_.num("attitude.nutation_deg") * kDeg;
    ia.phase_rad = sc_.num("attitude.phase_deg") * kDeg;
    ia.spin_radps = sc_.num("spacecraft.spin_rate_rpm") * 2.0 * kPi / 60.0;
    ia.spin_axis = spin_axis_;
    Attitude a0 = initial_attitude(craft_, R_body_principal_, principal_moments_, ia);
    const Vec3 tipoff = sc_.vec3("attitude.tipoff_rate_dps") * kDeg;
    if (tipoff.squaredNorm() > 0.0) // (only when given: the spin state stays bit for bit)
        a0.w_body_radps += tipoff;
    att_.init(craft_, a0, active_, sc_.num("attitude.rtol"));

    // Flight application
    uplinks_ = parse_uplinks(sc_, t0_us_);
    app_ = ts_app_find(sc_.str("fsw.app").c_str());
    if (!app_) {
        std::string names;
        for (size_t i = 0; ts_app_registry[i]; i++)
            names += std::string(i ? ", " : "") + ts_app_registry[i]->name;
        throw ConfigError("fsw.app: unknown application '" + sc_.str("fsw.app") +
                          "' (built in: " + names + ")");
    }
    judge_.configure(app_->name, sc_.free_entries("fsw"),
                     static_cast<int>(sc_.integer("env.flight_field_degree")),
                     sc_.num("env.flight_check_interval_s"));
}

void Simulation::make_env(double t_s, Env &e)
{
    e.t_s = t_s;
    e.t_us = t0_us_ + static_cast<ts_time_us_t>(std::llround(t_s * 1e6));
    orbit_.state(t_s, e.r_eci_km, e.v_eci_kmps);
    // truth environment (sim/truth.hpp): ERFA Earth orientation, Sun, Moon; GeographicLib IGRF
    e.A_ecef_eci = eo_->itrs_from_gcrs(e.t_us);
    e.sun_eci_km = sun_apparent_geo_km(e.t_us); // casts the shadow
    e.moon_eci_km = moon_retarded_km(e.t_us, e.r_eci_km);
    e.sun_eci_unit = sun_apparent_unit(e.t_us, e.r_eci_km, e.v_eci_kmps);
    e.illumination = illumination(e.r_eci_km, e.sun_eci_km);
    e.alt_km = e.r_eci_km.norm() - kReEarth;
    e.density_kgm3 = density_fixed_ > 0.0 ? density_fixed_ : density_kgm3(e.alt_km);
    e.b_eci_nT = field_model_ == FieldModel::Igrf
                     ? Vec3(e.A_ecef_eci.transpose() *
                            field_->itrs_nT(decimal_year_utc(e.t_us), e.A_ecef_eci * e.r_eci_km))
                     : field_model_eci_nT(field_model_, e.t_us, e.r_eci_km, field_degree_,
                                          e.A_ecef_eci);
}

void Simulation::write_truth_header(FILE *f)
{
    std::fprintf(f, "t_s,t_us,r_eci_x_km,r_eci_y_km,r_eci_z_km,v_eci_x_kmps,v_eci_y_kmps,"
                    "v_eci_z_kmps,q0,q1,q2,q3,w_x_radps,w_y_radps,w_z_radps,sun_eci_x,sun_eci_y,"
                    "sun_eci_z,illumination,b_eci_x_nT,b_eci_y_nT,b_eci_z_nT,b_body_x_nT,"
                    "b_body_y_nT,b_body_z_nT,alt_km,h_eci_x_Nms,h_eci_y_Nms,h_eci_z_Nms,"
                    "energy_J,spin_rate_rpm,nutation_deg,sun_aspect_deg");
    for (auto *m : active_)
        for (const auto &c : m->truth_columns())
            std::fprintf(f, ",%s", c.c_str());
    std::fprintf(f, "\n");
}

void Simulation::write_truth_row(FILE *f, const Env &e)
{
    const Attitude a = att_.att();
    const Mat3 A = a.A_body_eci();
    const Vec3 bb = A * e.b_eci_nT;
    const Vec3 h = att_.momentum_eci(craft_);
    // spin principal axis in inertial axes: nutation = its angle to H; sun aspect = to the Sun
    const Vec3 p_eci = A.transpose() * R_body_principal_.col(spin_axis_);
    const double nut = std::acos(std::min(1.0, std::fabs(p_eci.dot(h.normalized())))) / kDeg;
    const double saa = std::acos(std::clamp(p_eci.dot(e.sun_eci_unit), -1.0, 1.0)) / kDeg;
    const double spin = a.w_body_radps.dot(R_body_principal_.col(spin_axis_)) * 60.0 / (2 * kPi);
    std::fprintf(f,
                 "%.6f,%lld,%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.15f,%.15f,%.15f,%.15f,%.12g,%.12g,"
                 "%.12g,%.9f,%.9f,%.9f,%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.6f,%.12g,%.12g,%.12g,"
                 "%.12g,%.9f,%.9f,%.6f",
                 e.t_s, static_cast<long long>(e.t_us), e.r_eci_km.x(), e.r_eci_km.y(),
                 e.r_eci_km.z(), e.v_eci_kmps.x(), e.v_eci_kmps.y(), e.v_eci_kmps.z(),
                 a.q_body_eci[0], a.q_body_eci[1], a.q_body_eci[2], a.q_body_eci[3],
                 a.w_body_radps.x(), a.w_body_radps.y(), a.w_body_radps.z(), e.sun_eci_unit.x(),
                 e.sun_eci_unit.y(), e.sun_eci_unit.z(), e.illumination, e.b_eci_nT.x(),
                 e.b_eci_nT.y(), e.b_eci_nT.z(), bb.x(), bb.y(), bb.z(), e.alt_km, h.x(), h.y(),
                 h.z(), att_.kinetic_energy(craft_), spin, nut, saa);
    std::vector<double> vals;
    for (size_t i = 0; i < active_.size(); i++) {
        vals.clear();
        active_[i]->truth_values(att_.x().data() + att_.offsets()[i], vals);
        for (double v : vals)
            std::fprintf(f, ",%.12g", v);
    }
    std::fprintf(f, "\n");
}

void Simulation::run(const std::string &out_dir, bool progress)
{
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    std::vector<ts_app_param_t> params;
    auto free = sc_.free_entries("fsw");
    for (const auto &p : free)
        params.push_back({p.first.c_str(), p.second});
    FlightOptions fo = flight;
    fo.out_dir = out_dir;
    std::unique_ptr<Flight> fl = make_flight(fo, app_, t0_us_, params);
    const ts_time_us_t frame_us = fl->frame_us();
    const double dt = static_cast<double>(frame_us) * 1e-6;
    const double duration = sc_.num("sim.duration_s");
    const auto n_frames = static_cast<long long>(std::llround(duration / dt));
    const double out_iv = sc_.num("sim.output_interval_s");
    const long long out_every =
        out_iv > 0 ? std::max(1LL, static_cast<long long>(std::llround(out_iv / dt))) : 0;
    const bool sens_all = sc_.flag("sim.sensors_every_frame");

    FILE *ft = open_out(out_dir, "truth.csv"), *fs = open_out(out_dir, "sensors.csv"),
         *ff = open_out(out_dir, "fsw.csv");
    write_truth_header(ft);
    std::fprintf(fs, "%s\n", sensors_csv_header().c_str());

    ts_actuators_t act{};
    Env env;
    long long step_errors = 0;
    const long long fields_every = std::max(1L, flight.fields_every);
    size_t next_uplink = 0;
    const double w0 = wall_s(), c0 = cpu_s();
    double w_last = w0;
    bool fsw_header = false;
    for (long long k = 0; k <= n_frames; k++) {
        const double t = static_cast<double>(k) * dt;
        make_env(t, env);
        judge_.observe(env);
        const Attitude a = att_.att();
        ts_sensors_t *s = &fl->sensors();
        std::memset(s, 0, sizeof *s);
        for (size_t i = 0; i < active_.size(); i++) {
            SenseCtx c{env, a, craft_, act, rngs_[i]};
            active_[i]->sense(c, *s);
        }
        const bool out_row = out_every && (k % out_every == 0);
        if (out_row || sens_all)
            std::fprintf(fs, "%s\n", sensors_csv_row(env.t_us, *s).c_str());
        while (next_uplink < uplinks_.size() && uplinks_[next_uplink].send_s <= t + 1e-9) {
            const Uplink &u = uplinks_[next_uplink++];
            fl->send_tc(u.tc, u.timetag);
        }
        if (fl->step(env.t_us, out_row || k % fields_every == 0) != TS_OK)
            step_errors++;
        act = fl->actuators();
        const std::vector<ts_tm_field_t> &fields = fl->fields();
        ObserveCtx oc{env, a, *s, act, fields, fl->downlink_packets()};
        for (auto *m : active_)
            m->observe(oc);
        if (out_row) {
            write_truth_row(ft, env);
            if (!fsw_header)
                fsw_csv_header(ff, fields);
            fsw_header = true;
            fsw_csv_row(ff, env.t_us, fields, act);
        }
        if (k == n_frames)
            break;
        att_.step(env, craft_, act, t, dt);
        double *x = att_.x().data();
        Attitude a1 = att_.att();
        for (size_t i = 0; i < active_.size(); i++)
            active_[i]->post_step(env, a1, craft_, x + att_.offsets()[i]);
        if (progress) {
            double w = wall_s();
            if (w - w_last > 2.0) {
                std::fprintf(stderr, "\rtopspin-sim: %5.1f%%  t = %.0f / %.0f s  (%.0fx real time)",
                             100.0 * t / duration, t, duration, t / (w - w0));
                w_last = w;
            }
        }
    }
    const double wall = wall_s() - w0, cpu = cpu_s() - c0;
    if (progress && wall > 2.0)
        std::fprintf(stderr, "\n");
    std::fclose(ft);
    std::fclose(fs);
    std::fclose(ff);

    sum_.str("scenario", scenario_name);
    sum_.num("seed", static_cast<double>(sc_.integer("sim.seed")));
    sum_.str("fsw.app", app_->name);
    sum_.num("duration_s", duration);
    sum_.num("frames", static_cast<double>(n_frames));
    sum_.num("run_time_s", wall);
    sum_.num("cpu_time_s", cpu);
    // simulated time per CPU second of this process (one core; the machine is shared)
    sum_.num("sim.speed_x_realtime", cpu > 0 ? duration / cpu : 0.0);
    sum_.num("sim.speed_x_realtime_wall", wall > 0 ? duration / wall : 0.0);
    sum_.num("sim.attitude_steps", att_.steps());
    sum_.num("sim.orbit_steps", orbit_.steps());
    sum_.num("fsw.step_errors", static_cast<double>(step_errors));
    sum_.num("uplink.sent", static_cast<double>(next_uplink));
    fl->finish(sum_);
    judge_.summary(sum_);
    std::string models;
    for (auto *m : active_)
        models += std::string(models.empty() ? "" : " ") + m->name();
    sum_.str("sim.models", models);
    for (auto *m : active_)
        m->summary(sum_);
    FILE *fj = open_out(out_dir, "summary.json");
    std::fputs(sum_.json().c_str(), fj);
    std::fclose(fj);
}

} // namespace tsim
