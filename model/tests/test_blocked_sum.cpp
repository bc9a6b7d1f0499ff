// The ledger's sums (blocked_sum.h): blocked_sum is the left fold of its terms while they
// fit one block, and the blocks' sums added in order beyond; SparseBlockedSum, given only the
// non-zero terms in order (one at a time or in runs), gives blocked_sum's bits, signed zeros included.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "model/engine/blocked_sum.h"

namespace demv {
namespace {

using T3 = std::array<double, 3>;

bool same_bits(const T3& a, const T3& b) { return std::memcmp(a.data(), b.data(), sizeof a) == 0; }

/// A term that is often a signed zero, else a value of any scale and sign.
double term(std::mt19937_64& rng) {
  switch (rng() % 5) {
    case 0:
      return -0.0;
    case 1:
      return 0.0;
    default:
      return std::uniform_real_distribution<double>(-1.0, 1.0)(rng) *
             std::pow(10.0, static_cast<int>(rng() % 20) - 10);
  }
}

TEST(BlockedSum, OneBlockIsTheLeftFold) {
  std::vector<T3> x(kSumBlock);
  std::mt19937_64 rng(3);
  for (T3& t : x)
    for (double& v : t) v = term(rng);
  T3 fold = {1.0, -0.0, 0.0};
  T3 blocked = fold;
  for (const T3& t : x)
    for (std::size_t m = 0; m < 3; ++m) fold[m] += t[m];
  std::vector<T3> partials;
  blocked_sum(blocked, x.size(), [&](std::size_t k) { return x[k]; }, 1, partials);
  EXPECT_TRUE(same_bits(fold, blocked));
}

TEST(BlockedSum, BeyondOneBlockTheBlocksAddInOrder) {
  const std::size_t n = 3 * kSumBlock + 17;
  std::vector<T3> x(n);
  std::mt19937_64 rng(4);
  for (T3& t : x)
    for (double& v : t) v = term(rng);
  T3 expected = {0.25, 0.0, -0.0};
  for (std::size_t k = 0; k < kSumBlock; ++k)
    for (std::size_t m = 0; m < 3; ++m) expected[m] += x[k][m];
  for (std::size_t k0 = kSumBlock; k0 < n; k0 += kSumBlock) {
    T3 s = x[k0];
    for (std::size_t k = k0 + 1; k < std::min(n, k0 + kSumBlock); ++k)
      for (std::size_t m = 0; m < 3; ++m) s[m] += x[k][m];
    for (std::size_t m = 0; m < 3; ++m) expected[m] += s[m];
  }
  for (int threads : {1, 2}) {
    T3 blocked = {0.25, 0.0, -0.0};
    std::vector<T3> partials;
    blocked_sum(blocked, n, [&](std::size_t k) { return x[k]; }, threads, partials);
    EXPECT_TRUE(same_bits(expected, blocked)) << threads << " threads";
  }
}

TEST(SparseBlockedSum, GivesTheBitsOfBlockedSumWithZerosForTheTermsNotGiven) {
  std::mt19937_64 rng(5);
  int compared = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    // sizes within the head, at and across block boundaries; from no term given to all of them
    const std::size_t n = trial < 8 ? std::array<std::size_t, 8>{0, 1, kSumBlock - 1, kSumBlock, kSumBlock + 1,
                                                               2 * kSumBlock, 2 * kSumBlock + 1, 5 * kSumBlock}[trial]
                                    : rng() % (5 * kSumBlock);
    const double p = trial % 10 == 0 ? 0.0 : trial % 10 == 1 ? 1.0 : std::uniform_real_distribution<double>(0, 1)(rng);
    std::vector<T3> x(n);
    std::vector<bool> given(n);
    for (std::size_t k = 0; k < n; ++k) {
      given[k] = std::uniform_real_distribution<double>(0, 1)(rng) < p;
      for (double& v : x[k]) v = term(rng);
    }
    const T3 start = {trial % 3 == 0 ? -0.0 : 0.0, 0.5, -0.0};
    T3 blocked = start;
    std::vector<T3> partials;
    blocked_sum(blocked, n, [&](std::size_t k) { return given[k] ? x[k] : T3{}; }, 1, partials);
    SparseBlockedSum<3> sparse;
    sparse.begin(start);
    for (std::size_t k = 0; k < n; ++k)
      if (given[k]) sparse.add(k, x[k]);
    const T3 total = sparse.finish(n);
    ASSERT_TRUE(same_bits(blocked, total)) << "n " << n << ", p " << p << ", trial " << trial;
    // the same terms in runs of 1 to 100 (add_run), as the stepper gives a batch's
    std::vector<std::uint32_t> ks;
    for (std::size_t k = 0; k < n; ++k)
      if (given[k]) ks.push_back(static_cast<std::uint32_t>(k));
    SparseBlockedSum<3> runs;
    runs.begin(start);
    for (std::size_t t0 = 0; t0 < ks.size();) {
      const std::size_t count = std::min<std::size_t>(ks.size() - t0, 1 + rng() % 100);
      runs.add_run(count, ks.data() + t0, [&](std::size_t t) { return x[ks[t0 + t]]; });
      t0 += count;
    }
    ASSERT_TRUE(same_bits(blocked, runs.finish(n))) << "runs: n " << n << ", p " << p << ", trial " << trial;
    ++compared;
  }
  EXPECT_EQ(compared, 3000);
}

TEST(SparseBlockedSum, RefusesATermBeyondN) {
  SparseBlockedSum<3> sparse;
  sparse.begin(T3{});
  sparse.add(2 * kSumBlock, T3{1.0, 2.0, 3.0});
  EXPECT_THROW(sparse.finish(kSumBlock), std::logic_error);
}

}  // namespace
}  // namespace demv
