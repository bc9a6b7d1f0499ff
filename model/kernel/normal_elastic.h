// normal_elastic.h — the elastic normal laws, one value type each (model/MODEL.md §2).
//
//   hooke: F_e = k_n delta,  S_n = k_n,  U = 1/2 k_n delta^2
//   hertz: a = sqrt(R* delta), k_n = 4/3 E* a,  F_e = k_n delta,  S_n = 2 E* a,
//          U = 2/5 k_n delta^2 = 8/15 E* sqrt(R*) delta^(5/2)
// Both report the contact radius a = sqrt(R* delta): the hooke law too, since
// viscoelastic damping and the LAMMPS _rescale models use it (as LAMMPS does).
#pragma once

#include <cmath>
#include <string_view>

namespace demv {

/// What an elastic law gives the damping and tangential slots.
struct ElasticState {
  double a = 0.0;          // contact radius sqrt(R* delta)
  double kn = 0.0;         // secant stiffness F_e / delta
  double sn = 0.0;         // tangent stiffness dF_e / d delta
  double f_elastic = 0.0;  // F_e
  double potential = 0.0;  // energy held by the normal spring
};

struct HookeElastic {
  static constexpr std::string_view name = "hooke";
  double kn = 0.0;  // N/m

  ElasticState evaluate(double overlap, double r_eff) const {
    ElasticState e;
    e.a = std::sqrt(r_eff * overlap);
    e.kn = kn;
    e.sn = kn;
    e.f_elastic = kn * overlap;
    e.potential = 0.5 * kn * overlap * overlap;
    return e;
  }
};

struct HertzElastic {
  static constexpr std::string_view name = "hertz";
  double youngs_eff = 0.0;  // E*, Pa

  ElasticState evaluate(double overlap, double r_eff) const {
    ElasticState e;
    e.a = std::sqrt(r_eff * overlap);
    e.kn = 4.0 / 3.0 * youngs_eff * e.a;
    e.sn = 2.0 * youngs_eff * e.a;
    e.f_elastic = e.kn * overlap;
    e.potential = 0.4 * e.kn * overlap * overlap;
    return e;
  }
};

}  // namespace demv
