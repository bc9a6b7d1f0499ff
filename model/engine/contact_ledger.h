// contact_ledger.h — the energy ledger of the contacts (MODEL.md §5) as its own
// type: ContactLedger<true> books, ContactLedger<false> is empty and every one
// of its functions does nothing, so a scene without the ledger compiles none of it.
//
// Per contact and evaluation (terms(): in the lanes of the force evaluation):
//   pe_normal     += U(delta)                      (the normal slot's potential)
//   pe_tangential += |F_e|^2 / (2 k_t)
//   coupling      += -|F_prev|^2/2 (1/k_t - 1/k_t,prev)          (history update steps)
//   diss_friction += -1/2 (F_start + F_e) . (v_t dt - ds_el)      (tangential_ledger.h)
// and what the contact keeps for the next step (RecordState, settle()).
// A contact not evaluated in a pass has separated (separate()):
//   lost_at_separation += |F_prev|^2/(2 k_t,prev) - 1/2 F_prev . (v_t dt)
//   (the spring's energy less the work its last force still does until the
//   next half kick of velocity Verlet), and the last viscous power counts half
//   a step more. Viscous power P = -F_visc . v_c with the full-step velocities,
//   trapezoidal rule (viscous_step(), in lanes over the open contacts); state
//   energies from the full step (the host's particle sums).
// Every sum over contacts or particles is a blocked_sum (blocked_sum.h), in the
// order of the contacts' candidates (pass terms), of first touch (viscous) or of
// memory (particles).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "../kernel/contact_frame.h"
#include "../kernel/energy_ledger.h"
#include "../kernel/inline.h"
#include "../kernel/lanes.h"
#include "../kernel/normal_force.h"
#include "../kernel/tangential_ledger.h"
#include "../kernel/tangential_slot.h"
#include "blocked_sum.h"

namespace demv {

/// The terms one evaluation adds to the pass's sums: pe_normal, pe_tangential, coupling, friction,
/// and the power of a moving wall on the particle, F . v_wall (0 for a pair or a wall at rest).
using PassTerms = std::array<double, 5>;
/// One open contact's viscous trapezoids of a step: normal, tangential.
using ViscousTerms = std::array<double, 2>;

template <bool On>
class ContactLedger;

template <>
class ContactLedger<false> {
 public:
  struct RecordState {};
  template <class L>
  struct Terms {};
  static constexpr bool kOn = false;

  template <class L>
  DEMV_INLINE static Terms<L> terms(const NormalResult<L>&, const TangentialOutput<L>&, const L&, const V3<L>&,
                                    const L&, const V3<L>&, double, bool) {
    return {};
  }
  template <class L>
  DEMV_INLINE static void settle(RecordState&, std::size_t, const ContactFrame<L>&, const ContactArms<L>&,
                                 const NormalResult<L>&, const TangentialOutput<L>&, const L&) {}
  template <class L>
  DEMV_INLINE static PassTerms pass_terms(const Terms<L>&, std::size_t) {
    return {};
  }
  void begin_pass() {}
  PassTerms pass_start(bool) const { return {}; }
  void end_pass(const PassTerms&, bool, double) {}
  template <class Get>
  void add_pass(std::size_t, Get&&, bool, int, double) {}
  void set_rolling(double, double, double) {}
  const EnergyLedger* view() const { return nullptr; }
};

template <>
class ContactLedger<true> {
 public:
  static constexpr bool kOn = true;

  /// What the ledger keeps of a contact between steps.
  struct RecordState {
    V3<double> f_prev{};  // elastic tangential force at the last step's end
    double kt_prev = 0.0;
    // the viscous forces of the last evaluation, for their power at the full step
    V3<double> n{};
    double arm_i = 0.0, arm_j = 0.0;  // radii in the relative rotational velocity
    double f_normal = 0.0;            // applied normal damping force along n
    V3<double> f_tangential{};
    double power_normal = 0.0;  // viscous power at the last full step
    double power_tangential = 0.0;
  };

  template <class L>
  struct Terms {
    L pe_normal{}, pe_tangential{}, coupling{}, friction{};
  };

  /// The terms of one evaluation (in the lanes of the force evaluation; coupling and friction
  /// on the steps that advance the history).
  template <class L>
  DEMV_INLINE static Terms<L> terms(const NormalResult<L>& nr, const TangentialOutput<L>& to, const L& kt,
                                    const V3<L>& f_prev, const L& kt_prev, const V3<L>& vt, double dt,
                                    bool update_history) {
    Terms<L> t;
    t.pe_normal = nr.potential();
    t.pe_tangential = spring_energy(to.f_elastic, kt);
    if (update_history) {
      t.coupling = coupling_increment(squared_norm(f_prev), kt_prev, kt);
      t.friction = friction_increment(to.f_start, to.f_elastic, vt, dt, kt);
    }
    return t;
  }

  /// Lane k of an evaluation into the contact's state for the next step.
  template <class L>
  DEMV_INLINE static void settle(RecordState& rs, std::size_t k, const ContactFrame<L>& frame, const ContactArms<L>& arms,
                                 const NormalResult<L>& nr, const TangentialOutput<L>& to, const L& kt) {
    rs.f_prev = lane(to.f_elastic, k);
    rs.kt_prev = lane(kt, k);
    rs.n = lane(frame.n, k);
    rs.arm_i = lane(arms.velocity_i, k);
    rs.arm_j = lane(arms.velocity_j, k);
    rs.f_normal = lane(nr.f_damping, k);
    rs.f_tangential = lane(to.f_viscous, k);
  }

  template <class L>
  DEMV_INLINE static PassTerms pass_terms(const Terms<L>& t, std::size_t k) {
    return {lane(t.pe_normal, k), lane(t.pe_tangential, k), lane(t.coupling, k), lane(t.friction, k), 0.0};
  }

  /// A new force evaluation of every contact starts: the state terms start at zero.
  void begin_pass() { pass_ = {0.0, 0.0}; }

  /// What a pass's terms are summed into (blocked_sum.h): zero for the state terms and the walls'
  /// power, the running coupling and friction on the steps that advance the history.
  PassTerms pass_start(bool update_history) const {
    if (!update_history) return {};
    return {0.0, 0.0, ledger_.coupling, ledger_.diss_friction, 0.0};
  }
  /// The pass's sums (from pass_start): coupling and friction join the running totals on the steps
  /// that advance the history, and the walls' work the trapezoid dt/2 (P(t - dt) + P(t)) of their
  /// power (the set-up pass only sets P).
  void end_pass(const PassTerms& sums, bool update_history, double dt) {
    pass_ = {sums[0], sums[1]};
    if (update_history) {
      ledger_.coupling = sums[2];
      ledger_.diss_friction = sums[3];
      ledger_.work_by_walls += 0.5 * dt * (wall_power_ + sums[4]);
    }
    wall_power_ = sums[4];
  }
  /// The pass's terms of its n evaluations, get(k) in candidate order.
  template <class Get>
  void add_pass(std::size_t n, Get&& get, bool update_history, int threads, double dt) {
    PassTerms sums = pass_start(update_history);
    blocked_sum(sums, n, get, threads, partials5_);
    end_pass(sums, update_history, dt);
  }

  /// The viscous trapezoids of the open contacts, get(k) in order of first touch (not at set-up).
  template <class Get>
  void add_viscous(std::size_t n, Get&& get, int threads) {
    std::array<double, 2> sums = {ledger_.diss_normal, ledger_.diss_tangential};
    blocked_sum(sums, n, get, threads, partials2_);
    ledger_.diss_normal = sums[0];
    ledger_.diss_tangential = sums[1];
  }

  /// A contact that separated since its last evaluation (in order of first touch), with the
  /// tangential velocity at its last geometry now (vt_now).
  void separate(const RecordState& rs, const V3<double>& vt_now, double dt) {
    const V3<double> du = dt * vt_now;
    ledger_.lost_at_separation += spring_energy(rs.f_prev, rs.kt_prev) - 0.5 * dot(rs.f_prev, du);
    ledger_.diss_normal += 0.5 * dt * rs.power_normal;
    ledger_.diss_tangential += 0.5 * dt * rs.power_tangential;
  }

  /// The full step's state energies: the particles' sums (kinetic, rotational, gravitational)
  /// and the pass's spring energies.
  void set_state(double ke_trans, double ke_rot, double pe_grav) {
    ledger_.ke_trans = ke_trans;
    ledger_.ke_rot = ke_rot;
    ledger_.pe_grav = pe_grav;
    ledger_.pe_normal = pass_[0];
    ledger_.pe_tangential = pass_[1];
  }

  /// The rolling slot's terms (rolling_stage.h), after the step's state energies: its running
  /// dissipation, its springs' energy and the coupling its springs add this step.
  void set_rolling(double diss, double pe, double coupling_of_step) {
    ledger_.diss_rolling = diss;
    ledger_.pe_rolling = pe;
    ledger_.coupling += coupling_of_step;
  }

  const EnergyLedger* view() const { return &ledger_; }
  const EnergyLedger& totals() const { return ledger_; }

 private:
  EnergyLedger ledger_;
  std::array<double, 2> pass_{};  // this pass's pe_normal, pe_tangential
  double wall_power_ = 0.0;       // the walls' power at the last pass
  std::vector<std::array<double, 5>> partials5_;
  std::vector<std::array<double, 2>> partials2_;
};

/// A record's viscous powers with the current velocities (vr the relative velocity, vt the
/// tangential velocity at its last geometry) and its trapezoids dt/2 (P(t - dt) + P(t)); the
/// powers are kept for the next step.
template <class L>
DEMV_INLINE std::pair<L, L> viscous_powers(const L& f_normal, const V3<L>& n, const V3<L>& f_tangential, const V3<L>& vr,
                                           const V3<L>& vt) {
  return {-f_normal * dot(vr, n), -dot(f_tangential, vt)};
}

}  // namespace demv
