// tangential_stiffness.h — k_t and gamma_t, which each tangential model
// computes from what the normal slot gives it (model/MODEL.md §2, §3).
//
// Mindlin-type stiffness (the proposed, LIGGGHTS and incremental models):
//   hooke k_t = kappa k_n;  hertz k_t = kappa 8 G* a   (kappa = kt_over_kn, 1 = Mindlin)
// The LAMMPS replicas follow LAMMPS' own definitions (tangential_lammps.h):
//   linear_history k_t = the constant `kt` when given; mindlin* k_t = kappa 8 G* a with either law.
// Damping: gamma_t = r_t gamma_n, r_t = the given ratio, else sqrt(k_t / S_n)
//   (equal damping ratios: reproduces both LIGGGHTS forms -2 beta sqrt(m* k_t) and
//   -2 sqrt(5/6) beta sqrt(S_t m*), and is the xgammat LAMMPS needs to match them).
#pragma once

#include <cmath>
#include <optional>

#include "normal_force.h"
#include "tangential_slot.h"

namespace demv {

/// Per material pair: what the tangential slot needs besides the normal result.
struct TangentialParameters {
  double kappa = 1.0;                            // kt_over_kn
  double shear_eff = 0.0;                        // G* (LIGGGHTS' form)
  std::optional<double> damping_ratio;           // r_t; absent: sqrt(k_t / S_n)
  std::optional<double> kt;                      // N/m: a constant k_t, for the models that take one
};

struct TangentialStiffness {
  double kt = 0.0;
  double gamma_t = 0.0;
};

/// gamma_t = r_t gamma_n for a model's k_t.
inline TangentialStiffness with_damping(double kt, const NormalResult& nr, const TangentialParameters& p) {
  TangentialStiffness s;
  s.kt = kt;
  const double ratio = p.damping_ratio ? *p.damping_ratio
                       : nr.elastic.sn > 0.0 ? std::sqrt(s.kt / nr.elastic.sn)
                                             : 0.0;
  s.gamma_t = ratio * nr.gamma_n;
  return s;
}

/// k_t of the Mindlin type for the pair's elastic law, and gamma_t.
inline TangentialStiffness mindlin_stiffness(const NormalSlot& slot, const NormalResult& nr,
                                             const TangentialParameters& p) {
  return with_damping(slot.law() == NormalLaw::hooke ? p.kappa * nr.elastic.kn
                                                     : p.kappa * 8.0 * p.shear_eff * nr.elastic.a,
                      nr, p);
}

/// The stiffness every model uses unless it defines its own.
struct MindlinStiffness {
  TangentialStiffness stiffness(const NormalSlot& slot, const NormalResult& nr, const TangentialParameters& p) const {
    return mindlin_stiffness(slot, nr, p);
  }
};

/// What the tangential model receives for one evaluation: the contact's normal
/// and tangential velocity, the normal slot's result and the model's stiffness.
inline TangentialInput tangential_input(const Vec3& n, const Vec3& vt, const NormalResult& nr,
                                        const TangentialStiffness& ts, double dt, double mu, bool update_history) {
  TangentialInput tin;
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
