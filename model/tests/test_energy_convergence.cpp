// The proposed model with the linear law, oblique binary impact: its energy
// ledger closes, and closes better as dt shrinks (MODEL.md §5), for every kappa.
//   with damping: lost_at_separation == 0 exactly (F_lim = mu max(F_n, 0) has
//                 drained the spring before the overlap closes);
//   max|residual| / E0 (and |lost_at_separation| / E0 at e = 1) falls by >= 1.8
//   per halving of dt from t_c/50 to t_c/400, and is below 2e-3 at t_c/200.
// At e = 1, lost_at_separation is the spring energy at the last contact step
// less the work of that step's force over the following half step (either sign,
// O(dt^2)): its magnitude is what must vanish.
#include <gtest/gtest.h>

#include <cmath>

#include "impact_cases.h"

namespace demv::testing {
namespace {

constexpr double kMinHalvingFactor = 1.8;
constexpr double kMaxResidualAtTcOver200 = 2e-3;
constexpr int kDivisions[] = {50, 100, 200, 400};

class ProposedEnergy : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(ProposedEnergy, LedgerClosesAndConverges) {
  const auto [kappa, e] = GetParam();
  ObliqueLinear setup;
  setup.kappa = kappa;
  setup.restitution = e;
  std::vector<double> residual, lost;
  for (int n : kDivisions) {
    const Captured run = run_captured(case_from(setup.yaml(setup.contact_time() / n)));
    ASSERT_EQ(run.result.episodes.size(), 1u);
    ASSERT_GT(run.result.episodes.front().end_time, 0.0);
    residual.push_back(run.max_abs_residual() / run.e0());
    lost.push_back(std::fabs(run.ledger.back().lost_at_separation) / run.e0());
    if (e < 1.0) {
      EXPECT_EQ(run.ledger.back().lost_at_separation, 0.0) << "t_c/" << n;
    }
    // the friction limit really is reached: the test exercises slip, not just stick
    double friction = run.ledger.back().diss_friction;
    EXPECT_GT(friction, 0.0);
  }
  const auto fr = halving_factors(residual);
  std::printf("[kappa=%.4f e=%.1f] max|res|/E0 at t_c/{50,100,200,400}: %.3e %.3e %.3e %.3e; orders %.2f %.2f %.2f\n",
              kappa, e, residual[0], residual[1], residual[2], residual[3], std::log2(fr[0]), std::log2(fr[1]),
              std::log2(fr[2]));
  for (std::size_t k = 0; k < fr.size(); ++k)
    EXPECT_GE(fr[k], kMinHalvingFactor) << "residual from t_c/" << kDivisions[k] << " to t_c/" << kDivisions[k + 1];
  EXPECT_LT(residual[2], kMaxResidualAtTcOver200);
  if (e == 1.0) {
    const auto fl = halving_factors(lost);
    std::printf("[kappa=%.4f e=1.0] |lost_at_separation|/E0: %.3e %.3e %.3e %.3e; orders %.2f %.2f %.2f\n", kappa,
                lost[0], lost[1], lost[2], lost[3], std::log2(fl[0]), std::log2(fl[1]), std::log2(fl[2]));
    for (std::size_t k = 0; k < fl.size(); ++k) {
      EXPECT_GT(lost[k], 0.0);
      EXPECT_GE(fl[k], kMinHalvingFactor) << "lost from t_c/" << kDivisions[k] << " to t_c/" << kDivisions[k + 1];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Kappas, ProposedEnergy,
                         ::testing::Combine(::testing::Values(0.2, 2.0 / 7.0, 0.5, 1.0, 2.0),
                                            ::testing::Values(0.9, 1.0)));

// pe_tangential is the spring's energy |F_e|^2 / (2 k_t) at every step.
TEST(ProposedEnergy, TangentialPotentialIsTheSpringEnergy) {
  ObliqueLinear setup;
  const double dt = setup.contact_time() / 100;
  const Captured run = run_captured(case_from(setup.yaml(dt)));
  const double kt = setup.kappa * setup.kn;
  std::size_t checked = 0;
  for (std::size_t s = 0; s < run.ledger.size(); ++s) {
    double expected = 0.0;
    for (const ContactSample& c : run.contacts[s]) expected += c.fe.squaredNorm() / (2.0 * kt);
    EXPECT_NEAR(run.ledger[s].pe_tangential, expected, 1e-15 * run.e0()) << "step " << s;
    checked += run.contacts[s].empty() ? 0 : 1;
  }
  EXPECT_GT(checked, 50u);
}

}  // namespace
}  // namespace demv::testing

namespace demv::testing {
namespace {

// Gravity and a wall: a sphere dropped on a plane, bouncing; the ledger books
// pe_grav = -m g . x and still closes at second order.
TEST(GravityDrop, LedgerClosesWithGravityAndAWall) {
  std::vector<double> residual;
  for (const int n : {100, 200, 400}) {
    const double kn = 1.0e4, r = 1.0e-3;
    const double m = oracle::sphere_mass(r, kGlass.density);
    const double t_c = std::numbers::pi * std::sqrt(m / kn);
    const double dt = t_c / n;
    const std::string yaml = "name: drop\ntime: {dt: " + num(dt) + ", duration: 4.0e-2}\ngravity: [0, 0, -9.81]\n" +
                             "materials:\n" + material_yaml(kGlass) +
                             "contact: {normal: hooke, kn: 1.0e4, tangential: proposed, restitution: 0.8, "
                             "friction: 0.4}\nparticles:\n  - {id: 1, material: glass, radius: 1.0e-3, position: "
                             "[0, 0, 1.02e-3], velocity: [0.05, 0, -0.1], angular_velocity: [0, 30, 0]}\n"
                             "walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}\n";
    const Captured run = run_captured(case_from(yaml));
    ASSERT_GE(run.result.episodes.size(), 2u) << "the sphere should bounce more than once";
    EXPECT_NE(run.ledger.back().pe_grav, run.ledger.front().pe_grav);
    residual.push_back(run.max_abs_residual() / std::fabs(run.e0() - run.ledger.front().pe_grav));
  }
  std::printf("[gravity drop] max|res|/KE0 at t_c/{100,200,400}: %.3e %.3e %.3e\n", residual[0], residual[1],
              residual[2]);
  EXPECT_GE(residual[0] / residual[1], 1.8);
  EXPECT_GE(residual[1] / residual[2], 1.8);
}

}  // namespace
}  // namespace demv::testing
