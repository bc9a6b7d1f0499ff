// replay_with_model.h — replay_with_model<T>: a reference run of tangential model T
// through the kernel (replayer.h); defined in replay_with_model_impl.h and instantiated
// once per model in the units CMakeLists.txt generates.
#pragma once

#include "../engine/replayer.h"
#include "replay.h"
#include "run_writer.h"
#include "steps_file.h"

namespace demv {

template <class T>
ReplayRun replay_with_model(Scene& scene, const T& model, ReferenceCode code, unsigned features, StepsReader& reader,
                            const StepsHeader& h, RunWriter& writer, long steps);

}  // namespace demv
