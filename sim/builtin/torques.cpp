// Environmental and magnetic torques: gravity gradient, magnetic dipole (coils + residual),
// eddy current T = p (w x B) x B (SCD, Carrara & Guedes), aerodynamic with a centre-of-pressure
// offset. All in body axes, N m.
#include <cmath>
#include <cstring>

#include "builtin/coils.hpp"
#include "physics.hpp"

namespace tsim
{
namespace
{

class GravityGradient : public SimModel
{
  public:
    const char *name() const override
    {
        return "gravity_gradient";
    }
    int order() const override
    {
        return 200;
    }
    void declare(Scenario &sc) override
    {
        sc.declare("torques.gravity_gradient", KeyType::Bool, "1", "gravity-gradient torque");
    }
    bool configure(const Scenario &sc, Spacecraft &) override
    {
        return sc.flag("torques.gravity_gradient");
    }
    void dynamics(const DynCtx &c, const double *, double *, Vec3 &t) const override
    {
        // T = 3 mu / r^3 (u x I u), u = nadir-to-spacecraft unit vector in body (Wertz 1978).
        // The position is the frame's (frozen over the integration): 3 mu / r^3 and r / |r| are
        // made once per position, the same expressions as per stage (bit-identical, issue 14).
        if (!(c.env.r_eci_km.array() == r_key_.array()).all()) {
            r_key_ = c.env.r_eci_km;
            const double r_m = c.env.r_eci_km.norm() * 1e3;
            k_ = 3.0 * kMuEarth * 1e9 / (r_m * r_m * r_m);
            r_unit_ = c.env.r_eci_km.normalized();
        }
        const Vec3 u = c.A_body_eci * r_unit_;
        t += k_ * u.cross(c.inertia() * u);
    }

  private:
    mutable Vec3 r_key_ = Vec3::Constant(std::nan("")), r_unit_ = Vec3::Zero();
    mutable double k_ = 0.0;
};

class MagneticTorque : public SimModel
{
  public:
    const char *name() const override
    {
        return "magnetic";
    }
    int order() const override
    {
        return 200;
    }
    void declare(Scenario &sc) override
    {
        sc.declare("torques.magnetic", KeyType::Bool, "1", "magnetic dipole torque m x B");
        sc.declare("torques.residual_dipole_Am2", KeyType::Vec, "0 0 0",
                   "residual spacecraft dipole, body axes", Range::in(-1e4, 1e4), 3);
        sc.declare("torques.eddy_p", KeyType::Num, "0",
                   "eddy-current coefficient p in T = p (w x B) x B, N m s / T^2",
                   Range::in(0, 1e6));
        CoilSet::declare(sc);
    }
    bool configure(const Scenario &sc, Spacecraft &) override
    {
        coils_.configure(sc);
        have_m_ = false;
        residual_ = sc.vec3("torques.residual_dipole_Am2");
        p_ = sc.num("torques.eddy_p");
        if (p_ < 0)
            throw ConfigError("torques.eddy_p: must be >= 0");
        return sc.flag("torques.magnetic");
    }
    void dynamics(const DynCtx &c, const double *, double *, Vec3 &t) const override
    {
        const Vec3 b_T = c.A_body_eci * c.env.b_eci_nT * 1e-9;
        // the commands are the frame's: the coils' moment is made again only when they change
        // (the same expression, bit-identical; issue 14)
        if (!have_m_ || std::memcmp(c.act.coil_dipole_Am2, dip_key_, sizeof dip_key_) != 0 ||
            std::memcmp(c.act.coil_on, on_key_, sizeof on_key_) != 0) {
            std::memcpy(dip_key_, c.act.coil_dipole_Am2, sizeof dip_key_);
            std::memcpy(on_key_, c.act.coil_on, sizeof on_key_);
            m_ = residual_ + coils_.moment_body(c.act);
            have_m_ = true;
        }
        t += m_.cross(b_T) + p_ * c.w.cross(b_T).cross(b_T);
    }

  private:
    mutable bool have_m_ = false;
    mutable double dip_key_[TS_MAX_COILS] = {};
    mutable bool on_key_[TS_MAX_COILS] = {};
    mutable Vec3 m_ = Vec3::Zero();
    CoilSet coils_;
    Vec3 residual_ = Vec3::Zero();
    double p_ = 0.0;
};

class AeroTorque : public SimModel
{
  public:
    const char *name() const override
    {
        return "aero";
    }
    int order() const override
    {
        return 200;
    }
    void declare(Scenario &sc) override
    {
        sc.declare("torques.aero", KeyType::Bool, "0", "aerodynamic torque");
        sc.declare("torques.cp_offset_m", KeyType::Vec, "0 0 0.05",
                   "centre of pressure minus centre of mass, body axes", 3);
    }
    bool configure(const Scenario &sc, Spacecraft &) override
    {
        cp_ = sc.vec3("torques.cp_offset_m");
        cda_ = sc.num("spacecraft.cd") * sc.num("spacecraft.area_m2");
        return sc.flag("torques.aero");
    }
    void dynamics(const DynCtx &c, const double *, double *, Vec3 &t) const override
    {
        // F = -1/2 rho Cd A |v| v (v relative to the co-rotating atmosphere), T = r_cp x F
        const Vec3 vrel_ms = (c.env.v_eci_kmps - Vec3(0, 0, kWEarth).cross(c.env.r_eci_km)) * 1e3;
        const Vec3 f = -0.5 * c.env.density_kgm3 * cda_ * vrel_ms.norm() * (c.A_body_eci * vrel_ms);
        t += cp_.cross(f);
    }

  private:
    Vec3 cp_ = Vec3::Zero();
    double cda_ = 0.0;
};

} // namespace

TSIM_REGISTER_MODEL(GravityGradient);
TSIM_REGISTER_MODEL(MagneticTorque);
TSIM_REGISTER_MODEL(AeroTorque);

} // namespace tsim
