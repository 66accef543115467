// Flight environment models judged by the closed loop (sim/judge.hpp, docs/sim.md s4c).
#include <algorithm>
#include <cmath>

#include "judge.hpp"

extern "C" {
#include "topspin/ephem.h"
#include "topspin/igrf.h"
}

namespace tsim
{

namespace
{
double angle_deg(const Vec3 &a, const Vec3 &b)
{
    // atan2 form: exact near 0 (acos loses ~1e-8 rad)
    return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg;
}
double param(const std::vector<std::pair<std::string, double>> &p, const char *key, double def)
{
    double v = def;
    for (const auto &e : p) // the application takes the last one
        if (e.first == key)
            v = e.second;
    return v;
}
} // namespace

int FlightEnvJudge::flight_field_degree(const std::string &app,
                                        const std::vector<std::pair<std::string, double>> &params)
{
    if (app == "interball")
        return static_cast<int>(param(params, "tos.field_degree", 8));
    if (app == "rosat")
        return static_cast<int>(param(params, "field_degree", 8));
    return TS_IGRF_NMAX;
}

void FlightEnvJudge::configure(const std::string &app,
                               const std::vector<std::pair<std::string, double>> &params,
                               int degree, double interval_s)
{
    if (degree < 0 || degree > TS_IGRF_NMAX)
        throw ConfigError("env.flight_field_degree: must be 0 (the application's) or 1..13");
    if (!(interval_s >= 0.0))
        throw ConfigError("env.flight_check_interval_s: must be >= 0 (0: off)");
    degree_ = degree > 0 ? degree : flight_field_degree(app, params);
    geocentric_sun_ = app == "rosat";
    every_us_ = std::llround(interval_s * 1e6);
    started_ = false;
    n_field_ = n_sun_ = 0;
    field_nT_ = field_deg_ = field_rms_acc_ = sun_deg_ = 0.0;
}

void FlightEnvJudge::observe(const Env &e)
{
    if (every_us_ <= 0 || (started_ && e.t_us < next_us_))
        return;
    next_us_ = (started_ ? next_us_ : e.t_us) + every_us_;
    started_ = true;
    const double r[3] = {e.r_eci_km.x(), e.r_eci_km.y(), e.r_eci_km.z()};
    if (degree_ > 0) {
        double b[3];
        const ts_status_t st =
            ts_igrf_eci(&ts_igrf14_model, e.t_us, static_cast<unsigned>(degree_), r, b);
        const Vec3 bf(b[0], b[1], b[2]);
        if ((st == TS_OK || st == TS_ERR_LIMIT) && bf.allFinite()) {
            const double d = (bf - e.b_eci_nT).norm();
            field_nT_ = std::max(field_nT_, d);
            field_rms_acc_ += d * d;
            field_deg_ = std::max(field_deg_, angle_deg(bf, e.b_eci_nT));
            n_field_++;
        }
    }
    Vec3 s;
    if (geocentric_sun_) {
        double u[3];
        ts_sun_eci(e.t_us, u, nullptr);
        s = Vec3(u[0], u[1], u[2]);
    } else {
        double p[3];
        ts_sun_pos_eci(e.t_us, p);
        s = Vec3(p[0], p[1], p[2]) - e.r_eci_km;
    }
    if (s.allFinite() && s.norm() > 0) {
        sun_deg_ = std::max(sun_deg_, angle_deg(s, e.sun_eci_unit));
        n_sun_++;
    }
}

void FlightEnvJudge::summary(Summary &out) const
{
    const double nan = std::nan("");
    out.num("env.flight_field_degree", degree_);
    out.num("env.flight_field_samples", static_cast<double>(n_field_));
    out.num("env.flight_field_err_max_nT", n_field_ ? field_nT_ : nan);
    out.num("env.flight_field_err_rms_nT",
            n_field_ ? std::sqrt(field_rms_acc_ / static_cast<double>(n_field_)) : nan);
    out.num("env.flight_field_err_max_deg", n_field_ ? field_deg_ : nan);
    out.num("env.flight_sun_samples", static_cast<double>(n_sun_));
    out.num("env.flight_sun_err_max_deg", n_sun_ ? sun_deg_ : nan);
}

} // namespace tsim
