// The INTERBALL two-axis sun sensor's code equations (seed002 digest s1(f)), the one
// implementation used by the built-in sun2 model and by the INTERBALL model's configuration of it:
//   d1 = lsb (K1 + 0.5 K2) + theta, d2 = lsb K2 + psi   (arcmin)
//   S_x = cos d1 cos d2, S_y = (sqrt2/2)(-sin d2 + sin d1 cos d2), S_z = (sqrt2/2)(-sin d2 - sin d1
//   cos d2)
#ifndef TSIM_BUILTIN_SUN2_CODES_HPP
#define TSIM_BUILTIN_SUN2_CODES_HPP

#include <cmath>
#include <cstdint>

#include "core.hpp"

namespace tsim
{

constexpr double kSun2Arcmin = kPi / (180.0 * 60.0);

// Angles d1, d2 (rad) of a unit Sun direction in sensor axes (the inverse of the equations).
inline void sun2_angles(const Vec3 &s, double &d1_rad, double &d2_rad)
{
    d2_rad = std::asin(std::fmax(-1.0, std::fmin(1.0, -(s.y() + s.z()) / std::sqrt(2.0))));
    d1_rad = std::atan2((s.y() - s.z()) / std::sqrt(2.0), s.x());
}

// Quantise (d1, d2) in arcmin to the codes and recompute S, alpha, beta from them. Returns false
// (no output) when a code is outside 0..65535.
inline bool sun2_encode(double d1_arcmin, double d2_arcmin, double theta_arcmin, double psi_arcmin,
                        double lsb_arcmin, uint16_t &k1_out, uint16_t &k2_out, Vec3 &S)
{
    const double k2 = std::round((d2_arcmin - psi_arcmin) / lsb_arcmin);
    const double k1 = std::round((d1_arcmin - theta_arcmin) / lsb_arcmin - 0.5 * k2);
    if (k1 < 0 || k1 > 65535 || k2 < 0 || k2 > 65535)
        return false;
    k1_out = static_cast<uint16_t>(k1);
    k2_out = static_cast<uint16_t>(k2);
    const double e1 = (lsb_arcmin * (k1 + 0.5 * k2) + theta_arcmin) * kSun2Arcmin,
                 e2 = (lsb_arcmin * k2 + psi_arcmin) * kSun2Arcmin;
    const double h = std::sqrt(0.5);
    S = Vec3(std::cos(e1) * std::cos(e2), h * (-std::sin(e2) + std::sin(e1) * std::cos(e2)),
             h * (-std::sin(e2) - std::sin(e1) * std::cos(e2)));
    return true;
}

} // namespace tsim

#endif
