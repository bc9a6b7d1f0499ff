// register.cpp — makes `tangential proposed` (tangential_model_proposed.h) a
// tangential model of the installed LIGGGHTS 3.8.0, unrebuilt: a static object
// of this library, constructed when the library is loaded (LD_PRELOAD into the
// stock `liggghts`, or linked into `liggghts-demv`), before any input is read,
//   1. names the model: ContactModels::Factory::addTangentialModel("proposed", 40)
//      (an unknown name would silently become id 0, "off");
//   2. adds the contact styles model hooke | hooke/stiffness | hertz |
//      hertz/stiffness with `tangential proposed` (surface default, cohesion
//      off, rolling_friction off) to the pair and wall factories, under the
//      hash LIGGGHTS computes for them (GranStyle::HASHCODE);
//   3. adds, for every other combination of `tangential proposed` with the
//      installed surface, normal, cohesion and rolling models, a creator that
//      stops with a LIGGGHTS error naming what is not supported (without it,
//      LIGGGHTS' generic contact model would say "Unknown tangential model").
// Include order: fix_insert_stream.h before pair_gran_base.h (LIGGGHTS' own).
#include <mpi.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fix_insert_stream.h"
#include "granular_pair_style.h"
#include "granular_wall.h"
#include "contact_models.h"
#include "pair_gran_base.h"
#include "fix_wall_gran_base.h"

#include "tangential_model_proposed.h"

using namespace LAMMPS_NS;
using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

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

/// The error for a combination of `tangential proposed` that is not offered.
std::string refusal(int64_t hash) {
  const int normal = static_cast<int>(hash & 63);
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
  if (rolling != ROLLING_OFF) why += " '" + name("rolling_friction", rolling) + "'";
  if (surface != SURFACE_DEFAULT) why += " '" + name("surface", surface) + "'";
  return "tangential proposed (libdemv_liggghts) is not offered with" + why +
         ": it supports model hooke, hooke/stiffness, hertz or hertz/stiffness with surface default, "
         "cohesion off and rolling_friction off";
}

template <int Normal>
void set_normal_law() {
  demv_normal_law_being_built() =
      (Normal == HOOKE || Normal == HOOKE_STIFFNESS) ? DemvNormalLaw::linear : DemvNormalLaw::hertz;
}

template <int Normal>
using ProposedModel = ContactModel<GranStyle<Normal, TANGENTIAL_PROPOSED, COHESION_OFF, ROLLING_OFF, SURFACE_DEFAULT>>;

template <int Normal>
PairStyles::IGranularPairStyle* create_pair(LAMMPS* lmp, PairGran* parent, int64_t hash) {
  set_normal_law<Normal>();
  return new PairStyles::Granular<ProposedModel<Normal>>(lmp, parent, hash);
}

template <int Normal>
Walls::IGranularWall* create_wall(LAMMPS* lmp, FixWallGran* parent, int64_t hash) {
  set_normal_law<Normal>();
  return new Walls::Granular<ProposedModel<Normal>>(lmp, parent, hash);
}

PairStyles::IGranularPairStyle* refuse_pair(LAMMPS* lmp, PairGran*, int64_t hash) {
  lmp->error->all(FLERR, refusal(hash).c_str());
  return nullptr;
}
Walls::IGranularWall* refuse_wall(LAMMPS* lmp, FixWallGran*, int64_t hash) {
  lmp->error->all(FLERR, refusal(hash).c_str());
  return nullptr;
}

template <int Normal>
void add_styles() {
  const int64_t hash = ProposedModel<Normal>::STYLE_HASHCODE;
  PairStyles::Factory::instance().addStyle("gran", static_cast<int>(hash), &create_pair<Normal>);
  Walls::Factory::instance().addStyle("gran", static_cast<int>(hash), &create_wall<Normal>);
}

struct RegisterProposed {
  RegisterProposed() {
    ContactModels::Factory::instance().addTangentialModel("proposed", TANGENTIAL_PROPOSED);
    add_styles<HOOKE>();
    add_styles<HOOKE_STIFFNESS>();
    add_styles<HERTZ>();
    add_styles<HERTZ_STIFFNESS>();
    // every other combination with the installed models: refused by name
    for (const auto& [surface, sname] : table_of("surface"))
      for (const auto& [normal, nname] : table_of("model"))
        for (const auto& [cohesion, cname] : table_of("cohesion"))
          for (const auto& [rolling, rname] : table_of("rolling_friction")) {
            if (supported_normal(normal) && surface == SURFACE_DEFAULT && cohesion == COHESION_OFF &&
                rolling == ROLLING_OFF)
              continue;
            const int hash = static_cast<int>(hash_of(normal, TANGENTIAL_PROPOSED, cohesion, rolling, surface));
            PairStyles::Factory::instance().addStyle("gran", hash, &refuse_pair);
            Walls::Factory::instance().addStyle("gran", hash, &refuse_wall);
          }
  }
};

const RegisterProposed register_proposed;

}  // namespace

/// For hosts that link the library (liggghts-demv): a symbol to keep it linked.
extern "C" int demv_liggghts_proposed_id() { return TANGENTIAL_PROPOSED; }
