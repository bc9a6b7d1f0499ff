// domain: a collision across a periodic face equals the same collision inside
// the box; a particle leaving a bounded axis stops the run naming it and the
// step; boxes the nearest-image rule cannot serve are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model/case/case_error.h"
#include "test_support.h"

namespace demv::testing {
namespace {

std::string two_spheres(double x1, double x2, const std::string& domain) {
  return "name: periodic\ntime: {dt: 1.0e-8, steps: 1500}\n"
         "materials:\n  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}\n"
         "contact: {normal: hertz, tangential: proposed, restitution: 0.9, friction: 0.3}\n"
         "particles:\n"
         "  - {id: 1, material: glass, radius: 1.0e-3, position: [" + num(x1) + ", 0, -7.0e-4], velocity: [0.5, 0, 0]}\n"
         "  - {id: 2, material: glass, radius: 1.0e-3, position: [" + num(x2) + ", 0, 7.0e-4], velocity: [-0.5, 0, 0]}\n" +
         domain;
}

TEST(Domain, CollisionAcrossAPeriodicFaceEqualsTheOneInside) {
  const std::string box = "domain: {lo: [0, -0.01, -0.01], hi: [0.02, 0.01, 0.01], periodic: [true, false, false]}\n";
  // inside: centres at 0.01 -+ 7.081e-4; across the face x = 0 = 0.02: at 0.02 - 7.081e-4 and 7.081e-4
  const Captured inside = run_captured(case_from(two_spheres(0.01 - 7.081e-4, 0.01 + 7.081e-4, box)));
  const Captured across = run_captured(case_from(two_spheres(0.02 - 7.081e-4, 7.081e-4, box)));
  ASSERT_EQ(inside.result.episodes.size(), 1u);
  ASSERT_EQ(across.result.episodes.size(), 1u);
  const auto& a = inside.particles.back();
  const auto& b = across.particles.back();
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_NEAR(a[p].v.x(), b[p].v.x(), 1e-12);
    EXPECT_NEAR(a[p].v.z(), b[p].v.z(), 1e-12);
    EXPECT_NEAR(a[p].w.y(), b[p].w.y(), 1e-12 * std::fabs(a[p].w.y()) + 1e-9);
    EXPECT_GE(b[p].x.x(), 0.0);  // wrapped into [lo, hi)
    EXPECT_LT(b[p].x.x(), 0.02);
  }
  EXPECT_NEAR(inside.ledger.back().total(), across.ledger.back().total(), 1e-12 * inside.e0());
  EXPECT_NEAR(inside.result.episodes[0].end_time, across.result.episodes[0].end_time, 1e-14);
}

TEST(Domain, AParticleLeavingThroughAPeriodicFaceReentersThroughTheOther) {
  const std::string box = "domain: {lo: [0, -0.01, -0.01], hi: [0.02, 0.01, 0.01], periodic: [true, false, false]}\n";
  // particle 1 starts 1e-6 m below the upper face and moves +x at 0.5 m/s for 1.5e-5 s
  const Captured run = run_captured(case_from(two_spheres(0.02 - 1.0e-6, 0.01, box)));
  const double x_end = run.particles.back()[0].x.x();
  EXPECT_NEAR(x_end, 0.5 * 1.5e-5 - 1.0e-6, 1e-15);
  EXPECT_EQ(run.result.episodes.size(), 0u);
}

TEST(Domain, LeavingABoundedAxisIsAnErrorNamingParticleAndStep) {
  const std::string box = "domain: {lo: [-0.0025, -0.01, -0.01], hi: [0.0025, 0.01, 0.01]}\n";
  const Case c = case_from(two_spheres(-2.49e-3, 2.49e-3, box), {"particles.0.velocity=[-1, 0, 0]",
                                                                "particles.1.velocity=[1, 0, 0]"});
  try {
    run_captured(c);
    FAIL() << "a particle left the domain silently";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("particle 1 left the domain through its lower x face at step"), std::string::npos) << m;
  }
}

TEST(Domain, BoxesTheNearestImageCannotServeAreRefused) {
  auto refused = [](const std::string& text, const std::string& what) {
    try {
      parse_case(text, "cases/box.yaml");
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << what;
  };
  refused(two_spheres(-7.1e-4, 7.1e-4, "domain: {lo: [-0.002, -1, -1], hi: [0.002, 1, 1], periodic: [true, false, false]}\n"),
          "must exceed twice the contact reach");
  refused(two_spheres(-7.1e-4, 7.1e-4, "gravity: [-9.81, 0, 0]\ndomain: {lo: [-1, -1, -1], hi: [1, 1, 1], periodic: [true, false, false]}\n"),
          "gravity along the periodic axis x");
  refused(two_spheres(-7.1e-4, 7.1e-4, "domain: {lo: [0, -1, -1], hi: [1, 1, 1]}\n"), "starts outside the domain along x");
  refused(two_spheres(-7.1e-4, 7.1e-4, "domain: {lo: [1, -1, -1], hi: [-1, 1, 1]}\n"), "must exceed domain.lo along x");
}

}  // namespace
}  // namespace demv::testing
