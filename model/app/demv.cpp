// demv — the native runner.
//   demv run CASE.yaml [--set key.path=value ...] [--out DIR] [--threads N]
//   demv suite [--out DIR] CASE.yaml ...   every case with every native tangential model
//   demv resolve CASE.yaml [--set ...]     the validated case and its derived numbers, as JSON
//   demv replay CASE.yaml --code C --steps FILE --out DIR   a reference run through the kernel (replay.h)
//   demv models [--json]                   the model registry (table or JSON)
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <map>
#include <algorithm>
#include <string>
#include <vector>

#include "../case/case.h"
#include "../case/case_error.h"
#include "law_query.h"
#include "models_listing.h"
#include "schema_listing.h"
#include "number_format.h"
#include "replay.h"
#include "resolved_case.h"
#include "run_case.h"

namespace fs = std::filesystem;
using namespace demv;

namespace {

constexpr const char* kUsage =
    "usage:\n"
    "  demv run CASE.yaml [--set key.path=value ...] [--out DIR] [--threads N]\n"
    "              N OpenMP threads (default 1): bitwise the same results for every N\n"
    "  demv suite [--out DIR] CASE.yaml ...\n"
    "  demv resolve CASE.yaml [--set key.path=value ...]   the validated case as JSON\n"
    "  demv replay CASE.yaml --code liggghts|lammps --steps FILE --out DIR [--set ...]\n"
    "              [--wall-seconds S] [--code-version TEXT]   a reference run's dumps -> the native outputs\n"
    "  demv law < QUERY.json   the normal slot at given contact states (law_query.h)\n"
    "  demv models [--json]   the tangential models: history, friction limit, offered by\n"
    "  demv schema --json   the case fields with a list of choices, their choices and defaults\n";

/// `demv COMMAND --help`: what the command does and every argument.
const std::map<std::string, std::string> kCommandHelp = {
    {"run",
     "demv run CASE.yaml [--set key.path=value ...] [--out DIR] [--threads N]\n"
     "  Runs the case with its tangential model and writes trajectory.csv, contacts.csv, energy.csv,\n"
     "  summary.json (and final.csv with output.final) into DIR.\n"
     "  CASE.yaml        the case file (cases/README.md: every field, unit, default and range)\n"
     "  --set K=V        overrides one field of the case, e.g. --set contact.tangential=proposed,\n"
     "                   --set time.dt=1e-8 (repeatable; V is YAML)\n"
     "  --out DIR        output folder (default runs/NAME, NAME the case's name)\n"
     "  --threads N      OpenMP threads, 1 to 1024 (default 1); the results are bitwise the same for every N\n"},
    {"suite",
     "demv suite [--out DIR] CASE.yaml ...\n"
     "  Runs every case with every native tangential model and prints the energy closure table.\n"
     "  --out DIR        output folder (default runs/suite): DIR/CASE/MODEL\n"},
    {"resolve",
     "demv resolve CASE.yaml [--set key.path=value ...]\n"
     "  Prints the validated case with its derived numbers (effective radii, masses, moduli, stiffnesses) as JSON.\n"
     "  --set K=V        overrides one field, as for demv run\n"},
    {"replay",
     "demv replay CASE.yaml --code liggghts|lammps --steps FILE --out DIR [--set ...] [--wall-seconds S]\n"
     "            [--code-version TEXT]\n"
     "  Replays a reference code's dumps (a steps file, model/app/replay.h) through the kernel and writes the\n"
     "  native output files; harness run --code liggghts|lammps calls it.\n"
     "  --code C         the code that wrote the dumps\n"
     "  --steps FILE     the steps file\n"
     "  --out DIR        output folder\n"
     "  --set K=V        overrides one field of the case (the same as the reference run's)\n"
     "  --wall-seconds S the reference run's time, recorded in summary.json\n"
     "  --code-version T the reference code's version, recorded in summary.json\n"},
    {"law",
     "demv law < QUERY.json\n"
     "  Answers a JSON query of the normal slot at given contact states (model/app/law_query.h): k_n, S_n,\n"
     "  gamma_n, the force and the potential, for the harness' analytical checks.\n"},
    {"schema",
     "demv schema --json\n"
     "  The case fields whose value is one of a list of choices (the normal and damping laws, the tangential\n"
     "  models, the Coulomb checks, limit_force, the wall types), with the choices and the default, as JSON.\n"},
    {"models",
     "demv models [--json]\n"
     "  Lists the tangential models: history, friction limit, which reference codes offer them.\n"
     "  --json           the same as JSON\n"},
};

int usage_error(const std::string& why) {
  std::cerr << "demv: " << why << "\n" << kUsage;
  return 2;
}

/// CASE.yaml [--set key.path=value ...] [--out DIR] (--out only where `accepts_out`).
struct CaseArguments {
  std::string file;
  std::vector<std::string> overrides;
  std::string out;
  int threads = 1;
};

/// Largest --threads accepted.
constexpr int kMaxThreads = 1024;

/// Empty on success, else what is wrong with the command line.
std::string parse_case_arguments(const std::vector<std::string>& args, bool accepts_out, CaseArguments& a) {
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--set" || (accepts_out && (args[k] == "--out" || args[k] == "--threads"))) {
      if (k + 1 >= args.size()) return args[k] + " needs a value";
      if (args[k] == "--set") {
        a.overrides.push_back(args[k + 1]);
      } else if (args[k] == "--threads") {
        const std::string& v = args[k + 1];
        std::size_t used = 0;
        long n = 0;
        try {
          n = std::stol(v, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != v.size() || n < 1 || n > kMaxThreads)
          return "--threads " + v + ": needs a whole number from 1 to " + std::to_string(kMaxThreads);
        a.threads = static_cast<int>(n);
      } else {
        a.out = args[k + 1];
      }
      ++k;
    } else if (a.file.empty()) {
      a.file = args[k];
    } else {
      return "unexpected argument '" + args[k] + "'";
    }
  }
  return a.file.empty() ? "needs a case file" : "";
}

int cmd_run(const std::vector<std::string>& args) {
  CaseArguments a;
  if (const std::string why = parse_case_arguments(args, true, a); !why.empty()) return usage_error("run: " + why);
  const std::string& out = a.out;
  Case c = load_case(a.file, a.overrides);
  const fs::path dir = out.empty() ? fs::path("runs") / c.name : fs::path(out);
  const CaseRun r = run_case(c, dir, a.threads);
  std::printf("%s: %s, %ld steps of %.6g s, %zu contact episode(s), %.3f s -> %s\n", c.name.c_str(),
              std::string(tangential_name(c.contact.model.tangential)).c_str(), c.steps, c.dt,
              r.result.episode_count, r.wall_seconds, dir.string().c_str());
  if (r.result.ledger) {
    const double e0 = r.energy.e0;
    const double lost = r.result.final_ledger.lost_at_separation;
    if (e0 == 0.0)
      std::printf("  E0 = 0 J, %s, lost_at_separation = %.3e J\n", residual_text(r.energy).c_str(), lost);
    else
      std::printf("  E0 = %.6g J, %s, lost_at_separation/E0 = %.3e\n", e0, residual_text(r.energy).c_str(),
                  lost / std::fabs(e0));
  }
  for (const std::string& w : run_warnings(c, r.result, r.energy)) std::cerr << "demv: warning: " << w << "\n";
  return 0;
}

/// The case after overrides and validation, with the numbers derived from it,
/// so that every other tool reads a case exactly as the native runner does.
int cmd_resolve(const std::vector<std::string>& args) {
  CaseArguments a;
  if (const std::string why = parse_case_arguments(args, false, a); !why.empty())
    return usage_error("resolve: " + why);
  const Case c = load_case(a.file, a.overrides);
  std::cout << resolved_case_json(c);
  return 0;
}

/// demv replay CASE.yaml --code liggghts|lammps --steps FILE --out DIR [--set ...]
///   [--wall-seconds S] [--code-version TEXT]
int cmd_replay(const std::vector<std::string>& args) {
  std::vector<std::string> rest;
  std::string code, steps, version, wall = "0";
  for (std::size_t k = 0; k < args.size(); ++k) {
    std::string* target = args[k] == "--code"           ? &code
                          : args[k] == "--steps"        ? &steps
                          : args[k] == "--code-version" ? &version
                          : args[k] == "--wall-seconds" ? &wall
                                                        : nullptr;
    if (!target) {
      rest.push_back(args[k]);
      continue;
    }
    if (k + 1 >= args.size()) return usage_error("replay: " + args[k] + " needs a value");
    *target = args[++k];
  }
  CaseArguments a;
  if (const std::string why = parse_case_arguments(rest, true, a); !why.empty()) return usage_error("replay: " + why);
  if (code != "liggghts" && code != "lammps") return usage_error("replay: --code must be liggghts or lammps");
  if (steps.empty() || a.out.empty()) return usage_error("replay: needs --steps FILE and --out DIR");
  double wall_seconds = 0.0;
  try {
    wall_seconds = std::stod(wall);
  } catch (const std::exception&) {
    return usage_error("replay: --wall-seconds '" + wall + "' is not a number");
  }
  const Case c = load_case(a.file, a.overrides);
  replay_case(c, code == "liggghts" ? ReferenceCode::liggghts : ReferenceCode::lammps, steps, a.out, wall_seconds,
              version);
  return 0;
}

int cmd_suite(const std::vector<std::string>& args) {
  std::string out = "runs/suite";
  std::vector<std::string> files;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--out") {
      if (k + 1 >= args.size()) return usage_error("--out needs a value");
      out = args[++k];
    } else {
      files.push_back(args[k]);
    }
  }
  if (files.empty()) return usage_error("suite needs case files");
  std::printf("%-34s %-30s %8s %8s %12s %14s %14s %9s\n", "case", "model", "steps", "contacts", "E0 [J]",
              "max|res|/E0", "lost/E0", "wall [s]");
  int failures = 0;
  for (const std::string& file : files) {
    for (std::string_view model : kTangentialNames) {
      try {
        Case c = load_case(file, {"contact.tangential=" + std::string(model)});
        const CaseRun r = run_case(c, fs::path(out) / c.name / std::string(model));
        // E0 = 0 (at rest, no gravity): the residual and the loss in joules, marked J
        const double e0 = std::fabs(r.energy.e0);
        const double scale = e0 == 0.0 ? 1.0 : e0;
        const char* unit = e0 == 0.0 ? " J" : "  ";
        std::printf("%-34s %-30s %8ld %8zu %12.5e %12.3e%s %12.3e%s %9.3f\n", c.name.c_str(),
                    std::string(model).c_str(), c.steps, r.result.episode_count, r.energy.e0,
                    r.energy.max_abs_residual / scale, unit, r.result.final_ledger.lost_at_separation / scale, unit,
                    r.wall_seconds);
      } catch (const std::exception& e) {
        ++failures;
        std::printf("%-34s %-30s FAILED: %s\n", file.c_str(), std::string(model).c_str(), e.what());
      }
      std::fflush(stdout);
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage_error("no command");
  const std::string cmd = args.front();
  args.erase(args.begin());
  if (const auto help = kCommandHelp.find(cmd);
      help != kCommandHelp.end() && std::find_if(args.begin(), args.end(), [](const std::string& x) {
                                      return x == "--help" || x == "-h";
                                    }) != args.end()) {
    std::cout << help->second;
    return 0;
  }
  try {
    if (cmd == "run") return cmd_run(args);
    if (cmd == "suite") return cmd_suite(args);
    if (cmd == "resolve") return cmd_resolve(args);
    if (cmd == "replay") return cmd_replay(args);
    if (cmd == "law") {
      if (!args.empty()) return usage_error("law reads its query from standard input and takes no arguments");
      std::cout << answer_law_query(std::string(std::istreambuf_iterator<char>(std::cin), {}));
      return 0;
    }
    if (cmd == "schema") {
      if (args.size() != 1 || args[0] != "--json") return usage_error("schema takes --json");
      std::cout << schema_json();
      return 0;
    }
    if (cmd == "models") {
      if (args.size() > 1 || (args.size() == 1 && args[0] != "--json")) return usage_error("models takes only --json");
      std::cout << (args.empty() ? models_table() : models_json());
      return 0;
    }
    if (cmd == "--help" || cmd == "-h") {
      std::cout << kUsage;
      return 0;
    }
    return usage_error("unknown command '" + cmd + "'");
  } catch (const CaseError& e) {
    std::cerr << "demv: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "demv: error: " << e.what() << "\n";
    return 1;
  }
}
