#include "run_scene.h"

namespace demv {

unsigned required_features(const Scene& scene, const ModelChoice& model, bool ledger) {
  unsigned f = 0;
  if (ledger) f |= kLedger;
  bool spin = model.tangential != TangentialKind::none;
  for (const Particle& p : scene.particles) spin = spin || !p.w.isZero(0.0);
  if (spin) f |= kRotation;
  if (!scene.walls.empty()) f |= kWalls;
  if (!scene.gravity.isZero(0.0)) f |= kGravity;
  if (scene.domain.any_periodic()) f |= kPeriodic;
  return f;
}

RunResult run_scene(Scene& scene, const ModelChoice& model, unsigned features, StepObserver& observer) {
  switch (model.tangential) {
    case TangentialKind::proposed: return run_with_model(scene, ProposedTangential{{}, model.coulomb_check}, features, observer);
    case TangentialKind::liggghts_history: return run_with_model(scene, LiggghtsHistoryTangential{}, features, observer);
    case TangentialKind::incremental_rescale:
      return run_with_model(scene, IncrementalRescaleTangential{}, features, observer);
    case TangentialKind::lammps_linear_history:
      return run_with_model(scene, LammpsLinearHistoryTangential{}, features, observer);
    case TangentialKind::lammps_mindlin: return run_with_model(scene, LammpsMindlinTangential{}, features, observer);
    case TangentialKind::lammps_mindlin_rescale:
      return run_with_model(scene, LammpsMindlinRescaleTangential{}, features, observer);
    case TangentialKind::lammps_mindlin_force:
      return run_with_model(scene, LammpsMindlinForceTangential{}, features, observer);
    case TangentialKind::lammps_mindlin_rescale_force:
      return run_with_model(scene, LammpsMindlinRescaleForceTangential{}, features, observer);
    case TangentialKind::none: return run_with_model(scene, NoTangential{}, features, observer);
  }
  return {};
}

}  // namespace demv
