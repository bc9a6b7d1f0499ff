// tangential_ledger.h — the tangential energy terms, one definition for every model
// (MODEL.md §5).
//
//   pe_tangential = |F_e|^2 / (2 k_t)                   (current k_t)
//   coupling     -= |F_prev|^2 / 2 (1/k_t - 1/k_t,prev)  (k_t changing with F_e held)
//   diss_friction += -1/2 (F_start + F_end) . (v_t dt - ds_el),  ds_el = -(F_end - F_start) / k_t
//
// The friction force over the step is the mean of the elastic force the model
// carries into the step and the one it leaves, the slip displacement the
// tangential displacement minus the spring's change of extension. For a linear
// spring in one plane, pe change + friction = -1/2 (F_start + F_end) . v_t dt
// exactly: the work of the elastic force by the trapezoidal rule, so the ledger
// is time-centred (second order) like velocity Verlet itself, and the release of
// a spring unloaded to the friction limit is booked as friction.
#pragma once

#include "vec3.h"

namespace demv {

inline double spring_energy(const Vec3& f, double kt) { return kt > 0.0 ? f.squaredNorm() / (2.0 * kt) : 0.0; }

/// Energy booked to `coupling` when k_t goes from kt_prev to kt with |F_e|^2 = f_prev2 held.
inline double coupling_increment(double f_prev2, double kt_prev, double kt) {
  if (!(kt > 0.0) || !(kt_prev > 0.0)) return 0.0;
  return -0.5 * f_prev2 * (1.0 / kt - 1.0 / kt_prev);
}

/// Work of the friction force over the slip displacement of one step.
inline double friction_increment(const Vec3& f_start, const Vec3& f_end, const Vec3& vt, double dt, double kt) {
  const Vec3 elastic_displacement = kt > 0.0 ? Vec3(-(f_end - f_start) / kt) : Vec3::Zero();
  const Vec3 slip = vt * dt - elastic_displacement;
  return -0.5 * (f_start + f_end).dot(slip);
}

}  // namespace demv
