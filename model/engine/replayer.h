// replayer.h — a reference code's run, replayed through the kernel: what the
// code did is given per step (positions, full-step velocities, the force and
// torque of every atom, its wall forces and its own tangential history), the
// kernel derives everything else exactly as a native run does, and the same
// ContactBook books it (model/MODEL.md §5, §6).
//
// Per step k (velocity Verlet as fix nve/sphere, §6):
//   half-step velocities of the force evaluation, by undoing final_integrate:
//     v(t - dt/2) = v(t) - dt/2 f/m,  w(t - dt/2) = w(t) - dt/2 T/(0.4 m R^2)   (k = 0: as given)
//   pair forces from the per-atom balance, per cluster of touching particles, by
//   least squares (exact for chains and trees; loops are fixed by the torques):
//     sum_pairs F = f - m g - F_walls,   sum_pairs -c n x F = T - T_walls
//   normal force of the step by the kernel's normal slot (normal_force.h) from the
//   overlap and the half-step normal velocity; F_t = F - F_n n
//   elastic force F_e from the code's history (CodeHistory): LIGGGHTS F_e = -k_t s
//   (`tangential proposed` of model/liggghts: F_e, its history),
//   LAMMPS F_e = F_t + gamma_t v_t (-k_t h, or h for the /force models, in stick
//   and in slip alike: the slip reset makes -k_t h - gamma_t v_t = F_lim t)
//   slip state, lambda and the elastic force carried into the step: the replica
//   model (tangential_*.h) evaluated on the code's previous history.
//   rolling resistance (a case with contact.rolling): each contact's rolling torque by the
//   rolling slot (rolling_stage.h, its own epsd2 springs) from the half-step state, taken out
//   of the atoms' torques before the balance, and booked as a native run books it.
// Checks, per step: the force balance residual (a missing contact or a wrong arm
// shows at once), the normal force against the law (the parameter mapping), and
// the code's elastic force against the replica's (its slip decisions).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "../kernel/contact_frame.h"
#include "../kernel/materials.h"
#include "../kernel/normal_force.h"
#include "../kernel/tangential_stiffness.h"
#include "../kernel/tangential_slot.h"
#include "contact_book.h"
#include "features.h"
#include "observer.h"
#include "rolling_stage.h"
#include "scene.h"

namespace demv {

enum class ReferenceCode { liggghts, lammps };

/// The most history values a steps file carries per contact.
inline constexpr std::size_t kMaxCodeHistory = 8;
/// A contact's history as the code dumped it (its first `history` values of the steps file).
using CodeHistory = std::array<double, kMaxCodeHistory>;

/// One step of a reference code's run, in the case's particle order.
struct ReplayStep {
  struct Atom {
    Vec3 x, v, w, f, t;  // v, w full step; f, t the force and torque of the step (gravity included)
  };
  struct WallAtom {
    Vec3 force = Vec3::Zero();  // the wall's force on the atom
    CodeHistory history{};      // LIGGGHTS: the wall contact's history
  };
  struct Pair {
    std::size_t a = 0, b = 0;  // particle indices as the code listed them
    CodeHistory history{};     // LIGGGHTS: the history of (a, b)
  };
  std::vector<Atom> atoms;
  std::vector<WallAtom> walls;  // wall-major: walls[w * particles + p]
  std::vector<Pair> pairs;      // touching (or listed) pairs; non-touching ones are skipped
};

/// What the replay checked, over every step.
struct ReplayChecks {
  double max_balance_residual = 0.0;  // max |unexplained force| / force scale
  long worst_step = -1;
  double max_normal_mismatch = 0.0;   // max |F . n - F_n(law)| / |F|
  long state_disagreements = 0;       // steps where the code's F_e differs from the replica's
  long underdetermined_steps = 0;     // clusters whose balance does not fix every pair force
};

/// Relative size beyond which the code's elastic force contradicts the replica's.
inline constexpr double kReplayElasticTolerance = 1e-9;

template <class T, unsigned F>
class Replayer {
  static constexpr bool kUseRotation = has(F, kRotation);
  // the model's history layout (model_info.h): where its elastic force or shear displacement is, and
  // its last contact radius (history_size when it keeps none)
  static constexpr std::size_t kForceAt = history_offset_of(T::history_layout, HistoryKind::elastic_force);
  static constexpr bool kForceLayout = kForceAt < T::history_size;
  static constexpr std::size_t kElasticAt =
      kForceLayout ? kForceAt : history_offset_of(T::history_layout, HistoryKind::shear_displacement);
  static constexpr std::size_t kRadiusAt = history_offset_of(T::history_layout, HistoryKind::contact_radius);
  static_assert(T::history_size == 0 || kElasticAt + 3 <= T::history_size,
                "the replay needs the history to hold an elastic force or a shear displacement (model_info.h)");
  static_assert(T::history_size <= kMaxCodeHistory, "a steps file carries at most kMaxCodeHistory history values");

  /// The history of (b, a) from that of (a, b): its vectors change sign, its scalars do not.
  static CodeHistory swapped(CodeHistory h) {
    std::size_t at = 0;
    for (const HistoryEntry& e : T::history_layout) {
      if (e.size == 3)
        for (std::size_t k = at; k < at + 3; ++k) h[k] = -h[k];
      at += e.size;
    }
    return h;
  }

 public:
  Replayer(Scene& scene, const T& model, ReferenceCode code)
      : s_(scene), model_(model), code_(code), book_(scene), rolling_(scene),
        // LIGGGHTS: the model's own arms (`tangential history`: LIGGGHTS' R - delta/2; the plugin computes v_t
        // and the torques with the model's convention, model/liggghts/tangential_model_demv.h); LAMMPS: its own
        arms_(code == ReferenceCode::liggghts ? T::arms : ArmConvention::lammps) {}

  /// Replays step k (0 = the set-up evaluation) and publishes it.
  void step(long k, const ReplayStep& d, StepObserver& observer) {
    const bool update = k > 0;
    const double half = 0.5 * s_.dt;
    auto& ps = s_.particles;
    s_.set_wall_time(static_cast<double>(k) * s_.dt);  // a moving wall where it was at the step's force time
    for (std::size_t p = 0; p < ps.size(); ++p) {
      const ReplayStep::Atom& a = d.atoms[p];
      ps[p].x = a.x;
      ps[p].f = a.f;
      ps[p].t = a.t;
      ps[p].v = update ? Vec3(a.v - (half / ps[p].mass) * a.f) : a.v;
      ps[p].w = update ? Vec3(a.w - (half / kInertiaFactor / (ps[p].radius * ps[p].radius * ps[p].mass)) * a.t) : a.w;
    }
    book_.begin_pass();
    gather_contacts(d);
    if (kUseRotation && rolling_.on()) take_out_rolling_torques(update);
    solve_pair_forces(k, d);
    for (const Contact& c : contacts_) evaluate(c, update, static_cast<double>(k) * s_.dt);
    book_.add_pass_terms(update);
    book_.end_broken(static_cast<double>(k) * s_.dt);
    for (std::size_t p = 0; p < ps.size(); ++p) {
      ps[p].v = d.atoms[p].v;
      ps[p].w = d.atoms[p].w;
    }
    if constexpr (has(F, kLedger)) {
      book_.book_viscous(/*setup=*/!update);
      book_.update_state_energy();
      if (kUseRotation && rolling_.on()) {
        rolling_.book_power(s_, /*setup=*/!update);
        book_.ledger().set_rolling(rolling_.diss_rolling(), rolling_.pe_rolling(),
                                   update ? rolling_.coupling_of_pass() : 0.0);
      }
    }
    book_.publish(observer, k);
  }

  RunResult result() { return book_.result(); }
  const ReplayChecks& checks() const { return checks_; }

 private:
  struct Contact {
    std::size_t i = 0;
    long j = 0;  // particle index, or -1 - wall
    ContactFrame<double> frame;
    ContactArms<double> arms;
    Vec3 force = Vec3::Zero();  // the code's contact force on i
    CodeHistory code_history{};
  };

  ContactFrame<double> frame_of(std::size_t i, long j) const {
    const auto& ps = s_.particles;
    if (j >= 0) {
      const auto& pj = ps[static_cast<std::size_t>(j)];
      return sphere_sphere_frame(v3(ps[i].x), v3(pj.x), ps[i].radius, pj.radius);
    }
    const Wall& w = s_.walls[static_cast<std::size_t>(-j - 1)];
    return sphere_plane_frame(v3(ps[i].x), ps[i].radius, v3(w.point), v3(w.normal));
  }

  /// The touching pairs (sorted by case order; each pair's i the smaller id, as
  /// the stepper has it), then the wall contacts (by particle, then wall); the
  /// wall forces and torques on every particle.
  void gather_contacts(const ReplayStep& d) {
    const std::size_t np = s_.particles.size();
    contacts_.clear();
    std::map<std::pair<std::size_t, std::size_t>, CodeHistory> pairs;
    const auto first = [&](std::size_t a, std::size_t b) {
      const int ia = s_.particles[a].id, ib = s_.particles[b].id;
      return ia != ib ? ia < ib : a < b;
    };
    for (const ReplayStep::Pair& q : d.pairs) {
      const bool ab = first(q.a, q.b);
      const auto key = ab ? std::make_pair(q.a, q.b) : std::make_pair(q.b, q.a);
      if (pairs.count(key)) continue;
      if (frame_of(key.first, static_cast<long>(key.second)).overlap <= 0.0) continue;
      pairs[key] = ab ? q.history : swapped(q.history);
    }
    for (const auto& [key, shear] : pairs) {
      Contact c;
      c.i = key.first;
      c.j = static_cast<long>(key.second);
      c.frame = frame_of(c.i, c.j);
      c.arms = contact_arms(c.frame, arms_);
      c.code_history = shear;
      contacts_.push_back(c);
    }
    wall_force_.assign(np, Vec3::Zero());
    wall_torque_.assign(np, Vec3::Zero());
    for (std::size_t p = 0; p < np; ++p) {
      for (std::size_t w = 0; w < s_.walls.size(); ++w) {
        const long j = -static_cast<long>(w) - 1;
        const ReplayStep::WallAtom& wa = d.walls[w * np + p];
        const ContactFrame<double> frame = frame_of(p, j);
        const ContactArms<double> arms = contact_arms(frame, arms_);
        if (wa.force != Vec3::Zero()) {
          wall_force_[p] += wa.force;
          wall_torque_[p] += eigen(-arms.torque_i * cross(frame.n, v3(wa.force)));
        }
        if (frame.overlap > 0.0) {
          Contact c;
          c.i = p;
          c.j = j;
          c.frame = frame;
          c.arms = arms;
          c.force = wa.force;
          c.code_history = wa.history;
          contacts_.push_back(c);
        }
      }
    }
  }

  /// The rolling slot's torques of the step's contacts (in contacts_ order), taken out of the atoms'
  /// torques: what is left is the contact forces' (the balance of solve_pair_forces).
  void take_out_rolling_torques(bool update) {
    auto& ps = s_.particles;
    std::vector<Vec3> code_torque(ps.size());
    for (std::size_t p = 0; p < ps.size(); ++p) code_torque[p] = ps[p].t;
    rolling_.begin_pass();
    for (const Contact& c : contacts_) {
      const ContactPair pair = pair_of(c);
      const auto [it, added] = rolling_slot_.try_emplace({c.i, c.j}, rolling_slot_.size());  // never reused
      rolling_.add(s_, it->second, c.i, c.j, pair.r_eff, pair.m_eff, pair.params, update);
    }
    rolling_.end_pass(update);
    for (std::size_t p = 0; p < ps.size(); ++p) ps[p].t = code_torque[p] - (ps[p].t - code_torque[p]);
  }

  std::size_t root(std::vector<std::size_t>& parent, std::size_t a) const {
    while (parent[a] != a) {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  }

  void solve_pair_forces(long k, const ReplayStep& d) {
    const auto& ps = s_.particles;
    const std::size_t np = ps.size();
    std::vector<Vec3> res_f(np), res_t(np);
    double scale = 1e-300;
    for (std::size_t p = 0; p < np; ++p) {
      res_f[p] = ps[p].f - ps[p].mass * s_.gravity - wall_force_[p];
      res_t[p] = ps[p].t - wall_torque_[p];
      scale = std::max({scale, d.atoms[p].f.norm()});
    }
    for (std::size_t p = 0; p < np; ++p) scale = std::max(scale, wall_force_[p].norm());
    std::vector<std::size_t> parent(np);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    std::vector<std::size_t> pair_index;
    for (std::size_t c = 0; c < contacts_.size(); ++c) {
      if (contacts_[c].j < 0) continue;
      pair_index.push_back(c);
      parent[root(parent, contacts_[c].i)] = root(parent, static_cast<std::size_t>(contacts_[c].j));
    }
    std::map<std::size_t, std::vector<std::size_t>> clusters;  // root -> contacts
    for (std::size_t c : pair_index) clusters[root(parent, contacts_[c].i)].push_back(c);
    std::vector<bool> in_cluster(np, false);
    double worst = 0.0;
    for (const auto& [r, members] : clusters) {
      std::map<std::size_t, std::size_t> row;  // particle -> block row
      for (std::size_t c : members) {
        row.emplace(contacts_[c].i, 0);
        row.emplace(static_cast<std::size_t>(contacts_[c].j), 0);
      }
      std::size_t n_rows = 0;
      for (auto& [p, rr] : row) {
        rr = n_rows++;
        in_cluster[p] = true;
      }
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(6 * static_cast<Eigen::Index>(n_rows), 3 * static_cast<Eigen::Index>(members.size()));
      Eigen::VectorXd b = Eigen::VectorXd::Zero(6 * static_cast<Eigen::Index>(n_rows));
      for (std::size_t m = 0; m < members.size(); ++m) {
        const Contact& c = contacts_[members[m]];
        const V3<double>& n = c.frame.n;
        Eigen::Matrix3d nx;  // n x .
        nx << 0.0, -n.z, n.y, n.z, 0.0, -n.x, -n.y, n.x, 0.0;
        const std::size_t pj = static_cast<std::size_t>(c.j);
        const std::array<std::tuple<std::size_t, double, double>, 2> ends = {
            std::tuple{c.i, 1.0, c.arms.torque_i}, std::tuple{pj, -1.0, c.arms.torque_j}};
        for (const auto& [p, sign, arm] : ends) {
          const Eigen::Index r6 = 6 * static_cast<Eigen::Index>(row[p]);
          const Eigen::Index c3 = 3 * static_cast<Eigen::Index>(m);
          a.block<3, 3>(r6, c3) += sign * Eigen::Matrix3d::Identity();
          // torque rows divided by the radius: forces and torques/R have one scale
          a.block<3, 3>(r6 + 3, c3) += (-arm / ps[p].radius) * nx;
        }
      }
      for (const auto& [p, rr] : row) {
        const Eigen::Index r6 = 6 * static_cast<Eigen::Index>(rr);
        b.segment<3>(r6) = res_f[p];
        b.segment<3>(r6 + 3) = res_t[p] / ps[p].radius;
      }
      const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> qr(a);
      const Eigen::VectorXd sol = qr.solve(b);
      if (qr.rank() < a.cols()) ++checks_.underdetermined_steps;
      worst = std::max(worst, (a * sol - b).cwiseAbs().maxCoeff() / scale);
      for (std::size_t m = 0; m < members.size(); ++m) contacts_[members[m]].force = sol.segment<3>(3 * static_cast<Eigen::Index>(m));
    }
    for (std::size_t p = 0; p < np; ++p)  // particles without pair contacts: nothing may be left over
      if (!in_cluster[p]) worst = std::max(worst, std::max(res_f[p].norm(), res_t[p].norm() / ps[p].radius) / scale);
    if (worst > checks_.max_balance_residual) {
      checks_.max_balance_residual = worst;
      checks_.worst_step = k;
    }
  }

  /// A contact's pair: its parameters (the material pair's, or the wall's), R* and m*.
  struct ContactPair {
    const PairParameters& params;
    double r_eff, m_eff;
  };
  ContactPair pair_of(const Contact& c) const {
    const Particle& pi = s_.particles[c.i];
    if (c.j < 0) return {s_.wall_parameters(pi.material, s_.walls[static_cast<std::size_t>(-c.j - 1)]), pi.radius, pi.mass};
    const Particle& pj = s_.particles[static_cast<std::size_t>(c.j)];
    return {s_.parameters(pi.material, pj.material), effective_radius(pi.radius, pj.radius),
            effective_mass(pi.mass, pj.mass)};
  }

  void evaluate(const Contact& c, bool update, double time) {
    const auto& ps = s_.particles;
    const Particle& pi = ps[c.i];
    const bool wall = c.j < 0;
    const Particle* pj = wall ? nullptr : &ps[static_cast<std::size_t>(c.j)];
    const ContactPair pair = pair_of(c);
    const PairParameters& pp = pair.params;
    const double r_eff = pair.r_eff;
    const double m_eff = pair.m_eff;

    auto& rec = book_.touch(c.i, c.j, c.frame.overlap, time, update);
    const Vec3 zero = Vec3::Zero();
    const Wall* w = wall ? &s_.walls[static_cast<std::size_t>(-c.j - 1)] : nullptr;
    const ContactVelocity<double> cv = contact_velocity(c.frame, c.arms, v3(pi.v), v3(wall ? w->velocity : pj->v),
                                                        v3(kUseRotation ? pi.w : zero),
                                                        v3((kUseRotation && !wall) ? pj->w : zero));
    const NormalResult<double> nr = pp.normal.evaluate(c.frame.overlap, r_eff, m_eff, cv.vn);
    const TangentialStiffness<double> ts = model_.stiffness(pp.normal, nr, pp.tangential);
    const V3<double> force = v3(c.force);
    const V3<double> ft = force - nr.f_total * c.frame.n;
    const double mismatch = std::fabs(dot(force, c.frame.n) - nr.f_total) /
                            std::max({c.force.norm(), std::fabs(nr.f_total), 1e-300});
    checks_.max_normal_mismatch = std::max(checks_.max_normal_mismatch, mismatch);

    const TangentialInput<double> tin = tangential_input(c.frame.n, cv.vt, nr, ts, s_.dt, s_.mu, update);
    const std::array<double, T::history_size> carried = rec.history;  // the code's history, as the replica holds it
    History<double, T::history_size> history(std::span<double, T::history_size>(rec.history));
    TangentialOutput<double> to = model_.evaluate(history, tin);

    // the code's own elastic force, and its history carried to the next step, through the model's
    // history layout (model_info.h)
    V3<double> fe{};
    if constexpr (T::history_size > 0) {
      if (code_ == ReferenceCode::liggghts) {
        // LIGGGHTS' history is the model's own: `tangential history` keeps liggghts_history's layout,
        // the plugin (model/liggghts) the kernel's
        const V3<double> code_h(c.code_history[kElasticAt], c.code_history[kElasticAt + 1],
                                c.code_history[kElasticAt + 2]);
        fe = kForceLayout ? code_h : V3<double>(-ts.kt * code_h);
        for (std::size_t k = 0; k < T::history_size; ++k) history.set(k, c.code_history[k]);
      } else {
        // LAMMPS dumps no history: F_e = F_t + gamma_t v_t, in stick and in slip alike (the slip reset
        // makes the elastic part of the total at the limit the history)
        if (update) fe = ft + ts.gamma_t * cv.vt;
        history.set_vec(kElasticAt, kForceLayout ? fe : (ts.kt > 0.0 ? V3<double>(-fe / ts.kt) : V3<double>{}));
        if constexpr (kRadiusAt < T::history_size) history.set(kRadiusAt, update ? nr.a() : carried[kRadiusAt]);
      }
      const double scale = std::max({norm(fe), s_.mu * std::fabs(nr.f_total), ts.gamma_t * norm(cv.vt), 1e-300});
      if (update && norm(V3<double>(to.f_elastic - fe)) > kReplayElasticTolerance * scale) ++checks_.state_disagreements;
    }
    to.force = ft;
    to.f_elastic = fe;
    to.f_viscous = ft - fe;
    // a moving wall's power on the particle, F . v_wall, with the code's own force (the ledger's work_by_walls)
    const double wall_power = (wall && w->moving()) ? c.force.dot(w->velocity) : 0.0;
    book_.book(rec, c.i, c.j, c.frame, c.arms, nr, ts.kt, to, cv.vt, update, wall_power);
  }

  Scene& s_;
  T model_;
  ReferenceCode code_;
  ContactBook<T::history_size, F> book_;
  RollingStage rolling_;
  std::map<std::pair<std::size_t, long>, std::size_t> rolling_slot_;  // the rolling stage's slot of a contact
  ArmConvention arms_;
  ReplayChecks checks_;
  std::vector<Contact> contacts_;
  std::vector<Vec3> wall_force_, wall_torque_;
};

}  // namespace demv
