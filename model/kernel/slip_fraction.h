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
// A template over the lane type (lanes.h): every branch is a mask.
#pragma once

#include "inline.h"
#include "lanes.h"
#include "vec3.h"

namespace demv {

template <class L>
DEMV_INLINE L slip_fraction(const V3<L>& f, const V3<L>& df, const L& f_lim) {
  const L df2 = squared_norm(df);
  const L b = dot(f, df) / df2;
  const L c = (squared_norm(f) - f_lim * f_lim) / df2;
  const L disc = std_max(L(b * b - c), 0.0);
  const L root = lane_sqrt(disc);
  L lambda = select(b > 0.0, select(root + b > 0.0, L(-c / (b + root)), L(0.0)), L(root - b));
  lambda = select(finite(lambda), lambda, L(0.0));
  return select(!(df2 > 0.0), L(1.0), clamp(lambda, 0.0, 1.0));
}

}  // namespace demv
