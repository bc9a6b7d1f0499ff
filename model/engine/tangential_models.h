// tangential_models.h — the closed list of tangential models, by name.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "../kernel/tangential_incremental_rescale.h"
#include "../kernel/tangential_lammps.h"
#include "../kernel/tangential_liggghts_history.h"
#include "../kernel/tangential_none.h"
#include "../kernel/tangential_proposed.h"

namespace demv {

enum class TangentialKind {
  proposed,
  liggghts_history,
  incremental_rescale,
  lammps_linear_history,
  lammps_mindlin,
  lammps_mindlin_rescale,
  lammps_mindlin_force,
  lammps_mindlin_rescale_force,
  none,
};

inline constexpr std::array<std::string_view, 9> kTangentialNames = {
    ProposedTangential::name,
    LiggghtsHistoryTangential::name,
    IncrementalRescaleTangential::name,
    LammpsLinearHistoryTangential::name,
    LammpsMindlinTangential::name,
    LammpsMindlinRescaleTangential::name,
    LammpsMindlinForceTangential::name,
    LammpsMindlinRescaleForceTangential::name,
    NoTangential::name,
};

inline constexpr std::array<std::string_view, 2> kCoulombCheckNames = {"elastic", "total"};

inline std::optional<TangentialKind> tangential_kind(std::string_view name) {
  for (std::size_t k = 0; k < kTangentialNames.size(); ++k)
    if (kTangentialNames[k] == name) return static_cast<TangentialKind>(k);
  return std::nullopt;
}

inline std::string_view tangential_name(TangentialKind k) { return kTangentialNames[static_cast<std::size_t>(k)]; }

struct ModelChoice {
  TangentialKind tangential = TangentialKind::proposed;
  CoulombCheck coulomb_check = CoulombCheck::elastic;
};

}  // namespace demv
