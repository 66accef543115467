// ROSAT closed-loop scenario harness (C++17 + Eigen): truth physics, ROSAT-specific sensors and
// actuators (four wheels, three unloading coils that disturb the magnetometer, degraded x and
// skewed s gyro, one two-axis sun sensor on -x), the flight application "rosat" linked in, and
// the accuracy metrics under "rosat." in summary.json.
//
// Written while the project simulator (issue 3) was not yet on main: it is self-contained and
// keeps the topspin-sim command line (SCENARIO.ini --out DIR [--duration S] [--seed N]
// [--set sec.key=value ...]). Truth models (docs/rosat.md s6):
//  - circular Keplerian orbit (attitude needs no better), low-precision solar ephemeris
//    (Astronomical Almanac), cylindrical Earth shadow;
//  - geomagnetic field: IGRF-14 degree 13 (flight synthesis, include/topspin/igrf.h) as truth; the
//    onboard model is a frozen IGRF epoch at degree 8 turned by model_err_deg (paper: ~1 deg);
//  - rigid body J w' = T - w x (J w + h) - h', wheels h_j' = tau_j, coil torque m x B, gravity
//    gradient; fixed-step RK4 at the 10 Hz minor frame with actuator commands held.
// Compiled only by mk/rosat.mk (-DTOPSPIN_ROSAT_STANDALONE): the project simulator links every
// sim/models/*.cpp into topspin-sim, where this file is empty.
#ifdef TOPSPIN_ROSAT_STANDALONE
#include <Eigen/Dense>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

extern "C" {
#include "topspin/igrf.h"
#include "topspin/math.h"
#include "topspin/app_rosat.h"
#include "topspin/time.h"
}

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kD2R = kPi / 180.0;
constexpr double kMu = 398600.4418;  // km^3/s^2
constexpr double kRe = 6378.137;     // km
constexpr double kOmegaE = 7.2921150e-5;

// ---------------------------------------------------------------- scenario file
struct Scenario {
    std::map<std::string, std::string> kv;  // "section.key" -> value
    std::map<std::string, std::string> where;

    bool has(const std::string &k) const { return kv.count(k) != 0; }
    double num(const std::string &k) const
    {
        auto it = kv.find(k);
        if (it == kv.end()) {
            std::cerr << "rosat-sim: missing key " << k << "\n";
            std::exit(2);
        }
        char *end = nullptr;
        errno = 0;
        double v = std::strtod(it->second.c_str(), &end);
        if (errno || end == it->second.c_str() || *end != '\0' || !std::isfinite(v)) {
            std::cerr << "rosat-sim: " << where.at(k) << ": bad number for " << k << ": '"
                      << it->second << "'\n";
            std::exit(2);
        }
        return v;
    }
    Vector3d vec(const std::string &k) const
    {
        std::istringstream is(kv.at(k));
        Vector3d v;
        if (!(is >> v[0] >> v[1] >> v[2])) {
            std::cerr << "rosat-sim: " << where.at(k) << ": " << k << " needs 3 numbers\n";
            std::exit(2);
        }
        return v;
    }
};

std::string trim(const std::string &s)
{
    size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

Scenario load(const std::string &path)
{
    std::ifstream f(path);
    if (!f) {
        std::cerr << "rosat-sim: cannot open " << path << "\n";
        std::exit(2);
    }
    Scenario sc;
    std::string line, sec;
    for (int n = 1; std::getline(f, line); n++) {
        auto c = line.find_first_of("#;");
        line = trim(c == std::string::npos ? line : line.substr(0, c));
        if (line.empty())
            continue;
        if (line.front() == '[' && line.back() == ']') {
            sec = trim(line.substr(1, line.size() - 2));
            continue;
        }
        auto eq = line.find('=');
        if (eq == std::string::npos || sec.empty()) {
            std::cerr << "rosat-sim: " << path << ":" << n << ": expected key = value\n";
            std::exit(2);
        }
        std::string k = sec + "." + trim(line.substr(0, eq));
        sc.kv[k] = trim(line.substr(eq + 1));
        sc.where[k] = path + ":" + std::to_string(n);
    }
    return sc;
}

// ---------------------------------------------------------------- environment
Vector3d sun_eci(double jd_tt)
{
    // Astronomical Almanac low-precision Sun (0.01 deg), mean equator and equinox of date.
    double n = jd_tt - 2451545.0;
    double L = std::fmod(280.460 + 0.9856474 * n, 360.0) * kD2R;
    double g = std::fmod(357.528 + 0.9856003 * n, 360.0) * kD2R;
    double lam = L + (1.915 * std::sin(g) + 0.020 * std::sin(2 * g)) * kD2R;
    double eps = (23.439 - 0.0000004 * n) * kD2R;
    return Vector3d(std::cos(lam), std::cos(eps) * std::sin(lam), std::sin(eps) * std::sin(lam));
}

bool in_shadow(const Vector3d &r, const Vector3d &s)
{
    double a = r.dot(s);
    return a < 0 && (r - a * s).norm() < kRe;
}

// Truth: IGRF-14 at degree 13 for the current date. Onboard model (ROSAT: "8th order, based on
// recent IGRF updates, accuracy ca. 1 deg"): the IGRF of model_epoch_yr, frozen (stale
// coefficients, no secular variation), truncated at model_degree, optionally turned by
// model_err_deg about a slowly wandering axis. Both use the same ECI -> ECEF rotation (ERA).
struct Field {
    ts_igrf_model_t model{};
    double year_now = 2026.0, model_year = 2026.0;
    unsigned model_degree = 8;
    double model_err = 0.0;
    double gmst0 = 0.0;

    Matrix3d ecef_eci(double t_s) const
    {
        return Eigen::AngleAxisd(-(gmst0 + kOmegaE * t_s), Vector3d::UnitZ()).toRotationMatrix();
    }
    Vector3d eval(const ts_igrf_model_t &m, double year, unsigned deg, const Vector3d &r_km,
                  double t_s) const
    {
        Matrix3d R = ecef_eci(t_s);
        Vector3d re = R * r_km, be;
        (void)ts_igrf_ecef(&m, year, deg, re.data(), be.data());
        return R.transpose() * be;
    }
    Vector3d truth(const Vector3d &r_km, double t_s) const
    {
        return eval(ts_igrf14_model, year_now + t_s / (365.25 * 86400.0), 13, r_km, t_s);
    }
    Vector3d model_field(const Vector3d &r_km, double t_s) const
    {
        Vector3d b = eval(model, model_year, model_degree, r_km, t_s);
        Vector3d ax(std::cos(t_s / 1500.0), std::sin(t_s / 2300.0), 0.4);
        return Eigen::AngleAxisd(model_err, ax.normalized()) * b;
    }
};

struct Orbit {
    double a, inc, raan, argp, ma0, n;
    void at(double t, Vector3d &r, Vector3d &v) const
    {
        double u = argp + ma0 + n * t;  // circular: true = mean anomaly
        Vector3d p(std::cos(u), std::sin(u), 0), q(-std::sin(u), std::cos(u), 0);
        Matrix3d R = (Eigen::AngleAxisd(raan, Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(inc, Vector3d::UnitX()))
                         .toRotationMatrix();
        r = a * (R * p);
        v = a * n * (R * q);
    }
};

// ---------------------------------------------------------------- truth state
// q_be: Eigen quaternion of the ACTIVE rotation eci -> body axes, i.e. v_b = q_be^-1 v_e... we
// keep the passive DCM A_be (v_b = A_be v_e) explicitly to avoid convention slips.
struct Truth {
    Matrix3d A;  // body <- eci
    Vector3d w;  // body rate, rad/s
    double h[4]; // wheel momenta, Nms
};

Matrix3d skew(const Vector3d &v)
{
    Matrix3d S;
    S << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
    return S;
}

void to_ts_quat(const Matrix3d &A, double q[4])
{
    ts_m3_t m;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m.m[i][j] = A(i, j);
    ts_dcm_to_quat(q, &m);
}

Matrix3d from_ts_quat(const double q[4])
{
    ts_m3_t m;
    ts_quat_to_dcm(&m, q);
    Matrix3d A;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            A(i, j) = m.m[i][j];
    return A;
}

double angle_between(const Matrix3d &A, const Matrix3d &B)
{
    Matrix3d E = A * B.transpose();
    double c = std::max(-1.0, std::min(1.0, 0.5 * (E.trace() - 1.0)));
    return std::acos(c);
}

Matrix3d orthonormalize(const Matrix3d &A)
{
    Eigen::JacobiSVD<Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    return svd.matrixU() * svd.matrixV().transpose();
}

struct Sim {
    Scenario sc;
    Matrix3d J, Jinv;
    Vector3d wheel_axis[4];
    double wheel_J = 0.2;
    Orbit orb;
    Field field;
    double t0_jd;
    ts_time_us_t t0_us;
    std::mt19937_64 rng;
    std::normal_distribution<double> N01{0.0, 1.0};
    // sensor parameters
    Vector3d gyro_axis[2];
    double gyro_bias[2], gyro_sf[2], gyro_noise;
    double mag_noise, coil_coupling;
    Vector3d mag_bias;
    double sun_noise, sun_fov;
    Matrix3d sun_misalign;

    void derivs(const Truth &x, const double tau[4], const Vector3d &T_ext, Matrix3d &dA,
                Vector3d &dw, double dh[4]) const
    {
        Vector3d hw = Vector3d::Zero(), hdot = Vector3d::Zero();
        for (int j = 0; j < 4; j++) {
            hw += x.h[j] * wheel_axis[j];
            hdot += tau[j] * wheel_axis[j];
            dh[j] = tau[j];
        }
        dw = Jinv * (T_ext - x.w.cross(J * x.w + hw) - hdot);
        dA = -skew(x.w) * x.A;
    }

    void rk4(Truth &x, const double tau[4], const Vector3d &T_ext, double dt) const
    {
        Truth k = x;
        Matrix3d dA[4];
        Vector3d dw[4];
        double dh[4][4];
        const double c[4] = {0, 0.5, 0.5, 1.0};
        for (int s = 0; s < 4; s++) {
            if (s > 0) {
                k.A = x.A + c[s] * dt * dA[s - 1];
                k.w = x.w + c[s] * dt * dw[s - 1];
                for (int j = 0; j < 4; j++)
                    k.h[j] = x.h[j] + c[s] * dt * dh[s - 1][j];
            }
            derivs(k, tau, T_ext, dA[s], dw[s], dh[s]);
        }
        x.A = orthonormalize(x.A + dt / 6 * (dA[0] + 2 * dA[1] + 2 * dA[2] + dA[3]));
        x.w += dt / 6 * (dw[0] + 2 * dw[1] + 2 * dw[2] + dw[3]);
        for (int j = 0; j < 4; j++)
            x.h[j] += dt / 6 * (dh[0][j] + 2 * dh[1][j] + 2 * dh[2][j] + dh[3][j]);
    }
};

struct Metrics {
    double sun_max = 0, ecl_end_max = 0, excursion_max = 0, mag_sq = 0;
    long mag_n = 0;
    double unobs_time = 0, eclipse_time = 0, sun_time = 0;
    int eclipses = 0;
    double max_eclipse_s = 0;
    double unobs_truth_time = 0;
    double model_err_sum = 0, model_err_max = 0;
    long model_n = 0;
};

void mkdir_p(const std::string &d)
{
    std::string acc;
    std::stringstream ss(d);
    std::string part;
    if (!d.empty() && d[0] == '/')
        acc = "/";
    while (std::getline(ss, part, '/')) {
        if (part.empty())
            continue;
        acc += part + "/";
        mkdir(acc.c_str(), 0775);
    }
}

}  // namespace

int main(int argc, char **argv)
{
    std::string scen, out;
    std::vector<std::string> sets;
    double duration = -1;
    long seed = -1;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        auto need = [&](const char *what) {
            if (i + 1 >= argc) {
                std::cerr << "rosat-sim: " << what << " needs a value\n";
                std::exit(2);
            }
            return std::string(argv[++i]);
        };
        if (a == "--out")
            out = need("--out");
        else if (a == "--duration")
            duration = std::atof(need("--duration").c_str());
        else if (a == "--seed")
            seed = std::atol(need("--seed").c_str());
        else if (a == "--set")
            sets.push_back(need("--set"));
        else if (!a.empty() && a[0] != '-' && scen.empty())
            scen = a;
        else {
            std::cerr << "usage: topspin-rosat-sim SCENARIO.ini --out DIR [--duration S] "
                         "[--seed N] [--set sec.key=value ...]\n";
            return 2;
        }
    }
    if (scen.empty() || out.empty()) {
        std::cerr << "usage: topspin-rosat-sim SCENARIO.ini --out DIR [--duration S] [--seed N] "
                     "[--set sec.key=value ...]\n";
        return 2;
    }
    Sim S;
    S.sc = load(scen);
    for (auto &s : sets) {
        auto eq = s.find('=');
        if (eq == std::string::npos || s.find('.') > eq) {
            std::cerr << "rosat-sim: --set " << s << ": expected sec.key=value\n";
            return 2;
        }
        std::string k = s.substr(0, eq);
        if (!S.sc.has(k)) {
            std::cerr << "rosat-sim: --set " << s << ": unknown key " << k << "\n";
            return 2;
        }
        S.sc.kv[k] = s.substr(eq + 1);
        S.sc.where[k] = "--set";
    }
    const Scenario &sc = S.sc;
    if (duration < 0)
        duration = sc.num("sim.duration_s");
    if (seed < 0)
        seed = (long)sc.num("sim.seed");
    S.rng.seed((uint64_t)seed);

    // ---- orbit, epoch, environment
    ts_time_us_t t0_us;
    if (ts_time_parse_iso8601(sc.kv.at("orbit.epoch").c_str(), &t0_us) != TS_OK) {
        std::cerr << "rosat-sim: " << sc.where.at("orbit.epoch") << ": bad orbit.epoch\n";
        return 2;
    }
    S.t0_us = t0_us;
    S.t0_jd = ts_time_jd_tt(t0_us);
    double alt = 0.5 * (sc.num("orbit.perigee_alt_km") + sc.num("orbit.apogee_alt_km"));
    S.orb.a = kRe + alt;
    S.orb.inc = sc.num("orbit.inc_deg") * kD2R;
    S.orb.raan = sc.num("orbit.raan_deg") * kD2R;
    S.orb.argp = sc.num("orbit.argp_deg") * kD2R;
    S.orb.ma0 = sc.num("orbit.ma_deg") * kD2R;
    S.orb.n = std::sqrt(kMu / std::pow(S.orb.a, 3));
    S.field.model_err = sc.num("rosat.model_err_deg") * kD2R;
    S.field.year_now = ts_time_decimal_year(t0_us);
    S.field.model_year = sc.num("rosat.model_epoch_yr");
    S.field.model_degree = (unsigned)sc.num("rosat.model_degree");
    if (ts_igrf_model_from_table(&ts_igrf14_table, S.field.model_year, &S.field.model) != TS_OK ||
        S.field.model_degree < 1 || S.field.model_degree > 13) {
        std::cerr << "rosat-sim: " << sc.where.at("rosat.model_epoch_yr")
                  << ": no IGRF model for rosat.model_epoch_yr / rosat.model_degree\n";
        return 2;
    }
    S.field.gmst0 = std::fmod(4.894961212823756 + 6.30038809898489 * ts_time_days_ut1(t0_us),
                              2 * kPi);  // ERA (IERS 2010), radians

    // ---- spacecraft
    Vector3d Jd = sc.vec("spacecraft.inertia_kgm2");
    S.J = Jd.asDiagonal();
    S.Jinv = S.J.inverse();
    const double k3 = 1.0 / std::sqrt(3.0);
    for (int j = 0; j < 4; j++)
        S.wheel_axis[j] = Vector3d((j & 1) ? -k3 : k3, (j & 2) ? -k3 : k3, k3);
    S.gyro_axis[0] = Vector3d::UnitX();
    S.gyro_axis[1] = Vector3d(k3, k3, k3);
    const double as2r = kD2R / 3600.0;
    S.gyro_bias[0] = sc.num("rosat.gyro_bias_x_arcsec_s") * as2r;
    S.gyro_bias[1] = sc.num("rosat.gyro_bias_s_arcsec_s") * as2r;
    S.gyro_sf[0] = sc.num("rosat.gyro_scale_err");
    S.gyro_sf[1] = -sc.num("rosat.gyro_scale_err");
    S.gyro_noise = sc.num("rosat.gyro_noise_arcsec_s") * as2r;
    S.mag_noise = sc.num("rosat.mag_noise_nT");
    S.mag_bias = sc.vec("rosat.mag_bias_nT");
    S.coil_coupling = sc.num("rosat.coil_coupling_nT_per_Am2");
    S.sun_noise = sc.num("rosat.sun_noise_deg") * kD2R;
    S.sun_fov = sc.num("rosat.sun_fov_deg") * kD2R;
    S.sun_misalign =
        Eigen::AngleAxisd(sc.num("rosat.sun_bias_deg") * kD2R, Vector3d(0, 0.6, 0.8)).toRotationMatrix();
    const double dt = 0.1;
    const bool onboard_models = sc.num("rosat.onboard_models") != 0.0;

    // ---- initial truth: -x at the sun, roll chosen so that B lies along the unobserved axis
    // u = x cross s at the middle of the first eclipse (the ROSAT failure geometry) unless
    // rosat.roll_deg is given (not "auto").
    Vector3d s0 = sun_eci(S.t0_jd);
    Vector3d xe = -s0;
    Vector3d ub(0, -1, 1);
    ub.normalize();
    Vector3d vb = Vector3d::UnitX().cross(ub);
    Vector3d bperp;
    double t_mid = 0;
    {
        // first eclipse middle: scan one orbit
        double t_in = -1, t_out = -1;
        for (double t = 0; t < 2 * kPi / S.orb.n * 1.5; t += 10) {
            Vector3d r, v;
            S.orb.at(t, r, v);
            bool sh = in_shadow(r, s0);
            if (sh && t_in < 0)
                t_in = t;
            if (!sh && t_in >= 0) {
                t_out = t;
                break;
            }
        }
        t_mid = t_in >= 0 && t_out > 0 ? 0.5 * (t_in + t_out) : 0;
        Vector3d r, v;
        S.orb.at(t_mid, r, v);
        Vector3d B = S.field.truth(r, t_mid);
        bperp = (B - B.dot(xe) * xe).normalized();
    }
    if (sc.kv.at("rosat.roll_deg") != "auto")
        bperp = Eigen::AngleAxisd(sc.num("rosat.roll_deg") * kD2R, xe) * bperp;
    Matrix3d Wb, We;
    Wb << Vector3d::UnitX(), ub, vb;
    We << xe, bperp, xe.cross(bperp);
    Truth x;
    x.A = Wb * We.transpose();
    x.w.setZero();
    Vector3d h0 = sc.vec("rosat.wheel_h0_Nms");
    Eigen::Matrix<double, 3, 4> W;
    for (int j = 0; j < 4; j++)
        W.col(j) = S.wheel_axis[j];
    Eigen::Vector4d hj = W.transpose() * (W * W.transpose()).inverse() * h0;
    for (int j = 0; j < 4; j++)
        x.h[j] = hj[j];

    // initial onboard estimate: truth turned by init_err_deg (ground quaternion update error)
    Matrix3d A_est0 =
        Eigen::AngleAxisd(sc.num("rosat.init_err_deg") * kD2R, Vector3d(0.3, -0.5, 0.8).normalized())
            .toRotationMatrix() *
        x.A;
    double q_est0[4], q_tgt[4];
    to_ts_quat(A_est0, q_est0);
    to_ts_quat(x.A, q_tgt);

    // ---- flight application
    std::vector<ts_app_param_t> params;
    std::vector<std::string> keys;
    for (auto &p : sc.kv)
        if (p.first.rfind("fsw.", 0) == 0 && p.first != "fsw.app")
            keys.push_back(p.first.substr(4));
    const char *qn[8] = {"q0_w", "q0_x", "q0_y", "q0_z", "qt_w", "qt_x", "qt_y", "qt_z"};
    for (auto &k : keys)
        params.push_back({k.c_str(), sc.num("fsw." + k)});
    for (int i = 0; i < 4; i++) {
        params.push_back({qn[i], q_est0[i]});
        params.push_back({qn[4 + i], q_tgt[i]});
    }
    const ts_app_ops_t *ops = ts_app_find("rosat");
    std::vector<unsigned char> mem(ops->mem_bytes);
    void *app_mem = mem.data();
    ts_status_t st = ops->init(app_mem, t0_us, params.data(), params.size());
    if (st != TS_OK) {
        std::cerr << "rosat-sim: flight init failed: " << ts_status_name(st)
                  << " (check the [fsw] keys)\n";
        return 2;
    }
    auto *app = static_cast<ts_rosat_app_t *>(app_mem);
    ts_sensors_t *se = ops->sensors(app_mem);

    // ---- run
    mkdir_p(out);
    std::ofstream csv(out + "/rosat.csv");
    csv << "t_s,att_err_deg,point_err_deg,in_shadow,unobservable,unobs_truth,rate_src,"
           "w_err_u_dps,mag_rate_err_dps,coils_on,unloading,drift0_dps,drift1_dps,mode,h_norm_Nms\n";
    std::ofstream magcsv(out + "/magrate.csv");
    magcsv << "t_s,err_dps,in_shadow,att_err_deg,obs_metric,w_perp_true_dps\n";
    std::ofstream fsw(out + "/fsw.csv");
    {
        ts_tm_field_t f[64];
        size_t n = ops->tm_fields(app_mem, f, 64);
        fsw << "t_s";
        for (size_t i = 0; i < n; i++)
            fsw << "," << f[i].name;
        fsw << "\n";
    }
    Metrics M;
    const double sun_settle = sc.num("metrics.sun_settle_s");
    const double start_settle = sc.num("metrics.start_settle_s");
    const double unobs_truth_deg = sc.num("metrics.unobs_truth_deg");
    double t_ecl_in = -1, t_ecl_exit = -1e9, last_err = 0;
    bool prev_shadow = false;
    double coil_m[3] = {0, 0, 0};
    bool coils_on = false;
    double tau[4] = {0, 0, 0, 0};
    auto wall0 = std::chrono::steady_clock::now();
    const long nsteps = (long)std::llround(duration / dt);
    Vector3d u_b(0, -1, 1);
    u_b.normalize();
    double w_err_u_max = 0;
    struct TruthSample {
        Vector3d w, b;
    };
    constexpr long kHist = 4000;  // 400 s of frames: longer than any magnetometer pair
    std::vector<TruthSample> hist(kHist);
    for (long k = 0; k <= nsteps; k++) {
        double t = k * dt;
        Vector3d r, v;
        S.orb.at(t, r, v);
        Vector3d s = sun_eci(S.t0_jd + t / 86400.0);
        bool shadow = in_shadow(r, s);
        Vector3d B = S.field.truth(r, t);
        // ---- sensors
        std::memset(se, 0, sizeof *se);
        se->gyro.n = 2;
        se->gyro.t_us = t0_us + (ts_time_us_t)k * 100000;
        for (int i = 0; i < 2; i++) {
            se->gyro.valid[i] = true;
            for (int c = 0; c < 3; c++)
                se->gyro.axis_body[i][c] = S.gyro_axis[i][c];
            se->gyro.rate_radps[i] = (1 + S.gyro_sf[i]) * S.gyro_axis[i].dot(x.w) + S.gyro_bias[i] +
                                     S.gyro_noise / std::sqrt(dt) * S.N01(S.rng);
        }
        Vector3d b_meas = x.A * B + S.mag_bias + S.mag_noise * Vector3d(S.N01(S.rng), S.N01(S.rng), S.N01(S.rng));
        if (coils_on)
            b_meas += S.coil_coupling * Vector3d(coil_m[0], coil_m[1], coil_m[2]);
        se->mag.valid = true;
        se->mag.t_us = se->gyro.t_us;
        for (int c = 0; c < 3; c++)
            se->mag.b_body_nT[c] = std::round(b_meas[c]);  // 1 nT LSB
        Vector3d s_b = x.A * s;
        if (!shadow && std::acos(std::max(-1.0, std::min(1.0, -s_b[0]))) < S.sun_fov) {
            Vector3d sm = S.sun_misalign * s_b;
            sm += S.sun_noise * Vector3d(S.N01(S.rng), S.N01(S.rng), S.N01(S.rng));
            sm.normalize();
            se->sun2.valid = true;
            se->sun2.t_us = se->gyro.t_us;
            for (int c = 0; c < 3; c++)
                se->sun2.s_body[c] = sm[c];
        }
        se->wheels.valid = true;
        se->wheels.n = 4;
        for (int j = 0; j < 4; j++)
            se->wheels.speed_radps[j] = x.h[j] / S.wheel_J;
        Vector3d bm = S.field.model_field(r, t);
        double merr = std::acos(std::max(-1.0, std::min(1.0, bm.normalized().dot(B.normalized())))) / kD2R;
        M.model_err_sum += merr;
        M.model_err_max = std::max(M.model_err_max, merr);
        M.model_n++;
        // onboard_models = 1: the platform supplies only the position and the flight code uses
        // its own IGRF (degree fsw.field_degree) and solar ephemeris
        se->ref.pos_valid = true;
        se->ref.sun_valid = se->ref.field_valid = !onboard_models;
        for (int c = 0; c < 3; c++) {
            se->ref.sun_eci[c] = s[c];
            se->ref.b_eci_nT[c] = bm[c];
            se->ref.r_eci_km[c] = r[c];
        }
        // ---- flight step
        ops->step(app_mem, t0_us + (ts_time_us_t)k * 100000);
        const ts_actuators_t *act = ops->actuators(app_mem);
        for (int j = 0; j < 4; j++)
            tau[j] = act->wheel_torque_Nm[j];
        coils_on = act->coil_on[0];
        for (int c = 0; c < 3; c++)
            coil_m[c] = act->coil_on[c] ? act->coil_dipole_Am2[c] : 0.0;
        // ---- metrics
        Matrix3d A_est = from_ts_quat(app->att.q_body_eci);
        Matrix3d A_tgt = from_ts_quat(app->q_target_eci);
        double err = angle_between(A_est, x.A) / kD2R;
        double perr = angle_between(A_tgt, x.A) / kD2R;
        Vector3d bb = (x.A * B).normalized();
        bool unobs_truth = std::fabs(bb.dot(u_b)) > std::cos(unobs_truth_deg * kD2R);
        Vector3d w_est(app->rs_out.w_body_radps[0], app->rs_out.w_body_radps[1], app->rs_out.w_body_radps[2]);
        double w_err_u = (w_est - x.w).dot(u_b) / kD2R;
        double mag_err = NAN;
        hist[k % kHist] = {x.w, (x.A * B).normalized()};
        if (app->mag_out.new_rate) {
            // truth w_perp at the pair midpoint (a frame time): truth rate minus its component
            // along the true field direction in body axes
            long km = (long)std::llround((double)(app->mag_out.t_rate_us - t0_us) * 1e-5);
            if (k - km < kHist && km >= 0) {
                const TruthSample &h = hist[km % kHist];
                Vector3d wp = h.w - h.w.dot(h.b) * h.b;
                Vector3d we(app->mag_out.w_perp_body_radps[0], app->mag_out.w_perp_body_radps[1],
                            app->mag_out.w_perp_body_radps[2]);
                mag_err = (we - wp).norm() / kD2R;
                M.mag_sq += mag_err * mag_err;
                M.mag_n++;
                magcsv << (double)(app->mag_out.t_rate_us - t0_us) * 1e-6 << "," << mag_err << ","
                       << shadow << "," << angle_between(from_ts_quat(app->att.q_body_eci), x.A) / kD2R
                       << "," << app->mag_out.obs_metric << "," << wp.norm() / kD2R << "\n";
            }
        }
        if (shadow) {
            if (!prev_shadow)
                t_ecl_in = t;
            M.eclipse_time += dt;
            M.excursion_max = std::max(M.excursion_max, perr);
            if (app->mag_out.unobservable)
                M.unobs_time += dt;
            if (unobs_truth)
                M.unobs_truth_time += dt;
            w_err_u_max = std::max(w_err_u_max, std::fabs(w_err_u));
        } else {
            if (prev_shadow && t_ecl_in >= 0) {
                M.ecl_end_max = std::max(M.ecl_end_max, last_err);
                M.eclipses++;
                M.max_eclipse_s = std::max(M.max_eclipse_s, t - t_ecl_in);
                t_ecl_exit = t;
            }
            M.sun_time += dt;
            if (t >= start_settle && t - t_ecl_exit >= sun_settle)
                M.sun_max = std::max(M.sun_max, err);
        }
        prev_shadow = shadow;
        last_err = err;
        if (k % 10 == 0) {
            Vector3d hw = Vector3d::Zero();
            for (int j = 0; j < 4; j++)
                hw += x.h[j] * S.wheel_axis[j];
            csv << t << "," << err << "," << perr << "," << shadow << ","
                << app->mag_out.unobservable << "," << unobs_truth << "," << (int)app->rs.src << ","
                << w_err_u << "," << (std::isnan(mag_err) ? std::string("") : std::to_string(mag_err))
                << "," << coils_on << "," << app->ctrl_out.unloading << ","
                << app->att.drift_radps[0] / kD2R << "," << app->att.drift_radps[1] / kD2R << ","
                << (int)app->exec.mode << "," << hw.norm() << "\n";
            ts_tm_field_t f[64];
            size_t n = ops->tm_fields(app_mem, f, 64);
            fsw << t;
            for (size_t i = 0; i < n; i++)
                fsw << "," << f[i].value;
            fsw << "\n";
        }
        // ---- truth propagation over the frame with the commands held
        Vector3d mvec(coil_m[0], coil_m[1], coil_m[2]);
        Vector3d Bb = x.A * B * 1e-9;
        Vector3d rb = x.A * r;
        double rn = rb.norm();
        Vector3d Tgg = 3.0 * kMu / std::pow(rn, 5) * rb.cross(S.J * rb);
        Vector3d T_ext = mvec.cross(Bb) + Tgg;
        S.rk4(x, tau, T_ext, dt);
        if (k > 0 && k % 36000 == 0)
            std::cerr << "rosat-sim: " << t / 3600.0 << " h simulated\n";
    }
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (prev_shadow) {  // run ended in eclipse: count the partial one
        M.ecl_end_max = std::max(M.ecl_end_max, last_err);
        M.eclipses++;
    }
    std::ofstream js(out + "/summary.json");
    char buf[4096];
    std::snprintf(buf, sizeof buf,
                  "{\n  \"scenario\": \"%s\",\n  \"seed\": %ld,\n  \"duration_s\": %.1f,\n"
                  "  \"run_time_s\": %.3f,\n  \"rosat\": {\n"
                  "    \"att_err_sun_max_deg\": %.6f,\n    \"att_err_eclipse_max_deg\": %.6f,\n"
                  "    \"magrate_err_rms_dps\": %.8f,\n    \"magrate_samples\": %ld,\n"
                  "    \"unobservable_excursion_deg\": %.6f,\n    \"unobservable_time_s\": %.1f,\n"
                  "    \"unobservable_truth_time_s\": %.1f,\n    \"unobservable_rate_err_max_dps\": %.6f,\n"
                  "    \"eclipses\": %d,\n    \"eclipse_max_s\": %.1f,\n"
                  "    \"rate_switches\": %u,\n    \"att_updates\": %u,\n"
                  "    \"drift_est_x_arcsec_s\": %.4f,\n    \"drift_est_s_arcsec_s\": %.4f,\n"
                  "    \"final_mode\": %d,\n    \"status_errors\": %u,\n"
                  "    \"field_model_err_mean_deg\": %.4f,\n    \"field_model_err_max_deg\": %.4f\n  }\n}\n",
                  scen.c_str(), seed, duration, wall, M.sun_max, M.ecl_end_max,
                  M.mag_n ? std::sqrt(M.mag_sq / (double)M.mag_n) : 0.0, M.mag_n, M.excursion_max,
                  M.unobs_time, M.unobs_truth_time, w_err_u_max, M.eclipses, M.max_eclipse_s,
                  app->rs.n_switches, app->att.updates, app->att.drift_radps[0] / as2r,
                  app->att.drift_radps[1] / as2r, (int)app->exec.mode, app->status_errors,
                  M.model_n ? M.model_err_sum / (double)M.model_n : 0.0, M.model_err_max);
    js << buf;
    std::cout << buf;
    return 0;
}
#endif  // TOPSPIN_ROSAT_STANDALONE
