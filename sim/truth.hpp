// Truth environment that the flight code does not share (issue 14, docs/sim.md s4):
// - Earth orientation from ERFA (IAU 2006/2000A, CIO route): GCRS -> ITRS with the Earth
//   rotation angle of UT1 = UTC + env.ut1_utc_s and polar motion (env.polar_x/y_arcsec);
//   the CIP coordinates X, Y, s are evaluated every node_s and interpolated linearly.
// - Sun (eraEpv00) and Moon (eraMoon98), nodes every kEphemNodeS, linear in between; the Sun
//   seen from the spacecraft with light time and aberration.
// - The geomagnetic field from GeographicLib's MagneticModel with the IGRF-14 files that
//   tools/igrf_wmm.py writes into build/gen at build time.
// Onboard time is TT microseconds since J2000 (time.h); ERFA gets two-part Julian dates.
// Nothing here calls the flight environment models (mk/truth.mk checks the objects with nm).
#ifndef TSIM_TRUTH_HPP
#define TSIM_TRUTH_HPP

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core.hpp"

namespace GeographicLib
{
class MagneticModel;
class SphericalHarmonic;
} // namespace GeographicLib

namespace tsim
{

constexpr double kEphemNodeS = 600.0; // Sun/Moon node spacing (docs/sim.md: interpolation error)

// TT two-part Julian date of an onboard time (JD 2451545.0 + days).
void tt_jd(ts_time_us_t t_us, double &d1, double &d2);

struct EopConfig {
    double ut1_utc_s = 0.0;                  // UT1 - UTC, s (|.| < 0.9 by definition)
    double xp_arcsec = 0.0, yp_arcsec = 0.0; // polar motion
    double node_s = 600.0;                   // spacing of the X, Y, s nodes
};

class EarthOrientation
{
  public:
    explicit EarthOrientation(const EopConfig &c = EopConfig());
    const EopConfig &config() const
    {
        return cfg_;
    }
    // v_itrs = A v_gcrs (interpolated X, Y, s; exact ERA and polar motion).
    Mat3 itrs_from_gcrs(ts_time_us_t t_us) const;
    // The same with eraC2t06a at t itself (no interpolation): for tests and the error figure.
    Mat3 itrs_from_gcrs_exact(ts_time_us_t t_us) const;
    // GCRS -> CIRS (bias-precession-nutation, interpolated); its third row is the CIP in GCRS.
    Mat3 cirs_from_gcrs(ts_time_us_t t_us) const;
    Vec3 cip_gcrs(ts_time_us_t t_us) const;
    // UT1 as a two-part JD (date and fraction: the best ERA precision).
    void ut1_jd(ts_time_us_t t_us, double &u1, double &u2) const;

  private:
    struct Node {
        long long k = -(1LL << 62);
        double X = 0, Y = 0, s = 0;
        double tt_minus_ut1_s = 0; // at the node (a leap second in the interval: exact path)
        double rpom[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    };
    const Node &node(long long k) const;
    void interp(ts_time_us_t t_us, double &X, double &Y, double &s, const Node *&n0) const;
    EopConfig cfg_;
    long long node_us_;
    mutable std::array<Node, 4> cache_; // direct-mapped by node index: pure function of t
};

// Decimal year in UTC as the IGRF synthesis counts it: year + (day_of_year - 1 +
// fraction_of_day) / days_in_year (from ERFA's calendar, not from the flight's time code).
double decimal_year_utc(ts_time_us_t t_us);

// Geocentric geometric Sun and Moon in GCRS (km), interpolated between nodes.
Vec3 sun_geo_km(ts_time_us_t t_us);
Vec3 moon_geo_km(ts_time_us_t t_us);
// Exact (eraEpv00 / eraMoon98 at t): for tests and the interpolation figure.
Vec3 sun_geo_km_exact(ts_time_us_t t_us);
Vec3 moon_geo_km_exact(ts_time_us_t t_us);
// Apparent direction of the Sun from a spacecraft at r (GCRS km) moving at v (km/s): light time
// (the Sun's barycentric motion over it) and aberration (Earth's barycentric + spacecraft
// velocity, eraAb). Unit vector. Also the apparent geocentric Sun scaled to its distance
// (aberration of the Earth's motion only), which casts the Earth's shadow.
Vec3 sun_apparent_unit(ts_time_us_t t_us, const Vec3 &r_km, const Vec3 &v_kmps);
Vec3 sun_apparent_geo_km(ts_time_us_t t_us);
// The Moon from r with light time (its geocentric motion over |moon - r| / c), km from Earth.
Vec3 moon_retarded_km(ts_time_us_t t_us, const Vec3 &r_km);

// IGRF-14 through GeographicLib. The model files igrf14.wmm and igrf14.wmm.cof are searched in
// $TOPSPIN_MAGNETIC_DIR, then <exe>/../../gen (build/host/bin -> build/gen), <exe>/../gen,
// then the build directory compiled in. Throws ConfigError when they are missing.
class TruthField
{
  public:
    explicit TruthField(int degree);
    ~TruthField();
    TruthField(const TruthField &) = delete;
    TruthField &operator=(const TruthField &) = delete;
    // Field (nT) in ITRS axes at r (ITRS km), time as a decimal year: one series with the
    // coefficients interpolated to the nearest time node (node_years() apart; sim/field.cpp).
    Vec3 itrs_nT(double year, const Vec3 &r_itrs_km) const;
    // The same from MagneticModel::FieldGeocentric on every call (two series; the reference
    // of the single-series error, test/sim/test_orbit.cpp).
    Vec3 itrs_nT_every_call(double year, const Vec3 &r_itrs_km) const;
    double node_years() const
    {
        return node_yr_;
    }
    int degree() const
    {
        return degree_;
    }
    static std::string model_dir(); // where the files were found (throws when nowhere)

  private:
    void load_series(const std::string &dir);
    void refresh(long long node) const;
    int degree_;
    std::unique_ptr<GeographicLib::MagneticModel> m_;
    double a_ = 0, t0_ = 0, dt0_ = 0, node_yr_ = 0;
    int n_models_ = 0, n_const_ = 0;
    std::vector<std::vector<double>> gs_, hs_; // each coefficient set at the full degree
    mutable std::vector<double> cw_, sw_;      // the coefficients at node_
    mutable long long node_ = 0;
    std::unique_ptr<GeographicLib::SphericalHarmonic> series_;
};

// The model for a degree (1..13), loaded once per process.
const TruthField &truth_field(int degree);

} // namespace tsim

#endif
