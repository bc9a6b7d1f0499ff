// Memory order (engine/cell_order.h, stepper.h head): the stepper keeps the
// particles in cell order for the run, by layer, row and column of cells,
// ties by position and id; so a pile listed in a shuffled order gives bitwise
// the particles, contact samples, episodes and ledger of the same pile listed
// in lattice order, at every step and for 1 and 2 threads, and the observer
// sees the particles in the order of its case (all of them on the steps it
// asks for).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "model/engine/cell_order.h"
#include "test_support.h"

namespace demv::testing {
namespace {

Particle sphere(double radius, double x, double y, double z) {
  Particle p;
  p.radius = radius;
  p.x = Vec3(x, y, z);
  return p;
}

TEST(CellOrder, SortsByLayerThenRowThenColumnTiesByPositionThenId) {
  // cells of edge 2 mm (the largest diameter) from the lowest particle (0, 0, 0)
  std::vector<Particle> ps = {
      sphere(1e-3, 0.0, 0.0, 2.5e-3),      // 0: cell (0, 0, 1)
      sphere(5e-4, 4.1e-3, 0.0, 0.0),      // 1: cell (2, 0, 0)
      sphere(1e-3, 0.0, 2.2e-3, 0.0),      // 2: cell (0, 1, 0)
      sphere(5e-4, 1.9e-3, 0.0, 0.0),      // 3: cell (0, 0, 0), x above 4's
      sphere(1e-3, 0.0, 0.0, 0.0),         // 4: cell (0, 0, 0)
      sphere(5e-4, 2.0e-3, 0.0, 0.0),      // 5: cell (1, 0, 0)
      sphere(5e-4, 1.0e-3, 0.0, 1.0e-3),   // 6: cell (0, 0, 0), z above 3's and 4's
      sphere(5e-4, 1.0e-3, 0.0, 1.0e-3),   // 7: 6's position, smaller id
  };
  for (std::size_t k = 0; k < ps.size(); ++k) ps[k].id = static_cast<int>(10 - k);
  const std::vector<std::uint32_t> expected = {4, 3, 7, 6, 5, 1, 2, 0};
  EXPECT_EQ(cell_order(ps), expected);
}

TEST(CellOrder, KeepsInputOrderWithoutSizeOrForOneParticle) {
  std::vector<Particle> ps = {sphere(0.0, 1.0, 0.0, 0.0), sphere(0.0, 0.0, 0.0, 0.0)};
  EXPECT_EQ(cell_order(ps), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(cell_order({sphere(1e-3, 0.0, 0.0, 0.0)}), (std::vector<std::uint32_t>{0}));
}

TEST(CellOrder, PermuteInPlaceFollowsTheCycles) {
  std::vector<int> v = {10, 11, 12, 13, 14, 15};
  permute_in_place(v, {2, 0, 1, 4, 3, 5});  // a 3-cycle, a swap and a fixed point
  EXPECT_EQ(v, (std::vector<int>{12, 10, 11, 14, 13, 15}));
  permute_in_place(v, {1, 2, 0, 4, 3, 5});  // the inverse
  EXPECT_EQ(v, (std::vector<int>{10, 11, 12, 13, 14, 15}));
}

/// 240 spheres of two materials on a jittered lattice, listed in lattice order
/// or shuffled, thrown at each other and at the floor of a box periodic in x and y.
std::string shuffled_pile(bool shuffle) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-5e-5, 5e-5), speed(-0.3, 0.3), rad(4e-4, 6e-4);
  std::vector<std::string> lines;
  const double a = 1.32e-3;
  for (int k = 0; k < 240; ++k) {
    const int ix = k % 8, iy = (k / 8) % 6, iz = k / 48;
    lines.push_back("  - {id: " + std::to_string(k + 1) + ", material: " + (k % 3 == 0 ? "steel" : "glass") +
                    ", radius: " + num(rad(rng)) + ", position: [" + num((ix + 0.5) * a + jitter(rng)) + ", " +
                    num((iy + 0.5) * a + jitter(rng)) + ", " + num(7.0e-4 + iz * a + jitter(rng)) + "], velocity: [" +
                    num(speed(rng)) + ", " + num(speed(rng)) + ", " + num(speed(rng) - 0.3) + "]}\n");
  }
  if (shuffle) std::shuffle(lines.begin(), lines.end(), rng);
  std::string y = "name: shuffled_pile\ntime: {dt: 5.0e-7, steps: 3000}\n"
                  "materials:\n  glass: {youngs_modulus: 5.0e7, poisson_ratio: 0.25, density: 2500}\n"
                  "  steel: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 7800}\n"
                  "contact: {normal: hertz, tangential: proposed, restitution: 0.7, friction: 0.4}\n"
                  "gravity: [0, 0, -9.81]\n"
                  "walls:\n  - {point: [0, 0, 0], normal: [0, 0, 1], material: steel}\n"
                  "domain: {lo: [0, 0, -0.001], hi: [0.01056, 0.00792, 0.05], periodic: [true, true, false]}\n"
                  "particles:\n";
  for (const std::string& l : lines) y += l;
  return y;
}

/// Keeps what the observer is shown; asks for the particles every `every` steps only.
class SparseObserver : public CapturingObserver {
 public:
  SparseObserver(Captured& c, long every) : CapturingObserver(c), every_(every) {}
  bool wants_particles(long step) const override { return step % every_ == 0; }

 private:
  long every_;
};

Captured run_in(const Case& c, int threads, long particles_every = 1) {
  Scene s = make_scene(c);
  s.threads = threads;
  Captured out;
  SparseObserver obs(out, particles_every);
  out.result = run_scene(s, c.contact.model, required_features(s, c.contact.model, true), obs);
  for (std::size_t k = 0; k < s.particles.size(); ++k)  // the scene is back in its case's order after the run
    EXPECT_EQ(s.particles[k].id, c.particles[k].id);
  return out;
}

TEST(MemoryOrder, AShuffledListGivesTheBitsOfTheOrderedOneAtEveryStep) {
  const Case shuffled = case_from(shuffled_pile(/*shuffle=*/true));
  const Case ordered = case_from(shuffled_pile(/*shuffle=*/false));
  const Captured base = run_in(ordered, 1);
  ASSERT_GT(base.result.episodes.size(), 100u);
  std::size_t ended = 0;
  for (const ContactEpisode& e : base.result.episodes) ended += e.end_time >= 0.0 ? 1 : 0;
  ASSERT_GT(ended, 20u);  // contacts form and break
  const std::size_t n = ordered.particles.size();
  std::vector<std::size_t> place(n + 1);  // by id (1..n): its place in the shuffled case
  for (std::size_t p = 0; p < n; ++p) place[static_cast<std::size_t>(shuffled.particles[p].id)] = p;
  ASSERT_NE(shuffled.particles.front().id, 1);  // the lists differ
  for (const int threads : {1, 2}) {
    const Captured run = run_in(shuffled, threads);
    ASSERT_EQ(run.particles.size(), base.particles.size());
    for (std::size_t k = 0; k < base.particles.size(); ++k) {
      ASSERT_EQ(run.particles[k].size(), n);
      for (std::size_t p = 0; p < n; ++p) {
        const Particle& a = base.particles[k][p];
        ASSERT_EQ(a.id, ordered.particles[p].id);  // the observer sees its case's order
        ASSERT_TRUE(same_bits(a, run.particles[k][place[static_cast<std::size_t>(a.id)]]))
            << threads << " threads, step " << k << ", particle " << a.id;
      }
      for (const ContactSample& q : base.contacts[k]) ASSERT_TRUE(q.j < 0 || q.i < q.j);  // i: the smaller id
      ASSERT_TRUE(same_contacts_and_ledger(base, run, k)) << threads << " threads, step " << k;
    }
    expect_same_episodes(base.result, run.result);
  }
}

TEST(MemoryOrder, ObserverGetsAllParticlesInItsCasesOrderOnTheStepsItAsksFor) {
  const Case c = case_from(shuffled_pile(/*shuffle=*/true), {"time.steps=40"});
  const Captured every = run_in(c, 1);
  const Captured sparse = run_in(c, 1, /*particles_every=*/10);
  ASSERT_EQ(sparse.particles.size(), every.particles.size());
  for (std::size_t k = 0; k < every.particles.size(); ++k) {
    if (k % 10 != 0) {
      EXPECT_TRUE(sparse.particles[k].empty()) << "step " << k;  // not asked for: not copied
      continue;
    }
    ASSERT_EQ(sparse.particles[k].size(), every.particles[k].size()) << "step " << k;
    for (std::size_t p = 0; p < every.particles[k].size(); ++p) {
      EXPECT_EQ(every.particles[k][p].id, c.particles[p].id);
      EXPECT_EQ(sparse.particles[k][p].id, every.particles[k][p].id);
      EXPECT_TRUE(same_bits(sparse.particles[k][p].x, every.particles[k][p].x)) << "step " << k;
    }
  }
}

}  // namespace
}  // namespace demv::testing
