// The sub-step solve of the proposed model (model/kernel/slip_fraction.h):
// the closed form, and that it stays defined for degenerate inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/kernel/slip_fraction.h"
#include "model/kernel/tangential_proposed.h"

namespace demv {
namespace {

/// The kernel's solve for one contact (the scalar lane) on Eigen vectors.
double slip_fraction(const Vec3& f, const Vec3& df, double f_lim) { return demv::slip_fraction(v3(f), v3(df), f_lim); }

TEST(SlipFraction, MatchesClosedFormAndReachesTheLimit) {
  const Vec3 f(0.3, -0.2, 0.0);
  const Vec3 df(0.5, 0.4, 0.0);
  const double f_lim = 0.7;
  const double b = f.dot(df) / df.squaredNorm();
  const double c = (f.squaredNorm() - f_lim * f_lim) / df.squaredNorm();
  const double expected = -b + std::sqrt(b * b - c);
  const double lambda = slip_fraction(f, df, f_lim);
  EXPECT_NEAR(lambda, expected, 1e-15);
  EXPECT_GT(lambda, 0.0);
  EXPECT_LT(lambda, 1.0);
  EXPECT_NEAR((f + lambda * df).norm(), f_lim, 1e-15);
}

TEST(SlipFraction, AntiParallelIncrementUsesTheStableBranch) {
  // b > 0 with |F| just below the limit: the cancelling form -b + sqrt(b^2 - c)
  // would lose the small root; -c / (b + sqrt(b^2 - c)) keeps it.
  const Vec3 f(1.0 - 1e-12, 0.0, 0.0);
  const Vec3 df(1.0e3, 0.0, 0.0);
  const double exact = (1.0 - f.x()) / df.x();  // 1 - f.x() is exact (Sterbenz)
  const double lambda = slip_fraction(f, df, 1.0);
  // the cancelling form loses ~4 digits here; the stable one keeps all
  EXPECT_NEAR(lambda / exact, 1.0, 1e-12);
}

TEST(SlipFraction, ZeroIncrementIsAllElastic) {
  EXPECT_EQ(slip_fraction(Vec3(0.1, 0, 0), Vec3::Zero(), 1.0), 1.0);
}

TEST(SlipFraction, ZeroFrictionLimitGivesAFiniteFraction) {
  const double lambda = slip_fraction(Vec3::Zero(), Vec3(1e-3, 0, 0), 0.0);
  EXPECT_TRUE(std::isfinite(lambda));
  EXPECT_EQ(lambda, 0.0);
}

TEST(SlipFraction, DiscriminantNegativeByRoundOffIsClamped) {
  // |F| = F_lim (to round-off) and dF perpendicular: b = 0, c = +tiny.
  const Vec3 f(1.0, 0.0, 0.0);
  const Vec3 df(0.0, 1e-9, 0.0);
  const double lambda = slip_fraction(f, df, std::nextafter(1.0, 0.0));
  EXPECT_TRUE(std::isfinite(lambda));
  EXPECT_GE(lambda, 0.0);
  EXPECT_LE(lambda, 1.0);
}

TEST(SlipFraction, ExactTangencyStaysInRange) {
  // The increment grazes the friction circle: the trial touches it once.
  const Vec3 f(0.0, -1.0, 0.0);
  const Vec3 df(2.0, 0.0, 0.0);
  const double lambda = slip_fraction(f, df, 1.0);
  EXPECT_TRUE(std::isfinite(lambda));
  EXPECT_GE(lambda, 0.0);
  EXPECT_LE(lambda, 1.0);
}

TEST(SlipFraction, HugeAndTinyMagnitudesStayFinite) {
  const double big = 1e150, tiny = 1e-150;
  EXPECT_TRUE(std::isfinite(slip_fraction(Vec3(tiny, 0, 0), Vec3(big, big, 0), 1.0)));
  EXPECT_TRUE(std::isfinite(slip_fraction(Vec3(0.5 * big, 0, 0), Vec3(big, 0, 0), big)));
  EXPECT_TRUE(std::isfinite(slip_fraction(Vec3(tiny, 0, 0), Vec3(tiny, tiny, 0), 2.0 * tiny)));
}

TEST(ProposedModel, DegenerateInputsNeverProduceNonFiniteForces) {
  const ProposedTangential model;
  std::array<double, 3> h{0.0, 0.0, 0.0};
  TangentialInput<double> in;
  in.n = v3(Vec3::UnitZ());
  in.dt = 1e-7;
  in.kt = 1e5;
  in.gamma_t = 0.01;
  in.mu = 0.3;
  // zero trial increment, zero friction limit (F_n <= 0), stored force along n
  for (const double fn : {0.0, -1.0, 1.0}) {
    for (const Vec3& vt : {Vec3(0, 0, 0), Vec3(1, 0, 0)}) {
      h = {0.0, 0.0, 1.0};  // exactly normal: no tangential direction to keep
      in.fn = fn;
      in.vt = v3(vt);
      History<double, 3> history(h);
      const TangentialOutput<double> out = model.evaluate(history, in);
      EXPECT_TRUE(eigen(out.force).allFinite()) << "fn=" << fn;
      EXPECT_TRUE(eigen(out.f_elastic).allFinite());
      EXPECT_TRUE(std::isfinite(out.lambda));
      EXPECT_LE(norm(out.f_elastic), 0.3 * std::max(fn, 0.0) + 1e-15);
    }
  }
}

}  // namespace
}  // namespace demv
