// tangential_none.h — the explicit "none" slot: no tangential force, no history.
#pragma once

#include <span>
#include <string_view>

#include "tangential_slot.h"
#include "tangential_stiffness.h"

namespace demv {

struct NoTangential : MindlinStiffness {
  static constexpr std::size_t history_size = 0;
  static constexpr ArmConvention arms = ArmConvention::liggghts;
  static constexpr std::string_view name = "none";

  TangentialOutput evaluate(std::span<double, 0>, const TangentialInput&) const { return {}; }
};

}  // namespace demv
