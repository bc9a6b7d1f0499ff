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
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cell_key.h"
#include "scene.h"

namespace demv {

class NeighborList {
 public:
  /// skin > 0 (m).
  explicit NeighborList(double skin) : skin_(skin) {}

  /// Rebuilds when needed; true if it did.
  bool update(const Scene& s) { return update(s, built_ && moved_beyond_half_skin(s)); }
  /// The same, for a host that has asked moved_beyond_half_skin(i, ...) of
  /// every particle at its current position: `moved`, the answer for any.
  bool update(const Scene& s, bool moved) {
    if (!built_ || moved) {
      build(s);
      return true;
    }
    return false;
  }

  /// Particle i at x has moved more than half the skin since the last build
  /// (true before the first).
  bool moved_beyond_half_skin(std::size_t i, const Vec3& x, const Domain& domain) const {
    if (!built_) return true;
    const double limit2 = 0.25 * skin_ * skin_;
    return domain.nearest(x - x_built_[i]).squaredNorm() > limit2;
  }

  /// A wall has moved along its normal by more than half the skin since the last build (a
  /// particle within skin/2 of its place then and a wall within skin/2 of its own: no contact is
  /// missed); true before the first build.
  bool walls_moved_beyond_half_skin(const Scene& s) const {
    if (!built_) return true;
    for (std::size_t w = 0; w < s.walls.size(); ++w)
      if (std::fabs((s.walls[w].point - wall_points_built_[w]).dot(s.walls[w].normal)) > 0.5 * skin_) return true;
    return false;
  }

  const std::vector<std::pair<std::size_t, std::size_t>>& pairs() const { return pairs_; }
  /// (particle, wall) candidates, by particle then wall.
  const std::vector<std::pair<std::size_t, std::size_t>>& wall_pairs() const { return wall_pairs_; }
  long builds() const { return builds_; }

 private:
  bool moved_beyond_half_skin(const Scene& s) const {
    const auto n = static_cast<std::ptrdiff_t>(s.particles.size());
    const int threads = std::max(1, s.threads);
    bool moved = false;
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1) reduction(|| : moved)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      moved = moved || moved_beyond_half_skin(static_cast<std::size_t>(i), s.particles[static_cast<std::size_t>(i)].x, s.domain);
    return moved;
  }

  // cells: cell_key.h (cells beyond its range merge into the last one, which
  // only adds candidates: each is checked by its distance)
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
    std::array<double, 3> base{0.0, 0.0, 0.0};        // bounded axes: the lowest particle's cell is 0
    for (int d = 0; d < 3; ++d) {
      if (!dom.periodic[d]) {
        base[d] = std::numeric_limits<double>::infinity();
        for (const Particle& p : ps)
          if (const double c = std::floor(p.x[d] / edge); c < base[d]) base[d] = c;
        continue;
      }
      cells_along[d] = std::max<std::int64_t>(1, std::min<std::int64_t>(clamp_cell(std::floor(dom.length(d) / edge)), kMaxCell / 2));
      few_cells = few_cells || cells_along[d] < 3;
    }
    auto cell_index = [&](double x, int d) -> std::int64_t {
      if (!dom.periodic[d]) return clamp_cell(std::floor(x / edge) - base[d]);
      const double cell = dom.length(d) / static_cast<double>(cells_along[d]);
      const double c = std::clamp(std::floor((x - dom.lo[d]) / cell), -1.0e15, 1.0e15);  // no overflow (NaN: 0)
      const auto k = c == c ? static_cast<std::int64_t>(c) : std::int64_t{0};
      return ((k % cells_along[d]) + cells_along[d]) % cells_along[d];
    };
    // a neighbouring cell, wrapped along periodic axes; -1 beyond the range
    auto wrap_cell = [&](std::int64_t c, int d) -> std::int64_t {
      if (dom.periodic[d]) return ((c % cells_along[d]) + cells_along[d]) % cells_along[d];
      return c < 0 || c > kMaxCell ? -1 : c;
    };
    // the particles by cell (then by index): each cell a range of `by_cell`, found by its key
    std::vector<std::array<std::int64_t, 3>> cell_of(ps.size());
    std::vector<std::pair<std::int64_t, std::size_t>> by_cell(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      for (int d = 0; d < 3; ++d) cell_of[i][d] = cell_index(ps[i].x[d], d);
      by_cell[i] = {cell_key(cell_of[i][0], cell_of[i][1], cell_of[i][2]), i};
    }
    std::sort(by_cell.begin(), by_cell.end());
    std::unordered_map<std::int64_t, std::pair<std::size_t, std::size_t>> cells;  // key -> [begin, end) of by_cell
    for (std::size_t b = 0; b < by_cell.size();) {
      std::size_t e = b + 1;
      while (e < by_cell.size() && by_cell[e].first == by_cell[b].first) ++e;
      cells.emplace(by_cell[b].first, std::make_pair(b, e));
      b = e;
    }
    pairs_.clear();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
          for (std::int64_t dz = -1; dz <= 1; ++dz) {
            const std::int64_t cx = wrap_cell(cell_of[i][0] + dx, 0), cy = wrap_cell(cell_of[i][1] + dy, 1),
                               cz = wrap_cell(cell_of[i][2] + dz, 2);
            if (cx < 0 || cy < 0 || cz < 0) continue;
            const auto it = cells.find(cell_key(cx, cy, cz));
            if (it == cells.end()) continue;
            for (std::size_t e = it->second.first; e < it->second.second; ++e) {
              const std::size_t j = by_cell[e].second;
              if (j <= i) continue;
              const double reach = ps[i].radius + ps[j].radius + skin_;
              if (dom.nearest(ps[i].x - ps[j].x).squaredNorm() < reach * reach) pairs_.emplace_back(i, j);
            }
          }
    }
    std::sort(pairs_.begin(), pairs_.end());
    if (few_cells) pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
    wall_pairs_.clear();
    wall_points_built_.resize(s.walls.size());
    for (std::size_t w = 0; w < s.walls.size(); ++w) wall_points_built_[w] = s.walls[w].point;
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (std::size_t w = 0; w < s.walls.size(); ++w)
        if ((ps[i].x - s.walls[w].point).dot(s.walls[w].normal) < ps[i].radius + skin_) wall_pairs_.emplace_back(i, w);
  }

  double skin_;
  bool built_ = false;
  long builds_ = 0;
  std::vector<Vec3> x_built_;
  std::vector<Vec3> wall_points_built_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
  std::vector<std::pair<std::size_t, std::size_t>> wall_pairs_;
};

}  // namespace demv
