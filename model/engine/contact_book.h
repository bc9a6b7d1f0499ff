// contact_book.h — what happens to a contact after its forces are known: its
// record from first touch to separation, the contact samples of the step and
// the energy ledger (model/MODEL.md §5). Written once, hosted by the stepper
// (forces from the kernel) and by the replay of a reference code's run
// (forces recovered from the code's dumps), so both book the same way.
//
// The energy ledger is its own type (contact_ledger.h: its terms and what it
// keeps of each contact); the book holds it, empty when the scene has none, and
// calls it at each contact's evaluation, separation and viscous step.
// A contact not evaluated in a pass has separated (end_broken). The viscous
// step (book_viscous) runs in lanes over the open contacts, in order of first touch.
// Episode times are the zero crossings of the overlap, interpolated linearly
// between the steps on either side.
//
// Records live in slots of one vector (reused after separation); a host keeps
// each contact's slot (the stepper, per candidate pair) or finds it by its pair
// (`touch`, the replay). Evaluating a contact touches its record and its episode
// only, so contacts can be evaluated in parallel; the host hands the pass's
// ledger terms over in candidate order (add_pass), `open` and `end_broken` run in
// a fixed order (first touch, then candidate order), so the sums do not depend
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
#include "contact_ledger.h"
#include "features.h"
#include "observer.h"
#include "scene.h"

namespace demv {

/// A contact's record from first touch to separation: its model's history, its pair, its
/// episode and what the ledger keeps of it (nothing without the ledger).
template <std::size_t HistorySize, bool WithLedger>
struct ContactRecord {
  std::array<double, HistorySize> history{};
  std::size_t i = 0;
  long j = 0;  // particle index, or -1 - wall
  bool open = false;
  double last_overlap = 0.0;  // at the last evaluation
  long seen = -1;             // the pass that last evaluated it
  // the episode's extremes so far (written into the episode when it ends, or at the run's end)
  double max_overlap = 0.0;
  double max_normal_force = 0.0;
  std::size_t episode = 0;
  std::int32_t* owner = nullptr;  // the host's slot of it (a stepper's candidate), cleared when it closes
  [[no_unique_address]] typename ContactLedger<WithLedger>::RecordState ls;  // the ledger's, empty without it

  /// Evaluated in `pass` with this overlap and normal force (thread-safe: the record's own fields).
  void mark(long pass, double overlap, double f_normal) {
    last_overlap = overlap;
    seen = pass;
    max_overlap = std::max(max_overlap, overlap);
    max_normal_force = std::max(max_normal_force, f_normal);
  }
};

template <std::size_t HistorySize, unsigned F>
class ContactBook {
  static constexpr bool kUseRotation = has(F, kRotation);

 public:
  using Ledger = ContactLedger<has(F, kLedger)>;

  using Record = ContactRecord<HistorySize, has(F, kLedger)>;

  explicit ContactBook(Scene& scene) : s_(scene) {}

  /// A new force evaluation of every contact starts.
  void begin_pass() {
    ++pass_;
    samples_.clear();
    ledger_.begin_pass();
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
  const Record& at(std::int32_t slot) const { return records_[static_cast<std::size_t>(slot)]; }

  /// The episode of a record evaluated before it is opened (none yet).
  static constexpr std::size_t kNoEpisode = std::numeric_limits<std::size_t>::max();

  /// The record's episode when it is among the first kMaxKeptEpisodes, else null.
  ContactEpisode* kept_episode(const Record& rec) {
    return rec.episode < episodes_.size() ? &episodes_[rec.episode] : nullptr;
  }

  /// Room for n records at once without growing by doubling (n: the candidate
  /// contacts, at least as many as can touch together).
  void reserve(std::size_t n) { records_.reserve(n); }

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
    }
    Record& rec = records_[static_cast<std::size_t>(slot)];
    rec = Record{};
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
  std::int32_t open_evaluated(std::size_t i, long j, double time, bool update_history, const Record& evaluated) {
    const std::int32_t slot = open(i, j, time, update_history);
    Record& rec = at(slot);
    rec.history = evaluated.history;
    rec.ls = evaluated.ls;
    rec.last_overlap = evaluated.last_overlap;
    rec.seen = pass_;
    rec.max_overlap = evaluated.max_overlap;
    rec.max_normal_force = evaluated.max_normal_force;
    return slot;
  }

  /// The pass under way (Record::mark).
  long pass() const { return pass_; }

  /// The contact in `slot` is evaluated in this pass with this overlap and normal force
  /// (thread-safe: touches its own record only).
  void mark(std::int32_t slot, double overlap, double f_normal) {
    records_[static_cast<std::size_t>(slot)].mark(pass_, overlap, f_normal);
  }

  /// The record of contact (i, j), found by its pair (j < 0: wall -1 - j),
  /// opened at its first touch: for hosts without their own slots (the replay).
  Record& touch(std::size_t i, long j, double overlap, double time, bool update_history) {
    auto [it, inserted] = keyed_.try_emplace(key(i, j), kNoRecord);
    if (inserted) it->second = open(i, j, time, update_history);
    at(it->second).last_overlap = overlap;  // book() marks it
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

  /// The record's extremes into its episode (when it ends, or at the run's end).
  void write_extremes(const Record& rec) {
    if (ContactEpisode* e = kept_episode(rec)) {
      e->max_overlap = rec.max_overlap;
      e->max_normal_force = rec.max_normal_force;
    }
  }

  Ledger& ledger() { return ledger_; }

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

  /// Books one evaluated contact for a host that evaluates one contact at a time (the replay):
  /// the ledger's terms (summed in the order of the calls by add_pass_terms), the record's
  /// state, the episode's extremes and the sample.
  void book(Record& rec, std::size_t i, long j, const ContactFrame<double>& frame, const ContactArms<double>& arms,
            const NormalResult<double>& nr, double kt, const TangentialOutput<double>& to, const V3<double>& vt,
            bool update_history, double wall_power = 0.0) {
    const typename Ledger::template Terms<double> t =
        Ledger::terms(nr, to, kt, rec_f_prev(rec), rec_kt_prev(rec), vt, s_.dt, update_history);
    pass_terms_.push_back(Ledger::pass_terms(t, 0));
    pass_terms_.back()[4] = wall_power;
    Ledger::settle(rec.ls, 0, frame, arms, nr, to, kt);
    rec.mark(pass_, frame.overlap, nr.f_total);
    add_sample(sample(i, j, frame, nr, to));
  }
  /// The terms book() collected, into the ledger (once per pass, after the contacts).
  void add_pass_terms(bool update_history) {
    ledger_.add_pass(pass_terms_.size(), [&](std::size_t k) { return pass_terms_[k]; }, update_history, 1, s_.dt);
    pass_terms_.clear();
  }
  /// The ledger state a record carries into its evaluation (zero without the ledger).
  static V3<double> rec_f_prev(const Record& rec) {
    if constexpr (Ledger::kOn) return rec.ls.f_prev;
    else return V3<double>{};
  }
  static double rec_kt_prev(const Record& rec) {
    if constexpr (Ledger::kOn) return rec.ls.kt_prev;
    else return 0.0;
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
      any_broken = any_broken || records_[static_cast<std::size_t>(open_[static_cast<std::size_t>(k)])].seen != pass_;
    if (!any_broken) return;
    std::size_t kept = 0;
    for (std::size_t k = 0; k < open_.size(); ++k) {
      const std::int32_t slot = open_[k];
      Record& rec = at(slot);
      if (rec.seen == pass_) {
        open_[kept++] = slot;
        continue;
      }
      const std::size_t i = rec.i;
      const long j = rec.j;
      if constexpr (Ledger::kOn) ledger_.separate(rec.ls, tangential_velocity(i, j, rec.ls), s_.dt);
      write_extremes(rec);
      if (rec.owner) *rec.owner = kNoRecord;
      if (ContactEpisode* e = kept_episode(rec)) e->end_time = crossing_time(time, rec.last_overlap, overlap_at(i, j, 0.0));
      rec.open = false;
      free_.push_back(slot);
      if (!keyed_.empty()) keyed_.erase(key(i, j));
    }
    open_.resize(kept);
  }

  /// Viscous power of this step's forces with the full-step velocities, integrated by the
  /// trapezoidal rule (nothing is booked at set-up): each open record's step in lanes, the
  /// trapezoids summed in order of first touch (blocked_sum.h; threads share the records).
  void book_viscous(bool setup) {
    if constexpr (Ledger::kOn) {
      const std::size_t n = open_.size();
      viscous_terms_.resize(n);
      const int threads = std::max(1, s_.threads);
      const auto groups = static_cast<std::ptrdiff_t>((n + kLaneWidth - 1) / kLaneWidth);
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1 && n > kSumBlock)
      for (std::ptrdiff_t g = 0; g < groups; ++g) viscous_lanes(static_cast<std::size_t>(g) * kLaneWidth);
      if (!setup) ledger_.add_viscous(n, [&](std::size_t k) { return viscous_terms_[k]; }, threads);
    } else {
      (void)setup;
    }
  }

  /// Kinetic, gravitational and spring energies of the full step (the particles' sums in their
  /// order, blocked_sum.h).
  void update_state_energy() {
    if constexpr (Ledger::kOn) {
      std::array<double, 3> sums = {0.0, 0.0, 0.0};
      blocked_sum(
          sums, s_.particles.size(),
          [&](std::size_t k) {
            const Particle& p = s_.particles[k];
            std::array<double, 3> t = {0.5 * p.mass * p.v.squaredNorm(), 0.0, 0.0};
            if constexpr (kUseRotation) t[1] = 0.5 * p.inertia() * p.w.squaredNorm();
            if constexpr (has(F, kGravity)) t[2] = -(p.mass * s_.gravity.dot(p.x));
            return t;
          },
          std::max(1, s_.threads), state_partials_);
      ledger_.set_state(sums[0], sums[1], sums[2]);
    }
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
    view.ledger = ledger_.view();
    observer.on_step(view);
  }

  /// The run's result; the episodes move into it (the book is done).
  RunResult result() {
    for (const std::int32_t slot : open_) write_extremes(at(slot));
    RunResult r;
    r.episodes = std::move(episodes_);
    r.episode_count = episode_count_;
    r.ledger = Ledger::kOn;
    r.features = F;
    if constexpr (Ledger::kOn) r.final_ledger = ledger_.totals();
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
      if (w.moving()) return pi.radius - (xi - (w.point - back * s_.dt * w.velocity)).dot(w.normal);
      return pi.radius - (xi - w.point).dot(w.normal);
    }
    const Particle& pj = s_.particles[static_cast<std::size_t>(j)];
    Vec3 d = xi - (pj.x - back * s_.dt * pj.v);
    if constexpr (has(F, kPeriodic)) d = s_.domain.nearest(d);
    return pi.radius + pj.radius - d.norm();
  }

  /// The viscous step of the open records [k0, k0 + kLaneWidth) (fewer at the end): their powers
  /// with the current velocities (kept for the next step) and their trapezoids dt/2 (P(t - dt) +
  /// P(t)), normal and tangential, into viscous_terms_.
  void viscous_lanes(std::size_t k0) {
    using L = Lanes;
    const std::size_t n = std::min(kLaneWidth, open_.size() - k0);
    std::array<Record*, kLaneWidth> rec{};
    for (std::size_t k = 0; k < kLaneWidth; ++k) rec[k] = &at(open_[k0 + std::min(k, n - 1)]);
    const auto of = [&](auto get) { return L([&](auto k) { return get(*rec[k]); }); };
    const auto of3 = [&](auto get) {
      return V3<L>(of([&](const Record& r) { return get(r).x; }), of([&](const Record& r) { return get(r).y; }),
                   of([&](const Record& r) { return get(r).z; }));
    };
    const auto& ps = s_.particles;
    // each lane's j velocities, chosen once (no branch in the gathers): a wall's velocity is its
    // surface's (zero at rest: vi - 0 is vi, bit for bit); its rotation, particle i's, is masked to
    // zero (as the scalar step takes it)
    std::array<const Vec3*, kLaneWidth> vj_of{}, wj_of{};
    for (std::size_t k = 0; k < kLaneWidth; ++k) {
      const Record& r = *rec[k];
      const bool on_wall = r.j < 0;
      const Particle& pj = ps[on_wall ? r.i : static_cast<std::size_t>(r.j)];
      vj_of[k] = on_wall ? &s_.walls[static_cast<std::size_t>(-r.j - 1)].velocity : &pj.v;
      wj_of[k] = &pj.w;
    }
    const auto at3 = [&](const std::array<const Vec3*, kLaneWidth>& p) {
      return V3<L>(L([&](auto k) { return (*p[k])[0]; }), L([&](auto k) { return (*p[k])[1]; }),
                   L([&](auto k) { return (*p[k])[2]; }));
    };
    const V3<L> vi = of3([&](const Record& r) { return v3(ps[r.i].v); });
    const V3<L> vr = vi - at3(vj_of);
    const V3<L> n3 = of3([](const Record& r) { return r.ls.n; });
    V3<L> wr{};
    if constexpr (kUseRotation) {
      const Mask<L> wall = L([&](auto k) { return rec[k]->j < 0 ? 1.0 : 0.0; }) > 0.5;
      const L arm_i = of([](const Record& r) { return r.ls.arm_i; });
      const L arm_j = of([](const Record& r) { return r.ls.arm_j; });
      wr = arm_i * of3([&](const Record& r) { return v3(ps[r.i].w); }) +
           select(wall, zero3<L>(), V3<L>(arm_j * at3(wj_of)));
    }
    const V3<L> vt = (vr - dot(vr, n3) * n3) - cross(wr, n3);
    const auto [p_normal, p_tangential] = viscous_powers(of([](const Record& r) { return r.ls.f_normal; }), n3,
                                                         of3([](const Record& r) { return r.ls.f_tangential; }), vr, vt);
    const double half_dt = 0.5 * s_.dt;
    const L inc_normal = half_dt * (of([](const Record& r) { return r.ls.power_normal; }) + p_normal);
    const L inc_tangential = half_dt * (of([](const Record& r) { return r.ls.power_tangential; }) + p_tangential);
    for (std::size_t k = 0; k < n; ++k) {
      viscous_terms_[k0 + k] = {inc_normal[k], inc_tangential[k]};
      rec[k]->ls.power_normal = p_normal[k];
      rec[k]->ls.power_tangential = p_tangential[k];
    }
  }

  /// Time at which the overlap crossed zero between the previous step and this one.
  double crossing_time(double time, double before, double now) const {
    return time - s_.dt + s_.dt * before / (before - now);
  }

  /// Relative tangential velocity at contact (i, j) with the current particle
  /// velocities and the contact geometry of the last evaluation.
  DEMV_INLINE V3<double> tangential_velocity(std::size_t i, long j, const typename Ledger::RecordState& pv) const {
    const Vec3 zero = Vec3::Zero();
    const Particle& pi = s_.particles[i];
    const bool wall = j < 0;
    const Particle* pj = wall ? nullptr : &s_.particles[static_cast<std::size_t>(j)];
    const V3<double> vr = v3(pi.v - (wall ? s_.walls[static_cast<std::size_t>(-j - 1)].velocity : pj->v));
    V3<double> wr{};
    if constexpr (kUseRotation) wr = v3(pv.arm_i * pi.w + (wall ? zero : Vec3(pv.arm_j * pj->w)));
    return (vr - dot(vr, pv.n) * pv.n) - cross(wr, pv.n);
  }

  Scene& s_;
  std::vector<Record> records_;                            // by slot
  std::vector<ViscousTerms> viscous_terms_;  // by open record: this step's trapezoids
  std::vector<PassTerms> pass_terms_;         // book(): the pass's terms, in the order of the calls
  std::vector<std::array<double, 3>> state_partials_;  // blocked sums of the particles' energies
  std::vector<std::int32_t> free_;                         // slots of closed records, reused last-in first-out
  std::vector<std::int32_t> open_;                         // slots of the open records, in order of first touch
  std::unordered_map<std::uint64_t, std::int32_t> keyed_;  // (i, j) -> slot, for `touch` only
  std::vector<ContactSample> samples_;
  std::vector<ContactEpisode> episodes_;  // the first kMaxKeptEpisodes (observer.h)
  std::size_t episode_count_ = 0;
  [[no_unique_address]] Ledger ledger_;
  long pass_ = 0;
};

}  // namespace demv
