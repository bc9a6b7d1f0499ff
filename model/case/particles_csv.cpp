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
constexpr std::string_view kBom = "\xEF\xBB\xBF";  // the UTF-8 byte-order mark

bool blank(char c) { return c == ' ' || c == '\t'; }
bool trailing_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// The 1-based character (UTF-8: a continuation byte starts none) of byte `at`
/// of `line`, as an editor counts it.
std::size_t character(std::string_view line, std::size_t at) {
  std::size_t n = 1;
  for (std::size_t k = 0; k < at && k < line.size(); ++k)
    if ((static_cast<unsigned char>(line[k]) & 0xC0) != 0x80) ++n;
  return n;
}

/// One line into its values (RFC 4180 quoting; a record is one line):
/// - an unquoted value is the text between two commas, spaces and tabs trimmed
///   before it and spaces, tabs and carriage returns after it (as before
///   quoting was read); a quote inside it is refused;
/// - a value whose first byte after spaces and tabs is `"` is quoted: its text
///   is every byte up to the closing `"` (commas and spaces too), `""` inside
///   it being one `"`; only spaces, tabs and carriage returns may follow the
///   closing quote before the comma or the end of the line;
/// - a quote still open at the end of its line is refused: no value of the file
///   holds a line break, so a record never spans lines;
/// - a UTF-8 byte-order mark is refused (the one that starts the file is
///   removed before).
/// `where(k)` names value k (from 0) in an error. The views point into `line`,
/// or into `scratch` for a quoted value with `""`; both must outlive them.
template <class Where>
void split(std::string_view line, std::string& scratch, std::vector<std::string_view>& out, const std::string& path,
           const Where& where) {
  out.clear();
  auto fail = [&](std::size_t at, const std::string& problem) {
    throw CaseError(path, where(out.size()), "character " + std::to_string(character(line, at)) + ": " + problem);
  };
  auto check_bom = [&](std::size_t from, std::size_t to) {
    const std::size_t b = line.substr(from, to - from).find(kBom);
    if (b != std::string_view::npos)
      fail(from + b, "a UTF-8 byte-order mark, bytes EF BB BF (valid: one, as the first three bytes of the file)");
  };
  // A value with "" is written into scratch, sized once to the line (the text
  // is shorter): later writes through operator[] leave earlier views valid.
  std::size_t used = 0;
  if (line.find("\"\"") != std::string_view::npos) scratch.assign(line.size(), '\0');
  std::size_t start = 0;
  while (true) {
    std::size_t open = start;
    while (open < line.size() && blank(line[open])) ++open;
    if (open < line.size() && line[open] == '"') {
      const std::size_t first = used;
      bool escaped = false;
      std::size_t from = open + 1;  // the text not yet copied into scratch
      std::size_t close = 0;
      while (true) {
        const std::size_t q = line.find('"', from);
        if (q == std::string_view::npos) {
          check_bom(start, line.size());
          fail(open, "the quote that opens this value is not closed on its line (valid: \"text\", with \"\" for a quote "
                     "inside it; a value cannot hold a line break)");
        }
        const bool doubled = q + 1 < line.size() && line[q + 1] == '"';
        if (doubled || escaped)
          for (std::size_t c = from; c < q; ++c) scratch[used++] = line[c];
        if (!doubled) {
          close = q;
          break;
        }
        scratch[used++] = '"';
        escaped = true;
        from = q + 2;
      }
      std::size_t after = close + 1;
      while (after < line.size() && trailing_blank(line[after])) ++after;
      const std::size_t comma = line.find(',', after);
      const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
      check_bom(start, end);
      if (after < line.size() && line[after] != ',') {
        std::string_view text = line.substr(after, end - after);
        while (!text.empty() && trailing_blank(text.back())) text.remove_suffix(1);
        fail(after, "text '" + std::string(text) +
                        "' after the quote that closes this value (valid: a comma or the end of the line after a quoted "
                        "value; \"\" inside the quotes for a quote)");
      }
      out.push_back(escaped ? std::string_view(scratch.data() + first, used - first)
                            : line.substr(open + 1, close - open - 1));
      if (after == line.size()) return;
      start = after + 1;
      continue;
    }
    const std::size_t comma = line.find(',', start);
    std::string_view cell = line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    check_bom(start, start + cell.size());
    while (!cell.empty() && blank(cell.front())) cell.remove_prefix(1);
    while (!cell.empty() && trailing_blank(cell.back())) cell.remove_suffix(1);
    const std::size_t quote = cell.find('"');
    if (quote != std::string_view::npos) {
      // appended, not operator+: g++ 12 -O2 warns falsely (-Wrestrict) on "'" + std::string(...)
      std::string problem = "'";
      problem.append(cell).append("': a quote inside a value that is not quoted (valid: the whole value in quotes, "
                                  "the quote doubled: \"");
      for (const char c : cell) problem.append(c == '"' ? "\"\"" : std::string_view(&c, 1));
      problem.append("\")");
      fail(static_cast<std::size_t>(cell.data() - line.data()) + quote, problem);
    }
    out.push_back(cell);
    if (comma == std::string_view::npos) return;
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
  std::string_view first(line);
  if (first.substr(0, kBom.size()) == kBom) {
    first.remove_prefix(kBom.size());
    if (first.empty() && in.eof())
      throw CaseError(path, "", "empty file (a byte-order mark alone): expected the header id,material,radius,x,y,z");
  }
  std::string scratch;
  std::vector<std::string_view> cells;
  split(first, scratch, cells, path, [](std::size_t k) { return "line 1 field " + std::to_string(k + 1); });
  std::vector<std::string> header(cells.begin(), cells.end());
  std::array<std::optional<std::size_t>, kColumns.size()> where{};
  for (std::size_t k = 0; k < header.size(); ++k) {
    std::size_t c = 0;
    while (c < kColumns.size() && kColumns[c] != header[k]) ++c;
    if (c == kColumns.size())
      throw CaseError(path, "line 1", "unknown column '" + header[k] +
                                          "' (valid: id, material, radius, x, y, z, vx, vy, vz, wx, wy, wz)");
    if (where[c]) throw CaseError(path, "line 1", "column '" + header[k] + "' appears twice");
    where[c] = k;
  }
  for (std::size_t c = 0; c < kRequiredColumns; ++c)
    if (!where[c]) throw CaseError(path, "line 1", "missing column '" + std::string(kColumns[c]) + "'");
  std::vector<CaseParticle> out;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::string at = "line " + std::to_string(line_no);
    split(line, scratch, cells, path, [&](std::size_t k) {
      return k < header.size() ? at + " column " + header[k] : at + " field " + std::to_string(k + 1);
    });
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
