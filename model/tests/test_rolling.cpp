// The rolling slot (model/kernel/rolling_resistance.h, MODEL.md §9.1): each law
// against its formula, evaluated by hand on chosen vectors, and a run: a sphere
// rolling on a plane with cdt stops where MODEL.md §9.3 says, and without a
// rolling model the rolling columns stay exactly 0.
#include <gtest/gtest.h>

#include <cmath>

#include "model/kernel/rolling_resistance.h"
#include "test_support.h"

namespace demv::testing {
namespace {

RollingInput<double> input() {
  RollingInput<double> in;
  in.n = V3<double>{0.0, 0.0, 1.0};
  in.wr = V3<double>{3.0, -4.0, 12.0};  // |w_r| = 13; its rolling part (3, -4, 0)
  in.r_eff = 0.5e-3;
  in.f_elastic = 2.0;
  in.f_normal = 2.5;
  in.kt = 1.0e5;
  in.dt = 1.0e-6;
  return in;
}

TEST(RollingCdt, ConstantMagnitudeAgainstTheRotationLessItsNormalPart) {
  const RollingInput<double> in = input();
  const double mu_r = 0.1;
  const RollingOutput<double> out = cdt_torque(in, mu_r);
  const double scale = mu_r * in.f_elastic * in.r_eff / 13.0;  // mu_r F_e R* / |w_r|
  EXPECT_DOUBLE_EQ(out.torque.x, 3.0 * scale);
  EXPECT_DOUBLE_EQ(out.torque.y, -4.0 * scale);
  EXPECT_EQ(out.torque.z, 0.0);  // the torsion part is removed
  EXPECT_EQ(out.kr, 0.0);
}

TEST(RollingCdt, NoRotationNoTorque) {
  RollingInput<double> in = input();
  in.wr = V3<double>{0.0, 0.0, 0.0};
  const RollingOutput<double> out = cdt_torque(in, 0.1);
  EXPECT_EQ(out.torque.x, 0.0);
  EXPECT_EQ(out.torque.y, 0.0);
  EXPECT_EQ(out.torque.z, 0.0);
}

TEST(RollingEpsd2, SpringIncrementBelowTheLimit) {
  const RollingInput<double> in = input();
  V3<double> history{1.0e-9, 0.0, 0.0};
  const RollingOutput<double> out = epsd2_torque(history, in, /*mu_r=*/0.1);
  const double kr = in.kt * in.r_eff * in.r_eff;  // 0.025 N m
  EXPECT_DOUBLE_EQ(out.kr, kr);
  // M = M_prev + k_r dt w_t, w_t = (3, -4, 0): |M| = 1.3e-7 < mu_r |F_n| R* = 1.25e-4
  EXPECT_DOUBLE_EQ(out.torque.x, 1.0e-9 + 3.0 * (in.dt * kr));
  EXPECT_DOUBLE_EQ(out.torque.y, -4.0 * (in.dt * kr));
  EXPECT_EQ(out.torque.z, 0.0);
  EXPECT_EQ(history.x, out.torque.x);  // the history advances
  EXPECT_EQ(history.y, out.torque.y);
}

TEST(RollingEpsd2, ScaledToTheLimitWithTheAppliedNormalForce) {
  RollingInput<double> in = input();
  in.f_normal = -2.5;  // |F_n|: the limit takes the magnitude
  V3<double> history{0.0, 0.0, 0.0};
  const double mu_r = 1.0e-5;  // limit mu_r |F_n| R* = 1.25e-8 below the trial 1.25e-7
  const RollingOutput<double> out = epsd2_torque(history, in, mu_r);
  EXPECT_NEAR(norm(out.torque), mu_r * 2.5 * in.r_eff, 1e-22);
  EXPECT_NEAR(out.torque.x / out.torque.y, -0.75, 1e-15);  // along w_t
}

TEST(RollingEpsd2, SetUpLeavesTheHistory) {
  RollingInput<double> in = input();
  in.update_history = false;
  V3<double> history{1.0e-9, 2.0e-9, 0.0};
  const RollingOutput<double> out = epsd2_torque(history, in, 0.1);
  EXPECT_EQ(history.x, 1.0e-9);
  EXPECT_EQ(history.y, 2.0e-9);
  EXPECT_GT(out.torque.x, 1.0e-9);
}

TEST(RollingNone, NoTorque) {
  V3<double> history{1.0, 1.0, 1.0};
  const RollingOutput<double> out = rolling_torque(RollingParameters{}, history, input());
  EXPECT_EQ(norm(out.torque), 0.0);
  EXPECT_EQ(history.x, 1.0);
}

TEST(RollingWall, RelativeRotationOfLiggghtsSurfaceModel) {
  const V3<double> w{0.0, 10.0, 0.0};
  const V3<double> wr = wall_rolling_rotation(w, 1.0e-3, 2.0e-6, 1.0e-3 - 2.0e-6);
  EXPECT_DOUBLE_EQ(wr.y, (1.0e-3 - 1.0e-6) * 10.0 * (1.0 / (1.0e-3 - 2.0e-6)));
}

/// One sphere rolling on a plane (cases/rolling_sphere_cdt_hooke.yaml's setting).
std::string rolling_case(const std::string& rolling) {
  return std::string(R"(name: rolling
time: {dt: 5.0e-6, steps: 14000}
gravity: [0, 0, -9.81]
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact: {normal: hooke, kn: 1.0e3, tangential: proposed, restitution: 0.5, friction: 0.3)") + rolling + R"(}
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 0.0009998972699202277], velocity: [0.02, 0, 0], angular_velocity: [0, 20.001027353567782, 0]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
)";
}

TEST(RollingRun, CdtStopsTheSphereWhereTheClosedFormSays) {
  const Captured run = run_captured(case_from(rolling_case(", rolling: cdt, rolling_friction: 0.05")));
  const double mass = 2500.0 * 4.0 / 3.0 * M_PI * 1e-9;
  const double delta = mass * 9.81 / 1.0e3;
  const double arm = 1.0e-3 - 0.5 * delta;
  const double inertia = 0.4 * mass * 1e-6;
  const double v0 = 0.02;
  // s = v0^2 (I + m a^2) / (2 a mu_r F_e R), F_e = k_n delta = m g (MODEL.md §9.3)
  const double s = v0 * v0 * (inertia + mass * arm * arm) / (2.0 * arm * 0.05 * (1.0e3 * delta) * 1.0e-3);
  double farthest = 0.0;
  for (const auto& step : run.particles) farthest = std::max(farthest, step[0].x.x());
  EXPECT_NEAR(farthest / s, 1.0, 1e-5);  // neglected: the tangential spring's nm extension
  const EnergyLedger& last = run.ledger.back();
  const double ke0 = 0.5 * mass * v0 * v0 + 0.5 * inertia * std::pow(v0 / arm, 2);
  EXPECT_NEAR(last.diss_rolling / ke0, 1.0, 1e-5);
  EXPECT_EQ(last.pe_rolling, 0.0);  // cdt stores nothing
}

TEST(RollingRun, WithoutARollingModelTheColumnsAreZero) {
  const Captured run = run_captured(case_from(rolling_case("")));
  for (const EnergyLedger& l : run.ledger) {
    EXPECT_EQ(l.diss_rolling, 0.0);
    EXPECT_EQ(l.pe_rolling, 0.0);
  }
}

TEST(RollingRun, TwoThreadsGiveTheBitsOfOne) {
  const Case c = case_from(kTwoSphereCase, {"contact.rolling=epsd2", "contact.rolling_friction=0.2",
                                            "particles.0.angular_velocity=[0, 100, 0]", "time.steps=3000"});
  const Captured one = run_captured(c, 1);
  const Captured two = run_captured(c, 2);
  ASSERT_EQ(one.particles.size(), two.particles.size());
  for (std::size_t k = 0; k < one.particles.size(); ++k)
    for (std::size_t p = 0; p < one.particles[k].size(); ++p)
      EXPECT_TRUE(same_bits(one.particles[k][p], two.particles[k][p])) << "step " << k;
  EXPECT_TRUE(same_bits(one.ledger.back().diss_rolling, two.ledger.back().diss_rolling));
  EXPECT_GT(one.ledger.back().pe_rolling + one.ledger.back().diss_rolling, 0.0);  // the slot acted
}

}  // namespace
}  // namespace demv::testing
