// run_case.h — one case, one model: build the scene, run it, write its outputs.
#pragma once

#include <filesystem>

#include "../case/case.h"
#include "../engine/observer.h"
#include "run_writer.h"

namespace demv {

struct CaseRun {
  RunResult result;
  EnergySummary energy;
  double wall_seconds = 0.0;
};

/// threads: OpenMP threads of the stepper (>= 1); the results do not depend on it.
/// The case's particle list is emptied once the scene holds the particles (at
/// 100,000 particles it is the largest part of the case; nothing after reads it).
CaseRun run_case(Case& c, const std::filesystem::path& out_dir, int threads = 1);

}  // namespace demv
