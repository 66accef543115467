// Sun sensors.
// sun2: INTERBALL two-axis sun sensor. The raw codes K1, K2 (0.5 arcmin LSB) give
//   S_x = cos d1 cos d2, S_y = (sqrt2/2)(-sin d2 + sin d1 cos d2), S_z = (sqrt2/2)(-sin d2 - sin d1
//   cos d2) d1 = 0.5 (K1 + 0.5 K2) + theta, d2 = 0.5 K2 + psi   (arcmin; seed002 digest s1(f))
// and alpha = atan2(S_y, S_x), beta = atan2(S_z, S_x). The model inverts these for the true
// Sun direction (plus noise), rounds the codes, and reports the quantised alpha, beta, S.
// dss: SCD one-axis digital sun sensor: a meridian (slit) plane containing the spin axis; at each
// crossing of the Sun through it, the crossing time and the Sun aspect angle (angle from the spin
// axis, 1 deg LSB); an extra bit toggles every 16th crossing (Lopes; seed002 digest s6).
// Both: a sample (sun2) or crossing (dss) whose line of sight to the Sun, from the sensor's
// position in body axes, is blocked by a shadow.* part (builtin/shadow.hpp, libccd) gives no
// output and is counted in *.samples_shadowed / *.crossings_shadowed.
#include <algorithm>
#include <cmath>

#include "builtin/mounting.hpp"
#include "builtin/sampler.hpp"
#include "builtin/shadow.hpp"
#include "builtin/sun2_codes.hpp"
#include "physics.hpp"

namespace tsim
{
namespace
{

constexpr double kArcmin = kPi / (180.0 * 60.0);

class Sun2 : public SimModel
{
  public:
    const char *name() const override
    {
        return "sun2";
    }
    int order() const override
    {
        return 100;
    }
    void declare(Scenario &sc) override
    {
        sc.declare("sun2.enabled", KeyType::Bool, "0", "INTERBALL two-axis sun sensor");
        sc.declare("sun2.interval_s", KeyType::Num, "0.2", "sample interval (>= 0.2 s)",
                   Range::in(0.2, 3600));
        sc.declare("sun2.fov_deg", KeyType::Num, "60", "half-cone field of view about body +X",
                   Range::gt(0, 90));
        sc.declare("sun2.theta_arcmin", KeyType::Num, "-16384", "constant theta of d1");
        sc.declare("sun2.psi_arcmin", KeyType::Num, "-16384", "constant psi of d2");
        sc.declare("sun2.noise_arcmin", KeyType::Num, "0.3", "1-sigma noise on d1 and d2",
                   Range::in(0, 600));
        sc.declare("sun2.min_illumination", KeyType::Num, "0.5",
                   "visible solar-disc fraction below which there is no output", Range::in(0, 1));
        sc.declare("sun2.position_m", KeyType::Vec, "0 0 0",
                   "sensor position, body axes, m (origin of the line of sight for shadow.*)", 3);
        sc.declare("sun2.mount_deg", KeyType::Vec, "0 0 0",
                   "rotation vector of the sensor axes from body axes (0 0 180: boresight on -x)",
                   3);
        sc.declare("sun2.misalignment_deg", KeyType::Vec, "0 0 0",
                   "small rotation of the sensor axes after the mounting (rotation vector)", 3);
    }
    bool configure(const Scenario &sc, Spacecraft &) override
    {
        clk_.interval_s = sc.num("sun2.interval_s");
        if (clk_.interval_s < 0.2)
            throw ConfigError("sun2.interval_s: must be >= 0.2 s (INTERBALL sensor)");
        cos_fov_ = std::cos(sc.num("sun2.fov_deg") * kDeg);
        theta_ = sc.num("sun2.theta_arcmin");
        psi_ = sc.num("sun2.psi_arcmin");
        noise_ = sc.num("sun2.noise_arcmin");
        min_illum_ = sc.num("sun2.min_illumination");
        pos_ = sc.vec3("sun2.position_m");
        // v_sensor = A_sb v_body: the mounting, then the misalignment (both rotations of the axes)
        A_mount_ = axes_rotation(sc.vec3("sun2.mount_deg") * kDeg);
        A_sb_ = axes_rotation(sc.vec3("sun2.misalignment_deg") * kDeg) * A_mount_;
        shadow_.configure(sc);
        shadow_.check_sensor(pos_, "sun2.position_m");
        return sc.flag("sun2.enabled");
    }
    void sense(const SenseCtx &c, ts_sensors_t &s) override
    {
        if (!clk_.due(c.env.t_s))
            return;
        const Vec3 sun_body = c.att.A_body_eci() * c.env.sun_eci_unit;
        const Vec3 sb = A_sb_ * sun_body; // sensor axes
        if (sb.x() < cos_fov_ || c.env.illumination < min_illum_) {
            n_dark_++;
            return;
        }
        if (shadow_.blocked(pos_, sun_body)) {
            n_shadowed_++;
            return;
        }
        // invert the sensor equations (builtin/sun2_codes.hpp), noise on d1 and d2, quantise
        double a1 = 0, a2 = 0;
        sun2_angles(sb, a1, a2);
        const double d2 = a2 / kArcmin + gauss(c.rng, noise_);
        const double d1 = a1 / kArcmin + gauss(c.rng, noise_);
        Vec3 S;
        if (!sun2_encode(d1, d2, theta_, psi_, 0.5, s.sun2.k1, s.sun2.k2, S)) {
            n_dark_++;
            return;
        }
        s.sun2.valid = true;
        s.sun2.t_us = c.env.t_us;
        const double Sx = S.x(), Sy = S.y(), Sz = S.z();
        // the flight code sees the sensor's unit vector in body axes through the nominal mounting
        // (the misalignment is an error it does not know)
        const Vec3 s_b = A_mount_.transpose() * Vec3(Sx, Sy, Sz);
        s.sun2.s_body[0] = s_b.x(), s.sun2.s_body[1] = s_b.y(), s.sun2.s_body[2] = s_b.z();
        s.sun2.alpha_rad = std::atan2(Sy, Sx);
        s.sun2.beta_rad = std::atan2(Sz, Sx);
        const double err = std::acos(std::clamp(sun_body.dot(s_b), -1.0, 1.0));
        err2_ += err * err;
        n_++;
    }
    void summary(Summary &o) const override
    {
        o.num("sun2.samples", static_cast<double>(n_));
        o.num("sun2.samples_dark_or_out_of_fov", static_cast<double>(n_dark_));
        if (!shadow_.empty())
            o.num("sun2.samples_shadowed", static_cast<double>(n_shadowed_));
        o.sampled("sun2.err_rms_arcmin", std::sqrt(err2_ / static_cast<double>(n_)) / kArcmin, n_,
                  "sun2.samples");
    }

  private:
    Sampler clk_;
    double cos_fov_ = 0.5, theta_ = 0, psi_ = 0, noise_ = 0, min_illum_ = 0.5, err2_ = 0;
    long long n_ = 0, n_dark_ = 0, n_shadowed_ = 0;
    Vec3 pos_ = Vec3::Zero();
    Mat3 A_mount_ = Mat3::Identity(), A_sb_ = Mat3::Identity();
    Shadow shadow_;
};

class DigitalSunSensor : public SimModel
{
  public:
    const char *name() const override
    {
        return "dss";
    }
    int order() const override
    {
        return 100;
    }
    void declare(Scenario &sc) override
    {
        sc.declare("dss.enabled", KeyType::Bool, "0", "SCD one-axis digital sun sensor");
        sc.declare("dss.slit_azimuth_deg", KeyType::Num, "0",
                   "azimuth of the slit plane about the spin axis, from the next body axis",
                   Range::in(-360, 360));
        sc.declare("dss.aspect_noise_deg", KeyType::Num, "0.1", "1-sigma aspect noise",
                   Range::in(0, 90));
        sc.declare("dss.timing_noise_s", KeyType::Num, "0.001", "1-sigma crossing-time noise",
                   Range::in(0, 10));
        sc.declare("dss.min_illumination", KeyType::Num, "0.5", "no crossing detected below",
                   Range::in(0, 1));
        sc.declare("dss.position_m", KeyType::Vec, "0 0 0",
                   "sensor position, body axes, m (origin of the line of sight for shadow.*)", 3);
    }
    bool configure(const Scenario &sc, Spacecraft &) override
    {
        const std::string ax = sc.str("spacecraft.spin_axis");
        spin_ = ax == "x" ? 0 : ax == "y" ? 1 : 2;
        slit_ = sc.num("dss.slit_azimuth_deg") * kDeg;
        aspect_noise_ = sc.num("dss.aspect_noise_deg");
        timing_noise_ = sc.num("dss.timing_noise_s");
        min_illum_ = sc.num("dss.min_illumination");
        pos_ = sc.vec3("dss.position_m");
        shadow_.configure(sc);
        shadow_.check_sensor(pos_, "dss.position_m");
        return sc.flag("dss.enabled");
    }
    void sense(const SenseCtx &c, ts_sensors_t &s) override
    {
        const Vec3 sb = c.att.A_body_eci() * c.env.sun_eci_unit;
        const int u = (spin_ + 1) % 3, v = (spin_ + 2) % 3;
        // Sun azimuth about the spin axis, relative to the slit plane
        const double az = std::atan2(sb[v], sb[u]) - slit_;
        const double t = c.env.t_s;
        s.dss.toggle_bit = static_cast<uint8_t>((count_ / 16) % 2);
        if (have_prev_ && c.env.illumination >= min_illum_) {
            // the body turns with positive spin: the Sun azimuth decreases; a crossing is a
            // change of sign of the azimuth from + to - (unwrapped through the short way)
            const double a0 = std::remainder(prev_az_, 2 * kPi), a1 = std::remainder(az, 2 * kPi);
            if (a0 > 0 && a1 <= 0 && a0 - a1 < kPi && crossing_shadowed(sb, a0 / (a0 - a1))) {
                n_shadowed_++;
            } else if (a0 > 0 && a1 <= 0 && a0 - a1 < kPi) {
                const double tc =
                    prev_t_ + (t - prev_t_) * a0 / (a0 - a1) + gauss(c.rng, timing_noise_);
                count_++;
                const double aspect = std::acos(std::clamp(sb[spin_], -1.0, 1.0)) / kDeg +
                                      gauss(c.rng, aspect_noise_);
                s.dss.crossing = true;
                s.dss.valid = true;
                s.dss.t_crossing_us =
                    c.env.t_us - static_cast<ts_time_us_t>(std::llround((t - tc) * 1e6));
                s.dss.aspect_code =
                    static_cast<uint16_t>(std::clamp(std::floor(aspect), 0.0, 180.0));
                s.dss.toggle_bit = static_cast<uint8_t>((count_ / 16) % 2);
            }
        }
        prev_az_ = az;
        prev_spin_ = sb[spin_];
        prev_t_ = t;
        have_prev_ = true;
    }
    void summary(Summary &o) const override
    {
        o.num("dss.crossings", static_cast<double>(count_));
        if (!shadow_.empty())
            o.num("dss.crossings_shadowed", static_cast<double>(n_shadowed_));
    }

  private:
    // line of sight at the crossing: the Sun in the slit plane, its spin-axis component
    // interpolated between the frames at the crossing's phase fraction
    bool crossing_shadowed(const Vec3 &sb, double frac) const
    {
        if (shadow_.empty())
            return false;
        const int u = (spin_ + 1) % 3, v = (spin_ + 2) % 3;
        const double c = std::clamp(prev_spin_ + frac * (sb[spin_] - prev_spin_), -1.0, 1.0);
        const double rho = std::sqrt(1.0 - c * c);
        Vec3 sc = Vec3::Zero();
        sc[spin_] = c;
        sc[u] = rho * std::cos(slit_);
        sc[v] = rho * std::sin(slit_);
        return shadow_.blocked(pos_, sc);
    }

    int spin_ = 2;
    double slit_ = 0, aspect_noise_ = 0, timing_noise_ = 0, min_illum_ = 0.5, prev_az_ = 0,
           prev_t_ = 0, prev_spin_ = 0;
    bool have_prev_ = false;
    long long count_ = 0, n_shadowed_ = 0;
    Vec3 pos_ = Vec3::Zero();
    Shadow shadow_;
};

} // namespace

TSIM_REGISTER_MODEL(Sun2);
TSIM_REGISTER_MODEL(DigitalSunSensor);

} // namespace tsim
