// fuzz_particles_csv.cpp — libFuzzer target: the particles CSV reader
// (model/case/particles_csv.cpp). A refusal is a CaseError; anything else that
// escapes is a finding. Built and run by scripts/fuzz.sh.
//
// Properties besides not crashing (each a finding when broken, std::abort):
// - an accepted file gives at least one particle;
// - a UTF-8 byte-order mark put before the input changes nothing (the same
//   particles or the same message), unless the input starts with one already;
// - an input without a carriage return reads the same (particles or message)
//   with every LF turned into CRLF;
// - the particles of an accepted file, written back with every value and
//   header name quoted ("" for a quote), a BOM and CRLF, read back bitwise the
//   same: quoting keeps any text a value can hold, numbers as written.
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <sstream>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "model/case/case_error.h"
#include "model/case/particles_csv.h"

namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

struct Outcome {
  bool accepted = false;
  std::vector<demv::CaseParticle> particles;
  std::string message;
};

Outcome parse(const std::string& text) {
  std::istringstream in(text);
  Outcome o;
  try {
    o.particles = demv::parse_particles_csv(in, "fuzz.csv");
    o.accepted = true;
    if (o.particles.empty()) std::abort();  // the reader promises at least one
  } catch (const demv::CaseError& e) {
    o.message = e.what();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_particles_csv: escaped as %s, not a CaseError: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return o;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same(const Outcome& a, const Outcome& b) {
  if (a.accepted != b.accepted || a.message != b.message || a.particles.size() != b.particles.size()) return false;
  for (std::size_t k = 0; k < a.particles.size(); ++k) {
    const demv::CaseParticle& p = a.particles[k];
    const demv::CaseParticle& q = b.particles[k];
    if (p.id != q.id || p.material != q.material || !same_bits(p.radius, q.radius)) return false;
    for (int c = 0; c < 3; ++c)
      if (!same_bits(p.position[c], q.position[c]) || !same_bits(p.velocity[c], q.velocity[c]) ||
          !same_bits(p.angular_velocity[c], q.angular_velocity[c]))
        return false;
  }
  return true;
}

void expect_same(const Outcome& a, const Outcome& b, const char* property) {
  if (same(a, b)) return;
  std::fprintf(stderr, "fuzz_particles_csv: %s: '%s' against '%s' (%zu and %zu particles)\n", property,
               a.message.c_str(), b.message.c_str(), a.particles.size(), b.particles.size());
  std::abort();
}

void quoted(std::string& out, std::string_view text) {
  out += '"';
  for (const char c : text) out += c == '"' ? std::string_view("\"\"") : std::string_view(&c, 1);
  out += '"';
}

void quoted(std::string& out, double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest form that reads back the same double
  quoted(out, std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
}

std::string written_quoted(const std::vector<demv::CaseParticle>& particles) {
  std::string out(kBom);
  out += "\"id\",\"material\",\"radius\",\"x\",\"y\",\"z\",\"vx\",\"vy\",\"vz\",\"wx\",\"wy\",\"wz\"\r\n";
  for (const demv::CaseParticle& p : particles) {
    quoted(out, std::to_string(p.id));
    out += ',';
    quoted(out, p.material);
    for (const double v : {p.radius, p.position[0], p.position[1], p.position[2], p.velocity[0], p.velocity[1],
                           p.velocity[2], p.angular_velocity[0], p.angular_velocity[1], p.angular_velocity[2]}) {
      out += ',';
      quoted(out, v);
    }
    out += "\r\n";
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Outcome o = parse(text);
  if (!text.empty() && std::string_view(text).substr(0, kBom.size()) != kBom)
    expect_same(parse(std::string(kBom) + text), o, "a byte-order mark before the input changed the outcome");
  if (text.find('\r') == std::string::npos) {
    std::string crlf;
    for (const char c : text) crlf += c == '\n' ? std::string_view("\r\n") : std::string_view(&c, 1);
    expect_same(parse(crlf), o, "CRLF line ends changed the outcome");
  }
  if (o.accepted) expect_same(parse(written_quoted(o.particles)), o, "the particles written quoted read back otherwise");
  return 0;
}
