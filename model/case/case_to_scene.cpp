// case_to_scene.cpp — resolves a case's physical parameters per material pair.
#include "case_to_scene.h"

#include <algorithm>

namespace demv {

namespace {

ElasticLaw elastic_law(const CaseContact& k, const Material& a, const Material& b) {
  if (k.normal == NormalLaw::hooke) return HookeElastic{k.kn.value_or(0.0)};
  return HertzElastic{effective_youngs_modulus(a, b)};
}

DampingLaw damping_law(const CaseContact& k) {
  const double c = k.damping_coefficient.value_or(0.0);
  switch (k.damping) {
    case DampingModel::liggghts: return LiggghtsDamping{restitution_to_beta(k.restitution), k.normal == NormalLaw::hertz};
    case DampingModel::tsuji: return TsujiDamping{tsuji_alpha_pair(c)};
    case DampingModel::viscoelastic: return ViscoelasticDamping{c};
    case DampingModel::mass_velocity: return MassVelocityDamping{c};
    case DampingModel::velocity: return VelocityDamping{c};
  }
  return LiggghtsDamping{};
}

PairParameters pair_parameters(const Case& c, const Material& a, const Material& b) {
  const CaseContact& k = c.contact;
  PairParameters p;
  p.normal.elastic = elastic_law(k, a, b);
  p.normal.damping = damping_law(k);
  p.normal.limit_force = k.limit_force;
  p.tangential.kt_over_kn = k.kt_over_kn.value_or(1.0);
  p.tangential.shear_eff = effective_shear_modulus(a, b);
  p.tangential.damping_ratio = k.tangential_damping_ratio;
  p.tangential.kt = k.kt;
  return p;
}

/// The slots of a wall contact: a pair's, but for tsuji damping, whose alpha LAMMPS' wall fix
/// evaluates with pow() (tsuji_alpha_wall), the pair style with products (tsuji_alpha_pair).
PairParameters wall_form(const Case& c, PairParameters p) {
  if (c.contact.damping == DampingModel::tsuji)
    p.normal.damping = TsujiDamping{tsuji_alpha_wall(c.contact.damping_coefficient.value_or(0.0))};
  return p;
}

/// a sphere of material a against a rigid plane: the plane adds no compliance (MODEL.md §8.1)
PairParameters rigid_wall_parameters(const Case& c, const Material& a) {
  PairParameters p = wall_form(c, pair_parameters(c, a, a));
  if (c.contact.normal == NormalLaw::hertz) p.normal.elastic = HertzElastic{rigid_plane_youngs_modulus(a)};
  p.tangential.shear_eff = rigid_plane_shear_modulus(a);
  return p;
}

}  // namespace

Scene make_scene(const Case& c) {
  Scene s;
  s.dt = c.dt;
  s.steps = c.steps;
  s.gravity = c.gravity;
  s.mu = c.contact.friction;
  s.rolling = c.contact.rolling;
  double max_radius = 0.0;
  for (const CaseParticle& cp : c.particles) max_radius = std::max(max_radius, cp.radius);
  s.skin = c.skin.value_or(kDefaultSkinFraction * 2.0 * max_radius);
  if (c.domain) {
    s.domain.bounded = true;
    s.domain.lo = c.domain->lo;
    s.domain.hi = c.domain->hi;
    s.domain.periodic = c.domain->periodic;
  }
  s.material_count = static_cast<int>(c.materials.size());
  for (const CaseMaterial& a : c.materials)
    for (const CaseMaterial& b : c.materials) s.pair_parameters.push_back(pair_parameters(c, a.material, b.material));
  s.particles.reserve(c.particles.size());
  for (const CaseParticle& cp : c.particles) {
    Particle p;
    p.id = cp.id;
    p.material = c.material_index(cp.material);
    p.radius = cp.radius;
    p.mass = sphere_mass(cp.radius, c.materials[static_cast<std::size_t>(p.material)].material.density);
    p.x = cp.position;
    p.v = cp.velocity;
    p.w = cp.angular_velocity;
    s.particles.push_back(p);
  }
  bool any_rigid = false;
  for (const CaseWall& cw : c.walls) {
    s.walls.push_back(Wall{cw.point, cw.normal, c.material_index(cw.material), cw.rigid, cw.velocity, cw.point});
    any_rigid = any_rigid || cw.rigid;
  }
  if (any_rigid)
    for (const CaseMaterial& a : c.materials) s.rigid_wall_parameters.push_back(rigid_wall_parameters(c, a.material));
  if (!c.walls.empty() && c.contact.damping == DampingModel::tsuji)
    for (const CaseMaterial& a : c.materials)
      for (const CaseMaterial& b : c.materials)
        s.wall_pair_parameters.push_back(wall_form(c, pair_parameters(c, a.material, b.material)));
  return s;
}

}  // namespace demv
