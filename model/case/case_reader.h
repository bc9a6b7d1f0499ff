// case_reader.h — reading a case's YAML knowing where one is: every error names
// the file, the field and the valid range (case_error.h).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "../kernel/vec3.h"
#include "case_error.h"

namespace demv::case_reading {

inline std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

template <std::size_t N>
std::vector<std::string> names_of(const std::array<std::string_view, N>& a) {
  return {a.begin(), a.end()};
}

// ---- a reader that knows where it is ----------------------------------------

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true;
  bool hi_open = true;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    auto num = [](double x) {
      if (std::isinf(x)) return std::string(x > 0 ? "inf" : "-inf");
      std::ostringstream o;
      o << x;
      return o.str();
    };
    return std::string(lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]");
  }
};

inline const Range kPositive{0.0, std::numeric_limits<double>::infinity(), true, true};
inline const Range kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, true};
inline const Range kPoisson{-1.0, 0.5, true, true};
inline const Range kRestitution{0.0, 1.0, true, false};
inline const Range kAnyFinite{};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw CaseError(file_, field, problem);
  }

  void check_keys(const YAML::Node& map, const std::string& where, const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) fail(where, "must be a mapping with keys " + join(allowed));
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
        fail(where.empty() ? k : where + "." + k, "unknown field (valid in " + (where.empty() ? "the case" : where) +
                                                      ": " + join(allowed) + ")");
    }
  }

  static bool is_null(const YAML::Node& n) { return !n.IsDefined() || n.IsNull(); }

  double number(const YAML::Node& n, const std::string& field, const Range& r) const {
    if (!n.IsScalar()) fail(field, "must be a number in " + r.text());
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "'" + n.Scalar() + "' is not a number (valid: " + r.text() + ")");
    }
    if (!std::isfinite(v)) fail(field, "value " + n.Scalar() + " is not a finite number (valid: " + r.text() + ")");
    if (!r.contains(v)) fail(field, "value " + n.Scalar() + " is outside " + r.text());
    return v;
  }

  double required_number(const YAML::Node& map, const std::string& where, const std::string& key, const Range& r) const {
    const std::string field = where.empty() ? key : where + "." + key;
    if (is_null(map[key])) fail(field, "missing required field (a number in " + r.text() + ")");
    return number(map[key], field, r);
  }

  std::optional<double> optional_number(const YAML::Node& map, const std::string& where, const std::string& key,
                                        const Range& r) const {
    if (is_null(map[key])) return std::nullopt;
    return number(map[key], where + "." + key, r);
  }

  long integer(const YAML::Node& n, const std::string& field, long lo, double hi = 9.0e15) const {
    const Range r{static_cast<double>(lo), hi, false, false};
    const double v = number(n, field, r);
    if (std::floor(v) != v) fail(field, "must be a whole number in " + r.text());
    return static_cast<long>(v);
  }

  std::string text(const YAML::Node& map, const std::string& where, const std::string& key, bool required,
                   const std::string& fallback = "") const {
    const std::string field = where.empty() ? key : where + "." + key;
    const YAML::Node n = map[key];
    if (is_null(n)) {
      if (required) fail(field, "missing required field");
      return fallback;
    }
    if (!n.IsScalar()) fail(field, "must be a single value");
    return n.Scalar();
  }

  std::string choice(const YAML::Node& map, const std::string& where, const std::string& key,
                     const std::vector<std::string>& valid, const std::string& fallback) const {
    const std::string field = where + "." + key;
    const std::string v = text(map, where, key, fallback.empty(), fallback);
    if (std::find(valid.begin(), valid.end(), v) == valid.end())
      fail(field, "unknown model '" + v + "' (valid: " + join(valid) + ")");
    return v;
  }

  bool boolean(const YAML::Node& map, const std::string& where, const std::string& key, bool fallback) const {
    const YAML::Node n = map[key];
    if (is_null(n)) return fallback;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(where + "." + key, "must be true or false");
    }
  }

  Vec3 vector3(const YAML::Node& map, const std::string& where, const std::string& key, bool required) const {
    const std::string field = where.empty() ? key : where + "." + key;
    const YAML::Node n = map[key];
    if (is_null(n)) {
      if (required) fail(field, "missing required field (a list of 3 numbers)");
      return Vec3::Zero();
    }
    if (!n.IsSequence() || n.size() != 3) fail(field, "must be a list of 3 numbers");
    Vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = number(n[k], field + "[" + std::to_string(k) + "]", kAnyFinite);
    return v;
  }

 private:
  std::string file_;
};

}  // namespace demv::case_reading
