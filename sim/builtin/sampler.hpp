// Sample clock of a sensor: due once per interval, on the first frame at or after each tick.
#ifndef TSIM_BUILTIN_SAMPLER_HPP
#define TSIM_BUILTIN_SAMPLER_HPP

#include <cmath>

namespace tsim
{

struct Sampler {
    double interval_s = 1.0;
    long long last = -1;
    bool due(double t_s)
    {
        const auto k = static_cast<long long>(std::floor(t_s / interval_s + 1e-9));
        if (k == last)
            return false;
        last = k;
        return true;
    }
};

} // namespace tsim

#endif
