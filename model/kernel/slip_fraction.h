// slip_fraction.h — the sub-step at which the friction limit is reached (MODEL.md §4.3).
//
// Find lambda in [0, 1] with |F + lambda dF| = F_lim, given |F| < F_lim < |F + dF|:
//   lambda^2 |dF|^2 + 2 lambda (F . dF) + |F|^2 - F_lim^2 = 0
//   b = (F . dF) / |dF|^2,  c = (|F|^2 - F_lim^2) / |dF|^2 < 0
//   lambda = -b + sqrt(b^2 - c)
// evaluated as -c / (b + sqrt(b^2 - c)) when b > 0 (no cancellation). The
// discriminant b^2 - c is >= |c| > 0 in exact arithmetic; round-off can only
// push it below zero when both terms vanish, so it is clamped at 0. A zero
// increment cannot start a slip: lambda = 1 (all elastic). The result is
// clamped to [0, 1], so the solve is defined for every finite input.
#pragma once

#include <algorithm>
#include <cmath>

#include "vec3.h"

namespace demv {

inline double slip_fraction(const Vec3& f, const Vec3& df, double f_lim) {
  const double df2 = df.squaredNorm();
  if (!(df2 > 0.0)) return 1.0;
  const double b = f.dot(df) / df2;
  const double c = (f.squaredNorm() - f_lim * f_lim) / df2;
  const double disc = std::max(b * b - c, 0.0);
  const double root = std::sqrt(disc);
  double lambda = b > 0.0 ? (root + b > 0.0 ? -c / (b + root) : 0.0) : root - b;
  if (!std::isfinite(lambda)) lambda = 0.0;
  return std::clamp(lambda, 0.0, 1.0);
}

}  // namespace demv
