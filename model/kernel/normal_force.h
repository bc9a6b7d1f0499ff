// normal_force.h — the normal slot: an elastic law and a damping law, each its
// own value type (normal_elastic.h, normal_damping.h), and the clamp
// (model/MODEL.md §2).
//
//   F_n = F_e - gamma_n v_n, clamped at 0 when `limit_force` (LIGGGHTS
//   limitForce, LAMMPS limit_damping).
// The slot gives the tangential slot what it needs to compute its own k_t and
// gamma_t (tangential_stiffness.h): the elastic state (a, k_n, S_n), gamma_n
// and F_n.
#pragma once

#include <array>
#include <string_view>
#include <variant>

#include "normal_damping.h"
#include "normal_elastic.h"

namespace demv {

enum class NormalLaw { hooke, hertz };
enum class DampingModel { liggghts, tsuji, viscoelastic, mass_velocity, velocity };

inline constexpr std::array<std::string_view, 2> kNormalLawNames = {HookeElastic::name, HertzElastic::name};
inline constexpr std::array<std::string_view, 5> kDampingModelNames = {
    LiggghtsDamping::name, TsujiDamping::name, ViscoelasticDamping::name, MassVelocityDamping::name,
    VelocityDamping::name};

/// The alternatives in the order of the enums above.
using ElasticLaw = std::variant<HookeElastic, HertzElastic>;
using DampingLaw = std::variant<LiggghtsDamping, TsujiDamping, ViscoelasticDamping, MassVelocityDamping, VelocityDamping>;

struct NormalResult {
  ElasticState elastic;    // a, k_n, S_n, F_e, U
  double f_damping = 0.0;  // applied damping part: f_total - f_elastic (after the clamp)
  double f_total = 0.0;    // applied normal force, along n
  double gamma_n = 0.0;
  // short names of the elastic state
  double a() const { return elastic.a; }
  double f_elastic() const { return elastic.f_elastic; }
  double potential() const { return elastic.potential; }
};

/// Per material pair: the normal slot, resolved once.
struct NormalSlot {
  ElasticLaw elastic = HertzElastic{};
  DampingLaw damping = LiggghtsDamping{};
  bool limit_force = false;

  NormalLaw law() const { return static_cast<NormalLaw>(elastic.index()); }
  DampingModel damping_model() const { return static_cast<DampingModel>(damping.index()); }

  NormalResult evaluate(double overlap, double r_eff, double m_eff, double vn) const {
    NormalResult out;
    out.elastic = std::visit([&](const auto& law) { return law.evaluate(overlap, r_eff); }, elastic);
    out.gamma_n = std::visit([&](const auto& d) { return d.gamma(out.elastic, m_eff); }, damping);
    const double fd = -out.gamma_n * vn;
    out.f_total = out.elastic.f_elastic + fd;
    if (limit_force && out.f_total < 0.0) out.f_total = 0.0;
    out.f_damping = out.f_total - out.elastic.f_elastic;
    return out;
  }
};

}  // namespace demv
