// Air-core coil set shared by the magnetic torque and the magnetometer coupling.
#ifndef TSIM_BUILTIN_COILS_HPP
#define TSIM_BUILTIN_COILS_HPP

#include "core.hpp"

namespace tsim
{

struct CoilSet {
    int n = 0;
    Vec3 axis[TS_MAX_COILS];
    double max_Am2[TS_MAX_COILS] = {0, 0, 0, 0};
    double polarity[TS_MAX_COILS] = {1, 1, 1, 1};
    int stuck = -1;         // fault: this coil gives stuck_Am2 whatever the command (-1: none)
    double stuck_Am2 = 0.0; // 0: stuck off
    static void declare(Scenario &sc);
    void configure(const Scenario &sc);
    // Dipole produced by coil i: commanded value if on, limited to +/- max, times the wiring
    // polarity (+1 or -1).
    double applied(const ts_actuators_t &a, int i) const;
    Vec3 moment_body(const ts_actuators_t &a) const;
};

} // namespace tsim

#endif
