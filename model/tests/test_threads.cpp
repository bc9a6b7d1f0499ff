// Threads (engine/stepper.h): a pile of spheres of two materials, with walls,
// gravity, a periodic box, contacts that form and break, gives bitwise the
// same particles, contact samples, episodes and energy ledger at every step
// for 1, 2 and 3 threads, for every tangential model with history.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "test_support.h"

namespace demv::testing {
namespace {

/// 300 spheres (R 0.4-0.6 mm) on a jittered lattice, thrown at each other and at
/// the floor of a box periodic in x and y.
std::string pile(const std::string& tangential) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-5e-5, 5e-5), speed(-0.3, 0.3), rad(4e-4, 6e-4);
  std::string y = "name: pile\ntime: {dt: 5.0e-7, steps: 4000}\n"
                  "materials:\n  glass: {youngs_modulus: 5.0e7, poisson_ratio: 0.25, density: 2500}\n"
                  "  steel: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 7800}\n"
                  "contact: {normal: hertz, tangential: " + tangential + ", restitution: 0.7, friction: 0.4}\n"
                  "gravity: [0, 0, -9.81]\n"
                  "walls:\n  - {point: [0, 0, 0], normal: [0, 0, 1], material: steel}\n"
                  "domain: {lo: [0, 0, -0.001], hi: [0.0132, 0.0132, 0.05], periodic: [true, true, false]}\n"
                  "particles:\n";
  const double a = 1.32e-3;
  for (int k = 0; k < 300; ++k) {
    const int ix = k % 10, iy = (k / 10) % 10, iz = k / 100;
    y += "  - {id: " + std::to_string(k + 1) + ", material: " + (k % 3 == 0 ? "steel" : "glass") +
         ", radius: " + num(rad(rng)) + ", position: [" + num((ix + 0.5) * a + jitter(rng)) + ", " +
         num((iy + 0.5) * a + jitter(rng)) + ", " + num(7.0e-4 + iz * a + jitter(rng)) + "], velocity: [" +
         num(speed(rng)) + ", " + num(speed(rng)) + ", " + num(speed(rng) - 0.3) + "]}\n";
  }
  return y;
}

class ThreadsGiveTheSameBits : public ::testing::TestWithParam<const char*> {};

TEST_P(ThreadsGiveTheSameBits, AtEveryStep) {
  const Case c = case_from(pile(GetParam()));
  const Captured one = run_captured(c, 1);
  ASSERT_GT(one.result.episodes.size(), 100u);  // contacts form ...
  std::size_t ended = 0;
  for (const ContactEpisode& e : one.result.episodes) ended += e.end_time >= 0.0 ? 1 : 0;
  ASSERT_GT(ended, 20u);  // ... and break
  for (const int threads : {2, 3}) {
    const Captured many = run_captured(c, threads);
    ASSERT_EQ(many.particles.size(), one.particles.size());
    for (std::size_t k = 0; k < one.particles.size(); ++k) {
      for (std::size_t p = 0; p < one.particles[k].size(); ++p) {
        ASSERT_TRUE(same_bits(one.particles[k][p], many.particles[k][p]))
            << threads << " threads, step " << k << ", particle " << one.particles[k][p].id;
      }
      ASSERT_TRUE(same_contacts_and_ledger(one, many, k)) << threads << " threads, step " << k;
    }
    expect_same_episodes(one.result, many.result);
    EXPECT_EQ(many.result.performance.threads, threads);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ThreadsGiveTheSameBits,
                         ::testing::Values("proposed", "liggghts_history", "lammps_mindlin_rescale_force"));

}  // namespace
}  // namespace demv::testing
