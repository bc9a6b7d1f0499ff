// vec3.h — the vector type of the contact kernel.
//
// Every kernel header works on 3-vectors of doubles; Eigen's fixed-size
// Vector3d keeps them on the stack with no heap traffic.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace demv {

using Vec3 = Eigen::Vector3d;

inline Vec3 zero_vec() { return Vec3::Zero(); }

}  // namespace demv
