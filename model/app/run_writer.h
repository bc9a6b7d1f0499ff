// run_writer.h — writes one run's outputs: trajectory.csv, energy.csv,
// contacts.csv and summary.json. Every file is written under a temporary name
// and renamed only when the run is complete, so a failed run never leaves a
// file that looks whole.
#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "../case/case.h"
#include "../engine/observer.h"

namespace demv {

inline constexpr const char* kTrajectoryHeader = "step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz";
inline constexpr const char* kEnergyHeader =
    "step,time,ke_trans,ke_rot,pe_grav,pe_normal,pe_tangential,coupling,diss_normal,diss_tangential,"
    "diss_friction,lost_at_separation,diss_rolling,pe_rolling,work_by_walls,total,residual";
inline constexpr const char* kContactsHeader = "step,time,i,j,overlap,fn,ftx,fty,ftz,fex,fey,fez,lambda,state";

/// Energy figures of a run, gathered while it goes.
struct EnergySummary {
  double e0 = 0.0;
  double max_abs_residual = 0.0;
};

/// What summary.json says of a run replayed from a reference code (replay.h).
struct CodeProvenance {
  std::string code;          // liggghts | lammps
  std::string code_version;  // the first line of the code's log
  std::vector<std::pair<std::string, double>> checks;  // the replay's checks, by name
};

class RunWriter : public StepObserver {
 public:
  /// contacts / trajectory false: that file is not written (output.contacts, output.trajectory).
  RunWriter(std::filesystem::path dir, long every, bool energy, bool contacts = true, bool trajectory = true);
  void on_step(const StepView& view) override;
  bool wants_contacts(long step) const override { return contacts_on_ && step % every_ == 0; }
  bool wants_particles(long step) const override {
    return step == final_step_ || (trajectory_on_ && step % every_ == 0);
  }
  /// final.csv: every particle at step `last_step` (output.final).
  void keep_final(long last_step);
  /// Writes summary.json and renames every file into place.
  void finish(const Case& c, const RunResult& result, double wall_seconds, const CodeProvenance* code = nullptr);
  /// Closes and removes the partial files (after a failure).
  void abandon();
  const EnergySummary& energy() const { return energy_; }

 private:
  std::filesystem::path dir_;
  long every_;
  bool energy_on_;
  bool contacts_on_;
  bool trajectory_on_;
  std::ofstream trajectory_, energy_file_, contacts_, final_;
  long final_step_ = -1;
  EnergySummary energy_;
  bool have_e0_ = false;
  std::string line_;
};

/// Directory name of a run's temporary file.
std::filesystem::path temporary_name(const std::filesystem::path& final_path);

/// Residual above which a run is warned about, as a fraction of |E0|.
inline constexpr double kResidualWarningFraction = 0.1;

/// The largest energy residual as a reader can use it: over |E0| ("max|residual|/E0 = 1.2e-15"), or in
/// joules when E0 = 0 (particles at rest without gravity: "max|residual| = 0 J (E0 = 0)"), never a NaN.
std::string residual_text(const EnergySummary& energy);

/// What a reader must not miss about a run (summary.json `warnings`, and stderr):
/// an energy residual above kResidualWarningFraction |E0| (with E0 = 0 there is no scale: no warning).
std::vector<std::string> run_warnings(const Case& c, const RunResult& result, const EnergySummary& energy);

/// summary.json as text.
std::string summary_json(const Case& c, const RunResult& result, const EnergySummary& energy, double wall_seconds,
                         const CodeProvenance* code = nullptr);

}  // namespace demv
