// tangential_lammps.h — replicas of LAMMPS 29Sep2021 `pair granular` tangential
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
// k_t as LAMMPS defines it (stiffness()): mindlin* k_t = KT a with KT = kappa 8 G*
// (a = sqrt(R* delta), with the hooke law too); linear_history a constant k_t:
// the case's `kt` when given, else kappa k_n with the hooke law (a constant) and,
// with hertz, the Mindlin-type kappa 8 G* a (a native extension LAMMPS has no
// counterpart of). The relative velocity uses the full radii, the torque arm
// R - delta/2 (ArmConvention::lammps).
#pragma once

#include <cmath>
#include <span>
#include <string_view>

#include "inline.h"
#include "tangential_slot.h"
#include "tangential_stiffness.h"

namespace demv {

/// LAMMPS pair_granular.cpp: `#define EPSILON 1e-10`, the threshold of the frame update.
inline constexpr double kLammpsFrameEpsilon = 1e-10;

template <bool ForceHistory, bool Rescale, bool ConstantStiffness = false>
struct LammpsTangential {
  static constexpr std::size_t history_size = Rescale ? 4 : 3;
  static constexpr ArmConvention arms = ArmConvention::lammps;
  static constexpr bool force_history = ForceHistory;  // h is the force itself, not a displacement

  static Vec3 elastic_force(const Vec3& h, double kt) { return ForceHistory ? h : Vec3(-kt * h); }

  TangentialStiffness stiffness(const NormalSlot& slot, const NormalResult& nr, const TangentialParameters& p) const {
    if constexpr (ConstantStiffness) {
      return p.kt ? with_damping(*p.kt, nr, p) : mindlin_stiffness(slot, nr, p);
    } else {
      return with_damping(p.kappa * 8.0 * p.shear_eff * nr.elastic.a, nr, p);
    }
  }

  DEMV_INLINE TangentialOutput evaluate(std::span<double, history_size> hist, const TangentialInput& in) const {
    TangentialOutput out;
    const double kt = in.kt;
    const double f_lim = in.mu * std::fabs(in.fn);
    Vec3 h = load_vec(hist);
    if constexpr (Rescale) {
      if (in.a < hist[3]) h *= in.a / hist[3];
    }
    if (in.update_history) {
      const double rsht = h.dot(in.n);
      const bool frame_update = ForceHistory ? std::fabs(rsht) > kLammpsFrameEpsilon * f_lim
                                             : std::fabs(rsht) * kt > kLammpsFrameEpsilon * f_lim;
      if (frame_update) {
        const double shrmag = h.norm();
        h -= rsht * in.n;
        const double prjmag = h.norm();
        h *= prjmag > 0.0 ? shrmag / prjmag : 0.0;
      }
    }
    out.f_start = elastic_force(h, kt);
    if (in.update_history) {
      if constexpr (ForceHistory) {
        h -= kt * in.dt * in.vt;
      } else {
        h += in.dt * in.vt;
      }
      if constexpr (Rescale) hist[3] = in.a;
    }
    const Vec3 damping = -in.gamma_t * in.vt;
    Vec3 fs = damping + elastic_force(h, kt);
    const double fs_mag = fs.norm();
    if (fs_mag > f_lim) {
      out.state = (out.f_start + damping).norm() < f_lim ? SlipState::slip_inside_step : SlipState::slip_from_start;
      if (h.norm() != 0.0) {
        const Vec3 at_limit = fs * (f_lim / fs_mag);
        h = ForceHistory ? Vec3(at_limit - damping) : Vec3(-(at_limit - damping) / kt);
        fs = at_limit;
      } else {
        fs = Vec3::Zero();
      }
    }
    store_vec(hist, h);
    out.force = fs;
    out.f_elastic = elastic_force(h, kt);
    out.f_viscous = out.force - out.f_elastic;
    out.lambda = 1.0;
    return out;
  }
};

struct LammpsLinearHistoryTangential : LammpsTangential<false, false, true> {
  static constexpr std::string_view name = "lammps_linear_history";
};
struct LammpsMindlinTangential : LammpsTangential<false, false> {
  static constexpr std::string_view name = "lammps_mindlin";
};
struct LammpsMindlinRescaleTangential : LammpsTangential<false, true> {
  static constexpr std::string_view name = "lammps_mindlin_rescale";
};
struct LammpsMindlinForceTangential : LammpsTangential<true, false> {
  static constexpr std::string_view name = "lammps_mindlin_force";
};
struct LammpsMindlinRescaleForceTangential : LammpsTangential<true, true> {
  static constexpr std::string_view name = "lammps_mindlin_rescale_force";
};

}  // namespace demv
