// model_registry.h — the one list of tangential models: what each is, its
// history, its friction limit, its contact arms, and which reference code
// offers it with which normal law (the reference adapters in reference/ map
// exactly these). `demv models [--json]` prints it; the harness reads it.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <string_view>

#include "tangential_models.h"

namespace demv {

/// A reference code and the normal laws with which it offers a model; with a
/// law, the contact fields a case must give for the code to express it (space
/// separated, e.g. "kt tangential_damping_ratio"; empty: none).
struct CodeOffer {
  std::string_view code;
  std::array<std::string_view, 2> normal_laws{};  // empty entries unused
  std::size_t count = 0;
  std::array<std::string_view, 2> requires_fields{};
};

struct TangentialModelInfo {
  TangentialKind kind;
  std::string_view name;
  std::string_view description;
  std::size_t history_size;
  std::string_view history;         // what the history holds
  std::string_view friction_limit;  // F_lim as a formula
  std::string_view coulomb_check;   // which force the limit is checked on
  ArmConvention arms;
  std::array<CodeOffer, 2> offered_by{};
  std::size_t offer_count = 0;
};

namespace registry_detail {
inline constexpr CodeOffer offer(std::string_view code, std::string_view law1, std::string_view law2 = {},
                                 std::string_view requires1 = {}, std::string_view requires2 = {}) {
  return CodeOffer{code, {law1, law2}, law2.empty() ? std::size_t{1} : std::size_t{2}, {requires1, requires2}};
}
template <class T>
inline constexpr TangentialModelInfo info(TangentialKind kind, std::string_view description, std::string_view history,
                                          std::string_view limit, std::string_view check,
                                          std::array<CodeOffer, 2> offers = {}, std::size_t offer_count = 0) {
  return TangentialModelInfo{kind, T::name, description, T::history_size, history, limit, check, T::arms, offers,
                             offer_count};
}
}  // namespace registry_detail

inline constexpr std::string_view kArmConventionNames[] = {"liggghts", "lammps"};

inline constexpr std::array<TangentialModelInfo, 9> kTangentialModels = [] {
  using namespace registry_detail;
  return std::array<TangentialModelInfo, 9>{
      info<ProposedTangential>(
          TangentialKind::proposed,
          "incremental elastic force, elastic/slip split at the sub-step of the limit, Coulomb on F_e",
          "elastic force F_e", "mu max(F_n, 0)", "elastic",
          {offer("liggghts", "hertz", "hooke")}, 1),  // `tangential proposed`: model/liggghts (libdemv_liggghts)
      info<LiggghtsHistoryTangential>(
          TangentialKind::liggghts_history,
          "LIGGGHTS 3.8.0 tangential history: projected shear displacement, rescaled on slip",
          "shear displacement s", "mu |F_n|", "elastic", {offer("liggghts", "hertz", "hooke")}, 1),
      info<IncrementalRescaleTangential>(
          TangentialKind::incremental_rescale,
          "incremental elastic force rescaled to the limit at the step's end, no sub-step",
          "elastic force F_e", "mu max(F_n, 0)", "elastic"),
      info<LammpsLinearHistoryTangential>(
          TangentialKind::lammps_linear_history,
          "LAMMPS granular linear_history: constant k_t (contact.kt), displacement history",
          "shear displacement h", "mu |F_n|", "total",
          {offer("lammps", "hooke", "hertz", "", "kt tangential_damping_ratio")}, 1),
      info<LammpsMindlinTangential>(
          TangentialKind::lammps_mindlin,
          "LAMMPS granular mindlin: k_t = kappa 8 G* a (either law), displacement history",
          "shear displacement h", "mu |F_n|", "total", {offer("lammps", "hertz", "hooke", "", "tangential_damping_ratio")}, 1),
      info<LammpsMindlinRescaleTangential>(
          TangentialKind::lammps_mindlin_rescale,
          "LAMMPS mindlin_rescale: mindlin, history scaled by a/a_old on unloading",
          "shear displacement h and contact radius a", "mu |F_n|", "total", {offer("lammps", "hertz", "hooke", "", "tangential_damping_ratio")}, 1),
      info<LammpsMindlinForceTangential>(
          TangentialKind::lammps_mindlin_force,
          "LAMMPS mindlin/force: mindlin with an incremental force history",
          "tangential force", "mu |F_n|", "total", {offer("lammps", "hertz", "hooke", "", "tangential_damping_ratio")}, 1),
      info<LammpsMindlinRescaleForceTangential>(
          TangentialKind::lammps_mindlin_rescale_force,
          "LAMMPS mindlin_rescale/force: mindlin/force, scaled by a/a_old on unloading",
          "tangential force and contact radius a", "mu |F_n|", "total", {offer("lammps", "hertz", "hooke", "", "tangential_damping_ratio")}, 1),
      info<NoTangential>(TangentialKind::none, "no tangential force (frictionless)",
                         "none", "none", "none", {offer("lammps", "hertz", "hooke")}, 1),
  };
}();

inline const TangentialModelInfo& model_info(TangentialKind k) {
  return kTangentialModels[static_cast<std::size_t>(k)];
}

}  // namespace demv
