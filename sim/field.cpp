// Truth geomagnetic field. Until the flight IGRF (include/topspin/igrf.h) is on main, the truth
// is the IGRF-13 (2020) centred tilted dipole; degree > 1 needs the IGRF module.
#include <cmath>

#include "physics.hpp"

namespace tsim {

Vec3 field_eci_nT(ts_time_us_t t_us, const Vec3 &r_eci_km, int degree, const Mat3 &A_ecef_eci)
{
    (void)t_us;
    (void)degree;
    // Dipole: B = (a/r)^3 [3 (g.u) u - g], g = (g11, h11, g10) (IGRF-13, epoch 2020, nT).
    const Vec3 g(-1450.9, 4652.5, -29404.8);
    const Vec3 r = A_ecef_eci * r_eci_km;
    const Vec3 u = r.normalized();
    const double k = std::pow(kReEarth / r.norm(), 3);
    const Vec3 b_ecef = k * (3.0 * g.dot(u) * u - g);
    return A_ecef_eci.transpose() * b_ecef;
}

} // namespace tsim
