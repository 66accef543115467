// Nutation damper: a viscous spherical ("Kane") damper. A sphere of inertia Jd in a viscous
// shell; its inertial rate W (body components) is an internal state:
//   body:   I w' + w x I w = c (W - w) + other torques
//   sphere: Jd (W' + w x W) = -c (W - w)
// Total momentum I w + Jd W is conserved; energy is dissipated at c |W - w|^2 (J/s).
// It stands in for the PROGNOZ/INTERBALL and SCD fluid dampers: tuned by damper.c_Nms so that
// nutation decays as the INTERBALL paper says (1.5 deg to about 0.2 deg in 1 to 4 days).
#include "core.hpp"

namespace tsim
{
namespace
{

class NutationDamper : public SimModel
{
  public:
    const char *name() const override
    {
        return "damper";
    }
    int order() const override
    {
        return 300;
    }
    void declare(Scenario &sc) override
    {
        sc.declare("damper.enabled", KeyType::Bool, "0", "spherical viscous nutation damper");
        sc.declare("damper.inertia_kgm2", KeyType::Num, "0.05", "damper sphere inertia Jd",
                   Range::gt(0, 1e3));
        sc.declare("damper.c_Nms", KeyType::Num, "0.01", "viscous coupling c, N m s",
                   Range::in(0, 1e3));
    }
    bool configure(const Scenario &sc, Spacecraft &) override
    {
        jd_ = sc.num("damper.inertia_kgm2");
        c_ = sc.num("damper.c_Nms");
        if (jd_ <= 0 || c_ < 0)
            throw ConfigError("damper: need damper.inertia_kgm2 > 0 and damper.c_Nms >= 0");
        return sc.flag("damper.enabled");
    }
    int n_states() const override
    {
        return 3;
    }
    void init_states_at(const Attitude &a, double *x) const override
    {
        // the sphere starts spinning with the body (no initial slip)
        x[0] = a.w_body_radps[0], x[1] = a.w_body_radps[1], x[2] = a.w_body_radps[2];
    }
    void dynamics(const DynCtx &c, const double *x, double *dx, Vec3 &t) const override
    {
        const Vec3 W(x[0], x[1], x[2]);
        const Vec3 tq = c_ * (W - c.w);
        t += tq;
        const Vec3 dW = -tq / jd_ - c.w.cross(W);
        dx[0] = dW[0], dx[1] = dW[1], dx[2] = dW[2];
    }
    Vec3 internal_momentum(const double *x) const override
    {
        return jd_ * Vec3(x[0], x[1], x[2]);
    }
    std::vector<std::string> truth_columns() const override
    {
        return {"damper.slip_radps", "damper.power_W"};
    }
    void truth_values(const double *x, std::vector<double> &v) const override
    {
        (void)x;
        v.push_back(slip_);
        v.push_back(c_ * slip_ * slip_);
    }
    void post_step(const Env &, Attitude &a, Spacecraft &, double *x) override
    {
        slip_ = (Vec3(x[0], x[1], x[2]) - a.w_body_radps).norm();
    }

  private:
    double jd_ = 0.05, c_ = 0.01, slip_ = 0;
};

} // namespace

TSIM_REGISTER_MODEL(NutationDamper);

} // namespace tsim
