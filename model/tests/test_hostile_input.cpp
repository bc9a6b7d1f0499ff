// Hostile input (issue 13): case files and --set overrides built to crash, hang
// or fool the reader. Each is refused with a CaseError that names the file (or
// the --set argument), the field and what is valid, within a second: never a
// signal, a hang or a silent default. Also the regression inputs the fuzzer
// (scripts/fuzz.sh) found.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "model/case/case_error.h"
#include "model/case/particles_csv.h"
#include "test_support.h"

namespace demv::testing {
namespace {

// a refusal takes less than a second; a sanitizer build runs several times slower
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr double kSecondsToRefuse = 10.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr double kSecondsToRefuse = 10.0;
#else
constexpr double kSecondsToRefuse = 1.0;
#endif
#else
constexpr double kSecondsToRefuse = 1.0;
#endif

const std::string& kGood = kTwoSphereCase;

std::string replaced(const std::string& from, const std::string& to) { return replaced_in(kGood, from, to); }

/// Parses and expects a CaseError within a second whose message holds every
/// string of `must`; returns the message.
std::string refused(const std::string& text, const std::vector<std::string>& must,
                    const std::vector<std::string>& overrides = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string msg;
  try {
    parse_case(text, "cases/hostile.yaml", overrides);
    ADD_FAILURE() << "accepted";
  } catch (const CaseError& e) {
    msg = e.what();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, kSecondsToRefuse) << msg;
  EXPECT_NE(msg.find("cases/hostile.yaml"), std::string::npos) << msg;
  for (const auto& m : must) EXPECT_NE(msg.find(m), std::string::npos) << "'" << m << "' not in: " << msg;
  return msg;
}

TEST(Hostile, GoodCaseIsAccepted) { EXPECT_EQ(case_from(kGood).name, "good"); }

TEST(Hostile, BillionLaughsAliases) {
  // 10 levels of 10 aliases: 10^10 values once expanded (yaml-cpp shares the nodes; a walk would not)
  std::string y = kGood + "oracles:\n  l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 10; ++k) {
    y += "  l" + std::to_string(k) + ": &l" + std::to_string(k) + " [";
    for (int q = 0; q < 10; ++q) y += std::string(q ? ", " : "") + "*l" + std::to_string(k - 1);
    y += "]\n";
  }
  refused(y, {"values with its aliases expanded", "at most 250000"});
}

TEST(Hostile, DeepNestingInTheFile) {
  refused(kGood + "oracles: " + std::string(20000, '[') + std::string(20000, ']') + "\n",
          {"malformed YAML", "nested deeper than the parser allows"});
  std::string maps = kGood + "oracles: ";
  for (int k = 0; k < 200; ++k) maps += "{a: ";
  maps += "1" + std::string(200, '}') + "\n";
  refused(maps, {"nested deeper than 64 levels"});
}

TEST(Hostile, DeepNestingByAnOverride) {
  std::string path = "oracles";
  for (int k = 0; k < 1000; ++k) path += ".a";
  refused(kGood, {"--set", "a key path of 1001 parts", "at most 16"}, {path + "=1"});
}

TEST(Hostile, HugeNumbers) {
  refused(replaced("radius: 1.0e-3, position: [-0.0011", "radius: 1e400, position: [-0.0011"),
          {"particles.0.radius", "is not a number", "(0, inf)"});
  // finite, but the mass 4/3 pi R^3 rho overflows
  refused(replaced("radius: 1.0e-3, position: [-0.0011", "radius: 1e200, position: [-1e201"),
          {"particles.0.radius", "mass", "positive and finite"});
  // and underflows to zero
  refused(replaced("radius: 1.0e-3, position: [-0.0011", "radius: 1e-120, position: [-0.0011"),
          {"particles.0.radius", "mass", "positive and finite"});
  refused(replaced("position: [0.0011, 0, 0]", "position: [0.0011, 1e999, 0]"),
          {"particles.1.position[1]", "is not a number"});
  refused(replaced("{id: 1,", "{id: 99999999999,"), {"particles.0.id", "[0, 2.14748e+09]"});
}

TEST(Hostile, HugeStrings) {
  refused(replaced("name: good", "name: good\ndescription: " + std::string(100000, 'x')),
          {"description", "a value of 100000 characters", "at most 65536"});
  refused(replaced("name: good", "name: " + std::string(300, 'n')), {"name", "not a safe folder name", "128"});
  // an implicit key is at most 1024 characters in YAML (the parser refuses it); an explicit one is not
  refused(replaced("glass: {", std::string(2000, 'k') + ": {"), {"malformed YAML"});
  refused(replaced("  glass: {", "  ? " + std::string(70000, 'k') + "\n  : {"), {"a key of 70000 characters"});
}

TEST(Hostile, NanAndInf) {
  refused(replaced("dt: 1.0e-7", "dt: .nan"), {"time.dt", "is not a finite number", "(0, inf)"});
  refused(replaced("density: 2500", "density: .inf"), {"materials.glass.density", "not a finite number"});
  refused(replaced("friction: 0.3", "friction: -.inf"), {"contact.friction", "not a finite number", "[0, inf)"});
  refused(replaced("velocity: [1, 0, 0]", "velocity: [.NaN, 0, 0]"), {"particles.0.velocity[0]", "not a finite"});
  refused(kGood, {"--set 'time.dt=.nan'", "time.dt", "not a finite number"}, {"time.dt=.nan"});
}

TEST(Hostile, DuplicateKeys) {
  // yaml-cpp keeps both and reads the first: a silent choice, refused
  refused(replaced("friction: 0.3}", "friction: 0.3, friction: 0.9}"), {"contact.friction", "duplicate key"});
  refused(kGood + "name: other\n", {"field 'name'", "duplicate key"});
  refused(replaced("  glass: {youngs", "  glass: {density: 1}\n  glass: {youngs"), {"materials.glass", "duplicate key"});
}

TEST(Hostile, BinaryBytes) {
  refused(replaced("name: good", std::string("name: go\0od", 11)), {"binary data", "0x00", "UTF-8"});
  refused(replaced("name: good", "name: g\xff\xfe"), {"binary data", "0xff"});
  refused(replaced("name: good", "description: \x1b[31m red"), {"binary data", "0x1b", "hostile.yaml:1"});
  refused(kGood, {"--set", "binary data", "0x07"}, {"description=\a"});
  // text in UTF-8 is fine
  EXPECT_NO_THROW(case_from(replaced("name: good", "name: good\ndescription: \xc3\xa9t\xc3\xa9 \xe2\x80\x94 ok")));
}

TEST(Hostile, CaseNameThatIsNotASafeFolderName) {
  for (const char* name : {"'../../etc'", "a/b", "'.hidden'", "'-rf'", "'a b'", "'..'", "'con\\\\x'", "''"}) {
    SCOPED_TRACE(name);
    refused(replaced("name: good", std::string("name: ") + name), {"field 'name'", "not a safe folder name"});
  }
  refused(kGood, {"--set 'name=../x'", "not a safe folder name"}, {"name=../x"});
  EXPECT_NO_THROW(case_from(replaced("name: good", "name: Oblique-45_v2.1")));
}

TEST(Hostile, StepCountThatOverflows) {
  refused(replaced("dt: 1.0e-7, steps: 10", "dt: 1.0e-300, duration: 1.0e300"),
          {"time.duration", "steps", "at most 1e+09"});
  refused(replaced("dt: 1.0e-7, steps: 10", "dt: 1.0e-9, duration: 100"), {"time.duration", "at most 1e+09"});
  refused(replaced("steps: 10", "steps: 9.2233720368547758e18"), {"time.steps", "[1, 1e+09]"});
  refused(replaced("steps: 10", "steps: 1e30"), {"time.steps", "[1, 1e+09]"});
  refused(kGood + "output: {every: 1e300}\n", {"output.every", "9e+15"});
}

TEST(Hostile, OverridesThatReachOddPlaces) {
  refused(kGood, {"--set", "not an index"}, {"particles.99999999999999999999999.radius=1"});
  refused(kGood, {"--set", "empty key"}, {"contact..friction=1"});
  refused(kGood, {"--set", "'name' has no fields"}, {"name.x=1"});
  refused(kGood + "oracles: {a: 1}\n", {"--set", "is a single value"}, {"oracles.a.b=1"});
  refused(kGood, {"--set", "not valid YAML"}, {"time.dt=*nope"});
}

TEST(Hostile, KeysThatAreNotNames) {
  refused(replaced("  glass: {youngs", "  [a, b]: {youngs"), {"materials", "a key that is not a name"});
  refused(kGood + "oracles: {{a: 1}: 2}\n", {});
}

TEST(Hostile, ParticlesFileThatIsNotAFile) {
  // a device or a folder would hang or fail the read: refused before it
  refused(replaced("particles:\n  - {id: 1, material: glass, radius: 1.0e-3, position: [-0.0011, 0, 0], velocity: [1, 0, 0]}\n"
                   "  - {id: 2, material: glass, radius: 1.0e-3, position: [0.0011, 0, 0]}\n",
                   "particles_file: /dev/zero\n"),
          {"particles_file", "not a regular file"});
  refused(replaced("particles:\n  - {id: 1, material: glass, radius: 1.0e-3, position: [-0.0011, 0, 0], velocity: [1, 0, 0]}\n"
                   "  - {id: 2, material: glass, radius: 1.0e-3, position: [0.0011, 0, 0]}\n",
                   "particles_file: /tmp\n"),
          {"particles_file", "not a regular file"});
}

TEST(Hostile, FarApartParticlesDoNotOverflowTheCells) {
  // cells of 2 mm over 1e290 m: the cell index would overflow a 64-bit integer
  const Case c = case_from(replaced("position: [0.0011, 0, 0]", "position: [1.0e290, -1.0e290, 3.0e289]"));
  EXPECT_EQ(c.particles.size(), 2u);
  Captured run = run_captured(c);
  EXPECT_EQ(run.result.episodes.size(), 0u);
}

// ---- the particles CSV reader -------------------------------------------------

std::string csv_refused(const std::string& text, const std::vector<std::string>& must) {
  std::istringstream in(text);
  std::string msg;
  try {
    parse_particles_csv(in, "beds/hostile.csv");
    ADD_FAILURE() << "accepted";
  } catch (const CaseError& e) {
    msg = e.what();
  }
  EXPECT_EQ(msg.rfind("beds/hostile.csv", 0), 0u) << msg;
  for (const auto& m : must) EXPECT_NE(msg.find(m), std::string::npos) << "'" << m << "' not in: " << msg;
  return msg;
}

TEST(HostileCsv, Refusals) {
  const std::string h = "id,material,radius,x,y,z\n";
  csv_refused(h + "1,glass,1e400,0,0,0\n", {"line 2 column radius", "not a finite number"});
  csv_refused(h + "1,glass,nan,0,0,0\n", {"line 2 column radius", "not a finite number"});
  csv_refused(h + "1,glass,inf,0,0,0\n", {"column radius", "not a finite number"});
  csv_refused(h + "99999999999999999999,glass,1,0,0,0\n", {"column id", "[0, 2147483647]"});
  csv_refused(h + "-1,glass,1,0,0,0\n", {"column id"});
  csv_refused(h + "1,glass,1,0,0\n", {"line 2", "5 values, the header has 6"});
  csv_refused(std::string("id,material,radius,x,y,z,x\n"), {"line 1", "appears twice"});
  csv_refused(std::string("\xff\xfe,material\n"), {"line 1", "unknown column"});
  csv_refused(h, {"no particles"});
  csv_refused("", {"empty file"});
  csv_refused(h + std::string("1,glass,1,0,0,0\0", 16) + "\n", {"line 2"});
}

}  // namespace
}  // namespace demv::testing
