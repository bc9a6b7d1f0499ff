// lammps_granular_tangential.h — the shared kernel of the replicas of LAMMPS 29Sep2021 `pair granular` tangential
// sub-models with history (src/GRANULAR/pair_granular.cpp, compute()):
//   linear_history, mindlin, mindlin_rescale, mindlin/force, mindlin_rescale/force.
//
// History h: a displacement (linear_history, mindlin, mindlin_rescale) or a force
// (the /force variants), plus the previous contact radius a for the _rescale ones.
//   rescale:    if a < h[3]: h[0..2] *= a / h[3]         (every evaluation, set-up too)
//   frame:      rsht = h . n; if |rsht| (k_t for displacements) > EPSILON F_lim:
//               h -= rsht n, then scaled back to its former magnitude
//   increment:  displacement h += v_t dt;  force h -= k_t v_t dt
//   _rescale:   h[3] = a
//   trial:      F_s = -gamma_t v_t + (-k_t h | h)
//   F_lim = mu |F_n| (total normal force); Coulomb check on the TOTAL trial force:
//   |F_s| > F_lim (and h != 0): the history is reset so that the total force sits
//               at the limit, h = -(F_lim F_s/|F_s| + gamma_t v_t) / k_t (| without
//               the -1/k_t for forces), F_s scaled to F_lim; h = 0: F_s = 0.
// k_t as LAMMPS defines it (stiffness()): mindlin* k_t = KT a with KT = kt_over_kn 8 G*
// (a = sqrt(R* delta), with the hooke law too); linear_history a constant k_t:
// the case's `kt` when given, else kt_over_kn k_n with the hooke law (a constant) and,
// with hertz, the Mindlin-type kt_over_kn 8 G* a (a native extension LAMMPS has no
// counterpart of). The relative velocity uses the full radii, the torque arm
// R - delta/2 (ArmConvention::lammps).
#pragma once

#include <array>
#include <cmath>
#include <string_view>

#include "inline.h"
#include "model_info.h"
#include "tangential_slot.h"
#include "tangential_stiffness.h"

namespace demv {

/// LAMMPS pair_granular.cpp: `#define EPSILON 1e-10`, the threshold of the frame update.
inline constexpr double kLammpsFrameEpsilon = 1e-10;

template <bool ForceHistory, bool Rescale, bool ConstantStiffness = false>
struct LammpsTangential {
  static constexpr std::array<HistoryEntry, Rescale ? 2 : 1> history_layout = [] {
    constexpr HistoryEntry h = ForceHistory ? HistoryEntry{"h", HistoryKind::elastic_force, 3}
                                            : HistoryEntry{"h", HistoryKind::shear_displacement, 3};
    if constexpr (Rescale) {
      return std::array<HistoryEntry, 2>{h, HistoryEntry{"a_old", HistoryKind::contact_radius, 1}};
    } else {
      return std::array<HistoryEntry, 1>{h};
    }
  }();
  static constexpr std::size_t history_size = history_size_of(history_layout);
  static constexpr ArmConvention arms = ArmConvention::lammps;
  static constexpr std::string_view friction_limit = "mu |F_n|";
  static constexpr std::string_view coulomb_check = "total";
  static constexpr std::array<std::string_view, 0> coulomb_checks = {};
  static constexpr bool closes_ledger = false;  // the reset is not a return to the limit (MODEL.md §7.4)
  /// LIGGGHTS' k_t is these k_t only with hertz (mindlin*) or hooke (linear_history's kt_over_kn k_n)
  static constexpr std::array<std::string_view, 1> plugin_normal_laws = {ConstantStiffness ? "hooke" : "hertz"};

  /// F_lim = mu |F_n| (the total normal force)
  template <class L>
  DEMV_INLINE static L friction_limit_of(const L& mu, const L& fn) {
    return mu * lane_fabs(fn);
  }

  template <class L>
  DEMV_INLINE static V3<L> elastic_force(const V3<L>& h, const L& kt) {
    if constexpr (ForceHistory) {
      return h;
    } else {
      return -kt * h;
    }
  }

  template <class L>
  DEMV_INLINE TangentialStiffness<L> stiffness(const NormalSlot& slot, const NormalResult<L>& nr,
                                               const TangentialParameters& p) const {
    if constexpr (ConstantStiffness) {
      return p.kt ? with_damping(L(*p.kt), nr, p) : mindlin_stiffness(slot, nr, p);
    } else {
      return with_damping(L(p.kt_over_kn * 8.0 * p.shear_eff * nr.elastic.a), nr, p);
    }
  }

  template <class L>
  DEMV_INLINE TangentialOutput<L> evaluate(History<L, history_size>& hist, const TangentialInput<L>& in) const {
    TangentialOutput<L> out;
    const L kt = in.kt;
    const L f_lim = friction_limit_of(in.mu, in.fn);
    V3<L> h = hist.vec(0);
    if constexpr (Rescale) h = select(in.a < hist.get(3), V3<L>(h * L(in.a / hist.get(3))), h);
    if (in.update_history) {
      const L rsht = dot(h, in.n);
      const Mask<L> frame_update = ForceHistory ? Mask<L>(lane_fabs(rsht) > kLammpsFrameEpsilon * f_lim)
                                                : Mask<L>(lane_fabs(rsht) * kt > kLammpsFrameEpsilon * f_lim);
      const L shrmag = norm(h);
      const V3<L> projected = h - rsht * in.n;
      const L prjmag = norm(projected);
      const V3<L> restored = projected * select(prjmag > 0.0, L(shrmag / prjmag), L(0.0));
      h = select(frame_update, restored, h);
    }
    out.f_start = elastic_force(h, kt);
    if (in.update_history) {
      if constexpr (ForceHistory) {
        h -= kt * in.dt * in.vt;
      } else {
        h += in.dt * in.vt;
      }
      if constexpr (Rescale) hist.set(3, in.a);
    }
    const V3<L> damping = -in.gamma_t * in.vt;
    const V3<L> trial = damping + elastic_force(h, kt);
    const L fs_mag = norm(trial);
    const Mask<L> slip = fs_mag > f_lim;
    out.state = slip_state<L>(slip, norm(out.f_start + damping) < f_lim);
    const Mask<L> loaded = norm(h) != 0.0;
    const V3<L> at_limit = trial * L(f_lim / fs_mag);
    const V3<L> reset = ForceHistory ? V3<L>(at_limit - damping) : V3<L>(-(at_limit - damping) / kt);
    h = select(slip && loaded, reset, h);
    const V3<L> fs = select(slip, select(loaded, at_limit, zero3<L>()), trial);
    hist.set_vec(0, h);
    out.force = fs;
    out.f_elastic = elastic_force(h, kt);
    out.f_viscous = out.force - out.f_elastic;
    out.lambda = L(1.0);
    return out;
  }
};

inline constexpr std::array<std::string_view, 3> kLammpsMindlinFields = kTangentialFields;

}  // namespace demv
