// neighbor_list.h — candidate contacts from cells (bins) and a Verlet skin.
//
// A pair (i, j) is a candidate when |x_i - x_j| < R_i + R_j + skin at the last
// build; a particle and a wall when its distance to the plane is below R + skin.
// Between builds no particle has moved more than skin/2, so no pair that was
// farther than R_i + R_j + skin can touch: every contact is among the candidates
// (the list is rebuilt as soon as one particle has moved more than half the
// skin since the last build). Cells have the edge max(2 R) + skin, so the pairs
// of a particle are in its own cell and the 26 around it.
// Along a periodic axis (domain.h) the cells wrap and distances are nearest-image.
// Candidates are kept sorted (i < j, then by i and j), so the contact loop visits
// the pairs in the same order as a loop over all pairs would: results do not
// depend on whether or when the list was rebuilt.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "scene.h"

namespace demv {

class NeighborList {
 public:
  /// skin > 0 (m).
  explicit NeighborList(double skin) : skin_(skin) {}

  /// Rebuilds when needed; true if it did.
  bool update(const Scene& s) {
    if (!built_ || moved_beyond_half_skin(s)) {
      build(s);
      return true;
    }
    return false;
  }

  const std::vector<std::pair<std::size_t, std::size_t>>& pairs() const { return pairs_; }
  /// (particle, wall) candidates, by particle then wall.
  const std::vector<std::pair<std::size_t, std::size_t>>& wall_pairs() const { return wall_pairs_; }
  long builds() const { return builds_; }

 private:
  bool moved_beyond_half_skin(const Scene& s) const {
    const double limit2 = 0.25 * skin_ * skin_;
    const auto n = static_cast<std::ptrdiff_t>(s.particles.size());
    const int threads = std::max(1, s.threads);
    bool moved = false;
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1) reduction(|| : moved)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      moved = moved || s.domain.nearest(s.particles[static_cast<std::size_t>(i)].x - x_built_[static_cast<std::size_t>(i)])
                               .squaredNorm() > limit2;
    return moved;
  }

  static std::int64_t cell_key(std::int64_t cx, std::int64_t cy, std::int64_t cz) {
    // 21 bits a coordinate: room for 2 million cells along each axis
    constexpr std::int64_t kOffset = 1 << 20;
    return ((cx + kOffset) << 42) | ((cy + kOffset) << 21) | (cz + kOffset);
  }

  void build(const Scene& s) {
    ++builds_;
    built_ = true;
    const auto& ps = s.particles;
    x_built_.resize(ps.size());
    double max_diameter = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      x_built_[i] = ps[i].x;
      max_diameter = std::max(max_diameter, 2.0 * ps[i].radius);
    }
    const double edge = max_diameter + skin_;
    const Domain& dom = s.domain;
    std::array<std::int64_t, 3> cells_along{0, 0, 0};  // periodic axes: the number of cells (they wrap)
    bool few_cells = false;                              // fewer than 3 along a periodic axis: a cell repeats
    for (int d = 0; d < 3; ++d) {
      if (!dom.periodic[d]) continue;
      cells_along[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(dom.length(d) / edge)));
      few_cells = few_cells || cells_along[d] < 3;
    }
    auto cell_index = [&](double x, int d) {
      if (!dom.periodic[d]) return static_cast<std::int64_t>(std::floor(x / edge));
      const double cell = dom.length(d) / static_cast<double>(cells_along[d]);
      const auto c = static_cast<std::int64_t>(std::floor((x - dom.lo[d]) / cell));
      return ((c % cells_along[d]) + cells_along[d]) % cells_along[d];
    };
    auto wrap_cell = [&](std::int64_t c, int d) {
      return dom.periodic[d] ? ((c % cells_along[d]) + cells_along[d]) % cells_along[d] : c;
    };
    cells_.clear();
    std::vector<std::array<std::int64_t, 3>> cell_of(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      for (int d = 0; d < 3; ++d) cell_of[i][d] = cell_index(ps[i].x[d], d);
      cells_[cell_key(cell_of[i][0], cell_of[i][1], cell_of[i][2])].push_back(i);
    }
    pairs_.clear();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
          for (std::int64_t dz = -1; dz <= 1; ++dz) {
            const auto it = cells_.find(cell_key(wrap_cell(cell_of[i][0] + dx, 0), wrap_cell(cell_of[i][1] + dy, 1),
                                                 wrap_cell(cell_of[i][2] + dz, 2)));
            if (it == cells_.end()) continue;
            for (const std::size_t j : it->second) {
              if (j <= i) continue;
              const double reach = ps[i].radius + ps[j].radius + skin_;
              if (dom.nearest(ps[i].x - ps[j].x).squaredNorm() < reach * reach) pairs_.emplace_back(i, j);
            }
          }
    }
    std::sort(pairs_.begin(), pairs_.end());
    if (few_cells) pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
    wall_pairs_.clear();
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (std::size_t w = 0; w < s.walls.size(); ++w)
        if ((ps[i].x - s.walls[w].point).dot(s.walls[w].normal) < ps[i].radius + skin_) wall_pairs_.emplace_back(i, w);
  }

  double skin_;
  bool built_ = false;
  long builds_ = 0;
  std::vector<Vec3> x_built_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
  std::vector<std::pair<std::size_t, std::size_t>> wall_pairs_;
};

}  // namespace demv
