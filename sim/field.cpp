// Truth geomagnetic field: IGRF-14 through GeographicLib's MagneticModel, with the model files
// that tools/igrf_wmm.py generates from data/igrf/IGRF14.shc at build time (mk/truth.mk). The
// flight IGRF (include/topspin/igrf.h) is not used here: the closed loop judges it
// (sim/judge.cpp, env.flight_* keys in summary.json).
#include <GeographicLib/MagneticModel.hpp>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "physics.hpp"
#include "truth.hpp"

#ifndef TSIM_MAGNETIC_DIR
#define TSIM_MAGNETIC_DIR ""
#endif

namespace tsim
{

namespace
{
const char *const kModel = "igrf14";

bool has_model(const std::filesystem::path &d)
{
    std::error_code ec;
    return !d.empty() && std::filesystem::is_regular_file(d / "igrf14.wmm", ec) &&
           std::filesystem::is_regular_file(d / "igrf14.wmm.cof", ec);
}
} // namespace

std::string TruthField::model_dir()
{
    namespace fs = std::filesystem;
    std::vector<fs::path> tried;
    if (const char *e = std::getenv("TOPSPIN_MAGNETIC_DIR"))
        tried.emplace_back(e);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        tried.push_back(exe.parent_path().parent_path().parent_path() / "gen");
        tried.push_back(exe.parent_path().parent_path() / "gen");
        tried.push_back(exe.parent_path());
    }
    tried.emplace_back(TSIM_MAGNETIC_DIR);
    std::string where;
    for (const auto &d : tried) {
        if (has_model(d))
            return d.string();
        if (!d.empty())
            where += (where.empty() ? "" : ", ") + d.string();
    }
    throw ConfigError("env: the truth field's model files igrf14.wmm and igrf14.wmm.cof are "
                      "not in " +
                      where + " (make builds them into build/gen; or set TOPSPIN_MAGNETIC_DIR)");
}

TruthField::TruthField(int degree) : degree_(degree)
{
    if (degree < 1 || degree > 13)
        throw ConfigError("env.field_degree: must be 1..13");
    try {
        m_ = std::make_unique<GeographicLib::MagneticModel>(
            kModel, model_dir(), GeographicLib::Geocentric::WGS84(), degree, degree);
    } catch (const GeographicLib::GeographicErr &e) {
        throw ConfigError(std::string("env: cannot load the IGRF-14 truth model: ") + e.what());
    }
}

TruthField::~TruthField() = default;

Vec3 TruthField::itrs_nT(double year, const Vec3 &r_itrs_km) const
{
    double bx, by, bz, bxt, byt, bzt;
    m_->FieldGeocentric(year, r_itrs_km.x() * 1e3, r_itrs_km.y() * 1e3, r_itrs_km.z() * 1e3, bx,
                        by, bz, bxt, byt, bzt);
    return Vec3(bx, by, bz);
}

const TruthField &truth_field(int degree)
{
    thread_local std::array<std::unique_ptr<TruthField>, 14> models;
    if (degree < 1 || degree > 13)
        throw ConfigError("env.field_degree: must be 1..13");
    auto &m = models[static_cast<size_t>(degree)];
    if (!m)
        m = std::make_unique<TruthField>(degree);
    return *m;
}

Vec3 field_eci_nT(ts_time_us_t t_us, const Vec3 &r_eci_km, int degree, const Mat3 &A_ecef_eci)
{
    const Vec3 b = truth_field(degree).itrs_nT(decimal_year_utc(t_us), A_ecef_eci * r_eci_km);
    return A_ecef_eci.transpose() * b;
}

} // namespace tsim
