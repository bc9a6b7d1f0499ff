// tangential_liggghts_history.h — replica of LIGGGHTS 3.8.0 `tangential history`
// (tangential_model_history.h, TangentialModel<TANGENTIAL_HISTORY>::surfacesIntersect).
//
// History: the shear displacement s (3 doubles).
//   s += v_t dt; s -= (s . n) n          (projected; the magnitude is NOT kept)
//   F_e = -k_t s with the current k_t
//   F_lim = mu |F_n| (total normal force)
//   |F_e| > F_lim: F_e scaled to F_lim, s = -F_e / k_t, no damping this step
//   otherwise:     F_t = F_e - gamma_t v_t
// Set-up (history update off) leaves s as it is, also on slip.
#pragma once

#include <array>
#include <string_view>

#include "inline.h"
#include "model_info.h"
#include "tangential_slot.h"
#include "tangential_stiffness.h"

namespace demv {

struct LiggghtsHistoryTangential : MindlinStiffness {
  static constexpr std::string_view name = "liggghts_history";
  static constexpr std::string_view description =
      "LIGGGHTS 3.8.0 tangential history: projected shear displacement, rescaled on slip";
  static constexpr std::array<HistoryEntry, 1> history_layout = {HistoryEntry{"s", HistoryKind::shear_displacement, 3}};
  static constexpr std::size_t history_size = history_size_of(history_layout);
  static constexpr std::string_view history = "shear displacement s";
  static constexpr ArmConvention arms = ArmConvention::liggghts;
  static constexpr std::string_view friction_limit = "mu |F_n|";
  static constexpr std::string_view coulomb_check = "elastic";
  static constexpr std::array<std::string_view, 0> coulomb_checks = {};
  static constexpr std::array<CodeOffer, 1> offered_by = {CodeOffer{"liggghts", "history", {"hertz", "hooke"}}};
  static constexpr std::array<std::string_view, 3> fields = kTangentialFields;
  static constexpr bool closes_ledger = false;  // the projection shortens the spring (MODEL.md §5.5)

  /// F_lim = mu |F_n| (the total normal force)
  template <class L>
  DEMV_INLINE static L friction_limit_of(const L& mu, const L& fn) {
    return mu * lane_fabs(fn);
  }

  template <class L>
  DEMV_INLINE TangentialOutput<L> evaluate(History<L, history_size>& h, const TangentialInput<L>& in) const {
    TangentialOutput<L> out;
    V3<L> s = h.vec(0);
    const V3<L> s_projected_old = s - dot(s, in.n) * in.n;
    out.f_start = -in.kt * (in.update_history ? s_projected_old : s);
    if (in.update_history) {
      s += in.vt * in.dt;
      s -= dot(s, in.n) * in.n;
    }
    const V3<L> fe = -in.kt * s;
    const L f_shear = in.kt * norm(s);
    const L f_lim = friction_limit_of(in.mu, in.fn);
    const Mask<L> slip = f_shear > f_lim;
    out.state = slip_state<L>(slip, norm(out.f_start) < f_lim);
    out.lambda = select(slip, L(0.0), L(1.0));
    const Mask<L> stretched = norm(s) != 0.0;
    const V3<L> fe_limited = fe * L(f_lim / f_shear);
    if (in.update_history) s = select(slip && stretched, V3<L>(-fe_limited / in.kt), s);
    out.force = select(slip, select(stretched, fe_limited, zero3<L>()), V3<L>(fe - in.gamma_t * in.vt));
    if (in.update_history) h.set_vec(0, s);
    out.f_elastic = -in.kt * s;
    if (!in.update_history) out.f_elastic = select(slip, out.force, out.f_elastic);
    out.f_viscous = out.force - out.f_elastic;
    return out;
  }
};

}  // namespace demv
