// domain.h — the box of a scene: unbounded, bounded, or periodic along some axes.
//
// Along a periodic axis of length L, a difference of positions is taken as the
// nearest image, d_k - L round(d_k / L) (valid while the contact reach
// 2 R_max + skin is below L / 2, which the case reader checks), and a particle
// leaving through one face re-enters through the other. Along a bounded axis a
// particle leaving the box is an error (the engine names it and the step).
#pragma once

#include <array>
#include <cmath>

#include "../kernel/inline.h"
#include "../kernel/lanes.h"
#include "../kernel/vec3.h"

namespace demv {

struct Domain {
  bool bounded = false;  // false: unbounded (no box at all)
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  std::array<bool, 3> periodic{false, false, false};

  bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }
  double length(int k) const { return hi[k] - lo[k]; }

  /// d reduced to its nearest periodic image: d_k - L_k nearbyint(d_k / L_k),
  /// with the common case |d_k| < L_k (two wrapped positions) done without
  /// the division and the rounding call.
  DEMV_INLINE Vec3 nearest(Vec3 d) const {
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const double L = length(k);
      const double half = 0.5 * L;
      if (d[k] <= half && d[k] >= -half) continue;
      if (d[k] < L && d[k] > -L) {
        d[k] += d[k] > 0.0 ? -L : L;
      } else {
        d[k] -= L * std::nearbyint(d[k] / L);
      }
    }
    return d;
  }

  /// nearest() for a register of differences (lanes.h): the same branches as masks, per axis.
  template <class L>
  DEMV_INLINE V3<L> nearest_lanes(V3<L> d) const {
    L* c[3] = {&d.x, &d.y, &d.z};
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const double L_k = length(k);
      const double half = 0.5 * L_k;
      L& x = *c[k];
      const Mask<L> inside_half = (x <= half) && (x >= -half);
      if (all(inside_half)) continue;  // the common case: no lane needs an image
      const Mask<L> inside_box = (x < L_k) && (x > -L_k);
      const L once = x + select(x > 0.0, L(-L_k), L(L_k));
      const L many = all(inside_half || inside_box) ? x : L(x - L_k * nearbyint_lanes(L(x / L_k)));
      x = select(inside_half, x, select(inside_box, once, many));
    }
    return d;
  }

  /// x brought back into [lo, hi) along the periodic axes.
  void wrap(Vec3& x) const {
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const double L = length(k);
      if (x[k] < lo[k] || x[k] >= hi[k]) x[k] -= L * std::floor((x[k] - lo[k]) / L);
      if (x[k] >= hi[k]) x[k] = lo[k];  // round-off at the upper face
    }
  }

  /// The bounded axis along which x is outside the box, or -1.
  int outside(const Vec3& x) const {
    if (!bounded) return -1;
    for (int k = 0; k < 3; ++k)
      if (!periodic[k] && (x[k] < lo[k] || x[k] > hi[k])) return k;
    return -1;
  }
};

}  // namespace demv
