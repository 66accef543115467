// Truth-field choice (builtin/field_models.hpp).
#include <cmath>

#include "builtin/field_models.hpp"
#include "physics.hpp"

namespace tsim
{

FieldModel parse_field_model(const std::string &name)
{
    if (name == "igrf")
        return FieldModel::Igrf;
    if (name == "dipole")
        return FieldModel::Dipole;
    if (name == "dipole_axial")
        return FieldModel::DipoleAxial;
    throw ConfigError("env.field_model: '" + name + "': must be igrf, dipole or dipole_axial");
}

Vec3 field_model_eci_nT(FieldModel m, ts_time_us_t t_us, const Vec3 &r_eci_km, int degree,
                        const Mat3 &A_ecef_eci)
{
    switch (m) {
    case FieldModel::Igrf:
        return field_eci_nT(t_us, r_eci_km, degree, A_ecef_eci);
    case FieldModel::Dipole:
        return field_eci_nT(t_us, r_eci_km, 1, A_ecef_eci);
    case FieldModel::DipoleAxial:
        break;
    }
    // B = (a/r)^3 [3 (d.u) u - d], d = (0, 0, g10): the potential of the n = 1, m = 0 term
    constexpr double kG10 = -29350.0, kA = 6371.2;
    const double r = r_eci_km.norm();
    const Vec3 u = r_eci_km / r, d(0.0, 0.0, kG10);
    return std::pow(kA / r, 3) * (3.0 * d.dot(u) * u - d);
}

} // namespace tsim
