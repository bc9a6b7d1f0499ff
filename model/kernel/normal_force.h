// normal_force.h — viscoelastic normal force (MODEL.md §2).
//
// Elastic part:
//   hooke: F_e = k_n delta,  S_n = k_n,  U = 1/2 k_n delta^2
//   hertz: a = sqrt(R* delta), k_n = 4/3 E* a,  F_e = k_n delta,  S_n = 2 E* a,
//          U = 2/5 k_n delta^2 = 8/15 E* sqrt(R*) delta^(5/2)
// Damping F_d = -gamma_n v_n, with gamma_n by model:
//   liggghts  (LIGGGHTS 3.8.0 normal_model_hooke.h / normal_model_hertz.h):
//             hooke gamma_n = -2 beta sqrt(m* k_n); hertz gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*)
//   LAMMPS 29Sep2021 pair granular, with its raw coefficient c:
//             velocity      gamma_n = c
//             mass_velocity gamma_n = c m*
//             viscoelastic  gamma_n = c m* a   (a = sqrt(R* delta), also for hooke)
//             tsuji         gamma_n = alpha(c) sqrt(m* k_n), k_n the secant stiffness F_e/delta,
//                           alpha(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3
//                                      + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6
// Total F_n = F_e + F_d, clamped at 0 when `limit_force` (LIGGGHTS limitForce,
// LAMMPS limit_damping).
// Tangential stiffness and damping carried along for the tangential slot:
//   hooke k_t = kappa k_n; hertz k_t = kappa 8 G* a (kappa a factor, 1 = Mindlin)
//   gamma_t = r_t gamma_n, r_t = sqrt(k_t / S_n) unless given (equal damping ratio:
//   reproduces both LIGGGHTS forms: -2 beta sqrt(m* k_t), -2 sqrt(5/6) beta sqrt(S_t m*))
#pragma once

#include <array>
#include <cmath>
#include <string_view>

namespace demv {

enum class NormalLaw { hooke, hertz };
enum class DampingModel { liggghts, tsuji, viscoelastic, mass_velocity, velocity };

inline constexpr std::array<std::string_view, 2> kNormalLawNames = {"hooke", "hertz"};
inline constexpr std::array<std::string_view, 5> kDampingModelNames = {"liggghts", "tsuji", "viscoelastic",
                                                                       "mass_velocity", "velocity"};

/// sqrt(5/6): Hertz damping prefactor of LIGGGHTS (Tsuji et al. 1992 via Antypov & Elliott).
inline const double kSqrtFiveSixths = std::sqrt(5.0 / 6.0);

/// Tsuji's polynomial fit alpha(e) of the damping coefficient, as LAMMPS applies
/// it to the raw coefficient given to `damping tsuji`.
inline double tsuji_alpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * e * e * e + 27.467 * e * e * e * e -
         18.022 * e * e * e * e * e + 4.8218 * e * e * e * e * e * e;
}

/// Per material pair: everything the normal slot needs, resolved once.
struct NormalParameters {
  NormalLaw law = NormalLaw::hertz;
  DampingModel damping = DampingModel::liggghts;
  double kn = 0.0;              // hooke: N/m
  double youngs_eff = 0.0;      // E*, hertz
  double shear_eff = 0.0;       // G*, hertz k_t
  double beta = 0.0;            // from restitution, liggghts damping
  double damping_coefficient = 0.0;  // LAMMPS raw coefficient (tsuji: already alpha(c))
  double kt_factor = 1.0;       // kappa
  double tangential_damping_ratio = -1.0;  // r_t; negative: sqrt(k_t / S_n)
  bool limit_force = false;
};

struct NormalResult {
  double a = 0.0;          // contact radius sqrt(R* delta)
  double kn = 0.0;         // secant stiffness F_e / delta
  double sn = 0.0;         // tangent stiffness dF_e / d delta
  double f_elastic = 0.0;  // F_e
  double f_damping = 0.0;  // applied damping part: f_total - f_elastic (after the clamp)
  double f_total = 0.0;    // applied normal force, along n
  double gamma_n = 0.0;
  double kt = 0.0;
  double gamma_t = 0.0;
  double potential = 0.0;  // elastic energy held by the normal spring
};

inline NormalResult normal_force(const NormalParameters& p, double overlap, double r_eff, double m_eff, double vn) {
  NormalResult out;
  out.a = std::sqrt(r_eff * overlap);  // hooke: only for viscoelastic damping and the _rescale models, as LAMMPS
  if (p.law == NormalLaw::hooke) {
    out.kn = p.kn;
    out.sn = p.kn;
    out.f_elastic = p.kn * overlap;
    out.potential = 0.5 * p.kn * overlap * overlap;
    out.kt = p.kt_factor * p.kn;
  } else {
    out.kn = 4.0 / 3.0 * p.youngs_eff * out.a;
    out.sn = 2.0 * p.youngs_eff * out.a;
    out.f_elastic = out.kn * overlap;
    out.potential = 0.4 * out.kn * overlap * overlap;
    out.kt = p.kt_factor * 8.0 * p.shear_eff * out.a;
  }
  switch (p.damping) {
    case DampingModel::liggghts:
      out.gamma_n = p.law == NormalLaw::hooke ? -2.0 * p.beta * std::sqrt(m_eff * out.kn)
                                              : -2.0 * kSqrtFiveSixths * p.beta * std::sqrt(out.sn * m_eff);
      break;
    case DampingModel::velocity: out.gamma_n = p.damping_coefficient; break;
    case DampingModel::mass_velocity: out.gamma_n = p.damping_coefficient * m_eff; break;
    case DampingModel::viscoelastic: out.gamma_n = p.damping_coefficient * m_eff * out.a; break;
    case DampingModel::tsuji: out.gamma_n = p.damping_coefficient * std::sqrt(m_eff * out.kn); break;
  }
  const double fd = -out.gamma_n * vn;
  out.f_total = out.f_elastic + fd;
  if (p.limit_force && out.f_total < 0.0) out.f_total = 0.0;
  out.f_damping = out.f_total - out.f_elastic;
  const double ratio = p.tangential_damping_ratio >= 0.0 ? p.tangential_damping_ratio
                       : out.sn > 0.0                   ? std::sqrt(out.kt / out.sn)
                                                        : 0.0;
  out.gamma_t = ratio * out.gamma_n;
  return out;
}

}  // namespace demv
