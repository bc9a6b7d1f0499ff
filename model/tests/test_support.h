// test_support.h — runs a case in memory and keeps every step for the checks.
#pragma once

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "model/case/case.h"
#include "model/case/case_to_scene.h"
#include "model/engine/run_scene.h"

namespace demv::testing {

struct Captured {
  std::vector<EnergyLedger> ledger;                // every step
  std::vector<std::vector<ContactSample>> contacts;  // every step
  std::vector<std::vector<Particle>> particles;    // every step
  RunResult result;
  double e0() const { return ledger.front().total(); }
  double max_abs_residual() const {
    double m = 0.0;
    for (const auto& l : ledger) m = std::max(m, std::fabs(l.total() - e0()));
    return m;
  }
};

class CapturingObserver : public StepObserver {
 public:
  explicit CapturingObserver(Captured& c) : c_(c) {}
  void on_step(const StepView& v) override {
    if (v.ledger) c_.ledger.push_back(*v.ledger);
    c_.contacts.emplace_back(v.contacts.begin(), v.contacts.end());
    c_.particles.emplace_back(v.particles.begin(), v.particles.end());
  }

 private:
  Captured& c_;
};

inline Captured run_captured(const Case& c, int threads = 1) {
  Scene s = make_scene(c);
  s.threads = threads;
  Captured out;
  CapturingObserver obs(out);
  out.result = run_scene(s, c.contact.model, required_features(s, c.contact.model, true), obs);
  return out;
}

inline Case case_from(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return parse_case(yaml, "<test>", overrides);
}

/// Two glass spheres, one moving onto the other: a valid case the input tests
/// spoil one field at a time.
inline const std::string kTwoSphereCase = R"(name: good
time: {dt: 1.0e-7, steps: 10}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact: {normal: hertz, tangential: proposed, restitution: 0.9, friction: 0.3}
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [-0.0011, 0, 0], velocity: [1, 0, 0]}
  - {id: 2, material: glass, radius: 1.0e-3, position: [0.0011, 0, 0]}
)";

/// Bitwise equality of doubles (a NaN equals itself, -0 differs from +0).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }
inline bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }
/// A particle's state and force sums, bit for bit.
inline bool same_bits(const Particle& a, const Particle& b) {
  return a.id == b.id && same_bits(a.x, b.x) && same_bits(a.v, b.v) && same_bits(a.w, b.w) && same_bits(a.f, b.f) &&
         same_bits(a.t, b.t);
}
/// A contact sample, bit for bit.
inline bool same_bits(const ContactSample& a, const ContactSample& b) {
  return a.i == b.i && a.j == b.j && a.state == b.state && same_bits(a.overlap, b.overlap) && same_bits(a.fn, b.fn) &&
         same_bits(a.ft, b.ft) && same_bits(a.fe, b.fe) && same_bits(a.lambda, b.lambda);
}

/// Step k of two captured runs: the same contact samples (in the same order)
/// and the same ledger terms, bit for bit.
inline ::testing::AssertionResult same_contacts_and_ledger(const Captured& a, const Captured& b, std::size_t k) {
  if (a.contacts[k].size() != b.contacts[k].size())
    return ::testing::AssertionFailure() << a.contacts[k].size() << " against " << b.contacts[k].size() << " contacts";
  for (std::size_t q = 0; q < a.contacts[k].size(); ++q)
    if (!same_bits(a.contacts[k][q], b.contacts[k][q]))
      return ::testing::AssertionFailure() << "contact sample " << q << " (" << a.contacts[k][q].i << ", "
                                           << a.contacts[k][q].j << ")";
  const auto ta = a.ledger[k].terms();
  const auto tb = b.ledger[k].terms();
  if (std::memcmp(ta.data(), tb.data(), sizeof(double) * ta.size()) != 0)
    return ::testing::AssertionFailure() << "ledger terms";
  return ::testing::AssertionSuccess();
}

/// The contact episodes of two runs, field by field.
inline void expect_same_episodes(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t e = 0; e < a.episodes.size(); ++e) {
    EXPECT_EQ(a.episodes[e].i, b.episodes[e].i);
    EXPECT_EQ(a.episodes[e].j, b.episodes[e].j);
    EXPECT_EQ(a.episodes[e].start_time, b.episodes[e].start_time);
    EXPECT_EQ(a.episodes[e].end_time, b.episodes[e].end_time);
    EXPECT_EQ(a.episodes[e].max_overlap, b.episodes[e].max_overlap);
    EXPECT_EQ(a.episodes[e].max_normal_force, b.episodes[e].max_normal_force);
  }
}

/// `text` with the first `from` replaced by `to` (a test failure if `from` is absent).
inline std::string replaced_in(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return pos == std::string::npos ? text : text.replace(pos, from.size(), to);
}

inline std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace demv::testing
