// tangential_lammps_mindlin_rescale.h — replica of LAMMPS 29Sep2021 `pair granular` tangential `mindlin_rescale`
// (lammps_granular_tangential.h: the kernel the five LAMMPS replicas share, with its formulas).
#pragma once

#include <array>
#include <string_view>

#include "lammps_granular_tangential.h"

namespace demv {

struct LammpsMindlinRescaleTangential : LammpsTangential<false, true> {
  static constexpr std::string_view name = "lammps_mindlin_rescale";
  static constexpr std::string_view description = "LAMMPS mindlin_rescale: mindlin, history scaled by a/a_old on unloading";
  static constexpr std::string_view history = "shear displacement h and contact radius a";
  static constexpr std::array<CodeOffer, 1> offered_by = {
      CodeOffer{"lammps", "mindlin_rescale", {"hertz", "hooke"}, {"", "tangential_damping_ratio"}}};
  static constexpr std::array<std::string_view, 3> fields = kLammpsMindlinFields;
};

}  // namespace demv
