#include "replay.h"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "../case/case_to_scene.h"
#include "../engine/model_registry.h"
#include "../engine/run_scene.h"
#include "replay_with_model.h"

namespace demv {

namespace fs = std::filesystem;

namespace {

std::string format_number(double v) {
  std::ostringstream o;
  o.precision(3);
  o << std::scientific << v;
  return o.str();
}

}  // namespace

ReplayRun replay_case(const Case& c, ReferenceCode code, const fs::path& steps_file, const fs::path& out_dir,
                      double wall_seconds, const std::string& code_version) {
  if (c.domain)
    throw std::runtime_error(c.file + ": field 'domain': the reference adapters do not map a domain (box, periodic "
                             "axes) to LIGGGHTS or LAMMPS; run the case with --code native");
  Scene scene = make_scene(c);
  const unsigned features = required_features(scene, c.contact.model, c.output_energy);
  StepsReader reader(steps_file);
  const StepsHeader h = read_header(reader, c, code);
  RunWriter writer(out_dir, c.output_every, c.output_energy, c.output_contacts, c.output_trajectory);
  ReplayRun run;
  try {
    const TangentialKind kind = c.contact.model.tangential;
    const TangentialModelInfo& info = model_info(kind);
    const std::string_view code_name = code == ReferenceCode::liggghts ? "liggghts" : "lammps";
    // LIGGGHTS runs every kernel model (its own `history`, or the plugin's demv/NAME: model/liggghts);
    // LAMMPS only the models it offers (model_info.h offered_by)
    bool offered = code == ReferenceCode::liggghts;
    for (const CodeOffer& o : info.offered_by) offered = offered || o.code == code_name;
    if (!offered)
      throw std::runtime_error("a LAMMPS run cannot replay contact.tangential=" + std::string(info.name) +
                               " (LAMMPS does not offer it: demv models)");
    with_model(kind, [&]<class T>() {
      run = replay_with_model(scene, model_for<T>(c.contact.model), code, features, reader, h, writer, c.steps);
    });
    const ReplayChecks& k = run.checks;
    if (k.max_balance_residual > kReplayBalanceLimit)
      throw std::runtime_error("the forces are not explained by the contacts: at step " + std::to_string(k.worst_step) +
                               " the per-atom force balance leaves " + format_number(k.max_balance_residual) +
                               " of the force scale (allowed 1e-8); the parameter mapping or the contact list is wrong");
    const double normal_limit =
        kReplayNormalLimit + (code == ReferenceCode::lammps ? kLammpsFrameEpsilon * c.contact.friction : 0.0);
    if (k.max_normal_mismatch > normal_limit)
      throw std::runtime_error("the normal force differs from the native law by " + format_number(k.max_normal_mismatch) +
                               " of the contact force (allowed " + format_number(normal_limit) +
                               "): the parameter mapping is wrong for this case");
    run.energy = writer.energy();
    CodeProvenance prov;
    prov.code = code == ReferenceCode::liggghts ? "liggghts" : "lammps";
    prov.code_version = code_version;
    prov.checks = {{"max_balance_residual", k.max_balance_residual},
                   {"worst_step", static_cast<double>(k.worst_step)},
                   {"max_normal_mismatch", k.max_normal_mismatch},
                   {"state_disagreements", static_cast<double>(k.state_disagreements)},
                   {"underdetermined_steps", static_cast<double>(k.underdetermined_steps)}};
    writer.finish(c, run.result, wall_seconds, &prov);
  } catch (...) {
    writer.abandon();
    throw;
  }
  return run;
}

}  // namespace demv
