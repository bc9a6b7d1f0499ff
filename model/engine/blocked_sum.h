// blocked_sum.h — the ledger's sums over contacts and particles, the same bits
// for any number of threads, without a serial pass over every term.
//
//   total += x_1 + x_2 + ... + x_n      as the left fold (total + x_1) + x_2 + ...
//   for the first kSumBlock terms; the rest in blocks of kSumBlock, each block summed
//   from its first term, and the blocks' sums added to the total in order.
// The blocks are fixed by the terms' order, not by the threads, so any thread count
// gives the same bits; while n <= kSumBlock (every case of cases/, whose scenes hold a
// few contacts) it is exactly the left fold of one serial sum. Beyond, it differs from
// that fold by round-off (the sum is reassociated at the block boundaries).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace demv {

/// Terms a block holds (stepper.h head: also the grain of the threads' shares).
inline constexpr std::size_t kSumBlock = 1024;

/// totals[m] += the terms get(k)[m], k = 0 .. n-1, blocked as above; `threads` share the blocks.
/// get(k) returns a std::array<double, M>; `partials` is scratch (kept between calls by the caller).
template <std::size_t M, class Get>
void blocked_sum(std::array<double, M>& totals, std::size_t n, Get&& get, int threads,
                 std::vector<std::array<double, M>>& partials) {
  const std::size_t first = std::min(n, kSumBlock);
  const std::size_t blocks = n > kSumBlock ? (n - kSumBlock + kSumBlock - 1) / kSumBlock : 0;
  partials.resize(blocks);
  const auto block_sum = [&](std::size_t b) {
    const std::size_t k0 = kSumBlock + b * kSumBlock;
    const std::size_t k1 = std::min(n, k0 + kSumBlock);
    std::array<double, M> s = get(k0);
    for (std::size_t k = k0 + 1; k < k1; ++k) {
      const std::array<double, M> x = get(k);
      for (std::size_t m = 0; m < M; ++m) s[m] += x[m];
    }
    partials[b] = s;
  };
  const auto head = [&] {
    for (std::size_t k = 0; k < first; ++k) {
      const std::array<double, M> x = get(k);
      for (std::size_t m = 0; m < M; ++m) totals[m] += x[m];
    }
  };
  if (threads > 1 && blocks > 0) {
    const auto nb = static_cast<std::ptrdiff_t>(blocks);
#pragma omp parallel num_threads(threads)
    {
#pragma omp single nowait
      head();
#pragma omp for schedule(static)
      for (std::ptrdiff_t b = 0; b < nb; ++b) block_sum(static_cast<std::size_t>(b));
    }
  } else {
    head();
    for (std::size_t b = 0; b < blocks; ++b) block_sum(b);
  }
  for (std::size_t b = 0; b < blocks; ++b)
    for (std::size_t m = 0; m < M; ++m) totals[m] += partials[b][m];
}

}  // namespace demv
