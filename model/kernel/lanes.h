// lanes.h — the lane layer: a law is written once, for one contact and for a
// vector register of contacts.
//
// Every law of the kernel is a template over its lane type L:
//   L = double   one contact (the scalar path: the replay, the LIGGGHTS plugin, the tests);
//   L = Lanes    kLaneWidth contacts at once (std::experimental::simd; the stepper).
// Each operation is one IEEE 754 operation per lane: + - * / and sqrt are correctly rounded,
// fabs and comparisons exact, so a lane computes the bits the scalar computes, given the same
// order of operations and no fused multiply-add (the build passes -ffp-contract=off).
// Branches become masks:
//   select(m, a, b)      m ? a : b, per lane
//   std_max(a, b)        std::max(a, b) = (a < b) ? b : a   (equal or NaN operands: a)
//   std_min(a, b)        std::min(a, b) = (b < a) ? b : a
//   clamp(v, lo, hi)     std::clamp(v, lo, hi) = v < lo ? lo : (hi < v ? hi : v)
// (not the vector min/max instructions, whose answers for NaN and signed zeros differ).
// A lane the host does not use (a partial last group) computes garbage that is never stored.
//
// The width is the build's (CMake option DEMV_SIMD: portable = the x86-64 baseline, 2 lanes of
// SSE2; avx2, 4; avx512, 8; native, what -march=native gives); the tests also run fixed widths
// (FixedLanes<W>) whatever the build's, so the equality of lanes and scalar is checked for each.
#pragma once

#include <cmath>
#include <cstddef>
#include <experimental/simd>
#include <type_traits>

#include "inline.h"

namespace demv {

namespace stdx = std::experimental;

/// The stepper's lane type: the widest register of the build's instruction set.
using Lanes = stdx::native_simd<double>;
/// A register of W lanes whatever the build's instruction set (the tests' widths).
template <int W>
using FixedLanes = stdx::fixed_size_simd<double, W>;

inline constexpr std::size_t kLaneWidth = Lanes::size();

/// The mask type of a lane type: bool for the scalar, a simd mask for lanes.
template <class L>
using Mask = decltype(std::declval<L>() < std::declval<L>());

template <class L>
inline constexpr bool is_scalar_lane = std::is_same_v<L, double>;

// ---- the scalar lane --------------------------------------------------------

DEMV_INLINE double select(bool m, double a, double b) { return m ? a : b; }
DEMV_INLINE double std_max(double a, double b) { return (a < b) ? b : a; }
DEMV_INLINE double std_min(double a, double b) { return (b < a) ? b : a; }
DEMV_INLINE bool any(bool m) { return m; }
DEMV_INLINE bool all(bool m) { return m; }
DEMV_INLINE bool finite(double v) { return std::isfinite(v); }

// ---- simd lanes ---------------------------------------------------------------

template <class A>
DEMV_INLINE stdx::simd<double, A> select(const stdx::simd_mask<double, A>& m, const stdx::simd<double, A>& a,
                                         stdx::simd<double, A> b) {
  stdx::where(m, b) = a;
  return b;
}
template <class A>
DEMV_INLINE stdx::simd<double, A> select(const stdx::simd_mask<double, A>& m, double a, const stdx::simd<double, A>& b) {
  return select(m, stdx::simd<double, A>(a), b);
}
template <class A>
DEMV_INLINE stdx::simd<double, A> select(const stdx::simd_mask<double, A>& m, const stdx::simd<double, A>& a, double b) {
  return select(m, a, stdx::simd<double, A>(b));
}
template <class A>
DEMV_INLINE stdx::simd<double, A> select(const stdx::simd_mask<double, A>& m, double a, double b) {
  return select(m, stdx::simd<double, A>(a), stdx::simd<double, A>(b));
}
template <class A>
DEMV_INLINE stdx::simd<double, A> std_max(const stdx::simd<double, A>& a, const stdx::simd<double, A>& b) {
  return select(a < b, b, a);
}
template <class A>
DEMV_INLINE stdx::simd<double, A> std_min(const stdx::simd<double, A>& a, const stdx::simd<double, A>& b) {
  return select(b < a, b, a);
}
template <class A>
DEMV_INLINE bool any(const stdx::simd_mask<double, A>& m) {
  return stdx::any_of(m);
}
template <class A>
DEMV_INLINE bool all(const stdx::simd_mask<double, A>& m) {
  return stdx::all_of(m);
}
template <class A>
DEMV_INLINE stdx::simd_mask<double, A> finite(const stdx::simd<double, A>& v) {
  return stdx::isfinite(v);
}

// ---- both -------------------------------------------------------------------

template <class L>
DEMV_INLINE L lane_sqrt(const L& v) {
  using std::sqrt;
  using stdx::sqrt;
  return sqrt(v);
}
template <class L>
DEMV_INLINE L lane_fabs(const L& v) {
  using std::fabs;
  using stdx::fabs;
  return fabs(v);
}
template <class L>
DEMV_INLINE L nearbyint_lanes(const L& v) {
  using std::nearbyint;
  using stdx::nearbyint;
  return nearbyint(v);
}
/// std::max(a, b) with a scalar second operand (std::max(x, 0.0) and the like).
template <class L>
DEMV_INLINE L std_max(const L& a, double b) requires(!is_scalar_lane<L>) {
  return std_max(a, L(b));
}
template <class L>
DEMV_INLINE L clamp(const L& v, double lo, double hi) {
  return select(v < lo, L(lo), select(hi < v, L(hi), v));
}

/// Lane k of a lane value (k = 0 for the scalar).
template <class L>
DEMV_INLINE double lane(const L& v, std::size_t k) {
  if constexpr (is_scalar_lane<L>) {
    (void)k;
    return v;
  } else {
    return v[k];
  }
}
template <class L>
inline constexpr std::size_t width_of = [] {
  if constexpr (is_scalar_lane<L>) return std::size_t{1};
  else return L::size();
}();

}  // namespace demv
