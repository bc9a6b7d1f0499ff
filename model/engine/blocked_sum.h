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
//
// SparseBlockedSum is the same sum when only some of the n terms are given (the others
// +0.0), in increasing order, by one thread: the one-thread stepper's pass terms, given
// as its contacts are evaluated, without storing them and passing over every candidate
// after. Its bits are blocked_sum's (test_blocked_sum.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "../kernel/inline.h"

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

/// blocked_sum's sum of the terms x_k, k = 0 .. n-1, of which only some are given, in increasing k, the
/// others being +0.0: the same bits as blocked_sum with get(k) = 0 for the others, without a pass over them.
/// (Adding +0.0 changes only a -0.0 into +0.0, and adding it again changes nothing, so a run of zeros
/// counts as one; a block that starts with a zero starts from +0.0.) One thread: the host's order.
template <std::size_t M>
class SparseBlockedSum {
 public:
  using Terms = std::array<double, M>;

  /// A new sum into `totals` (its head's terms go straight into them).
  void begin(const Terms& totals) {
    totals_ = totals;
    partials_.clear();
    unit_ = 0;
    next_ = 0;
    fresh_ = false;
  }
  /// Term k (greater than the last one given).
  void add(std::size_t k, const Terms& x) {
    const std::size_t u = unit_of(k);
    if (u != unit_) enter(u);
    Terms& s = current();
    if (fresh_) {
      if (next_ < k) {
        s = Terms{};  // the block's first term is a zero: it starts from +0.0
      } else {
        s = x;
        fresh_ = false;
        next_ = k + 1;
        return;
      }
      fresh_ = false;
    } else if (next_ < k) {
      add_zero(s);
    }
    for (std::size_t m = 0; m < M; ++m) s[m] += x[m];
    next_ = k + 1;
  }
  /// Terms ks[0], ..., ks[count - 1] (increasing, greater than the last one given), get(t) the
  /// terms of ks[t]: add() for each, with the running sum of a unit held in registers.
  template <class Get>
  DEMV_INLINE void add_run(std::size_t count, const std::uint32_t* ks, Get&& get) {
    std::size_t t = 0;
    while (t < count) {
      if (unit_of(ks[t]) != unit_ || fresh_) {  // a new unit, or a block's first term: add() opens it
        add(ks[t], get(t));
        ++t;
        continue;
      }
      Terms s = current();
      std::size_t next = next_;
      const std::size_t end = (unit_ + 1) * kSumBlock;
      for (; t < count && ks[t] < end; ++t) {
        if (next < ks[t]) add_zero(s);
        const Terms x = get(t);
        for (std::size_t m = 0; m < M; ++m) s[m] += x[m];
        next = ks[t] + 1;
      }
      current() = s;
      next_ = next;
    }
  }
  /// The totals of all n terms (the terms not given are zeros).
  const Terms& finish(std::size_t n) {
    const std::size_t units = n == 0 ? 0 : unit_of(n - 1) + 1;
    if (units > 0) {
      if (unit_ + 1 > units) throw std::logic_error("SparseBlockedSum: a term beyond n");
      close(n);
      while (partials_.size() + 1 < units) partials_.push_back(Terms{});
    }
    for (const Terms& p : partials_)
      for (std::size_t m = 0; m < M; ++m) totals_[m] += p[m];
    return totals_;
  }

 private:
  /// Unit 0 is the head [0, kSumBlock), unit u > 0 the block [u kSumBlock, (u + 1) kSumBlock).
  static std::size_t unit_of(std::size_t k) { return k / kSumBlock; }
  Terms& current() { return unit_ == 0 ? totals_ : partials_.back(); }
  static void add_zero(Terms& s) {
    for (std::size_t m = 0; m < M; ++m) s[m] += 0.0;
  }
  /// The current unit's zeros up to its end (or to n), then the units before u as zeros, then u opened.
  void close(std::size_t n) {
    const std::size_t end = std::min(n, (unit_ + 1) * kSumBlock);
    if (next_ < end) {
      if (fresh_) {
        current() = Terms{};
        fresh_ = false;
      } else {
        add_zero(current());
      }
      next_ = end;
    }
  }
  void enter(std::size_t u) {
    close(std::numeric_limits<std::size_t>::max());
    while (partials_.size() + 1 < u) partials_.push_back(Terms{});
    partials_.push_back(Terms{});
    unit_ = u;
    next_ = u * kSumBlock;
    fresh_ = true;
  }

  Terms totals_{};
  std::vector<Terms> partials_;  // the blocks' sums, unit u at u - 1
  std::size_t unit_ = 0;
  std::size_t next_ = 0;  // the next k of the current unit not yet taken
  bool fresh_ = false;    // the current block has no term yet
};

}  // namespace demv
