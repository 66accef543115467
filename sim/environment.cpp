// Truth environment: Earth orientation (ERFA IAU 2006/2000A), Sun and Moon (ERFA eraEpv00,
// eraMoon98), eclipse with penumbra, atmosphere; the low-precision Montenbruck & Gill series
// stay as an independent cross-check of the ERFA Sun and Moon in test/sim. The field is in
// field.cpp. See sim/truth.hpp for the time scales and the interpolation.
#include <algorithm>
#include <cmath>

#include "physics.hpp"
#include "truth.hpp"

#include <erfa.h>
#include <erfam.h>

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
} // namespace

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

// ---------------------------------------------------------------------------------------------
// ERFA truth: time scales, Earth orientation, Sun and Moon.

namespace
{
constexpr double kUsPerDay = 86400e6;
constexpr double kCkmps = ERFA_CMPS * 1e-3;     // speed of light, km/s
constexpr double kAuKm = ERFA_DAU * 1e-3;       // km
constexpr double kAuPerDayKmps = kAuKm / 86400; // au/day -> km/s

long long floor_div(long long a, long long b)
{
    long long q = a / b;
    return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

Mat3 from_erfa(const double m[3][3])
{
    Mat3 r;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r(i, j) = m[i][j];
    return r;
}

// UTC (two-part JD) of a TT two-part JD; ERFA's status +1 ("dubious year": beyond its leap
// second table's horizon, 5 years after its release) is accepted, -1 is not.
void tt_to_utc(double tt1, double tt2, double &u1, double &u2)
{
    double tai1, tai2;
    eraTttai(tt1, tt2, &tai1, &tai2);
    if (eraTaiutc(tai1, tai2, &u1, &u2) < 0)
        throw ConfigError("truth time: UTC undefined at JD(TT) " + std::to_string(tt1 + tt2));
}

long long tt_us_of_utc_date(int y, int m, int d)
{
    double dj0, dj;
    if (eraCal2jd(y, m, d, &dj0, &dj) != 0)
        throw ConfigError("truth time: bad calendar date " + std::to_string(y));
    double tai1, tai2, tt1, tt2;
    if (eraUtctai(dj0, dj, &tai1, &tai2) < 0)
        throw ConfigError("truth time: UTC undefined in year " + std::to_string(y));
    eraTaitt(tai1, tai2, &tt1, &tt2);
    return std::llround(((tt1 - ERFA_DJ00) + tt2) * kUsPerDay);
}

double tai_minus_utc(int y, int m, int d)
{
    double dat = 0.0;
    if (eraDat(y, m, d, 0.0, &dat) < 0)
        throw ConfigError("truth time: TAI-UTC undefined in year " + std::to_string(y));
    return dat;
}

// Two-node-wide linear interpolation over a direct-mapped cache of node values: the result is
// a pure function of t (the cache only saves work), so callers at different times (frame loop,
// orbit integrator stages) may share it.
template <class V, int N = 4> struct NodeCache {
    long long k[N];
    V v[N];
    NodeCache()
    {
        for (auto &x : k)
            x = -(1LL << 62);
    }
    template <class F> const V &get(long long kk, F make)
    {
        const int i = static_cast<int>(((kk % N) + N) % N);
        if (k[i] != kk) {
            v[i] = make(kk);
            k[i] = kk;
        }
        return v[i];
    }
};

constexpr long long kEphemNodeUs = static_cast<long long>(kEphemNodeS * 1e6);

struct SunNode {
    Vec3 r_km, v_earth_kmps, v_sun_kmps; // geocentric Sun; Earth and Sun barycentric velocity
};
SunNode sun_node_at(ts_time_us_t t_us)
{
    double d1, d2, pvh[2][3], pvb[2][3];
    tt_jd(t_us, d1, d2); // TDB - TT < 2 ms: TT is used as TDB (Sun moves 0.00008 arcsec in it)
    (void)eraEpv00(d1, d2, pvh, pvb); // +1 outside 1900-2100: still the series' best value
    SunNode n;
    for (int i = 0; i < 3; i++) {
        n.r_km[i] = -pvh[0][i] * kAuKm;
        n.v_earth_kmps[i] = pvb[1][i] * kAuPerDayKmps;
        n.v_sun_kmps[i] = (pvb[1][i] - pvh[1][i]) * kAuPerDayKmps;
    }
    return n;
}
struct MoonNode {
    Vec3 r_km, v_kmps;
};
MoonNode moon_node_at(ts_time_us_t t_us)
{
    double d1, d2, pv[2][3];
    tt_jd(t_us, d1, d2);
    eraMoon98(d1, d2, pv);
    MoonNode n;
    for (int i = 0; i < 3; i++) {
        n.r_km[i] = pv[0][i] * kAuKm;
        n.v_kmps[i] = pv[1][i] * kAuPerDayKmps;
    }
    return n;
}

SunNode mix(const SunNode &a, const SunNode &b, double f)
{
    return SunNode{a.r_km + f * (b.r_km - a.r_km),
                   a.v_earth_kmps + f * (b.v_earth_kmps - a.v_earth_kmps),
                   a.v_sun_kmps + f * (b.v_sun_kmps - a.v_sun_kmps)};
}
MoonNode mix(const MoonNode &a, const MoonNode &b, double f)
{
    return MoonNode{a.r_km + f * (b.r_km - a.r_km), a.v_kmps + f * (b.v_kmps - a.v_kmps)};
}

// Linear between the ephemeris nodes that bracket t.
template <class V> V interp_nodes(NodeCache<V> &cache, ts_time_us_t t_us, V (*at)(ts_time_us_t))
{
    const long long k = floor_div(t_us, kEphemNodeUs);
    const double f = static_cast<double>(t_us - k * kEphemNodeUs) / kEphemNodeUs;
    auto make = [at](long long kk) { return at(kk * kEphemNodeUs); };
    const V a = cache.get(k, make);
    return mix(a, cache.get(k + 1, make), f);
}
SunNode sun_interp(ts_time_us_t t_us)
{
    thread_local NodeCache<SunNode> cache;
    return interp_nodes(cache, t_us, sun_node_at);
}
MoonNode moon_interp(ts_time_us_t t_us)
{
    thread_local NodeCache<MoonNode> cache;
    return interp_nodes(cache, t_us, moon_node_at);
}

// Light-time corrected (the Sun's barycentric motion) and aberrated direction of the Sun from
// an observer at r (geocentric) with barycentric velocity v_obs.
Vec3 sun_apparent(const SunNode &s, const Vec3 &r_km, const Vec3 &v_obs_kmps, double &dist_km)
{
    Vec3 p = s.r_km - r_km;
    p -= (p.norm() / kCkmps) * s.v_sun_kmps; // the Sun at t - tau, the observer at t
    dist_km = p.norm();
    double pn[3] = {p.x() / dist_km, p.y() / dist_km, p.z() / dist_km};
    double v[3] = {v_obs_kmps.x() / kCkmps, v_obs_kmps.y() / kCkmps, v_obs_kmps.z() / kCkmps};
    const double bm1 = std::sqrt(1.0 - (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    double out[3];
    eraAb(pn, v, dist_km / kAuKm, bm1, out);
    return Vec3(out[0], out[1], out[2]);
}
} // namespace

void tt_jd(ts_time_us_t t_us, double &d1, double &d2)
{
    // split at whole days so that d2 is a small fraction-carrying number
    const long long day = floor_div(t_us, 86400000000LL);
    d1 = ERFA_DJ00 + static_cast<double>(day);
    d2 = static_cast<double>(t_us - day * 86400000000LL) / kUsPerDay;
}

double decimal_year_utc(ts_time_us_t t_us)
{
    // Year boundaries (UTC midnight, Jan 1 and Jul 1, as TT us) and TAI-UTC in each half are
    // cached; within a year the UTC seconds since Jan 1 are the TT ones minus the leap seconds
    // inserted since (only at the end of June or December).
    struct Year {
        int y = 0;
        long long jan1 = 1, jul1 = 0, next = 0;
        double dat_jan1 = 0, dat_jul1 = 0;
        double days = 365;
    };
    thread_local Year c;
    if (!(t_us >= c.jan1 && t_us < c.next)) {
        int y = 2000 + static_cast<int>(std::floor(static_cast<double>(t_us) / 31557600e6));
        while (tt_us_of_utc_date(y, 1, 1) > t_us)
            y--;
        while (tt_us_of_utc_date(y + 1, 1, 1) <= t_us)
            y++;
        c.y = y;
        c.jan1 = tt_us_of_utc_date(y, 1, 1);
        c.jul1 = tt_us_of_utc_date(y, 7, 1);
        c.next = tt_us_of_utc_date(y + 1, 1, 1);
        c.dat_jan1 = tai_minus_utc(y, 1, 1);
        c.dat_jul1 = tai_minus_utc(y, 7, 1);
        double a0, a1, b0, b1;
        eraCal2jd(y, 1, 1, &a0, &a1);
        eraCal2jd(y + 1, 1, 1, &b0, &b1);
        c.days = (b0 - a0) + (b1 - a1);
    }
    const double leap = t_us >= c.jul1 ? c.dat_jul1 - c.dat_jan1 : 0.0;
    const double utc_s = static_cast<double>(t_us - c.jan1) * 1e-6 - leap;
    return c.y + utc_s / (c.days * 86400.0);
}

EarthOrientation::EarthOrientation(const EopConfig &c)
    : cfg_(c), node_us_(std::llround(c.node_s * 1e6))
{
    if (!(c.node_s >= 1.0 && c.node_s <= 86400.0))
        throw ConfigError("env.orientation_node_s: must be in [1, 86400] s");
    if (!(std::fabs(c.ut1_utc_s) <= 0.9))
        throw ConfigError("env.ut1_utc_s: must be in [-0.9, 0.9] s");
    if (!(std::fabs(c.xp_arcsec) <= 2.0 && std::fabs(c.yp_arcsec) <= 2.0))
        throw ConfigError("env.polar_x_arcsec, env.polar_y_arcsec: must be in [-2, 2] arcsec");
}

const EarthOrientation::Node &EarthOrientation::node(long long k) const
{
    const int i = static_cast<int>(((k % 4) + 4) % 4);
    Node &n = cache_[i];
    if (n.k == k)
        return n;
    const ts_time_us_t t = k * node_us_;
    double tt1, tt2, u1, u2, ut1a, ut1b;
    tt_jd(t, tt1, tt2);
    eraXys06a(tt1, tt2, &n.X, &n.Y, &n.s);
    tt_to_utc(tt1, tt2, u1, u2);
    if (eraUtcut1(u1, u2, cfg_.ut1_utc_s, &ut1a, &ut1b) < 0)
        throw ConfigError("truth time: UT1 undefined");
    n.tt_minus_ut1_s = ((tt1 - ut1a) + (tt2 - ut1b)) * 86400.0;
    eraPom00(cfg_.xp_arcsec * ERFA_DAS2R, cfg_.yp_arcsec * ERFA_DAS2R, eraSp00(tt1, tt2), n.rpom);
    n.k = k;
    return n;
}

void EarthOrientation::interp(ts_time_us_t t_us, double &X, double &Y, double &s,
                              const Node *&n0) const
{
    const long long k = floor_div(t_us, node_us_);
    const double f = static_cast<double>(t_us - k * node_us_) / static_cast<double>(node_us_);
    const Node &a = node(k), &b = node(k + 1); // k and k + 1 never share a cache slot
    X = a.X + f * (b.X - a.X);
    Y = a.Y + f * (b.Y - a.Y);
    s = a.s + f * (b.s - a.s);
    n0 = &a;
}

void EarthOrientation::ut1_jd(ts_time_us_t t_us, double &u1, double &u2) const
{
    const long long k = floor_div(t_us, node_us_);
    const double d0 = node(k).tt_minus_ut1_s, d1 = node(k + 1).tt_minus_ut1_s;
    double tt1, tt2;
    tt_jd(t_us, tt1, tt2);
    if (std::fabs(d1 - d0) < 1e-7) { // no leap second between the nodes
        u1 = tt1;
        u2 = tt2 - d0 / 86400.0;
        return;
    }
    double c1, c2;
    tt_to_utc(tt1, tt2, c1, c2);
    if (eraUtcut1(c1, c2, cfg_.ut1_utc_s, &u1, &u2) < 0)
        throw ConfigError("truth time: UT1 undefined");
}

Mat3 EarthOrientation::cirs_from_gcrs(ts_time_us_t t_us) const
{
    double X, Y, s, rc2i[3][3];
    const Node *n0 = nullptr;
    interp(t_us, X, Y, s, n0);
    eraC2ixys(X, Y, s, rc2i);
    return from_erfa(rc2i);
}

Vec3 EarthOrientation::cip_gcrs(ts_time_us_t t_us) const
{
    double X, Y, s;
    const Node *n0 = nullptr;
    interp(t_us, X, Y, s, n0);
    return Vec3(X, Y, std::sqrt(std::max(0.0, 1.0 - X * X - Y * Y)));
}

Mat3 EarthOrientation::itrs_from_gcrs(ts_time_us_t t_us) const
{
    double X, Y, s, rc2i[3][3], rc2t[3][3], u1, u2;
    const Node *n0 = nullptr;
    interp(t_us, X, Y, s, n0);
    double rpom[3][3];
    std::copy(&n0->rpom[0][0], &n0->rpom[0][0] + 9, &rpom[0][0]);
    eraC2ixys(X, Y, s, rc2i);
    ut1_jd(t_us, u1, u2);
    eraC2tcio(rc2i, eraEra00(u1, u2), rpom, rc2t);
    return from_erfa(rc2t);
}

Mat3 EarthOrientation::itrs_from_gcrs_exact(ts_time_us_t t_us) const
{
    double tt1, tt2, c1, c2, u1, u2, rc2t[3][3];
    tt_jd(t_us, tt1, tt2);
    tt_to_utc(tt1, tt2, c1, c2);
    if (eraUtcut1(c1, c2, cfg_.ut1_utc_s, &u1, &u2) < 0)
        throw ConfigError("truth time: UT1 undefined");
    eraC2t06a(tt1, tt2, u1, u2, cfg_.xp_arcsec * ERFA_DAS2R, cfg_.yp_arcsec * ERFA_DAS2R, rc2t);
    return from_erfa(rc2t);
}

Vec3 sun_geo_km(ts_time_us_t t_us)
{
    return sun_interp(t_us).r_km;
}
Vec3 moon_geo_km(ts_time_us_t t_us)
{
    return moon_interp(t_us).r_km;
}
Vec3 sun_geo_km_exact(ts_time_us_t t_us)
{
    return sun_node_at(t_us).r_km;
}
Vec3 moon_geo_km_exact(ts_time_us_t t_us)
{
    return moon_node_at(t_us).r_km;
}

Vec3 sun_apparent_unit(ts_time_us_t t_us, const Vec3 &r_km, const Vec3 &v_kmps)
{
    const SunNode s = sun_interp(t_us);
    double d;
    return sun_apparent(s, r_km, s.v_earth_kmps + v_kmps, d);
}

Vec3 sun_apparent_geo_km(ts_time_us_t t_us)
{
    const SunNode s = sun_interp(t_us);
    double d;
    const Vec3 u = sun_apparent(s, Vec3::Zero(), s.v_earth_kmps, d);
    return d * u;
}

Vec3 moon_retarded_km(ts_time_us_t t_us, const Vec3 &r_km)
{
    const MoonNode m = moon_interp(t_us);
    return m.r_km - ((m.r_km - r_km).norm() / kCkmps) * m.v_kmps;
}

// Truth Sun and Moon for the orbit's third-body gravity (geometric, geocentric).
Vec3 sun_truth_eci_km(ts_time_us_t t_us)
{
    return sun_geo_km(t_us);
}
Vec3 moon_truth_eci_km(ts_time_us_t t_us)
{
    return moon_geo_km(t_us);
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
