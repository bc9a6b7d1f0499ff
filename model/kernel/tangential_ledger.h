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
// Templates over the lane type (lanes.h): the same terms for one contact or many.
#pragma once

#include "inline.h"
#include "lanes.h"
#include "vec3.h"

namespace demv {

template <class L>
DEMV_INLINE L spring_energy(const V3<L>& f, const L& kt) {
  return select(kt > 0.0, L(squared_norm(f) / (2.0 * kt)), L(0.0));
}

/// Energy booked to `coupling` when k_t goes from kt_prev to kt with |F_e|^2 = f_prev2 held.
template <class L>
DEMV_INLINE L coupling_increment(const L& f_prev2, const L& kt_prev, const L& kt) {
  const Mask<L> none = !(kt > 0.0) || !(kt_prev > 0.0);
  return select(none, L(0.0), L(-0.5 * f_prev2 * (1.0 / kt - 1.0 / kt_prev)));
}

/// Work of the friction force over the slip displacement of one step.
template <class L>
DEMV_INLINE L friction_increment(const V3<L>& f_start, const V3<L>& f_end, const V3<L>& vt, double dt, const L& kt) {
  const V3<L> elastic_displacement = select(kt > 0.0, V3<L>(-(f_end - f_start) / kt), zero3<L>());
  const V3<L> slip = vt * dt - elastic_displacement;
  return -0.5 * dot(f_start + f_end, slip);
}

}  // namespace demv
