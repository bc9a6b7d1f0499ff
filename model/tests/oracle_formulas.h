// oracle_formulas.h — the expected values' own formulas (model/MODEL.md §1, §2, §7),
// written out here so that no test computes its expectation with the code it
// checks (kernel/materials.h has the kernel's versions of the same mixing rules).
//   m    = 4/3 pi R^3 rho                        (solid sphere)
//   R*   = R_i R_j / (R_i + R_j)
//   m*   = m_i m_j / (m_i + m_j)
//   E*   = 1 / ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)
//   beta = ln(e) / sqrt(ln(e)^2 + pi^2)           (restitution -> damping ratio, e in (0, 1])
#pragma once

#include <cmath>
#include <numbers>

namespace demv::testing::oracle {

inline double sphere_mass(double radius, double density) {
  return (4.0 * std::numbers::pi / 3.0) * std::pow(radius, 3) * density;
}
inline double reduced(double a, double b) { return 1.0 / (1.0 / a + 1.0 / b); }
inline double contact_modulus(double e_i, double nu_i, double e_j, double nu_j) {
  return 1.0 / ((1.0 - nu_i * nu_i) / e_i + (1.0 - nu_j * nu_j) / e_j);
}
inline double damping_ratio(double restitution) {
  const double l = std::log(restitution);
  return l / std::hypot(l, std::numbers::pi);
}

}  // namespace demv::testing::oracle
