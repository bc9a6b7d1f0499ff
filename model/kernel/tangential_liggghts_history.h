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

#include <cmath>
#include <span>
#include <string_view>

#include "inline.h"
#include "tangential_slot.h"
#include "tangential_stiffness.h"

namespace demv {

struct LiggghtsHistoryTangential : MindlinStiffness {
  static constexpr std::size_t history_size = 3;
  static constexpr ArmConvention arms = ArmConvention::liggghts;
  static constexpr std::string_view name = "liggghts_history";

  DEMV_INLINE TangentialOutput evaluate(std::span<double, history_size> h, const TangentialInput& in) const {
    TangentialOutput out;
    Vec3 s = load_vec(h);
    const Vec3 s_projected_old = s - s.dot(in.n) * in.n;
    out.f_start = -in.kt * (in.update_history ? s_projected_old : s);
    if (in.update_history) {
      s += in.vt * in.dt;
      s -= s.dot(in.n) * in.n;
    }
    Vec3 fe = -in.kt * s;
    const double f_shear = in.kt * s.norm();
    const double f_lim = in.mu * std::fabs(in.fn);
    if (f_shear > f_lim) {
      out.state = out.f_start.norm() < f_lim ? SlipState::slip_inside_step : SlipState::slip_from_start;
      out.lambda = 0.0;
      if (s.norm() != 0.0) {
        fe *= f_lim / f_shear;
        if (in.update_history) s = -fe / in.kt;
        out.force = fe;
      } else {
        out.force = Vec3::Zero();
      }
    } else {
      out.force = fe - in.gamma_t * in.vt;
    }
    if (in.update_history) store_vec(h, s);
    out.f_elastic = -in.kt * s;
    if (out.state != SlipState::stick && !in.update_history) out.f_elastic = out.force;
    out.f_viscous = out.force - out.f_elastic;
    return out;
  }
};

}  // namespace demv
