// contact_section.h — a case's `contact` section: its slots, each with its
// sub-model, and each sub-model reading its own fields (after LAMMPS' granular
// sub-models: fixed slots, explicit "none" models, validation per sub-model).
//
//   slot         chosen by            fields its sub-models read (their static `fields`)
//   normal       contact.normal       hooke: kn; hertz: none                  (normal_elastic.h)
//   damping      contact.damping      liggghts: restitution; tsuji, viscoelastic, mass_velocity,
//                                     velocity: damping_coefficient           (normal_damping.h)
//   tangential   contact.tangential   each model's `fields` (model_info.h): friction, kt_over_kn,
//                                     tangential_damping_ratio, coulomb_check, kt
//   rolling      contact.rolling      none: none; cdt, epsd2: rolling_friction     (rolling_resistance.h)
//   (limit_force: the normal slot's clamp, with every law)
// Each field's range is given once (kContactFieldSpecs, contact_section.cpp).
//
// A field the slot's chosen sub-model does not read is refused, naming the
// sub-models that read it. One exception: when a --set replaces a slot's model
// (e.g. --set contact.tangential=proposed on a case written for
// lammps_linear_history), the file's fields that only its own model read are
// ignored, and listed in Case::ignored_fields (demv resolve prints them); a field
// given by --set is always checked.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "case.h"
#include "case_reader.h"

namespace demv {

/// The choices' defaults (the reader's and `demv schema`'s).
inline constexpr std::string_view kDefaultDamping = "liggghts";
inline constexpr std::string_view kDefaultRolling = "none";
inline constexpr bool kDefaultLimitForce = false;

/// Reads and validates root["contact"] into c.contact (c.ignored_fields too);
/// `override_paths` are the key.path of every --set.
void read_contact_section(const case_reading::Reader& rd, const YAML::Node& root,
                          const std::vector<std::string>& override_paths, Case& c);

/// Every key the section may hold: the slots' selectors, limit_force and every sub-model field.
std::vector<std::string> contact_section_keys();

/// Which slot a contact field belongs to ("normal", "damping", "tangential"), or "" for a
/// field of the section itself (the slots' selectors, limit_force).
std::string slot_of_contact_field(const std::string& field);

/// Every sub-model of every slot that reads `field`, as "slot model" names.
std::vector<std::string> readers_of_contact_field(const std::string& field);

}  // namespace demv
