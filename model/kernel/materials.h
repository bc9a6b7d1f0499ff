// materials.h — effective contact properties of two spheres (MODEL.md §1).
//
//   R*  = R_i R_j / (R_i + R_j)                 (wall: R_i)
//   m*  = m_i m_j / (m_i + m_j)                 (wall: m_i)
//   E*  = 1 / ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)
//   G*  = 1 / (2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j)   (LIGGGHTS' form)
//   beta = ln(e) / sqrt(ln(e)^2 + pi^2)        (restitution to damping ratio)
//   I   = 2/5 m R^2                             (solid sphere)
#pragma once

#include <cmath>
#include <numbers>

namespace demv {

struct Material {
  double youngs_modulus = 0.0;  // E, Pa
  double poisson_ratio = 0.0;   // nu, -
  double density = 0.0;         // rho, kg/m^3
};

/// Solid-sphere moment of inertia factor: I = kInertiaFactor m R^2.
inline constexpr double kInertiaFactor = 0.4;

inline double sphere_mass(double radius, double density) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
}

inline double effective_radius(double ri, double rj) { return ri * rj / (ri + rj); }
inline double effective_mass(double mi, double mj) { return mi * mj / (mi + mj); }

inline double effective_youngs_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

inline double effective_shear_modulus(const Material& a, const Material& b) {
  return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
}

/// E* of a sphere against a rigid plane: the sphere's compliance alone (the plane's term of
/// effective_youngs_modulus is zero), E / (1 - nu^2), written as that formula without the plane's term.
inline double rigid_plane_youngs_modulus(const Material& a) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus);
}

/// G* of a sphere against a rigid plane: E / (2 (2 - nu)(1 + nu)), effective_shear_modulus without the plane's term.
inline double rigid_plane_shear_modulus(const Material& a) {
  return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus);
}

/// Damping ratio from the coefficient of restitution e in (0, 1]; beta <= 0.
inline double restitution_to_beta(double e) {
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

}  // namespace demv
