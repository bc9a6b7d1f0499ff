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
// A tangential model declares which convention it follows.
#pragma once

#include "inline.h"
#include "vec3.h"

namespace demv {

enum class ArmConvention { liggghts, lammps };

struct ContactFrame {
  Vec3 d = Vec3::Zero();  // x_i - x_j (plane: its normal projection)
  double r = 0.0;         // |d|
  Vec3 n = Vec3::Zero();  // unit normal, from j to i
  double overlap = 0.0;   // delta
  double radius_i = 0.0;
  double radius_j = 0.0;  // 0 for a wall (no rotation of its own)
  bool wall = false;
};

/// Sphere-sphere frame; `overlap > 0` means contact.
DEMV_INLINE ContactFrame sphere_sphere_frame(const Vec3& xi, const Vec3& xj, double ri, double rj) {
  ContactFrame f;
  f.d = xi - xj;
  f.r = f.d.norm();
  f.n = f.r > 0.0 ? Vec3(f.d * (1.0 / f.r)) : Vec3::UnitZ();
  f.overlap = ri + rj - f.r;
  f.radius_i = ri;
  f.radius_j = rj;
  return f;
}

/// Sphere-plane frame for a plane through `point` with unit `normal` pointing
/// into the domain. The plane plays particle j.
DEMV_INLINE ContactFrame sphere_plane_frame(const Vec3& xi, double ri, const Vec3& point, const Vec3& normal) {
  ContactFrame f;
  f.r = (xi - point).dot(normal);
  f.d = f.r * normal;
  f.n = normal;
  f.overlap = ri - f.r;
  f.radius_i = ri;
  f.wall = true;
  return f;
}

struct ContactArms {
  double velocity_i = 0.0, velocity_j = 0.0;  // radii in the relative rotational velocity
  double torque_i = 0.0, torque_j = 0.0;      // lever arms of the tangential force
};

DEMV_INLINE ContactArms contact_arms(const ContactFrame& f, ArmConvention c) {
  const double half = 0.5 * f.overlap;
  ContactArms a;
  a.torque_i = f.radius_i - half;
  a.torque_j = f.wall ? 0.0 : f.radius_j - half;
  if (c == ArmConvention::liggghts) {
    a.velocity_i = a.torque_i;
    a.velocity_j = a.torque_j;
  } else {
    a.velocity_i = f.radius_i;
    a.velocity_j = f.wall ? 0.0 : f.radius_j;
    if (f.wall) a.torque_i = f.radius_i;
  }
  return a;
}

struct ContactVelocity {
  double vn = 0.0;         // normal relative velocity (negative while approaching)
  Vec3 vt = Vec3::Zero();  // tangential relative velocity at the contact point
};

/// v_c split into normal and tangential parts; w_j and v_j are zero for a wall.
DEMV_INLINE ContactVelocity contact_velocity(const ContactFrame& f, const ContactArms& arms, const Vec3& vi,
                                        const Vec3& vj, const Vec3& wi, const Vec3& wj) {
  ContactVelocity out;
  const Vec3 vr = vi - vj;
  out.vn = vr.dot(f.n);
  const Vec3 wr = arms.velocity_i * wi + arms.velocity_j * wj;
  out.vt = (vr - out.vn * f.n) - wr.cross(f.n);
  return out;
}

}  // namespace demv
