// Truth environment: frames, Sun and Moon, eclipse with penumbra, atmosphere, geomagnetic field.
#include <algorithm>
#include <cmath>

#include "physics.hpp"

namespace tsim
{

namespace
{
constexpr double kArcsec = kPi / (180.0 * 3600.0);

Mat3 R1(double a)
{
    Mat3 m;
    m << 1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a);
    return m;
}
Mat3 R2(double a)
{
    Mat3 m;
    m << std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a);
    return m;
}
Mat3 R3(double a)
{
    Mat3 m;
    m << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1;
    return m;
}
} // namespace

Mat3 precession_j2000_to_mod(ts_time_us_t t_us)
{
    // IAU 1976 precession angles (Lieske et al. 1977), arcsec, T in Julian centuries TT.
    const double T = ts_time_centuries_tt(t_us);
    const double zeta = (2306.2181 * T + 0.30188 * T * T + 0.017998 * T * T * T) * kArcsec;
    const double z = (2306.2181 * T + 1.09468 * T * T + 0.018203 * T * T * T) * kArcsec;
    const double theta = (2004.3109 * T - 0.42665 * T * T - 0.041833 * T * T * T) * kArcsec;
    return R3(-z) * R2(theta) * R3(-zeta);
}

double gmst_rad(ts_time_us_t t_us)
{
    // IAU 1982 GMST (Aoki et al. 1982) in seconds of time, UT1 centuries since J2000.
    const double d = ts_time_days_ut1(t_us);
    const double Tu = d / 36525.0;
    double s = 67310.54841 + (876600.0 * 3600.0 + 8640184.812866) * Tu + 0.093104 * Tu * Tu -
               6.2e-6 * Tu * Tu * Tu;
    s = std::fmod(s, 86400.0);
    double g = s / 240.0 * kDeg;
    g = std::fmod(g, 2.0 * kPi);
    return g < 0 ? g + 2.0 * kPi : g;
}

Mat3 eci_to_ecef(ts_time_us_t t_us)
{
    return R3(gmst_rad(t_us)) * precession_j2000_to_mod(t_us);
}

Vec3 sun_eci_km(ts_time_us_t t_us)
{
    // Montenbruck & Gill (2000) s3.3.2: low-precision solar coordinates (~0.1 deg), ecliptic
    // of J2000 rotated to the equator (obliquity 23.43929111 deg).
    const double T = ts_time_centuries_tt(t_us);
    const double M = (357.5256 + 35999.049 * T) * kDeg;
    const double lon =
        (282.94 * kDeg) + M + (6892.0 * std::sin(M) + 72.0 * std::sin(2.0 * M)) * kArcsec;
    const double r = (149.619 - 2.499 * std::cos(M) - 0.021 * std::cos(2.0 * M)) * 1e6;
    Vec3 ecl(r * std::cos(lon), r * std::sin(lon), 0.0);
    return R1(-23.43929111 * kDeg) * ecl;
}

Vec3 moon_eci_km(ts_time_us_t t_us)
{
    // Montenbruck & Gill (2000) s3.3.2: low-precision lunar series (a few arcmin).
    const double T = ts_time_centuries_tt(t_us);
    const double L0 = std::fmod(218.31617 + 481267.88088 * T - 1.3972 * T, 360.0) * kDeg;
    const double l = (134.96292 + 477198.86753 * T) * kDeg;
    const double lp = (357.52543 + 35999.04944 * T) * kDeg;
    const double F = (93.27283 + 483202.01873 * T) * kDeg;
    const double D = (297.85027 + 445267.11135 * T) * kDeg;
    using std::cos;
    using std::sin;
    const double dl = 22640 * sin(l) + 769 * sin(2 * l) - 4586 * sin(l - 2 * D) +
                      2370 * sin(2 * D) - 668 * sin(lp) - 412 * sin(2 * F) -
                      212 * sin(2 * l - 2 * D) - 206 * sin(l + lp - 2 * D) + 192 * sin(l + 2 * D) -
                      165 * sin(lp - 2 * D) + 148 * sin(l - lp) - 125 * sin(D) - 110 * sin(l + lp) -
                      55 * sin(2 * F - 2 * D);
    const double lon = L0 + dl * kArcsec;
    const double b = (18520.0 * sin(F + lon - L0 + (412 * sin(2 * F) + 541 * sin(lp)) * kArcsec) -
                      526 * sin(F - 2 * D) + 44 * sin(l + F - 2 * D) - 31 * sin(-l + F - 2 * D) -
                      25 * sin(-2 * l + F) - 23 * sin(lp + F - 2 * D) + 21 * sin(-l + F) +
                      11 * sin(-lp + F - 2 * D)) *
                     kArcsec;
    const double r = 385000.0 - 20905 * cos(l) - 3699 * cos(2 * D - l) - 2956 * cos(2 * D) -
                     570 * cos(2 * l) + 246 * cos(2 * l - 2 * D) - 205 * cos(lp - 2 * D) -
                     171 * cos(l + 2 * D) - 152 * cos(l + lp - 2 * D);
    Vec3 ecl(r * cos(lon) * cos(b), r * sin(lon) * cos(b), r * sin(b));
    return R1(-23.43929111 * kDeg) * ecl;
}

double illumination(const Vec3 &r, const Vec3 &sun_km)
{
    // Apparent radii a (Sun), b (Earth) and their separation c seen from the spacecraft;
    // visible fraction = 1 - overlap area / Sun disc area (circle-circle intersection).
    const Vec3 to_sun = sun_km - r;
    const double a = std::asin(std::min(1.0, kRSun / to_sun.norm()));
    const double b = std::asin(std::min(1.0, kReEarth / r.norm()));
    const double c = std::acos(std::clamp((-r).normalized().dot(to_sun.normalized()), -1.0, 1.0));
    if (c >= a + b)
        return 1.0;
    if (c <= b - a)
        return 0.0; // umbra
    if (c <= a - b)
        return 1.0 - (b * b) / (a * a); // annular
    const double x = (c * c + a * a - b * b) / (2.0 * c);
    const double y = std::sqrt(std::max(0.0, a * a - x * x));
    const double area = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) +
                        b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
    return std::clamp(1.0 - area / (kPi * a * a), 0.0, 1.0);
}

double density_kgm3(double alt_km)
{
    // Vallado (2013) Table 8-4: base altitude km, nominal density kg/m^3, scale height km.
    static const double tab[][3] = {
        {0, 1.225, 7.249},         {25, 3.899e-2, 6.349},    {30, 1.774e-2, 6.682},
        {40, 3.972e-3, 7.554},     {50, 1.057e-3, 8.382},    {60, 3.206e-4, 7.714},
        {70, 8.770e-5, 6.549},     {80, 1.905e-5, 5.799},    {90, 3.396e-6, 5.382},
        {100, 5.297e-7, 5.877},    {110, 9.661e-8, 7.263},   {120, 2.438e-8, 9.473},
        {130, 8.484e-9, 12.636},   {140, 3.845e-9, 16.149},  {150, 2.070e-9, 22.523},
        {180, 5.464e-10, 29.740},  {200, 2.789e-10, 37.105}, {250, 7.248e-11, 45.546},
        {300, 2.418e-11, 53.628},  {350, 9.518e-12, 53.298}, {400, 3.725e-12, 58.515},
        {450, 1.585e-12, 60.828},  {500, 6.967e-13, 63.822}, {600, 1.454e-13, 71.835},
        {700, 3.614e-14, 88.667},  {800, 1.170e-14, 124.64}, {900, 5.245e-15, 181.05},
        {1000, 3.019e-15, 268.00},
    };
    if (alt_km < 0)
        alt_km = 0;
    size_t i = sizeof tab / sizeof tab[0] - 1;
    while (i > 0 && alt_km < tab[i][0])
        i--;
    return tab[i][1] * std::exp(-(alt_km - tab[i][0]) / tab[i][2]);
}

} // namespace tsim
