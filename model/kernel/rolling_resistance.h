// rolling_resistance.h — the rolling slot: a torque against the relative rolling of
// the two surfaces in contact (model/MODEL.md §9), after LIGGGHTS 3.8.0
// `rolling_friction cdt|epsd2` (rolling_model_cdt.h, rolling_model_epsd2.h:
// RollingModel<...>::surfacesIntersect; Ai, Chen, Rotter & Ooi, Powder Technol. 206
// (2011) 269-282, models A and C).
//
//   relative rotation  w_r = w_i - w_j                              (pair)
//                      w_r = (R_i - delta/2) w_i / (R_i - delta)     (wall: LIGGGHTS' surface model)
//   none    M = 0
//   cdt     M = mu_r F_e R* w_r / |w_r|, less its normal part (M . n) n;   M = 0 when w_r = 0
//           F_e = k_n delta, the elastic normal force (no damping, no clamp)
//   epsd2   M = M_prev + k_r dt (w_r - (w_r . n) n),   k_r = k_t R*^2 (k_t: the contact's
//           Mindlin-type stiffness, tangential_stiffness.h);
//           |M| > mu_r |F_n| R* (F_n: the applied normal force): M scaled to that magnitude;
//           M_prev <- M when the history advances (not at set-up), 0 at first touch; no dashpot
// Particle i takes the torque -M, particle j +M (a wall: none). R* is R_i for a wall.
// Templates over the lane type (lanes.h): one statement of each law for a contact or many.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "inline.h"
#include "lanes.h"
#include "vec3.h"

namespace demv {

enum class RollingModel { none, cdt, epsd2 };

/// contact.rolling: the rolling slot's models, in the order of RollingModel.
inline constexpr std::array<std::string_view, 3> kRollingModelNames = {"none", "cdt", "epsd2"};

/// The case fields each rolling model reads, in the order of RollingModel.
inline constexpr std::array<std::string_view, 1> kRollingFrictionField = {"rolling_friction"};
/// The case fields rolling model m reads: none reads none.
inline constexpr std::span<const std::string_view> rolling_fields(RollingModel m) {
  return m == RollingModel::none ? std::span<const std::string_view>() : std::span<const std::string_view>(kRollingFrictionField);
}

/// The rolling slot of a run: its model and the coefficient of rolling friction mu_r (contact.rolling_friction).
struct RollingParameters {
  RollingModel model = RollingModel::none;
  double mu_r = 0.0;
  bool on() const { return model != RollingModel::none; }
  /// the rolling spring of epsd2 carries a torque from step to step
  bool has_history() const { return model == RollingModel::epsd2; }
};

/// What one evaluation of the rolling slot reads.
template <class L = double>
struct RollingInput {
  V3<L> n;          // unit normal, from j to i
  V3<L> wr;         // relative rotation w_r (the head)
  L r_eff;          // R* (R_i for a wall)
  L f_elastic;      // k_n delta
  L f_normal;       // applied normal force
  L kt;             // the contact's tangential stiffness (epsd2's k_r = k_t R*^2)
  double dt = 0.0;
  bool update_history = true;
};

/// The torque M (-M on i, +M on j) and the rolling spring's stiffness k_r (0 without a spring).
template <class L = double>
struct RollingOutput {
  V3<L> torque;
  L kr;
};

/// The relative rotation of a wall contact: (R_i - delta/2) w_i / (R_i - delta), as LIGGGHTS'
/// surface model forms it (cr w_i / r, surface_model_default.h).
template <class L>
DEMV_INLINE V3<L> wall_rolling_rotation(const V3<L>& wi, const L& radius, const L& overlap, const L& distance) {
  const L cr = radius - 0.5 * overlap;
  const L rinv = L(1.0) / distance;
  return V3<L>(cr * wi.x * rinv, cr * wi.y * rinv, cr * wi.z * rinv);
}

/// cdt: a torque of constant magnitude mu_r F_e R* against w_r, its normal part removed.
template <class L>
DEMV_INLINE RollingOutput<L> cdt_torque(const RollingInput<L>& in, double mu_r) {
  RollingOutput<L> out;
  const L wr_mag = norm(in.wr);
  const auto turning = wr_mag > 0.0;
  const L scale = select(turning, L(mu_r * in.f_elastic * in.r_eff / wr_mag), L(0.0));
  const V3<L> m = in.wr * scale;
  out.torque = m - in.n * dot(m, in.n);
  out.kr = L(0.0);
  return out;
}

/// epsd2: the rolling spring's torque, incremented by k_r w_t dt and limited to mu_r |F_n| R*;
/// `m_prev` (the history) becomes the torque when the history advances.
template <class L>
DEMV_INLINE RollingOutput<L> epsd2_torque(V3<L>& m_prev, const RollingInput<L>& in, double mu_r) {
  RollingOutput<L> out;
  const V3<L> wt = in.wr - in.n * dot(in.wr, in.n);
  out.kr = in.kt * in.r_eff * in.r_eff;
  const V3<L> dm = wt * (in.dt * out.kr);
  V3<L> m = m_prev + dm;
  const L m_mag = norm(m);
  const L m_max = lane_fabs(in.f_normal) * in.r_eff * mu_r;
  const auto over = m_mag > m_max;
  const L factor = select(over, L(m_max / m_mag), L(1.0));
  m = select(over, V3<L>(m * factor), m);
  if (in.update_history) m_prev = m;
  out.torque = m;
  return out;
}

/// The rolling slot: model p.model on input in (m_prev: epsd2's history).
template <class L>
DEMV_INLINE RollingOutput<L> rolling_torque(const RollingParameters& p, V3<L>& m_prev, const RollingInput<L>& in) {
  switch (p.model) {
    case RollingModel::cdt:
      return cdt_torque(in, p.mu_r);
    case RollingModel::epsd2:
      return epsd2_torque(m_prev, in, p.mu_r);
    case RollingModel::none:
      break;
  }
  return RollingOutput<L>{zero3<L>(), L(0.0)};
}

}  // namespace demv
