// Truth geomagnetic field and Sun/Moon: the flight IGRF (include/topspin/igrf.h, IGRF-14 with
// secular variation, degree env.field_degree) and the flight ephemerides (ephem.h) are used as
// the truth when they are in the tree; otherwise the IGRF-13 (2020) centred dipole and the
// simulator's own low-precision series (environment.cpp). docs/sim.md s6 discusses the choice.
#include <algorithm>
#include <cmath>

#include "physics.hpp"

#if __has_include("topspin/igrf.h") && __has_include("topspin/ephem.h")
#define TSIM_FLIGHT_ENV 1
extern "C" {
#include "topspin/ephem.h"
#include "topspin/igrf.h"
}
#else
#define TSIM_FLIGHT_ENV 0
#endif

namespace tsim
{

bool flight_env_available()
{
    return TSIM_FLIGHT_ENV != 0;
}

Vec3 field_eci_nT(ts_time_us_t t_us, const Vec3 &r_eci_km, int degree, const Mat3 &A_ecef_eci)
{
    const Vec3 r = A_ecef_eci * r_eci_km;
#if TSIM_FLIGHT_ENV
    double b[3] = {0, 0, 0};
    const double re[3] = {r.x(), r.y(), r.z()};
    const unsigned deg = static_cast<unsigned>(std::min<int>(degree, ts_igrf14_model.nmax));
    // TS_ERR_LIMIT (outside 2025-2030) still writes the extrapolated field
    ts_igrf_ecef(&ts_igrf14_model, ts_time_decimal_year(t_us), deg, re, b);
    return A_ecef_eci.transpose() * Vec3(b[0], b[1], b[2]);
#else
    (void)t_us;
    (void)degree;
    // Dipole: B = (a/r)^3 [3 (g.u) u - g], g = (g11, h11, g10) (IGRF-13, epoch 2020, nT),
    // a = 6371.2 km
    const Vec3 g(-1450.9, 4652.5, -29404.8);
    const Vec3 u = r.normalized();
    const double k = std::pow(6371.2 / r.norm(), 3);
    return A_ecef_eci.transpose() * (k * (3.0 * g.dot(u) * u - g));
#endif
}

Vec3 sun_truth_eci_km(ts_time_us_t t_us)
{
#if TSIM_FLIGHT_ENV
    double s[3];
    ts_sun_pos_eci(t_us, s);
    return Vec3(s[0], s[1], s[2]);
#else
    return sun_eci_km(t_us);
#endif
}

Vec3 moon_truth_eci_km(ts_time_us_t t_us)
{
#if TSIM_FLIGHT_ENV
    double s[3];
    ts_moon_pos_eci(t_us, s);
    return Vec3(s[0], s[1], s[2]);
#else
    return moon_eci_km(t_us);
#endif
}

} // namespace tsim
