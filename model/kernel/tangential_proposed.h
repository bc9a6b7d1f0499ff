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
//   (norms are compared as squares, |F|^2 <= F_lim^2 with F_lim >= 0: the same test without a square root;
//   the onset's lambda and the rescale to the limit are computed only when a lane needs them, as
//   slip_fraction always was: in lanes of sticking contacts their square roots and divisions are saved)
//      coulomb_check = total (the draft's pathological variant): the trial
//        total force T = F_e + dF_e + F_v is checked; on slip the total sits at
//        the limit, F_t = F_lim T / |T|, and the spring is reset to F_t - F_v.
//   4. F_t = F_e + lambda F_v (the viscous force acts on the stick fraction; choice)
#pragma once

#include <array>
#include <string_view>

#include "inline.h"
#include "model_info.h"
#include "slip_fraction.h"
#include "tangential_slot.h"
#include "tangential_stiffness.h"

namespace demv {

enum class CoulombCheck { elastic, total };

inline constexpr std::array<std::string_view, 2> kCoulombCheckNames = {"elastic", "total"};

struct ProposedTangential : MindlinStiffness {
  static constexpr std::string_view name = "proposed";
  static constexpr std::string_view description =
      "incremental elastic force, elastic/slip split at the sub-step of the limit, Coulomb on F_e";
  static constexpr std::array<HistoryEntry, 1> history_layout = {HistoryEntry{"F_e", HistoryKind::elastic_force, 3}};
  static constexpr std::size_t history_size = history_size_of(history_layout);
  static constexpr std::string_view history = "elastic force F_e";
  static constexpr ArmConvention arms = ArmConvention::liggghts;
  static constexpr std::string_view friction_limit = "mu max(F_n, 0)";
  static constexpr std::string_view coulomb_check = "elastic";
  static constexpr std::array<std::string_view, 2> coulomb_checks = kCoulombCheckNames;
  // `tangential proposed` of the LIGGGHTS plugin (model/liggghts), also `demv/proposed`
  static constexpr std::array<CodeOffer, 1> offered_by = {CodeOffer{"liggghts", "proposed", {"hertz", "hooke"}}};
  static constexpr std::array<std::string_view, 4> fields = {"friction", "kt_over_kn", "tangential_damping_ratio",
                                                            "coulomb_check"};
  static constexpr bool closes_ledger = true;  // MODEL.md §5.5

  CoulombCheck check = CoulombCheck::elastic;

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
    const V3<L> df = in.update_history ? V3<L>(-in.kt * in.dt * in.vt) : zero3<L>();
    const V3<L> fv = -in.gamma_t * in.vt;
    const L f_lim = friction_limit_of(in.mu, in.fn);
    if (check == CoulombCheck::elastic) {
      evaluate_elastic_check(out, df, fv, f_lim);
    } else {
      evaluate_total_check(out, df, fv, f_lim);
    }
    if (in.update_history) h.set_vec(0, out.f_elastic);
    return out;
  }

 private:
  template <class L>
  DEMV_INLINE static void evaluate_elastic_check(TangentialOutput<L>& out, const V3<L>& df, const V3<L>& fv,
                                                 const L& f_lim) {
    const V3<L> trial = out.f_start + df;
    const L limit2 = f_lim * f_lim;
    const Mask<L> stick = squared_norm(trial) <= limit2;
    const Mask<L> inside = squared_norm(out.f_start) < limit2;
    out.state = slip_state<L>(!stick, inside);
    const Mask<L> onset = !stick && inside;
    const L lambda_onset = any(onset) ? slip_fraction(out.f_start, df, f_lim) : L(0.0);
    out.lambda = select(stick, L(1.0), select(inside, lambda_onset, L(0.0)));
    const Mask<L> from_start = !stick && !inside;
    const V3<L> at_limit = any(from_start) ? scale_to_magnitude(out.f_start, f_lim) : zero3<L>();
    out.f_elastic = select(stick, trial, select(inside, V3<L>(out.f_start + out.lambda * df), at_limit));
    out.f_viscous = out.lambda * fv;
    out.force = out.f_elastic + out.f_viscous;
  }

  template <class L>
  DEMV_INLINE static void evaluate_total_check(TangentialOutput<L>& out, const V3<L>& df, const V3<L>& fv,
                                               const L& f_lim) {
    const V3<L> trial = out.f_start + df + fv;
    const L limit2 = f_lim * f_lim;
    out.f_viscous = fv;
    const Mask<L> stick = squared_norm(trial) <= limit2;
    const V3<L> start_total = out.f_start + fv;
    const Mask<L> inside = squared_norm(start_total) < limit2;
    out.state = slip_state<L>(!stick, inside);
    const Mask<L> onset = !stick && inside;
    const L lambda_onset = any(onset) ? slip_fraction(start_total, df, f_lim) : L(0.0);
    out.lambda = select(stick, L(1.0), select(inside, lambda_onset, L(0.0)));
    const V3<L> at_limit = any(!stick) ? scale_to_magnitude(trial, f_lim) : zero3<L>();
    out.force = select(stick, trial, at_limit);
    out.f_elastic = select(stick, V3<L>(out.f_start + df), V3<L>(at_limit - fv));
  }
};

}  // namespace demv
