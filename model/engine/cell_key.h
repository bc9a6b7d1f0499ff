// cell_key.h — integer cells of a grid, shared by the neighbour list and the
// memory order: a coordinate c = floor(x / h) clamped to [0, 2^21 - 1], and
// three of them packed into one 63-bit key, (a << 42) | (b << 21) | c, whose
// order is the lexicographic order of (a, b, c).
#pragma once

#include <cstdint>

namespace demv {

/// Cell coordinates in [0, kMaxCell]: 21 bits each.
inline constexpr std::int64_t kMaxCell = (std::int64_t{1} << 21) - 1;

/// One key for the cell coordinates (a, b, c), each in [0, kMaxCell], ordered as (a, b, c).
inline std::int64_t cell_key(std::int64_t a, std::int64_t b, std::int64_t c) { return (a << 42) | (b << 21) | c; }

/// A cell coordinate from a double, clamped to [0, kMaxCell] (NaN: 0) before
/// the conversion: cells beyond the range merge into the last one, and no
/// conversion overflows.
inline std::int64_t clamp_cell(double v) {
  if (!(v >= 0.0)) return 0;
  if (v > static_cast<double>(kMaxCell)) return kMaxCell;
  return static_cast<std::int64_t>(v);
}

}  // namespace demv
