// Coils: declared once here, used by the magnetic torque and the magnetometer models.
#include <algorithm>

#include "builtin/coils.hpp"

namespace tsim
{

void CoilSet::declare(Scenario &sc)
{
    sc.declare("coils.n", KeyType::Int, "0", "number of air-core coils (0..4)",
               Range::in(0, TS_MAX_COILS));
    sc.declare("coils.axes", KeyType::Vec, "0 0 1 1 0 0 0 1 0 1 1 0",
               "body axis of each coil, 3 numbers per coil (first coils.n used)");
    sc.declare("coils.max_dipole_Am2", KeyType::Vec, "10 10 10 10", "moment limit per coil",
               Range::in(0, 1e4), 4);
    sc.declare("coils.polarity", KeyType::Vec, "1 1 1 1", "wiring polarity per coil (+1 or -1)",
               Range::in(-1, 1), 4);
    sc.declare("coils.stuck_index", KeyType::Int, "-1",
               "fault: coil stuck at coils.stuck_Am2 (-1: none)", Range::in(-1, TS_MAX_COILS - 1));
    sc.declare("coils.stuck_Am2", KeyType::Num, "0", "dipole of the stuck coil (0: stuck off)",
               Range::in(-1e4, 1e4));
}

void CoilSet::configure(const Scenario &sc)
{
    n = static_cast<int>(sc.integer("coils.n"));
    if (n < 0 || n > TS_MAX_COILS)
        throw ConfigError("coils.n: must be 0..4");
    auto ax = sc.vec("coils.axes");
    if (static_cast<int>(ax.size()) < 3 * n)
        throw ConfigError("coils.axes: need 3 numbers per coil");
    auto mx = sc.vec("coils.max_dipole_Am2"), pol = sc.vec("coils.polarity");
    for (int i = 0; i < n; i++) {
        axis[i] = Vec3(ax[3 * i], ax[3 * i + 1], ax[3 * i + 2]);
        if (axis[i].norm() == 0)
            throw ConfigError("coils.axes: coil axis is zero");
        axis[i].normalize();
        max_Am2[i] = mx[i];
        if (pol[i] != 1 && pol[i] != -1)
            throw ConfigError("coils.polarity: each must be +1 or -1");
        polarity[i] = pol[i];
    }
    stuck = static_cast<int>(sc.integer("coils.stuck_index"));
    stuck_Am2 = sc.num("coils.stuck_Am2");
    if (stuck >= n)
        throw sc.error("coils.stuck_index", "must be -1 or < coils.n = " + std::to_string(n));
}

double CoilSet::applied(const ts_actuators_t &a, int i) const
{
    if (i == stuck)
        return stuck_Am2;
    if (i >= n || !a.coil_on[i])
        return 0.0;
    return polarity[i] * std::clamp(a.coil_dipole_Am2[i], -max_Am2[i], max_Am2[i]);
}

Vec3 CoilSet::moment_body(const ts_actuators_t &a) const
{
    Vec3 m = Vec3::Zero();
    for (int i = 0; i < n; i++)
        m += applied(a, i) * axis[i];
    return m;
}

} // namespace tsim
