// vec3.h — the vector types of the kernel.
//
//   V3<L>: a 3-vector whose components are lanes L (lanes.h): one contact's vector for
//          L = double, kLaneWidth contacts' for L = Lanes. Its operations fix the order of
//          every reduction, the one Eigen's fixed-size vectors use (measured identical on this
//          compiler with and without -mavx2/-march=native):
//            dot(a, b) = (a_x b_x + a_y b_y) + a_z b_z,   |a|^2 = dot(a, a),   |a| = sqrt(|a|^2)
//            cross(a, b) = (a_y b_z - a_z b_y, a_z b_x - a_x b_z, a_x b_y - a_y b_x)
//          and every other operation is per component (a / s divides each component by s).
//   Vec3:  Eigen's Vector3d, for the engine's particles and the applications; V3<double>
//          converts from it (v3) and to it (eigen).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "inline.h"
#include "lanes.h"

namespace demv {

using Vec3 = Eigen::Vector3d;

inline Vec3 zero_vec() { return Vec3::Zero(); }

template <class L>
struct V3 {
  // no default member initializers: a register of lanes is not zero-filled before it is set;
  // `V3<L> v{}` (value-initialization) is the zero vector
  L x, y, z;
  V3() = default;
  DEMV_INLINE V3(const L& a, const L& b, const L& c) : x(a), y(b), z(c) {}
  /// A vector of broadcast scalars (the same vector in every lane).
  template <class S = L>
  DEMV_INLINE explicit V3(const V3<double>& v) requires(!is_scalar_lane<S>) : x(v.x), y(v.y), z(v.z) {}

  DEMV_INLINE V3& operator+=(const V3& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  DEMV_INLINE V3& operator-=(const V3& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  DEMV_INLINE V3& operator*=(const L& s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

template <class L>
DEMV_INLINE V3<L> operator+(const V3<L>& a, const V3<L>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class L>
DEMV_INLINE V3<L> operator-(const V3<L>& a, const V3<L>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class L>
DEMV_INLINE V3<L> operator-(const V3<L>& a) { return {-a.x, -a.y, -a.z}; }
template <class L>
DEMV_INLINE V3<L> operator*(const V3<L>& a, const L& s) { return {a.x * s, a.y * s, a.z * s}; }
template <class L>
DEMV_INLINE V3<L> operator*(const L& s, const V3<L>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class L>
DEMV_INLINE V3<L> operator/(const V3<L>& a, const L& s) { return {a.x / s, a.y / s, a.z / s}; }
/// A lane vector times a scalar (dt, a constant), and the scalar first.
template <class L>
DEMV_INLINE V3<L> operator*(const V3<L>& a, double s) requires(!is_scalar_lane<L>) { return {a.x * s, a.y * s, a.z * s}; }
template <class L>
DEMV_INLINE V3<L> operator*(double s, const V3<L>& a) requires(!is_scalar_lane<L>) { return {s * a.x, s * a.y, s * a.z}; }

template <class L>
DEMV_INLINE L dot(const V3<L>& a, const V3<L>& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
template <class L>
DEMV_INLINE L squared_norm(const V3<L>& a) { return (a.x * a.x + a.y * a.y) + a.z * a.z; }
template <class L>
DEMV_INLINE L norm(const V3<L>& a) { return lane_sqrt(squared_norm(a)); }
template <class L>
DEMV_INLINE V3<L> cross(const V3<L>& a, const V3<L>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class L>
DEMV_INLINE V3<L> select(const Mask<L>& m, const V3<L>& a, const V3<L>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
template <class L>
DEMV_INLINE V3<L> zero3() { return {L(0.0), L(0.0), L(0.0)}; }

/// Eigen <-> V3<double>.
DEMV_INLINE V3<double> v3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
DEMV_INLINE Vec3 eigen(const V3<double>& v) { return Vec3(v.x, v.y, v.z); }

/// Lane k of a lane vector, as a scalar vector.
template <class L>
DEMV_INLINE V3<double> lane(const V3<L>& v, std::size_t k) {
  return {lane(v.x, k), lane(v.y, k), lane(v.z, k)};
}

}  // namespace demv
