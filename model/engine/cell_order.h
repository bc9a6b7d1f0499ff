// cell_order.h — the order in which the stepper keeps the particles in memory.
//
// Cells of edge h = max(2 R) over the particles, counted from the lowest
// particle along each axis: cell (c_x, c_y, c_z) = floor((x - x_min) / h).
// The particles are sorted by (c_z, c_y, c_x), ties by (z, y, x) and then by
// id, so a particle's contact partners (in its own cell or the 26 around it)
// lie within about two layers of cells of it in memory, and the order depends
// on the positions, radii and ids alone, not on the order of the input. The
// edge does not depend on the neighbour skin, so neither do the results (the
// stepper sums in this order; stepper.h head).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "cell_key.h"
#include "scene.h"

namespace demv {

/// The input indices of `ps` in memory order: result[m] is the input index of
/// the particle kept at m.
inline std::vector<std::uint32_t> cell_order(const std::vector<Particle>& ps) {
  std::vector<std::uint32_t> order(ps.size());
  std::iota(order.begin(), order.end(), std::uint32_t{0});
  double h = 0.0;
  std::array<double, 3> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
  for (const Particle& p : ps) {
    h = std::max(h, 2.0 * p.radius);
    for (int d = 0; d < 3; ++d) lo[static_cast<std::size_t>(d)] = std::min(lo[static_cast<std::size_t>(d)], p.x[d]);
  }
  if (!(h > 0.0) || ps.size() < 2) return order;
  const auto cell = [&](const Particle& p, int d) {
    return clamp_cell(std::floor((p.x[d] - lo[static_cast<std::size_t>(d)]) / h));
  };
  std::vector<std::int64_t> key(ps.size());
  for (std::size_t k = 0; k < ps.size(); ++k) key[k] = cell_key(cell(ps[k], 2), cell(ps[k], 1), cell(ps[k], 0));
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    if (key[a] != key[b]) return key[a] < key[b];
    const Vec3& xa = ps[a].x;
    const Vec3& xb = ps[b].x;
    for (const int d : {2, 1, 0})
      if (xa[d] != xb[d]) return xa[d] < xb[d];
    return ps[a].id != ps[b].id ? ps[a].id < ps[b].id : a < b;
  });
  return order;
}

/// v rearranged so that v[m] is what v[from[m]] was (`from` a permutation),
/// in place along the permutation's cycles: no second copy of v.
template <class T>
void permute_in_place(std::vector<T>& v, const std::vector<std::uint32_t>& from) {
  std::vector<bool> placed(v.size(), false);
  for (std::size_t start = 0; start < v.size(); ++start) {
    if (placed[start]) continue;
    T first = std::move(v[start]);
    std::size_t m = start;
    for (std::size_t next = from[m]; next != start; next = from[m]) {
      v[m] = std::move(v[next]);
      placed[m] = true;
      m = next;
    }
    v[m] = std::move(first);
    placed[m] = true;
  }
}

}  // namespace demv
