// normal_damping.h — the normal damping laws F_d = -gamma_n v_n, one value type
// each with its own parameter (model/MODEL.md §2).
//
//   liggghts      (LIGGGHTS 3.8.0 normal_model_hooke.h / normal_model_hertz.h):
//                 gamma_n = f beta sqrt(S_n m*), f = -2 (hooke) or -2 sqrt(5/6) (hertz)
//   LAMMPS 29Sep2021 pair granular, with its raw coefficient c:
//     velocity      gamma_n = c
//     mass_velocity gamma_n = c m*
//     viscoelastic  gamma_n = c m* a      (a = sqrt(R* delta), also for hooke)
//     tsuji         gamma_n = alpha(c) sqrt(m* k_n), k_n the secant stiffness,
//                   alpha(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3
//                              + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6
#pragma once

#include <cmath>
#include <string_view>

#include "normal_elastic.h"

namespace demv {

/// sqrt(5/6): Hertz damping prefactor of LIGGGHTS (Tsuji et al. 1992 via Antypov & Elliott).
inline const double kSqrtFiveSixths = std::sqrt(5.0 / 6.0);

/// Tsuji's polynomial fit alpha(e) of the damping coefficient, as LAMMPS applies
/// it to the raw coefficient given to `damping tsuji`.
inline double tsuji_alpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * e * e * e + 27.467 * e * e * e * e -
         18.022 * e * e * e * e * e + 4.8218 * e * e * e * e * e * e;
}

struct LiggghtsDamping {
  static constexpr std::string_view name = "liggghts";
  double beta = 0.0;     // ln(e) / sqrt(ln(e)^2 + pi^2) <= 0
  bool hertz = true;     // the prefactor of the hertz law (else hooke's)
  double gamma(const ElasticState& e, double m_eff) const {
    return hertz ? -2.0 * kSqrtFiveSixths * beta * std::sqrt(e.sn * m_eff) : -2.0 * beta * std::sqrt(m_eff * e.kn);
  }
};

struct TsujiDamping {
  static constexpr std::string_view name = "tsuji";
  double alpha = 0.0;  // alpha(c) of the raw coefficient c
  double gamma(const ElasticState& e, double m_eff) const { return alpha * std::sqrt(m_eff * e.kn); }
};

struct ViscoelasticDamping {
  static constexpr std::string_view name = "viscoelastic";
  double coefficient = 0.0;
  double gamma(const ElasticState& e, double m_eff) const { return coefficient * m_eff * e.a; }
};

struct MassVelocityDamping {
  static constexpr std::string_view name = "mass_velocity";
  double coefficient = 0.0;
  double gamma(const ElasticState&, double m_eff) const { return coefficient * m_eff; }
};

struct VelocityDamping {
  static constexpr std::string_view name = "velocity";
  double coefficient = 0.0;
  double gamma(const ElasticState&, double) const { return coefficient; }
};

}  // namespace demv
