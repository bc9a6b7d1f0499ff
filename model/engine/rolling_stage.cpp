// rolling_stage.cpp — the rolling slot's evaluation and booking (rolling_stage.h).
#include "rolling_stage.h"


#include "../kernel/contact_frame.h"
#include "../kernel/normal_force.h"
#include "../kernel/tangential_ledger.h"

namespace demv {

void RollingStage::add(Scene& s, std::size_t slot, std::size_t i, long j, double r_eff, double m_eff,
                       const PairParameters& params, bool update_history) {
  Particle& pi = s.particles[i];
  const bool wall = j < 0;
  Particle* pj = wall ? nullptr : &s.particles[static_cast<std::size_t>(j)];
  const Wall* w = wall ? &s.walls[static_cast<std::size_t>(-j - 1)] : nullptr;
  ContactFrame<double> frame;
  if (wall) {
    frame = sphere_plane_frame(v3(pi.x), pi.radius, v3(w->point), v3(w->normal));
  } else {
    const Vec3 d = s.domain.any_periodic() ? s.domain.nearest(pi.x - pj->x) : Vec3(pi.x - pj->x);
    frame = sphere_sphere_frame(v3(d), V3<double>{0.0, 0.0, 0.0}, pi.radius, pj->radius);
  }
  const V3<double> vr = v3(pi.v) - (wall ? v3(w->velocity) : v3(pj->v));
  const double vn = dot(vr, frame.n);
  const NormalResult<double> nr = params.normal.evaluate(frame.overlap, r_eff, m_eff, vn);

  RollingInput<double> in;
  in.n = frame.n;
  in.wr = wall ? wall_rolling_rotation(v3(pi.w), pi.radius, frame.overlap, frame.r) : v3(pi.w) - v3(pj->w);
  in.r_eff = r_eff;
  in.f_elastic = nr.f_elastic();
  in.f_normal = nr.f_total;
  in.kt = p_.has_history() ? mindlin_stiffness(params.normal, nr, params.tangential).kt : 0.0;
  in.dt = s.dt;
  in.update_history = update_history;

  Spring* spring = nullptr;
  V3<double> m_prev{0.0, 0.0, 0.0};
  if (p_.has_history()) {
    if (slot >= springs_.size()) springs_.resize(slot + 1);
    spring = &springs_[slot];
    if (spring->seen != pass_ - 1) *spring = Spring{};  // not held in the last pass: a new contact
    m_prev = spring->torque;
    held_.push_back(slot);
  }
  const V3<double> m_start = m_prev;
  const RollingOutput<double> out = rolling_torque(p_, m_prev, in);
  pi.t -= eigen(out.torque);
  if (pj) pj->t += eigen(out.torque);

  if (spring) {
    const V3<double> wt = in.wr - in.n * dot(in.wr, in.n);
    if (out.kr > 0.0) {
      pe_ += squared_norm(out.torque) / (2.0 * out.kr);
      if (update_history) {  // the slip of the step: the relative rotation less the spring's own
        const V3<double> elastic = (out.torque - m_start) / out.kr;
        diss_ += 0.5 * dot(m_start + out.torque, wt * s.dt - elastic);
        // k_r changing with the torque held (Hertz): booked in coupling as the tangential spring's (§5.1)
        coupling_ += coupling_increment(squared_norm(m_start), spring->kr, out.kr);
      }
    }
    spring->torque = m_prev;  // advanced only when the history advances (epsd2_torque)
    spring->kr = out.kr;
    spring->wt = wt;
    spring->seen = pass_;
  } else {
    evaluated_.push_back({i, j, out.torque});
  }
}

void RollingStage::end_pass(bool update_history) {
  if (!p_.has_history()) return;
  if (update_history) {
    // a spring its contact no longer holds releases its energy (MODEL.md §9.2), in the order the
    // last pass held them (the host's contact order)
    for (const std::size_t slot : held_before_) {
      Spring& sp = springs_[slot];
      if (sp.seen == pass_) continue;  // still held
      if (sp.seen == pass_ - 1 && sp.kr > 0.0)
        diss_ += squared_norm(sp.torque) / (2.0 * sp.kr) + 0.5 * dot(sp.torque, sp.wt * dt_);
      sp.seen = -1;  // released: booked once
    }
  }
  held_before_.swap(held_);
  held_.clear();
}

void RollingStage::book_power(const Scene& s, bool setup) {
  if (p_.has_history()) return;  // epsd2 books its spring at each evaluation
  double p = 0.0;
  for (const Evaluated& e : evaluated_) {
    const Vec3 wj = e.j < 0 ? Vec3::Zero() : s.particles[static_cast<std::size_t>(e.j)].w;
    p += dot(e.torque, v3(s.particles[e.i].w) - v3(wj));
  }
  if (!setup) diss_ += 0.5 * s.dt * (power_ + p);
  power_ = p;
}

}  // namespace demv
