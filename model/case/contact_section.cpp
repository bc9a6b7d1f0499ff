// contact_section.cpp — the `contact` section, slot by slot (contact_section.h).
#include "contact_section.h"

#include <algorithm>
#include <array>
#include <span>
#include <string_view>
#include <variant>

#include "../engine/model_registry.h"

namespace demv {

namespace {

using namespace case_reading;

/// A field of a slot's sub-models: its range (numbers) and whether the sub-models that read it need it.
struct ContactFieldSpec {
  std::string_view name;
  std::string_view slot;
  Range range;
  bool required;
  std::string_view unit;
};

/// Every sub-model field of the contact section, its range given once.
const std::array<ContactFieldSpec, 9> kContactFieldSpecs = {{
    {"kn", "normal", kPositive, true, "N/m"},
    {"restitution", "damping", kRestitution, true, ""},
    {"damping_coefficient", "damping", kNonNegative, true, ""},  // tsuji: (0, 1] (damping_coefficient_range)
    {"friction", "tangential", kNonNegative, true, ""},
    {"kt_over_kn", "tangential", kPositive, false, ""},
    {"kt", "tangential", kPositive, false, "N/m"},
    {"tangential_damping_ratio", "tangential", kNonNegative, false, ""},
    {"coulomb_check", "tangential", kAnyFinite, false, ""},  // a choice: the model's coulomb_checks
    {"rolling_friction", "rolling", kNonNegative, true, ""},  // mu_r (rolling_resistance.h)
}};

const ContactFieldSpec* spec_of(std::string_view field) {
  for (const ContactFieldSpec& s : kContactFieldSpecs)
    if (s.name == field) return &s;
  return nullptr;
}

/// tsuji's raw coefficient is a restitution-like input of LAMMPS' polynomial: (0, 1].
Range damping_coefficient_range(DampingModel d) { return d == DampingModel::tsuji ? kRestitution : kNonNegative; }

/// The names and fields of a variant's alternatives (the normal and damping laws).
template <class V>
struct LawFields;
template <class... T>
struct LawFields<std::variant<T...>> {
  static constexpr std::array<std::span<const std::string_view>, sizeof...(T)> value = {
      std::span<const std::string_view>(T::fields)...};
};

bool contains(std::span<const std::string_view> fields, std::string_view f) {
  return std::find(fields.begin(), fields.end(), f) != fields.end();
}

/// One slot as the case chose it: its model and the fields that model reads.
struct SlotChoice {
  std::string slot;
  std::string model;
  std::span<const std::string_view> fields;
  bool replaced = false;  // a --set chose the model
};

}  // namespace

std::vector<std::string> contact_section_keys() {
  std::vector<std::string> keys = {"normal", "damping", "tangential", "rolling", "limit_force"};
  for (const ContactFieldSpec& s : kContactFieldSpecs) keys.emplace_back(s.name);
  return keys;
}

std::string slot_of_contact_field(const std::string& field) {
  const ContactFieldSpec* s = spec_of(field);
  return s ? std::string(s->slot) : std::string();
}

std::vector<std::string> readers_of_contact_field(const std::string& field) {
  std::vector<std::string> out;
  const auto& elastic = LawFields<ElasticLaw>::value;
  for (std::size_t k = 0; k < elastic.size(); ++k)
    if (contains(elastic[k], field)) out.push_back("normal " + std::string(kNormalLawNames[k]));
  const auto& damping = LawFields<DampingLaw>::value;
  for (std::size_t k = 0; k < damping.size(); ++k)
    if (contains(damping[k], field)) out.push_back("damping " + std::string(kDampingModelNames[k]));
  for (const TangentialModelInfo& m : kTangentialModels)
    if (m.reads(field)) out.push_back("tangential " + std::string(m.name));
  for (std::size_t k = 0; k < kRollingModelNames.size(); ++k)
    if (contains(rolling_fields(static_cast<RollingModel>(k)), field)) out.push_back("rolling " + std::string(kRollingModelNames[k]));
  return out;
}

void read_contact_section(const Reader& rd, const YAML::Node& root, const std::vector<std::string>& override_paths,
                          Case& c) {
  const std::string w = "contact";
  if (Reader::is_null(root[w])) rd.fail(w, "missing required field");
  const YAML::Node n = root[w];
  rd.check_keys(n, w, contact_section_keys());
  const auto overridden = [&](const std::string& field) {
    return std::any_of(override_paths.begin(), override_paths.end(),
                       [&](const std::string& p) { return p == w || p == w + "." + field; });
  };

  CaseContact& k = c.contact;
  const std::string normal = rd.choice(n, w, "normal", names_of(kNormalLawNames), "");
  k.normal = static_cast<NormalLaw>(std::find(kNormalLawNames.begin(), kNormalLawNames.end(), normal) -
                                    kNormalLawNames.begin());
  const std::string damping = rd.choice(n, w, "damping", names_of(kDampingModelNames), std::string(kDefaultDamping));
  k.damping = static_cast<DampingModel>(std::find(kDampingModelNames.begin(), kDampingModelNames.end(), damping) -
                                        kDampingModelNames.begin());
  const std::string tangential = rd.choice(n, w, "tangential", names_of(kTangentialNames), "");
  k.model.tangential = *tangential_kind(tangential);
  const TangentialModelInfo& model = model_info(k.model.tangential);
  const std::string rolling = rd.choice(n, w, "rolling", names_of(kRollingModelNames), std::string(kDefaultRolling));
  k.rolling.model = static_cast<RollingModel>(std::find(kRollingModelNames.begin(), kRollingModelNames.end(), rolling) -
                                              kRollingModelNames.begin());

  const std::array<SlotChoice, 4> slots = {{
      {"normal", normal, LawFields<ElasticLaw>::value[static_cast<std::size_t>(k.normal)], overridden("normal")},
      {"damping", damping, LawFields<DampingLaw>::value[static_cast<std::size_t>(k.damping)], overridden("damping")},
      {"tangential", tangential, model.fields, overridden("tangential")},
      {"rolling", rolling, rolling_fields(k.rolling.model), overridden("rolling")},
  }};
  // each field given is read by its slot's chosen sub-model, or refused (or, from a file whose slot
  // model a --set replaced, ignored)
  for (const ContactFieldSpec& s : kContactFieldSpecs) {
    if (Reader::is_null(n[std::string(s.name)])) continue;
    const SlotChoice& slot = *std::find_if(slots.begin(), slots.end(), [&](const SlotChoice& x) { return x.slot == s.slot; });
    if (contains(slot.fields, s.name)) continue;
    const std::string field = w + "." + std::string(s.name);
    std::string readers;
    for (const std::string& r : readers_of_contact_field(std::string(s.name))) readers += (readers.empty() ? "" : ", ") + r;
    const std::string not_read = "not read by " + slot.slot + " model '" + slot.model + "'";
    if (slot.replaced && !overridden(std::string(s.name))) {
      c.ignored_fields.emplace_back(field, not_read + ", which a --set chose (the case file's model reads it)");
      continue;
    }
    rd.fail(field, not_read + " (read by: " + readers + "); remove it, or choose a model that reads it");
  }
  // the chosen sub-models' fields; an ignored field is still read (and validated), as the case file
  // gives it, so that the case reads the same whatever model a --set chooses
  const auto given = [&](std::string_view f) { return !Reader::is_null(n[std::string(f)]); };
  const auto read_here = [&](const SlotChoice& slot, std::string_view f) {
    return contains(slot.fields, f) || (given(f) && slot.replaced);
  };
  const auto number = [&](const SlotChoice& slot, std::string_view f, const Range& range) -> std::optional<double> {
    if (!read_here(slot, f)) return std::nullopt;
    const ContactFieldSpec& s = *spec_of(f);
    if (s.required && !given(f) && contains(slot.fields, f)) {
      const std::string unit = s.unit.empty() ? "" : std::string(s.unit) + ", ";
      rd.fail(w + "." + std::string(f), "required by " + slot.slot + " model '" + slot.model + "' (" + unit +
                                            "a number in " + range.text() + ")");
    }
    return rd.optional_number(n, w, std::string(f), range);
  };
  k.kn = number(slots[0], "kn", kPositive);
  k.restitution = number(slots[1], "restitution", kRestitution).value_or(1.0);
  k.damping_coefficient = number(slots[1], "damping_coefficient", damping_coefficient_range(k.damping));
  k.friction = number(slots[2], "friction", kNonNegative).value_or(0.0);
  k.kt_over_kn = number(slots[2], "kt_over_kn", kPositive);
  k.kt = number(slots[2], "kt", kPositive);
  k.tangential_damping_ratio = number(slots[2], "tangential_damping_ratio", kNonNegative);
  k.model.coulomb_check = CoulombCheck::elastic;
  if (read_here(slots[2], "coulomb_check")) {
    const std::vector<std::string> checks = model.coulomb_checks.empty()
                                                ? names_of(kCoulombCheckNames)
                                                : std::vector<std::string>(model.coulomb_checks.begin(),
                                                                           model.coulomb_checks.end());
    const std::string check = rd.choice(n, w, "coulomb_check", checks, checks.front());
    k.model.coulomb_check = check == "total" ? CoulombCheck::total : CoulombCheck::elastic;
  }
  k.rolling.mu_r = number(slots[3], "rolling_friction", kNonNegative).value_or(0.0);
  k.limit_force = rd.boolean(n, w, "limit_force", kDefaultLimitForce);
}

}  // namespace demv
