// steps_file.h — the reader of a steps file (replay.h: its format). Every error
// names the file and the line.
#pragma once

#include <charconv>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "../case/case.h"
#include "../engine/replayer.h"

namespace demv {

/// Line-by-line reader of the steps file; every error names the file and line.
class StepsReader {
 public:
  explicit StepsReader(const std::filesystem::path& path) : path_(path), in_(path) {
    if (!in_) throw std::runtime_error("cannot read the steps file " + path.string());
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_.string() + ":" + std::to_string(line_no_) + ": " + what);
  }

  /// Next line split into tokens; false at the end of the file.
  bool next() {
    if (!std::getline(in_, line_)) return false;
    ++line_no_;
    tokens_.clear();
    std::size_t k = 0;
    while (k < line_.size()) {
      while (k < line_.size() && line_[k] == ' ') ++k;
      const std::size_t start = k;
      while (k < line_.size() && line_[k] != ' ') ++k;
      if (k > start) tokens_.emplace_back(line_.data() + start, k - start);
    }
    return true;
  }

  void expect(std::string_view tag, std::size_t count) {
    if (!next()) fail("the file ends where '" + std::string(tag) + "' was expected");
    if (tokens_.empty() || tokens_[0] != tag || tokens_.size() != count + 1)
      fail("expected '" + std::string(tag) + "' with " + std::to_string(count) + " value(s)");
  }

  std::string_view token(std::size_t k) const { return tokens_[k]; }
  std::size_t size() const { return tokens_.size(); }

  double number(std::size_t k) const {
    double v = 0.0;
    const std::string_view t = tokens_[k];
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail("'" + std::string(t) + "' is not a number");
    return v;
  }

  long integer(std::size_t k) const {
    long v = 0;
    const std::string_view t = tokens_[k];
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail("'" + std::string(t) + "' is not an integer");
    return v;
  }

  Vec3 vec(std::size_t k) const { return Vec3(number(k), number(k + 1), number(k + 2)); }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  std::string line_;
  std::vector<std::string_view> tokens_;
  long line_no_ = 0;
};

struct StepsHeader {
  ReferenceCode code;
  std::size_t particles = 0;
  std::size_t walls = 0;
  std::size_t history = 3;  // history values per pair and wall line (version 1: 3)
};

inline StepsHeader read_header(StepsReader& r, const Case& c, ReferenceCode code) {
  r.expect("demv-steps", 1);
  const std::string version(r.token(1));  // a copy: the tokens are views of the current line
  if (version != "1" && version != "2") r.fail("unknown steps-file version '" + version + "' (valid: 1, 2)");
  r.expect("code", 1);
  const std::string_view name = r.token(1);
  const std::string_view want = code == ReferenceCode::liggghts ? "liggghts" : "lammps";
  if (name != want) r.fail("the steps come from '" + std::string(name) + "', the replay was asked for " + std::string(want));
  StepsHeader h{code};
  r.expect("particles", 1);
  h.particles = static_cast<std::size_t>(r.integer(1));
  if (h.particles != c.particles.size())
    r.fail(std::to_string(h.particles) + " particles, the case has " + std::to_string(c.particles.size()));
  r.expect("walls", 1);
  h.walls = static_cast<std::size_t>(r.integer(1));
  if (h.walls != c.walls.size()) r.fail(std::to_string(h.walls) + " walls, the case has " + std::to_string(c.walls.size()));
  if (version == "2") {
    r.expect("history", 1);
    const long n = r.integer(1);
    if (n < 0 || n > static_cast<long>(kMaxCodeHistory))
      r.fail("history " + std::to_string(n) + ": valid 0 to " + std::to_string(kMaxCodeHistory) + " values per contact");
    h.history = static_cast<std::size_t>(n);
  }
  return h;
}

/// Pair lines follow the atoms and walls of a step until the next `step` or `end`;
/// the reader keeps the line it stopped at.
class StepStream {
 public:
  StepStream(StepsReader& r, const StepsHeader& h) : r_(r), h_(h) {}

  bool next(long k, ReplayStep& s) {
    if (!pending_) {
      if (!r_.next()) r_.fail("the file ends before 'end'");
    }
    pending_ = false;
    if (r_.size() == 1 && r_.token(0) == "end") return false;
    if (r_.size() != 2 || r_.token(0) != "step" || r_.integer(1) != k) r_.fail("expected 'step " + std::to_string(k) + "'");
    s.atoms.resize(h_.particles);
    for (auto& a : s.atoms) {
      r_.expect("a", 15);
      a = {r_.vec(1), r_.vec(4), r_.vec(7), r_.vec(10), r_.vec(13)};
    }
    s.walls.resize(h_.walls * h_.particles);
    for (auto& w : s.walls) {
      r_.expect("w", 3 + h_.history);
      w.force = r_.vec(1);
      w.history = {};
      for (std::size_t k = 0; k < h_.history; ++k) w.history[k] = r_.number(4 + k);
    }
    s.pairs.clear();
    while (true) {
      if (!r_.next()) r_.fail("the file ends before 'end'");
      if (r_.size() == 0 || r_.token(0) != "c") break;
      if (r_.size() != 3 + h_.history) r_.fail("expected 'c I J' and " + std::to_string(h_.history) + " history values");
      const long a = r_.integer(1), b = r_.integer(2);
      if (a < 0 || b < 0 || a >= static_cast<long>(h_.particles) || b >= static_cast<long>(h_.particles) || a == b)
        r_.fail("pair indices must be two different particles in [0, " + std::to_string(h_.particles) + ")");
      ReplayStep::Pair& pair = s.pairs.emplace_back();
      pair.a = static_cast<std::size_t>(a);
      pair.b = static_cast<std::size_t>(b);
      for (std::size_t k = 0; k < h_.history; ++k) pair.history[k] = r_.number(3 + k);
    }
    pending_ = true;
    return true;
  }

 private:
  StepsReader& r_;
  const StepsHeader& h_;
  bool pending_ = false;
};

}  // namespace demv
