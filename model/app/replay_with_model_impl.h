// replay_with_model_impl.h — the replay of one tangential model over every feature set
// a replayed scene can need; instantiated once per model (DEMV_INSTANTIATE_REPLAY,
// in the units CMakeLists.txt generates from model/kernel/tangential_models.txt).
#pragma once

#include <stdexcept>
#include <utility>

#include "../engine/features.h"
#include "../engine/replayer.h"
#include "replay_with_model.h"

namespace demv {

template <class T, unsigned F>
ReplayRun replay_with_features(Scene& scene, const T& model, ReferenceCode code, StepsReader& reader, const StepsHeader& h,
                      RunWriter& writer, long steps) {
  Replayer<T, F> replayer(scene, model, code);
  StepStream stream(reader, h);
  ReplayStep s;
  long k = 0;
  for (; stream.next(k, s); ++k) {
    if (k > steps) reader.fail("more steps than the case's " + std::to_string(steps));
    replayer.step(k, s, writer);
  }
  if (k != steps + 1) reader.fail("the steps end at " + std::to_string(k - 1) + ", the case has " + std::to_string(steps));
  ReplayRun out;
  out.result = replayer.result();
  out.checks = replayer.checks();
  return out;
}

template <class T, unsigned F>
bool replay_if_features(unsigned features, Scene& scene, const T& model, ReferenceCode code, StepsReader& reader,
               const StepsHeader& h, RunWriter& writer, long steps, ReplayRun& out) {
  if constexpr (feature_set_needed<T>(F)) {
    if (features == F) {
      out = replay_with_features<T, F>(scene, model, code, reader, h, writer, steps);
      return true;
    }
  }
  return false;
}

template <class T, unsigned... Fs>
ReplayRun replay_dispatch(Scene& scene, const T& model, ReferenceCode code, unsigned features, StepsReader& reader,
                   const StepsHeader& h, RunWriter& writer, long steps, std::integer_sequence<unsigned, Fs...>) {
  ReplayRun out;
  const bool found = (replay_if_features<T, Fs>(features, scene, model, code, reader, h, writer, steps, out) || ...);
  if (!found) throw std::logic_error("no replay instantiation for this feature set");
  return out;
}

template <class T>
ReplayRun replay_with_model(Scene& scene, const T& model, ReferenceCode code, unsigned features, StepsReader& reader,
                       const StepsHeader& h, RunWriter& writer, long steps) {
  // a replayed case has no domain (replay_case refuses one): no periodic instantiations
  return replay_dispatch(scene, model, code, features, reader, h, writer, steps,
                  std::make_integer_sequence<unsigned, kPeriodic>{});
}

}  // namespace demv

/// Explicit instantiation of replay_with_model<T>; use inside namespace demv.
#define DEMV_INSTANTIATE_REPLAY(T)                                                                             \
  template ReplayRun replay_with_model<T>(Scene&, const T&, ReferenceCode, unsigned, StepsReader&, const StepsHeader&, \
                                          RunWriter&, long);
