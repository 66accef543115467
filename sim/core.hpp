// Topspin simulator core: scenario values, truth state, environment snapshot and the
// EXTENSION POINT (SimModel + model registry).
//
// ---------------------------------------------------------------------------------------------
// How to add your own physics without editing the simulator core (docs/sim.md s3):
//
//   // sim/models/NAME.cpp  (picked up by wildcard in mk/sim.mk)
//   #include "core.hpp"
//   namespace {
//   class MyDamper : public tsim::SimModel {
//   public:
//       const char *name() const override { return "mydamper"; }
//       void declare(tsim::Scenario &sc) override {
//           sc.declare("mydamper.enabled", tsim::KeyType::Bool, "0", "switch the model on");
//           sc.declare("mydamper.k_Nms", tsim::KeyType::Num, "1e-3", "damping coefficient");
//       }
//       bool configure(const tsim::Scenario &sc, tsim::Spacecraft &) override {
//           k_ = sc.num("mydamper.k_Nms");
//           return sc.flag("mydamper.enabled");       // false: model inactive, no hook called
//       }
//       int n_states() const override { return 3; }   // internal states integrated with attitude
//       void dynamics(const tsim::DynCtx &c, const double *x, double *xdot,
//                     tsim::Vec3 &torque_body) const override { ... add torque, fill xdot ... }
//       void sense(const tsim::SenseCtx &c, ts_sensors_t &s) override { ... }
//       void observe(const tsim::ObserveCtx &c) override { ... compare c.fsw values to truth ... }
//       void summary(tsim::Summary &out) const override { out.num("mydamper.err_deg", e_); }
//   };
//   TSIM_REGISTER_MODEL(MyDamper);
//   }
//
// Per frame the simulator calls, for every active model in (order(), name()) order:
//   env snapshot -> sense() -> flight step -> observe() -> integrate (dynamics() at each stage,
//   actuators held) -> post_step().
// Scenario keys must be declared (with a default) before the file is parsed, so unknown keys
// and bad values are rejected with file, line and key. Use your own section/prefix.
// Metrics in summary.json and columns in truth.csv carry the model's prefix ("tos.", "ggacs.").
// ---------------------------------------------------------------------------------------------
#ifndef TSIM_CORE_HPP
#define TSIM_CORE_HPP

#include <Eigen/Dense>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

extern "C" {
#include "topspin/app.h"
#include "topspin/time.h"
}

namespace tsim
{

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec4 = Eigen::Vector4d; // quaternion, scalar first (Hamilton), q_b_a, as the flight code

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// A configuration error: message already says where (file:line: key: what).
struct ConfigError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// ---------------------------------------------------------------------------------------------
// Scenario: declared keys "section.key" with type, default, doc; values from INI and --set.
enum class KeyType { Num, Int, Bool, Str, Vec, Time };

// Allowed range of a Num, Int or Vec key (every element of a Vec), checked when the value is
// assigned: the message names file:line, the key and the range (issue 15).
struct Range {
    double lo = -1e308, hi = 1e308;
    bool lo_open = false, hi_open = false;
    static Range in(double lo, double hi) // [lo, hi]
    {
        return Range{lo, hi, false, false};
    }
    static Range gt(double lo, double hi) // (lo, hi]
    {
        return Range{lo, hi, true, false};
    }
    bool contains(double v) const;
    std::string text() const; // "[0, 1]", "(0, 1000]"
};

class Scenario
{
  public:
    struct Key {
        std::string name, def, doc;
        KeyType type = KeyType::Num;
        int n = 0; // Vec: exact count (0 = any >= 1)
        bool ranged = false;
        Range range;
        std::vector<std::string> choices; // a Str key with a closed set of values
        std::string value, origin; // origin: "file:line" or "--set" or "default"
    };
    // Declare a key (models call this from declare()). Redeclaring the same key is an error.
    void declare(const std::string &key, KeyType type, const std::string &def,
                 const std::string &doc, int vec_n = 0);
    // The same with an allowed range (Num, Int, Vec).
    void declare(const std::string &key, KeyType type, const std::string &def,
                 const std::string &doc, const Range &range, int vec_n = 0);
    // A Str key whose value must be one of choices (checked when assigned, like a range).
    void declare_choice(const std::string &key, const std::string &def, const std::string &doc,
                        const std::vector<std::string> &choices);
    // A section whose keys are free (e.g. [fsw] parameters passed to the flight app): every
    // key in it is accepted as a number, except the explicitly declared ones.
    void declare_free_section(const std::string &section, const std::string &doc);
    // A section whose keys are free and whose values are text, parsed by the caller (with the
    // origin "file:line" for its messages), e.g. [uplink].
    void declare_text_section(const std::string &section, const std::string &doc);

    void load_file(const std::string &path); // throws ConfigError
    void set(const std::string &assignment); // "sec.key=value", throws ConfigError
    void assign(const std::string &key, const std::string &value, const std::string &origin);

    bool has(const std::string &key) const
    {
        return keys_.count(key) != 0;
    }
    bool is_set(const std::string &key) const; // given explicitly (file or --set)
    // Where the key's value comes from ("file:line", "--set ...", "default").
    const std::string &origin(const std::string &key) const;
    // A configuration error about a key: "ORIGIN: key 'K': WHAT" (for cross-key checks).
    ConfigError error(const std::string &key, const std::string &what) const;
    double num(const std::string &key) const;
    long long integer(const std::string &key) const;
    bool flag(const std::string &key) const;
    const std::string &str(const std::string &key) const;
    std::vector<double> vec(const std::string &key) const;
    Vec3 vec3(const std::string &key) const;
    ts_time_us_t time_us(const std::string &key) const;
    // Free-section entries (key without section, value) in file order.
    std::vector<std::pair<std::string, double>> free_entries(const std::string &section) const;
    struct TextEntry {
        std::string key, value, origin; // key without the section
    };
    // Text-section entries in file order (a repeated key replaces the earlier value).
    std::vector<TextEntry> text_entries(const std::string &section) const;
    const std::map<std::string, Key> &keys() const
    {
        return keys_;
    }
    const std::vector<std::string> &files() const
    {
        return files_;
    }

  private:
    const Key &get(const std::string &key, KeyType t) const;
    std::map<std::string, Key> keys_;
    std::map<std::string, std::string> free_docs_;
    std::vector<std::pair<std::string, std::pair<std::string, double>>> free_;
    std::map<std::string, std::string> text_docs_;
    std::vector<std::pair<std::string, TextEntry>> text_;
    std::vector<std::string> files_;
};

// Validate one value for a type; returns an empty string or the reason.
std::string check_value(KeyType t, int n, const std::string &v);

// ---------------------------------------------------------------------------------------------
// Spacecraft mass properties (body = mechanical axes). Models may change them in post_step()
// (boom deployment): the simulator re-reads them every frame.
struct Spacecraft {
    Mat3 inertia_body = Mat3::Identity(); // kg m^2, full tensor in body axes
    Mat3 inertia_inv = Mat3::Identity();
    double mass_kg = 100.0;
    void set_inertia(const Mat3 &j)
    {
        inertia_body = j;
        inertia_inv = j.inverse();
    }
};

// Environment snapshot at the frame time (frozen over the frame's integration).
struct Env {
    ts_time_us_t t_us = 0; // onboard time (TT us since J2000)
    double t_s = 0.0;      // seconds since scenario start
    Vec3 r_eci_km = Vec3::Zero(), v_eci_kmps = Vec3::Zero();
    Mat3 A_ecef_eci = Mat3::Identity(); // v_ecef = A v_eci
    Vec3 sun_eci_km = Vec3::UnitX();    // Earth -> Sun
    Vec3 moon_eci_km = Vec3::UnitY();   // Earth -> Moon
    Vec3 sun_eci_unit = Vec3::UnitX();  // spacecraft -> Sun (unit)
    double illumination = 1.0;          // 0 umbra .. 1 full Sun (penumbra in between)
    Vec3 b_eci_nT = Vec3::Zero();       // truth geomagnetic field
    double density_kgm3 = 0.0;          // atmosphere
    double alt_km = 0.0;
};

// Attitude truth: q_body_eci (scalar first) and body rate.
struct Attitude {
    Vec4 q_body_eci = Vec4(1, 0, 0, 0);
    Vec3 w_body_radps = Vec3::Zero();
    Mat3 A_body_eci() const; // v_body = A v_eci
};

// Quaternion helpers in the flight convention (scalar first, passive, A_b_a v_a = v_b).
// quat_to_dcm and quat_mul are inline: the attitude right-hand side calls them at every RKF7(8)
// stage (the same expressions as before, issue 14)
inline Mat3 quat_to_dcm(const Vec4 &q)
{
    // Passive DCM of a scalar-first Hamilton quaternion (same as ts_quat_to_dcm).
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    Mat3 A;
    A << w * w + x * x - y * y - z * z, 2.0 * (x * y + w * z), 2.0 * (x * z - w * y),
        2.0 * (x * y - w * z), w * w - x * x + y * y - z * z, 2.0 * (y * z + w * x),
        2.0 * (x * z + w * y), 2.0 * (y * z - w * x), w * w - x * x - y * y + z * z;
    return A;
}
Vec4 dcm_to_quat(const Mat3 &A_b_a);
// Hamilton product p (x) q
inline Vec4 quat_mul(const Vec4 &p, const Vec4 &q)
{
    Vec4 r;
    r << p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
        p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
        p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
        p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
    return r;
}
Vec4 quat_conj(const Vec4 &q);
double quat_angle_between(const Vec4 &a, const Vec4 &b); // rad, in [0, pi]

struct DynCtx {
    const Env &env;
    const Spacecraft &sc;
    const ts_actuators_t &act;
    double t_s;    // time of this stage, s since start
    const Vec4 &q; // attitude at this stage
    const Vec3 &w;
    Mat3 A_body_eci;
    const Mat3 *stage_inertia = nullptr; // set while a model varies the inertia in the frame
    // The body inertia at this stage: the Spacecraft's, or a deploying boom's (inertia_at()).
    const Mat3 &inertia() const
    {
        return stage_inertia ? *stage_inertia : sc.inertia_body;
    }
};

struct SenseCtx {
    const Env &env;
    const Attitude &att;
    const Spacecraft &sc;
    const ts_actuators_t &act; // commands applied over the previous frame
    std::mt19937_64 &rng;      // this model's own stream (seeded from sim.seed and name)
};

struct ObserveCtx {
    const Env &env;
    const Attitude &att;
    const ts_sensors_t &sensors;
    const ts_actuators_t &act;
    // flight telemetry fields of this frame (name -> value), from ops->tm_fields
    const std::vector<ts_tm_field_t> &fsw;
    const double *fsw_value(const char *name) const;
    // --score-from downlink: this frame's TM packets as ground received them (docs/ground.md),
    // for scores that come from packets (INTERBALL's TS pulse events); null otherwise
    const std::vector<std::vector<uint8_t>> *downlink = nullptr;
};

// summary.json: a flat JSON object of numbers and strings, in insertion order. A value that is
// not finite (NaN, inf) is written as null: JSON has no NaN and nothing written contains one.
class Summary
{
  public:
    void num(const std::string &k, double v);
    // A metric over n samples: with n == 0 it is null (never 0, which would read as perfect),
    // and its sample count is written beside it under count_key.
    void sampled(const std::string &k, double v, long long n, const std::string &count_key);
    void str(const std::string &k, const std::string &v);
    void flag(const std::string &k, bool v); // JSON true / false
    std::string json() const;
    const std::vector<std::pair<std::string, std::string>> &items() const
    {
        return items_;
    }

  private:
    std::vector<std::pair<std::string, std::string>> items_; // key, JSON-encoded value
};

// ---------------------------------------------------------------------------------------------
// The extension point.
class SimModel
{
  public:
    virtual ~SimModel() = default;
    virtual const char *name() const = 0;
    // Lower runs first in every hook (built-in sensors 100, actuators 50, torques 200; default
    // 500).
    virtual int order() const
    {
        return 500;
    }
    virtual void declare(Scenario &) {}
    // Read the scenario, set up. Return false when inactive. Throw ConfigError on a bad
    // combination of values.
    virtual bool configure(const Scenario &, Spacecraft &)
    {
        return true;
    }
    // Internal states integrated together with the attitude (e.g. damper rate).
    virtual int n_states() const
    {
        return 0;
    }
    virtual void init_states(double *) const {}
    // Same, knowing the initial attitude (default: init_states(x)).
    virtual void init_states_at(const Attitude &, double *x) const
    {
        init_states(x);
    }
    // Add torque on the rigid body (external or internal reaction, N m, body axes) and the
    // derivatives of the model's internal states. Called at every integrator stage.
    virtual void dynamics(const DynCtx &, const double *, double *, Vec3 &) const {}
    // A mass property that changes continuously within a frame (a deploying boom): the body
    // inertia at the integrator stage time t_s. Return false when it is the Spacecraft's
    // (then the simulator uses Spacecraft::inertia_body, set in post_step()). Only called when
    // varies_inertia() is true.
    virtual bool varies_inertia() const
    {
        return false;
    }
    virtual bool inertia_at(double, Mat3 &) const
    {
        return false;
    }
    // Internal angular momentum carried by the model (wheels, damper fluid), body axes,
    // N m s: counted in the total momentum the simulator reports.
    virtual Vec3 internal_momentum(const double *) const
    {
        return Vec3::Zero();
    }
    // Fill sensor fields for this frame (the pool is cleared before the first model runs).
    virtual void sense(const SenseCtx &, ts_sensors_t &) {}
    // After the flight step: compare flight telemetry to truth, accumulate metrics.
    virtual void observe(const ObserveCtx &) {}
    // After the frame's integration: discrete events (deployments), mass property changes.
    virtual void post_step(const Env &, Attitude &, Spacecraft &, double *) {}
    // Extra truth.csv columns (names once, values each output row; same count).
    virtual std::vector<std::string> truth_columns() const
    {
        return {};
    }
    virtual void truth_values(const double *, std::vector<double> &) const {}
    virtual void summary(Summary &) const {}
};

using ModelFactory = std::unique_ptr<SimModel> (*)();
std::vector<ModelFactory> &model_registry();
struct ModelRegistrar {
    explicit ModelRegistrar(ModelFactory f)
    {
        model_registry().push_back(f);
    }
};
// Create one instance of every registered model, sorted by (order, name).
std::vector<std::unique_ptr<SimModel>> make_models();

#define TSIM_REGISTER_MODEL(Cls)                                                                   \
    const ::tsim::ModelRegistrar tsim_registrar_##Cls(                                             \
        []() -> std::unique_ptr<::tsim::SimModel> { return std::make_unique<Cls>(); })

// Gaussian helper.
inline double gauss(std::mt19937_64 &rng, double sigma)
{
    if (sigma <= 0.0)
        return 0.0;
    std::normal_distribution<double> n(0.0, sigma);
    return n(rng);
}

} // namespace tsim

#endif
