// tangential_slot.h — what every tangential model receives and returns.
//
// A tangential model is a small value type (HOOMD-blue's evaluator pattern):
// its parameters, its static description (model_info.h: name, history layout, arms,
// friction limit, which codes offer it, the case fields it reads, whether it closes
// the energy ledger) and one evaluation, written once as a template over the lane type:
//   template <class L> TangentialOutput<L> evaluate(History<L, history_size>&, const TangentialInput<L>&) const;
//   TangentialStiffness<L> stiffness(...) const;   // its own k_t and gamma_t (tangential_stiffness.h)
// It owns nothing but its parameters; the engine owns the history.
//
// Every model reports the elastic force it carries into the step (`f_start`:
// after its own frame rotation and stiffness change, before the increment) and
// the one it leaves (`f_elastic`), so that one ledger (tangential_ledger.h)
// books every model with the same definitions.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <type_traits>

#include "contact_frame.h"
#include "inline.h"
#include "lanes.h"
#include "vec3.h"

namespace demv {

enum class SlipState { stick, slip_inside_step, slip_from_start };

inline constexpr std::string_view slip_state_name(SlipState s) {
  switch (s) {
    case SlipState::stick: return "stick";
    case SlipState::slip_inside_step: return "slip_inside_step";
    case SlipState::slip_from_start: return "slip_from_start";
  }
  return "stick";
}

/// The state of a lane: SlipState for one contact, its code (0, 1, 2) in a lane of doubles for many.
template <class L>
using StateLanes = std::conditional_t<is_scalar_lane<L>, SlipState, L>;

/// stick where !slip; slip_inside_step where slip and `inside`; else slip_from_start.
template <class L>
DEMV_INLINE StateLanes<L> slip_state(const Mask<L>& slip, const Mask<L>& inside) {
  if constexpr (is_scalar_lane<L>) {
    return slip ? (inside ? SlipState::slip_inside_step : SlipState::slip_from_start) : SlipState::stick;
  } else {
    return select(slip, select(inside, L(1.0), L(2.0)), L(0.0));
  }
}
template <class L>
DEMV_INLINE StateLanes<L> stick_state() {
  if constexpr (is_scalar_lane<L>) return SlipState::stick;
  else return L(0.0);
}
/// The state of lane k.
template <class L>
DEMV_INLINE SlipState state_of(const StateLanes<L>& s, std::size_t k) {
  if constexpr (is_scalar_lane<L>) {
    (void)k;
    return s;
  } else {
    return static_cast<SlipState>(static_cast<int>(s[k]));
  }
}

template <class L = double>
struct TangentialInput {
  V3<L> n{};   // current unit normal
  V3<L> vt{};  // tangential relative velocity at the contact point
  double dt = 0.0;
  L kt{};          // current tangential stiffness
  L a{};           // current contact radius sqrt(R* delta)
  L gamma_t{};     // tangential damping coefficient
  L fn{};          // total (applied) normal force
  L mu{};          // friction coefficient
  bool update_history = true;  // false during set-up (no displacement increment is booked)
};

template <class L = double>
struct TangentialOutput {
  V3<L> force{};      // total tangential force on i (j gets -force)
  V3<L> f_start{};    // elastic force carried into the step
  V3<L> f_elastic{};  // elastic force at the step's end
  V3<L> f_viscous{};  // viscous part of `force`
  L lambda = L(1.0);  // elastic fraction of the step / weight of the viscous force
  StateLanes<L> state = stick_state<L>();
};

/// A contact's history as its model sees it: for one contact, the engine's own
/// storage; for lanes, a register per value, gathered before the evaluation and
/// stored back for the lanes in use after it.
template <class L, std::size_t N>
struct History {
  std::array<L, N> v;  // the host fills every value
  DEMV_INLINE L get(std::size_t k) const { return v[k]; }
  DEMV_INLINE void set(std::size_t k, const L& x) { v[k] = x; }
  DEMV_INLINE V3<L> vec(std::size_t k) const { return {v[k], v[k + 1], v[k + 2]}; }
  DEMV_INLINE void set_vec(std::size_t k, const V3<L>& x) {
    v[k] = x.x;
    v[k + 1] = x.y;
    v[k + 2] = x.z;
  }
};
template <std::size_t N>
struct History<double, N> {
  std::span<double, N> v;
  History(std::span<double, N> s) : v(s) {}  // NOLINT: a span is the history of one contact
  DEMV_INLINE double get(std::size_t k) const { return v[k]; }
  DEMV_INLINE void set(std::size_t k, double x) { v[k] = x; }
  DEMV_INLINE V3<double> vec(std::size_t k) const { return {v[k], v[k + 1], v[k + 2]}; }
  DEMV_INLINE void set_vec(std::size_t k, const V3<double>& x) {
    v[k] = x.x;
    v[k + 1] = x.y;
    v[k + 2] = x.z;
  }
};

/// Rotate a tangential vector into the plane normal to n, keeping its magnitude
/// (MODEL.md §4 step 1). A vector exactly along n has no tangential direction
/// left and is dropped.
template <class L>
DEMV_INLINE V3<L> rotate_into_plane(const V3<L>& v, const V3<L>& n) {
  const L mag2 = squared_norm(v);
  const V3<L> p = v - dot(v, n) * n;
  const L pmag2 = squared_norm(p);
  const Mask<L> dropped = (mag2 == 0.0) || (pmag2 == 0.0);
  return select(dropped, zero3<L>(), V3<L>(p * lane_sqrt(L(mag2 / pmag2))));
}

/// Scale v to magnitude `limit` (>= 0); a zero vector or limit gives zero.
template <class L>
DEMV_INLINE V3<L> scale_to_magnitude(const V3<L>& v, const L& limit) {
  const L mag = norm(v);
  const Mask<L> zero = (mag == 0.0) || !(limit > 0.0);
  return select(zero, zero3<L>(), V3<L>(v * L(limit / mag)));
}

}  // namespace demv
