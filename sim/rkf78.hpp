// Runge-Kutta-Fehlberg 7(8), 13 stages (Fehlberg 1968, NASA TR R-287, Table X), with local
// extrapolation: the step is advanced with the 8th-order weights and the error estimate is
// (41/840)(k1 + k11 - k12 - k13) h. Adaptive step control on a mixed abs/rel norm.
#ifndef TSIM_RKF78_HPP
#define TSIM_RKF78_HPP

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tsim
{

struct Rkf78Tableau {
    double c[13];
    double a[13][12];
    double b8[13];
};

const Rkf78Tableau &rkf78_tableau();

struct Rkf78Options {
    double rtol = 1e-12, atol = 1e-12; // per component: err_i / (atol + rtol |x_i|)
    double h_min = 1e-9, h_max = 1e9;
    int max_steps = 10000000;
};

// Integrate x' = f(t, x) from t0 to t1 (t1 > t0). h is the initial step guess and returns the
// last accepted step, for reuse by the next call. Returns the number of accepted steps.
template <class Vec, class F>
int rkf78_integrate(F &&f, double t0, Vec &x, double t1, double &h, const Rkf78Options &o)
{
    const Rkf78Tableau &T = rkf78_tableau();
    Vec k[13];
    Vec xs = x;
    double t = t0;
    int steps = 0;
    h = std::clamp(h, o.h_min, o.h_max);
    while (t < t1) {
        double hs = std::min(h, t1 - t);
        bool last = (hs == t1 - t);
        f(t, x, k[0]);
        for (int s = 1; s < 13; s++) {
            xs = x;
            for (int j = 0; j < s; j++)
                if (T.a[s][j] != 0.0)
                    xs += (hs * T.a[s][j]) * k[j];
            f(t + T.c[s] * hs, xs, k[s]);
        }
        Vec err = (hs * 41.0 / 840.0) * (k[0] + k[10] - k[11] - k[12]);
        double en = 0.0;
        for (Eigen::Index i = 0; i < x.size(); i++)
            en = std::max(en, std::fabs(err[i]) / (o.atol + o.rtol * std::fabs(x[i])));
        if (en <= 1.0 || hs <= o.h_min) {
            for (int s = 0; s < 13; s++)
                if (T.b8[s] != 0.0)
                    x += (hs * T.b8[s]) * k[s];
            t = last ? t1 : t + hs;
            steps++;
            if (steps > o.max_steps)
                throw std::runtime_error("rkf78: too many steps");
        }
        // 7th-order error estimate: h_new = 0.9 h en^(-1/8), bounded growth/shrink
        double fac = (en > 0.0) ? 0.9 * std::pow(en, -1.0 / 8.0) : 4.0;
        fac = std::clamp(fac, 0.2, 4.0);
        if (!(last && en <= 1.0))
            h = std::clamp(hs * fac, o.h_min, o.h_max);
    }
    return steps;
}

// One fixed step of the 8th-order formula (no error control), for fixed-step uses.
template <class Vec, class F> void rkf78_fixed_step(F &&f, double t, Vec &x, double h)
{
    const Rkf78Tableau &T = rkf78_tableau();
    Vec k[13];
    Vec xs = x;
    f(t, x, k[0]);
    for (int s = 1; s < 13; s++) {
        xs = x;
        for (int j = 0; j < s; j++)
            if (T.a[s][j] != 0.0)
                xs += (h * T.a[s][j]) * k[j];
        f(t + T.c[s] * h, xs, k[s]);
    }
    for (int s = 0; s < 13; s++)
        if (T.b8[s] != 0.0)
            x += (h * T.b8[s]) * k[s];
}

} // namespace tsim

#endif
