// tangential_proposed.h — the proposed model: incremental elastic force, split
// elastic/slip displacement, sub-step friction limit (MODEL.md §4).
//
// History: the elastic force F_e (3 doubles). Each step:
//   1. F_e rotated into the current tangent plane, magnitude kept      (choice)
//   2. dF_e = -k_t v_t dt,  F_v = -gamma_t v_t
//   3. F_lim = mu max(F_n, 0)                                          (choice)
//      coulomb_check = elastic (the model):
//        stick             |F_e + dF_e| <= F_lim:  F_e += dF_e, lambda = 1
//        slip inside step  |F_e| < F_lim:  lambda from slip_fraction.h,
//                          F_e += lambda dF_e (|F_e| = F_lim, direction of the onset)
//        slip from start   |F_e| >= F_lim: lambda = 0, F_e <- F_lim F_e / |F_e|
//   (norms are compared as squares, |F|^2 <= F_lim^2 with F_lim >= 0: the same test without a square root)
//      coulomb_check = total (the draft's pathological variant): the trial
//        total force T = F_e + dF_e + F_v is checked; on slip the total sits at
//        the limit, F_t = F_lim T / |T|, and the spring is reset to F_t - F_v.
//   4. F_t = F_e + lambda F_v (the viscous force acts on the stick fraction; choice)
#pragma once

#include <algorithm>
#include <span>
#include <string_view>

#include "inline.h"
#include "slip_fraction.h"
#include "tangential_slot.h"
#include "tangential_stiffness.h"

namespace demv {

enum class CoulombCheck { elastic, total };

struct ProposedTangential : MindlinStiffness {
  static constexpr std::size_t history_size = 3;
  static constexpr ArmConvention arms = ArmConvention::liggghts;
  static constexpr std::string_view name = "proposed";
  static constexpr bool force_history = true;  // the history is the elastic force itself (the replay reads it so)

  CoulombCheck check = CoulombCheck::elastic;

  static double friction_limit(double mu, double fn) { return mu * std::max(fn, 0.0); }

  DEMV_INLINE TangentialOutput evaluate(std::span<double, history_size> h, const TangentialInput& in) const {
    TangentialOutput out;
    const Vec3 stored = load_vec(h);
    out.f_start = in.update_history ? rotate_into_plane(stored, in.n) : stored;
    const Vec3 df = in.update_history ? Vec3(-in.kt * in.dt * in.vt) : Vec3::Zero();
    const Vec3 fv = -in.gamma_t * in.vt;
    const double f_lim = friction_limit(in.mu, in.fn);
    if (check == CoulombCheck::elastic) {
      evaluate_elastic_check(out, df, fv, f_lim);
    } else {
      evaluate_total_check(out, df, fv, f_lim);
    }
    if (in.update_history) store_vec(h, out.f_elastic);
    return out;
  }

 private:
  DEMV_INLINE static void evaluate_elastic_check(TangentialOutput& out, const Vec3& df, const Vec3& fv, double f_lim) {
    const Vec3 trial = out.f_start + df;
    if (trial.squaredNorm() <= f_lim * f_lim) {
      out.state = SlipState::stick;
      out.lambda = 1.0;
      out.f_elastic = trial;
    } else if (out.f_start.squaredNorm() < f_lim * f_lim) {
      out.state = SlipState::slip_inside_step;
      out.lambda = slip_fraction(out.f_start, df, f_lim);
      out.f_elastic = out.f_start + out.lambda * df;
    } else {
      out.state = SlipState::slip_from_start;
      out.lambda = 0.0;
      out.f_elastic = scale_to_magnitude(out.f_start, f_lim);
    }
    out.f_viscous = out.lambda * fv;
    out.force = out.f_elastic + out.f_viscous;
  }

  DEMV_INLINE static void evaluate_total_check(TangentialOutput& out, const Vec3& df, const Vec3& fv, double f_lim) {
    const Vec3 trial = out.f_start + df + fv;
    out.f_viscous = fv;
    if (trial.squaredNorm() <= f_lim * f_lim) {
      out.state = SlipState::stick;
      out.lambda = 1.0;
      out.f_elastic = out.f_start + df;
      out.force = trial;
      return;
    }
    const Vec3 start_total = out.f_start + fv;
    if (start_total.squaredNorm() < f_lim * f_lim) {
      out.state = SlipState::slip_inside_step;
      out.lambda = slip_fraction(start_total, df, f_lim);
    } else {
      out.state = SlipState::slip_from_start;
      out.lambda = 0.0;
    }
    out.force = scale_to_magnitude(trial, f_lim);
    out.f_elastic = out.force - fv;
  }
};

}  // namespace demv
