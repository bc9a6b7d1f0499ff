// tangential_incremental_rescale.h — incremental elastic force, rescaled to the
// friction limit at the step's end, no sub-step (MODEL.md §3, variant 3).
//
// History: the elastic force F_e (3 doubles).
//   F_e rotated into the tangent plane keeping its magnitude, F_e += -k_t v_t dt
//   F_lim = mu max(F_n, 0)   (choice: the proposed model's limit, so that the two
//                             differ only by the sub-step and the slip direction)
//   |F_e| > F_lim: F_e <- F_lim F_e / |F_e| (direction of the trial), no damping
//   otherwise:     F_t = F_e - gamma_t v_t
#pragma once

#include <array>
#include <string_view>

#include "inline.h"
#include "model_info.h"
#include "tangential_slot.h"
#include "tangential_stiffness.h"

namespace demv {

struct IncrementalRescaleTangential : MindlinStiffness {
  static constexpr std::string_view name = "incremental_rescale";
  static constexpr std::string_view description =
      "incremental elastic force rescaled to the limit at the step's end, no sub-step";
  static constexpr std::array<HistoryEntry, 1> history_layout = {HistoryEntry{"F_e", HistoryKind::elastic_force, 3}};
  static constexpr std::size_t history_size = history_size_of(history_layout);
  static constexpr std::string_view history = "elastic force F_e";
  static constexpr ArmConvention arms = ArmConvention::liggghts;
  static constexpr std::string_view friction_limit = "mu max(F_n, 0)";
  static constexpr std::string_view coulomb_check = "elastic";
  static constexpr std::array<std::string_view, 0> coulomb_checks = {};
  static constexpr std::array<CodeOffer, 0> offered_by = {};
  static constexpr std::array<std::string_view, 3> fields = kTangentialFields;
  static constexpr bool closes_ledger = true;  // a rescale to the limit is booked as friction (MODEL.md §5.3)

  /// F_lim = mu max(F_n, 0)
  template <class L>
  DEMV_INLINE static L friction_limit_of(const L& mu, const L& fn) {
    return mu * std_max(fn, 0.0);
  }

  template <class L>
  DEMV_INLINE TangentialOutput<L> evaluate(History<L, history_size>& h, const TangentialInput<L>& in) const {
    TangentialOutput<L> out;
    const V3<L> stored = h.vec(0);
    out.f_start = in.update_history ? rotate_into_plane(stored, in.n) : stored;
    V3<L> fe = out.f_start;
    if (in.update_history) fe += -in.kt * in.dt * in.vt;
    const L f_lim = friction_limit_of(in.mu, in.fn);
    const Mask<L> slip = norm(fe) > f_lim;
    out.state = slip_state<L>(slip, norm(out.f_start) < f_lim);
    out.lambda = select(slip, L(0.0), L(1.0));
    fe = select(slip, scale_to_magnitude(fe, f_lim), fe);
    out.f_viscous = select(slip, zero3<L>(), V3<L>(-in.gamma_t * in.vt));
    out.f_elastic = fe;
    out.force = fe + out.f_viscous;
    if (in.update_history) h.set_vec(0, fe);
    return out;
  }
};

}  // namespace demv
