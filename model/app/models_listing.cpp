#include "models_listing.h"

#include <cstdio>

#include "../engine/model_registry.h"
#include "json_writer.h"

namespace demv {

std::string models_json() {
  JsonWriter j;
  j.begin_array();
  for (const TangentialModelInfo& m : kTangentialModels) {
    j.begin_object();
    j.key("name");
    j.string(m.name);
    j.key("description");
    j.string(m.description);
    j.key("history_size");
    j.integer(static_cast<long>(m.history_size));
    j.key("history");
    j.string(m.history);
    j.key("friction_limit");
    j.string(m.friction_limit);
    j.key("coulomb_check");
    j.string(m.coulomb_check);
    j.key("arms");
    j.string(kArmConventionNames[static_cast<std::size_t>(m.arms)]);
    j.key("offered_by");
    j.begin_object();
    for (std::size_t k = 0; k < m.offer_count; ++k) {
      const CodeOffer& o = m.offered_by[k];
      j.key(std::string(o.code));
      j.begin_array();
      for (std::size_t l = 0; l < o.count; ++l) j.string(o.normal_laws[l]);
      j.end_array();
    }
    j.end_object();
    j.key("requires");  // code -> normal law -> contact fields the case must give
    j.begin_object();
    for (std::size_t k = 0; k < m.offer_count; ++k) {
      const CodeOffer& o = m.offered_by[k];
      j.key(std::string(o.code));
      j.begin_object();
      for (std::size_t l = 0; l < o.count; ++l) {
        j.key(std::string(o.normal_laws[l]));
        j.begin_array();
        std::string_view rest = o.requires_fields[l];
        while (!rest.empty()) {
          const std::size_t sp = rest.find(' ');
          j.string(rest.substr(0, sp));
          rest = sp == std::string_view::npos ? std::string_view{} : rest.substr(sp + 1);
        }
        j.end_array();
      }
      j.end_object();
    }
    j.end_object();
    j.end_object();
  }
  j.end_array();
  return j.str() + "\n";
}

std::string models_table() {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-30s %7s  %-16s %-8s %-28s %s\n", "model", "history", "friction limit", "check",
                "offered by", "description");
  out += line;
  for (const TangentialModelInfo& m : kTangentialModels) {
    std::string offers;
    for (std::size_t k = 0; k < m.offer_count; ++k) {
      const CodeOffer& o = m.offered_by[k];
      if (!offers.empty()) offers += "; ";
      offers += std::string(o.code) + " (";
      for (std::size_t l = 0; l < o.count; ++l) {
        offers += (l ? ", " : "") + std::string(o.normal_laws[l]);
        if (!o.requires_fields[l].empty()) offers += "*";
      }
      offers += ")";
    }
    if (offers.empty()) offers = "native only";
    std::snprintf(line, sizeof line, "%-30s %7zu  %-16s %-8s %-28s %s\n", std::string(m.name).c_str(), m.history_size,
                  std::string(m.friction_limit).c_str(), std::string(m.coulomb_check).c_str(), offers.c_str(),
                  std::string(m.description).c_str());
    out += line;
  }
  out += "* only when the case gives the contact fields `demv models --json` lists under \"requires\"\n";
  return out;
}

}  // namespace demv
