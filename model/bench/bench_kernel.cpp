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
//   build/bin/bench_kernel [--benchmark_filter=proposed] [--benchmark_format=json]
// Counters: time_per_contact, the CPU time per contact evaluation (Google Benchmark's rate counters
// divide by CPU time); slip_fraction, the share of evaluations that were not stick (the models report
// stick, slip inside the step or slip from the start).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "model/engine/tangential_models.h"
#include "model/kernel/contact_frame.h"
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
  const double evaluations = static_cast<double>(state.iterations()) * static_cast<double>(kContacts);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(kContacts));
  state.counters["time_per_contact"] =
      benchmark::Counter(evaluations, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["slip_fraction"] = evaluations > 0 ? static_cast<double>(slipping) / evaluations : 0.0;
}

template <class T>
void register_model(const std::string& name, T model = T{}) {
  benchmark::RegisterBenchmark((name + "/ledger_off").c_str(),
                               [model](benchmark::State& s) { contact_evaluation<T, false>(s, model); });
  benchmark::RegisterBenchmark((name + "/ledger_on").c_str(),
                               [model](benchmark::State& s) { contact_evaluation<T, true>(s, model); });
}

}  // namespace

int main(int argc, char** argv) {
  demv::for_each_type<demv::TangentialModels>([]<class T>(std::size_t) { register_model<T>(std::string(T::name)); });
  demv::ProposedTangential total;
  total.check = demv::CoulombCheck::total;
  register_model("proposed_total_check", total);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
