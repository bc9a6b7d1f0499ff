// The neighbour list (engine/neighbor_list.h) against the definition: every pair
// closer than R_i + R_j + skin at a build is a candidate, no other; it is
// rebuilt exactly when a particle has moved more than half the skin; and a run
// gives the same bytes whatever the skin.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>

#include "../engine/neighbor_list.h"
#include "test_support.h"

namespace demv::testing {
namespace {

Scene random_scene(unsigned seed, std::size_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-5e-3, 5e-3), rad(2e-4, 6e-4);
  Scene s;
  for (std::size_t k = 0; k < n; ++k) {
    Particle p;
    p.id = static_cast<int>(k);
    p.radius = rad(rng);
    p.x = Vec3(pos(rng), pos(rng), pos(rng));
    s.particles.push_back(p);
  }
  s.walls.push_back(Wall{Vec3(0, 0, -4e-3), Vec3::UnitZ(), 0});
  return s;
}

TEST(NeighborList, CandidatesAreExactlyThePairsWithinReach) {
  const double skin = 1e-4;
  const Scene s = random_scene(7, 400);
  NeighborList list(skin);
  ASSERT_TRUE(list.update(s));
  std::set<std::pair<std::size_t, std::size_t>> expected;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    for (std::size_t j = i + 1; j < s.particles.size(); ++j) {
      const double reach = s.particles[i].radius + s.particles[j].radius + skin;
      if ((s.particles[i].x - s.particles[j].x).norm() < reach) expected.emplace(i, j);
    }
  ASSERT_GT(expected.size(), 50u);
  const std::set<std::pair<std::size_t, std::size_t>> got(list.pairs().begin(), list.pairs().end());
  EXPECT_EQ(got, expected);
  EXPECT_TRUE(std::is_sorted(list.pairs().begin(), list.pairs().end()));
  std::size_t walls = 0;
  for (const Particle& p : s.particles) walls += (p.x.z() + 4e-3 < p.radius + skin) ? 1 : 0;
  EXPECT_EQ(list.wall_pairs().size(), walls);
}

// Two equal spheres 2R + 0.9 skin apart along x, placed so that cells of edge 2R
// alone (without the skin) would put them two cells apart: within reach, so a
// candidate (the cells must be 2R + skin wide, or the pair is missed).
TEST(NeighborList, PairWithinTheSkinAcrossACellIsACandidate) {
  const double r = 1e-3, skin = 1e-4;
  Scene s;
  for (const double x : {1.99e-3, 1.99e-3 + 2.0 * r + 0.9 * skin}) {
    Particle p;
    p.id = static_cast<int>(s.particles.size());
    p.radius = r;
    p.x = Vec3(x, 0.0, 0.0);
    s.particles.push_back(p);
  }
  NeighborList list(skin);
  ASSERT_TRUE(list.update(s));
  ASSERT_EQ(list.pairs().size(), 1u);
  EXPECT_EQ(list.pairs().front(), std::make_pair(std::size_t{0}, std::size_t{1}));
}

TEST(NeighborList, RebuildsOnlyBeyondHalfTheSkin) {
  const double skin = 1e-4;
  Scene s = random_scene(3, 50);
  NeighborList list(skin);
  ASSERT_TRUE(list.update(s));
  s.particles[10].x.x() += 0.49 * skin;
  EXPECT_FALSE(list.update(s));
  s.particles[10].x.x() += 0.02 * skin;
  EXPECT_TRUE(list.update(s));
  EXPECT_EQ(list.builds(), 2);
}

TEST(NeighborList, ResultsDoNotDependOnTheSkin) {
  const std::string file = std::string(DEMV_SOURCE_DIR) + "/cases/three_particle.yaml";
  const Captured wide = run_captured(load_case(file, {"neighbor={skin: 1.0e-3}"}));
  const Captured thin = run_captured(load_case(file, {"neighbor={skin: 1.0e-7}"}));
  ASSERT_EQ(wide.particles.size(), thin.particles.size());
  for (std::size_t k = 0; k < wide.particles.size(); ++k) {
    for (std::size_t p = 0; p < wide.particles[k].size(); ++p) {
      ASSERT_EQ(wide.particles[k][p].x, thin.particles[k][p].x) << "step " << k;
      ASSERT_EQ(wide.particles[k][p].w, thin.particles[k][p].w) << "step " << k;
    }
    ASSERT_EQ(wide.contacts[k].size(), thin.contacts[k].size()) << "step " << k;
    for (std::size_t c = 0; c < wide.contacts[k].size(); ++c) ASSERT_EQ(wide.contacts[k][c].ft, thin.contacts[k][c].ft);
  }
  EXPECT_EQ(wide.ledger.back().total(), thin.ledger.back().total());
}

}  // namespace
}  // namespace demv::testing
