// contact_frame.h — geometry and relative velocity of one contact (MODEL.md §1).
//
//   d = x_i - x_j, r = |d|, n = d / r (from j to i), delta = R_i + R_j - r
//   sphere-plane: d = ((x_i - p) . n_w) n_w, r = (x_i - p) . n_w, delta = R_i - r
//   v_c = (v_i - v_j) - (c_i w_i + c_j w_j) x n,   v_n = v_c . n,   v_t = v_c - v_n n
//
// The two reference codes use different contact radii c (the "arms"):
//   LIGGGHTS 3.8.0 (surface_model_default.h): c = R - delta/2 for the relative
//     velocity and for the torque arm;
//   LAMMPS 29Sep2021 (pair_granular.cpp): c = R for the relative velocity,
//     c = R - delta/2 for the torque arm; its walls (fix_wall_gran.cpp,
//     granular()) take c = R for both.
// A tangential model declares which convention it follows. Every function is a
// template over the lane type L (lanes.h): one contact, or a register of them.
#pragma once

#include "inline.h"
#include "lanes.h"
#include "vec3.h"

namespace demv {

enum class ArmConvention { liggghts, lammps };

// The lane structs have no default member initializers (a register is not zero-filled
// before it is set); the functions that make them set every member.
template <class L = double>
struct ContactFrame {
  V3<L> d;            // x_i - x_j (plane: its normal projection)
  L r;                // |d|
  V3<L> n;            // unit normal, from j to i
  L overlap;          // delta
  L radius_i;
  L radius_j;         // 0 for a wall (no rotation of its own)
  bool wall = false;  // the same for every lane: walls and pairs are evaluated apart
};

/// Sphere-sphere frame; `overlap > 0` means contact.
template <class L>
DEMV_INLINE ContactFrame<L> sphere_sphere_frame(const V3<L>& xi, const V3<L>& xj, const L& ri, const L& rj) {
  ContactFrame<L> f;
  f.d = xi - xj;
  f.r = norm(f.d);
  f.n = select(f.r > 0.0, V3<L>(f.d * (L(1.0) / f.r)), V3<L>(L(0.0), L(0.0), L(1.0)));
  f.overlap = ri + rj - f.r;
  f.radius_i = ri;
  f.radius_j = rj;
  return f;
}

/// Sphere-plane frame for a plane through `point` with unit `normal` pointing
/// into the domain. The plane plays particle j.
template <class L>
DEMV_INLINE ContactFrame<L> sphere_plane_frame(const V3<L>& xi, const L& ri, const V3<L>& point, const V3<L>& normal) {
  ContactFrame<L> f;
  f.r = dot(xi - point, normal);
  f.d = f.r * normal;
  f.n = normal;
  f.overlap = ri - f.r;
  f.radius_i = ri;
  f.radius_j = L(0.0);
  f.wall = true;
  return f;
}

template <class L = double>
struct ContactArms {
  L velocity_i, velocity_j;  // radii in the relative rotational velocity
  L torque_i, torque_j;      // lever arms of the tangential force
};

template <class L>
DEMV_INLINE ContactArms<L> contact_arms(const ContactFrame<L>& f, ArmConvention c) {
  const L half = 0.5 * f.overlap;
  ContactArms<L> a;
  a.torque_i = f.radius_i - half;
  a.torque_j = f.wall ? L(0.0) : L(f.radius_j - half);
  if (c == ArmConvention::liggghts) {
    a.velocity_i = a.torque_i;
    a.velocity_j = a.torque_j;
  } else {
    a.velocity_i = f.radius_i;
    a.velocity_j = f.wall ? L(0.0) : f.radius_j;
    if (f.wall) a.torque_i = f.radius_i;
  }
  return a;
}

template <class L = double>
struct ContactVelocity {
  L vn;     // normal relative velocity (negative while approaching)
  V3<L> vt;  // tangential relative velocity at the contact point
};

/// v_c split into normal and tangential parts; w_j and v_j are zero for a wall.
template <class L>
DEMV_INLINE ContactVelocity<L> contact_velocity(const ContactFrame<L>& f, const ContactArms<L>& arms, const V3<L>& vi,
                                                const V3<L>& vj, const V3<L>& wi, const V3<L>& wj) {
  ContactVelocity<L> out;
  const V3<L> vr = vi - vj;
  out.vn = dot(vr, f.n);
  const V3<L> wr = arms.velocity_i * wi + arms.velocity_j * wj;
  out.vt = (vr - out.vn * f.n) - cross(wr, f.n);
  return out;
}

}  // namespace demv
