// The three-axis fluxgate's error model, the one implementation used by the built-in "mag"
// model and by mission models that configure it from their own keys (INTERBALL's tos.*):
//   b = Q(sat(S M b_true + bias + C m_coils + noise))
// S scale per axis, M misalignment, C coil coupling (per A m^2 of each coil), Q quantisation
// (lsb 0: none), sat clamp at +/- range.
#ifndef TSIM_BUILTIN_MAG_SENSOR_HPP
#define TSIM_BUILTIN_MAG_SENSOR_HPP

#include <algorithm>
#include <cmath>

#include "builtin/coils.hpp"

namespace tsim
{

struct MagSensor {
    Vec3 bias = Vec3::Zero(), scale = Vec3::Ones();
    Mat3 M = Mat3::Identity();
    Eigen::Matrix<double, 3, TS_MAX_COILS> coupling =
        Eigen::Matrix<double, 3, TS_MAX_COILS>::Zero();
    CoilSet coils; // n = 0: no coil coupling
    double noise_nT = 0, lsb_nT = 0, range_nT = 1e12;

    Vec3 measure(const Vec3 &b_true, const ts_actuators_t &act, std::mt19937_64 &rng) const
    {
        Vec3 b = scale.asDiagonal() * (M * b_true) + bias;
        for (int i = 0; i < coils.n; i++)
            b += coupling.col(i) * coils.applied(act, i);
        for (int i = 0; i < 3; i++) {
            b[i] += gauss(rng, noise_nT);
            b[i] = std::clamp(b[i], -range_nT, range_nT);
            if (lsb_nT > 0)
                b[i] = lsb_nT * std::round(b[i] / lsb_nT);
        }
        return b;
    }
};

} // namespace tsim

#endif
