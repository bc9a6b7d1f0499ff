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
//   3. wraps the factories' "gran" variant selector so that `tangential
//      proposed` with any other model is refused with an error naming it,
//      instead of reaching LIGGGHTS' generic contact model (which does not
//      know the id).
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

using Selector = int64_t (*)(int&, char**&, Custom_contact_models);
using SelectorTable = std::map<std::string, Selector>;

// Access to the factories' private selector table through an explicit
// instantiation (where access is not checked): the one entry "gran" is
// replaced by a wrapper around LIGGGHTS' own selector.
template <class Tag, typename Tag::type Member>
struct Expose {
  friend typename Tag::type member_of(Tag) { return Member; }
};
struct PairSelectors {
  using type = SelectorTable Utils::AbstractFactory<PairStyles::IGranularPairStyle>::*;
  friend type member_of(PairSelectors);
};
struct WallSelectors {
  using type = SelectorTable Utils::AbstractFactory<Walls::IGranularWall>::*;
  friend type member_of(WallSelectors);
};
template struct Expose<PairSelectors, &Utils::AbstractFactory<PairStyles::IGranularPairStyle>::variantSelectorTable>;
template struct Expose<WallSelectors, &Utils::AbstractFactory<Walls::IGranularWall>::variantSelectorTable>;

constexpr int kRefusedNormal = 63;  // no LIGGGHTS normal model has this id
constexpr int kSupportedNormal[] = {HOOKE, HOOKE_STIFFNESS, HERTZ, HERTZ_STIFFNESS};

int64_t hash_of(int normal, int tangential, int cohesion, int rolling, int surface) {
  return static_cast<int64_t>(normal) | (static_cast<int64_t>(tangential) << 6) |
         (static_cast<int64_t>(cohesion) << 12) | (static_cast<int64_t>(rolling) << 18) |
         (static_cast<int64_t>(surface) << 24);
}

std::string& refusal_message() {
  static std::string message;
  return message;
}

Selector& liggghts_selector() {
  static Selector s = nullptr;
  return s;
}

/// LIGGGHTS' selector, then the check of what `tangential proposed` is combined with.
int64_t select_with_proposed(int& narg, char**& args, Custom_contact_models ccm) {
  std::vector<std::pair<std::string, std::string>> keywords;
  for (int k = 0; k + 1 < narg; ++k) {
    const std::string key = args[k];
    if (key == "model" || key == "tangential" || key == "cohesion" || key == "rolling_friction" || key == "surface")
      keywords.emplace_back(key, args[k + 1]);
  }
  const int64_t hash = liggghts_selector()(narg, args, ccm);
  const int normal = static_cast<int>(hash & 63);
  const int tangential = static_cast<int>((hash >> 6) & 63);
  const int cohesion = static_cast<int>((hash >> 12) & 63);
  const int rolling = static_cast<int>((hash >> 18) & 63);
  const int surface = static_cast<int>((hash >> 24) & 63);
  if (tangential != TANGENTIAL_PROPOSED) return hash;
  bool normal_ok = false;
  for (int n : kSupportedNormal) normal_ok = normal_ok || n == normal;
  std::ostringstream why;
  for (const auto& [key, value] : keywords) {
    if ((key == "model" && !normal_ok) || (key == "cohesion" && cohesion != COHESION_OFF) ||
        (key == "rolling_friction" && rolling != ROLLING_OFF) || (key == "surface" && surface != SURFACE_DEFAULT))
      why << " '" << key << " " << value << "'";
  }
  if (normal_ok && cohesion == COHESION_OFF && rolling == ROLLING_OFF && surface == SURFACE_DEFAULT) return hash;
  refusal_message() = "tangential proposed (libdemv_liggghts) is not offered with" + why.str() +
                      ": it supports model hooke, hooke/stiffness, hertz or hertz/stiffness with surface default, "
                      "cohesion off and rolling_friction off";
  return hash_of(kRefusedNormal, TANGENTIAL_PROPOSED, 0, 0, 0);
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

PairStyles::IGranularPairStyle* refuse_pair(LAMMPS* lmp, PairGran*, int64_t) {
  lmp->error->all(FLERR, refusal_message().c_str());
  return nullptr;
}
Walls::IGranularWall* refuse_wall(LAMMPS* lmp, FixWallGran*, int64_t) {
  lmp->error->all(FLERR, refusal_message().c_str());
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
    const int refused = static_cast<int>(hash_of(kRefusedNormal, TANGENTIAL_PROPOSED, 0, 0, 0));
    PairStyles::Factory::instance().addStyle("gran", refused, &refuse_pair);
    Walls::Factory::instance().addStyle("gran", refused, &refuse_wall);
    SelectorTable& pair_table = PairStyles::Factory::instance().*member_of(PairSelectors{});
    SelectorTable& wall_table = Walls::Factory::instance().*member_of(WallSelectors{});
    liggghts_selector() = pair_table.count("gran") ? pair_table["gran"] : &ContactModels::Factory::select;
    pair_table["gran"] = &select_with_proposed;
    wall_table["gran"] = &select_with_proposed;
  }
};

const RegisterProposed register_proposed;

}  // namespace

/// For hosts that link the library (liggghts-demv): a symbol to keep it linked.
extern "C" int demv_liggghts_proposed_id() { return TANGENTIAL_PROPOSED; }
