// Magnetometer, gyros, star tracker: error sources as named in issue 3.
#include <algorithm>
#include <cmath>

#include "builtin/coils.hpp"
#include "builtin/mag_sensor.hpp"
#include "builtin/mounting.hpp"
#include "builtin/sampler.hpp"
#include "physics.hpp"

namespace tsim
{
namespace
{

// Three-axis fluxgate: b = Q(sat(S M b_true + bias + C m_coils + noise)) (builtin/mag_sensor.hpp)
class Magnetometer : public SimModel
{
  public:
    const char *name() const override
    {
        return "mag";
    }
    int order() const override
    {
        return 100;
    }
    void declare(Scenario &sc) override
    {
        sc.declare("mag.enabled", KeyType::Bool, "0", "three-axis fluxgate magnetometer");
        sc.declare("mag.rate_hz", KeyType::Num, "2", "sample rate (SCD: 2 Hz)", Range::gt(0, 1000));
        sc.declare("mag.bias_nT", KeyType::Vec, "0 0 0", "constant bias per axis",
                   Range::in(-1e6, 1e6), 3);
        sc.declare("mag.bias_step_nT", KeyType::Vec, "0 0 0",
                   "1-sigma of a bias offset per axis redrawn every mag.bias_step_s (SCD1's z bias "
                   "varied pass to pass: Lopes et al., digest seed002 s6 problem 10)",
                   Range::in(0, 1e6), 3);
        sc.declare("mag.bias_step_s", KeyType::Num, "6000",
                   "hold time of each drawn bias offset (one pass ~ one orbit)",
                   Range::in(1, 3.2e8));
        sc.declare("mag.noise_nT", KeyType::Num, "5", "1-sigma white noise per axis",
                   Range::in(0, 1e5));
        sc.declare("mag.lsb_nT", KeyType::Num, "4", "quantisation step (0: none)",
                   Range::in(0, 1e4));
        sc.declare("mag.range_nT", KeyType::Num, "65000", "saturation per axis", Range::gt(0, 1e7));
        sc.declare("mag.scale", KeyType::Vec, "1 1 1", "scale factor per axis", Range::in(-10, 10),
                   3);
        sc.declare("mag.misalignment_deg", KeyType::Vec, "0 0 0",
                   "small rotation of the sensor axes from body axes (rotation vector)",
                   Range::in(-180, 180), 3);
        sc.declare("mag.coil_coupling_nT_per_Am2", KeyType::Vec, "0 0 0 0 0 0 0 0 0 0 0 0",
                   "field at the sensor per A m^2 of each coil: 3 numbers (sensor axes) per coil",
                   12);
        sc.declare("mag.fail_time_s", KeyType::Num, "-1",
                   "fault: magnetometer fails at (< 0: never)", Range::in(-1, 3.2e8));
        sc.declare("mag.fail_mode", KeyType::Str, "dead",
                   "dead (no valid sample) or stuck (last value)");
    }
    bool configure(const Scenario &sc, Spacecraft &) override
    {
        clk_.interval_s = 1.0 / sc.num("mag.rate_hz");
        m_.bias = sc.vec3("mag.bias_nT");
        bias0_ = m_.bias;
        bias_step_ = sc.vec3("mag.bias_step_nT");
        bias_step_s_ = sc.num("mag.bias_step_s");
        m_.noise_nT = sc.num("mag.noise_nT");
        m_.lsb_nT = sc.num("mag.lsb_nT");
        m_.range_nT = sc.num("mag.range_nT");
        m_.scale = sc.vec3("mag.scale");
        m_.M = axes_rotation(sc.vec3("mag.misalignment_deg") * kDeg);
        auto cc = sc.vec("mag.coil_coupling_nT_per_Am2");
        for (int i = 0; i < TS_MAX_COILS; i++)
            m_.coupling.col(i) = Vec3(cc[3 * i], cc[3 * i + 1], cc[3 * i + 2]);
        m_.coils.configure(sc);
        fail_t_ = sc.num("mag.fail_time_s");
        stuck_ = sc.str("mag.fail_mode") == "stuck";
        if (!stuck_ && sc.str("mag.fail_mode") != "dead")
            throw sc.error("mag.fail_mode", "must be dead or stuck");
        return sc.flag("mag.enabled");
    }
    void sense(const SenseCtx &c, ts_sensors_t &s) override
    {
        if (!clk_.due(c.env.t_s))
            return;
        const bool failed = fail_t_ >= 0.0 && c.env.t_s >= fail_t_;
        if (failed && !stuck_)
            return;
        if (failed) {
            s.mag = last_;
            s.mag.t_us = c.env.t_us;
            return;
        }
        redraw_bias(c);
        const Vec3 b_true = c.att.A_body_eci() * c.env.b_eci_nT;
        const Vec3 b = m_.measure(b_true, c.act, c.rng);
        s.mag.valid = true;
        s.mag.t_us = c.env.t_us;
        for (int i = 0; i < 3; i++)
            s.mag.b_body_nT[i] = b[i];
        last_ = s.mag;
        err2_ += (b - b_true).squaredNorm();
        n_++;
    }
    void summary(Summary &o) const override
    {
        o.num("mag.samples", static_cast<double>(n_));
        o.sampled("mag.err_rms_nT", std::sqrt(err2_ / static_cast<double>(n_)), n_, "mag.samples");
    }

  private:
    // piecewise-constant bias offset: drawn (only when a sigma is set, so other runs keep their
    // random stream) at the first sample and then every bias_step_s_
    void redraw_bias(const SenseCtx &c)
    {
        constexpr double kEps = 1e-6; // s: sample times are sums of 1/rate steps
        if (bias_step_.isZero() || c.env.t_s < next_draw_s_ - kEps)
            return;
        for (int i = 0; i < 3; i++)
            m_.bias[i] = bias0_[i] + bias_step_[i] * gauss(c.rng, 1.0);
        // boundaries on a fixed grid from the first sample: k * bias_step_s_
        next_draw_s_ = next_draw_s_ < -1e299 ? c.env.t_s : next_draw_s_;
        while (next_draw_s_ <= c.env.t_s + kEps)
            next_draw_s_ += bias_step_s_;
    }
    Sampler clk_;
    MagSensor m_;
    Vec3 bias0_ = Vec3::Zero(), bias_step_ = Vec3::Zero();
    double bias_step_s_ = 6000, next_draw_s_ = -1e300;
    double err2_ = 0, fail_t_ = -1;
    bool stuck_ = false;
    decltype(ts_sensors_t::mag) last_{};
    long long n_ = 0;
};

// Single-axis rate gyros: rate = (1 + scale) a.w + bias(t) + white noise; the bias random-walks;
// one gyro can fail at a given time (stuck at its last output, zero, or flagged invalid).
class Gyros : public SimModel
{
  public:
    const char *name() const override
    {
        return "gyro";
    }
    int order() const override
    {
        return 100;
    }
    void declare(Scenario &sc) override
    {
        sc.declare("gyro.n", KeyType::Int, "0", "number of single-axis gyros (0..4)",
                   Range::in(0, TS_MAX_GYROS));
        sc.declare("gyro.axes", KeyType::Vec, "1 0 0 0 1 0 0 0 1 0.57735 0.57735 0.57735",
                   "sensitive axis of each gyro, body, 3 numbers per gyro");
        sc.declare("gyro.rate_hz", KeyType::Num, "10", "sample rate", Range::gt(0, 1000));
        sc.declare("gyro.bias_radps", KeyType::Vec, "0 0 0 0", "initial bias per gyro",
                   Range::in(-10, 10), 4);
        sc.declare("gyro.arw_rad_per_sqrts", KeyType::Num, "1e-5", "angle random walk",
                   Range::in(0, 1));
        sc.declare("gyro.rrw_radps_per_sqrts", KeyType::Num, "1e-8", "bias random walk",
                   Range::in(0, 1));
        sc.declare("gyro.scale_ppm", KeyType::Vec, "0 0 0 0", "scale-factor error per gyro",
                   Range::in(-1e6, 1e6), 4);
        sc.declare("gyro.fail_index", KeyType::Int, "-1", "gyro that fails (-1: none)",
                   Range::in(-1, TS_MAX_GYROS - 1));
        sc.declare("gyro.fail_time_s", KeyType::Num, "0", "failure time", Range::in(0, 3.2e8));
        sc.declare("gyro.fail_mode", KeyType::Str, "stuck", "stuck, zero or invalid");
    }
    bool configure(const Scenario &sc, Spacecraft &) override
    {
        n_ = static_cast<int>(sc.integer("gyro.n"));
        if (n_ < 0 || n_ > TS_MAX_GYROS)
            throw ConfigError("gyro.n: must be 0..4");
        auto ax = sc.vec("gyro.axes");
        if (static_cast<int>(ax.size()) < 3 * n_)
            throw ConfigError("gyro.axes: need 3 numbers per gyro");
        auto b = sc.vec("gyro.bias_radps"), sf = sc.vec("gyro.scale_ppm");
        for (int i = 0; i < n_; i++) {
            axis_[i] = Vec3(ax[3 * i], ax[3 * i + 1], ax[3 * i + 2]).normalized();
            bias_[i] = b[i];
            scale_[i] = sf[i] * 1e-6;
        }
        clk_.interval_s = 1.0 / sc.num("gyro.rate_hz");
        arw_ = sc.num("gyro.arw_rad_per_sqrts");
        rrw_ = sc.num("gyro.rrw_radps_per_sqrts");
        fail_ = static_cast<int>(sc.integer("gyro.fail_index"));
        if (fail_ >= n_)
            throw sc.error("gyro.fail_index",
                           "must be -1 or < gyro.n = " + std::to_string(n_) + " (the gyro count)");
        fail_t_ = sc.num("gyro.fail_time_s");
        mode_ = sc.str("gyro.fail_mode");
        if (mode_ != "stuck" && mode_ != "zero" && mode_ != "invalid")
            throw ConfigError("gyro.fail_mode: must be stuck, zero or invalid");
        return n_ > 0;
    }
    void sense(const SenseCtx &c, ts_sensors_t &s) override
    {
        if (!clk_.due(c.env.t_s))
            return;
        const double dt = clk_.interval_s;
        s.gyro.n = static_cast<uint8_t>(n_);
        s.gyro.t_us = c.env.t_us;
        for (int i = 0; i < n_; i++) {
            bias_[i] += gauss(c.rng, rrw_ * std::sqrt(dt));
            double r = (1.0 + scale_[i]) * axis_[i].dot(c.att.w_body_radps) + bias_[i] +
                       gauss(c.rng, arw_ / std::sqrt(dt));
            bool valid = true;
            if (i == fail_ && c.env.t_s >= fail_t_) {
                if (mode_ == "stuck")
                    r = last_[i];
                else if (mode_ == "zero")
                    r = 0.0;
                else
                    valid = false;
            }
            last_[i] = r;
            s.gyro.valid[i] = valid;
            s.gyro.rate_radps[i] = r;
        }
    }

  private:
    Sampler clk_;
    int n_ = 0, fail_ = -1;
    Vec3 axis_[TS_MAX_GYROS];
    double bias_[TS_MAX_GYROS] = {}, scale_[TS_MAX_GYROS] = {}, last_[TS_MAX_GYROS] = {};
    double arw_ = 0, rrw_ = 0, fail_t_ = 0;
    std::string mode_ = "stuck";
};

// Star tracker: q_meas = q_true (x) dq(noise), blocked when the boresight is within the Earth
// exclusion angle of the Earth limb or within the Sun exclusion angle of the Sun.
class StarTracker : public SimModel
{
  public:
    const char *name() const override
    {
        return "star";
    }
    int order() const override
    {
        return 100;
    }
    void declare(Scenario &sc) override
    {
        sc.declare("star.enabled", KeyType::Bool, "0", "star tracker");
        sc.declare("star.rate_hz", KeyType::Num, "1", "output rate", Range::gt(0, 1000));
        sc.declare("star.boresight", KeyType::Vec, "0 0 -1", "boresight, body axes", 3);
        sc.declare("star.noise_arcsec", KeyType::Num, "10", "1-sigma cross-boresight noise",
                   Range::in(0, 3.6e5));
        sc.declare("star.roll_noise_arcsec", KeyType::Num, "60", "1-sigma noise about boresight",
                   Range::in(0, 3.6e5));
        sc.declare("star.earth_exclusion_deg", KeyType::Num, "20", "min angle boresight to limb",
                   Range::in(0, 180));
        sc.declare("star.sun_exclusion_deg", KeyType::Num, "30", "min angle boresight to Sun",
                   Range::in(0, 180));
        sc.declare("star.max_rate_degps", KeyType::Num, "2", "no solution above this body rate",
                   Range::in(0, 3600));
    }
    bool configure(const Scenario &sc, Spacecraft &) override
    {
        clk_.interval_s = 1.0 / sc.num("star.rate_hz");
        bore_ = sc.vec3("star.boresight").normalized();
        noise_ = sc.num("star.noise_arcsec") * kDeg / 3600;
        roll_ = sc.num("star.roll_noise_arcsec") * kDeg / 3600;
        earth_ = sc.num("star.earth_exclusion_deg") * kDeg;
        sun_ = sc.num("star.sun_exclusion_deg") * kDeg;
        max_rate_ = sc.num("star.max_rate_degps") * kDeg;
        return sc.flag("star.enabled");
    }
    void sense(const SenseCtx &c, ts_sensors_t &s) override
    {
        if (!clk_.due(c.env.t_s))
            return;
        const Mat3 A = c.att.A_body_eci();
        const Vec3 b_eci = A.transpose() * bore_;
        const Vec3 nadir = -c.env.r_eci_km.normalized();
        const double limb = std::asin(std::min(1.0, kReEarth / c.env.r_eci_km.norm()));
        const double to_earth = std::acos(std::clamp(b_eci.dot(nadir), -1.0, 1.0)) - limb;
        const double to_sun = std::acos(std::clamp(b_eci.dot(c.env.sun_eci_unit), -1.0, 1.0));
        if (to_earth < earth_ || (to_sun < sun_ && c.env.illumination > 0) ||
            c.att.w_body_radps.norm() > max_rate_) {
            blocked_++;
            return;
        }
        // noise rotation in body axes: cross-boresight noise_, about the boresight roll_
        Vec3 u = bore_.unitOrthogonal(), v = bore_.cross(u);
        Vec3 rv = gauss(c.rng, noise_) * u + gauss(c.rng, noise_) * v + gauss(c.rng, roll_) * bore_;
        const double ang = rv.norm();
        Vec4 dq(1, 0, 0, 0);
        if (ang > 0) {
            dq[0] = std::cos(0.5 * ang);
            dq.tail<3>() = std::sin(0.5 * ang) * rv / ang;
        }
        Vec4 q = quat_mul(c.att.q_body_eci, dq);
        q.normalize();
        s.star.valid = true;
        s.star.t_us = c.env.t_us;
        for (int i = 0; i < 4; i++)
            s.star.q_body_eci[i] = q[i];
        n_++;
    }
    void summary(Summary &o) const override
    {
        o.num("star.samples", static_cast<double>(n_));
        o.num("star.blocked", static_cast<double>(blocked_));
    }

  private:
    Sampler clk_;
    Vec3 bore_ = -Vec3::UnitZ();
    double noise_ = 0, roll_ = 0, earth_ = 0, sun_ = 0, max_rate_ = 1;
    long long n_ = 0, blocked_ = 0;
};

} // namespace

TSIM_REGISTER_MODEL(Magnetometer);
TSIM_REGISTER_MODEL(Gyros);
TSIM_REGISTER_MODEL(StarTracker);

} // namespace tsim
