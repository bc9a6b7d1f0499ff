// replay.h — `demv replay`: a reference code's run, converted into the native
// output files by the kernel itself (engine/replayer.h).
//
// The steps file (written by reference/run_reference.py from the code's dumps):
//   demv-steps 2
//   code liggghts|lammps
//   particles N
//   walls W
//   history H                                  (history values per contact; version 1 has no such
//                                                 line and H = 3)
//   step K                                     (K = 0, 1, ..., every step in order)
//   a x y z vx vy vz wx wy wz fx fy fz tx ty tz  (N lines, the case's particle order)
//   w fx fy fz h1 .. hH                          (W * N lines, wall-major: the wall's force on
//                                                 the atom and, LIGGGHTS, the wall contact's history)
//   c I J h1 .. hH                               (each listed pair, 0-based indices; LIGGGHTS: the
//                                                 history of (I, J) in the model's layout, 0 for LAMMPS)
//   end
// Numbers are read exactly (17 significant digits round-trip).
#pragma once

#include <filesystem>
#include <string>

#include "../case/case.h"
#include "../engine/replayer.h"
#include "run_writer.h"

namespace demv {

struct ReplayRun {
  RunResult result;
  EnergySummary energy;
  ReplayChecks checks;
};

/// Largest force-balance residual and normal-force mismatch a replay accepts:
/// beyond them the recovered contacts (or the parameter mapping) are wrong.
/// LAMMPS leaves its history unrotated while |h . n| k_t <= 1e-10 F_lim
/// (kLammpsFrameEpsilon), so its tangential force may have a normal part of up to
/// 1e-10 mu |F_n|: for LAMMPS the normal limit is 1e-8 + 1e-10 mu.
inline constexpr double kReplayBalanceLimit = 1e-8;
inline constexpr double kReplayNormalLimit = 1e-8;

/// Replays `steps_file` of `code` for the case into out_dir (the four files plus
/// code, code_version and replay_checks in summary.json). Throws
/// std::runtime_error naming the file and line of a malformed steps file, or the
/// check that failed (the partial files are removed then).
ReplayRun replay_case(const Case& c, ReferenceCode code, const std::filesystem::path& steps_file,
                      const std::filesystem::path& out_dir, double wall_seconds, const std::string& code_version);

}  // namespace demv
