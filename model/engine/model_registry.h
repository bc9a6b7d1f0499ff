// model_registry.h — the one list of tangential models, read from the models'
// own types: what each is, its history and layout, its friction limit, its
// contact arms, which reference code offers it under which keyword with which
// normal law, with which laws the LIGGGHTS plugin runs it, the case fields it
// reads and whether it closes the energy ledger (model/kernel/model_info.h).
// `demv models [--json]` prints it; the harness reads it.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

#include "model/kernel/model_info.h"
#include "tangential_models.h"

namespace demv {

/// A model T that describes itself completely (model_info.h): a model author who
/// leaves a member out gets this message, naming the member.
template <class T>
constexpr bool describes_itself() {
  static_assert(requires { std::string_view(T::name); }, "a tangential model needs `static constexpr std::string_view name`");
  static_assert(requires { std::string_view(T::description); }, "a tangential model needs `description`");
  static_assert(requires { T::history_layout.size(); }, "a tangential model needs `history_layout` (model_info.h)");
  static_assert(requires { std::string_view(T::history); }, "a tangential model needs `history` (what it holds)");
  static_assert(requires { ArmConvention(T::arms); }, "a tangential model needs `arms` (contact_frame.h)");
  static_assert(requires { std::string_view(T::friction_limit); }, "a tangential model needs `friction_limit`");
  static_assert(requires { T::friction_limit_of(1.0, 1.0); }, "a tangential model needs `friction_limit_of(mu, F_n)`");
  static_assert(requires { std::string_view(T::coulomb_check); }, "a tangential model needs `coulomb_check`");
  static_assert(requires { T::coulomb_checks.size(); }, "a tangential model needs `coulomb_checks` (empty: one check)");
  static_assert(requires { T::offered_by.size(); }, "a tangential model needs `offered_by` (empty: native only)");
  static_assert(requires { T::plugin_normal_laws.size(); }, "a tangential model needs `plugin_normal_laws`");
  static_assert(requires { T::fields.size(); }, "a tangential model needs `fields` (the case fields it reads)");
  static_assert(requires { bool(T::closes_ledger); }, "a tangential model needs `closes_ledger`");
  static_assert(T::history_size == history_size_of(T::history_layout), "history_size must be its layout's size");
  return true;
}

struct TangentialModelInfo {
  TangentialKind kind;
  std::string_view name;
  std::string_view description;
  std::size_t history_size;
  std::string_view history;  // what the history holds
  std::span<const HistoryEntry> history_layout;
  std::string_view friction_limit;  // F_lim as a formula
  double (*friction_limit_of)(double mu, double fn);  // F_lim as the model computes it
  std::string_view coulomb_check;   // which force the limit is checked on
  std::span<const std::string_view> coulomb_checks;  // the values contact.coulomb_check takes (empty: fixed)
  ArmConvention arms;
  std::span<const CodeOffer> offered_by;
  std::span<const std::string_view> plugin_normal_laws;
  std::span<const std::string_view> fields;
  bool closes_ledger;

  /// A model without friction limit has no tangential force (the `none` slot).
  constexpr bool tangential_force() const { return friction_limit != "none"; }
  constexpr bool reads(std::string_view field) const {
    for (std::string_view f : fields)
      if (f == field) return true;
    return false;
  }
};

inline constexpr std::string_view kArmConventionNames[] = {"liggghts", "lammps"};

/// The plugin's LIGGGHTS name of every kernel model (model/liggghts): `demv/NAME`.
inline constexpr std::string_view kPluginPrefix = "demv/";

inline constexpr std::array<TangentialModelInfo, kTangentialModelCount> kTangentialModels = [] {
  std::array<TangentialModelInfo, kTangentialModelCount> a{};
  for_each_type<TangentialModels>([&]<class T>(std::size_t k) {
    static_assert(describes_itself<T>());
    a[k] = TangentialModelInfo{k,
                               T::name,
                               T::description,
                               T::history_size,
                               T::history,
                               std::span<const HistoryEntry>(T::history_layout),
                               T::friction_limit,
                               [](double mu, double fn) { return T::template friction_limit_of<double>(mu, fn); },
                               T::coulomb_check,
                               std::span<const std::string_view>(T::coulomb_checks),
                               T::arms,
                               std::span<const CodeOffer>(T::offered_by),
                               std::span<const std::string_view>(T::plugin_normal_laws),
                               std::span<const std::string_view>(T::fields),
                               T::closes_ledger};
  });
  return a;
}();

inline const TangentialModelInfo& model_info(TangentialKind k) { return kTangentialModels[k]; }

}  // namespace demv
