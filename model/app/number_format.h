// number_format.h — doubles as text with 17 significant digits (round-trip exact).
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace demv {

inline constexpr int kSignificantDigits = 17;

inline void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, kSignificantDigits);
  out.append(buf, r.ptr);
}

inline std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

}  // namespace demv
