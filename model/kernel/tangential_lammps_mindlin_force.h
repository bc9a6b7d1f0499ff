// tangential_lammps_mindlin_force.h — replica of LAMMPS 29Sep2021 `pair granular` tangential `mindlin/force`
// (lammps_granular_tangential.h: the kernel the five LAMMPS replicas share, with its formulas).
#pragma once

#include <array>
#include <string_view>

#include "lammps_granular_tangential.h"

namespace demv {

struct LammpsMindlinForceTangential : LammpsTangential<true, false> {
  static constexpr std::string_view name = "lammps_mindlin_force";
  static constexpr std::string_view description = "LAMMPS mindlin/force: mindlin with an incremental force history";
  static constexpr std::string_view history = "tangential force";
  static constexpr std::array<CodeOffer, 1> offered_by = {
      CodeOffer{"lammps", "mindlin/force", {"hertz", "hooke"}, {"", "tangential_damping_ratio"}}};
  static constexpr std::array<std::string_view, 3> fields = kLammpsMindlinFields;
};

}  // namespace demv
