// Truth geomagnetic field and Sun/Moon: the flight IGRF (include/topspin/igrf.h, IGRF-14 with
// secular variation, degree env.field_degree) and the flight ephemerides (ephem.h) are the
// truth (docs/sim.md s6 discusses the choice). The simulator's own low-precision Sun/Moon
// series (environment.cpp) cross-check them in test/sim.
#include <algorithm>
#include <cmath>

#include "physics.hpp"

extern "C" {
#include "topspin/ephem.h"
#include "topspin/igrf.h"
}

namespace tsim
{

Vec3 field_eci_nT(ts_time_us_t t_us, const Vec3 &r_eci_km, int degree, const Mat3 &A_ecef_eci)
{
    const Vec3 r = A_ecef_eci * r_eci_km;
    double b[3] = {0, 0, 0};
    const double re[3] = {r.x(), r.y(), r.z()};
    const unsigned deg = static_cast<unsigned>(std::min<int>(degree, ts_igrf14_model.nmax));
    // TS_ERR_LIMIT (outside 2025-2030) still writes the extrapolated field
    ts_igrf_ecef(&ts_igrf14_model, ts_time_decimal_year(t_us), deg, re, b);
    return A_ecef_eci.transpose() * Vec3(b[0], b[1], b[2]);
}

Vec3 sun_truth_eci_km(ts_time_us_t t_us)
{
    double s[3];
    ts_sun_pos_eci(t_us, s);
    return Vec3(s[0], s[1], s[2]);
}

Vec3 moon_truth_eci_km(ts_time_us_t t_us)
{
    double s[3];
    ts_moon_pos_eci(t_us, s);
    return Vec3(s[0], s[1], s[2]);
}

} // namespace tsim
