// The lane path gives the bits of the scalar path (model/kernel/lanes.h): every
// tangential model, both Coulomb checks, both normal laws and every damping law,
// evaluated for one contact at a time and for registers of 2, 4 and 8 contacts
// (whatever the build's instruction set: FixedLanes<W>), on contacts that stick,
// slip inside the step, slip from the start, unload, have a zero velocity or a
// force along the normal; every output of the frame, the normal slot, the
// stiffness, the model, its history and the ledger terms compared bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "model/engine/tangential_models.h"
#include "model/kernel/contact_frame.h"
#include "model/kernel/materials.h"
#include "model/kernel/normal_force.h"
#include "model/kernel/tangential_ledger.h"
#include "model/kernel/tangential_stiffness.h"

namespace demv {
namespace {

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same(const V3<double>& a, const V3<double>& b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }

/// One contact's state: positions, velocities, spins, radii, masses, a stored history.
struct State {
  V3<double> xi, xj, vi, vj, wi, wj;
  double ri = 0, rj = 0, mi = 0, mj = 0;
  std::vector<double> history;
  V3<double> f_prev;  // the ledger's elastic force of the last step
  double kt_prev = 0;
  bool wall = false;
};

/// What one evaluation gives, for the comparison.
struct Result {
  std::vector<double> values;
  std::vector<double> history;
  SlipState state = SlipState::stick;
};

constexpr double kDt = 1.0e-6;
constexpr double kMu = 0.3;

template <class T, class L>
void evaluate(const T& model, const PairParameters& pp, const std::vector<State>& states, std::size_t first, bool update,
              std::vector<Result>& out) {
  constexpr std::size_t W = width_of<L>;
  constexpr std::size_t N = T::history_size;
  const auto gather = [&](auto get) {
    if constexpr (is_scalar_lane<L>) {
      return get(states[first]);
    } else {
      return L([&](auto k) { return get(states[first + k]); });
    }
  };
  const auto gather3 = [&](auto get) {
    return V3<L>(gather([&](const State& s) { return get(s).x; }), gather([&](const State& s) { return get(s).y; }),
                 gather([&](const State& s) { return get(s).z; }));
  };
  const bool wall = states[first].wall;
  const L ri = gather([](const State& s) { return s.ri; });
  const L rj = gather([](const State& s) { return s.rj; });
  const ContactFrame<L> frame = wall ? sphere_plane_frame(gather3([](const State& s) { return s.xi; }), ri,
                                                          gather3([](const State& s) { return s.xj; }),
                                                          V3<L>(L(0.0), L(0.0), L(1.0)))
                                     : sphere_sphere_frame(gather3([](const State& s) { return s.xi; }),
                                                           gather3([](const State& s) { return s.xj; }), ri, rj);
  const ContactArms<L> arms = contact_arms(frame, T::arms);
  const V3<L> zero = zero3<L>();
  const ContactVelocity<L> cv = contact_velocity(frame, arms, gather3([](const State& s) { return s.vi; }),
                                                 wall ? zero : gather3([](const State& s) { return s.vj; }),
                                                 gather3([](const State& s) { return s.wi; }),
                                                 wall ? zero : gather3([](const State& s) { return s.wj; }));
  const L r_eff = gather([](const State& s) { return s.wall ? s.ri : effective_radius(s.ri, s.rj); });
  const L m_eff = gather([](const State& s) { return s.wall ? s.mi : effective_mass(s.mi, s.mj); });
  const NormalResult<L> nr = pp.normal.evaluate(frame.overlap, r_eff, m_eff, cv.vn);
  const TangentialStiffness<L> ts = model.stiffness(pp.normal, nr, pp.tangential);
  std::array<double, N> scalar_history{};
  History<L, N> h = [&] {
    if constexpr (is_scalar_lane<L>) {
      for (std::size_t k = 0; k < N; ++k) scalar_history[k] = states[first].history[k];
      return History<double, N>(std::span<double, N>(scalar_history));
    } else {
      History<L, N> lanes;
      for (std::size_t k = 0; k < N; ++k) lanes.v[k] = gather([&](const State& s) { return s.history[k]; });
      return lanes;
    }
  }();
  const TangentialOutput<L> to = model.evaluate(h, tangential_input(frame.n, cv.vt, nr, ts, kDt, L(kMu), update));
  const V3<L> f_prev = gather3([](const State& s) { return s.f_prev; });
  const L kt_prev = gather([](const State& s) { return s.kt_prev; });
  const L pe_t = spring_energy(to.f_elastic, ts.kt);
  const L coupling = coupling_increment(squared_norm(f_prev), kt_prev, ts.kt);
  const L friction = friction_increment(to.f_start, to.f_elastic, cv.vt, kDt, ts.kt);
  const V3<L> force = nr.f_total * frame.n + to.force;
  const V3<L> torque_i = arms.torque_i * cross(frame.n, to.force);
  for (std::size_t k = 0; k < W; ++k) {
    Result r;
    const auto put = [&](const L& v) { r.values.push_back(lane(v, k)); };
    const auto put3 = [&](const V3<L>& v) {
      put(v.x);
      put(v.y);
      put(v.z);
    };
    put3(frame.n);
    put(frame.r);
    put(frame.overlap);
    put(arms.velocity_i);
    put(arms.torque_j);
    put(cv.vn);
    put3(cv.vt);
    put(nr.elastic.a);
    put(nr.elastic.kn);
    put(nr.elastic.sn);
    put(nr.elastic.potential);
    put(nr.gamma_n);
    put(nr.f_total);
    put(nr.f_damping);
    put(ts.kt);
    put(ts.gamma_t);
    put3(to.force);
    put3(to.f_start);
    put3(to.f_elastic);
    put3(to.f_viscous);
    put(to.lambda);
    r.state = state_of<L>(to.state, k);
    r.values.push_back(static_cast<double>(r.state));
    put(pe_t);
    put(coupling);
    put(friction);
    put3(force);
    put3(torque_i);
    for (std::size_t m = 0; m < N; ++m) {
      if constexpr (is_scalar_lane<L>) {
        r.history.push_back(scalar_history[m]);
      } else {
        r.history.push_back(h.v[m][k]);
      }
    }
    out.push_back(r);
  }
}

/// Contacts of every regime, seeded: random normals, overlaps up to 2 % of R, speeds over five
/// decades, spins, stored histories from zero to beyond the friction limit, some along the normal.
std::vector<State> make_states(std::size_t n, std::size_t history_size, bool wall, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  std::vector<State> out(n);
  for (std::size_t c = 0; c < n; ++c) {
    State& s = out[c];
    s.wall = wall;
    s.ri = 1e-3 * (0.5 + unit(rng));
    s.rj = 1e-3 * (0.5 + unit(rng));
    s.mi = 2500.0 * 4.0 / 3.0 * 3.14159 * s.ri * s.ri * s.ri;
    s.mj = 2500.0 * 4.0 / 3.0 * 3.14159 * s.rj * s.rj * s.rj;
    V3<double> n3(u(rng), u(rng), u(rng));
    if (wall) n3 = V3<double>(0.0, 0.0, 1.0);
    n3 = n3 * (1.0 / norm(n3));
    const double overlap = (c % 17 == 0 ? -0.001 : 0.02 * unit(rng)) * std::min(s.ri, s.rj);
    s.xi = V3<double>(u(rng), u(rng), u(rng)) * 0.01;
    s.xj = wall ? V3<double>(0.0, 0.0, s.xi.z - (s.ri - overlap)) : V3<double>(s.xi - (s.ri + s.rj - overlap) * n3);
    const double speed = 1e-4 * std::pow(10.0, 5.0 * unit(rng));
    const bool still = c % 13 == 0;
    s.vi = still ? V3<double>() : V3<double>(u(rng), u(rng), u(rng)) * speed;
    s.vj = V3<double>(u(rng), u(rng), u(rng)) * speed;
    s.wi = V3<double>(u(rng), u(rng), u(rng)) * (speed / s.ri);
    s.wj = V3<double>(u(rng), u(rng), u(rng)) * (speed / s.rj);
    s.history.assign(history_size, 0.0);
    const double scale = c % 5 == 0 ? 0.0 : std::pow(10.0, -6.0 + 4.0 * unit(rng));
    for (std::size_t k = 0; k < history_size; ++k) s.history[k] = u(rng) * scale;
    if (history_size >= 3 && c % 11 == 0)  // along the normal: no tangential direction
      for (int k = 0; k < 3; ++k) s.history[static_cast<std::size_t>(k)] = (k == 0 ? n3.x : k == 1 ? n3.y : n3.z) * scale;
    if (history_size == 4) s.history[3] = c % 3 == 0 ? 0.0 : 1e-5 * unit(rng);  // LAMMPS _rescale: a_old
    s.f_prev = V3<double>(u(rng), u(rng), u(rng)) * scale;
    s.kt_prev = c % 7 == 0 ? 0.0 : 1e3 * unit(rng);
  }
  return out;
}

std::vector<PairParameters> parameter_sets() {
  const Material m{5.0e7, 0.25, 2500.0};
  std::vector<PairParameters> out;
  for (int law = 0; law < 2; ++law) {
    for (int d = 0; d < 5; ++d) {
      PairParameters p;
      if (law == 0) {
        p.normal.elastic = HookeElastic{1.0e5};
      } else {
        p.normal.elastic = HertzElastic{effective_youngs_modulus(m, m)};
      }
      switch (d) {
        case 0: p.normal.damping = LiggghtsDamping{restitution_to_beta(0.7), law == 1}; break;
        case 1: p.normal.damping = TsujiDamping{tsuji_alpha_pair(0.8)}; break;
        case 2: p.normal.damping = ViscoelasticDamping{3.0e3}; break;
        case 3: p.normal.damping = MassVelocityDamping{2.0e3}; break;
        default: p.normal.damping = VelocityDamping{0.05}; break;
      }
      p.normal.limit_force = d % 2 == 1;
      p.tangential.kt_over_kn = d == 4 ? 0.4 : 1.0;
      p.tangential.shear_eff = effective_shear_modulus(m, m);
      if (d == 3) p.tangential.damping_ratio = 0.5;
      if (d == 2) p.tangential.kt = 2.0e3;
      out.push_back(p);
    }
  }
  return out;
}

template <class T, class L>
void expect_lanes_equal_scalar(const T& model, const std::string& label) {
  constexpr std::size_t W = width_of<L>;
  const std::vector<PairParameters> sets = parameter_sets();
  for (std::size_t p = 0; p < sets.size(); ++p) {
    for (const bool wall : {false, true}) {
      for (const bool update : {true, false}) {
        const std::vector<State> states = make_states(8 * 64, T::history_size, wall, 1234u + static_cast<unsigned>(p));
        std::vector<Result> scalar, lanes;
        for (std::size_t c = 0; c < states.size(); ++c) evaluate<T, double>(model, sets[p], states, c, update, scalar);
        for (std::size_t c = 0; c < states.size(); c += W) evaluate<T, L>(model, sets[p], states, c, update, lanes);
        ASSERT_EQ(scalar.size(), lanes.size());
        for (std::size_t c = 0; c < scalar.size(); ++c) {
          // a separated pair: the engine evaluates its frame only (the overlap decides; no lane beyond is stored)
          const std::size_t compared = states[c].ri + (states[c].wall ? 0.0 : states[c].rj) > 0.0 &&
                                               !(scalar[c].values[4] > 0.0)
                                           ? 5
                                           : scalar[c].values.size();
          for (std::size_t v = 0; v < compared; ++v)
            ASSERT_TRUE(same(scalar[c].values[v], lanes[c].values[v]))
                << label << " width " << W << " parameters " << p << (wall ? " wall" : " pair")
                << (update ? "" : " set-up") << " contact " << c << " value " << v << ": " << scalar[c].values[v]
                << " vs " << lanes[c].values[v];
          for (std::size_t v = 0; compared > 5 && v < scalar[c].history.size(); ++v)
            ASSERT_TRUE(same(scalar[c].history[v], lanes[c].history[v]))
                << label << " width " << W << " contact " << c << " history " << v;
        }
      }
    }
  }
}

template <class L>
void every_model() {
  for_each_type<TangentialModels>([]<class T>(std::size_t) {
    expect_lanes_equal_scalar<T, L>(T{}, std::string(T::name));
    if constexpr (HasCoulombCheck<T>) {
      T total{};
      total.check = CoulombCheck::total;
      expect_lanes_equal_scalar<T, L>(total, std::string(T::name) + " (coulomb_check total)");
    }
  });
}

TEST(Lanes, TwoLanesGiveTheScalarsBits) { every_model<FixedLanes<2>>(); }
TEST(Lanes, FourLanesGiveTheScalarsBits) { every_model<FixedLanes<4>>(); }
TEST(Lanes, EightLanesGiveTheScalarsBits) { every_model<FixedLanes<8>>(); }
TEST(Lanes, TheBuildsLanesGiveTheScalarsBits) { every_model<Lanes>(); }

/// The test sees every regime: stick, slip inside the step and slip from the start occur.
TEST(Lanes, TheContactsCoverEveryRegime) {
  std::array<int, 3> seen{};
  const std::vector<State> states = make_states(8 * 64, 3, false, 1234u);
  std::vector<Result> out;
  for (std::size_t c = 0; c < states.size(); ++c)
    evaluate<ProposedTangential, double>(ProposedTangential{}, parameter_sets()[5], states, c, true, out);
  for (const Result& r : out) ++seen[static_cast<std::size_t>(r.state)];
  EXPECT_GT(seen[0], 10);
  EXPECT_GT(seen[1], 10);
  EXPECT_GT(seen[2], 10);
}

}  // namespace
}  // namespace demv
