// tangential_none.h — the explicit "none" slot: no tangential force, no history.
#pragma once

#include <array>
#include <string_view>

#include "model_info.h"
#include "tangential_slot.h"
#include "tangential_stiffness.h"

namespace demv {

struct NoTangential : MindlinStiffness {
  static constexpr std::string_view name = "none";
  static constexpr std::string_view description = "no tangential force (frictionless)";
  static constexpr std::array<HistoryEntry, 0> history_layout = {};
  static constexpr std::size_t history_size = history_size_of(history_layout);
  static constexpr std::string_view history = "none";
  static constexpr ArmConvention arms = ArmConvention::liggghts;
  static constexpr std::string_view friction_limit = "none";
  static constexpr std::string_view coulomb_check = "none";
  static constexpr std::array<std::string_view, 0> coulomb_checks = {};
  static constexpr std::array<CodeOffer, 1> offered_by = {CodeOffer{"lammps", "linear_nohistory", {"hertz", "hooke"}}};
  static constexpr std::array<std::string_view, 0> fields = {};
  static constexpr bool closes_ledger = true;  // nothing tangential to book: the normal ledger closes (MODEL.md §5.5)

  /// no tangential force: no limit
  template <class L>
  DEMV_INLINE static L friction_limit_of(const L&, const L&) {
    return L(0.0);
  }

  template <class L>
  DEMV_INLINE TangentialOutput<L> evaluate(History<L, 0>&, const TangentialInput<L>&) const {
    return {};
  }
};

}  // namespace demv
