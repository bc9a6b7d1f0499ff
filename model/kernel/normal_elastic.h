// normal_elastic.h — the elastic normal laws, one value type each (model/MODEL.md §2).
//
//   hooke: F_e = k_n delta,  S_n = k_n,  U = 1/2 k_n delta^2
//   hertz: a = sqrt(R* delta), k_n = 4/3 E* a,  F_e = k_n delta,  S_n = 2 E* a,
//          U = 2/5 k_n delta^2 = 8/15 E* sqrt(R*) delta^(5/2)
// Both report the contact radius a = sqrt(R* delta): the hooke law too, since
// viscoelastic damping and the LAMMPS _rescale models use it (as LAMMPS does).
// Each law's parameters are one material pair's (doubles); its state is a lane (lanes.h).
#pragma once

#include <array>
#include <cmath>
#include <string_view>

#include "inline.h"
#include "lanes.h"

namespace demv {

/// What an elastic law gives the damping and tangential slots.
template <class L = double>
struct ElasticState {
  L a;          // contact radius sqrt(R* delta)
  L kn;         // secant stiffness F_e / delta
  L sn;         // tangent stiffness dF_e / d delta
  L f_elastic;  // F_e
  L potential;  // energy held by the normal spring
};

struct HookeElastic {
  static constexpr std::string_view name = "hooke";
  /// the case's contact fields the law reads (model/case/contact_fields.h)
  static constexpr std::array<std::string_view, 1> fields = {"kn"};
  double kn = 0.0;  // N/m

  template <class L>
  DEMV_INLINE ElasticState<L> evaluate(const L& overlap, const L& r_eff) const {
    ElasticState<L> e;
    e.a = lane_sqrt(L(r_eff * overlap));
    e.kn = L(kn);
    e.sn = L(kn);
    e.f_elastic = kn * overlap;
    e.potential = 0.5 * kn * overlap * overlap;
    return e;
  }
};

struct HertzElastic {
  static constexpr std::string_view name = "hertz";
  static constexpr std::array<std::string_view, 0> fields = {};
  double youngs_eff = 0.0;  // E*, Pa

  template <class L>
  DEMV_INLINE ElasticState<L> evaluate(const L& overlap, const L& r_eff) const {
    ElasticState<L> e;
    e.a = lane_sqrt(L(r_eff * overlap));
    e.kn = 4.0 / 3.0 * youngs_eff * e.a;
    e.sn = 2.0 * youngs_eff * e.a;
    e.f_elastic = e.kn * overlap;
    e.potential = 0.4 * e.kn * overlap * overlap;
    return e;
  }
};

}  // namespace demv
