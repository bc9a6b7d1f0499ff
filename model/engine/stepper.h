// stepper.h — the loop over particles and contacts, written once.
//
// Velocity Verlet as LIGGGHTS/LAMMPS `fix nve/sphere` (MODEL.md §6):
//   v += dt/2 f/m;  x += dt v;  w += dt/2 t/(0.4 m R^2)      (initial_integrate)
//   forces at x(t+dt) from the half-step velocities             (compute_forces: pairs, walls)
//   f += m g;  v += dt/2 f/m;  w += dt/2 t/(0.4 m R^2)          (final_integrate)
// The set-up evaluation at t = 0 computes forces without advancing the history.
// Each integration step is one pass over the particles: initial_integrate also
// keeps them in the domain, zeroes the force sums and asks the neighbour list
// whether one has moved beyond half the skin; gravity, the last term of every
// force sum, is added where the second half kick reads it.
//
// Energy ledger (MODEL.md §5), when compiled in:
//   viscous power P(t) = -F_visc(t) . v_c(t) is evaluated after final_integrate,
//   the force of the step with the full-step velocity, and integrated by the
//   trapezoidal rule, D(t) += dt/2 (P(t - dt) + P(t)): velocity Verlet changes
//   the kinetic energy by exactly that rule applied to F . v_c (up to a
//   bounded O(dt^2) term), so the ledger closes to O(dt^2) at every step with
//   no drift and no half-step offset; tangential spring, coupling and friction
//   follow tangential_ledger.h; the booking itself is contact_book.h.
//
// Threads (`threads` > 1, OpenMP) give bitwise the results of one thread:
//   1. the candidates are cut into one range per thread (equal shares, whole
//      batches); each thread evaluates its range in candidate order, as the
//      one-thread pass does, and adds each force at once to the particles only
//      its own range touches (their sums start at zero and take their contacts
//      in candidate order, as with one thread); a contact's evaluation writes
//      its own record, its ledger terms and, when a particle is shared with
//      another range, its own outcome slot; a new contact is evaluated on a
//      fresh record (the state opening gives it) and noted; its ledger terms
//      are kept by candidate, and summed after in candidate order by blocks
//      (blocked_sum.h: the blocks fixed by the candidates, not the threads);
//   2. one serial pass in candidate order opens the records of the new
//      contacts (episodes in a fixed order) and moves their evaluation in;
//   3. each shared particle sums its contacts' outcomes in candidate order
//      (pairs by (i, j), then walls); then every particle adds gravity.
// The ledger's viscous step after the second half kick runs each record on the
// thread of its candidate's range, and adds up in order of first touch.
// No floating-point sum depends on how the work is split among threads. One
// thread, and the set-up evaluation (where every contact is new, so the fresh
// records would hold them all a second time), make a single pass instead (evaluate_serially): each contact in
// candidate order is opened if new, evaluated, booked and added to its two
// particles at once, which are the same operations in the same order; its
// ledger terms go into their blocked sum as they come (SparseBlockedSum: the
// same bits, without keeping them by candidate and passing over every candidate after).
//
// Constant per run or per neighbour build, computed once (the same expressions,
// so the same bits as computing them at every use): each particle's half-step
// kicks dt/2 / m and dt/2 / (0.4 m R^2); each candidate's R* and m*.
//
// Both passes take the candidates in batches of kBatch, in stages: the
// frames of the batch (square root and division of |d|), then the normal slot
// and k_t, gamma_t of its touching contacts (three square roots more), then in
// candidate order the history update, the book and the sums. Each stage's
// iterations are independent, so the processor overlaps their square roots and
// divisions, which a single pass over a long chain of dependent ones cannot;
// the arithmetic of each contact and the order of every sum are unchanged.
//
// Memory order: for the run the particles are kept in cell order
// (cell_order.h), which depends on their positions and ids alone, and put
// back in input order at its end; the observer sees them in input order. A
// pair's candidate has as i the particle of smaller id, and the candidates
// and every sum over particles follow the memory order, so the loop walks
// memory nearly in sequence and a run does not depend on the order in which
// the case lists its particles: listed in any order, they give bitwise the
// same run. (Two spheres, or three with two contacts, give the results of
// any order: a + b = b + a in floating point.)
//
// Template parameters: the tangential model T (its history size and arms) and
// the feature set F (features.h); what F leaves out is not compiled.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "../kernel/contact_frame.h"
#include "../kernel/normal_force.h"
#include "../kernel/tangential_stiffness.h"
#include "../kernel/tangential_slot.h"
#include "blocked_sum.h"
#include "cell_order.h"
#include "contact_book.h"
#include "contact_lanes.h"
#include "neighbor_list.h"
#include "rolling_stage.h"
#include "features.h"
#include "observer.h"
#include "scene.h"

namespace demv {

template <class T, unsigned F>
class Stepper {
  static constexpr bool kUseLedger = has(F, kLedger);
  static constexpr bool kUseRotation = has(F, kRotation);
  static constexpr bool kUseWalls = has(F, kWalls);
  static constexpr bool kUseGravity = has(F, kGravity);
  static constexpr bool kUsePeriodic = has(F, kPeriodic);
  using Book = ContactBook<T::history_size, F>;
  using Ledger = typename Book::Ledger;
  using Lanes_ = ContactLanes<T, F & kLaneFeatures>;
  using Batch = typename Lanes_::Batch;
  using Candidate = LaneCandidate;
  /// A particle's half-step kicks: dt/2 / m and dt/2 / I.
  struct Kick {
    double v = 0.0;
    double w = 0.0;
  };
  /// A new contact met by the threaded pass: evaluated on a fresh record (the
  /// state opening gives it, with no episode yet), opened in candidate order after.
  struct Fresh {
    std::size_t k = 0;  // its candidate
    typename Book::Record rec;
  };
  static constexpr int kShared = -1;     // owner_: touched by the candidates of more than one range
  static constexpr int kUntouched = -2;  // owner_: by no candidate
  /// Candidates a batch holds (stepper.h head).
  static constexpr std::size_t kBatch = kContactBatch;
  /// What an evaluated contact applies, kept until a shared particle sums it.
  struct Outcome {
    Vec3 force = Vec3::Zero();  // on i (minus on j)
    Vec3 torque_i = Vec3::Zero();
    Vec3 torque_j = Vec3::Zero();
  };

 public:
  Stepper(Scene& scene, const T& model)
      : s_(scene), model_(model), book_(scene), lanes_(scene, model), neighbors_(scene.skin),
        threads_(std::max(1, scene.threads)), batches_(static_cast<std::size_t>(threads_)),
        moving_walls_(scene.any_moving_wall()), rolling_(scene), rolling_on_(kUseRotation && rolling_.on()) {}

  RunResult run(StepObserver& observer) {
    const double dt = s_.dt;
    arrange_in_memory_order();
    const InputOrderOnExit restore{*this};
    compute_kicks();
    clear_forces();
    compute_forces(/*update_history=*/false, 0.0, observer.wants_contacts(0), /*moved=*/false);
    add_gravity_to_all();
    if constexpr (kUseLedger) {
      book_.book_viscous(/*setup=*/true);
      book_.update_state_energy();
      book_rolling(/*setup=*/true);
    }
    publish(observer, 0);
    double contacts_sum = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (long step = 1; step <= s_.steps; ++step) {
      const bool moved = initial_integrate(step);
      compute_forces(/*update_history=*/true, static_cast<double>(step) * dt, observer.wants_contacts(step), moved);
      final_integrate();
      if constexpr (kUseLedger) {
        book_.book_viscous(/*setup=*/false);
        book_.update_state_energy();
        book_rolling(/*setup=*/false);
      }
      publish(observer, step);
      contacts_sum += static_cast<double>(pair_contacts_ + wall_contacts_);
    }
    RunResult r = book_.result();
    RunPerformance& perf = r.performance;
    perf.loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    perf.threads = threads_;
    perf.particles = static_cast<long>(s_.particles.size());
    perf.contacts_mean = s_.steps > 0 ? contacts_sum / static_cast<double>(s_.steps) : 0.0;
    perf.pair_contacts_final = pair_contacts_;
    perf.wall_contacts_final = wall_contacts_;
    perf.neighbor_builds = neighbors_.builds();
    restore_input_order();
    for (const Particle& p : s_.particles) {
      perf.ke_final += 0.5 * p.mass * p.v.squaredNorm();
      perf.ke_rot_final += 0.5 * p.inertia() * p.w.squaredNorm();
    }
    return r;
  }

 private:
  std::ptrdiff_t particle_count() const { return static_cast<std::ptrdiff_t>(s_.particles.size()); }

  /// The particles into cell order for the run (stepper.h head): memory_of_[k]
  /// is where input particle k is kept, input_of_[m] which one is kept at m.
  void arrange_in_memory_order() {
    const std::size_t n = s_.particles.size();
    input_of_ = cell_order(s_.particles);
    memory_of_.resize(n);
    in_input_order_ = true;
    for (std::size_t m = 0; m < n; ++m) {
      memory_of_[input_of_[m]] = static_cast<std::uint32_t>(m);
      in_input_order_ = in_input_order_ && input_of_[m] == m;
    }
    if (!in_input_order_) permute_in_place(s_.particles, input_of_);
  }
  /// The particles back in input order (at the end of the run, or when it throws).
  void restore_input_order() {
    if (in_input_order_) return;
    permute_in_place(s_.particles, memory_of_);
    in_input_order_ = true;
  }
  struct InputOrderOnExit {
    Stepper& s;
    ~InputOrderOnExit() { s.restore_input_order(); }
  };
  /// The step to the observer, its particles in input order.
  void publish(StepObserver& observer, long step) {
    if (in_input_order_) {
      book_.publish(observer, step, s_.particles);
      return;
    }
    if (!observer.wants_particles(step)) {
      book_.publish(observer, step, {});
      return;
    }
    view_.resize(s_.particles.size());
    for (std::size_t k = 0; k < view_.size(); ++k) view_[k] = s_.particles[memory_of_[k]];
    book_.publish(observer, step, view_);
  }

  /// Every particle's half-step kicks, once per run (mass and radius do not change).
  void compute_kicks() {
    const double dtf = 0.5 * s_.dt;
    kicks_.resize(s_.particles.size());
    for (std::size_t k = 0; k < s_.particles.size(); ++k) {
      const Particle& p = s_.particles[k];
      kicks_[k].v = dtf / p.mass;
      kicks_[k].w = dtf / kInertiaFactor / (p.radius * p.radius * p.mass);
    }
  }

  /// The first half kick and the drift, in one pass over the particles that
  /// also keeps them in the domain (periodic axes: back into the box; bounded
  /// axes: leaving is an error, thrown after the pass), zeroes their force sums
  /// for the pass to come, and tells whether one has moved more than half the
  /// neighbour skin since the last build (the list is rebuilt then).
  bool initial_integrate(long step) {
    const bool bounded = s_.domain.bounded;
    bool out = false, moved = false;
    auto& ps = s_.particles;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1) reduction(|| : out, moved)
    for (std::ptrdiff_t k = 0; k < particle_count(); ++k) {
      Particle& p = ps[static_cast<std::size_t>(k)];
      const Kick& kick = kicks_[static_cast<std::size_t>(k)];
      p.v += kick.v * p.f;
      p.x += s_.dt * p.v;
      if constexpr (kUseRotation) p.w += kick.w * p.t;
      if (bounded) {
        if constexpr (kUsePeriodic) s_.domain.wrap(p.x);
        out = out || s_.domain.outside(p.x) >= 0;
      }
      p.f.setZero();
      p.t.setZero();
      moved = moved || neighbors_.moved_beyond_half_skin(static_cast<std::size_t>(k), p.x, s_.domain);
    }
    if (out) throw_left_domain(step);
    if (moving_walls_) {  // the walls where they are at this step's force time; none may pass a particle
      s_.set_wall_time(static_cast<double>(step) * s_.dt);
      check_in_front_of_moving_walls(step);
      moved = moved || neighbors_.walls_moved_beyond_half_skin(s_);
    }
    return moved;
  }

  /// A particle whose centre is behind a moving wall has been passed through: an error naming the
  /// particle (the first in input order), the wall and the step.
  void check_in_front_of_moving_walls(long step) const {
    for (std::size_t w = 0; w < s_.walls.size(); ++w) {
      const Wall& wall = s_.walls[w];
      if (!wall.moving()) continue;
      for (const std::uint32_t m : memory_of_) {
        const Particle& p = s_.particles[m];
        const double h = (p.x - wall.point).dot(wall.normal);
        if (!(h >= 0.0))
          throw std::runtime_error("particle " + std::to_string(p.id) + " is behind moving wall " +
                                   std::to_string(w) + " at step " + std::to_string(step) + " (t = " +
                                   std::to_string(static_cast<double>(step) * s_.dt) + " s): its centre is " +
                                   std::to_string(-h) + " m behind the plane; the wall moved through it " +
                                   "(a smaller time.dt, a slower wall or a stiffer contact)");
      }
    }
  }

  /// The error for the first particle (in input order) outside the bounded axes.
  [[noreturn]] void throw_left_domain(long step) const {
    for (const std::uint32_t m : memory_of_) {  // the first particle outside, in input order
      const Particle& p = s_.particles[m];
      if (const int k = s_.domain.outside(p.x); k >= 0)
        throw std::runtime_error("particle " + std::to_string(p.id) + " left the domain through its " +
                                 std::string(p.x[k] < s_.domain.lo[k] ? "lower" : "upper") + " " +
                                 std::string(1, static_cast<char>('x' + k)) + " face at step " + std::to_string(step) +
                                 " (t = " + std::to_string(static_cast<double>(step) * s_.dt) + " s)");
    }
    throw std::logic_error("throw_left_domain: no particle is outside the domain");
  }

  /// Gravity, the last term of every particle's force sum, then the second half kick.
  void final_integrate() {
    auto& ps = s_.particles;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
    for (std::ptrdiff_t k = 0; k < particle_count(); ++k) {
      Particle& p = ps[static_cast<std::size_t>(k)];
      const Kick& kick = kicks_[static_cast<std::size_t>(k)];
      add_gravity(p.f, p);
      p.v += kick.v * p.f;
      if constexpr (kUseRotation) p.w += kick.w * p.t;
    }
  }

  /// The force pass on particles whose force sums are zero; gravity is the
  /// caller's (the set-up adds it after, a step in final_integrate).
  void compute_forces(bool update_history, double time, bool want_samples, bool moved) {
    book_.begin_pass();
    ++pass_;
    if (neighbors_.update(s_, moved)) attach_candidates();
    if (want_samples) samples_.resize(candidates_.size());
    // the set-up: every contact new, none worth a thread's fresh list
    const bool serial = threads_ == 1 || !update_history;
    if (serial) {
      evaluate_serially(update_history, time, want_samples);
    } else {
      evaluate_in_parallel(update_history, time, want_samples);
    }
    // the ledger's terms, in candidate order (a candidate apart adds none); the single pass summed
    // its own as it went (evaluate_serially)
    if constexpr (kUseLedger)
      if (!serial)
        book_.ledger().add_pass(candidates_.size(), [&](std::size_t k) { return touched(k) ? terms_[k] : PassTerms{}; },
                                update_history, threads_, s_.dt);
    if (rolling_on_) add_rolling_torques(update_history);
  }

  /// The rolling slot (rolling_stage.h): every touching contact in candidate order, after all
  /// the contacts' forces; only a scene with a rolling model comes here.
  void add_rolling_torques(bool update_history) {
    rolling_.begin_pass();
    for (std::size_t k = 0; k < candidates_.size(); ++k) {
      if (!touched(k)) continue;
      const Candidate& c = candidates_[k];
      rolling_.add(s_, static_cast<std::size_t>(c.slot), c.i, c.j, c.r_eff, c.m_eff, *c.params, update_history);
    }
    rolling_.end_pass(update_history);
  }
  /// The rolling slot's ledger terms of the full step.
  void book_rolling(bool setup) {
    if (!rolling_on_) return;
    rolling_.book_power(s_, setup);
    book_.ledger().set_rolling(rolling_.diss_rolling(), rolling_.pe_rolling(), setup ? 0.0 : rolling_.coupling_of_pass());
  }

  /// Opens the record of a candidate at its first touch (its slot, cleared when the record closes).
  void open_for(Candidate& c, double time, bool update_history) {
    c.slot = book_.open(c.i, c.j, time, update_history);
    book_.at(c.slot).owner = &c.slot;
  }

  /// What stages 2 and 3 will read and write of a touching candidate, asked for ahead: its record
  /// and its particles' force sums (the lines stage 1 has not brought in).
  DEMV_INLINE void prefetch_for_stages(const Candidate& c) const {
    if (c.slot != Book::kNoRecord) __builtin_prefetch(&book_.at(c.slot), 1);
    __builtin_prefetch(&s_.particles[c.i].f, 1);
    if (c.j >= 0) __builtin_prefetch(&s_.particles[static_cast<std::size_t>(c.j)].f, 1);
  }

  /// Candidate k touched in this pass.
  bool touched(std::size_t k) const { return touched_pass_[k] == pass_; }

  /// Calls fn(k0, k1, walls) for the batches of candidates [begin, end): at most kBatch each,
  /// pairs and walls apart.
  template <class Fn>
  void for_each_batch(std::size_t begin, std::size_t end, Fn&& fn) const {
    for (std::size_t k0 = begin; k0 < end;) {
      const bool walls = k0 >= pair_candidates_;
      const std::size_t k1 = std::min({end, k0 + kBatch, walls ? end : pair_candidates_});
      fn(k0, k1, walls);
      k0 = k1;
    }
  }

  /// The ledger's terms of the touching contact t of batch b, with a moving wall's power on the
  /// particle, F . v_wall.
  DEMV_INLINE PassTerms pass_terms(const Batch& b, std::size_t t) const {
    PassTerms terms = b.terms(t);
    const Candidate& c = candidates_[b.k[t]];
    if (moving_walls_ && c.j < 0)
      terms[4] = Vec3(b.fx[t], b.fy[t], b.fz[t]).dot(s_.walls[static_cast<std::size_t>(-c.j - 1)].velocity);
    return terms;
  }

  /// What stage 3 does for the touching contact t of batch b, whoever's record it is: its mark
  /// and sample kept by candidate (thread-safe: candidate k's own entries).
  DEMV_INLINE void keep(const Batch& b, std::size_t t, bool want_samples) {
    const std::size_t k = b.k[t];
    touched_pass_[k] = pass_;
    if (want_samples) {
      const Candidate& c = candidates_[k];
      ContactSample& cs = samples_[k];
      cs.i = s_.particles[c.i].id;
      cs.j = c.j < 0 ? c.j : s_.particles[static_cast<std::size_t>(c.j)].id;
      cs.overlap = b.touching_overlap[t];
      cs.fn = b.fn[t];
      cs.ft = Vec3(b.ftx[t], b.fty[t], b.ftz[t]);
      cs.fe = Vec3(b.fex[t], b.fey[t], b.fez[t]);
      cs.lambda = b.lambda[t];
      cs.state = b.slip_state(t);
    }
  }

  /// The outcome of the touching contact t of batch b: the force on i and the torques.
  static Outcome outcome_of(const Batch& b, std::size_t t) {
    Outcome o;
    o.force = Vec3(b.fx[t], b.fy[t], b.fz[t]);
    if constexpr (kUseRotation) {
      o.torque_i = Vec3(b.tix[t], b.tiy[t], b.tiz[t]);
      o.torque_j = Vec3(b.tjx[t], b.tjy[t], b.tjz[t]);
    }
    return o;
  }

  /// Contact o's share of the sums of particle i (+force) and of particle j
  /// (-force), the torques with their own arms; the order of the sums is the caller's.
  static void add_to_i(Vec3& f, Vec3& t, const Outcome& o) {
    f += o.force;
    if constexpr (kUseRotation) t -= o.torque_i;
  }
  static void add_to_j(Vec3& f, Vec3& t, const Outcome& o) {
    f -= o.force;
    if constexpr (kUseRotation) t -= o.torque_j;
  }
  void add_gravity(Vec3& f, const Particle& p) const {
    if constexpr (kUseGravity) f += p.mass * s_.gravity;
  }
  /// Every particle's force and torque sums back to zero before a pass.
  void clear_forces() {
    auto& ps = s_.particles;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
    for (std::ptrdiff_t k = 0; k < particle_count(); ++k) {
      ps[static_cast<std::size_t>(k)].f.setZero();
      ps[static_cast<std::size_t>(k)].t.setZero();
    }
  }
  /// Gravity, the last term of every particle's force sum.
  void add_gravity_to_all() {
    if constexpr (kUseGravity) {
      auto& ps = s_.particles;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
      for (std::ptrdiff_t k = 0; k < particle_count(); ++k)
        add_gravity(ps[static_cast<std::size_t>(k)].f, ps[static_cast<std::size_t>(k)]);
    }
  }

  /// One thread: the candidates in batches (stepper.h head); in candidate order
  /// each touching contact is opened, evaluated (in lanes), booked and added to its
  /// particles. The same operations in the same order as evaluate_in_parallel:
  /// each particle's sum starts at zero and takes its contacts in candidate
  /// order, then gravity.
  void evaluate_serially(bool update_history, double time, bool want_samples) {
    auto& ps = s_.particles;
    long pairs = 0, walls = 0;
    if constexpr (kUseLedger) pass_sum_.begin(book_.ledger().pass_start(update_history));
    Batch& b = batches_[0];
    // particle i's sums while the candidates of one i follow each other (they are sorted by i): in
    // registers, written back when i changes; no other candidate of the run reads them (j != i)
    std::size_t run_i = ps.size();
    Vec3 run_f = Vec3::Zero(), run_t = Vec3::Zero();
    const auto flush = [&] {
      if (run_i == ps.size()) return;
      ps[run_i].f = run_f;
      ps[run_i].t = run_t;
    };
    for_each_batch(0, candidates_.size(), [&](std::size_t k0, std::size_t k1, bool on_walls) {
      lanes_.frames(candidates_.data(), k0, k1, on_walls, b);  // stage 1
      for (std::size_t t = 0; t < b.n; ++t) {                  // new contacts open, in candidate order
        Candidate& c = candidates_[b.k[t]];
        if (c.slot == Book::kNoRecord) open_for(c, time, update_history);
        prefetch_for_stages(c);
      }
      for (std::size_t t = 0; t < b.n; ++t) b.rec[t] = &book_.at(candidates_[b.k[t]].slot);
      lanes_.forces(candidates_.data(), b, on_walls, update_history, want_samples, book_.pass());  // stage 2
      for (std::size_t t = 0; t < b.n; ++t) {  // stage 3, in candidate order
        const Candidate& c = candidates_[b.k[t]];
        ++(c.j < 0 ? walls : pairs);
        keep(b, t, want_samples);
        if (want_samples) book_.add_sample(samples_[b.k[t]]);
        const Outcome o = outcome_of(b, t);
        if (c.i != run_i) {
          flush();
          run_i = c.i;
          run_f = ps[run_i].f;
          run_t = ps[run_i].t;
        }
        add_to_i(run_f, run_t, o);
        if (c.j >= 0) {
          Particle& pj = ps[static_cast<std::size_t>(c.j)];
          add_to_j(pj.f, pj.t, o);
        }
      }
      if constexpr (kUseLedger)  // the batch's ledger terms, in candidate order
        pass_sum_.add_run(b.n, b.k.data(), [&](std::size_t t) { return pass_terms(b, t); });
    });
    flush();
    if constexpr (kUseLedger) book_.ledger().end_pass(pass_sum_.finish(candidates_.size()), update_history, s_.dt);
    pair_contacts_ = pairs;
    wall_contacts_ = walls;
    book_.end_broken(time, static_cast<std::size_t>(pairs + walls));  // one record per touching candidate
  }

  /// Several threads: the three phases of the file's head.
  void evaluate_in_parallel(bool update_history, double time, bool want_samples) {
    auto& ps = s_.particles;

    // 1. each range of candidates by one thread, in batches; new contacts
    //    evaluated on a fresh record and noted
    long pairs = 0, walls = 0;
    for (auto& f : fresh_) f.clear();
#pragma omp parallel for schedule(static, 1) num_threads(threads_) reduction(+ : pairs, walls)
    for (int r = 0; r < threads_; ++r) {
      std::vector<Fresh>& fresh = fresh_[static_cast<std::size_t>(r)];
      Batch& b = batches_[static_cast<std::size_t>(r)];
      const std::size_t begin = range_start_[static_cast<std::size_t>(r)];
      const std::size_t end = range_start_[static_cast<std::size_t>(r) + 1];
      for_each_batch(begin, end, [&](std::size_t k0, std::size_t k1, bool on_walls) {
        lanes_.frames(candidates_.data(), k0, k1, on_walls, b);
        if (fresh.capacity() < fresh.size() + b.n)  // before the batch's pointers into it are taken
          fresh.reserve(2 * (fresh.size() + b.n));
        for (std::size_t t = 0; t < b.n; ++t) {
          const Candidate& c = candidates_[b.k[t]];
          prefetch_for_stages(c);
          if (c.slot != Book::kNoRecord) {
            b.rec[t] = &book_.at(c.slot);
          } else {
            Fresh& nf = fresh.emplace_back();  // reserved: the pointers stay
            nf.k = b.k[t];
            nf.rec.episode = Book::kNoEpisode;
            b.rec[t] = &nf.rec;
          }
        }
        lanes_.forces(candidates_.data(), b, on_walls, update_history, want_samples, book_.pass());
        for (std::size_t t = 0; t < b.n; ++t) {
          const Candidate& c = candidates_[b.k[t]];
          ++(c.j < 0 ? walls : pairs);
          keep(b, t, want_samples);
          if constexpr (kUseLedger) terms_[b.k[t]] = pass_terms(b, t);
          const Outcome o = outcome_of(b, t);
          const bool own_i = owner_[c.i] == r;
          const bool own_j = c.j < 0 || owner_[static_cast<std::size_t>(c.j)] == r;
          if (!own_i || !own_j) outcome_[static_cast<std::size_t>(c.outcome)] = o;
          if (own_i) add_to_i(ps[c.i].f, ps[c.i].t, o);
          if (c.j >= 0 && own_j) add_to_j(ps[static_cast<std::size_t>(c.j)].f, ps[static_cast<std::size_t>(c.j)].t, o);
        }
      });
    }
    if (want_samples)  // the samples, in candidate order
      for (std::size_t k = 0; k < candidates_.size(); ++k)
        if (touched(k)) book_.add_sample(samples_[k]);

    // 2. in candidate order (the ranges in order, each in order): new contacts
    //    open their record
    pair_contacts_ = pairs;
    wall_contacts_ = walls;
    for (std::vector<Fresh>& list : fresh_) {
      for (const Fresh& nf : list) {
        Candidate& c = candidates_[nf.k];
        c.slot = book_.open_evaluated(c.i, c.j, time, update_history, nf.rec);
        book_.at(c.slot).owner = &c.slot;
      }
    }
    book_.end_broken(time, static_cast<std::size_t>(pairs + walls));  // one record per touching candidate

    // 3. each shared particle sums its contacts in candidate order; gravity last
    const auto n_shared = static_cast<std::ptrdiff_t>(shared_.size());
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (std::ptrdiff_t q = 0; q < n_shared; ++q) {
      Vec3 f = Vec3::Zero();
      Vec3 t = Vec3::Zero();
      for (auto e = shared_start_[static_cast<std::size_t>(q)]; e < shared_start_[static_cast<std::size_t>(q) + 1]; ++e) {
        const std::uint32_t code = incidence_[e];
        const std::size_t k = code >> 1;
        if (!touched(k)) continue;
        const Outcome& o = outcome_[static_cast<std::size_t>(candidates_[k].outcome)];
        if ((code & 1u) == 0u) {
          add_to_i(f, t, o);
        } else {
          add_to_j(f, t, o);
        }
      }
      Particle& pp = ps[shared_[static_cast<std::size_t>(q)]];
      pp.f = f;
      pp.t = t;
    }
  }

  /// After a neighbour-list build: the candidates, each with the record it
  /// already has; with threads, the ranges and the shared particles' candidates.
  void attach_candidates() {
    std::unordered_map<std::uint64_t, std::int32_t> open;
    open.reserve(2 * candidates_.size() + 16);
    book_.for_each_open([&](std::int32_t slot, std::size_t i, long j) { open.emplace(Book::key(i, j), slot); });
    const auto find = [&](std::size_t i, long j) {
      const auto it = open.find(Book::key(i, j));
      return it == open.end() ? Book::kNoRecord : it->second;
    };
    candidates_.clear();
    bool turned = false;  // a pair whose i is not its lower memory place: sort again
    for (auto [i, j] : neighbors_.pairs()) {
      if (first_by_id(j, i)) {
        std::swap(i, j);
        turned = true;
      }
      candidates_.push_back(candidate(i, static_cast<long>(j), find(i, static_cast<long>(j))));
    }
    if (turned)
      std::sort(candidates_.begin(), candidates_.end(),
                [](const Candidate& a, const Candidate& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
    pair_candidates_ = candidates_.size();
    if constexpr (kUseWalls) {
      for (const auto& [i, w] : neighbors_.wall_pairs()) {
        const long j = -static_cast<long>(w) - 1;
        candidates_.push_back(candidate(i, j, find(i, j)));
      }
    }
    book_.reserve(candidates_.size());
    // each open record knows its candidate's slot, which it clears when it closes
    for (Candidate& c : candidates_)
      if (c.slot != Book::kNoRecord) book_.at(c.slot).owner = &c.slot;
    const std::size_t nc = candidates_.size();
    touched_pass_.assign(nc, -1);
    if (threads_ == 1) return;  // evaluate_serially needs no more
    if constexpr (kUseLedger) terms_.resize(nc);
    fresh_.resize(static_cast<std::size_t>(threads_));
    plan_ranges();
    index_shared();
  }

  /// The threaded pass's ranges, equal shares of the candidates cut at whole
  /// batches, and each particle's owner: the one range whose candidates touch
  /// it, or kShared.
  void plan_ranges() {
    const std::size_t nc = candidates_.size();
    range_start_.assign(static_cast<std::size_t>(threads_) + 1, nc);
    for (int r = 0; r < threads_; ++r) {
      const std::size_t share = nc * static_cast<std::size_t>(r) / static_cast<std::size_t>(threads_);
      range_start_[static_cast<std::size_t>(r)] = std::min(nc, (share + kBatch - 1) / kBatch * kBatch);
    }
    owner_.assign(s_.particles.size(), kUntouched);
    const auto own = [&](std::size_t p, int r) { owner_[p] = owner_[p] == kUntouched || owner_[p] == r ? r : kShared; };
    for (int r = 0; r < threads_; ++r) {
      for (std::size_t k = range_start_[static_cast<std::size_t>(r)]; k < range_start_[static_cast<std::size_t>(r) + 1]; ++k) {
        own(candidates_[k].i, r);
        if (candidates_[k].j >= 0) own(static_cast<std::size_t>(candidates_[k].j), r);
      }
    }
  }

  /// The shared particles, each one's candidates in candidate order
  /// (incidence_: candidate k << 1, | 1 where the particle is its j), and an
  /// outcome entry for each candidate that touches one.
  void index_shared() {
    const std::size_t nc = candidates_.size();
    shared_.clear();
    std::vector<std::int32_t> shared_index(s_.particles.size(), -1);
    for (std::size_t p = 0; p < s_.particles.size(); ++p) {
      if (owner_[p] != kShared) continue;
      shared_index[p] = static_cast<std::int32_t>(shared_.size());
      shared_.push_back(p);
    }
    shared_start_.assign(shared_.size() + 1, 0);
    const auto count = [&](std::size_t p) { if (shared_index[p] >= 0) ++shared_start_[static_cast<std::size_t>(shared_index[p]) + 1]; };
    for (const Candidate& c : candidates_) {
      count(c.i);
      if (c.j >= 0) count(static_cast<std::size_t>(c.j));
    }
    for (std::size_t q = 0; q < shared_.size(); ++q) shared_start_[q + 1] += shared_start_[q];
    incidence_.resize(shared_start_.back());
    std::vector<std::size_t> fill(shared_start_.begin(), shared_start_.end() - 1);
    const auto note = [&](std::size_t p, std::uint32_t code) {
      if (shared_index[p] >= 0) incidence_[fill[static_cast<std::size_t>(shared_index[p])]++] = code;
    };
    std::int32_t outcomes = 0;  // an outcome entry for each candidate touching a shared particle
    for (std::size_t k = 0; k < nc; ++k) {
      Candidate& c = candidates_[k];
      const bool shared_j = c.j >= 0 && shared_index[static_cast<std::size_t>(c.j)] >= 0;
      c.outcome = shared_index[c.i] >= 0 || shared_j ? outcomes++ : -1;
      note(c.i, static_cast<std::uint32_t>(k << 1));
      if (c.j >= 0) note(static_cast<std::size_t>(c.j), static_cast<std::uint32_t>((k << 1) | 1u));
    }
    outcome_.resize(static_cast<std::size_t>(outcomes));
  }

  /// Particle a comes before b in a pair: the smaller id, then (equal ids: a
  /// scene built in code) the earlier in the input.
  bool first_by_id(std::size_t a, std::size_t b) const {
    const int ia = s_.particles[a].id, ib = s_.particles[b].id;
    return ia != ib ? ia < ib : input_of_[a] < input_of_[b];
  }

  /// Candidate (i, j) with its record slot and its pair's R* and m*.
  Candidate candidate(std::size_t i, long j, std::int32_t slot) const {
    const Particle& pi = s_.particles[i];
    const bool wall = j < 0;
    const Particle* pj = wall ? nullptr : &s_.particles[static_cast<std::size_t>(j)];
    const double r_eff = wall ? pi.radius : effective_radius(pi.radius, pj->radius);
    const double m_eff = wall ? pi.mass : effective_mass(pi.mass, pj->mass);
    Candidate c{static_cast<std::uint32_t>(i), static_cast<std::int32_t>(j), slot, -1, r_eff, m_eff,
                pi.radius, wall ? 0.0 : pj->radius, nullptr};
    c.params = &parameters(c);
    return c;
  }

  const PairParameters& parameters(const Candidate& c) const {
    const int mi = s_.particles[c.i].material;
    return c.j < 0 ? s_.wall_parameters(mi, s_.walls[static_cast<std::size_t>(-c.j - 1)])
                   : s_.parameters(mi, s_.particles[static_cast<std::size_t>(c.j)].material);
  }

  Scene& s_;
  T model_;
  Book book_;
  Lanes_ lanes_;
  NeighborList neighbors_;
  int threads_;
  std::vector<Candidate> candidates_;  // pairs by (i, j) in memory, i the smaller id; then (particle, wall) pairs
  std::vector<std::uint32_t> input_of_;   // by memory place: the particle's place in the input
  std::vector<std::uint32_t> memory_of_;  // by input place: where the particle is kept
  bool in_input_order_ = true;            // s_.particles is in input order now: the observer reads it as it is
  std::vector<Particle> view_;            // the particles in input order for the observer
  std::vector<Kick> kicks_;            // by particle
  std::vector<Batch> batches_;          // by thread: the touching contacts of its batch
  long pass_ = 0;                       // force passes so far
  std::vector<long> touched_pass_;      // by candidate: the last pass in which it touched
  std::vector<PassTerms> terms_;        // by candidate, this pass: its ledger terms (ledger, threads)
  struct NoSum {};
  // the one-thread pass's ledger terms, summed as they come (nothing without the ledger)
  [[no_unique_address]] std::conditional_t<kUseLedger, SparseBlockedSum<5>, NoSum> pass_sum_;
  std::size_t pair_candidates_ = 0;     // candidates_[0, pair_candidates_) are pairs, the rest walls
  bool moving_walls_ = false;           // a wall moves: its point each step, its power, its passing check
  RollingStage rolling_;                // the rolling slot (a scene with a rolling model: rolling_on_)
  bool rolling_on_ = false;
  std::vector<Outcome> outcome_;        // by Candidate::outcome, this pass: the contacts of shared particles
  std::vector<ContactSample> samples_;  // by candidate, when the observer reads them
  std::vector<std::size_t> range_start_;      // range r of the threaded pass: [start[r], start[r + 1])
  std::vector<int> owner_;                    // by particle: the range whose candidates alone touch it
  std::vector<std::size_t> shared_;           // the particles touched by more than one range, by index
  std::vector<std::size_t> shared_start_;     // shared particle q's entries: [start[q], start[q + 1])
  std::vector<std::uint32_t> incidence_;      // candidate k << 1, | 1 where the particle is its j
  std::vector<std::vector<Fresh>> fresh_;     // by range: new contacts of the pass, in candidate order
  long pair_contacts_ = 0;
  long wall_contacts_ = 0;
};

}  // namespace demv
