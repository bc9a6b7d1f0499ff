// schema_listing.cpp — the case fields with a list of choices (schema_listing.h).
#include "schema_listing.h"

#include <span>
#include <string_view>
#include <vector>

#include "../case/case.h"
#include "../case/contact_section.h"
#include "../engine/model_registry.h"
#include "json_writer.h"

namespace demv {

namespace {

void choice(JsonWriter& j, std::string_view field, std::span<const std::string_view> values,
            std::string_view default_value) {
  j.begin_object();
  j.key("field");
  j.string(field);
  j.key("values");
  j.begin_array();
  for (std::string_view v : values) j.string(v);
  j.end_array();
  j.key("default");
  if (default_value.empty()) j.null();
  else j.string(default_value);
  j.end_object();
}

}  // namespace

std::string schema_json() {
  static constexpr std::array<std::string_view, 2> kBooleans = {"false", "true"};
  JsonWriter j;
  j.begin_object();
  j.key("choices");
  j.begin_array();
  choice(j, "contact.normal", kNormalLawNames, "");
  choice(j, "contact.damping", kDampingModelNames, kDefaultDamping);
  choice(j, "contact.tangential", kTangentialNames, "");
  choice(j, "contact.rolling", kRollingModelNames, kDefaultRolling);
  // the checks a model offers are its coulomb_checks (demv models --json); elastic where it has none
  choice(j, "contact.coulomb_check", kCoulombCheckNames, kCoulombCheckNames.front());
  choice(j, "contact.limit_force", kBooleans, kDefaultLimitForce ? "true" : "false");
  choice(j, "walls[k].type", kWallTypes, kWallTypes.front());
  j.end_array();
  j.end_object();
  return j.str() + "\n";
}

}  // namespace demv
