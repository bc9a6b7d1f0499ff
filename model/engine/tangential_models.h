// tangential_models.h — the tangential models, by name and by index.
//
// The list is model/kernel/tangential_models.txt; CMakeLists.txt generates from
// it tangential_model_list.h (the type list TangentialModels and each line's
// name) and one instantiation unit per model. Everything else iterates the list:
// no enum, names array or size is written by hand. A model is known by its
// index in the list (TangentialKind).
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <type_traits>

#include "model/engine/tangential_model_list.h"
#include "model/kernel/tangential_proposed.h"
#include "type_list.h"

namespace demv {

/// A tangential model: its index in tangential_models.txt.
using TangentialKind = std::size_t;

inline constexpr std::size_t kTangentialModelCount = TangentialModels::size;

/// The names in the list's order, from each type's static name.
inline constexpr std::array<std::string_view, kTangentialModelCount> kTangentialNames = [] {
  std::array<std::string_view, kTangentialModelCount> a{};
  for_each_type<TangentialModels>([&]<class T>(std::size_t k) { a[k] = T::name; });
  return a;
}();

// the list file's names are the types' own (the generator cannot read C++)
static_assert(kTangentialNames == kTangentialListNames,
              "model/kernel/tangential_models.txt: a line's NAME differs from its type's static name");

inline std::optional<TangentialKind> tangential_kind(std::string_view name) {
  for (std::size_t k = 0; k < kTangentialNames.size(); ++k)
    if (kTangentialNames[k] == name) return k;
  return std::nullopt;
}

inline std::string_view tangential_name(TangentialKind k) { return kTangentialNames[k]; }

/// The index of model T in the list.
template <class T>
inline constexpr TangentialKind kind_of = [] {
  TangentialKind out = kTangentialModelCount;
  for_each_type<TangentialModels>([&]<class U>(std::size_t k) {
    if (std::is_same_v<T, U>) out = k;
  });
  return out;
}();

/// A model with a Coulomb-check switch (contact.coulomb_check) has a member `check`.
template <class T>
concept HasCoulombCheck = requires(T t) { t.check = CoulombCheck::total; };

struct ModelChoice {
  TangentialKind tangential = kind_of<ProposedTangential>;
  CoulombCheck coulomb_check = CoulombCheck::elastic;
};

/// The value of model T for a choice: its parameters from the case.
template <class T>
T model_for(const ModelChoice& choice) {
  T model{};
  if constexpr (HasCoulombCheck<T>) model.check = choice.coulomb_check;
  return model;
}

/// Calls fn.template operator()<T>() with the type of model `kind`; false when there is none.
template <class Fn>
bool with_model(TangentialKind kind, Fn&& fn) {
  return with_type<TangentialModels>(kind, fn);
}

}  // namespace demv
