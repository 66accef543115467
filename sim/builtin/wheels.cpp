// Reaction wheels: commanded motor torque limited in magnitude and cut at the speed limit.
// States: wheel speed Omega_i about its axis a_i (relative to inertial space along a_i, the
// usual small-coupling form). h_w = sum J_i Omega_i a_i;
//   wheel: J_i Omega_i' = tau_i;  body: I w' + w x I w = -sum tau_i a_i - w x h_w.
#include <algorithm>
#include <cmath>

#include "core.hpp"

namespace tsim
{
namespace
{

class Wheels : public SimModel
{
  public:
    const char *name() const override
    {
        return "wheels";
    }
    int order() const override
    {
        return 50;
    }
    void declare(Scenario &sc) override
    {
        sc.declare("wheels.n", KeyType::Int, "0", "number of reaction wheels (0..4)",
                   Range::in(0, TS_MAX_WHEELS));
        sc.declare("wheels.axes", KeyType::Vec, "1 0 0 0 1 0 0 0 1 0.57735 0.57735 0.57735",
                   "axis of each wheel, body, 3 numbers per wheel");
        sc.declare("wheels.inertia_kgm2", KeyType::Num, "0.002", "wheel inertia", Range::gt(0, 10));
        sc.declare("wheels.max_torque_Nm", KeyType::Num, "0.005", "motor torque limit",
                   Range::in(0, 10));
        sc.declare("wheels.max_speed_radps", KeyType::Num, "600", "speed limit", Range::gt(0, 1e5));
        sc.declare("wheels.speed0_radps", KeyType::Vec, "0 0 0 0", "initial speeds",
                   Range::in(-1e5, 1e5), 4);
    }
    bool configure(const Scenario &sc, Spacecraft &) override
    {
        n_ = static_cast<int>(sc.integer("wheels.n"));
        if (n_ < 0 || n_ > TS_MAX_WHEELS)
            throw ConfigError("wheels.n: must be 0..4");
        auto ax = sc.vec("wheels.axes");
        if (static_cast<int>(ax.size()) < 3 * n_)
            throw ConfigError("wheels.axes: need 3 numbers per wheel");
        for (int i = 0; i < n_; i++)
            axis_[i] = Vec3(ax[3 * i], ax[3 * i + 1], ax[3 * i + 2]).normalized();
        j_ = sc.num("wheels.inertia_kgm2");
        tmax_ = sc.num("wheels.max_torque_Nm");
        wmax_ = sc.num("wheels.max_speed_radps");
        auto s0 = sc.vec("wheels.speed0_radps");
        for (int i = 0; i < n_; i++)
            speed0_[i] = s0[i];
        if (j_ <= 0)
            throw ConfigError("wheels.inertia_kgm2: must be > 0");
        return n_ > 0;
    }
    int n_states() const override
    {
        return n_;
    }
    void init_states(double *x) const override
    {
        for (int i = 0; i < n_; i++)
            x[i] = speed0_[i];
    }
    double torque(const ts_actuators_t &a, int i, double speed) const
    {
        double t = std::clamp(a.wheel_torque_Nm[i], -tmax_, tmax_);
        if ((speed >= wmax_ && t > 0) || (speed <= -wmax_ && t < 0))
            t = 0.0;
        return t;
    }
    void dynamics(const DynCtx &c, const double *x, double *dx, Vec3 &t) const override
    {
        Vec3 h = Vec3::Zero();
        for (int i = 0; i < n_; i++) {
            const double tau = torque(c.act, i, x[i]);
            dx[i] = tau / j_;
            t -= tau * axis_[i];
            h += j_ * x[i] * axis_[i];
        }
        t -= c.w.cross(h);
    }
    Vec3 internal_momentum(const double *x) const override
    {
        Vec3 h = Vec3::Zero();
        for (int i = 0; i < n_; i++)
            h += j_ * x[i] * axis_[i];
        return h;
    }
    void post_step(const Env &, Attitude &, Spacecraft &, double *x) override
    {
        for (int i = 0; i < n_; i++)
            speed_[i] = x[i];
    }
    void sense(const SenseCtx &, ts_sensors_t &s) override
    {
        s.wheels.valid = true;
        s.wheels.n = static_cast<uint8_t>(n_);
        for (int i = 0; i < n_; i++)
            s.wheels.speed_radps[i] = speed_[i];
    }
    std::vector<std::string> truth_columns() const override
    {
        std::vector<std::string> c;
        for (int i = 0; i < n_; i++)
            c.push_back("wheel" + std::to_string(i) + ".speed_radps");
        return c;
    }
    void truth_values(const double *x, std::vector<double> &v) const override
    {
        for (int i = 0; i < n_; i++)
            v.push_back(x[i]);
    }

  private:
    int n_ = 0;
    Vec3 axis_[TS_MAX_WHEELS];
    double j_ = 0.002, tmax_ = 0.005, wmax_ = 600;
    double speed0_[TS_MAX_WHEELS] = {}, speed_[TS_MAX_WHEELS] = {};
};

} // namespace

TSIM_REGISTER_MODEL(Wheels);

} // namespace tsim
