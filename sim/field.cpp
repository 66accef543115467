// Truth geomagnetic field: IGRF-14 through GeographicLib's MagneticModel, with the model files
// that tools/igrf_wmm.py generates from data/igrf/IGRF14.shc at build time (mk/truth.mk). The
// flight IGRF (include/topspin/igrf.h) is not used here: the closed loop judges it
// (sim/judge.cpp, env.flight_* keys in summary.json).
//
// Speed (issue 14): MagneticModel::FieldGeocentric sums two spherical-harmonic series on every
// call (the snapshot before t and the next snapshot or the secular variation) and interpolates
// the two results. The field is linear in the coefficients, so the same value comes from one
// series whose coefficients are that interpolation, made at a time node: TruthField reads the
// same .cof file with GeographicLib's own reader, and refreshes the interpolated coefficients
// when t leaves the current node's cell (nodes every DeltaEpoch / ceil(DeltaEpoch * 8766) years,
// 1.0 h for IGRF's 5-year snapshots; the field of t uses the nearest node's coefficients).
// Error against the every-call MagneticModel: |dB/dt| x half a node spacing (IGRF secular
// variation <= ~200 nT/yr at the surface -> <= 0.011 nT); measured in test/sim/test_orbit.cpp
// (truth_field_single_series_matches_magneticmodel) and docs/sim.md s6.
#include <GeographicLib/MagneticModel.hpp>
#include <GeographicLib/SphericalEngine.hpp>
#include <GeographicLib/SphericalHarmonic.hpp>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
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
    const std::string dir = model_dir();
    try {
        m_ = std::make_unique<GeographicLib::MagneticModel>(
            kModel, dir, GeographicLib::Geocentric::WGS84(), degree, degree);
    } catch (const GeographicLib::GeographicErr &e) {
        throw ConfigError(std::string("env: cannot load the IGRF-14 truth model: ") + e.what());
    }
    load_series(dir);
}

TruthField::~TruthField() = default;

void TruthField::load_series(const std::string &dir)
{
    using GeographicLib::SphericalEngine;
    // the metadata MagneticModel read (it does not expose the epochs): "KEY value" lines
    const std::string meta = dir + "/" + kModel + ".wmm";
    std::ifstream ms(meta);
    std::string line, id;
    int n_models = -1, n_const = 0;
    double t0 = NAN, dt0 = NAN;
    while (std::getline(ms, line)) {
        std::istringstream ls(line);
        std::string k;
        ls >> k;
        if (k == "NumModels")
            ls >> n_models;
        else if (k == "NumConstants")
            ls >> n_const;
        else if (k == "Epoch")
            ls >> t0;
        else if (k == "DeltaEpoch")
            ls >> dt0;
        else if (k == "Radius")
            ls >> a_;
        else if (k == "ID")
            ls >> id;
    }
    if (n_models < 1 || n_const < 0 || !(dt0 > 0) || !std::isfinite(t0) || !(a_ > 0) ||
        id.size() != 8)
        throw ConfigError("env: " + meta + ": NumModels, Epoch, DeltaEpoch, Radius or ID missing");
    t0_ = t0;
    dt0_ = dt0;
    n_models_ = n_models;
    node_yr_ = dt0 / std::ceil(dt0 * 8766.0);
    // the coefficient sets, read by GeographicLib's reader truncated to the degree as
    // MagneticModel does, each laid out at the full degree (zeros where a set stops earlier)
    const int D = degree_;
    const auto csize = static_cast<size_t>(SphericalEngine::coeff::Csize(D, D));
    const auto ssize = static_cast<size_t>(SphericalEngine::coeff::Ssize(D, D));
    const std::string cof = meta + ".cof";
    std::ifstream cs(cof, std::ios::binary);
    char hdr[8];
    if (!cs.read(hdr, 8) || std::string(hdr, 8) != id)
        throw ConfigError("env: " + cof + ": no header or ID mismatch");
    const auto idx = [](int N, int n, int m) { return m * N - m * (m - 1) / 2 + n; };
    const int sets = n_models + 1 + n_const;
    gs_.assign(static_cast<size_t>(sets), std::vector<double>(csize, 0.0));
    hs_.assign(static_cast<size_t>(sets), std::vector<double>(ssize, 0.0));
    try {
        for (int i = 0; i < sets; i++) {
            int N = D, M = D;
            std::vector<double> C, S;
            SphericalEngine::coeff::readcoeffs(cs, N, M, C, S, true);
            for (int m = 0; m <= M; m++)
                for (int n = m; n <= N; n++) {
                    gs_[i][static_cast<size_t>(idx(D, n, m))] =
                        C[static_cast<size_t>(idx(N, n, m))];
                    if (m > 0)
                        hs_[i][static_cast<size_t>(idx(D, n, m) - (D + 1))] =
                            S[static_cast<size_t>(idx(N, n, m) - (N + 1))];
                }
        }
    } catch (const GeographicLib::GeographicErr &e) {
        throw ConfigError("env: " + cof + ": " + e.what());
    }
    n_const_ = n_const;
    cw_.assign(csize, 0.0);
    sw_.assign(ssize, 0.0);
    // cw_/sw_ are never resized again: the series refers to their storage
    series_ = std::make_unique<GeographicLib::SphericalHarmonic>(
        cw_, sw_, D, a_, GeographicLib::SphericalHarmonic::SCHMIDT);
    node_ = std::numeric_limits<long long>::min();
}

void TruthField::refresh(long long node) const
{
    // MagneticModel's interpolation in time, applied to the coefficients at the node's time
    double t = static_cast<double>(node) * node_yr_;
    const int n = std::max(std::min(static_cast<int>(std::floor(t / dt0_)), n_models_ - 1), 0);
    const bool interpolate = n + 1 < n_models_;
    t -= n * dt0_;
    const auto &g0 = gs_[static_cast<size_t>(n)], &g1 = gs_[static_cast<size_t>(n + 1)];
    const auto &h0 = hs_[static_cast<size_t>(n)], &h1 = hs_[static_cast<size_t>(n + 1)];
    for (size_t k = 0; k < cw_.size(); k++)
        cw_[k] = g0[k] + t * (interpolate ? (g1[k] - g0[k]) / dt0_ : g1[k]);
    for (size_t k = 0; k < sw_.size(); k++)
        sw_[k] = h0[k] + t * (interpolate ? (h1[k] - h0[k]) / dt0_ : h1[k]);
    if (n_const_ > 0) {
        const auto &gc = gs_[static_cast<size_t>(n_models_ + 1)];
        const auto &hc = hs_[static_cast<size_t>(n_models_ + 1)];
        for (size_t k = 0; k < cw_.size(); k++)
            cw_[k] += gc[k];
        for (size_t k = 0; k < sw_.size(); k++)
            sw_[k] += hc[k];
    }
    node_ = node;
}

Vec3 TruthField::itrs_nT(double year, const Vec3 &r_itrs_km) const
{
    const auto node = static_cast<long long>(std::llround((year - t0_) / node_yr_));
    if (node != node_)
        refresh(node);
    double gx, gy, gz;
    (*series_)(r_itrs_km.x() * 1e3, r_itrs_km.y() * 1e3, r_itrs_km.z() * 1e3, gx, gy, gz);
    return Vec3(-a_ * gx, -a_ * gy, -a_ * gz);
}

Vec3 TruthField::itrs_nT_every_call(double year, const Vec3 &r_itrs_km) const
{
    double bx, by, bz, bxt, byt, bzt;
    m_->FieldGeocentric(year, r_itrs_km.x() * 1e3, r_itrs_km.y() * 1e3, r_itrs_km.z() * 1e3, bx, by,
                        bz, bxt, byt, bzt);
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
