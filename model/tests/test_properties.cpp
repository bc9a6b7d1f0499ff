// Property tests (issue 13) over random collisions, seeded (the same draws on
// every run): two spheres, or a sphere and a wall, with random radii, speeds,
// impact angles, spins, materials, restitution, friction and normal law, within
// the valid ranges of cases/README.md. For every tangential model:
//   - every value of every step is finite;
//   - the mechanical energy (kinetic + potential, with the coupling term: what
//     a change of k_t at held force puts into the spring) never rises above its
//     lowest value so far by more than twice the ledger's largest |residual|
//     (the residual is the ledger's O(dt^2) error; a rise beyond it is energy
//     made); three LAMMPS replicas measurably fail it (makes_energy_at_first_touch);
//   - the proposed model: max|residual| / E0 below 2e-3 at t_c/200 and falling
//     by >= 1.8 from t_c/100 to t_c/200 (O(dt^2)); lost_at_separation = 0;
//   - two spheres, no walls or gravity: linear and angular momentum (orbital +
//     spin, about the origin) conserved to round-off (1e-12 of their scale);
//   - a rigid rotation and translation of the scene (walls and gravity too)
//     rotates and translates the result, and relabelling the particles (order
//     and ids swapped) leaves it unchanged: positions to 1e-9 R, velocities and
//     spins to 1e-8 of their scale (round-off grown over the contact).
// The expected contact time comes from the Hertz or Hooke formula written here
// (oracle_formulas.h), not from the kernel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include "oracle_formulas.h"
#include "model/engine/model_registry.h"
#include "test_support.h"

namespace demv::testing {
namespace {

constexpr double kPositionTolerance = 1e-9;  // of the smaller radius
constexpr double kVelocityTolerance = 1e-8;  // of the speed scale
constexpr double kMomentumTolerance = 1e-12;
constexpr double kMaxResidualAtTcOver200 = 2e-3;

const std::vector<std::string> kModels = {"proposed",
                                          "liggghts_history",
                                          "incremental_rescale",
                                          "lammps_linear_history",
                                          "lammps_mindlin",
                                          "lammps_mindlin_rescale",
                                          "lammps_mindlin_force",
                                          "lammps_mindlin_rescale_force",
                                          "none"};

struct Mat {
  double e, nu, rho;
};

/// A random unit vector.
Vec3 unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3 v(g(rng), g(rng), g(rng));
  return v / v.norm();
}

/// One random collision, as case-file text (dt = t_c / divisions).
struct Collision {
  bool wall = false;
  bool gravity = false;
  bool hooke = false;
  double r1 = 0, r2 = 0;
  Mat m1{}, m2{};
  double restitution = 1, friction = 0;
  double kn = 0;
  Vec3 x1, x2, v1, v2, w1, w2;
  Vec3 wall_point, wall_normal;
  double t_c = 0, duration = 0;

  static Collision draw(std::mt19937& rng, bool with_walls) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
    auto log_in = [&](double lo, double hi) { return std::exp(in(std::log(lo), std::log(hi))); };
    Collision c;
    c.wall = with_walls && u(rng) < 0.5;
    c.gravity = c.wall && u(rng) < 0.5;
    c.hooke = u(rng) < 0.3;
    c.r1 = log_in(3e-4, 3e-3);
    c.r2 = log_in(3e-4, 3e-3);
    c.m1 = {log_in(1e7, 1e10), in(-0.2, 0.45), in(1000, 8000)};
    c.m2 = {log_in(1e7, 1e10), in(-0.2, 0.45), in(1000, 8000)};
    c.restitution = in(0.3, 0.95);
    c.friction = u(rng) < 0.1 ? 0.0 : in(0.05, 1.0);
    const double speed = log_in(0.05, 2.0);
    const Vec3 n = unit(rng);  // from 1 to 2 at contact
    Vec3 side = unit(rng).cross(n);
    side /= side.norm();
    const double angle = in(0.0, 1.45);  // impact angle from the normal, < 83 degrees
    const double mass1 = oracle::sphere_mass(c.r1, c.m1.rho), mass2 = oracle::sphere_mass(c.r2, c.m2.rho);
    double m_eff = 0, r_eff = 0, e_eff = 0;
    if (c.wall) {
      m_eff = mass1;
      r_eff = c.r1;
      e_eff = oracle::contact_modulus(c.m1.e, c.m1.nu, c.m2.e, c.m2.nu);
    } else {
      m_eff = oracle::reduced(mass1, mass2);
      r_eff = oracle::reduced(c.r1, c.r2);
      e_eff = oracle::contact_modulus(c.m1.e, c.m1.nu, c.m2.e, c.m2.nu);
    }
    const double vn = speed * std::cos(angle);
    if (c.hooke) {
      // the Hooke stiffness with the Hertz contact's time scale at this speed
      c.kn = std::pow(e_eff, 0.8) * std::pow(r_eff, 0.4) * std::pow(m_eff * vn * vn, 0.2);
      c.t_c = std::numbers::pi * std::sqrt(m_eff / c.kn);
    } else {
      c.t_c = 2.8683 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * vn), 0.2);
    }
    // the spheres meet after this time: never a whole number of steps (the normal damping force jumps at
    // first touch, so a touch on a step's boundary would let round-off decide which step carries it)
    const double gap_time = 0.2137 * c.t_c;
    const Vec3 vrel = speed * (std::cos(angle) * n + std::sin(angle) * side);  // velocity of 1 relative to 2
    c.w1 = in(0.0, 1.0) * speed / c.r1 * unit(rng);
    c.w2 = in(0.0, 1.0) * speed / c.r2 * unit(rng);
    const Vec3 origin(in(-0.01, 0.01), in(-0.01, 0.01), in(-0.01, 0.01));
    if (c.wall) {
      // sphere 1 falls on the plane through wall_point with normal -n (n points from 1 into the wall)
      c.wall_normal = -n;
      c.wall_point = origin;
      c.x1 = origin + (c.r1 + vn * gap_time) * c.wall_normal + in(-1e-3, 1e-3) * side;
      c.v1 = vrel;
      c.x2 = origin + 0.02 * c.wall_normal + 0.02 * side;  // far away, never touches
      c.v2 = Vec3::Zero();
    } else {
      c.x2 = origin;
      c.x1 = origin - (c.r1 + c.r2) * n - gap_time * vrel;
      const double share = in(0.0, 1.0);  // split the relative velocity between the two
      c.v1 = share * vrel;
      c.v2 = -(1.0 - share) * vrel;
    }
    c.duration = gap_time + 2.5 * c.t_c;
    return c;
  }

  std::string yaml(int divisions, const std::string& model, bool swap = false) const {
    auto v3 = [](const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; };
    auto mat = [](const char* name, const Mat& m) {
      return std::string("  ") + name + ": {youngs_modulus: " + num(m.e) + ", poisson_ratio: " + num(m.nu) +
             ", density: " + num(m.rho) + "}\n";
    };
    auto particle = [&](int id, const char* material, double r, const Vec3& x, const Vec3& v, const Vec3& w) {
      return "  - {id: " + std::to_string(id) + ", material: " + material + ", radius: " + num(r) +
             ", position: " + v3(x) + ", velocity: " + v3(v) + ", angular_velocity: " + v3(w) + "}\n";
    };
    std::string y = "name: property\ntime: {dt: " + num(t_c / divisions) + ", duration: " + num(duration) + "}\n";
    if (gravity) y += "gravity: " + v3(9.81 * wall_normal * -1.0) + "\n";
    y += "materials:\n" + mat("a", m1) + mat("b", m2);
    // the friction only for a model that reads it (the registry's fields: `none` reads none)
    const bool reads_friction = model_info(*tangential_kind(model)).reads("friction");
    y += "contact: {normal: " + std::string(hooke ? "hooke, kn: " + num(kn) : "hertz") + ", tangential: " + model +
         ", restitution: " + num(restitution) + (reads_friction ? ", friction: " + num(friction) : std::string()) + "}\n";
    y += "particles:\n";
    const std::string p1 = particle(swap ? 2 : 1, "a", r1, x1, v1, w1);
    const std::string p2 = particle(swap ? 1 : 2, "b", r2, x2, v2, w2);
    y += swap ? p2 + p1 : p1 + p2;
    if (wall) y += "walls:\n  - {type: plane, point: " + v3(wall_point) + ", normal: " + v3(wall_normal) + ", material: b}\n";
    y += "output: {every: 1}\n";
    return y;
  }

  /// The same collision rotated by q and moved by t.
  Collision moved(const Eigen::Matrix3d& q, const Vec3& t) const {
    Collision c = *this;
    c.x1 = q * x1 + t;
    c.x2 = q * x2 + t;
    c.v1 = q * v1;
    c.v2 = q * v2;
    c.w1 = q * w1;
    c.w2 = q * w2;
    c.wall_point = q * wall_point + t;
    c.wall_normal = q * wall_normal;
    return c;
  }
};

double mechanical(const EnergyLedger& l) { return l.ke_trans + l.ke_rot + l.pe_grav + l.pe_normal + l.pe_tangential; }
/// The mechanical energy with the coupling term: what a stiffness change at held force releases into the
/// spring (-coupling) is booked there, not dissipated (MODEL.md §5)
double mechanical_and_coupling(const EnergyLedger& l) { return mechanical(l) + l.coupling; }

bool all_finite(const Captured& run) {
  for (const auto& step : run.particles)
    for (const Particle& p : step)
      if (!p.x.allFinite() || !p.v.allFinite() || !p.w.allFinite() || !p.f.allFinite() || !p.t.allFinite()) return false;
  for (const auto& step : run.contacts)
    for (const ContactSample& c : step)
      if (!std::isfinite(c.overlap) || !std::isfinite(c.fn) || !c.ft.allFinite() || !c.fe.allFinite() ||
          !std::isfinite(c.lambda))
        return false;
  for (const EnergyLedger& l : run.ledger)
    for (const double v : l.terms())
      if (!std::isfinite(v)) return false;
  return true;
}

constexpr int kTrials = 24;

/// Stock replicas whose mechanical energy (with coupling) measurably rises at first touch in these draws
/// (seed 1301, 24 draws): lammps_linear_history by up to 0.50 E0, lammps_mindlin_force and
/// lammps_mindlin_rescale_force by up to 0.42 E0 (the ledger residual of the last reaches 0.21 E0). All three reset the
/// history on slip so that the TOTAL force sits at the limit (tangential_lammps.h), which stores the damping
/// force in the spring, while k_t (proportional to a = sqrt(R* delta)) is still near zero: cause
/// probable, not analysed further. The replicas match LAMMPS itself to round-off (label `reference`), so this
/// is the stock model's behaviour, not a replica bug: for them the rise is printed, not asserted.
bool makes_energy_at_first_touch(const std::string& model) {
  return model == "lammps_linear_history" || model == "lammps_mindlin_force" || model == "lammps_mindlin_rescale_force";
}

class RandomCollisions : public ::testing::TestWithParam<std::string> {};

TEST_P(RandomCollisions, FiniteAndMechanicalEnergyNeverRises) {
  const std::string model = GetParam();
  std::mt19937 rng(1301);
  int touched = 0;
  double worst_rise = 0.0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Collision col = Collision::draw(rng, /*with_walls=*/true);
    SCOPED_TRACE("trial " + std::to_string(trial) + ":\n" + col.yaml(200, model));
    const Captured run = run_captured(case_from(col.yaml(200, model)));
    ASSERT_TRUE(all_finite(run));
    touched += run.result.episodes.empty() ? 0 : 1;
    const double e0 = run.e0() - run.ledger.front().pe_grav;
    const double bound = 2.0 * run.max_abs_residual() + 1e-13 * e0;
    double lowest = mechanical_and_coupling(run.ledger.front());
    for (std::size_t s = 0; s < run.ledger.size(); ++s) {
      const double e = mechanical_and_coupling(run.ledger[s]);
      if (makes_energy_at_first_touch(model)) {
        worst_rise = std::max(worst_rise, (e - lowest) / e0);
        lowest = std::min(lowest, e);
        continue;
      }
      ASSERT_LE(e - lowest, bound) << "step " << s << ": the mechanical energy rose by " << (e - lowest) / e0
                                   << " E0 above its lowest so far (bound 2 max|residual| = " << bound / e0 << " E0)";
      lowest = std::min(lowest, e);
    }
  }
  EXPECT_GE(touched, kTrials * 9 / 10);  // the draws really collide
  if (makes_energy_at_first_touch(model))
    std::printf("[%s] largest rise of the mechanical energy (with coupling) above its lowest so far: %.3g E0 "
                "(not asserted: see makes_energy_at_first_touch)\n", model.c_str(), worst_rise);
}

INSTANTIATE_TEST_SUITE_P(Models, RandomCollisions, ::testing::ValuesIn(kModels));

TEST(RandomCollisions, ProposedResidualIsSecondOrderAndNothingIsLostAtSeparation) {
  std::mt19937 rng(1302);
  for (int trial = 0; trial < kTrials; ++trial) {
    const Collision col = Collision::draw(rng, /*with_walls=*/true);
    SCOPED_TRACE("trial " + std::to_string(trial) + ":\n" + col.yaml(200, "proposed"));
    const Captured coarse = run_captured(case_from(col.yaml(100, "proposed")));
    const Captured fine = run_captured(case_from(col.yaml(200, "proposed")));
    // against the energy at the start less the gravitational (whose zero is arbitrary)
    const double r100 = coarse.max_abs_residual() / (coarse.e0() - coarse.ledger.front().pe_grav);
    const double r200 = fine.max_abs_residual() / (fine.e0() - fine.ledger.front().pe_grav);
    EXPECT_LT(r200, kMaxResidualAtTcOver200);
    EXPECT_GE(r100 / r200, 1.8) << "max|residual|/E0 " << r100 << " at t_c/100, " << r200 << " at t_c/200";
    EXPECT_EQ(fine.ledger.back().lost_at_separation, 0.0);
    EXPECT_EQ(coarse.ledger.back().lost_at_separation, 0.0);
  }
}

struct Momenta {
  Vec3 p = Vec3::Zero();
  Vec3 l = Vec3::Zero();
};

Momenta momenta(const std::vector<Particle>& ps) {
  Momenta m;
  for (const Particle& q : ps) {
    m.p += q.mass * q.v;
    m.l += q.x.cross(q.mass * q.v) + q.inertia() * q.w;
  }
  return m;
}

class Conservation : public ::testing::TestWithParam<std::string> {};

TEST_P(Conservation, MomentumAndAngularMomentumWithoutWallsOrGravity) {
  const std::string model = GetParam();
  std::mt19937 rng(1303);
  for (int trial = 0; trial < kTrials; ++trial) {
    const Collision col = Collision::draw(rng, /*with_walls=*/false);
    SCOPED_TRACE("trial " + std::to_string(trial) + ":\n" + col.yaml(200, model));
    const Captured run = run_captured(case_from(col.yaml(200, model)));
    ASSERT_FALSE(run.result.episodes.empty());
    const Momenta m0 = momenta(run.particles.front());
    double p_scale = 0, l_scale = 0;
    for (const Particle& q : run.particles.front()) {
      p_scale += q.mass * q.v.norm();
      l_scale += q.mass * q.v.norm() * (q.x.norm() + q.radius) + q.inertia() * q.w.norm();
    }
    for (std::size_t s = 0; s < run.particles.size(); ++s) {
      const Momenta m = momenta(run.particles[s]);
      ASSERT_LE((m.p - m0.p).norm(), kMomentumTolerance * p_scale) << "step " << s;
      ASSERT_LE((m.l - m0.l).norm(), kMomentumTolerance * l_scale) << "step " << s;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Conservation, ::testing::ValuesIn(kModels));

/// The rotation of a random unit quaternion.
Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q.toRotationMatrix();
}

class Invariance : public ::testing::TestWithParam<std::string> {};

TEST_P(Invariance, UnderRigidMotionAndRelabelling) {
  const std::string model = GetParam();
  std::mt19937 rng(1304);
  std::uniform_real_distribution<double> shift(-0.05, 0.05);
  for (int trial = 0; trial < kTrials / 2; ++trial) {
    const Collision col = Collision::draw(rng, /*with_walls=*/true);
    const Eigen::Matrix3d q = random_rotation(rng);
    const Vec3 t(shift(rng), shift(rng), shift(rng));
    SCOPED_TRACE("trial " + std::to_string(trial) + ":\n" + col.yaml(200, model));
    if (const char* dump = std::getenv("DEMV_PROPERTY_DUMP")) {  // the two case files of each trial, for a look
      std::ofstream(std::string(dump) + "/trial" + std::to_string(trial) + "_base.yaml") << col.yaml(200, model);
      std::ofstream(std::string(dump) + "/trial" + std::to_string(trial) + "_moved.yaml") << col.moved(q, t).yaml(200, model);
    }
    const Captured base = run_captured(case_from(col.yaml(200, model)));
    const Captured moved = run_captured(case_from(col.moved(q, t).yaml(200, model)));
    const Captured swapped = run_captured(case_from(col.yaml(200, model, /*swap=*/true)));
    ASSERT_EQ(base.particles.size(), moved.particles.size());
    ASSERT_EQ(base.particles.size(), swapped.particles.size());
    const double r = std::min(col.r1, col.r2);
    double v_scale = 0, w_scale = 0;
    for (const Particle& p : base.particles.front()) {
      v_scale = std::max(v_scale, p.v.norm());
      w_scale = std::max(w_scale, p.w.norm() + p.v.norm() / p.radius);
    }
    const auto& a = base.particles.back();
    const auto& b = moved.particles.back();
    const auto& c = swapped.particles.back();
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_LE((q * a[k].x + t - b[k].x).norm(), kPositionTolerance * r) << "rotated, particle " << k;
      EXPECT_LE((q * a[k].v - b[k].v).norm(), kVelocityTolerance * v_scale) << "rotated, particle " << k;
      EXPECT_LE((q * a[k].w - b[k].w).norm(), kVelocityTolerance * w_scale) << "rotated, particle " << k;
      const Particle& s = c[1 - k];  // relabelled: the other index, the other id
      EXPECT_EQ(s.id, 2 - static_cast<int>(k));
      EXPECT_LE((a[k].x - s.x).norm(), kPositionTolerance * r) << "relabelled, particle " << k;
      EXPECT_LE((a[k].v - s.v).norm(), kVelocityTolerance * v_scale) << "relabelled, particle " << k;
      EXPECT_LE((a[k].w - s.w).norm(), kVelocityTolerance * w_scale) << "relabelled, particle " << k;
    }
    // the energy terms are scalars: unchanged up to the same round-off
    const auto ea = base.ledger.back().terms(), eb = moved.ledger.back().terms(), ec = swapped.ledger.back().terms();
    for (std::size_t k = 0; k < ea.size(); ++k) {
      const double scale = std::fabs(base.e0() - base.ledger.front().pe_grav) + std::fabs(base.ledger.front().pe_grav);
      EXPECT_NEAR(ea[k], ec[k], 1e-9 * scale) << EnergyLedger::kTermNames[k] << " relabelled";
      if (k != 2) {
        EXPECT_NEAR(ea[k], eb[k], 1e-9 * scale) << EnergyLedger::kTermNames[k] << " rotated";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Invariance, ::testing::ValuesIn(kModels));

}  // namespace
}  // namespace demv::testing
