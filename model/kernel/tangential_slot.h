// tangential_slot.h — what every tangential model receives and returns.
//
// A tangential model is a small value type (HOOMD-blue's evaluator pattern):
//   static constexpr std::size_t history_size;   // doubles of per-contact history
//   static constexpr ArmConvention arms;         // contact radii convention
//   static constexpr std::string_view name;
//   TangentialStiffness stiffness(const NormalSlot&, const NormalResult&, const TangentialParameters&) const;
//                                                // its own k_t and gamma_t (tangential_stiffness.h)
//   TangentialOutput evaluate(std::span<double, history_size>, const TangentialInput&) const;
// It owns nothing but its parameters; the engine owns the history.
//
// Every model reports the elastic force it carries into the step (`f_start`:
// after its own frame rotation and stiffness change, before the increment) and
// the one it leaves (`f_elastic`), so that one ledger (tangential_ledger.h)
// books every model with the same definitions.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "contact_frame.h"
#include "inline.h"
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

struct TangentialInput {
  Vec3 n = Vec3::Zero();   // current unit normal
  Vec3 vt = Vec3::Zero();  // tangential relative velocity at the contact point
  double dt = 0.0;
  double kt = 0.0;         // current tangential stiffness
  double a = 0.0;          // current contact radius sqrt(R* delta) (hertz; 0 for hooke)
  double gamma_t = 0.0;    // tangential damping coefficient
  double fn = 0.0;         // total (applied) normal force
  double mu = 0.0;         // friction coefficient
  bool update_history = true;  // false during set-up (no displacement increment is booked)
};

struct TangentialOutput {
  Vec3 force = Vec3::Zero();      // total tangential force on i (j gets -force)
  Vec3 f_start = Vec3::Zero();    // elastic force carried into the step
  Vec3 f_elastic = Vec3::Zero();  // elastic force at the step's end
  Vec3 f_viscous = Vec3::Zero();  // viscous part of `force`
  double lambda = 1.0;            // elastic fraction of the step / weight of the viscous force
  SlipState state = SlipState::stick;
};

/// History vectors are stored as three consecutive doubles.
inline Vec3 load_vec(std::span<const double> h) { return Vec3(h[0], h[1], h[2]); }
inline void store_vec(std::span<double> h, const Vec3& v) {
  h[0] = v.x();
  h[1] = v.y();
  h[2] = v.z();
}

/// Rotate a tangential vector into the plane normal to n, keeping its magnitude
/// (MODEL.md §4 step 1). A vector exactly along n has no tangential direction
/// left and is dropped.
DEMV_INLINE Vec3 rotate_into_plane(const Vec3& v, const Vec3& n) {
  const double mag2 = v.squaredNorm();
  if (mag2 == 0.0) return Vec3::Zero();
  const Vec3 p = v - v.dot(n) * n;
  const double pmag2 = p.squaredNorm();
  if (pmag2 == 0.0) return Vec3::Zero();
  return p * std::sqrt(mag2 / pmag2);
}

/// Scale v to magnitude `limit` (>= 0); a zero vector or limit gives zero.
inline Vec3 scale_to_magnitude(const Vec3& v, double limit) {
  const double mag = v.norm();
  if (mag == 0.0 || !(limit > 0.0)) return Vec3::Zero();
  return v * (limit / mag);
}

}  // namespace demv
