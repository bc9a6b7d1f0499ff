// Determinism (issue 13): the same case run twice by `demv run` gives
// byte-identical output files, and so does a run on 2 threads against 1
// (stepper.h). summary.json is compared with its timings masked (wall and
// loop seconds, particle-steps per second, peak memory: measurements, not results) and,
// across thread counts, the thread count it records.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string masked(std::string s, bool mask_threads) {
  s = std::regex_replace(s, std::regex(R"re("(wall_seconds|loop_seconds|particle_steps_per_second|peak_rss_mb)": *[-+0-9.eE]+)re"),
                         "\"$1\": T");
  if (mask_threads) s = std::regex_replace(s, std::regex(R"re("threads": *[0-9]+)re"), "\"threads\": N");
  return s;
}

fs::path run(const std::string& case_file, const std::string& out, int threads,
             const std::string& sets = "--set output.final=true") {
  const fs::path dir = fs::temp_directory_path() / ("demv_determinism_" + std::to_string(::getpid())) / out;
  fs::remove_all(dir);
  const std::string cmd = std::string(DEMV_BIN) + " run " + DEMV_SOURCE_DIR + "/cases/" + case_file + " " + sets +
                          " --threads " + std::to_string(threads) + " --out " + dir.string() + " > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return dir;
}

void expect_same_files(const fs::path& a, const fs::path& b, bool mask_threads) {
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    const std::string name = entry.path().filename().string();
    ASSERT_TRUE(fs::exists(b / name)) << name;
    std::string x = slurp(entry.path()), y = slurp(b / name);
    if (name == "summary.json") {
      x = masked(x, mask_threads);
      y = masked(y, mask_threads);
    }
    EXPECT_TRUE(x == y) << name << " differs between " << a << " and " << b;
    ++files;
  }
  EXPECT_GE(files, 5u);  // trajectory, contacts, energy, final, summary
}

class Determinism : public ::testing::TestWithParam<const char*> {};

TEST_P(Determinism, TwoRunsGiveTheSameBytes) {
  const fs::path a = run(GetParam(), "a", 1), b = run(GetParam(), "b", 1);
  expect_same_files(a, b, false);
  const fs::path c = run(GetParam(), "c", 2);
  expect_same_files(a, c, true);
  fs::remove_all(a.parent_path());
}

INSTANTIATE_TEST_SUITE_P(Cases, Determinism,
                         ::testing::Values("three_particle.yaml", "oblique_wall_mixed.yaml", "spin_3d_binary.yaml"));

// The bench's 1k bed holds more contacts than one block of the ledger's sums (blocked_sum.h, kSumBlock =
// 1024): the one-thread pass sums its terms as they come (SparseBlockedSum), the threaded pass keeps them
// by candidate and sums them after (blocked_sum); both give the same energy.csv at every 10th step.
TEST(Determinism, LedgerSumsBeyondOneBlockGiveTheSameBitsOnOneAndTwoThreads) {
  std::string energy[2];
  fs::path out;
  for (const int threads : {1, 2}) {
    out = run("bench/settled_bed_1k.yaml", "bed_" + std::to_string(threads), threads,
              "--set time.steps=100 --set output.every=10 --set output.energy=true");
    energy[threads - 1] = slurp(out / "energy.csv");
    std::smatch m;
    const std::string summary = slurp(out / "summary.json");
    ASSERT_TRUE(std::regex_search(summary, m, std::regex(R"re("pair_contacts_final": *([0-9]+))re")));
    EXPECT_GT(std::stol(m[1].str()), 1024) << "the bed no longer holds more than one block of contacts";
  }
  EXPECT_EQ(std::count(energy[0].begin(), energy[0].end(), '\n'), 12);  // header, steps 0, 10, ..., 100
  EXPECT_TRUE(energy[0] == energy[1]) << "energy.csv differs between 1 and 2 threads";
  fs::remove_all(out.parent_path());
}

}  // namespace
