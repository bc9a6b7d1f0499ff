#include "replay.h"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "../case/case_to_scene.h"
#include "../engine/run_scene.h"

namespace demv {

namespace fs = std::filesystem;

namespace {

/// Line-by-line reader of the steps file; every error names the file and line.
class StepsReader {
 public:
  explicit StepsReader(const fs::path& path) : path_(path), in_(path) {
    if (!in_) throw std::runtime_error("cannot read the steps file " + path.string());
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_.string() + ":" + std::to_string(line_no_) + ": " + what);
  }

  /// Next line split into tokens; false at the end of the file.
  bool next() {
    if (!std::getline(in_, line_)) return false;
    ++line_no_;
    tokens_.clear();
    std::size_t k = 0;
    while (k < line_.size()) {
      while (k < line_.size() && line_[k] == ' ') ++k;
      const std::size_t start = k;
      while (k < line_.size() && line_[k] != ' ') ++k;
      if (k > start) tokens_.emplace_back(line_.data() + start, k - start);
    }
    return true;
  }

  void expect(std::string_view tag, std::size_t count) {
    if (!next()) fail("the file ends where '" + std::string(tag) + "' was expected");
    if (tokens_.empty() || tokens_[0] != tag || tokens_.size() != count + 1)
      fail("expected '" + std::string(tag) + "' with " + std::to_string(count) + " value(s)");
  }

  std::string_view token(std::size_t k) const { return tokens_[k]; }
  std::size_t size() const { return tokens_.size(); }

  double number(std::size_t k) const {
    double v = 0.0;
    const std::string_view t = tokens_[k];
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail("'" + std::string(t) + "' is not a number");
    return v;
  }

  long integer(std::size_t k) const {
    long v = 0;
    const std::string_view t = tokens_[k];
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail("'" + std::string(t) + "' is not an integer");
    return v;
  }

  Vec3 vec(std::size_t k) const { return Vec3(number(k), number(k + 1), number(k + 2)); }

 private:
  fs::path path_;
  std::ifstream in_;
  std::string line_;
  std::vector<std::string_view> tokens_;
  long line_no_ = 0;
};

struct StepsHeader {
  ReferenceCode code;
  std::size_t particles = 0;
  std::size_t walls = 0;
};

StepsHeader read_header(StepsReader& r, const Case& c, ReferenceCode code) {
  r.expect("demv-steps", 1);
  if (r.token(1) != "1") r.fail("unknown steps-file version '" + std::string(r.token(1)) + "' (valid: 1)");
  r.expect("code", 1);
  const std::string_view name = r.token(1);
  const std::string_view want = code == ReferenceCode::liggghts ? "liggghts" : "lammps";
  if (name != want) r.fail("the steps come from '" + std::string(name) + "', the replay was asked for " + std::string(want));
  StepsHeader h{code};
  r.expect("particles", 1);
  h.particles = static_cast<std::size_t>(r.integer(1));
  if (h.particles != c.particles.size())
    r.fail(std::to_string(h.particles) + " particles, the case has " + std::to_string(c.particles.size()));
  r.expect("walls", 1);
  h.walls = static_cast<std::size_t>(r.integer(1));
  if (h.walls != c.walls.size()) r.fail(std::to_string(h.walls) + " walls, the case has " + std::to_string(c.walls.size()));
  return h;
}

/// Pair lines follow the atoms and walls of a step until the next `step` or `end`;
/// the reader keeps the line it stopped at.
class StepStream {
 public:
  StepStream(StepsReader& r, const StepsHeader& h) : r_(r), h_(h) {}

  bool next(long k, ReplayStep& s) {
    if (!pending_) {
      if (!r_.next()) r_.fail("the file ends before 'end'");
    }
    pending_ = false;
    if (r_.size() == 1 && r_.token(0) == "end") return false;
    if (r_.size() != 2 || r_.token(0) != "step" || r_.integer(1) != k) r_.fail("expected 'step " + std::to_string(k) + "'");
    s.atoms.resize(h_.particles);
    for (auto& a : s.atoms) {
      r_.expect("a", 15);
      a = {r_.vec(1), r_.vec(4), r_.vec(7), r_.vec(10), r_.vec(13)};
    }
    s.walls.resize(h_.walls * h_.particles);
    for (auto& w : s.walls) {
      r_.expect("w", 6);
      w = {r_.vec(1), r_.vec(4)};
    }
    s.pairs.clear();
    while (true) {
      if (!r_.next()) r_.fail("the file ends before 'end'");
      if (r_.size() == 0 || r_.token(0) != "c") break;
      if (r_.size() != 6) r_.fail("expected 'c I J sx sy sz'");
      const long a = r_.integer(1), b = r_.integer(2);
      if (a < 0 || b < 0 || a >= static_cast<long>(h_.particles) || b >= static_cast<long>(h_.particles) || a == b)
        r_.fail("pair indices must be two different particles in [0, " + std::to_string(h_.particles) + ")");
      s.pairs.push_back({static_cast<std::size_t>(a), static_cast<std::size_t>(b), r_.vec(3)});
    }
    pending_ = true;
    return true;
  }

 private:
  StepsReader& r_;
  const StepsHeader& h_;
  bool pending_ = false;
};

template <class T, unsigned F>
ReplayRun replay_with(Scene& scene, const T& model, ReferenceCode code, StepsReader& reader, const StepsHeader& h,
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
bool replay_if(unsigned features, Scene& scene, const T& model, ReferenceCode code, StepsReader& reader,
               const StepsHeader& h, RunWriter& writer, long steps, ReplayRun& out) {
  if constexpr (feature_set_needed<T>(F)) {
    if (features == F) {
      out = replay_with<T, F>(scene, model, code, reader, h, writer, steps);
      return true;
    }
  }
  return false;
}

template <class T, unsigned... Fs>
ReplayRun dispatch(Scene& scene, const T& model, ReferenceCode code, unsigned features, StepsReader& reader,
                   const StepsHeader& h, RunWriter& writer, long steps, std::integer_sequence<unsigned, Fs...>) {
  ReplayRun out;
  const bool found = (replay_if<T, Fs>(features, scene, model, code, reader, h, writer, steps, out) || ...);
  if (!found) throw std::logic_error("no replay instantiation for this feature set");
  return out;
}

template <class T>
ReplayRun replay_model(Scene& scene, const T& model, ReferenceCode code, unsigned features, StepsReader& reader,
                       const StepsHeader& h, RunWriter& writer, long steps) {
  // a replayed case has no domain (replay_case refuses one): no periodic instantiations
  return dispatch(scene, model, code, features, reader, h, writer, steps,
                  std::make_integer_sequence<unsigned, kPeriodic>{});
}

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
    const std::string name(tangential_name(kind));
    if (code == ReferenceCode::liggghts) {
      if (kind == TangentialKind::proposed) {  // `tangential proposed` (model/liggghts)
        ProposedTangential model;
        model.check = c.contact.model.coulomb_check;
        run = replay_model(scene, model, code, features, reader, h, writer, c.steps);
      } else if (kind == TangentialKind::liggghts_history) {
        run = replay_model(scene, LiggghtsHistoryTangential{}, code, features, reader, h, writer, c.steps);
      } else {
        throw std::runtime_error("a LIGGGHTS run replays only contact.tangential=liggghts_history or proposed, not " +
                                 name);
      }
    } else {
      switch (kind) {
        case TangentialKind::lammps_linear_history:
          run = replay_model(scene, LammpsLinearHistoryTangential{}, code, features, reader, h, writer, c.steps);
          break;
        case TangentialKind::lammps_mindlin:
          run = replay_model(scene, LammpsMindlinTangential{}, code, features, reader, h, writer, c.steps);
          break;
        case TangentialKind::lammps_mindlin_rescale:
          run = replay_model(scene, LammpsMindlinRescaleTangential{}, code, features, reader, h, writer, c.steps);
          break;
        case TangentialKind::lammps_mindlin_force:
          run = replay_model(scene, LammpsMindlinForceTangential{}, code, features, reader, h, writer, c.steps);
          break;
        case TangentialKind::lammps_mindlin_rescale_force:
          run = replay_model(scene, LammpsMindlinRescaleForceTangential{}, code, features, reader, h, writer, c.steps);
          break;
        case TangentialKind::none:
          run = replay_model(scene, NoTangential{}, code, features, reader, h, writer, c.steps);
          break;
        default: throw std::runtime_error("a LAMMPS run cannot replay contact.tangential=" + name);
      }
    }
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
