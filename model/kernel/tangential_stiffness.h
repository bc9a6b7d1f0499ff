// tangential_stiffness.h — k_t and gamma_t, which each tangential model
// computes from what the normal slot gives it (model/MODEL.md §2, §3).
//
// Mindlin-type stiffness (the proposed, LIGGGHTS and incremental models):
//   hooke k_t = kt_over_kn k_n;  hertz k_t = kt_over_kn 8 G* a   (kt_over_kn = 1: Mindlin)
// The LAMMPS replicas follow LAMMPS' own definitions (tangential_lammps.h):
//   linear_history k_t = the constant `kt` when given; mindlin* k_t = kt_over_kn 8 G* a with either law.
// Damping: gamma_t = r_t gamma_n, r_t = the given ratio, else sqrt(k_t / S_n)
//   (equal damping ratios: reproduces both LIGGGHTS forms -2 beta sqrt(m* k_t) and
//   -2 sqrt(5/6) beta sqrt(S_t m*), and is the xgammat LAMMPS needs to match them).
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string_view>

#include "inline.h"
#include "lanes.h"
#include "model_info.h"
#include "normal_force.h"
#include "tangential_slot.h"

namespace demv {

/// Per material pair: what the tangential slot needs besides the normal result.
struct TangentialParameters {
  double kt_over_kn = 1.0;                       // contact.kt_over_kn
  double shear_eff = 0.0;                        // G* (LIGGGHTS' form)
  std::optional<double> damping_ratio;           // r_t; absent: sqrt(k_t / S_n)
  std::optional<double> kt;                      // N/m: a constant k_t, for the models that take one
};

template <class L = double>
struct TangentialStiffness {
  L kt;
  L gamma_t;
};

/// gamma_t = r_t gamma_n for a model's k_t.
template <class L>
DEMV_INLINE TangentialStiffness<L> with_damping(const L& kt, const NormalResult<L>& nr, const TangentialParameters& p) {
  TangentialStiffness<L> s;
  s.kt = kt;
  const L ratio = p.damping_ratio ? L(*p.damping_ratio)
                                  : select(nr.elastic.sn > 0.0, L(lane_sqrt(L(s.kt / nr.elastic.sn))), L(0.0));
  s.gamma_t = ratio * nr.gamma_n;
  return s;
}

/// k_t of the Mindlin type for the pair's elastic law, and gamma_t.
template <class L>
DEMV_INLINE TangentialStiffness<L> mindlin_stiffness(const NormalSlot& slot, const NormalResult<L>& nr,
                                                     const TangentialParameters& p) {
  return with_damping(slot.law() == NormalLaw::hooke ? L(p.kt_over_kn * nr.elastic.kn)
                                                     : L(p.kt_over_kn * 8.0 * p.shear_eff * nr.elastic.a),
                      nr, p);
}

/// The stiffness every model uses unless it defines its own; with it, the LIGGGHTS
/// plugin runs the model with both normal laws (LIGGGHTS' k_t is the same).
struct MindlinStiffness {
  static constexpr std::array<std::string_view, 2> plugin_normal_laws = {"hertz", "hooke"};
  template <class L>
  DEMV_INLINE TangentialStiffness<L> stiffness(const NormalSlot& slot, const NormalResult<L>& nr,
                                               const TangentialParameters& p) const {
    return mindlin_stiffness(slot, nr, p);
  }
};

/// What the tangential model receives for one evaluation: the contact's normal
/// and tangential velocity, the normal slot's result and the model's stiffness.
template <class L>
DEMV_INLINE TangentialInput<L> tangential_input(const V3<L>& n, const V3<L>& vt, const NormalResult<L>& nr,
                                                const TangentialStiffness<L>& ts, double dt, const L& mu,
                                                bool update_history) {
  TangentialInput<L> tin;
  tin.n = n;
  tin.vt = vt;
  tin.dt = dt;
  tin.kt = ts.kt;
  tin.a = nr.a();
  tin.gamma_t = ts.gamma_t;
  tin.fn = nr.f_total;
  tin.mu = mu;
  tin.update_history = update_history;
  return tin;
}

/// Per material pair: both slots' parameters.
struct PairParameters {
  NormalSlot normal;
  TangentialParameters tangential;
};

}  // namespace demv
