#include "law_query.h"

#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "../engine/model_registry.h"
#include "../kernel/materials.h"
#include "../kernel/tangential_stiffness.h"
#include "json_writer.h"

namespace demv {

namespace {

double number_field(const YAML::Node& n, const char* key) {
  const YAML::Node v = n[key];
  if (!v || !v.IsScalar()) throw std::runtime_error(std::string("demv law: pair field '") + key + "' is missing");
  try {
    return v.as<double>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(std::string("demv law: pair field '") + key + "' is not a number");
  }
}

template <std::size_t N>
int name_index(const YAML::Node& n, const char* key, const std::array<std::string_view, N>& names) {
  const YAML::Node v = n[key];
  if (!v || !v.IsScalar()) throw std::runtime_error(std::string("demv law: pair field '") + key + "' is missing");
  const std::string s = v.as<std::string>();
  for (std::size_t k = 0; k < N; ++k)
    if (names[k] == s) return static_cast<int>(k);
  throw std::runtime_error(std::string("demv law: pair field '") + key + "' has the unknown value '" + s + "'");
}

PairParameters parameters_of(const YAML::Node& pair) {
  if (!pair || !pair.IsMap()) throw std::runtime_error("demv law: the query needs a 'pair' object");
  PairParameters p;
  const auto law = static_cast<NormalLaw>(name_index(pair, "normal", kNormalLawNames));
  if (law == NormalLaw::hooke) {
    p.normal.elastic = HookeElastic{number_field(pair, "kn")};
  } else {
    p.normal.elastic = HertzElastic{number_field(pair, "youngs_eff")};
  }
  const double c = number_field(pair, "damping_coefficient_applied");
  switch (static_cast<DampingModel>(name_index(pair, "damping", kDampingModelNames))) {
    case DampingModel::liggghts: p.normal.damping = LiggghtsDamping{number_field(pair, "beta"), law == NormalLaw::hertz}; break;
    case DampingModel::tsuji: p.normal.damping = TsujiDamping{c}; break;
    case DampingModel::viscoelastic: p.normal.damping = ViscoelasticDamping{c}; break;
    case DampingModel::mass_velocity: p.normal.damping = MassVelocityDamping{c}; break;
    case DampingModel::velocity: p.normal.damping = VelocityDamping{c}; break;
  }
  const YAML::Node lf = pair["limit_force"];
  p.normal.limit_force = lf && lf.IsScalar() && lf.as<std::string>() == "true";
  p.tangential.kt_over_kn = number_field(pair, "kt_over_kn");
  p.tangential.shear_eff = number_field(pair, "shear_eff");
  const YAML::Node kt = pair["kt"];
  if (kt && !kt.IsNull()) p.tangential.kt = number_field(pair, "kt");
  const YAML::Node r = pair["tangential_damping_ratio"];
  if (r && !r.IsNull()) p.tangential.damping_ratio = number_field(pair, "tangential_damping_ratio");
  return p;
}

}  // namespace

namespace {

/// {"effective": [[R_i, m_i, R_j, m_j] | [R_i, m_i], ...]}: R* and m* of each contact (materials.h; a
/// wall contact, two numbers: R_i, m_i).
void answer_effective(const YAML::Node& items, JsonWriter& j) {
  if (!items.IsSequence()) throw std::runtime_error("demv law: 'effective' needs a list of [R_i, m_i, R_j, m_j]");
  j.begin_array();
  for (const YAML::Node& item : items) {
    if (!item.IsSequence() || (item.size() != 4 && item.size() != 2))
      throw std::runtime_error("demv law: each 'effective' item is [R_i, m_i, R_j, m_j], or [R_i, m_i] for a wall");
    const double ri = item[0].as<double>(), mi = item[1].as<double>();
    const bool wall = item.size() == 2;
    j.begin_object();
    j.key("r_eff");
    j.number(wall ? ri : effective_radius(ri, item[2].as<double>()));
    j.key("m_eff");
    j.number(wall ? mi : effective_mass(mi, item[3].as<double>()));
    j.end_object();
  }
  j.end_array();
}

/// {"friction_limit": {"model": NAME, "mu": MU, "fn": [...]}}: F_lim of the model at each F_n.
void answer_friction_limit(const YAML::Node& q, JsonWriter& j) {
  if (!q.IsMap() || !q["model"] || !q["fn"] || !q["fn"].IsSequence())
    throw std::runtime_error("demv law: 'friction_limit' needs {model, mu, fn: [...]}");
  const std::string name = q["model"].as<std::string>();
  const auto kind = tangential_kind(name);
  if (!kind) throw std::runtime_error("demv law: unknown tangential model '" + name + "'");
  const double mu = number_field(q, "mu");
  j.begin_array();
  for (const YAML::Node& fn : q["fn"]) j.number(model_info(*kind).friction_limit_of(mu, fn.as<double>()));
  j.end_array();
}

}  // namespace

std::string answer_law_query(const std::string& query_json) {
  YAML::Node q;
  try {
    q = YAML::Load(query_json);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("demv law: the query is not valid JSON: ") + e.what());
  }
  JsonWriter j;
  if (!q["pair"] && (q["effective"] || q["friction_limit"])) {
    j.begin_object();
    if (q["effective"]) {
      j.key("effective");
      answer_effective(q["effective"], j);
    }
    if (q["friction_limit"]) {
      j.key("friction_limit");
      answer_friction_limit(q["friction_limit"], j);
    }
    j.end_object();
    return j.str() + "\n";
  }
  const PairParameters p = parameters_of(q["pair"]);
  const YAML::Node queries = q["queries"];
  if (!queries || !queries.IsSequence()) throw std::runtime_error("demv law: the query needs a 'queries' list");
  j.begin_array();
  for (const YAML::Node& item : queries) {
    if (!item.IsSequence() || item.size() != 4)
      throw std::runtime_error("demv law: each query is [overlap, r_eff, m_eff, vn]");
    const NormalResult<double> r = p.normal.evaluate(item[0].as<double>(), item[1].as<double>(), item[2].as<double>(),
                                                     item[3].as<double>());
    // every tangential model with a stiffness has the Mindlin type (tangential_stiffness.h)
    const TangentialStiffness<double> t = mindlin_stiffness(p.normal, r, p.tangential);
    j.begin_object();
    const std::pair<const char*, double> fields[] = {
        {"a", r.elastic.a},   {"kn", r.elastic.kn},   {"sn", r.elastic.sn}, {"f_elastic", r.elastic.f_elastic},
        {"f_damping", r.f_damping}, {"f_total", r.f_total}, {"gamma_n", r.gamma_n}, {"kt", t.kt},
        {"gamma_t", t.gamma_t}, {"potential", r.elastic.potential}};
    for (const auto& [k, v] : fields) {
      j.key(k);
      j.number(v);
    }
    j.end_object();
  }
  j.end_array();
  return j.str() + "\n";
}

}  // namespace demv
