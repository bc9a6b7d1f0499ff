#include "run_writer.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <sstream>
#include <stdexcept>

#include "../engine/features.h"
#include "json_writer.h"
#include "number_format.h"

namespace demv {

namespace fs = std::filesystem;

fs::path temporary_name(const fs::path& final_path) {
  std::string name = ".";
  name += final_path.filename().string();
  name += ".partial";
  return final_path.parent_path() / name;
}

namespace {

/// Peak resident memory of this process so far, MiB: VmHWM of /proc/self/status
/// (kB), which, unlike getrusage, does not count the process that started it.
double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
  return 0.0;
}

std::ofstream open_partial(const fs::path& dir, const char* name, const char* header) {
  std::ofstream f(temporary_name(dir / name), std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error("cannot write " + (dir / name).string());
  f << header << '\n';
  return f;
}

void put(std::string& line, double v) {
  line += ',';
  append_number(line, v);
}

void put(std::string& line, const Vec3& v) {
  put(line, v.x());
  put(line, v.y());
  put(line, v.z());
}

void close_into_place(std::ofstream& f, const fs::path& dir, const char* name) {
  if (!f.is_open()) return;
  f.close();
  if (!f) throw std::runtime_error("error while writing " + (dir / name).string());
  fs::rename(temporary_name(dir / name), dir / name);
}

}  // namespace

RunWriter::RunWriter(fs::path dir, long every, bool energy, bool contacts, bool trajectory)
    : dir_(std::move(dir)), every_(every), energy_on_(energy), contacts_on_(contacts), trajectory_on_(trajectory) {
  fs::create_directories(dir_);
  if (trajectory_on_) trajectory_ = open_partial(dir_, "trajectory.csv", kTrajectoryHeader);
  if (contacts_on_) contacts_ = open_partial(dir_, "contacts.csv", kContactsHeader);
  if (energy_on_) energy_file_ = open_partial(dir_, "energy.csv", kEnergyHeader);
}

void RunWriter::keep_final(long last_step) {
  final_step_ = last_step;
  final_ = open_partial(dir_, "final.csv", "id,x,y,z,vx,vy,vz,wx,wy,wz");
}

void RunWriter::on_step(const StepView& view) {
  if (view.step == final_step_) {
    for (const Particle& p : view.particles) {
      line_ = std::to_string(p.id);
      put(line_, p.x);
      put(line_, p.v);
      put(line_, p.w);
      line_ += '\n';
      final_ << line_;
    }
  }
  double total = 0.0;
  if (view.ledger) {
    total = view.ledger->total();
    if (!have_e0_) {
      energy_.e0 = total;
      have_e0_ = true;
    }
    const double residual = total - energy_.e0;
    if (!(std::fabs(residual) <= energy_.max_abs_residual)) energy_.max_abs_residual = std::fabs(residual);
  }
  if (view.step % every_ != 0) return;
  const auto head = [&](std::string& l) {
    l.clear();
    l += std::to_string(view.step);
    put(l, view.time);
  };
  for (const Particle& p : trajectory_on_ ? view.particles : std::span<const Particle>{}) {
    head(line_);
    line_ += ',' + std::to_string(p.id);
    put(line_, p.x);
    put(line_, p.v);
    put(line_, p.w);
    put(line_, p.f);
    put(line_, p.t);
    line_ += '\n';
    trajectory_ << line_;
  }
  for (const ContactSample& c : contacts_on_ ? view.contacts : std::span<const ContactSample>{}) {
    head(line_);
    line_ += ',' + std::to_string(c.i) + ',' + std::to_string(c.j);
    put(line_, c.overlap);
    put(line_, c.fn);
    put(line_, c.ft);
    put(line_, c.fe);
    put(line_, c.lambda);
    line_ += ',';
    line_ += slip_state_name(c.state);
    line_ += '\n';
    contacts_ << line_;
  }
  if (energy_on_ && view.ledger) {
    head(line_);
    for (double t : view.ledger->terms()) put(line_, t);
    put(line_, view.ledger->work_by_walls);
    put(line_, total);
    put(line_, total - energy_.e0);
    line_ += '\n';
    energy_file_ << line_;
  }
}

void RunWriter::finish(const Case& c, const RunResult& result, double wall_seconds, const CodeProvenance* code) {
  const std::string summary = summary_json(c, result, energy_, wall_seconds, code);
  {
    std::ofstream f(temporary_name(dir_ / "summary.json"), std::ios::binary | std::ios::trunc);
    f << summary;
    f.close();
    if (!f) throw std::runtime_error("error while writing " + (dir_ / "summary.json").string());
  }
  close_into_place(trajectory_, dir_, "trajectory.csv");
  close_into_place(contacts_, dir_, "contacts.csv");
  close_into_place(energy_file_, dir_, "energy.csv");
  close_into_place(final_, dir_, "final.csv");
  fs::rename(temporary_name(dir_ / "summary.json"), dir_ / "summary.json");
}

void RunWriter::abandon() {
  for (auto* f : {&trajectory_, &contacts_, &energy_file_, &final_})
    if (f->is_open()) f->close();
  std::error_code ignored;
  for (const char* name : {"trajectory.csv", "contacts.csv", "energy.csv", "final.csv", "summary.json"})
    fs::remove(temporary_name(dir_ / name), ignored);
}

std::string residual_text(const EnergySummary& energy) {
  char buf[96];
  if (energy.e0 == 0.0)
    std::snprintf(buf, sizeof buf, "max|residual| = %.3e J (E0 = 0)", energy.max_abs_residual);
  else
    std::snprintf(buf, sizeof buf, "max|residual|/E0 = %.3e", energy.max_abs_residual / std::fabs(energy.e0));
  return buf;
}

std::vector<std::string> run_warnings(const Case& c, const RunResult& result, const EnergySummary& energy) {
  std::vector<std::string> out;
  if (result.ledger && energy.e0 != 0.0 &&
      std::fabs(energy.max_abs_residual) > kResidualWarningFraction * std::fabs(energy.e0)) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s: the energy residual reaches %.3g of E0 (above %.3g): the time step %.4g s is too large for "
                  "this case or the model creates or loses energy; try a smaller time.dt",
                  c.name.c_str(), energy.max_abs_residual / std::fabs(energy.e0), kResidualWarningFraction, c.dt);
    out.emplace_back(buf);
  }
  return out;
}

std::string summary_json(const Case& c, const RunResult& result, const EnergySummary& energy, double wall_seconds,
                         const CodeProvenance* code) {
  JsonWriter j;
  j.begin_object();
  j.key("case");
  j.yaml(c.as_run);
  j.key("model");
  j.string(tangential_name(c.contact.model.tangential));
  j.key("model_detail");
  j.begin_object();
  j.key("normal");
  j.string(kNormalLawNames[static_cast<std::size_t>(c.contact.normal)]);
  j.key("damping");
  j.string(kDampingModelNames[static_cast<std::size_t>(c.contact.damping)]);
  j.key("tangential");
  j.string(tangential_name(c.contact.model.tangential));
  j.key("coulomb_check");
  j.string(kCoulombCheckNames[static_cast<std::size_t>(c.contact.model.coulomb_check)]);
  j.key("limit_force");
  j.boolean(c.contact.limit_force);
  j.key("compiled_features");
  j.begin_array();
  if (has(result.features, kLedger)) j.string("ledger");
  if (has(result.features, kRotation)) j.string("rotation");
  if (has(result.features, kWalls)) j.string("walls");
  if (has(result.features, kGravity)) j.string("gravity");
  if (has(result.features, kPeriodic)) j.string("periodic");
  j.end_array();
  j.end_object();
  j.key("dt");
  j.number(c.dt);
  j.key("steps");
  j.integer(c.steps);
  j.key("wall_seconds");
  j.number(wall_seconds);
  j.key("contact_episodes");
  j.integer(static_cast<long>(result.episode_count));
  j.key("contacts");
  j.begin_array();
  for (const ContactEpisode& e : result.episodes) {
    j.begin_object();
    j.key("i");
    j.integer(e.i);
    j.key("j");
    j.integer(e.j);
    j.key("start_time");
    j.number(e.start_time);
    j.key("end_time");
    if (e.end_time < 0.0) j.null(); else j.number(e.end_time);
    j.key("max_overlap");
    j.number(e.max_overlap);
    j.key("max_normal_force");
    j.number(e.max_normal_force);
    j.end_object();
  }
  j.end_array();
  j.key("energy");
  if (!result.ledger) {
    j.null();
  } else {
    const EnergyLedger& l = result.final_ledger;
    j.begin_object();
    j.key("E0");
    j.number(energy.e0);
    j.key("max_abs_residual");
    j.number(energy.max_abs_residual);
    const auto terms = l.terms();
    for (std::size_t k = 0; k < terms.size(); ++k) {
      j.key(std::string(EnergyLedger::kTermNames[k]));
      j.number(terms[k]);
    }
    j.key("work_by_walls");
    j.number(l.work_by_walls);
    j.key("total");
    j.number(l.total());
    j.key("residual");
    j.number(l.total() - energy.e0);
    j.end_object();
  }
  j.key("warnings");
  j.begin_array();
  for (const std::string& w : run_warnings(c, result, energy)) j.string(w);
  j.end_array();
  if (!code) {
    const RunPerformance& p = result.performance;
    j.key("performance");
    j.begin_object();
    j.key("threads");
    j.integer(p.threads);
    j.key("particles");
    j.integer(p.particles);
    j.key("steps");
    j.integer(c.steps);
    j.key("loop_seconds");
    j.number(p.loop_seconds);
    j.key("particle_steps_per_second");
    j.number(p.loop_seconds > 0.0 ? static_cast<double>(p.particles) * static_cast<double>(c.steps) / p.loop_seconds : 0.0);
    j.key("contacts_mean");
    j.number(p.contacts_mean);
    j.key("pair_contacts_final");
    j.integer(p.pair_contacts_final);
    j.key("wall_contacts_final");
    j.integer(p.wall_contacts_final);
    j.key("coordination_final");
    j.number(p.particles > 0 ? 2.0 * static_cast<double>(p.pair_contacts_final) / static_cast<double>(p.particles) : 0.0);
    j.key("ke_final");
    j.number(p.ke_final);
    j.key("ke_rot_final");
    j.number(p.ke_rot_final);
    j.key("peak_rss_mb");
    j.number(peak_rss_mb());
    j.key("neighbor_builds");
    j.integer(p.neighbor_builds);
    j.end_object();
  }
  if (code) {
    j.key("code");
    j.string(code->code);
    j.key("code_version");
    j.string(code->code_version);
    j.key("replay_checks");
    j.begin_object();
    for (const auto& [name, value] : code->checks) {
      j.key(name);
      j.number(value);
    }
    j.end_object();
  }
  j.end_object();
  return j.str() + "\n";
}

}  // namespace demv
