#include "run_scene.h"

#include <stdexcept>

#include "model_registry.h"

namespace demv {

unsigned required_features(const Scene& scene, const ModelChoice& model, bool ledger) {
  unsigned f = 0;
  if (ledger) f |= kLedger;
  bool spin = model_info(model.tangential).tangential_force() || scene.rolling.on();  // a rolling torque turns them
  for (const Particle& p : scene.particles) spin = spin || !p.w.isZero(0.0);
  if (spin) f |= kRotation;
  if (!scene.walls.empty()) f |= kWalls;
  if (!scene.gravity.isZero(0.0)) f |= kGravity;
  if (scene.domain.any_periodic()) f |= kPeriodic;
  return f;
}

RunResult run_scene(Scene& scene, const ModelChoice& model, unsigned features, StepObserver& observer) {
  RunResult result;
  const bool found = with_model(model.tangential, [&]<class T>() {
    result = run_with_model(scene, model_for<T>(model), features, observer);
  });
  if (!found) throw std::logic_error("run_scene: no tangential model of index " + std::to_string(model.tangential));
  return result;
}

}  // namespace demv
