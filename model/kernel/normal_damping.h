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
//   alpha is evaluated as the code that applies it does: pair_granular.cpp coeff()
//   with MathSpecial::square, cube and powint (c2 = c c, c4 = c2 c2, left to right),
//   fix_wall_gran.cpp init() with pow() (tsuji_alpha_pair, tsuji_alpha_wall).
#pragma once

#include <array>
#include <cmath>
#include <string_view>

#include "inline.h"
#include "lanes.h"
#include "normal_elastic.h"

namespace demv {

/// sqrt(5/6): Hertz damping prefactor of LIGGGHTS (Tsuji et al. 1992 via Antypov & Elliott).
inline const double kSqrtFiveSixths = std::sqrt(5.0 / 6.0);

/// Tsuji's alpha(e) as LAMMPS' pair style evaluates it (pair_granular.cpp coeff(): square, cube,
/// MathSpecial::powint by repeated squaring).
inline double tsuji_alpha_pair(double cor) {
  const double c2 = cor * cor;
  const double c4 = c2 * c2;
  return 1.2728 - 4.2783 * cor + 11.087 * c2 - 22.348 * (c2 * cor) + 27.467 * c4 - 18.022 * (cor * c4) +
         4.8218 * (c2 * c4);
}

/// Tsuji's alpha(e) as LAMMPS' wall fix evaluates it (fix_wall_gran.cpp init(): pow()).
inline double tsuji_alpha_wall(double cor) {
  return 1.2728 - 4.2783 * cor + 11.087 * std::pow(cor, 2) - 22.348 * std::pow(cor, 3) + 27.467 * std::pow(cor, 4) -
         18.022 * std::pow(cor, 5) + 4.8218 * std::pow(cor, 6);
}

/// The damping fields of every law: the raw coefficient (LAMMPS' laws) or the restitution (LIGGGHTS').
inline constexpr std::array<std::string_view, 1> kCoefficientFields = {"damping_coefficient"};

struct LiggghtsDamping {
  static constexpr std::string_view name = "liggghts";
  static constexpr std::array<std::string_view, 1> fields = {"restitution"};
  double beta = 0.0;     // ln(e) / sqrt(ln(e)^2 + pi^2) <= 0
  bool hertz = true;     // the prefactor of the hertz law (else hooke's)
  template <class L>
  DEMV_INLINE L gamma(const ElasticState<L>& e, const L& m_eff) const {
    return hertz ? L(-2.0 * kSqrtFiveSixths * beta * lane_sqrt(L(e.sn * m_eff)))
                 : L(-2.0 * beta * lane_sqrt(L(m_eff * e.kn)));
  }
};

struct TsujiDamping {
  static constexpr std::string_view name = "tsuji";
  static constexpr std::array<std::string_view, 1> fields = kCoefficientFields;
  double alpha = 0.0;  // alpha(c) of the raw coefficient c
  template <class L>
  DEMV_INLINE L gamma(const ElasticState<L>& e, const L& m_eff) const {
    return alpha * lane_sqrt(L(m_eff * e.kn));
  }
};

struct ViscoelasticDamping {
  static constexpr std::string_view name = "viscoelastic";
  static constexpr std::array<std::string_view, 1> fields = kCoefficientFields;
  double coefficient = 0.0;
  template <class L>
  DEMV_INLINE L gamma(const ElasticState<L>& e, const L& m_eff) const {
    return coefficient * m_eff * e.a;
  }
};

struct MassVelocityDamping {
  static constexpr std::string_view name = "mass_velocity";
  static constexpr std::array<std::string_view, 1> fields = kCoefficientFields;
  double coefficient = 0.0;
  template <class L>
  DEMV_INLINE L gamma(const ElasticState<L>&, const L& m_eff) const {
    return coefficient * m_eff;
  }
};

struct VelocityDamping {
  static constexpr std::string_view name = "velocity";
  static constexpr std::array<std::string_view, 1> fields = kCoefficientFields;
  double coefficient = 0.0;
  template <class L>
  DEMV_INLINE L gamma(const ElasticState<L>&, const L&) const {
    return L(coefficient);
  }
};

}  // namespace demv
