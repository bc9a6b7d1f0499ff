// Hertz normal impact against the analytical solution (MODEL.md §7):
//   delta_max = (15 m* v0^2 / (16 E* sqrt(R*)))^(2/5)
//   F_max     = 4/3 E* sqrt(R*) delta_max^(3/2)
//   t_c       = 2.868 (m*^2 / (R* E*^2 v0))^(1/5)
// elastic (e = 1), no tangential force, dt = t_c / 200 and finer.
#include <gtest/gtest.h>

#include <cmath>

#include "impact_cases.h"
#include "oracle_formulas.h"

namespace demv::testing {
namespace {

constexpr double kTolerance = 0.005;  // 0.5 % of the analytical value
constexpr double kHertzContactTimeFactor = 2.868;

struct HertzSetup {
  const char* label;
  MaterialSpec a, b;
  double ra, rb;
  bool wall;
};

class HertzImpact : public ::testing::TestWithParam<std::tuple<HertzSetup, int>> {};

TEST_P(HertzImpact, MatchesTheAnalyticalSolution) {
  const auto& [setup, steps_per_contact] = GetParam();
  const double v0 = 1.0;
  const Material ma{setup.a.youngs_modulus, setup.a.poisson_ratio, setup.a.density};
  const Material mb{setup.b.youngs_modulus, setup.b.poisson_ratio, setup.b.density};
  // the wall is a sphere of infinite radius and mass with its own material (MODEL.md §1)
  const double e_eff = oracle::contact_modulus(ma.youngs_modulus, ma.poisson_ratio, mb.youngs_modulus, mb.poisson_ratio);
  const double m1 = oracle::sphere_mass(setup.ra, ma.density);
  const double r_eff = setup.wall ? setup.ra : oracle::reduced(setup.ra, setup.rb);
  const double m_eff = setup.wall ? m1 : oracle::reduced(m1, oracle::sphere_mass(setup.rb, mb.density));
  const double delta_max = std::pow(15.0 * m_eff * v0 * v0 / (16.0 * e_eff * std::sqrt(r_eff)), 0.4);
  const double f_max = 4.0 / 3.0 * e_eff * std::sqrt(r_eff) * std::pow(delta_max, 1.5);
  const double t_c = kHertzContactTimeFactor * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * v0), 0.2);

  const double dt = t_c / steps_per_contact;
  const double gap = 0.3 * v0 * dt;
  const long steps = static_cast<long>(1.5 * steps_per_contact) + 2;
  const Case c = case_from(head_on_case("normal: hertz, tangential: none, restitution: 1.0", setup.a,
                                        setup.b, setup.ra, setup.rb, v0, dt, steps, gap, setup.wall));
  const Captured run = run_captured(c);
  ASSERT_EQ(run.result.episodes.size(), 1u);
  const ContactEpisode& e = run.result.episodes.front();
  ASSERT_GT(e.end_time, 0.0) << "the contact did not end";
  const double duration = e.end_time - e.start_time;
  RecordProperty("contact_time_error", std::to_string(duration / t_c - 1.0));
  RecordProperty("max_overlap_error", std::to_string(e.max_overlap / delta_max - 1.0));
  RecordProperty("max_force_error", std::to_string(e.max_normal_force / f_max - 1.0));
  std::printf("[%s dt=t_c/%d] t_c %.4e rel err %+.2e, delta_max rel err %+.2e, F_max rel err %+.2e\n", setup.label,
              steps_per_contact, t_c, duration / t_c - 1.0, e.max_overlap / delta_max - 1.0,
              e.max_normal_force / f_max - 1.0);
  EXPECT_NEAR(duration / t_c, 1.0, kTolerance);
  EXPECT_NEAR(e.max_overlap / delta_max, 1.0, kTolerance);
  EXPECT_NEAR(e.max_normal_force / f_max, 1.0, kTolerance);
}

INSTANTIATE_TEST_SUITE_P(
    Materials, HertzImpact,
    ::testing::Combine(::testing::Values(HertzSetup{"glass-glass", kGlass, kGlass, 1.0e-3, 1.0e-3, false},
                                         HertzSetup{"steel-glass", kSteel, kGlass, 2.0e-3, 0.5e-3, false},
                                         HertzSetup{"glass-on-steel-wall", kGlass, kSteel, 1.0e-3, 0.0, true}),
                       ::testing::Values(200, 400)),
    [](const auto& param_info) {
      std::string s = std::string(std::get<0>(param_info.param).label) + "_tc_over_" + std::to_string(std::get<1>(param_info.param));
      for (char& ch : s)
        if (ch == '-') ch = '_';
      return s;
    });

}  // namespace
}  // namespace demv::testing
