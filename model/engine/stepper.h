// stepper.h — the loop over particles and contacts, written once.
//
// Velocity Verlet as LIGGGHTS/LAMMPS `fix nve/sphere` (MODEL.md §6):
//   v += dt/2 f/m;  x += dt v;  w += dt/2 t/(0.4 m R^2)      (initial_integrate)
//   forces at x(t+dt) from the half-step velocities             (pair, walls, gravity)
//   v += dt/2 f/m;  w += dt/2 t/(0.4 m R^2)                     (final_integrate)
// The set-up evaluation at t = 0 computes forces without advancing the history.
//
// Energy ledger (MODEL.md §5), when compiled in:
//   viscous power P(t) = -F_visc(t) . v_c(t) is evaluated after final_integrate,
//   the force of the step with the full-step velocity, and integrated by the
//   trapezoidal rule, D(t) += dt/2 (P(t - dt) + P(t)): velocity Verlet changes
//   the kinetic energy by exactly that rule applied to F . v_c (up to a
//   bounded O(dt^2) term), so the ledger closes to O(dt^2) at every step with
//   no drift and no half-step offset; tangential spring, coupling and friction
//   follow tangential_ledger.h.
//
// Template parameters: the tangential model T (its history size and arms) and
// the feature set F (features.h); what F leaves out is not compiled.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "../kernel/contact_frame.h"
#include "../kernel/energy_ledger.h"
#include "../kernel/normal_force.h"
#include "../kernel/tangential_ledger.h"
#include "../kernel/tangential_slot.h"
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

  struct PendingViscous {
    Vec3 n = Vec3::Zero();
    ContactArms arms;
    double f_normal = 0.0;  // applied normal damping force along n
    Vec3 f_tangential = Vec3::Zero();
    double power_normal = 0.0;  // viscous power at the last full step
    double power_tangential = 0.0;
  };

  struct Record {
    std::array<double, T::history_size> history{};
    Vec3 f_prev = Vec3::Zero();  // elastic tangential force at the last step's end
    double kt_prev = 0.0;
    double last_overlap = 0.0;
    long seen = -1;  // pass in which the contact was last evaluated
    std::size_t episode = 0;
    PendingViscous pending;
  };

 public:
  Stepper(Scene& scene, const T& model) : s_(scene), model_(model) {}

  RunResult run(StepObserver& observer) {
    const double dt = s_.dt;
    compute_forces(/*update_history=*/false, 0.0);
    if constexpr (kUseLedger) {
      book_viscous(/*setup=*/true);
      update_state_energy();
    }
    publish(observer, 0);
    for (long step = 1; step <= s_.steps; ++step) {
      initial_integrate();
      compute_forces(/*update_history=*/true, static_cast<double>(step) * dt);
      final_integrate();
      if constexpr (kUseLedger) {
        book_viscous(/*setup=*/false);
        update_state_energy();
      }
      publish(observer, step);
    }
    RunResult r;
    r.episodes = episodes_;
    r.ledger = kUseLedger;
    r.features = F;
    if constexpr (kUseLedger) r.final_ledger = ledger_;
    return r;
  }

 private:
  static std::uint64_t key(std::size_t i, long j) {
    return (static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint32_t>(static_cast<std::int32_t>(j));
  }

  void initial_integrate() {
    const double dtf = 0.5 * s_.dt;
    for (Particle& p : s_.particles) {
      p.v += (dtf / p.mass) * p.f;
      p.x += s_.dt * p.v;
      if constexpr (kUseRotation) p.w += (dtf / kInertiaFactor / (p.radius * p.radius * p.mass)) * p.t;
    }
  }

  void final_integrate() {
    const double dtf = 0.5 * s_.dt;
    for (Particle& p : s_.particles) {
      p.v += (dtf / p.mass) * p.f;
      if constexpr (kUseRotation) p.w += (dtf / kInertiaFactor / (p.radius * p.radius * p.mass)) * p.t;
    }
  }

  void compute_forces(bool update_history, double time) {
    ++pass_;
    samples_.clear();
    pe_normal_pass_ = 0.0;
    pe_tangential_pass_ = 0.0;
    for (Particle& p : s_.particles) {
      p.f.setZero();
      p.t.setZero();
    }
    auto& ps = s_.particles;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      for (std::size_t j = i + 1; j < ps.size(); ++j) {
        const ContactFrame frame = sphere_sphere_frame(ps[i].x, ps[j].x, ps[i].radius, ps[j].radius);
        if (frame.overlap > 0.0) interact(i, static_cast<long>(j), frame, update_history, time);
      }
    }
    if constexpr (kUseWalls) {
      for (std::size_t i = 0; i < ps.size(); ++i) {
        for (std::size_t w = 0; w < s_.walls.size(); ++w) {
          const ContactFrame frame = sphere_plane_frame(ps[i].x, ps[i].radius, s_.walls[w].point, s_.walls[w].normal);
          if (frame.overlap > 0.0) interact(i, -static_cast<long>(w) - 1, frame, update_history, time);
        }
      }
    }
    end_broken_contacts(time);
    if constexpr (kUseGravity) {
      for (Particle& p : ps) p.f += p.mass * s_.gravity;
    }
  }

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
    return pi.radius + pj.radius - (xi - (pj.x - back * s_.dt * pj.v)).norm();
  }

  /// Time at which the overlap crossed zero between the previous step and this one.
  double crossing_time(double time, double before, double now) const {
    return time - s_.dt + s_.dt * before / (before - now);
  }

  Record& find_or_open(std::size_t i, long j, double time, bool update_history) {
    auto [it, inserted] = contacts_.try_emplace(key(i, j));
    Record& rec = it->second;
    if (inserted) {
      ContactEpisode e;
      e.i = s_.particles[i].id;
      e.j = j < 0 ? static_cast<int>(j) : s_.particles[static_cast<std::size_t>(j)].id;
      e.start_time = time;
      if (update_history) {
        const double before = overlap_at(i, j, 1.0);
        if (before <= 0.0) e.start_time = crossing_time(time, before, overlap_at(i, j, 0.0));
      }
      rec.episode = episodes_.size();
      episodes_.push_back(e);
      open_keys_.push_back({i, j});
    }
    return rec;
  }

  void interact(std::size_t i, long j, const ContactFrame& frame, bool update_history, double time) {
    Particle& pi = s_.particles[i];
    const bool wall = j < 0;
    Particle* pj = wall ? nullptr : &s_.particles[static_cast<std::size_t>(j)];
    const int mj = wall ? s_.walls[static_cast<std::size_t>(-j - 1)].material : pj->material;
    const NormalParameters& np = s_.parameters(pi.material, mj);
    const double r_eff = wall ? pi.radius : effective_radius(pi.radius, pj->radius);
    const double m_eff = wall ? pi.mass : effective_mass(pi.mass, pj->mass);

    Record& rec = find_or_open(i, j, time, update_history);
    rec.seen = pass_;
    rec.last_overlap = frame.overlap;

    const ContactArms arms = contact_arms(frame, T::arms);
    const Vec3 zero = Vec3::Zero();
    const ContactVelocity cv = contact_velocity(frame, arms, pi.v, wall ? zero : pj->v,
                                                kUseRotation ? pi.w : zero,
                                                (kUseRotation && !wall) ? pj->w : zero);
    const NormalResult nr = normal_force(np, frame.overlap, r_eff, m_eff, cv.vn);

    TangentialInput tin;
    tin.n = frame.n;
    tin.vt = cv.vt;
    tin.dt = s_.dt;
    tin.kt = nr.kt;
    tin.a = nr.a;
    tin.gamma_t = nr.gamma_t;
    tin.fn = nr.f_total;
    tin.mu = s_.mu;
    tin.update_history = update_history;
    const TangentialOutput to = model_.evaluate(std::span<double, T::history_size>(rec.history), tin);

    const Vec3 force = nr.f_total * frame.n + to.force;
    pi.f += force;
    if (!wall) pj->f -= force;
    if constexpr (kUseRotation) {
      const Vec3 tor = frame.n.cross(to.force);
      pi.t -= arms.torque_i * tor;
      if (!wall) pj->t -= arms.torque_j * tor;
    }

    if constexpr (kUseLedger) {
      pe_normal_pass_ += nr.potential;
      pe_tangential_pass_ += spring_energy(to.f_elastic, nr.kt);
      if (update_history) {
        ledger_.coupling += coupling_increment(rec.f_prev.squaredNorm(), rec.kt_prev, nr.kt);
        ledger_.diss_friction += friction_increment(to.f_start, to.f_elastic, cv.vt, s_.dt, nr.kt);
      }
      rec.f_prev = to.f_elastic;
      rec.kt_prev = nr.kt;
      PendingViscous& pv = rec.pending;
      pv.n = frame.n;
      pv.arms = arms;
      pv.f_normal = nr.f_damping;
      pv.f_tangential = to.f_viscous;
    }

    ContactEpisode& e = episodes_[rec.episode];
    e.max_overlap = std::max(e.max_overlap, frame.overlap);
    e.max_normal_force = std::max(e.max_normal_force, nr.f_total);

    ContactSample cs;
    cs.i = pi.id;
    cs.j = wall ? static_cast<int>(j) : pj->id;
    cs.overlap = frame.overlap;
    cs.fn = nr.f_total;
    cs.ft = to.force;
    cs.fe = to.f_elastic;
    cs.lambda = to.lambda;
    cs.state = to.state;
    samples_.push_back(cs);
  }

  /// Contacts not evaluated in this pass have separated: their history is
  /// dropped, the spring energy it held booked as lost_at_separation.
  void end_broken_contacts(double time) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < open_keys_.size(); ++k) {
      const auto [i, j] = open_keys_[k];
      auto it = contacts_.find(key(i, j));
      Record& rec = it->second;
      if (rec.seen == pass_) {
        open_keys_[kept++] = open_keys_[k];
        continue;
      }
      if constexpr (kUseLedger) {
        // the spring's energy, less the work its last force still does on the
        // particles over the half step after that evaluation (velocity Verlet
        // applies it until the next half kick): what ending the contact with a
        // loaded spring takes out of the ledger
        const Vec3 du = s_.dt * tangential_velocity(i, j, rec.pending);
        ledger_.lost_at_separation += spring_energy(rec.f_prev, rec.kt_prev) - 0.5 * rec.f_prev.dot(du);
        // the last contact step's viscous force acted for half a step more
        ledger_.diss_normal += 0.5 * s_.dt * rec.pending.power_normal;
        ledger_.diss_tangential += 0.5 * s_.dt * rec.pending.power_tangential;
      }
      episodes_[rec.episode].end_time = crossing_time(time, rec.last_overlap, overlap_at(i, j, 0.0));
      contacts_.erase(it);
    }
    open_keys_.resize(kept);
  }

  /// Relative tangential velocity at contact (i, j) with the current particle
  /// velocities and the contact geometry of the last evaluation.
  Vec3 tangential_velocity(std::size_t i, long j, const PendingViscous& pv) const {
    const Vec3 zero = Vec3::Zero();
    const Particle& pi = s_.particles[i];
    const bool wall = j < 0;
    const Particle* pj = wall ? nullptr : &s_.particles[static_cast<std::size_t>(j)];
    const Vec3 vr = pi.v - (wall ? zero : pj->v);
    Vec3 wr = zero;
    if constexpr (kUseRotation) wr = pv.arms.velocity_i * pi.w + (wall ? zero : Vec3(pv.arms.velocity_j * pj->w));
    return (vr - vr.dot(pv.n) * pv.n) - wr.cross(pv.n);
  }

  /// Viscous power of this step's forces with the full-step velocities,
  /// integrated by the trapezoidal rule (nothing is booked at set-up).
  void book_viscous(bool setup) {
    const Vec3 zero = Vec3::Zero();
    const double half_dt = 0.5 * s_.dt;
    for (const auto& [i, j] : open_keys_) {
      PendingViscous& pv = contacts_.find(key(i, j))->second.pending;
      const Particle& pi = s_.particles[i];
      const Vec3 vr = pi.v - (j < 0 ? zero : s_.particles[static_cast<std::size_t>(j)].v);
      const double p_normal = -pv.f_normal * vr.dot(pv.n);
      const double p_tangential = -pv.f_tangential.dot(tangential_velocity(i, j, pv));
      if (!setup) {
        ledger_.diss_normal += half_dt * (pv.power_normal + p_normal);
        ledger_.diss_tangential += half_dt * (pv.power_tangential + p_tangential);
      }
      pv.power_normal = p_normal;
      pv.power_tangential = p_tangential;
    }
  }

  void update_state_energy() {
    double ke_t = 0.0, ke_r = 0.0, pe_g = 0.0;
    for (const Particle& p : s_.particles) {
      ke_t += 0.5 * p.mass * p.v.squaredNorm();
      if constexpr (kUseRotation) ke_r += 0.5 * p.inertia() * p.w.squaredNorm();
      if constexpr (kUseGravity) pe_g -= p.mass * s_.gravity.dot(p.x);
    }
    ledger_.ke_trans = ke_t;
    ledger_.ke_rot = ke_r;
    ledger_.pe_grav = pe_g;
    ledger_.pe_normal = pe_normal_pass_;
    ledger_.pe_tangential = pe_tangential_pass_;
  }

  void publish(StepObserver& observer, long step) {
    StepView view;
    view.step = step;
    view.time = static_cast<double>(step) * s_.dt;
    view.particles = s_.particles;
    view.contacts = samples_;
    view.ledger = kUseLedger ? &ledger_ : nullptr;
    observer.on_step(view);
  }

  Scene& s_;
  T model_;
  std::unordered_map<std::uint64_t, Record> contacts_;
  std::vector<std::pair<std::size_t, long>> open_keys_;  // contacts in order of first touch
  std::vector<ContactSample> samples_;
  std::vector<ContactEpisode> episodes_;
  EnergyLedger ledger_;
  double pe_normal_pass_ = 0.0;
  double pe_tangential_pass_ = 0.0;
  long pass_ = 0;
};

}  // namespace demv
