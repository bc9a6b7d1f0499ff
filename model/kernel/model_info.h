// model_info.h — the words a model's header describes itself with.
//
// Everything `demv models --json` says of a tangential model comes from static
// members of its type (model/engine/model_registry.h reads them):
//   name, description                       what it is
//   history_layout (-> history_size), history   what its per-contact history holds
//   arms                                    contact-arm convention (contact_frame.h)
//   friction_limit, coulomb_check           F_lim as a formula; the force the limit is checked on
//   friction_limit_of(mu, F_n)              F_lim as a function (a template over the lane type)
//   coulomb_checks                          the values of contact.coulomb_check it takes (none: one check)
//   offered_by                              which reference codes offer it, under which keyword,
//                                           with which normal laws and required contact fields
//   plugin_normal_laws                      the normal laws with which the LIGGGHTS plugin runs it
//                                           as `tangential demv/NAME` (model/liggghts)
//   fields                                  the contact fields it reads (model/case/contact_fields.h)
//   closes_ledger                           whether it closes the energy ledger by design (MODEL.md §5.5)
// The replay and the LIGGGHTS plugin read the history through its layout: the
// entry of kind elastic_force or shear_displacement gives the elastic force
// (F_e itself, or -k_t s), an entry of kind contact_radius the last evaluation's a.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace demv {

enum class HistoryKind { elastic_force, shear_displacement, contact_radius };

inline constexpr std::array<std::string_view, 3> kHistoryKindNames = {"elastic_force", "shear_displacement",
                                                                      "contact_radius"};

/// One value, or one vector, of a contact's history.
struct HistoryEntry {
  std::string_view name;
  HistoryKind kind;
  std::size_t size;  // 3 for a vector, 1 for a scalar
};

template <std::size_t N>
constexpr std::size_t history_size_of(const std::array<HistoryEntry, N>& layout) {
  std::size_t n = 0;
  for (const HistoryEntry& e : layout) n += e.size;
  return n;
}

/// Where the entry of `kind` starts in the history, or history_size when there is none.
template <std::size_t N>
constexpr std::size_t history_offset_of(const std::array<HistoryEntry, N>& layout, HistoryKind kind) {
  std::size_t at = 0;
  for (const HistoryEntry& e : layout) {
    if (e.kind == kind) return at;
    at += e.size;
  }
  return at;
}

/// A reference code that offers a model: its keyword for it, the normal laws
/// it is offered with and, per law, the contact fields a case must give for the
/// code to express it (space separated, e.g. "kt tangential_damping_ratio").
struct CodeOffer {
  std::string_view code;
  std::string_view keyword;
  std::array<std::string_view, 2> normal_laws{};  // empty entries unused
  std::array<std::string_view, 2> requires_fields{};
};

/// The contact fields of every model with a tangential force and a stiffness of its own k_t.
inline constexpr std::array<std::string_view, 3> kTangentialFields = {"friction", "kt_over_kn",
                                                                      "tangential_damping_ratio"};

}  // namespace demv
