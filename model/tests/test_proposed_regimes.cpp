// The proposed model's three regimes, each driven by a contact whose history is
// prepared by hand (MODEL.md §4), the booking of each in the ledger formulas,
// and the draft's pathological reversal with coulomb_check: total.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "model/kernel/slip_fraction.h"
#include "model/kernel/tangential_ledger.h"
#include "model/kernel/tangential_proposed.h"

namespace demv {
namespace {

constexpr double kKt = 1.0e5;   // N/m
constexpr double kDt = 1.0e-7;  // s
constexpr double kMu = 0.5;
constexpr double kGammaT = 0.02;  // N s/m

/// One contact's input with Eigen vectors (converted to the kernel's scalar lane by evaluate).
struct Input {
  Vec3 n = Vec3::UnitZ();
  Vec3 vt = Vec3::Zero();
  double gamma_t = kGammaT;
  double fn = 0.0;
};

Input input(const Vec3& vt, double fn) {
  Input in;
  in.vt = vt;
  in.fn = fn;
  return in;
}

/// The model's output with Eigen vectors.
struct Output {
  Vec3 force, f_start, f_elastic, f_viscous;
  double lambda = 1.0;
  SlipState state = SlipState::stick;
};

struct Step {
  Output out;
  Vec3 stored;
};

Step evaluate(const ProposedTangential& m, const Vec3& f_e, const Input& in) {
  std::array<double, 3> h{f_e.x(), f_e.y(), f_e.z()};
  TangentialInput<double> tin;
  tin.n = v3(in.n);
  tin.vt = v3(in.vt);
  tin.dt = kDt;
  tin.kt = kKt;
  tin.gamma_t = in.gamma_t;
  tin.fn = in.fn;
  tin.mu = kMu;
  History<double, 3> history(h);
  const TangentialOutput<double> o = m.evaluate(history, tin);
  Step s;
  s.out = {eigen(o.force), eigen(o.f_start), eigen(o.f_elastic), eigen(o.f_viscous), o.lambda, o.state};
  s.stored = Vec3(h[0], h[1], h[2]);
  return s;
}

double friction_increment(const Vec3& f_start, const Vec3& f_end, const Vec3& vt, double dt, double kt) {
  return demv::friction_increment(v3(f_start), v3(f_end), v3(vt), dt, kt);
}
double spring_energy(const Vec3& f, double kt) { return demv::spring_energy(v3(f), kt); }

TEST(ProposedRegimes, StickTakesTheWholeIncrementAndTheViscousForce) {
  const ProposedTangential m;
  const Vec3 fe(0.1, 0.05, 0.0);
  const Vec3 vt(0.2, -0.1, 0.0);
  const auto in = input(vt, 2.0);  // F_lim = 1
  const Step s = evaluate(m, fe, in);
  EXPECT_EQ(s.out.state, SlipState::stick);
  EXPECT_EQ(s.out.lambda, 1.0);
  const Vec3 expected = fe - kKt * kDt * vt;
  EXPECT_NEAR((s.out.f_elastic - expected).norm(), 0.0, 1e-16);
  EXPECT_NEAR((s.out.force - (expected - kGammaT * vt)).norm(), 0.0, 1e-16);
  EXPECT_NEAR((s.stored - expected).norm(), 0.0, 1e-16);
  // no slip: the friction booked is zero to round-off
  EXPECT_NEAR(friction_increment(s.out.f_start, s.out.f_elastic, vt, kDt, kKt), 0.0, 1e-22);
}

TEST(ProposedRegimes, SlipInsideTheStepStopsAtTheClosedFormFraction) {
  const ProposedTangential m;
  const Vec3 fe(0.6, 0.0, 0.0);
  const Vec3 vt(-30.0, -40.0, 0.0);  // dF = -kt vt dt = (0.3, 0.4, 0) * 2
  const auto in = input(vt * 2.0, 2.0);  // F_lim = 1: |F + dF| = |(1.2, 0.8)| > 1
  const Vec3 df = -kKt * kDt * in.vt;
  const double b = fe.dot(df) / df.squaredNorm();
  const double c = (fe.squaredNorm() - 1.0) / df.squaredNorm();
  const double lambda = -b + std::sqrt(b * b - c);
  const Step s = evaluate(m, fe, in);
  EXPECT_EQ(s.out.state, SlipState::slip_inside_step);
  EXPECT_NEAR(s.out.lambda, lambda, 1e-15);
  EXPECT_NEAR(s.out.f_elastic.norm(), 1.0, 1e-15);
  EXPECT_NEAR((s.out.f_elastic - (fe + lambda * df)).norm(), 0.0, 1e-15);
  // the viscous force acts on the stick fraction only
  EXPECT_NEAR((s.out.f_viscous - lambda * (-kGammaT * in.vt)).norm(), 0.0, 1e-16);
  // the slip displacement is (1 - lambda) v_t dt, booked at the mean force
  const double expected_friction = -0.5 * (fe + s.out.f_elastic).dot((1.0 - lambda) * in.vt * kDt);
  EXPECT_NEAR(friction_increment(s.out.f_start, s.out.f_elastic, in.vt, kDt, kKt), expected_friction, 1e-18);
  EXPECT_GT(expected_friction, 0.0);
}

TEST(ProposedRegimes, SlipFromTheStartUnloadsTheSpringAsFriction) {
  const ProposedTangential m;
  const Vec3 fe(0.0, 2.0, 0.0);  // above the limit: the normal force dropped
  const Vec3 vt = Vec3::Zero();   // no motion at all this step
  const auto in = input(vt, 2.0);  // F_lim = 1
  const Step s = evaluate(m, fe, in);
  // no increment: the trial equals the stored force, above the limit
  EXPECT_EQ(s.out.state, SlipState::slip_from_start);
  EXPECT_EQ(s.out.lambda, 0.0);
  EXPECT_NEAR((s.out.f_elastic - Vec3(0.0, 1.0, 0.0)).norm(), 0.0, 1e-16);
  // the spring's release is booked as friction, exactly
  const double release = spring_energy(fe, kKt) - spring_energy(s.out.f_elastic, kKt);
  EXPECT_DOUBLE_EQ(friction_increment(s.out.f_start, s.out.f_elastic, vt, kDt, kKt), release);
  EXPECT_GT(release, 0.0);
}

TEST(ProposedRegimes, SlipFromTheStartKeepsTheDirectionWhileMoving) {
  const ProposedTangential m;
  const Vec3 fe(1.5, 0.0, 0.0);
  const Vec3 vt(0.0, 1.0, 0.0);  // pushes the force sideways
  const Step s = evaluate(m, fe, input(vt, 2.0));
  EXPECT_EQ(s.out.state, SlipState::slip_from_start);
  EXPECT_NEAR((s.out.f_elastic - Vec3(1.0, 0.0, 0.0)).norm(), 0.0, 1e-16);
  EXPECT_EQ(s.out.f_viscous.norm(), 0.0);
}

TEST(ProposedRegimes, StoredForceIsRotatedIntoTheNewPlaneKeepingItsMagnitude) {
  const ProposedTangential m;
  Input in = input(Vec3::Zero(), 10.0);
  in.n = Vec3(0.0, std::sin(0.01), std::cos(0.01));
  const Vec3 fe(0.0, 0.8, 0.0);
  const Step s = evaluate(m, fe, in);
  EXPECT_NEAR(s.out.f_start.norm(), 0.8, 1e-15);
  EXPECT_NEAR(s.out.f_start.dot(in.n), 0.0, 1e-15);
}

TEST(ProposedRegimes, FrictionLimitIgnoresAttractiveNormalForce) {
  const ProposedTangential m;
  const Step s = evaluate(m, Vec3(0.2, 0, 0), input(Vec3(1e-3, 0, 0), -0.5));
  EXPECT_EQ(s.out.state, SlipState::slip_from_start);
  EXPECT_EQ(s.out.f_elastic.norm(), 0.0);
  EXPECT_EQ(s.out.force.norm(), 0.0);
}

// The draft's pathological case: a contact at the friction limit whose
// tangential motion reverses. The spring starts to unload, so the elastic check
// keeps it stuck; with the viscous term inside the check the reversed damping
// force pushes the trial over the limit on the other side, and the model jumps
// from stick to a slip many times the step's own displacement.
TEST(PathologicalReversal, TotalCheckSlipsSuddenlyAndElasticCheckSticks) {
  const double fn = 0.6;                 // F_lim = 0.3
  const double v = 1.5;                  // |v_t| before and after the reversal
  const double gamma = 0.5;              // gamma v = 0.75 > 2 F_lim
  const Vec3 fe(-0.3, 0.0, 0.0);         // at the limit, opposing the old motion +x
  Input in = input(Vec3(-v, 0.0, 0.0), fn);
  in.gamma_t = gamma;
  const double step_displacement = v * kDt;

  ProposedTangential elastic;
  const Step e = evaluate(elastic, fe, in);
  EXPECT_EQ(e.out.state, SlipState::stick);
  const Vec3 de = in.vt * kDt + (e.out.f_elastic - e.out.f_start) / kKt;  // slip displacement
  EXPECT_NEAR(de.norm(), 0.0, 1e-18);

  ProposedTangential total;
  total.check = CoulombCheck::total;
  const Step t = evaluate(total, fe, in);
  EXPECT_NE(t.out.state, SlipState::stick);
  const Vec3 dt_slip = in.vt * kDt + (t.out.f_elastic - t.out.f_start) / kKt;
  EXPECT_GT(dt_slip.norm(), 5.0 * step_displacement) << "slip " << dt_slip.norm() << " m in one step of "
                                                      << step_displacement << " m";
  EXPECT_NEAR(t.out.force.norm(), 0.3, 1e-15);  // the total force sits at the limit
}

}  // namespace
}  // namespace demv
