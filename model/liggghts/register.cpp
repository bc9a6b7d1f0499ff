// register.cpp — what every model's registration (register_model.h) shares: the
// contact styles with the model in the pair and wall factories, and a refusing
// creator for every other combination with the installed surface, normal,
// cohesion and rolling models (without it, LIGGGHTS' generic contact model would
// say "Unknown tangential model"), each error naming what is not supported.
#include "register_model.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

namespace demv::liggghts {

namespace {

/// The installed models of one kind, id -> name (from LIGGGHTS' style headers).
using NameTable = std::map<int, std::string>;

NameTable table_of(const char* kind) {
  NameTable t;
  const std::string k = kind;
  if (k == "surface") {
#define SURFACE_MODEL(identifier, str, constant) t[constant] = #str;
#include "style_surface_model.h"
#undef SURFACE_MODEL
  } else if (k == "model") {
    t[NORMAL_OFF] = "off";
#define NORMAL_MODEL(identifier, str, constant) t[constant] = #str;
#include "style_normal_model.h"
#undef NORMAL_MODEL
  } else if (k == "tangential") {
    t[TANGENTIAL_OFF] = "off";
#define TANGENTIAL_MODEL(identifier, str, constant) t[constant] = #str;
#include "style_tangential_model.h"
#undef TANGENTIAL_MODEL
  } else if (k == "cohesion") {
    t[COHESION_OFF] = "off";
#define COHESION_MODEL(identifier, str, constant) t[constant] = #str;
#include "style_cohesion_model.h"
#undef COHESION_MODEL
  } else if (k == "rolling_friction") {
    t[ROLLING_OFF] = "off";
#define ROLLING_MODEL(identifier, str, constant) t[constant] = #str;
#include "style_rolling_model.h"
#undef ROLLING_MODEL
  }
  return t;
}

constexpr int kSupportedNormal[] = {HOOKE, HOOKE_STIFFNESS, HERTZ, HERTZ_STIFFNESS};

bool supported_normal(int n) {
  for (int s : kSupportedNormal)
    if (s == n) return true;
  return false;
}

int64_t hash_of(int normal, int tangential, int cohesion, int rolling, int surface) {
  return static_cast<int64_t>(normal) | (static_cast<int64_t>(tangential) << 6) |
         (static_cast<int64_t>(cohesion) << 12) | (static_cast<int64_t>(rolling) << 18) |
         (static_cast<int64_t>(surface) << 24);
}

/// The model's name of each plugin id (for the refusals' messages).
std::map<int, std::string>& plugin_names() {
  static std::map<int, std::string> names;
  return names;
}
/// The rolling models each plugin id takes.
std::map<int, std::vector<int>>& offered_rolling() {
  static std::map<int, std::vector<int>> offered;
  return offered;
}

/// The error for a combination of a plugin model that is not offered.
std::string refusal(int64_t hash) {
  const int normal = static_cast<int>(hash & 63);
  const int tangential = static_cast<int>((hash >> 6) & 63);
  const int cohesion = static_cast<int>((hash >> 12) & 63);
  const int rolling = static_cast<int>((hash >> 18) & 63);
  const int surface = static_cast<int>((hash >> 24) & 63);
  std::string why;
  const auto name = [](const char* kind, int id) {
    const NameTable t = table_of(kind);
    const auto it = t.find(id);
    return std::string(kind) + " " + (it == t.end() ? std::to_string(id) : it->second);
  };
  if (!supported_normal(normal)) why += " '" + name("model", normal) + "'";
  if (cohesion != COHESION_OFF) why += " '" + name("cohesion", cohesion) + "'";
  const std::vector<int>& offered = offered_rolling()[tangential];
  if (std::find(offered.begin(), offered.end(), rolling) == offered.end())
    why += " '" + name("rolling_friction", rolling) + "'";
  if (surface != SURFACE_DEFAULT) why += " '" + name("surface", surface) + "'";
  std::string rollings;
  for (int r : offered) rollings += (rollings.empty() ? "" : ", ") + name("rolling_friction", r).substr(17);
  return "tangential " + plugin_names()[tangential] + " (libdemv_liggghts) is not offered with" + why +
         ": it supports model hooke, hooke/stiffness, hertz or hertz/stiffness with surface default, "
         "cohesion off and rolling_friction " + rollings;
}

PairStyles::IGranularPairStyle* refuse_pair(LAMMPS* lmp, PairGran*, int64_t hash) {
  lmp->error->all(FLERR, refusal(hash).c_str());
  return nullptr;
}
Walls::IGranularWall* refuse_wall(LAMMPS* lmp, FixWallGran*, int64_t hash) {
  lmp->error->all(FLERR, refusal(hash).c_str());
  return nullptr;
}

}  // namespace

bool is_stock_tangential(std::string_view name) {
  for (const auto& [id, n] : table_of("tangential"))
    if (n == name) return true;
  return false;
}

void register_styles(int tangential_id, std::string_view keyword, const std::array<StyleCreators, 3>& creators) {
  plugin_names()[tangential_id] = std::string(keyword);
  std::vector<int> offered;  // the rolling models with creators
  for (std::size_t r = 0; r < creators.size(); ++r) {
    if (!creators[r].pair[0]) continue;
    offered.push_back(kPluginRolling[r]);
    for (std::size_t k = 0; k < 4; ++k) {
      const int hash = static_cast<int>(hash_of(kSupportedNormal[k], tangential_id, COHESION_OFF, kPluginRolling[r],
                                                SURFACE_DEFAULT));
      PairStyles::Factory::instance().addStyle("gran", hash, creators[r].pair[k]);
      Walls::Factory::instance().addStyle("gran", hash, creators[r].wall[k]);
    }
  }
  offered_rolling()[tangential_id] = offered;
  // every other combination with the installed models: refused by name
  for (const auto& [surface, sname] : table_of("surface"))
    for (const auto& [normal, nname] : table_of("model"))
      for (const auto& [cohesion, cname] : table_of("cohesion"))
        for (const auto& [rolling, rname] : table_of("rolling_friction")) {
          const bool rolling_offered = std::find(offered.begin(), offered.end(), rolling) != offered.end();
          if (supported_normal(normal) && surface == SURFACE_DEFAULT && cohesion == COHESION_OFF && rolling_offered)
            continue;
          const int hash = static_cast<int>(hash_of(normal, tangential_id, cohesion, rolling, surface));
          PairStyles::Factory::instance().addStyle("gran", hash, &refuse_pair);
          Walls::Factory::instance().addStyle("gran", hash, &refuse_wall);
        }
}

}  // namespace demv::liggghts

/// For hosts that link the library (liggghts-demv): a symbol to keep it linked.
extern "C" int demv_liggghts_proposed_id() { return demv::liggghts::demv_liggghts_id(0); }
