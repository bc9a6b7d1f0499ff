#include "resolved_case.h"

#include "../case/case_to_scene.h"
#include "json_writer.h"

namespace demv {

namespace {

void vec(JsonWriter& j, const Vec3& v) {
  j.begin_array();
  for (int k = 0; k < 3; ++k) j.number(v[k]);
  j.end_array();
}

}  // namespace

std::string resolved_case_json(const Case& c) {
  const Scene s = make_scene(c);
  JsonWriter j;
  j.begin_object();
  j.key("file");
  j.string(c.file);
  j.key("case");
  j.yaml(c.as_run);
  j.key("dt");
  j.number(c.dt);
  j.key("steps");
  j.integer(c.steps);
  j.key("output_every");
  j.integer(c.output_every);
  j.key("tangential");
  j.string(tangential_name(c.contact.model.tangential));
  j.key("coulomb_check");
  j.string(kCoulombCheckNames[static_cast<std::size_t>(c.contact.model.coulomb_check)]);
  j.key("materials");
  j.begin_array();
  for (const CaseMaterial& m : c.materials) {
    j.begin_object();
    j.key("name");
    j.string(m.name);
    j.key("youngs_modulus");
    j.number(m.material.youngs_modulus);
    j.key("poisson_ratio");
    j.number(m.material.poisson_ratio);
    j.key("density");
    j.number(m.material.density);
    j.end_object();
  }
  j.end_array();
  j.key("particles");
  j.begin_array();
  for (const Particle& p : s.particles) {
    j.begin_object();
    j.key("id");
    j.integer(p.id);
    j.key("material");
    j.integer(p.material);
    j.key("radius");
    j.number(p.radius);
    j.key("mass");
    j.number(p.mass);
    j.key("position");
    vec(j, p.x);
    j.key("velocity");
    vec(j, p.v);
    j.key("angular_velocity");
    vec(j, p.w);
    j.end_object();
  }
  j.end_array();
  j.key("walls");
  j.begin_array();
  for (const Wall& w : s.walls) {
    j.begin_object();
    j.key("point");
    vec(j, w.point);
    j.key("normal");
    vec(j, w.normal);
    j.key("material");
    j.integer(w.material);
    if (w.rigid) {
      j.key("rigid");
      j.boolean(true);
    }
    if (w.moving()) {
      j.key("velocity");
      vec(j, w.velocity);
    }
    j.end_object();
  }
  j.end_array();
  const double coefficient = c.contact.damping_coefficient.value_or(0.0);
  // a pair's slots, and the case's numbers behind them (every field for every law, as the reference
  // adapters read them); b < 0: a rigid plane
  auto pair_object = [&](int a, int b, const PairParameters& p, double youngs_eff) {
    j.begin_object();
    j.key("materials");
    j.begin_array();
    j.integer(a);
    j.integer(b);
    j.end_array();
    j.key("normal");
    j.string(kNormalLawNames[static_cast<std::size_t>(p.normal.law())]);
    j.key("damping");
    j.string(kDampingModelNames[static_cast<std::size_t>(p.normal.damping_model())]);
    j.key("kn");
    j.number(c.contact.kn.value_or(0.0));
    j.key("youngs_eff");
    j.number(youngs_eff);
    j.key("shear_eff");
    j.number(p.tangential.shear_eff);
    j.key("beta");
    j.number(restitution_to_beta(c.contact.restitution));
    j.key("damping_coefficient_applied");
    j.number(c.contact.damping == DampingModel::tsuji ? tsuji_alpha_pair(coefficient) : coefficient);
    j.key("kt_over_kn");
    j.number(p.tangential.kt_over_kn);
    j.key("kt");
    if (p.tangential.kt) j.number(*p.tangential.kt); else j.null();
    j.key("tangential_damping_ratio");
    if (p.tangential.damping_ratio) j.number(*p.tangential.damping_ratio); else j.null();
    j.key("limit_force");
    j.boolean(p.normal.limit_force);
    j.end_object();
  };
  j.key("pairs");
  j.begin_array();
  for (int a = 0; a < s.material_count; ++a)
    for (int b = 0; b < s.material_count; ++b)
      pair_object(a, b, s.parameters(a, b),
                  effective_youngs_modulus(c.materials[static_cast<std::size_t>(a)].material,
                                           c.materials[static_cast<std::size_t>(b)].material));
  j.end_array();
  if (!s.rigid_wall_parameters.empty()) {
    // only when a wall is rigid, so that the other cases' output is unchanged
    j.key("rigid_wall_pairs");
    j.begin_array();
    for (int a = 0; a < s.material_count; ++a)
      pair_object(a, -1, s.rigid_wall_parameters[static_cast<std::size_t>(a)],
                  rigid_plane_youngs_modulus(c.materials[static_cast<std::size_t>(a)].material));
    j.end_array();
  }
  if (!c.ignored_fields.empty()) {
    // only when a --set made a field of the file unread, so that the other cases' output is unchanged
    j.key("ignored_fields");
    j.begin_object();
    for (const auto& [field, why] : c.ignored_fields) {
      j.key(field);
      j.string(why);
    }
    j.end_object();
  }
  j.key("skin");  // the neighbour list's Verlet skin: neighbor.skin, or its default (case.h)
  j.number(s.skin);
  j.key("friction");
  j.number(s.mu);
  j.key("rolling");  // the rolling slot (rolling_resistance.h): its model and mu_r
  j.begin_object();
  j.key("model");
  j.string(std::string(kRollingModelNames[static_cast<std::size_t>(s.rolling.model)]));
  j.key("rolling_friction");
  j.number(s.rolling.mu_r);
  j.end_object();
  j.key("gravity");
  vec(j, s.gravity);
  j.end_object();
  return j.str() + "\n";
}

}  // namespace demv
