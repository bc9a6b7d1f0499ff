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
//   follow tangential_ledger.h; the booking itself is contact_book.h.
//
// Template parameters: the tangential model T (its history size and arms) and
// the feature set F (features.h); what F leaves out is not compiled.
#pragma once

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "../kernel/contact_frame.h"
#include "../kernel/normal_force.h"
#include "../kernel/tangential_stiffness.h"
#include "../kernel/tangential_slot.h"
#include "contact_book.h"
#include "neighbor_list.h"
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

 public:
  Stepper(Scene& scene, const T& model) : s_(scene), model_(model), book_(scene), neighbors_(scene.skin) {}

  RunResult run(StepObserver& observer) {
    const double dt = s_.dt;
    compute_forces(/*update_history=*/false, 0.0);
    if constexpr (kUseLedger) {
      book_.book_viscous(/*setup=*/true);
      book_.update_state_energy();
    }
    book_.publish(observer, 0);
    for (long step = 1; step <= s_.steps; ++step) {
      initial_integrate();
      keep_in_domain(step);
      compute_forces(/*update_history=*/true, static_cast<double>(step) * dt);
      final_integrate();
      if constexpr (kUseLedger) {
        book_.book_viscous(/*setup=*/false);
        book_.update_state_energy();
      }
      book_.publish(observer, step);
    }
    return book_.result();
  }

 private:
  void initial_integrate() {
    const double dtf = 0.5 * s_.dt;
    for (Particle& p : s_.particles) {
      p.v += (dtf / p.mass) * p.f;
      p.x += s_.dt * p.v;
      if constexpr (kUseRotation) p.w += (dtf / kInertiaFactor / (p.radius * p.radius * p.mass)) * p.t;
    }
  }

  /// Periodic axes: back into the box; bounded axes: leaving is an error.
  void keep_in_domain(long step) {
    if (!s_.domain.bounded) return;
    for (Particle& p : s_.particles) {
      if constexpr (kUsePeriodic) s_.domain.wrap(p.x);
      if (const int k = s_.domain.outside(p.x); k >= 0)
        throw std::runtime_error("particle " + std::to_string(p.id) + " left the domain through its " +
                                 std::string(p.x[k] < s_.domain.lo[k] ? "lower" : "upper") + " " +
                                 std::string(1, static_cast<char>('x' + k)) + " face at step " + std::to_string(step) +
                                 " (t = " + std::to_string(static_cast<double>(step) * s_.dt) + " s)");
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
    book_.begin_pass();
    for (Particle& p : s_.particles) {
      p.f.setZero();
      p.t.setZero();
    }
    auto& ps = s_.particles;
    neighbors_.update(s_);
    for (const auto& [i, j] : neighbors_.pairs()) {
      const Vec3 xj = kUsePeriodic ? Vec3(ps[i].x - s_.domain.nearest(ps[i].x - ps[j].x)) : ps[j].x;
      const ContactFrame frame = sphere_sphere_frame(ps[i].x, xj, ps[i].radius, ps[j].radius);
      if (frame.overlap > 0.0) interact(i, static_cast<long>(j), frame, update_history, time);
    }
    if constexpr (kUseWalls) {
      for (const auto& [i, w] : neighbors_.wall_pairs()) {
        const ContactFrame frame = sphere_plane_frame(ps[i].x, ps[i].radius, s_.walls[w].point, s_.walls[w].normal);
        if (frame.overlap > 0.0) interact(i, -static_cast<long>(w) - 1, frame, update_history, time);
      }
    }
    book_.end_broken(time);
    if constexpr (kUseGravity) {
      for (Particle& p : ps) p.f += p.mass * s_.gravity;
    }
  }

  /// Evaluate the contact (normal slot, then tangential model), apply its
  /// force and torque, then book it.
  void interact(std::size_t i, long j, const ContactFrame& frame, bool update_history, double time) {
    Particle& pi = s_.particles[i];
    const bool wall = j < 0;
    Particle* pj = wall ? nullptr : &s_.particles[static_cast<std::size_t>(j)];
    const int mj = wall ? s_.walls[static_cast<std::size_t>(-j - 1)].material : pj->material;
    const PairParameters& pp = s_.parameters(pi.material, mj);
    const double r_eff = wall ? pi.radius : effective_radius(pi.radius, pj->radius);
    const double m_eff = wall ? pi.mass : effective_mass(pi.mass, pj->mass);

    auto& rec = book_.touch(i, j, frame.overlap, time, update_history);

    const ContactArms arms = contact_arms(frame, T::arms);
    const Vec3 zero = Vec3::Zero();
    const ContactVelocity cv = contact_velocity(frame, arms, pi.v, wall ? zero : pj->v,
                                                kUseRotation ? pi.w : zero,
                                                (kUseRotation && !wall) ? pj->w : zero);
    const NormalResult nr = pp.normal.evaluate(frame.overlap, r_eff, m_eff, cv.vn);
    const TangentialStiffness ts = model_.stiffness(pp.normal, nr, pp.tangential);
    const TangentialOutput to =
        model_.evaluate(std::span<double, T::history_size>(rec.history),
                        tangential_input(frame.n, cv.vt, nr, ts, s_.dt, s_.mu, update_history));

    const Vec3 force = nr.f_total * frame.n + to.force;
    pi.f += force;
    if (!wall) pj->f -= force;
    if constexpr (kUseRotation) {
      const Vec3 tor = frame.n.cross(to.force);
      pi.t -= arms.torque_i * tor;
      if (!wall) pj->t -= arms.torque_j * tor;
    }
    book_.book(rec, i, j, frame, arms, nr, ts.kt, to, cv.vt, update_history);
  }

  Scene& s_;
  T model_;
  ContactBook<T::history_size, F> book_;
  NeighborList neighbors_;
};

}  // namespace demv
