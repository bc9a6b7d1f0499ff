// tangential_lammps_mindlin.h — replica of LAMMPS 29Sep2021 `pair granular` tangential `mindlin`
// (lammps_granular_tangential.h: the kernel the five LAMMPS replicas share, with its formulas).
#pragma once

#include <array>
#include <string_view>

#include "lammps_granular_tangential.h"

namespace demv {

struct LammpsMindlinTangential : LammpsTangential<false, false> {
  static constexpr std::string_view name = "lammps_mindlin";
  static constexpr std::string_view description =
      "LAMMPS granular mindlin: k_t = kt_over_kn 8 G* a (either law), displacement history";
  static constexpr std::string_view history = "shear displacement h";
  static constexpr std::array<CodeOffer, 1> offered_by = {
      CodeOffer{"lammps", "mindlin", {"hertz", "hooke"}, {"", "tangential_damping_ratio"}}};
  static constexpr std::array<std::string_view, 3> fields = kLammpsMindlinFields;
};

}  // namespace demv
