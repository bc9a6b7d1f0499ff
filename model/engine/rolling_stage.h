// rolling_stage.h — the rolling slot of a run (model/MODEL.md §9): after every
// contact's force of a pass, each touching contact's rolling torque
// (rolling_resistance.h) from its particles' state, added to their torque sums.
//
// Hosted by the stepper (its candidates in candidate order) and by the replay (the
// code's contacts), so both evaluate and book rolling the same way. A scene without a
// rolling model never calls it (the host asks once per pass): it costs nothing there.
// One thread, in the host's contact order: no sum depends on the threads. It reads
// the particles' positions, velocities and rotations of the force evaluation and
// evaluates the contact's frame and normal slot itself (the same functions as the
// lanes, so the same F_e and F_n).
//
// History: epsd2's spring torque by the host's slot of the contact (the stepper's record
// slot; the replay's own), from first touch (0) until a pass that does not evaluate the
// contact (LIGGGHTS' surfacesClose zeroes it): a slot's spring continues only when the slot
// was evaluated in the previous pass, so a slot its host reuses for a new contact starts empty.
// Ledger (MODEL.md §9.2):
//   pe_rolling    = sum |M|^2 / (2 k_r) over the rolling springs (epsd2; 0 for cdt)
//   coupling     += -|M_prev|^2/2 (1/k_r - 1/k_r,prev)  (epsd2: k_r changing with M held, as §5.1's)
//   diss_rolling += 1/2 (M_start + M_end) . (w_t dt - (M_end - M_start) / k_r)      (epsd2 spring)
//                 + |M|^2 / (2 k_r) + 1/2 M . w_t dt                                 (epsd2 at separation)
//                 + dt/2 (P(t - dt) + P(t)),  P = M . (w_i - w_j)                    (cdt: all its work)
//   with the full-step rotation in P (after final_integrate, book_power), as the viscous terms.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "../kernel/rolling_resistance.h"
#include "../kernel/tangential_stiffness.h"
#include "scene.h"

namespace demv {

class RollingStage {
 public:
  explicit RollingStage(const Scene& scene) : p_(scene.rolling), dt_(scene.dt) {}

  bool on() const { return p_.on(); }

  /// A new pass of force evaluations starts.
  void begin_pass() {
    ++pass_;
    evaluated_.clear();
    pe_ = 0.0;
    coupling_ = 0.0;
  }

  /// Contact (i, j) (j < 0: wall -1 - j) of this pass, held in the host's `slot`, with its R*, m* and
  /// parameters: its torque added to the particles' sums (-M on i, +M on j).
  void add(Scene& s, std::size_t slot, std::size_t i, long j, double r_eff, double m_eff,
           const PairParameters& params, bool update_history);

  /// The pass's contacts are all added: the springs of contacts it did not evaluate are released.
  void end_pass(bool update_history);

  /// After the second half kick: the cdt torques' power with the full-step rotation, and its
  /// trapezoid (not at set-up, where it is only set).
  void book_power(const Scene& s, bool setup);

  double diss_rolling() const { return diss_; }
  double pe_rolling() const { return pe_; }
  /// This pass's coupling of the rolling springs: -|M_prev|^2/2 (1/k_r - 1/k_r,prev) (epsd2 with Hertz).
  double coupling_of_pass() const { return coupling_; }

 private:
  struct Spring {
    V3<double> torque{};  // M_prev
    double kr = 0.0;
    V3<double> wt{};  // w_t of the last evaluation
    long seen = -1;
  };
  struct Evaluated {
    std::size_t i;
    long j;
    V3<double> torque;
  };

  RollingParameters p_;
  double dt_ = 0.0;
  long pass_ = 0;
  std::vector<Spring> springs_;                        // epsd2, by slot
  std::vector<std::size_t> held_;                      // the slots evaluated in this pass (epsd2)
  std::vector<std::size_t> held_before_;               // and in the pass before
  std::vector<Evaluated> evaluated_;                  // this pass's torques (cdt's power)
  double pe_ = 0.0;
  double coupling_ = 0.0;  // this pass's
  double diss_ = 0.0;
  double power_ = 0.0;  // cdt's power at the last full step
};

}  // namespace demv
