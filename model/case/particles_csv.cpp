#include "particles_csv.h"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>

#include "case_error.h"

namespace demv {

namespace {

constexpr std::array<std::string_view, 12> kColumns = {"id", "material", "radius", "x",  "y",  "z",
                                                       "vx", "vy",       "vz",     "wx", "wy", "wz"};
constexpr std::size_t kRequiredColumns = 6;  // id, material, radius, x, y, z

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view cell = line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t')) cell.remove_prefix(1);
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\t' || cell.back() == '\r')) cell.remove_suffix(1);
    out.push_back(cell);
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

std::vector<CaseParticle> read_particles_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseError(path, "", "cannot open the particles file");
  return parse_particles_csv(in, path);
}

std::vector<CaseParticle> parse_particles_csv(std::istream& in, const std::string& path) {
  std::string line;
  long line_no = 1;
  if (!std::getline(in, line)) throw CaseError(path, "", "empty file: expected the header id,material,radius,x,y,z");
  const std::vector<std::string_view> header = split(line);
  std::array<std::optional<std::size_t>, kColumns.size()> where{};
  for (std::size_t k = 0; k < header.size(); ++k) {
    std::size_t c = 0;
    while (c < kColumns.size() && kColumns[c] != header[k]) ++c;
    if (c == kColumns.size())
      throw CaseError(path, "line 1", "unknown column '" + std::string(header[k]) +
                                          "' (valid: id, material, radius, x, y, z, vx, vy, vz, wx, wy, wz)");
    if (where[c]) throw CaseError(path, "line 1", "column '" + std::string(header[k]) + "' appears twice");
    where[c] = k;
  }
  for (std::size_t c = 0; c < kRequiredColumns; ++c)
    if (!where[c]) throw CaseError(path, "line 1", "missing column '" + std::string(kColumns[c]) + "'");
  std::vector<CaseParticle> out;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string_view> cells = split(line);
    const std::string at = "line " + std::to_string(line_no);
    if (cells.size() != header.size())
      throw CaseError(path, at, std::to_string(cells.size()) + " values, the header has " + std::to_string(header.size()));
    auto number = [&](std::size_t c) {
      if (!where[c]) return 0.0;
      const std::string_view t = cells[*where[c]];
      double v = 0.0;
      const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
      if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
        throw CaseError(path, at + " column " + std::string(kColumns[c]),
                        "'" + std::string(t) + "' is not a finite number");
      return v;
    };
    CaseParticle p;
    const std::string_view id = cells[*where[0]];
    long idv = -1;
    const auto r = std::from_chars(id.data(), id.data() + id.size(), idv);
    if (r.ec != std::errc() || r.ptr != id.data() + id.size() || idv < 0 || idv > 2147483647L)
      throw CaseError(path, at + " column id", "'" + std::string(id) + "' is not a whole number in [0, 2147483647]");
    p.id = static_cast<int>(idv);
    p.material = std::string(cells[*where[1]]);
    p.radius = number(2);
    if (!(p.radius > 0.0)) throw CaseError(path, at + " column radius", "must be in (0, inf)");
    p.position = Vec3(number(3), number(4), number(5));
    p.velocity = Vec3(number(6), number(7), number(8));
    p.angular_velocity = Vec3(number(9), number(10), number(11));
    out.push_back(p);
  }
  if (out.empty()) throw CaseError(path, "", "no particles (expected at least one line after the header)");
  return out;
}

}  // namespace demv
