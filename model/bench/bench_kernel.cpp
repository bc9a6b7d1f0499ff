// bench_kernel.cpp — measures the nanoseconds one contact evaluation takes in the kernel, for every
// tangential model, with the energy-ledger terms computed and without (Google Benchmark).
//
// One evaluation is what the stepper does for a touching sphere-sphere pair (model/engine/stepper.h,
// interact()): the frame (sphere_sphere_frame), the contact arms and the relative velocity, the
// normal slot (Hertz, LIGGGHTS damping), the model's stiffness() and its evaluate() on the contact's
// history span; the force and torques are accumulated per contact. With the ledger: the terms the
// contact book adds per contact (pe_normal, pe_tangential, coupling, diss_friction from
// model/kernel/tangential_ledger.h, and the viscous powers integrated by the trapezoidal rule).
// No neighbour search, no integration: the kernel alone.
//
// The contacts: a fixed set of kContacts touching pairs of 1 mm spheres (E = 5e7 Pa, nu = 0.25,
// rho = 2500 kg/m^3, e = 0.9, mu = 0.3, dt = 1e-6 s, the bench beds' material), overlaps up to 2.5 % of
// R, random normals and velocities (seeded). The velocities change sign every kFlipPasses passes over
// the set, so the histories load and unload; the speeds span three decades (1 mm/s .. 1 m/s), so that
// the slow contacts stick throughout and the fast ones reach the friction limit and slip.
//
// Two paths per model: `scalar`, one contact at a time (L = double: the replay's and the plugin's
// path), and `lanes`, kLaneWidth contacts per register (L = Lanes, model/kernel/lanes.h: the
// stepper's), the contacts' values in structure-of-arrays blocks; the same law, the same bits.
//
// The roofline line (`roofline/sqrt6_div4`): the time of the square roots and divisions of one
// contact of `proposed` alone (hertz, liggghts damping, elastic Coulomb check, ledger off), on
// independent lanes, so the throughput of the divider, not its latency, bounds it:
//   sqrt: |d| (contact_frame.h), a = sqrt(R* delta) (normal_elastic.h), sqrt(S_n m*)
//         (normal_damping.h), r_t = sqrt(k_t / S_n) (tangential_stiffness.h),
//         sqrt(|F|^2 / |F_p|^2) (rotate_into_plane), |F| (scale_to_magnitude)       = 6
//   div:  1 / |d|, k_t / S_n, |F|^2 / |F_p|^2, F_lim / |F|                           = 4
// (slip_fraction's square root and division come on top in a register where a contact reaches
// the limit in the step; the ledger adds 1/(2 k_t), 1/k_t, 1/k_t,prev and the three of F / k_t).
//
//   build/bin/bench_kernel [--benchmark_filter=proposed] [--benchmark_format=json]
// Counters: time_per_contact, the CPU time per contact evaluation (Google Benchmark's rate counters
// divide by CPU time); slip_fraction, the share of evaluations that were not stick (the models report
// stick, slip inside the step or slip from the start).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "model/engine/tangential_models.h"
#include "model/kernel/contact_frame.h"
#include "model/kernel/lanes.h"
#include "model/kernel/materials.h"
#include "model/kernel/normal_force.h"
#include "model/kernel/tangential_ledger.h"
#include "model/kernel/tangential_stiffness.h"

namespace {

using demv::Vec3;

constexpr std::size_t kContacts = 1024;
constexpr double kRadius = 1.0e-3;
constexpr double kDensity = 2500.0;
constexpr double kDt = 1.0e-6;
constexpr double kMu = 0.3;
constexpr long kFlipPasses = 32;

struct ContactSample {
  Vec3 xi, xj, vi, vj, wi, wj;
};

/// The contact set as structure-of-arrays blocks (the lane path's loads are whole registers).
struct ContactColumns {
  std::array<std::vector<double>, 18> c;  // xi, xj, vi, vj, wi, wj: x, y, z each
  explicit ContactColumns(const std::vector<ContactSample>& s) {
    for (auto& v : c) v.resize(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) {
      const Vec3* q[6] = {&s[k].xi, &s[k].xj, &s[k].vi, &s[k].vj, &s[k].wi, &s[k].wj};
      for (int m = 0; m < 6; ++m)
        for (int d = 0; d < 3; ++d) c[static_cast<std::size_t>(3 * m + d)][k] = (*q[m])[d];
    }
  }
};

/// The contact set (seeded: the same every run).
std::vector<ContactSample> make_contacts() {
  std::mt19937_64 rng(20240612);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ContactSample> out(kContacts);
  for (ContactSample& c : out) {
    Vec3 n;
    do {
      n = Vec3(u(rng), u(rng), u(rng));
    } while (n.squaredNorm() < 1e-3 || n.squaredNorm() > 1.0);
    n.normalize();
    const double overlap = kRadius * 0.025 * (0.02 + 0.98 * unit(rng));
    c.xi = Vec3(u(rng), u(rng), u(rng)) * 0.02;
    c.xj = c.xi - (2.0 * kRadius - overlap) * n;
    const double speed = 1e-3 * std::pow(10.0, 3.0 * unit(rng));  // 1e-3 .. 1 m/s
    c.vi = Vec3(u(rng), u(rng), u(rng)) * speed;
    c.vj = Vec3(u(rng), u(rng), u(rng)) * speed;
    c.wi = Vec3(u(rng), u(rng), u(rng)) * (speed / kRadius);
    c.wj = Vec3(u(rng), u(rng), u(rng)) * (speed / kRadius);
  }
  return out;
}

demv::PairParameters bed_pair() {
  const demv::Material m{5.0e7, 0.25, kDensity};
  demv::PairParameters p;
  p.normal.elastic = demv::HertzElastic{demv::effective_youngs_modulus(m, m)};
  p.normal.damping = demv::LiggghtsDamping{demv::restitution_to_beta(0.9), true};
  p.tangential.kt_over_kn = 1.0;
  p.tangential.shear_eff = demv::effective_shear_modulus(m, m);
  // a constant k_t for the model that takes one (lammps_linear_history): 8 G* a at 1 % overlap
  p.tangential.kt = 8.0 * p.tangential.shear_eff * std::sqrt(0.5 * kRadius * 0.01 * kRadius);
  return p;
}

/// What the contact book keeps per contact for the ledger.
struct LedgerState {
  demv::V3<double> f_prev{};
  double kt_prev = 0.0;
  double power_prev = 0.0;
};

struct LedgerSums {
  double pe_normal = 0.0, pe_tangential = 0.0, coupling = 0.0, diss_friction = 0.0, diss_viscous = 0.0;
};

/// The counters of a contact benchmark: items, time_per_contact (CPU time over the evaluations),
/// slip_fraction (the evaluations that were not stick).
void report_per_contact(benchmark::State& state, long slipping) {
  const double evaluations = static_cast<double>(state.iterations()) * static_cast<double>(kContacts);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(kContacts));
  state.counters["time_per_contact"] =
      benchmark::Counter(evaluations, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["slip_fraction"] = evaluations > 0 ? static_cast<double>(slipping) / evaluations : 0.0;
}

template <class T, bool kLedger>
void contact_evaluation(benchmark::State& state, T model) {
  const std::vector<ContactSample> contacts = make_contacts();
  const demv::PairParameters pp = bed_pair();
  const double mass = demv::sphere_mass(kRadius, kDensity);
  const double r_eff = demv::effective_radius(kRadius, kRadius);
  const double m_eff = demv::effective_mass(mass, mass);
  std::vector<double> history(kContacts * (T::history_size > 0 ? T::history_size : 1), 0.0);
  std::vector<LedgerState> ledger_state(kContacts);
  std::vector<demv::V3<double>> force(kContacts), torque(kContacts);
  LedgerSums sums;
  long pass = 0;
  long slipping = 0;
  for (auto _ : state) {
    const double sign = ((pass++ / kFlipPasses) & 1) ? -1.0 : 1.0;
    for (std::size_t k = 0; k < kContacts; ++k) {
      const ContactSample& c = contacts[k];
      using V = demv::V3<double>;
      const demv::ContactFrame<double> frame = demv::sphere_sphere_frame(demv::v3(c.xi), demv::v3(c.xj), kRadius, kRadius);
      const demv::ContactArms<double> arms = demv::contact_arms(frame, T::arms);
      const demv::ContactVelocity<double> cv = demv::contact_velocity(
          frame, arms, demv::v3(sign * c.vi), demv::v3(sign * c.vj), demv::v3(sign * c.wi), demv::v3(sign * c.wj));
      const demv::NormalResult<double> nr = pp.normal.evaluate(frame.overlap, r_eff, m_eff, cv.vn);
      const demv::TangentialStiffness<double> ts = model.stiffness(pp.normal, nr, pp.tangential);
      demv::History<double, T::history_size> h(
          std::span<double, T::history_size>(history.data() + k * T::history_size, T::history_size));
      const demv::TangentialOutput<double> to =
          model.evaluate(h, demv::tangential_input(frame.n, cv.vt, nr, ts, kDt, kMu, /*update_history=*/true));
      slipping += to.state != demv::SlipState::stick;
      force[k] += V(nr.f_total * frame.n + to.force);
      torque[k] -= V(arms.torque_i * demv::cross(frame.n, to.force));
      if constexpr (kLedger) {
        LedgerState& ls = ledger_state[k];
        sums.pe_normal += nr.potential();
        sums.pe_tangential += demv::spring_energy(to.f_elastic, ts.kt);
        sums.coupling += demv::coupling_increment(demv::squared_norm(ls.f_prev), ls.kt_prev, ts.kt);
        sums.diss_friction += demv::friction_increment(to.f_start, to.f_elastic, cv.vt, kDt, ts.kt);
        const double power = -(nr.f_damping * cv.vn + demv::dot(to.f_viscous, cv.vt));
        sums.diss_viscous += 0.5 * kDt * (ls.power_prev + power);
        ls.power_prev = power;
        ls.f_prev = to.f_elastic;
        ls.kt_prev = ts.kt;
      }
    }
    benchmark::DoNotOptimize(force.data());
    benchmark::DoNotOptimize(torque.data());
    benchmark::DoNotOptimize(sums);
    benchmark::ClobberMemory();
  }
  report_per_contact(state, slipping);
}


/// The lane path: the same evaluation, kLaneWidth contacts per register, values loaded from and
/// stored to structure-of-arrays columns (the history too).
template <class T, bool kLedger>
void contact_evaluation_lanes(benchmark::State& state, T model) {
  using L = demv::Lanes;
  using V = demv::V3<L>;
  constexpr std::size_t W = demv::kLaneWidth;
  constexpr std::size_t N = T::history_size;
  static_assert(kContacts % W == 0);
  const ContactColumns in(make_contacts());
  const demv::PairParameters pp = bed_pair();
  const double mass = demv::sphere_mass(kRadius, kDensity);
  const L r_eff(demv::effective_radius(kRadius, kRadius));
  const L m_eff(demv::effective_mass(mass, mass));
  const L radius(kRadius);
  std::array<std::vector<double>, N + 1> history;  // column k of the history (one spare for N = 0)
  for (auto& h : history) h.assign(kContacts, 0.0);
  std::array<std::vector<double>, 5> ledger;  // what the ledger keeps per contact: f_prev (3), kt_prev, power_prev
  for (auto& l : ledger) l.assign(kContacts, 0.0);
  std::array<std::vector<double>, 6> out;  // force and torque on i
  for (auto& o : out) o.assign(kContacts, 0.0);
  L pe_normal(0.0), pe_tangential(0.0), coupling(0.0), diss_friction(0.0), diss_viscous(0.0);
  long pass = 0;
  long slipping = 0;
  const auto load = [](const std::vector<double>& col, std::size_t k) {
    return L(col.data() + k, demv::stdx::element_aligned);
  };
  const auto load3 = [&](std::size_t m, std::size_t k) {
    return V(load(in.c[3 * m], k), load(in.c[3 * m + 1], k), load(in.c[3 * m + 2], k));
  };
  for (auto _ : state) {
    const L sign(((pass++ / kFlipPasses) & 1) ? -1.0 : 1.0);
    for (std::size_t k = 0; k < kContacts; k += W) {
      const demv::ContactFrame<L> frame = demv::sphere_sphere_frame(load3(0, k), load3(1, k), radius, radius);
      const demv::ContactArms<L> arms = demv::contact_arms(frame, T::arms);
      const demv::ContactVelocity<L> cv = demv::contact_velocity(frame, arms, V(sign * load3(2, k)),
                                                                 V(sign * load3(3, k)), V(sign * load3(4, k)),
                                                                 V(sign * load3(5, k)));
      const demv::NormalResult<L> nr = pp.normal.evaluate(frame.overlap, r_eff, m_eff, cv.vn);
      const demv::TangentialStiffness<L> ts = model.stiffness(pp.normal, nr, pp.tangential);
      demv::History<L, N> h;
      for (std::size_t m = 0; m < N; ++m) h.v[m] = load(history[m], k);
      const demv::TangentialOutput<L> to =
          model.evaluate(h, demv::tangential_input(frame.n, cv.vt, nr, ts, kDt, L(kMu), /*update_history=*/true));
      for (std::size_t m = 0; m < N; ++m) h.v[m].copy_to(history[m].data() + k, demv::stdx::element_aligned);
      slipping += static_cast<long>(demv::stdx::popcount(to.state != 0.0));
      const V f = nr.f_total * frame.n + to.force;
      const V t = arms.torque_i * demv::cross(frame.n, to.force);
      const L* fs[3] = {&f.x, &f.y, &f.z};
      const L* ts3[3] = {&t.x, &t.y, &t.z};
      for (int d = 0; d < 3; ++d) {
        (load(out[d], k) + *fs[d]).copy_to(out[d].data() + k, demv::stdx::element_aligned);
        (load(out[3 + d], k) - *ts3[d]).copy_to(out[3 + d].data() + k, demv::stdx::element_aligned);
      }
      if constexpr (kLedger) {
        const V f_prev(load(ledger[0], k), load(ledger[1], k), load(ledger[2], k));
        const L kt_prev = load(ledger[3], k);
        const L power_prev = load(ledger[4], k);
        pe_normal += nr.potential();
        pe_tangential += demv::spring_energy(to.f_elastic, ts.kt);
        coupling += demv::coupling_increment(demv::squared_norm(f_prev), kt_prev, ts.kt);
        diss_friction += demv::friction_increment(to.f_start, to.f_elastic, cv.vt, kDt, ts.kt);
        const L power = -(nr.f_damping * cv.vn + demv::dot(to.f_viscous, cv.vt));
        diss_viscous += 0.5 * kDt * (power_prev + power);
        power.copy_to(ledger[4].data() + k, demv::stdx::element_aligned);
        to.f_elastic.x.copy_to(ledger[0].data() + k, demv::stdx::element_aligned);
        to.f_elastic.y.copy_to(ledger[1].data() + k, demv::stdx::element_aligned);
        to.f_elastic.z.copy_to(ledger[2].data() + k, demv::stdx::element_aligned);
        ts.kt.copy_to(ledger[3].data() + k, demv::stdx::element_aligned);
      }
    }
    benchmark::DoNotOptimize(out[0].data());
    benchmark::DoNotOptimize(out[3].data());
    double sums[5] = {demv::stdx::reduce(pe_normal), demv::stdx::reduce(pe_tangential), demv::stdx::reduce(coupling),
                      demv::stdx::reduce(diss_friction), demv::stdx::reduce(diss_viscous)};
    benchmark::DoNotOptimize(sums);
    benchmark::ClobberMemory();
  }
  report_per_contact(state, slipping);
  state.counters["lanes"] = static_cast<double>(W);
}

/// The roofline: kSqrtPerContact square roots and kDivPerContact divisions per contact (the
/// count of proposed's path, file head), on independent lanes, nothing else but the loads and a sum.
constexpr int kSqrtPerContact = 6;
constexpr int kDivPerContact = 4;
void roofline(benchmark::State& state) {
  using L = demv::Lanes;
  constexpr std::size_t W = demv::kLaneWidth;
  std::vector<double> x(kContacts);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(1.0, 2.0);
  for (double& v : x) v = u(rng);
  std::vector<double> y(kContacts, 0.0);
  for (auto _ : state) {
    for (std::size_t k = 0; k < kContacts; k += W) {
      const L v(x.data() + k, demv::stdx::element_aligned);
      L acc(0.0);
      for (int m = 0; m < kSqrtPerContact; ++m) acc += demv::lane_sqrt(L(v + static_cast<double>(m)));
      for (int m = 0; m < kDivPerContact; ++m) acc += static_cast<double>(m + 1) / v;
      acc.copy_to(y.data() + k, demv::stdx::element_aligned);
    }
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
  const double evaluations = static_cast<double>(state.iterations()) * static_cast<double>(kContacts);
  state.counters["time_per_contact"] =
      benchmark::Counter(evaluations, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["lanes"] = static_cast<double>(W);
}

template <class T>
void register_model(const std::string& name, T model = T{}) {
  benchmark::RegisterBenchmark((name + "/scalar/ledger_off").c_str(),
                               [model](benchmark::State& s) { contact_evaluation<T, false>(s, model); });
  benchmark::RegisterBenchmark((name + "/scalar/ledger_on").c_str(),
                               [model](benchmark::State& s) { contact_evaluation<T, true>(s, model); });
  benchmark::RegisterBenchmark((name + "/lanes/ledger_off").c_str(),
                               [model](benchmark::State& s) { contact_evaluation_lanes<T, false>(s, model); });
  benchmark::RegisterBenchmark((name + "/lanes/ledger_on").c_str(),
                               [model](benchmark::State& s) { contact_evaluation_lanes<T, true>(s, model); });
}

}  // namespace

int main(int argc, char** argv) {
  demv::for_each_type<demv::TangentialModels>([]<class T>(std::size_t) { register_model<T>(std::string(T::name)); });
  demv::ProposedTangential total;
  total.check = demv::CoulombCheck::total;
  register_model("proposed_total_check", total);
  benchmark::RegisterBenchmark("roofline/sqrt6_div4", roofline);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
