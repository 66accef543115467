// INTERBALL TS estimator (issue 6): sensors (two-axis sun sensor with K1/K2 codes, three-axis
// magnetometer), the onboard reference block (Sun, field model of lower degree, position) and
// the metrics against truth: the phase of the ecliptic pole at each TS pulse, the spin rate,
// the L direction, lock time and the drift over a forced sun-sensor outage (shadow test).
#include <cmath>
#include <deque>

#include "builtin/mag_sensor.hpp"
#include "builtin/mounting.hpp"
#include "builtin/shadow.hpp"
#include "builtin/sun2_codes.hpp"
#include "core.hpp"
#include "physics.hpp"

extern "C" {
#include "topspin/pus.h"
}

namespace {
using tsim::KeyType;
using tsim::Mat3;
using tsim::Vec3;

constexpr double kArcmin = tsim::kDeg / 60.0;

double wrap_pi(double a)
{
    a = std::fmod(a, 2.0 * tsim::kPi);
    if (a > tsim::kPi)
        a -= 2.0 * tsim::kPi;
    else if (a <= -tsim::kPi)
        a += 2.0 * tsim::kPi;
    return a;
}

struct Stat {
    double sum2 = 0.0, max = 0.0;
    long n = 0;
    void add(double v)
    {
        sum2 += v * v;
        max = std::fmax(max, std::fabs(v));
        n++;
    }
    // no samples: NaN, written as null in summary.json (never 0, which reads as perfect)
    double rms() const { return n ? std::sqrt(sum2 / static_cast<double>(n)) : std::nan(""); }
    double maxv() const { return n ? max : std::nan(""); }
};

class InterballModel : public tsim::SimModel {
public:
    const char *name() const override { return "tos"; }
    int order() const override { return 150; } // after built-in sensors (100)

    void declare(tsim::Scenario &sc) override
    {
        sc.declare("tos.enabled", KeyType::Bool, "0", "INTERBALL TS sensors, reference, metrics");
        sc.declare("tos.sensors", KeyType::Bool, "1",
                   "this model's sun sensor and magnetometer (0: another model fills them)");
        declare_if(sc, "sensors.mag_noise_nT", "1", "magnetometer noise, nT (1 sigma per axis)");
        declare_if(sc, "sensors.sun_noise_deg", "0.005", "sun sensor noise, deg (1 sigma per axis)");
        declare_if(sc, "sensors.sun_lsb_arcmin", "0.5", "sun sensor code LSB, arcmin (paper 0.5)");
        sc.declare("tos.sun_fov_deg", KeyType::Num, "30", "sun sensor field of view about +X", tsim::Range::gt(0, 90));
        sc.declare("tos.sun_step_s", KeyType::Num, "0.2", "sun sensor sample step (>= 0.2 s)", tsim::Range::in(0.2, 3600));
        sc.declare("tos.sun_theta_arcmin", KeyType::Num, "-2048", "code offset theta (paper)");
        sc.declare("tos.sun_psi_arcmin", KeyType::Num, "-2048", "code offset psi (paper)");
        sc.declare("tos.sun_position_m", KeyType::Vec, "0 0 0",
                   "sun sensor position, body axes, m (line of sight for shadow.* parts)", 3);
        sc.declare("tos.mag_bias_nT", KeyType::Vec, "0 0 0", "magnetometer bias, body, nT",
                   tsim::Range::in(-1e6, 1e6), 3);
        sc.declare("tos.mag_scale", KeyType::Vec, "1 1 1", "magnetometer scale factor per axis",
                   tsim::Range::in(-10, 10), 3);
        sc.declare("tos.mag_misalignment_deg", KeyType::Vec, "0 0 0",
                   "magnetometer axes rotation from body axes (rotation vector)",
                   tsim::Range::in(-180, 180), 3);
        sc.declare("tos.mag_lsb_nT", KeyType::Num, "0", "magnetometer quantisation (0: none)",
                   tsim::Range::in(0, 1e4));
        sc.declare("tos.ref_field_degree", KeyType::Int, "8",
                   "field model degree of the reference block (with tos.ref_models)", tsim::Range::in(1, 13));
        sc.declare("tos.ref_position", KeyType::Bool, "1",
                   "reference block carries the truth position (0: the flight's onboard orbit, "
                   "from [fsw] orbit.r0_*/v0_*, gives it)");
        sc.declare("tos.ref_models", KeyType::Bool, "0",
                   "reference block carries Sun and field (1) or only the position (0: the "
                   "flight computes them with its own Sun series and IGRF)");
        sc.declare("tos.blackout_start_s", KeyType::Num, "-1",
                   "forced sun-sensor outage start (shadow test), s; < 0: none", tsim::Range::in(-1, 3.2e8));
        sc.declare("tos.blackout_s", KeyType::Num, "3600", "forced outage length, s", tsim::Range::in(0, 3.2e8));
        sc.declare("tos.eclipse_threshold", KeyType::Num, "0.5", "sun sensor dark below", tsim::Range::in(0, 1));
        sc.declare("tos.l0_alt_min_km", KeyType::Num, "7000",
                   "L_m error is scored at window ends above this altitude", tsim::Range::in(0, 1e6));
    }

    bool configure(const tsim::Scenario &sc, tsim::Spacecraft &craft) override
    {
        if (!sc.flag("tos.enabled"))
            return false;
        own_sensors_ = sc.flag("tos.sensors");
        mag_sigma_ = sc.num("sensors.mag_noise_nT");
        sun_sigma_ = sc.num("sensors.sun_noise_deg") * tsim::kDeg;
        lsb_ = sc.num("sensors.sun_lsb_arcmin");
        fov_ = sc.num("tos.sun_fov_deg") * tsim::kDeg;
        sun_step_ = sc.num("tos.sun_step_s");
        theta_ = sc.num("tos.sun_theta_arcmin");
        psi_ = sc.num("tos.sun_psi_arcmin");
        mag_.bias = sc.vec3("tos.mag_bias_nT");
        mag_.noise_nT = mag_sigma_;
        mag_.scale = sc.vec3("tos.mag_scale");
        mag_.M = tsim::axes_rotation(sc.vec3("tos.mag_misalignment_deg") * tsim::kDeg);
        mag_.lsb_nT = sc.num("tos.mag_lsb_nT");
        if (mag_.lsb_nT < 0)
            throw tsim::ConfigError("tos.mag_lsb_nT: must be >= 0");
        ref_degree_ = static_cast<int>(sc.integer("tos.ref_field_degree"));
        ref_models_ = sc.flag("tos.ref_models");
        ref_position_ = sc.flag("tos.ref_position");
        bo_start_ = sc.num("tos.blackout_start_s");
        bo_len_ = sc.num("tos.blackout_s");
        dark_ = sc.num("tos.eclipse_threshold");
        l_alt_ = sc.num("tos.l0_alt_min_km");
        sun_pos_ = sc.vec3("tos.sun_position_m");
        parts_.configure(sc);
        parts_.check_sensor(sun_pos_, "tos.sun_position_m");
        if (lsb_ <= 0.0 || sun_step_ < 0.2 || ref_degree_ < 1 || ref_degree_ > 13 ||
            mag_sigma_ < 0.0 || sun_sigma_ < 0.0)
            throw tsim::ConfigError("tos: bad sensor settings (lsb > 0, step >= 0.2 s, degree 1..13)");
        inertia_ = craft.inertia_body;
        const double eps = 84381.448 / 3600.0 * tsim::kDeg; // J2000 obliquity (IAU 1976)
        pole_ = Vec3(0.0, -std::sin(eps), std::cos(eps));
        return true;
    }

    void sense(const tsim::SenseCtx &c, ts_sensors_t &s) override
    {
        const Mat3 A = c.att.A_body_eci();
        if (own_sensors_) {
            sense_sun(c, A, s);
            s.mag.valid = true;
            s.mag.t_us = c.env.t_us;
            const Vec3 b = mag_.measure(A * c.env.b_eci_nT, c.act, c.rng);
            for (int i = 0; i < 3; i++)
                s.mag.b_body_nT[i] = b[i];
        }
        // reference block: the position (the onboard orbit's stand-in); Sun and field only with
        // tos.ref_models (what a replay of another simulator's truth would supply)
        s.ref.pos_valid = ref_position_;
        for (int i = 0; i < 3 && ref_position_; i++)
            s.ref.r_eci_km[i] = c.env.r_eci_km[i];
        if (!ref_models_)
            return;
        s.ref.sun_valid = s.ref.field_valid = true;
        const Vec3 bref = tsim::field_eci_nT(c.env.t_us, c.env.r_eci_km, ref_degree_,
                                             c.env.A_ecef_eci);
        for (int i = 0; i < 3; i++) {
            s.ref.sun_eci[i] = c.env.sun_eci_unit[i];
            s.ref.b_eci_nT[i] = bref[i];
        }
    }

    void observe(const tsim::ObserveCtx &c) override
    {
        const double t = c.env.t_s;
        const Vec3 nb = c.att.A_body_eci() * pole_;
        const double g = std::atan2(nb.z(), nb.y());
        if (!have_g_) {
            g_unw_ = g;
            have_g_ = true;
        } else {
            double dg = wrap_pi(g - g_last_);
            rate_inst_ = -dg / (t - t_last_);
            g_unw_ += dg;
        }
        g_last_ = g;
        t_last_ = t;
        track_truth_rate(t);
        score_orbit(c);
        score_pulse(c, t, g);
        score_rate_and_l(c, t);
    }

    std::vector<std::string> truth_columns() const override
    {
        return {"tos.gamma_true_rad", "tos.last_pulse_t_s", "tos.last_pulse_err_deg"};
    }
    void truth_values(const double *, std::vector<double> &v) const override
    {
        v = {g_last_, last_pulse_t_, last_pulse_err_deg_};
    }

    void summary(tsim::Summary &out) const override
    {
        out.sampled("tos.phase_err_rms_deg", phase_.rms(), phase_.n, "tos.pulses_scored");
        out.sampled("tos.phase_err_max_deg", phase_.maxv(), phase_.n, "tos.pulses_scored");
        out.sampled("tos.omega_rel_err", omega_.rms(), omega_.n, "tos.omega_scored");
        out.sampled("tos.L_err_deg", lerr_.rms(), lerr_.n, "tos.L_scored");
        out.sampled("tos.L_err_max_deg", lerr_.maxv(), lerr_.n, "tos.L_scored");
        out.num("tos.locked", lock_time_ >= 0.0 ? 1.0 : 0.0);
        out.num("tos.lock_time_s", lock_time_ >= 0.0 ? lock_time_ : std::nan("")); // null: never
        if (bo_start_ >= 0.0)
            out.sampled("tos.shadow_drift_deg", shadow_.maxv(), shadow_.n, "tos.shadow_scored");
        out.num("tos.pulses_doubled", static_cast<double>(doubled_));
        out.num("tos.orbit_err_max_km", orbit_err_max_km_ >= 0.0 ? orbit_err_max_km_ : std::nan(""));
        if (!parts_.empty())
            out.num("tos.sun_samples_shadowed", static_cast<double>(n_sun_shadowed_));
    }

private:
    // the flight's onboard orbit (telemetry orbit.*) against the truth position
    void score_orbit(const tsim::ObserveCtx &c)
    {
        const double *v = c.fsw_value("orbit.valid"), *x = c.fsw_value("orbit.r_x_km"),
                     *y = c.fsw_value("orbit.r_y_km"), *z = c.fsw_value("orbit.r_z_km");
        if (!v || !x || !y || !z || *v == 0.0)
            return;
        const double e = (Vec3(*x, *y, *z) - c.env.r_eci_km).norm();
        orbit_err_max_km_ = std::max(orbit_err_max_km_, e);
    }

    static void declare_if(tsim::Scenario &sc, const char *k, const char *def, const char *doc)
    {
        if (!sc.has(k))
            sc.declare(k, KeyType::Num, def, doc, tsim::Range::in(0, 1e5));
    }

    bool blackout(double t) const { return bo_start_ >= 0.0 && t >= bo_start_ && t < bo_start_ + bo_len_; }

    // Sun sensor: truth direction, noise, paper's K1/K2 code quantisation, FOV, eclipse.
    void sense_sun(const tsim::SenseCtx &c, const Mat3 &A, ts_sensors_t &s)
    {
        const long k = std::lround(c.env.t_s / 0.1);
        const long every = std::max(1L, std::lround(sun_step_ / 0.1));
        Vec3 sb = A * c.env.sun_eci_unit;
        if (k % every != 0 || c.env.illumination < dark_ || blackout(c.env.t_s) ||
            std::acos(std::fmin(1.0, sb.x())) > fov_)
            return;
        if (parts_.blocked(sun_pos_, sb)) { // shadowed by a spacecraft part: no output
            n_sun_shadowed_++;
            return;
        }
        // the built-in sensor's equations (builtin/sun2_codes.hpp) with this model's keys
        double d1 = 0, d2 = 0;
        tsim::sun2_angles(sb, d1, d2);
        d1 += tsim::gauss(c.rng, sun_sigma_);
        d2 += tsim::gauss(c.rng, sun_sigma_);
        Vec3 sq;
        if (!tsim::sun2_encode(d1 / kArcmin, d2 / kArcmin, theta_, psi_, lsb_, s.sun2.k1,
                               s.sun2.k2, sq))
            return;
        s.sun2.valid = true;
        s.sun2.t_us = c.env.t_us;
        for (int i = 0; i < 3; i++)
            s.sun2.s_body[i] = sq[i];
        s.sun2.alpha_rad = std::atan2(sq.y(), sq.x());
        s.sun2.beta_rad = std::atan2(sq.z(), sq.x());
    }

    // Truth spin-phase rate: slope of the unwrapped pole phase over the last 600 s.
    void track_truth_rate(double t)
    {
        if (hist_.empty() || t - hist_.back().first >= 10.0 - 1e-9)
            hist_.emplace_back(t, g_unw_);
        while (hist_.size() > 1 && t - hist_.front().first > 600.0 + 1e-9)
            hist_.pop_front();
        if (t - hist_.front().first > 590.0)
            omega_true_ = -(g_unw_ - hist_.front().second) / (t - hist_.front().first);
    }

    // A TS pulse at pulse_us (during the last frame), armed while the estimator was locked or not.
    void score_fired(const tsim::ObserveCtx &c, double t, double g, ts_time_us_t pulse_us, bool locked)
    {
        const double tp = t - static_cast<double>(c.env.t_us - pulse_us) * 1e-6;
        const double err = wrap_pi(g + rate_inst_ * (t - tp)) / tsim::kDeg;
        if (have_last_pulse_ && tp - last_pulse_t_ < 0.5 * 2.0 * tsim::kPi / std::fmax(rate_inst_, 1e-3))
            doubled_++;
        have_last_pulse_ = true;
        last_pulse_t_ = tp;
        last_pulse_err_deg_ = err;
        if (blackout(tp)) {
            if (tp >= bo_start_ + bo_len_ - 600.0)
                shadow_.add(err);
        } else if (locked) {
            phase_.add(err);
        }
    }

    // --score-from downlink: the TS instants ground decodes from the pulse events (ST[05,1]
    // tos_pulse, docs/ground.md); else the pulse command the flight gave the platform timer.
    void score_pulse(const tsim::ObserveCtx &c, double t, double g)
    {
        const double *locked = c.fsw_value("tos.locked");
        if (c.downlink) {
            for (const std::vector<uint8_t> &p : *c.downlink) {
                ts_pus_tm_info_t in;
                if (ts_pus_tm_decode(p.data(), p.size(), &in) == TS_OK && in.def &&
                    in.def->type == TS_TM_TOS && in.def->subtype == 2u)
                    score_fired(c, t, g, ts_pus_cuc_get(in.data), in.data[TS_PUS_CUC_BYTES + 4] != 0u);
            }
        } else if (pending_ && static_cast<double>(c.env.t_us - pulse_us_) >= 0.0) {
            // the platform timer fired at pulse_us_ during the last frame
            score_fired(c, t, g, pulse_us_, pending_locked_);
            pending_ = false;
        }
        if (!c.downlink && c.act.ts_pulse_armed) {
            pending_ = true;
            pulse_us_ = c.act.ts_pulse_t_us;
            pending_locked_ = locked && *locked > 0.5;
        }
        if (locked && *locked > 0.5 && lock_time_ < 0.0)
            lock_time_ = t;
    }

    void score_rate_and_l(const tsim::ObserveCtx &c, double t)
    {
        const double *locked = c.fsw_value("tos.locked"), *w = c.fsw_value("tos.omega1_radps");
        if (locked && *locked > 0.5 && w && omega_true_ > 0.0 && t - t_omega_ >= 10.0) {
            omega_.add((*w - omega_true_) / omega_true_);
            t_omega_ = t;
        }
        const double *done = c.fsw_value("tos.l_fresh"), *fit = c.fsw_value("tos.l_fit_valid");
        const double *lx = c.fsw_value("tos.l_body_x"), *ly = c.fsw_value("tos.l_body_y"),
                     *lz = c.fsw_value("tos.l_body_z");
        if (done && *done > 0.5 && fit && *fit > 0.5 && lx && ly && lz && c.env.alt_km >= l_alt_) {
            const Vec3 l_true = (inertia_ * c.att.w_body_radps).normalized();
            const Vec3 l_est(*lx, *ly, *lz);
            if (l_est.norm() > 0.5)
                lerr_.add(std::atan2(l_true.cross(l_est).norm(), l_true.dot(l_est)) / tsim::kDeg);
        }
    }

    bool own_sensors_ = true, ref_models_ = false, ref_position_ = true;
    double orbit_err_max_km_ = -1.0; // onboard orbit vs truth position (-1: no onboard orbit)
    double mag_sigma_ = 1.0, sun_sigma_ = 0.0, lsb_ = 0.5, fov_ = 0.5, sun_step_ = 0.2;
    double theta_ = -2048.0, psi_ = -2048.0, bo_start_ = -1.0, bo_len_ = 3600.0, dark_ = 0.5;
    double l_alt_ = 7000.0;
    tsim::Shadow parts_; // shadow.* parts in the sun sensor's line of sight
    Vec3 sun_pos_ = Vec3::Zero();
    long n_sun_shadowed_ = 0;
    tsim::MagSensor mag_; // the built-in magnetometer's error model, from the tos.* keys
    Vec3 pole_ = Vec3::UnitZ();
    Mat3 inertia_ = Mat3::Identity();
    int ref_degree_ = 8;
    // truth tracking
    bool have_g_ = false;
    double g_last_ = 0.0, g_unw_ = 0.0, t_last_ = 0.0, rate_inst_ = 0.0, omega_true_ = 0.0;
    std::deque<std::pair<double, double>> hist_;
    // pulses
    bool pending_ = false, pending_locked_ = false, have_last_pulse_ = false;
    ts_time_us_t pulse_us_ = 0;
    double last_pulse_t_ = 0.0, last_pulse_err_deg_ = 0.0, lock_time_ = -1.0, t_omega_ = -1e9;
    long doubled_ = 0;
    Stat phase_, omega_, lerr_, shadow_;
};

TSIM_REGISTER_MODEL(InterballModel);
} // namespace
