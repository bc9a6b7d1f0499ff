// contact_lanes.h — a batch of candidate contacts evaluated in lanes (lanes.h):
// the stepper's stages 1 and 2 (stepper.h head).
//
//   stage 1, frames   every candidate of the batch, kLaneWidth at a time: its
//                     particles' positions and radii gathered, the frame
//                     (contact_frame.h; periodic: the nearest image), and the
//                     touching ones (overlap > 0) kept, in candidate order, with
//                     their frame;
//   stage 2, forces   the touching ones, kLaneWidth at a time: velocities, R*,
//                     m*, the history and the ledger's state gathered; the normal
//                     slot, the model's k_t, gamma_t and evaluate(), the force and
//                     torques, the ledger's terms (contact_ledger.h); the history
//                     and the ledger's state stored back, the rest kept by the
//                     batch for stage 3 (the host's, in candidate order).
// A register's lanes share one pair's parameters: when the contacts of a register
// belong to several material pairs, it is evaluated once per pair and each lane
// keeps the evaluation of its own pair. Every lane's arithmetic is the scalar
// contact's (test_lanes.cpp), so a batch gives the bits of one contact at a time.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "../kernel/contact_frame.h"
#include "../kernel/inline.h"
#include "../kernel/lanes.h"
#include "../kernel/normal_force.h"
#include "../kernel/tangential_slot.h"
#include "../kernel/tangential_stiffness.h"
#include "contact_book.h"
#include "contact_ledger.h"
#include "features.h"
#include "scene.h"

namespace demv {

/// A candidate contact: particle i with particle j, or with wall -1 - j.
struct LaneCandidate {
  std::uint32_t i = 0;
  std::int32_t j = 0;
  std::int32_t slot = -1;     // its record in the book while it touches
  std::int32_t outcome = -1;  // threads: its entry of the outcomes when it touches a shared particle
  double r_eff = 0.0;         // R*: R_i R_j / (R_i + R_j), R_i for a wall
  double m_eff = 0.0;         // m*: m_i m_j / (m_i + m_j), m_i for a wall
  double ri = 0.0, rj = 0.0;  // the radii (a wall's: 0)
  const PairParameters* params = nullptr;  // its pair's slots (the material pair, or the wall's)
};

/// Candidates a batch holds (a multiple of every lane width).
inline constexpr std::size_t kContactBatch = 64;

/// The features the lanes depend on (the stepper instantiates ContactLanes<T, F & kLaneFeatures>:
/// walls and gravity change nothing in them).
inline constexpr unsigned kLaneFeatures = kLedger | kRotation | kPeriodic;

template <class T, unsigned F>
class ContactLanes {
  static_assert((F & ~kLaneFeatures) == 0, "ContactLanes<T, F & kLaneFeatures>");
  static constexpr bool kUseRotation = has(F, kRotation);
  static constexpr bool kUsePeriodic = has(F, kPeriodic);
  static constexpr std::size_t N = T::history_size;
  static constexpr std::size_t W = kLaneWidth;
  using L = Lanes;
  using Record = ContactRecord<N, has(F, kLedger)>;
  using Ledger = ContactLedger<has(F, kLedger)>;

 public:
  /// One batch: its touching contacts, in candidate order, and what stage 2 gives each. The
  /// lists are padded to whole registers with their last entry (lanes beyond n read it and store
  /// nothing).
  struct Batch {
    static constexpr std::size_t kRoom = kContactBatch + kLaneWidth;
    std::size_t n = 0;                     // touching contacts
    long pass = 0;                         // the force pass (ContactRecord::mark)
    std::array<std::uint32_t, kRoom> k{};  // their candidates
    std::array<std::uint8_t, kRoom> at{};  // their places in the batch (candidate k0 + at)
    std::array<Record*, kRoom> rec{};      // their records (the host's choice: the book's or a fresh one)
    // stage 1: every candidate's frame, by place in the batch
    alignas(64) std::array<double, kContactBatch> nx{}, ny{}, nz{}, overlap{};
    // stage 1: the touching contacts' overlaps, in order
    alignas(64) std::array<double, kRoom> touching_overlap{};
    // stage 2: what the host adds, in candidate order
    alignas(64) std::array<double, kRoom> fx{}, fy{}, fz{};     // force on i (minus on j)
    alignas(64) std::array<double, kRoom> tix{}, tiy{}, tiz{};  // torque on i (to subtract)
    alignas(64) std::array<double, kRoom> tjx{}, tjy{}, tjz{};  // torque on j (to subtract)
    alignas(64) std::array<double, kRoom> fn{};                 // the applied normal force
    alignas(64) std::array<double, kRoom> pe_normal{}, pe_tangential{}, coupling{}, friction{};  // ledger terms
    // stage 2, when the observer reads the contacts: the rest of a sample
    alignas(64) std::array<double, kRoom> ftx{}, fty{}, ftz{}, fex{}, fey{}, fez{}, lambda{}, state{};

    /// The list of touching contacts padded to whole registers (after the host sets rec).
    void pad() {
      if (n == 0) return;
      for (std::size_t t = n; t % kLaneWidth != 0; ++t) {
        k[t] = k[n - 1];
        at[t] = at[n - 1];
        rec[t] = rec[n - 1];
        touching_overlap[t] = touching_overlap[n - 1];
      }
    }
    PassTerms terms(std::size_t t) const { return {pe_normal[t], pe_tangential[t], coupling[t], friction[t], 0.0}; }
    SlipState slip_state(std::size_t t) const { return static_cast<SlipState>(static_cast<int>(state[t])); }
  };

  ContactLanes(const Scene& scene, const T& model) : s_(scene), model_(model) {}

  /// Stage 1 for the candidates [k0, k1), all pairs or all walls (`walls`): the touching ones into b.
  DEMV_FLATTEN void frames(const LaneCandidate* candidates, std::size_t k0, std::size_t k1, bool walls,
                           Batch& b) const {
    for (std::size_t g = k0; g < k1; g += W) {
      if (walls) {
        frame_lanes<true>(candidates, k0, g, std::min(W, k1 - g), b);
      } else {
        frame_lanes<false>(candidates, k0, g, std::min(W, k1 - g), b);
      }
    }
    b.n = 0;  // the touching ones, in candidate order
    for (std::size_t at = 0; at < k1 - k0; ++at) {
      b.k[b.n] = static_cast<std::uint32_t>(k0 + at);
      b.at[b.n] = static_cast<std::uint8_t>(at);
      b.touching_overlap[b.n] = b.overlap[at];
      b.n += b.overlap[at] > 0.0 ? 1 : 0;  // kept when touching (no branch)
    }
  }

  /// Stage 2 for every touching contact of b (whose records b.rec the host has set), in pass `pass`.
  DEMV_FLATTEN void forces(const LaneCandidate* candidates, Batch& b, bool walls, bool update_history,
                            bool want_samples, long pass) const {
    b.pass = pass;
    b.pad();
    for (std::size_t t = 0; t < b.n; t += W) {
      if (walls) {
        force_lanes<true>(candidates, b, t, std::min(W, b.n - t), update_history, want_samples);
      } else {
        force_lanes<false>(candidates, b, t, std::min(W, b.n - t), update_history, want_samples);
      }
    }
  }

 private:
  /// The lane value get(k) of the first n lanes, the last one's in the lanes beyond.
  template <class Get>
  DEMV_INLINE static L of(std::size_t n, Get&& get) {
    return L([&](auto k) { return get(std::min<std::size_t>(k, n - 1)); });
  }
  template <class Get>
  DEMV_INLINE static V3<L> of3(std::size_t n, Get&& get) {
    return V3<L>(of(n, [&](std::size_t k) { return get(k).x(); }), of(n, [&](std::size_t k) { return get(k).y(); }),
                 of(n, [&](std::size_t k) { return get(k).z(); }));
  }
  /// Lane value get(k) for every lane (a padded list: no lane beyond it).
  template <class Get>
  DEMV_INLINE static L all_of(Get&& get) {
    return L([&](auto k) { return get(static_cast<std::size_t>(k)); });
  }
  template <class Get>
  DEMV_INLINE static V3<L> all_of3(Get&& get) {
    return V3<L>(all_of([&](std::size_t k) { return get(k).x(); }), all_of([&](std::size_t k) { return get(k).y(); }),
                 all_of([&](std::size_t k) { return get(k).z(); }));
  }
  DEMV_INLINE static void store(const L& v, std::array<double, Batch::kRoom>& a, std::size_t t0) {
    v.copy_to(a.data() + t0, stdx::element_aligned);
  }

  template <bool Walls>
  DEMV_INLINE void frame_lanes(const LaneCandidate* c, std::size_t k0, std::size_t g, std::size_t n, Batch& b) const {
    const auto& ps = s_.particles;
    const V3<L> xi = of3(n, [&](std::size_t k) -> const Vec3& { return ps[c[g + k].i].x; });
    const L ri = of(n, [&](std::size_t k) { return c[g + k].ri; });
    ContactFrame<L> frame;
    if constexpr (Walls) {
      const auto wall = [&](std::size_t k) -> const Wall& { return s_.walls[static_cast<std::size_t>(-c[g + k].j - 1)]; };
      frame = sphere_plane_frame(xi, ri, of3(n, [&](std::size_t k) -> const Vec3& { return wall(k).point; }),
                                 of3(n, [&](std::size_t k) -> const Vec3& { return wall(k).normal; }));
    } else {
      const V3<L> xj = of3(n, [&](std::size_t k) -> const Vec3& { return ps[static_cast<std::size_t>(c[g + k].j)].x; });
      const L rj = of(n, [&](std::size_t k) { return c[g + k].rj; });
      if constexpr (kUsePeriodic) {
        const V3<L> d = s_.domain.nearest_lanes(xi - xj);
        frame = sphere_sphere_frame(xi, V3<L>(xi - d), ri, rj);
      } else {
        frame = sphere_sphere_frame(xi, xj, ri, rj);
      }
    }
    // whole registers into the batch (the places of lanes beyond n are never read)
    const std::size_t at = g - k0;
    frame.n.x.copy_to(b.nx.data() + at, stdx::element_aligned);
    frame.n.y.copy_to(b.ny.data() + at, stdx::element_aligned);
    frame.n.z.copy_to(b.nz.data() + at, stdx::element_aligned);
    frame.overlap.copy_to(b.overlap.data() + at, stdx::element_aligned);
  }

  template <bool Walls>
  DEMV_INLINE void force_lanes(const LaneCandidate* c, Batch& b, std::size_t t0, std::size_t n, bool update_history,
                               bool want_samples) const {
    const auto& ps = s_.particles;
    const auto cand = [&](std::size_t k) -> const LaneCandidate& { return c[b.k[t0 + k]]; };
    const auto from = [&](const std::array<double, kContactBatch>& a) {
      return all_of([&](std::size_t k) { return a[b.at[t0 + k]]; });
    };
    ContactFrame<L> frame;
    frame.n = V3<L>(from(b.nx), from(b.ny), from(b.nz));
    frame.overlap = L(b.touching_overlap.data() + t0, stdx::element_aligned);
    frame.radius_i = all_of([&](std::size_t k) { return cand(k).ri; });
    frame.radius_j = all_of([&](std::size_t k) { return cand(k).rj; });
    frame.wall = Walls;
    const ContactArms<L> arms = contact_arms(frame, T::arms);
    const V3<L> zero = zero3<L>();
    const V3<L> vi = all_of3([&](std::size_t k) -> const Vec3& { return ps[cand(k).i].v; });
    V3<L> wi = zero, vj = zero, wj = zero;
    if constexpr (kUseRotation) wi = all_of3([&](std::size_t k) -> const Vec3& { return ps[cand(k).i].w; });
    if constexpr (Walls) {  // a moving wall's surface velocity (at rest: 0, and vi - 0 is vi bit for bit)
      if (s_.any_moving_wall())
        vj = all_of3([&](std::size_t k) -> const Vec3& { return s_.walls[static_cast<std::size_t>(-cand(k).j - 1)].velocity; });
    } else {
      const auto pj = [&](std::size_t k) -> const Particle& { return ps[static_cast<std::size_t>(cand(k).j)]; };
      vj = all_of3([&](std::size_t k) -> const Vec3& { return pj(k).v; });
      if constexpr (kUseRotation) wj = all_of3([&](std::size_t k) -> const Vec3& { return pj(k).w; });
    }
    const ContactVelocity<L> cv = contact_velocity(frame, arms, vi, vj, wi, wj);
    const L r_eff = all_of([&](std::size_t k) { return cand(k).r_eff; });
    const L m_eff = all_of([&](std::size_t k) { return cand(k).m_eff; });
    // once per material pair among the lanes (one pair: once)
    const PairParameters* first_pair = cand(0).params;
    bool uniform = true;
    for (std::size_t k = 1; k < n; ++k) uniform = uniform && cand(k).params == first_pair;
    if (uniform) {
      evaluate_pair(*first_pair, b, t0, n, nullptr, frame, arms, cv, r_eff, m_eff, update_history, want_samples);
      return;
    }
    std::array<bool, W> done{};
    for (std::size_t first = 0; first < n; ++first) {
      if (done[first]) continue;
      const PairParameters* pp = cand(first).params;
      std::array<bool, W> mine{};
      for (std::size_t k = first; k < n; ++k) {
        mine[k] = cand(k).params == pp;
        done[k] = done[k] || mine[k];
      }
      evaluate_pair(*pp, b, t0, n, &mine, frame, arms, cv, r_eff, m_eff, update_history, want_samples);
    }
  }

  /// The lanes of one pair's parameters (all of them when `mine` is null); their results into b.
  DEMV_INLINE void evaluate_pair(const PairParameters& pp, Batch& b, std::size_t t0, std::size_t n,
                                 const std::array<bool, W>* mine, const ContactFrame<L>& frame,
                                 const ContactArms<L>& arms, const ContactVelocity<L>& cv, const L& r_eff,
                                 const L& m_eff, bool update_history, bool want_samples) const {
    Record* const* rec = b.rec.data() + t0;
    const NormalResult<L> nr = pp.normal.evaluate(frame.overlap, r_eff, m_eff, cv.vn);
    const TangentialStiffness<L> ts = model_.stiffness(pp.normal, nr, pp.tangential);
    History<L, N> history;
    for (std::size_t m = 0; m < N; ++m) history.v[m] = all_of([&](std::size_t k) { return rec[k]->history[m]; });
    const TangentialOutput<L> to =
        model_.evaluate(history, tangential_input(frame.n, cv.vt, nr, ts, s_.dt, L(s_.mu), update_history));
    const V3<L> force = nr.f_total * frame.n + to.force;
    V3<L> torque_i{}, torque_j{};
    if constexpr (kUseRotation) {
      const V3<L> tor = cross(frame.n, to.force);
      torque_i = arms.torque_i * tor;
      if (!frame.wall) torque_j = arms.torque_j * tor;
    }
    typename Ledger::template Terms<L> terms{};
    if constexpr (Ledger::kOn) {
      const V3<L> f_prev = V3<L>(all_of([&](std::size_t k) { return rec[k]->ls.f_prev.x; }),
                                 all_of([&](std::size_t k) { return rec[k]->ls.f_prev.y; }),
                                 all_of([&](std::size_t k) { return rec[k]->ls.f_prev.z; }));
      const L kt_prev = all_of([&](std::size_t k) { return rec[k]->ls.kt_prev; });
      terms = Ledger::terms(nr, to, ts.kt, f_prev, kt_prev, cv.vt, s_.dt, update_history);
    }
    // the records: their history, the ledger's state, the evaluation's mark and extremes
    alignas(64) std::array<std::array<double, W>, N == 0 ? 1 : N> h{};
    for (std::size_t m = 0; m < N; ++m) history.v[m].copy_to(h[m].data(), stdx::vector_aligned);
    alignas(64) std::array<double, W> fn{};
    nr.f_total.copy_to(fn.data(), stdx::vector_aligned);
    for (std::size_t k = 0; k < n; ++k) {
      if (mine && !(*mine)[k]) continue;
      Record& r = *rec[k];
      for (std::size_t m = 0; m < N; ++m) r.history[m] = h[m][k];
      r.mark(b.pass, b.touching_overlap[t0 + k], fn[k]);
      Ledger::settle(r.ls, k, frame, arms, nr, to, ts.kt);
    }
    // the batch's arrays: whole registers for one pair, else lane by lane
    const auto put = [&](const L& v, std::array<double, Batch::kRoom>& a) {
      if (!mine) {
        store(v, a, t0);
        return;
      }
      for (std::size_t k = 0; k < n; ++k)
        if ((*mine)[k]) a[t0 + k] = v[k];
    };
    put(force.x, b.fx);
    put(force.y, b.fy);
    put(force.z, b.fz);
    if constexpr (kUseRotation) {
      put(torque_i.x, b.tix);
      put(torque_i.y, b.tiy);
      put(torque_i.z, b.tiz);
      put(torque_j.x, b.tjx);
      put(torque_j.y, b.tjy);
      put(torque_j.z, b.tjz);
    }
    put(nr.f_total, b.fn);
    if constexpr (Ledger::kOn) {
      put(terms.pe_normal, b.pe_normal);
      put(terms.pe_tangential, b.pe_tangential);
      put(terms.coupling, b.coupling);
      put(terms.friction, b.friction);
    }
    if (want_samples) {
      put(to.force.x, b.ftx);
      put(to.force.y, b.fty);
      put(to.force.z, b.ftz);
      put(to.f_elastic.x, b.fex);
      put(to.f_elastic.y, b.fey);
      put(to.f_elastic.z, b.fez);
      put(to.lambda, b.lambda);
      put(to.state, b.state);  // the state's code in a lane of doubles (tangential_slot.h)
    }
  }

  const Scene& s_;
  T model_;
};

}  // namespace demv
