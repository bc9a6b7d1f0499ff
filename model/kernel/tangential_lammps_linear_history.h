// tangential_lammps_linear_history.h — replica of LAMMPS 29Sep2021 `pair granular` tangential `linear_history`
// (lammps_granular_tangential.h: the kernel the five LAMMPS replicas share, with its formulas).
#pragma once

#include <array>
#include <string_view>

#include "lammps_granular_tangential.h"

namespace demv {

struct LammpsLinearHistoryTangential : LammpsTangential<false, false, true> {
  static constexpr std::string_view name = "lammps_linear_history";
  static constexpr std::string_view description =
      "LAMMPS granular linear_history: constant k_t (contact.kt), displacement history";
  static constexpr std::string_view history = "shear displacement h";
  static constexpr std::array<CodeOffer, 1> offered_by = {
      CodeOffer{"lammps", "linear_history", {"hooke", "hertz"}, {"", "kt tangential_damping_ratio"}}};
  static constexpr std::array<std::string_view, 4> fields = {"friction", "kt_over_kn", "tangential_damping_ratio", "kt"};
};

}  // namespace demv
