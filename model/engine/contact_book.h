// contact_book.h — what happens to a contact after its forces are known: its
// record from first touch to separation, the contact samples of the step and
// the energy ledger (model/MODEL.md §5). Written once, hosted by the stepper
// (forces from the kernel) and by the replay of a reference code's run
// (forces recovered from the code's dumps), so both book the same way.
//
// Per contact and evaluation (book):
//   pe_normal     += U(delta)                      (the normal slot's potential)
//   pe_tangential += |F_e|^2 / (2 k_t)
//   coupling      += -|F_prev|^2/2 (1/k_t - 1/k_t,prev)          (history update steps)
//   diss_friction += -1/2 (F_start + F_e) . (v_t dt - ds_el)      (tangential_ledger.h)
// A contact not evaluated in a pass has separated (end_broken):
//   lost_at_separation += |F_prev|^2/(2 k_t,prev) - 1/2 F_prev . (v_t dt)
//   (the spring's energy less the work its last force still does until the
//   next half kick of velocity Verlet), and the last viscous power counts half
//   a step more. Viscous power P = -F_visc . v_c with the full-step velocities,
//   trapezoidal rule (book_viscous); state energies from the full step
//   (update_state_energy).
// Episode times are the zero crossings of the overlap, interpolated linearly
// between the steps on either side.
//
// Records live in slots of one vector (reused after separation); a host keeps
// each contact's slot (the stepper, per candidate pair) or finds it by its pair
// (`touch`, the replay). `settle` touches one record and its episode only, so
// contacts can be evaluated in parallel; `add`, `open` and `end_broken` run in
// a fixed order (first touch, then candidate order) so the sums do not depend
// on the threads.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "../kernel/contact_frame.h"
#include "../kernel/inline.h"
#include "../kernel/energy_ledger.h"
#include "../kernel/normal_force.h"
#include "../kernel/tangential_ledger.h"
#include "../kernel/tangential_slot.h"
#include "../kernel/tangential_stiffness.h"
#include "features.h"
#include "observer.h"
#include "scene.h"

namespace demv {

template <std::size_t HistorySize, unsigned F>
class ContactBook {
  static constexpr bool kUseLedger = has(F, kLedger);
  static constexpr bool kUseRotation = has(F, kRotation);

  struct PendingViscous {
    V3<double> n{};
    double arm_i = 0.0, arm_j = 0.0;  // radii in the relative rotational velocity
    double f_normal = 0.0;  // applied normal damping force along n
    V3<double> f_tangential{};
    double power_normal = 0.0;  // viscous power at the last full step
    double power_tangential = 0.0;
  };
  /// What the ledger keeps of a contact between steps.
  struct LedgerState {
    V3<double> f_prev{};  // elastic tangential force at the last step's end
    double kt_prev = 0.0;
    PendingViscous pending;
  };
  struct NoLedgerState {};

 public:
  struct Record {
    std::array<double, HistorySize> history{};
    std::size_t i = 0;
    long j = 0;  // particle index, or -1 - wall
    bool open = false;
    double last_overlap = 0.0;
    std::size_t episode = 0;
    [[no_unique_address]] std::conditional_t<kUseLedger, LedgerState, NoLedgerState> ls;  // ledger only
  };

  explicit ContactBook(Scene& scene) : s_(scene) {}

  /// A new force evaluation of every contact starts.
  void begin_pass() {
    ++pass_;
    samples_.clear();
    pe_normal_pass_ = 0.0;
    pe_tangential_pass_ = 0.0;
  }

  /// No record (a candidate pair that has not touched yet).
  static constexpr std::int32_t kNoRecord = -1;

  /// True when `slot` is the open record of contact (i, j) (thread-safe).
  bool holds(std::int32_t slot, std::size_t i, long j) const {
    if (slot < 0) return false;
    const Record& r = records_[static_cast<std::size_t>(slot)];
    return r.open && r.i == i && r.j == j;
  }
  Record& at(std::int32_t slot) { return records_[static_cast<std::size_t>(slot)]; }

  /// The episode of a record evaluated before it is opened (none yet).
  static constexpr std::size_t kNoEpisode = std::numeric_limits<std::size_t>::max();

  /// The record's episode when it is among the first kMaxKeptEpisodes, else null.
  ContactEpisode* kept_episode(const Record& rec) {
    return rec.episode < episodes_.size() ? &episodes_[rec.episode] : nullptr;
  }

  /// Room for n records at once without growing by doubling (n: the candidate
  /// contacts, at least as many as can touch together).
  void reserve(std::size_t n) {
    records_.reserve(n);
    seen_.reserve(n);
  }

  /// Opens the record of contact (i, j) at its first touch and returns its
  /// slot (not thread-safe: it may grow the storage and the episode list).

  std::int32_t open(std::size_t i, long j, double time, bool update_history) {
    std::int32_t slot;
    if (!free_.empty()) {
      slot = free_.back();
      free_.pop_back();
    } else {
      slot = static_cast<std::int32_t>(records_.size());
      records_.emplace_back();
      seen_.push_back(-1);
    }
    Record& rec = records_[static_cast<std::size_t>(slot)];
    rec = Record{};
    seen_[static_cast<std::size_t>(slot)] = -1;
    rec.i = i;
    rec.j = j;
    rec.open = true;
    ContactEpisode e;
    e.i = s_.particles[i].id;
    e.j = j < 0 ? static_cast<int>(j) : s_.particles[static_cast<std::size_t>(j)].id;
    e.start_time = time;
    if (update_history) {
      const double before = overlap_at(i, j, 1.0);
      if (before <= 0.0) e.start_time = crossing_time(time, before, overlap_at(i, j, 0.0));
    }
    rec.episode = episode_count_++;
    if (rec.episode < kMaxKeptEpisodes) episodes_.push_back(e);
    open_.push_back(slot);
    return slot;
  }

  /// Opens the record of contact (i, j) whose first evaluation `evaluated`
  /// already holds, made on a fresh record with episode kNoEpisode (a host that
  /// evaluates new contacts before it opens them in order): the history and
  /// ledger state move in, the episode takes the evaluation's extremes. The same
  /// record as opening first and evaluating after.
  std::int32_t open_evaluated(std::size_t i, long j, double time, bool update_history, const Record& evaluated,
                              double overlap, double f_normal) {
    const std::int32_t slot = open(i, j, time, update_history);
    Record& rec = at(slot);
    rec.history = evaluated.history;
    rec.ls = evaluated.ls;
    mark(slot, overlap);
    note_extremes(rec, overlap, f_normal);
    return slot;
  }

  /// The contact in `slot` is evaluated in this pass (thread-safe: touches its own entries only).
  void mark(std::int32_t slot, double overlap) {
    records_[static_cast<std::size_t>(slot)].last_overlap = overlap;
    seen_[static_cast<std::size_t>(slot)] = pass_;
  }

  /// The record of contact (i, j), found by its pair (j < 0: wall -1 - j),
  /// opened at its first touch: for hosts without their own slots (the replay).
  Record& touch(std::size_t i, long j, double overlap, double time, bool update_history) {
    auto [it, inserted] = keyed_.try_emplace(key(i, j), kNoRecord);
    if (inserted) it->second = open(i, j, time, update_history);
    mark(it->second, overlap);
    return at(it->second);
  }

  /// Calls fn(slot, i, j) for every open record, in order of first touch.
  template <class Fn>
  void for_each_open(Fn&& fn) const {
    for (const std::int32_t slot : open_) {
      const Record& r = records_[static_cast<std::size_t>(slot)];
      fn(slot, r.i, r.j);
    }
  }

  /// The ledger terms of one evaluated contact, summed by `add` in a fixed order.
  struct LedgerIncrement {
    double pe_normal = 0.0;
    double pe_tangential = 0.0;
    double coupling = 0.0;
    double friction = 0.0;
    bool history_update = false;
  };

  /// What one evaluated contact leaves in its own record and episode: the
  /// ledger's state for the next step and the extremes; returns its ledger
  /// terms. Thread-safe: touches `rec` and its episode only.
  LedgerIncrement settle(Record& rec, const ContactFrame<double>& frame, const ContactArms<double>& arms,
                         const NormalResult<double>& nr, double kt, const TangentialOutput<double>& to,
                         const V3<double>& vt, bool update_history) {
    LedgerIncrement inc;
    if constexpr (kUseLedger) {
      inc.pe_normal = nr.potential();
      inc.pe_tangential = spring_energy(to.f_elastic, kt);
      inc.history_update = update_history;
      if (update_history) {
        inc.coupling = coupling_increment(squared_norm(rec.ls.f_prev), rec.ls.kt_prev, kt);
        inc.friction = friction_increment(to.f_start, to.f_elastic, vt, s_.dt, kt);
      }
      rec.ls.f_prev = to.f_elastic;
      rec.ls.kt_prev = kt;
      PendingViscous& pv = rec.ls.pending;
      pv.n = frame.n;
      pv.arm_i = arms.velocity_i;
      pv.arm_j = arms.velocity_j;
      pv.f_normal = nr.f_damping;
      pv.f_tangential = to.f_viscous;
    } else {
      (void)arms;
      (void)kt;
      (void)vt;
      (void)update_history;
    }
    note_extremes(rec, frame.overlap, nr.f_total);
    return inc;
  }

  /// The episode's largest overlap and normal force so far (thread-safe: its own episode).
  void note_extremes(const Record& rec, double overlap, double f_normal) {
    if (ContactEpisode* e = kept_episode(rec)) {
      e->max_overlap = std::max(e->max_overlap, overlap);
      e->max_normal_force = std::max(e->max_normal_force, f_normal);
    }
  }

  /// Adds one contact's ledger terms (call in the order of the contacts).
  void add(const LedgerIncrement& inc) {
    if constexpr (kUseLedger) {
      pe_normal_pass_ += inc.pe_normal;
      pe_tangential_pass_ += inc.pe_tangential;
      if (inc.history_update) {
        ledger_.coupling += inc.coupling;
        ledger_.diss_friction += inc.friction;
      }
    } else {
      (void)inc;
    }
  }

  ContactSample sample(std::size_t i, long j, const ContactFrame<double>& frame, const NormalResult<double>& nr,
                       const TangentialOutput<double>& to) const {
    ContactSample cs;
    cs.i = s_.particles[i].id;
    cs.j = j < 0 ? static_cast<int>(j) : s_.particles[static_cast<std::size_t>(j)].id;
    cs.overlap = frame.overlap;
    cs.fn = nr.f_total;
    cs.ft = eigen(to.force);
    cs.fe = eigen(to.f_elastic);
    cs.lambda = to.lambda;
    cs.state = to.state;
    return cs;
  }
  void add_sample(const ContactSample& cs) { samples_.push_back(cs); }

  /// Books one evaluated contact: settle, add, and its sample.
  void book(Record& rec, std::size_t i, long j, const ContactFrame<double>& frame, const ContactArms<double>& arms,
            const NormalResult<double>& nr, double kt, const TangentialOutput<double>& to, const V3<double>& vt,
            bool update_history) {
    add(settle(rec, frame, arms, nr, kt, to, vt, update_history));
    add_sample(sample(i, j, frame, nr, to));
  }

  /// end_broken for a host that knows how many distinct open records it
  /// evaluated in this pass: when that is every open record, none has separated
  /// and the records are not scanned.
  void end_broken(double time, std::size_t evaluated) {
    if (evaluated == open_.size()) return;
    end_broken(time);
  }

  /// Contacts not evaluated in this pass have separated: their history is
  /// dropped, the spring energy it held booked as lost_at_separation.
  /// Particle velocities are those of the force evaluation (half step).
  void end_broken(double time) {
    // most passes break nothing: look in parallel first (a flag, no sum)
    const auto n_open = static_cast<std::ptrdiff_t>(open_.size());
    const int threads = std::max(1, s_.threads);
    bool any_broken = false;
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1) reduction(|| : any_broken)
    for (std::ptrdiff_t k = 0; k < n_open; ++k)
      any_broken = any_broken || seen_[static_cast<std::size_t>(open_[static_cast<std::size_t>(k)])] != pass_;
    if (!any_broken) return;
    std::size_t kept = 0;
    for (std::size_t k = 0; k < open_.size(); ++k) {
      const std::int32_t slot = open_[k];
      Record& rec = at(slot);
      if (seen_[static_cast<std::size_t>(slot)] == pass_) {
        open_[kept++] = slot;
        continue;
      }
      const std::size_t i = rec.i;
      const long j = rec.j;
      if constexpr (kUseLedger) {
        const V3<double> du = s_.dt * tangential_velocity(i, j, rec.ls.pending);
        ledger_.lost_at_separation += spring_energy(rec.ls.f_prev, rec.ls.kt_prev) - 0.5 * dot(rec.ls.f_prev, du);
        ledger_.diss_normal += 0.5 * s_.dt * rec.ls.pending.power_normal;
        ledger_.diss_tangential += 0.5 * s_.dt * rec.ls.pending.power_tangential;
      }
      if (ContactEpisode* e = kept_episode(rec)) e->end_time = crossing_time(time, rec.last_overlap, overlap_at(i, j, 0.0));
      rec.open = false;
      free_.push_back(slot);
      if (!keyed_.empty()) keyed_.erase(key(i, j));
    }
    open_.resize(kept);
  }

  /// Viscous power of this step's forces with the full-step velocities,
  /// integrated by the trapezoidal rule (nothing is booked at set-up).
  void book_viscous(bool setup) {
    if constexpr (kUseLedger) {
      const auto n_open = static_cast<std::ptrdiff_t>(open_.size());
      const int threads = std::max(1, s_.threads);
      if (threads == 1) {  // one pass: each record's increments added as they come, in order of first touch
        for (const std::int32_t slot : open_) {
          const std::pair<double, double> inc = viscous_step(at(slot));
          if (!setup) add_viscous(inc);
        }
        return;
      }
      // each record's powers and increments in parallel, summed in order of first touch
      viscous_increments_.resize(open_.size());
#pragma omp parallel for schedule(static) num_threads(threads)
      for (std::ptrdiff_t k = 0; k < n_open; ++k)
        viscous_increments_[static_cast<std::size_t>(k)] = viscous_step(at(open_[static_cast<std::size_t>(k)]));
      if (!setup)
        for (const auto& inc : viscous_increments_) add_viscous(inc);
    } else {
      (void)setup;
    }
  }

  /// book_viscous for a host whose threads each evaluated their own records:
  /// slots_of(r, visit) calls visit(slot) for every open record thread r
  /// evaluated (all threads together: every open record once). Each record's
  /// step runs on that thread; the increments add up in order of first touch,
  /// as in book_viscous.
  template <class SlotsOf>
  void book_viscous_by(bool setup, int threads, SlotsOf&& slots_of) {
    if constexpr (kUseLedger) {
      viscous_by_slot_.resize(records_.size());
#pragma omp parallel for schedule(static, 1) num_threads(threads)
      for (int r = 0; r < threads; ++r)
        slots_of(r, [&](std::int32_t slot) { viscous_by_slot_[static_cast<std::size_t>(slot)] = viscous_step(at(slot)); });
      if (!setup)
        for (const std::int32_t slot : open_) add_viscous(viscous_by_slot_[static_cast<std::size_t>(slot)]);
    } else {
      (void)setup;
      (void)threads;
      (void)slots_of;
    }
  }

  /// Kinetic, gravitational and spring energies of the full step.
  void update_state_energy() {
    if constexpr (!kUseLedger) return;
    double ke_t = 0.0, ke_r = 0.0, pe_g = 0.0;
    for (const Particle& p : s_.particles) {
      ke_t += 0.5 * p.mass * p.v.squaredNorm();
      if constexpr (kUseRotation) ke_r += 0.5 * p.inertia() * p.w.squaredNorm();
      if constexpr (has(F, kGravity)) pe_g -= p.mass * s_.gravity.dot(p.x);
    }
    ledger_.ke_trans = ke_t;
    ledger_.ke_rot = ke_r;
    ledger_.pe_grav = pe_g;
    ledger_.pe_normal = pe_normal_pass_;
    ledger_.pe_tangential = pe_tangential_pass_;
  }

  void publish(StepObserver& observer, long step) const { publish(observer, step, s_.particles); }
  /// The same with the particles a host shows (in input order; empty when the
  /// observer does not read them at this step: StepObserver::wants_particles).
  void publish(StepObserver& observer, long step, std::span<const Particle> particles) const {
    StepView view;
    view.step = step;
    view.time = static_cast<double>(step) * s_.dt;
    view.particles = particles;
    view.contacts = samples_;
    view.ledger = kUseLedger ? &ledger_ : nullptr;
    observer.on_step(view);
  }

  /// The run's result; the episodes move into it (the book is done).
  RunResult result() {
    RunResult r;
    r.episodes = std::move(episodes_);
    r.episode_count = episode_count_;
    r.ledger = kUseLedger;
    r.features = F;
    if constexpr (kUseLedger) r.final_ledger = ledger_;
    return r;
  }

  /// One number per contact (i, j) (j < 0: wall -1 - j), for maps from contacts.
  static std::uint64_t key(std::size_t i, long j) {
    return (static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint32_t>(static_cast<std::int32_t>(j));
  }

 private:

  /// Overlap of pair (i, j) `back` steps earlier, from x(t - back dt) = x(t) - back dt v
  /// (exact one step back while v holds the half-step velocity of force time).
  double overlap_at(std::size_t i, long j, double back) const {
    const Particle& pi = s_.particles[i];
    const Vec3 xi = pi.x - back * s_.dt * pi.v;
    if (j < 0) {
      const Wall& w = s_.walls[static_cast<std::size_t>(-j - 1)];
      return pi.radius - (xi - w.point).dot(w.normal);
    }
    const Particle& pj = s_.particles[static_cast<std::size_t>(j)];
    Vec3 d = xi - (pj.x - back * s_.dt * pj.v);
    if constexpr (has(F, kPeriodic)) d = s_.domain.nearest(d);
    return pi.radius + pj.radius - d.norm();
  }

  /// A record's viscous powers with the current velocities (kept for the next
  /// step) and its trapezoids dt/2 (P(t - dt) + P(t)), normal and tangential.
  std::pair<double, double> viscous_step(Record& rec) const {
    const Vec3 zero = Vec3::Zero();
    const double half_dt = 0.5 * s_.dt;
    const std::size_t i = rec.i;
    const long j = rec.j;
    PendingViscous& pv = rec.ls.pending;
    const Particle& pi = s_.particles[i];
    const V3<double> vr = v3(pi.v - (j < 0 ? zero : s_.particles[static_cast<std::size_t>(j)].v));
    const double p_normal = -pv.f_normal * dot(vr, pv.n);
    const double p_tangential = -dot(pv.f_tangential, tangential_velocity(i, j, pv));
    const std::pair<double, double> inc{half_dt * (pv.power_normal + p_normal),
                                        half_dt * (pv.power_tangential + p_tangential)};
    pv.power_normal = p_normal;
    pv.power_tangential = p_tangential;
    return inc;
  }

  /// Books one record's viscous trapezoids (normal, tangential).
  void add_viscous(const std::pair<double, double>& inc) {
    ledger_.diss_normal += inc.first;
    ledger_.diss_tangential += inc.second;
  }

  /// Time at which the overlap crossed zero between the previous step and this one.
  double crossing_time(double time, double before, double now) const {
    return time - s_.dt + s_.dt * before / (before - now);
  }

  /// Relative tangential velocity at contact (i, j) with the current particle
  /// velocities and the contact geometry of the last evaluation.
  DEMV_INLINE V3<double> tangential_velocity(std::size_t i, long j, const PendingViscous& pv) const {
    const Vec3 zero = Vec3::Zero();
    const Particle& pi = s_.particles[i];
    const bool wall = j < 0;
    const Particle* pj = wall ? nullptr : &s_.particles[static_cast<std::size_t>(j)];
    const V3<double> vr = v3(pi.v - (wall ? zero : pj->v));
    V3<double> wr{};
    if constexpr (kUseRotation) wr = v3(pv.arm_i * pi.w + (wall ? zero : Vec3(pv.arm_j * pj->w)));
    return (vr - dot(vr, pv.n) * pv.n) - cross(wr, pv.n);
  }

  Scene& s_;
  std::vector<Record> records_;                            // by slot
  std::vector<long> seen_;                                 // by slot: the pass that last evaluated it
  std::vector<std::pair<double, double>> viscous_increments_;  // by open record: this step's trapezoids
  std::vector<std::pair<double, double>> viscous_by_slot_;     // by slot: this step's trapezoids (book_viscous_by)
  std::vector<std::int32_t> free_;                         // slots of closed records, reused last-in first-out
  std::vector<std::int32_t> open_;                         // slots of the open records, in order of first touch
  std::unordered_map<std::uint64_t, std::int32_t> keyed_;  // (i, j) -> slot, for `touch` only
  std::vector<ContactSample> samples_;
  std::vector<ContactEpisode> episodes_;  // the first kMaxKeptEpisodes (observer.h)
  std::size_t episode_count_ = 0;
  EnergyLedger ledger_;
  double pe_normal_pass_ = 0.0;
  double pe_tangential_pass_ = 0.0;
  long pass_ = 0;
};

}  // namespace demv
