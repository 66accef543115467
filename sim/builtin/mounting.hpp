// Sensor mounting: the passive rotation from body axes to sensor axes.
#ifndef TSIM_BUILTIN_MOUNTING_HPP
#define TSIM_BUILTIN_MOUNTING_HPP

#include "core.hpp"

namespace tsim
{

// Sensor axes turned from body axes by the rotation vector rv (rad): v_sensor = A v_body with
// A = R(rv)^T (a misalignment "0 0 0" is the identity; "0 0 pi" puts the sensor +x on body -x).
inline Mat3 axes_rotation(const Vec3 &rv)
{
    if (rv.norm() == 0)
        return Mat3::Identity();
    return Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix().transpose();
}

} // namespace tsim

#endif
