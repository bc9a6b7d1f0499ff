// run_with_model.h — picks the Stepper<T, F> instantiation for a feature set at run time.
#pragma once

#include <stdexcept>
#include <utility>

#include "run_scene.h"
#include "stepper.h"

namespace demv {

template <class T, unsigned F>
bool run_if(unsigned features, Scene& scene, const T& model, StepObserver& observer, RunResult& result) {
  if constexpr (feature_set_needed<T>(F)) {
    if (features == F) {
      result = Stepper<T, F>(scene, model).run(observer);
      return true;
    }
  }
  return false;
}

template <class T, unsigned... Fs>
RunResult dispatch_features(Scene& scene, const T& model, unsigned features, StepObserver& observer,
                            std::integer_sequence<unsigned, Fs...>) {
  RunResult result;
  const bool found = (run_if<T, Fs>(features, scene, model, observer, result) || ...);
  if (!found) throw std::logic_error("no stepper instantiation for this feature set");
  return result;
}

template <class T>
RunResult run_with_model(Scene& scene, const T& model, unsigned features, StepObserver& observer) {
  return dispatch_features(scene, model, features, observer, std::make_integer_sequence<unsigned, kAllFeatures + 1>{});
}

}  // namespace demv

/// Explicit instantiation of run_with_model<T>; use inside namespace demv.
#define DEMV_INSTANTIATE_MODEL(T) template RunResult run_with_model<T>(Scene&, const T&, unsigned, StepObserver&);
