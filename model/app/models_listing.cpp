#include "models_listing.h"

#include <cstdio>
#include <span>
#include <string>

#include "../engine/model_registry.h"
#include "json_writer.h"

namespace demv {

namespace {

void string_array(JsonWriter& j, std::span<const std::string_view> items) {
  j.begin_array();
  for (std::string_view s : items) j.string(s);
  j.end_array();
}

/// "a b c" as a JSON array of words.
void words(JsonWriter& j, std::string_view rest) {
  j.begin_array();
  while (!rest.empty()) {
    const std::size_t sp = rest.find(' ');
    j.string(rest.substr(0, sp));
    rest = sp == std::string_view::npos ? std::string_view{} : rest.substr(sp + 1);
  }
  j.end_array();
}

std::size_t law_count(const CodeOffer& o) {
  std::size_t n = 0;
  for (std::string_view l : o.normal_laws) n += l.empty() ? 0 : 1;
  return n;
}

}  // namespace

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
    j.key("history_layout");  // [{name, kind, size}], in the history's order
    j.begin_array();
    for (const HistoryEntry& e : m.history_layout) {
      j.begin_object();
      j.key("name");
      j.string(e.name);
      j.key("kind");
      j.string(kHistoryKindNames[static_cast<std::size_t>(e.kind)]);
      j.key("size");
      j.integer(static_cast<long>(e.size));
      j.end_object();
    }
    j.end_array();
    j.key("friction_limit");
    j.string(m.friction_limit);
    j.key("coulomb_check");
    j.string(m.coulomb_check);
    j.key("coulomb_checks");  // the values of contact.coulomb_check the model takes ([]: one check only)
    string_array(j, m.coulomb_checks);
    j.key("arms");
    j.string(kArmConventionNames[static_cast<std::size_t>(m.arms)]);
    j.key("closes_ledger");
    j.boolean(m.closes_ledger);
    j.key("fields");  // the contact fields of the case it reads
    string_array(j, m.fields);
    j.key("offered_by");  // code -> the normal laws it offers the model with
    j.begin_object();
    for (const CodeOffer& o : m.offered_by) {
      j.key(std::string(o.code));
      string_array(j, std::span<const std::string_view>(o.normal_laws.data(), law_count(o)));
    }
    j.end_object();
    j.key("keywords");  // code -> its name of the model (`tangential KEYWORD`)
    j.begin_object();
    for (const CodeOffer& o : m.offered_by) {
      j.key(std::string(o.code));
      j.string(o.keyword);
    }
    j.end_object();
    j.key("requires");  // code -> normal law -> contact fields the case must give
    j.begin_object();
    for (const CodeOffer& o : m.offered_by) {
      j.key(std::string(o.code));
      j.begin_object();
      for (std::size_t l = 0; l < law_count(o); ++l) {
        j.key(std::string(o.normal_laws[l]));
        words(j, o.requires_fields[l]);
      }
      j.end_object();
    }
    j.end_object();
    j.key("plugin");  // the LIGGGHTS plugin (model/liggghts): `tangential demv/NAME`, with these normal laws
    j.begin_object();
    j.key("keyword");
    j.string(std::string(kPluginPrefix) + std::string(m.name));
    j.key("normal_laws");
    string_array(j, m.plugin_normal_laws);
    j.end_object();
    j.end_object();
  }
  j.end_array();
  return j.str() + "\n";
}

std::string models_table() {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-30s %7s  %-16s %-8s %-6s %-46s %s\n", "model", "history", "friction limit", "check",
                "ledger", "offered by", "description");
  out += line;
  for (const TangentialModelInfo& m : kTangentialModels) {
    std::string offers;
    for (const CodeOffer& o : m.offered_by) {
      if (!offers.empty()) offers += "; ";
      offers += std::string(o.code) + " " + std::string(o.keyword) + " (";
      for (std::size_t l = 0; l < law_count(o); ++l) {
        offers += (l ? ", " : "") + std::string(o.normal_laws[l]);
        if (!o.requires_fields[l].empty()) offers += "*";
      }
      offers += ")";
    }
    if (offers.empty()) offers = "native only";
    std::snprintf(line, sizeof line, "%-30s %7zu  %-16s %-8s %-6s %-46s %s\n", std::string(m.name).c_str(), m.history_size,
                  std::string(m.friction_limit).c_str(), std::string(m.coulomb_check).c_str(),
                  m.closes_ledger ? "closes" : "-", offers.c_str(), std::string(m.description).c_str());
    out += line;
  }
  out += "* only when the case gives the contact fields `demv models --json` lists under \"requires\"\n"
         "ledger: closes = the model closes the energy ledger by design (\"closes_ledger\"; MODEL.md 5.5)\n"
         "every model also runs in LIGGGHTS through the plugin as `tangential demv/NAME` (\"plugin\"; model/liggghts)\n";
  return out;
}

}  // namespace demv
