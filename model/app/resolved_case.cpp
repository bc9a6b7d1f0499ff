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
    j.end_object();
  }
  j.end_array();
  j.key("pairs");
  j.begin_array();
  for (int a = 0; a < s.material_count; ++a) {
    for (int b = 0; b < s.material_count; ++b) {
      const NormalParameters& p = s.parameters(a, b);
      j.begin_object();
      j.key("materials");
      j.begin_array();
      j.integer(a);
      j.integer(b);
      j.end_array();
      j.key("normal");
      j.string(kNormalLawNames[static_cast<std::size_t>(p.law)]);
      j.key("damping");
      j.string(kDampingModelNames[static_cast<std::size_t>(p.damping)]);
      j.key("kn");
      j.number(p.kn);
      j.key("youngs_eff");
      j.number(p.youngs_eff);
      j.key("shear_eff");
      j.number(p.shear_eff);
      j.key("beta");
      j.number(p.beta);
      j.key("damping_coefficient_applied");
      j.number(p.damping_coefficient);
      j.key("kt_factor");
      j.number(p.kt_factor);
      j.key("tangential_damping_ratio");
      if (p.tangential_damping_ratio < 0.0) j.null(); else j.number(p.tangential_damping_ratio);
      j.key("limit_force");
      j.boolean(p.limit_force);
      j.end_object();
    }
  }
  j.end_array();
  j.key("friction");
  j.number(s.mu);
  j.key("gravity");
  vec(j, s.gravity);
  j.end_object();
  return j.str() + "\n";
}

}  // namespace demv
