// Linear spring-dashpot normal impact (MODEL.md §7):
//   t_c = pi / sqrt(k_n/m* - (gamma_n / (2 m*))^2), restitution exactly e,
// with gamma_n = -2 beta sqrt(m* k_n), at dt = t_c / 100.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "impact_cases.h"
#include "oracle_formulas.h"

namespace demv::testing {
namespace {

class LinearImpact : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(LinearImpact, RestitutionAndContactTime) {
  const auto [e, wall] = GetParam();
  const double kn = 1.0e5, v0 = 1.0, r = 1.0e-3;
  const double m = oracle::sphere_mass(r, kGlass.density);
  const double m_eff = wall ? m : 0.5 * m;
  const double gamma = -2.0 * oracle::damping_ratio(e) * std::sqrt(m_eff * kn);
  const double t_c = std::numbers::pi / std::sqrt(kn / m_eff - std::pow(gamma / (2.0 * m_eff), 2));
  const double dt = t_c / 100.0;
  const std::string contact = "normal: hooke, kn: " + num(kn) + ", tangential: none, restitution: " + num(e);
  const Case c = case_from(head_on_case(contact, kGlass, kGlass, r, r, v0, dt, 160, 0.3 * v0 * dt, wall));
  const Captured run = run_captured(c);
  ASSERT_EQ(run.result.episodes.size(), 1u);
  const ContactEpisode& ep = run.result.episodes.front();
  ASSERT_GT(ep.end_time, 0.0);
  const auto& last = run.particles.back();
  const double v_after = wall ? last[0].v.z() : last[1].v.x() - last[0].v.x();
  const double restitution = v_after / v0;
  const double duration = ep.end_time - ep.start_time;
  std::printf("[e=%.2f %s] restitution %.6f (error %+.2e), t_c rel err %+.2e\n", e, wall ? "wall" : "binary",
              restitution, restitution - e, duration / t_c - 1.0);
  RecordProperty("restitution_error", std::to_string(restitution - e));
  RecordProperty("contact_time_error", std::to_string(duration / t_c - 1.0));
  EXPECT_NEAR(restitution, e, 1e-3);
  EXPECT_NEAR(duration / t_c, 1.0, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Restitutions, LinearImpact,
                         ::testing::Combine(::testing::Values(0.9, 1.0), ::testing::Bool()));

// Strong damping: the damping force sees the half-step velocity, an O(dt)
// error in gamma dt / m*; the restitution error must shrink with dt.
TEST(LinearImpactStrongDamping, RestitutionErrorFallsWithDt) {
  for (const double e : {0.3, 0.7}) {
    const double kn = 1.0e5, v0 = 1.0, r = 1.0e-3;
    const double m_eff = 0.5 * oracle::sphere_mass(r, kGlass.density);
    const double gamma = -2.0 * oracle::damping_ratio(e) * std::sqrt(m_eff * kn);
    const double t_c = std::numbers::pi / std::sqrt(kn / m_eff - std::pow(gamma / (2.0 * m_eff), 2));
    std::vector<double> err;
    for (const int n : {100, 200, 400, 800}) {
      const double dt = t_c / n;
      const std::string contact = "normal: hooke, kn: " + num(kn) + ", tangential: none, restitution: " + num(e);
      const Captured run = run_captured(
          case_from(head_on_case(contact, kGlass, kGlass, r, r, v0, dt, static_cast<long>(1.6 * n), 0.3 * v0 * dt, false)));
      const auto& last = run.particles.back();
      err.push_back(std::fabs((last[1].v.x() - last[0].v.x()) / v0 - e));
    }
    std::printf("[e=%.1f] |restitution error| at t_c/{100,200,400,800}: %.2e %.2e %.2e %.2e\n", e, err[0], err[1],
                err[2], err[3]);
    for (std::size_t k = 1; k < err.size(); ++k) EXPECT_LT(err[k], 0.6 * err[k - 1]) << "e=" << e;
    EXPECT_LT(err.back(), 1e-3);
  }
}

}  // namespace
}  // namespace demv::testing
