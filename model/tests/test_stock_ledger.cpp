// The ledger of a stock model (`liggghts_history`, linear law) on the oblique
// impact of test_energy_convergence, with the same definitions: its residual
// converges too, while its lost_at_separation stays finite as dt shrinks when
// damping is on (its friction limit uses |F_n|, and the normal force is
// attractive as the contact opens, so the spring still holds energy then).
#include <gtest/gtest.h>

#include <cmath>

#include "impact_cases.h"

namespace demv::testing {
namespace {

constexpr double kMinHalvingFactor = 1.8;
constexpr int kDivisions[] = {50, 100, 200, 400};
constexpr int kFineDivisions[] = {400, 800, 1600};

class StockLedger : public ::testing::TestWithParam<double> {};

TEST_P(StockLedger, LiggghtsHistoryLosesSpringEnergyAtSeparation) {
  const double kappa = GetParam();
  ObliqueLinear setup;
  setup.kappa = kappa;
  setup.tangential = "liggghts_history";
  std::vector<double> residual, lost;
  for (int n : kDivisions) {
    const Captured run = run_captured(case_from(setup.yaml(setup.contact_time() / n)));
    ASSERT_EQ(run.result.episodes.size(), 1u);
    residual.push_back(run.max_abs_residual() / run.e0());
  }
  for (int n : kFineDivisions) {
    const Captured run = run_captured(case_from(setup.yaml(setup.contact_time() / n)));
    lost.push_back(run.ledger.back().lost_at_separation / run.e0());
  }
  const auto fr = halving_factors(residual);
  std::printf("[liggghts_history kappa=%.4f] max|res|/E0: %.3e %.3e %.3e %.3e (orders %.2f %.2f %.2f); "
              "lost_at_separation/E0 at t_c/{400,800,1600}: %.3e %.3e %.3e\n",
              kappa, residual[0], residual[1], residual[2], residual[3], std::log2(fr[0]), std::log2(fr[1]),
              std::log2(fr[2]), lost[0], lost[1], lost[2]);
  for (std::size_t k = 0; k < fr.size(); ++k)
    EXPECT_GE(fr[k], kMinHalvingFactor) << "residual from t_c/" << kDivisions[k] << " to t_c/" << kDivisions[k + 1];
  for (double l : lost) EXPECT_GT(l, 0.0);
  // not vanishing: a loss that vanished at first order or faster would fall by
  // >= 4 over two halvings; this one keeps more than a quarter of itself
  EXPECT_GT(lost.back(), 0.25 * lost.front());
  RecordProperty("lost_over_E0_tc_over_1600", std::to_string(lost.back()));
}

INSTANTIATE_TEST_SUITE_P(Kappas, StockLedger, ::testing::Values(0.2, 2.0 / 7.0, 0.5, 1.0, 2.0));

}  // namespace
}  // namespace demv::testing
