#include "run_case.h"

#include <chrono>

#include "../case/case_to_scene.h"
#include "../engine/run_scene.h"

namespace demv {

CaseRun run_case(Case& c, const std::filesystem::path& out_dir, int threads) {
  Scene scene = make_scene(c);
  std::vector<CaseParticle>().swap(c.particles);
  RunWriter writer(out_dir, c.output_every, c.output_energy, c.output_contacts, c.output_trajectory);
  if (c.output_final) writer.keep_final(c.steps);
  scene.threads = threads;
  const unsigned features = required_features(scene, c.contact.model, c.output_energy);
  const auto t0 = std::chrono::steady_clock::now();
  CaseRun run;
  run.result = run_scene(scene, c.contact.model, features, writer);
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.energy = writer.energy();
  writer.finish(c, run.result, run.wall_seconds);
  return run;
}

}  // namespace demv
