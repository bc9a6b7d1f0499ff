// features.h — what a scene uses, as compile-time flags of the stepper.
//
// One stepper instantiation per (tangential model, feature set); a scene runs
// the one that matches it, so what it does not use is compiled out: the energy
// ledger, rotation, walls, gravity, periodic boundaries; the tangential history is the tangential
// model's own (`NoTangential` has none).
#pragma once

namespace demv {

enum Feature : unsigned {
  kLedger = 1u << 0,
  kRotation = 1u << 1,
  kWalls = 1u << 2,
  kGravity = 1u << 3,
  kPeriodic = 1u << 4,  // nearest-image differences and wrapping (domain.h)
};

inline constexpr unsigned kFeatureCount = 5;
inline constexpr unsigned kAllFeatures = (1u << kFeatureCount) - 1u;

constexpr bool has(unsigned features, Feature f) { return (features & f) != 0u; }

/// Feature sets a scene can need with tangential model T: a tangential force
/// always turns the particles (required_features), so only a model without
/// history (`none`) has sets without rotation; the others are not instantiated.
template <class T>
constexpr bool feature_set_needed(unsigned f) {
  return T::history_size == 0 || has(f, kRotation);
}

}  // namespace demv
