// observer.h — what the stepper shows of each step to whoever records it.
#pragma once

#include <span>
#include <vector>

#include "../kernel/energy_ledger.h"
#include "../kernel/tangential_slot.h"
#include "scene.h"

namespace demv {

/// One active contact at one step. `j` is a particle id, or -1, -2, ... for walls.
struct ContactSample {
  int i = 0;
  int j = 0;
  double overlap = 0.0;
  double fn = 0.0;
  Vec3 ft = Vec3::Zero();
  Vec3 fe = Vec3::Zero();
  double lambda = 1.0;
  SlipState state = SlipState::stick;
};

/// One contact from first touch to separation. Times are the zero crossings
/// of the overlap, interpolated linearly between the steps on either side.
struct ContactEpisode {
  int i = 0;
  int j = 0;
  double start_time = 0.0;
  double end_time = -1.0;  // negative while the contact lasts
  double max_overlap = 0.0;
  double max_normal_force = 0.0;
};

struct StepView {
  long step = 0;
  double time = 0.0;
  std::span<const Particle> particles;  // in input order; empty where wants_particles(step) is false
  std::span<const ContactSample> contacts;
  const EnergyLedger* ledger = nullptr;  // null when the ledger is compiled out
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(const StepView& view) = 0;
  /// Whether on_step of `step` reads the contact samples (else the engine skips them).
  virtual bool wants_contacts(long step) const {
    (void)step;
    return true;
  }
  /// Whether on_step of `step` reads the particles: an engine that keeps them
  /// in another order in memory (cell_order.h) copies them into input order
  /// only for such steps, and shows none on the others.
  virtual bool wants_particles(long step) const {
    (void)step;
    return true;
  }
};

/// What the run cost and what it ended with (the engine's own figures; bench).
struct RunPerformance {
  int threads = 1;
  long particles = 0;
  double loop_seconds = 0.0;    // the time-step loop, set-up evaluation and output opening excluded
  double contacts_mean = 0.0;   // touching contacts (pair + wall) per step, steps 1..S
  long pair_contacts_final = 0;
  long wall_contacts_final = 0;
  long neighbor_builds = 0;
  double ke_final = 0.0;        // translational, J
  double ke_rot_final = 0.0;    // rotational, J
};

/// The first this many contact episodes (in order of first touch) are kept with
/// their extremes; all are counted. summary.json lists them (run_writer.cpp): a
/// bed of 10^5 spheres would otherwise keep, and write, a record per episode.
inline constexpr std::size_t kMaxKeptEpisodes = 10000;

struct RunResult {
  std::vector<ContactEpisode> episodes;  // the first kMaxKeptEpisodes
  std::size_t episode_count = 0;         // all of them
  EnergyLedger final_ledger;
  bool ledger = false;
  unsigned features = 0;
  RunPerformance performance;
};

}  // namespace demv
