// normal_force.h — the normal slot: an elastic law and a damping law, each its
// own value type (normal_elastic.h, normal_damping.h), and the clamp
// (model/MODEL.md §2).
//
//   F_n = F_e - gamma_n v_n, clamped at 0 when `limit_force` (LIGGGHTS
//   limitForce, LAMMPS limit_damping).
// The slot gives the tangential slot what it needs to compute its own k_t and
// gamma_t (tangential_stiffness.h): the elastic state (a, k_n, S_n), gamma_n
// and F_n. The laws are chosen per case (the same for every pair), their
// parameters per material pair; the state is a lane (lanes.h).
#pragma once

#include <array>
#include <string_view>
#include <variant>

#include "inline.h"
#include "lanes.h"
#include "normal_damping.h"
#include "normal_elastic.h"

namespace demv {

enum class NormalLaw { hooke, hertz };
enum class DampingModel { liggghts, tsuji, viscoelastic, mass_velocity, velocity };

/// The alternatives in the order of the enums above.
using ElasticLaw = std::variant<HookeElastic, HertzElastic>;
using DampingLaw = std::variant<LiggghtsDamping, TsujiDamping, ViscoelasticDamping, MassVelocityDamping, VelocityDamping>;

/// The names of a variant's alternatives, in its order (from each law's static name).
template <class V>
struct AlternativeNames;
template <class... T>
struct AlternativeNames<std::variant<T...>> {
  static constexpr std::array<std::string_view, sizeof...(T)> value = {T::name...};
};
inline constexpr auto kNormalLawNames = AlternativeNames<ElasticLaw>::value;
inline constexpr auto kDampingModelNames = AlternativeNames<DampingLaw>::value;

template <class L = double>
struct NormalResult {
  ElasticState<L> elastic;  // a, k_n, S_n, F_e, U
  L f_damping;              // applied damping part: f_total - f_elastic (after the clamp)
  L f_total;                // applied normal force, along n
  L gamma_n;
  // short names of the elastic state
  const L& a() const { return elastic.a; }
  const L& f_elastic() const { return elastic.f_elastic; }
  const L& potential() const { return elastic.potential; }
};

/// Per material pair: the normal slot, resolved once.
struct NormalSlot {
  ElasticLaw elastic = HertzElastic{};
  DampingLaw damping = LiggghtsDamping{};
  bool limit_force = false;

  NormalLaw law() const { return static_cast<NormalLaw>(elastic.index()); }
  DampingModel damping_model() const { return static_cast<DampingModel>(damping.index()); }

  template <class L>
  DEMV_INLINE NormalResult<L> evaluate(const L& overlap, const L& r_eff, const L& m_eff, const L& vn) const {
    NormalResult<L> out;
    out.elastic = std::visit([&](const auto& law) { return law.evaluate(overlap, r_eff); }, elastic);
    out.gamma_n = std::visit([&](const auto& d) { return d.gamma(out.elastic, m_eff); }, damping);
    const L fd = -out.gamma_n * vn;
    out.f_total = out.elastic.f_elastic + fd;
    if (limit_force) out.f_total = select(out.f_total < 0.0, L(0.0), out.f_total);
    out.f_damping = out.f_total - out.elastic.f_elastic;
    return out;
  }
};

}  // namespace demv
