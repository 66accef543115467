// Truth-field choice of the one plant (issue 14): env.field_model = igrf | dipole | dipole_axial.
// igrf is the truth environment's field (field.cpp, degree env.field_degree); the two dipoles are
// the simplifications of the USSP fast loop and of the paper's parameter-choice model, kept as
// scenario choices of the same plant.
#ifndef TSIM_BUILTIN_FIELD_MODELS_HPP
#define TSIM_BUILTIN_FIELD_MODELS_HPP

#include <string>

#include "core.hpp"

namespace tsim
{

enum class FieldModel { Igrf, Dipole, DipoleAxial };

// "igrf", "dipole", "dipole_axial"; anything else: ConfigError naming env.field_model.
FieldModel parse_field_model(const std::string &name);

// Truth field in ECI, nT:
//  igrf:         the truth IGRF of degree `degree` (field_eci_nT);
//  dipole:       the IGRF's degree-1 terms of the date (tilted dipole rotating with the Earth);
//  dipole_axial: a dipole along the Earth axis, g10 = -29350 nT (IGRF-14, 2025.0), a = 6371.2 km,
//                not rotating (the paper's "magnetopolar" model of Ovchinnikov & Dyachenko).
Vec3 field_model_eci_nT(FieldModel m, ts_time_us_t t_us, const Vec3 &r_eci_km, int degree,
                        const Mat3 &A_ecef_eci);

} // namespace tsim

#endif
