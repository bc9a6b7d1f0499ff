// impact_cases.h — case texts of the impact tests, one place for their setup.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "oracle_formulas.h"
#include "test_support.h"

namespace demv::testing {

struct MaterialSpec {
  const char* name;
  double youngs_modulus, poisson_ratio, density;
};

inline constexpr MaterialSpec kGlass{"glass", 7.0e10, 0.25, 2500.0};
inline constexpr MaterialSpec kSteel{"steel", 2.1e11, 0.30, 7800.0};

inline std::string material_yaml(const MaterialSpec& m) {
  return std::string("  ") + m.name + ": {youngs_modulus: " + num(m.youngs_modulus) +
         ", poisson_ratio: " + num(m.poisson_ratio) + ", density: " + num(m.density) + "}\n";
}

/// Two spheres approaching along x with speeds +v/2 and -v/2 (centres `gap`
/// apart at the surface), or, with `wall`, one sphere falling on the plane z = 0.
inline std::string head_on_case(const std::string& contact, const MaterialSpec& a, const MaterialSpec& b, double ra,
                                double rb, double v, double dt, long steps, double gap, bool wall) {
  std::string s = "name: head_on\ntime: {dt: " + num(dt) + ", steps: " + std::to_string(steps) + "}\nmaterials:\n";
  s += material_yaml(a);
  if (std::string(a.name) != b.name) s += material_yaml(b);
  s += "contact: {" + contact + "}\nparticles:\n";
  if (wall) {
    s += "  - {id: 1, material: " + std::string(a.name) + ", radius: " + num(ra) + ", position: [0, 0, " +
         num(ra + gap) + "], velocity: [0, 0, " + num(-v) + "]}\n";
    s += "walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: " + std::string(b.name) + "}\n";
  } else {
    s += "  - {id: 1, material: " + std::string(a.name) + ", radius: " + num(ra) + ", position: [" +
         num(-ra - 0.5 * gap) + ", 0, 0], velocity: [" + num(0.5 * v) + ", 0, 0]}\n";
    s += "  - {id: 2, material: " + std::string(b.name) + ", radius: " + num(rb) + ", position: [" +
         num(rb + 0.5 * gap) + ", 0, 0], velocity: [" + num(-0.5 * v) + ", 0, 0]}\n";
  }
  return s;
}

}  // namespace demv::testing

namespace demv::testing {

/// Oblique binary impact of two glass spheres (R = 1 mm) with the linear law:
/// relative speed `v` at `angle` from the line of centres at first touch. The
/// spheres are placed so that they touch at t = `touch_phase` dt: the phase of
/// the contact against the step grid is the same for every dt, so quantities
/// that depend on it (the overlap at the last contact step) converge smoothly.
struct ObliqueLinear {
  double kn = 1.0e5;
  double kappa = 2.0 / 7.0;
  double restitution = 0.9;
  double friction = 0.3;
  double angle_deg = 45.0;
  double v = 1.0;
  double radius = 1.0e-3;
  double touch_phase = 0.75;
  std::string tangential = "proposed";

  double m_eff() const { return 0.5 * oracle::sphere_mass(radius, kGlass.density); }
  double contact_time() const {
    const double gamma = -2.0 * oracle::damping_ratio(restitution) * std::sqrt(m_eff() * kn);
    return std::numbers::pi / std::sqrt(kn / m_eff() - std::pow(gamma / (2.0 * m_eff()), 2));
  }

  std::string yaml(double dt) const {
    const double a = angle_deg * std::numbers::pi / 180.0;
    const double d = 2.0 * radius;
    // at touch: x1 - x2 = -d (cos a, 0, sin a); velocities +-v/2 along x
    const double t0 = touch_phase * dt;
    const double x1 = -0.5 * d * std::cos(a) - 0.5 * v * t0, z1 = -0.5 * d * std::sin(a);
    const double duration = 1.6 * contact_time();
    std::string s = "name: oblique_linear\ntime: {dt: " + num(dt) + ", steps: " +
                    std::to_string(static_cast<long>(duration / dt) + 2) + "}\nmaterials:\n" + material_yaml(kGlass);
    s += "contact: {normal: hooke, kn: " + num(kn) + ", kt_over_kn: " + num(kappa) + ", tangential: " + tangential +
         ", restitution: " + num(restitution) + ", friction: " + num(friction) + "}\nparticles:\n";
    s += "  - {id: 1, material: glass, radius: " + num(radius) + ", position: [" + num(x1) + ", 0, " + num(z1) +
         "], velocity: [" + num(0.5 * v) + ", 0, 0]}\n";
    s += "  - {id: 2, material: glass, radius: " + num(radius) + ", position: [" + num(-x1) + ", 0, " + num(-z1) +
         "], velocity: [" + num(-0.5 * v) + ", 0, 0]}\n";
    return s;
  }
};

/// Convergence factors of a sequence measured at dt, dt/2, dt/4, ...
inline std::vector<double> halving_factors(const std::vector<double>& values) {
  std::vector<double> f;
  for (std::size_t k = 1; k < values.size(); ++k) f.push_back(values[k - 1] / values[k]);
  return f;
}

}  // namespace demv::testing
