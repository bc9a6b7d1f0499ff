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

#include <algorithm>
#include <span>
#include <string_view>

#include "inline.h"
#include "tangential_slot.h"
#include "tangential_stiffness.h"

namespace demv {

struct IncrementalRescaleTangential : MindlinStiffness {
  static constexpr std::size_t history_size = 3;
  static constexpr ArmConvention arms = ArmConvention::liggghts;
  static constexpr std::string_view name = "incremental_rescale";

  DEMV_INLINE TangentialOutput evaluate(std::span<double, history_size> h, const TangentialInput& in) const {
    TangentialOutput out;
    const Vec3 stored = load_vec(h);
    out.f_start = in.update_history ? rotate_into_plane(stored, in.n) : stored;
    Vec3 fe = out.f_start;
    if (in.update_history) fe += -in.kt * in.dt * in.vt;
    const double f_lim = in.mu * std::max(in.fn, 0.0);
    if (fe.norm() > f_lim) {
      out.state = out.f_start.norm() < f_lim ? SlipState::slip_inside_step : SlipState::slip_from_start;
      out.lambda = 0.0;
      fe = scale_to_magnitude(fe, f_lim);
      out.f_viscous = Vec3::Zero();
    } else {
      out.f_viscous = -in.gamma_t * in.vt;
    }
    out.f_elastic = fe;
    out.force = fe + out.f_viscous;
    if (in.update_history) store_vec(h, fe);
    return out;
  }
};

}  // namespace demv
