// energy_ledger.h — the energy ledger of MODEL.md §5.
//
//   total = ke_trans + ke_rot + pe_grav + pe_normal + pe_tangential + coupling
//         + diss_normal + diss_tangential + diss_friction + lost_at_separation
//         + diss_rolling + pe_rolling
//         - work_by_walls
//   residual = total - total(t = 0)
// work_by_walls is the work moving walls did on the particles (MODEL.md §7.8), by the
// trapezoidal rule of their power F . v_wall; walls at rest book exactly 0. diss_rolling and
// pe_rolling are the rolling slot's (MODEL.md §9.2), 0 without a rolling model (they come last
// in the sum: adding zeros changes no bit of the total).
// State terms (ke_*, pe_*) are evaluated from the state at each full step;
// the others are running sums of physical work (tangential_ledger.h).
#pragma once

#include <array>
#include <string_view>

namespace demv {

struct EnergyLedger {
  double ke_trans = 0.0;
  double ke_rot = 0.0;
  double pe_grav = 0.0;
  double pe_normal = 0.0;
  double pe_tangential = 0.0;
  double coupling = 0.0;
  double diss_normal = 0.0;
  double diss_tangential = 0.0;
  double diss_friction = 0.0;
  double lost_at_separation = 0.0;
  double diss_rolling = 0.0;  // the rolling torques' dissipation (MODEL.md §9.2)
  double pe_rolling = 0.0;    // the rolling springs' energy (epsd2)
  double work_by_walls = 0.0;  // energy put in from outside: subtracted from the total

  static constexpr std::array<std::string_view, 12> kTermNames = {
      "ke_trans",      "ke_rot",          "pe_grav",       "pe_normal",          "pe_tangential", "coupling",
      "diss_normal",   "diss_tangential", "diss_friction", "lost_at_separation", "diss_rolling",  "pe_rolling"};

  std::array<double, 12> terms() const {
    return {ke_trans,    ke_rot,          pe_grav,       pe_normal,          pe_tangential, coupling,
            diss_normal, diss_tangential, diss_friction, lost_at_separation, diss_rolling,  pe_rolling};
  }

  double total() const {
    double t = 0.0;
    for (double v : terms()) t += v;
    return t - work_by_walls;
  }
};

}  // namespace demv
