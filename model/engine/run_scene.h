// run_scene.h — runs a scene with the stepper instantiation that fits it.
#pragma once

#include "features.h"
#include "observer.h"
#include "scene.h"
#include "tangential_models.h"

namespace demv {

/// Features a scene needs: rotation when it has a tangential model or spin,
/// walls and gravity when present, the ledger when asked for.
unsigned required_features(const Scene& scene, const ModelChoice& model, bool ledger);

RunResult run_scene(Scene& scene, const ModelChoice& model, unsigned features, StepObserver& observer);

/// One instantiation set per tangential model, each in its own translation unit.
template <class T>
RunResult run_with_model(Scene& scene, const T& model, unsigned features, StepObserver& observer);

}  // namespace demv
