// case.cpp — reading, overriding and validating case files.
#include "case.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/depthguard.h>

#include "case_error.h"
#include "case_reader.h"
#include "contact_section.h"
#include "particles_csv.h"
#include "../engine/neighbor_list.h"

namespace demv {

namespace fs = std::filesystem;
namespace {

using namespace case_reading;

// ---- limits of what a case may hold (hostile input is refused, not run) -------

constexpr std::size_t kMaxCaseBytes = std::size_t{64} << 20;  // 64 MiB of text
constexpr std::size_t kMaxValues = 250'000;                   // nodes of the tree, aliases expanded (~12k inline particles)
constexpr std::size_t kMaxDepth = 64;                         // nesting levels
constexpr std::size_t kMaxScalarChars = 65536;                // one value
constexpr std::size_t kMaxNameChars = 128;                    // the case name (a folder name)
constexpr std::size_t kMaxOverrideParts = 16;                 // key.path of one --set
constexpr double kMaxSteps = 1.0e9;                           // time.steps, duration / dt

// ---- the schema: which keys each section allows -------------------------------

const std::vector<std::string> kTopKeys = {"name",  "description", "time",      "gravity", "materials",
                                           "contact", "particles", "particles_file", "walls", "output", "oracles", "neighbor",
                                           "domain"};
const std::vector<std::string> kTimeKeys = {"dt", "duration", "steps"};
const std::vector<std::string> kMaterialKeys = {"youngs_modulus", "poisson_ratio", "density"};
const std::vector<std::string> kParticleKeys = {"id", "material", "radius", "position", "velocity", "angular_velocity"};
const std::vector<std::string> kWallKeys = {"type", "point", "normal", "material", "rigid", "velocity"};
const std::vector<std::string> kOutputKeys = {"every", "energy", "contacts", "trajectory", "final"};
const std::vector<std::string> kNeighborKeys = {"skin"};
const std::vector<std::string> kDomainKeys = {"lo", "hi", "periodic"};

/// Keys allowed under the section at `path` (dotted, list indices as numbers);
/// nullopt: any key (a map of names, or a subtree the harness reads).
std::optional<std::vector<std::string>> allowed_keys(const std::vector<std::string>& path) {
  if (path.empty()) return kTopKeys;
  const std::string& top = path[0];
  if (path.size() == 1) {
    if (top == "time") return kTimeKeys;
    if (top == "contact") return contact_section_keys();
    if (top == "output") return kOutputKeys;
    if (top == "neighbor") return kNeighborKeys;
    if (top == "domain") return kDomainKeys;
    if (top == "materials" || top == "oracles") return std::nullopt;
    return std::vector<std::string>{};
  }
  if (top == "oracles") return std::nullopt;
  if (path.size() == 2) {
    if (top == "materials") return kMaterialKeys;
    if (top == "particles") return kParticleKeys;
    if (top == "walls") return kWallKeys;
  }
  return std::vector<std::string>{};
}

// ---- --set overrides ---------------------------------------------------------

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string p;
  while (std::getline(ss, p, '.')) parts.push_back(p);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

void apply_override(YAML::Node root, const std::string& file, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError(file, "", "--set '" + assignment + "': expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const std::vector<std::string> parts = split_path(path);
  if (parts.size() > kMaxOverrideParts)
    throw CaseError(file, path.substr(0, 80), "--set: a key path of " + std::to_string(parts.size()) +
                                                  " parts (at most " + std::to_string(kMaxOverrideParts) + ")");
  for (const auto& part : parts)
    if (part.empty()) throw CaseError(file, path, "--set: an empty key in the path (expected key.path=value)");
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw CaseError(file, path, "--set value '" + text + "' is not valid YAML: " + e.msg);
  }
  std::vector<YAML::Node> chain{root};
  std::vector<std::string> walked;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    YAML::Node here = chain.back();
    const bool last = k + 1 == parts.size();
    if (here.IsSequence()) {
      if (!is_index(part) || part.size() > 9 || std::stoul(part) >= here.size())
        throw CaseError(file, path, "--set: '" + part + "' is not an index of the " + std::to_string(here.size()) +
                                        " entries of '" + join(walked) + "'");
      const std::size_t idx = std::stoul(part);
      if (last) {
        here[idx] = value;
        return;
      }
      chain.push_back(here[idx]);
    } else {
      const auto allowed = allowed_keys(walked);
      if (allowed && std::find(allowed->begin(), allowed->end(), part) == allowed->end()) {
        std::string where;
        for (const auto& w : walked) where += (where.empty() ? "" : ".") + w;
        throw CaseError(file, path, "--set: unknown key '" + part + "'" +
                                        (allowed->empty() ? " ('" + where + "' has no fields)"
                                                          : " (valid in " + (where.empty() ? "the case" : where) +
                                                                ": " + join(*allowed) + ")"));
      }
      if (!here.IsMap() && !(here.IsNull() && k > 0))
        throw CaseError(file, path, "--set: '" + join(walked) + "' is a single value, it has no field '" + part + "'");
      if (last) {
        here[part] = value;
        return;
      }
      if (!here[part].IsDefined() || here[part].IsNull()) {
        if (is_index(parts[k + 1]))
          throw CaseError(file, path, "--set: '" + part + "' is not present in the case; set it whole");
        here[part] = YAML::Node(YAML::NodeType::Map);  // e.g. --set output.every=5 with no output section
      }
      chain.push_back(here[part]);
    }
    walked.push_back(part);
  }
}


/// Text, not binary: valid UTF-8 without control bytes (tab, newline and carriage return allowed).
/// Returns the offset of the first bad byte, or npos.
std::size_t first_binary_byte(const std::string& t) {
  std::size_t k = 0;
  while (k < t.size()) {
    const auto b = static_cast<unsigned char>(t[k]);
    if (b < 0x80) {
      if ((b < 0x20 && b != '\t' && b != '\n' && b != '\r') || b == 0x7f) return k;
      ++k;
      continue;
    }
    std::size_t len = 0;
    unsigned min = 0;
    unsigned cp = 0;
    if ((b & 0xe0) == 0xc0) { len = 2; cp = b & 0x1fu; min = 0x80; }
    else if ((b & 0xf0) == 0xe0) { len = 3; cp = b & 0x0fu; min = 0x800; }
    else if ((b & 0xf8) == 0xf0) { len = 4; cp = b & 0x07u; min = 0x10000; }
    else return k;
    if (k + len > t.size()) return k;
    for (std::size_t q = 1; q < len; ++q) {
      const auto c = static_cast<unsigned char>(t[k + q]);
      if ((c & 0xc0) != 0x80) return k;
      cp = (cp << 6) | (c & 0x3fu);
    }
    if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return k;
    k += len;
  }
  return std::string::npos;
}

void check_text(const std::string& t, const std::string& file, const std::string& what) {
  if (t.size() > kMaxCaseBytes)
    throw CaseError(file, "", what + " of " + std::to_string(t.size()) + " bytes (at most " +
                                  std::to_string(kMaxCaseBytes) + ")");
  const std::size_t bad = first_binary_byte(t);
  if (bad == std::string::npos) return;
  const long line = 1 + std::count(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(bad), '\n');
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned>(static_cast<unsigned char>(t[bad])));
  throw CaseError(file + ":" + std::to_string(line), "",
                  what + " has binary data: byte " + hex + " at offset " + std::to_string(bad) +
                      " (valid: UTF-8 text without control characters)");
}

std::string dotted(const std::vector<std::string>& path) {
  std::string s;
  for (const auto& p : path) s += (s.empty() ? "" : ".") + p;
  return s;
}

/// Bounds on the tree before any field is read: values counted with aliases
/// expanded (an alias of an alias ... multiplies), nesting depth, length of a
/// value, keys that are names and appear once per mapping (YAML forbids
/// duplicates; yaml-cpp keeps both and reads the first).
void check_tree(const YAML::Node& n, const std::string& file, std::vector<std::string>& path, std::size_t& count) {
  if (++count > kMaxValues)
    throw CaseError(file, dotted(path), "the case holds more than " + std::to_string(kMaxValues) +
                                            " values with its aliases expanded (aliases that multiply? valid: at most " +
                                            std::to_string(kMaxValues) + ")");
  if (path.size() > kMaxDepth)
    throw CaseError(file, dotted(path).substr(0, 120) + "...",
                    "nested deeper than " + std::to_string(kMaxDepth) + " levels");
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      if (n.Scalar().size() > kMaxScalarChars)
        throw CaseError(file, dotted(path), "a value of " + std::to_string(n.Scalar().size()) + " characters (at most " +
                                                std::to_string(kMaxScalarChars) + ")");
      return;
    case YAML::NodeType::Sequence: {
      std::size_t k = 0;
      for (const auto& item : n) {
        path.push_back(std::to_string(k++));
        check_tree(item, file, path, count);
        path.pop_back();
      }
      return;
    }
    case YAML::NodeType::Map: {
      std::set<std::string> keys;
      for (const auto& kv : n) {
        if (!kv.first.IsScalar())
          throw CaseError(file, dotted(path), "a key that is not a name (a list or mapping used as a key)");
        const std::string& key = kv.first.Scalar();
        if (key.size() > kMaxScalarChars)
          throw CaseError(file, dotted(path), "a key of " + std::to_string(key.size()) + " characters");
        path.push_back(key);
        if (!keys.insert(key).second)
          throw CaseError(file, dotted(path).substr(0, 200), "duplicate key (given twice in the same mapping; give it once)");
        check_tree(kv.second, file, path, count);
        path.pop_back();
      }
      return;
    }
    default:
      return;
  }
}

// ---- sections ------------------------------------------------------------------

void read_time(const Reader& rd, const YAML::Node& root, Case& c) {
  if (Reader::is_null(root["time"])) rd.fail("time", "missing required field (dt and one of duration, steps)");
  const YAML::Node t = root["time"];
  rd.check_keys(t, "time", kTimeKeys);
  c.dt = rd.required_number(t, "time", "dt", kPositive);
  const bool has_duration = !Reader::is_null(t["duration"]);
  const bool has_steps = !Reader::is_null(t["steps"]);
  if (has_duration == has_steps) rd.fail("time", "give exactly one of duration (s, > 0) and steps (>= 1)");
  if (has_steps) {
    c.steps = rd.integer(t["steps"], "time.steps", 1, kMaxSteps);
  } else {
    const double duration = rd.number(t["duration"], "time.duration", kPositive);
    const double steps = std::round(duration / c.dt);
    if (!(steps <= kMaxSteps)) {
      std::ostringstream o;
      o << "duration / dt = " << duration / c.dt << " steps (valid: at most " << kMaxSteps
        << " steps, duration in (0, " << kMaxSteps * c.dt << "] s for dt = " << c.dt << " s)";
      rd.fail("time.duration", o.str());
    }
    c.steps = std::max(1L, static_cast<long>(steps));
  }
}

void read_materials(const Reader& rd, const YAML::Node& root, Case& c) {
  const YAML::Node m = root["materials"];
  if (Reader::is_null(m) || !m.IsMap() || m.size() == 0)
    rd.fail("materials", "missing required field (a mapping of material names)");
  for (const auto& kv : m) {
    const std::string name = kv.first.as<std::string>();
    const std::string where = "materials." + name;
    rd.check_keys(kv.second, where, kMaterialKeys);
    CaseMaterial cm;
    cm.name = name;
    cm.material.youngs_modulus = rd.required_number(kv.second, where, "youngs_modulus", kPositive);
    cm.material.poisson_ratio = rd.required_number(kv.second, where, "poisson_ratio", kPoisson);
    cm.material.density = rd.required_number(kv.second, where, "density", kPositive);
    c.materials.push_back(cm);
  }
}

/// particles_file: NAME.csv, relative to the case file (particles_csv.h).
void read_particles_file(const Reader& rd, const YAML::Node& root, Case& c) {
  if (!Reader::is_null(root["particles"])) rd.fail("particles_file", "give either particles or particles_file, not both");
  const std::string name = rd.text(root, "", "particles_file", true);
  const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : fs::path(c.file).parent_path() / name;
  std::error_code ec;
  if (!fs::exists(path, ec))
    rd.fail("particles_file", "'" + path.string() + "': cannot open the particles file: no such file (valid: a CSV file, relative to the case file)");
  if (!fs::is_regular_file(path, ec))
    rd.fail("particles_file", "'" + path.string() + "' is not a regular file (valid: a CSV file, relative to the case file)");
  c.particles = read_particles_csv(path.string());
  std::set<int> ids;
  for (const CaseParticle& p : c.particles) {
    if (!ids.insert(p.id).second)
      throw CaseError(path.string(), "column id", "duplicate particle id " + std::to_string(p.id));
    if (c.material_index(p.material) < 0)
      throw CaseError(path.string(), "column material", "particle " + std::to_string(p.id) + ": unknown material '" +
                                                            p.material + "'");
  }
}

void read_particles(const Reader& rd, const YAML::Node& root, Case& c) {
  if (!Reader::is_null(root["particles_file"])) return read_particles_file(rd, root, c);
  const YAML::Node ps = root["particles"];
  if (Reader::is_null(ps) || !ps.IsSequence() || ps.size() == 0)
    rd.fail("particles", "missing required field (a list of at least one particle, or particles_file: NAME.csv)");
  std::set<int> ids;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const std::string w = "particles." + std::to_string(k);
    rd.check_keys(ps[k], w, kParticleKeys);
    CaseParticle p;
    if (Reader::is_null(ps[k]["id"])) rd.fail(w + ".id", "missing required field (a whole number >= 0)");
    p.id = static_cast<int>(rd.integer(ps[k]["id"], w + ".id", 0, 2147483647.0));
    if (!ids.insert(p.id).second) rd.fail(w + ".id", "duplicate particle id " + std::to_string(p.id));
    p.material = rd.text(ps[k], w, "material", true);
    if (c.material_index(p.material) < 0) rd.fail(w + ".material", "unknown material '" + p.material + "'");
    p.radius = rd.required_number(ps[k], w, "radius", kPositive);
    p.position = rd.vector3(ps[k], w, "position", true);
    p.velocity = rd.vector3(ps[k], w, "velocity", false);
    p.angular_velocity = rd.vector3(ps[k], w, "angular_velocity", false);
    c.particles.push_back(p);
  }
}

void read_walls(const Reader& rd, const YAML::Node& root, Case& c) {
  const YAML::Node ws = root["walls"];
  if (Reader::is_null(ws)) return;
  if (!ws.IsSequence()) rd.fail("walls", "must be a list of walls");
  for (std::size_t k = 0; k < ws.size(); ++k) {
    const std::string w = "walls." + std::to_string(k);
    rd.check_keys(ws[k], w, kWallKeys);
    const std::string type = rd.text(ws[k], w, "type", false, std::string(kWallTypes.front()));
    if (std::find(kWallTypes.begin(), kWallTypes.end(), type) == kWallTypes.end())
      rd.fail(w + ".type", "unknown wall type '" + type + "' (valid: plane)");
    CaseWall cw;
    cw.point = rd.vector3(ws[k], w, "point", true);
    const Vec3 normal = rd.vector3(ws[k], w, "normal", true);
    if (!(normal.norm() > 0.0)) rd.fail(w + ".normal", "must have non-zero length");
    cw.normal = normal.normalized();
    cw.material = rd.text(ws[k], w, "material", true);
    if (c.material_index(cw.material) < 0) rd.fail(w + ".material", "unknown material '" + cw.material + "'");
    cw.rigid = rd.boolean(ws[k], w, "rigid", false);
    if (!Reader::is_null(ws[k]["velocity"])) cw.velocity = rd.vector3(ws[k], w, "velocity", true);
    c.walls.push_back(cw);
  }
}

void read_output(const Reader& rd, const YAML::Node& root, Case& c) {
  const YAML::Node o = root["output"];
  if (Reader::is_null(o)) return;
  rd.check_keys(o, "output", kOutputKeys);
  if (!Reader::is_null(o["every"])) c.output_every = rd.integer(o["every"], "output.every", 1);
  c.output_energy = rd.boolean(o, "output", "energy", true);
  c.output_contacts = rd.boolean(o, "output", "contacts", true);
  c.output_trajectory = rd.boolean(o, "output", "trajectory", true);
  c.output_final = rd.boolean(o, "output", "final", false);
}

void read_neighbor(const Reader& rd, const YAML::Node& root, Case& c) {
  const YAML::Node n = root["neighbor"];
  if (Reader::is_null(n)) return;
  rd.check_keys(n, "neighbor", kNeighborKeys);
  c.skin = rd.optional_number(n, "neighbor", "skin", kPositive);
}

/// domain: {lo, hi, periodic}: the box, its periodic axes; particles start inside it.
void read_domain(const Reader& rd, const YAML::Node& root, Case& c) {
  const YAML::Node n = root["domain"];
  if (Reader::is_null(n)) return;
  rd.check_keys(n, "domain", kDomainKeys);
  CaseDomain d;
  d.lo = rd.vector3(n, "domain", "lo", true);
  d.hi = rd.vector3(n, "domain", "hi", true);
  const YAML::Node p = n["periodic"];
  if (!Reader::is_null(p)) {
    if (!p.IsSequence() || p.size() != 3) rd.fail("domain.periodic", "must be three of true/false, one per axis");
    for (std::size_t k = 0; k < 3; ++k) {
      try {
        d.periodic[k] = p[k].as<bool>();
      } catch (const YAML::Exception&) {
        rd.fail("domain.periodic." + std::to_string(k), "must be true or false");
      }
    }
  }
  double max_radius = 0.0;
  for (const CaseParticle& q : c.particles) max_radius = std::max(max_radius, q.radius);
  const double skin = c.skin.value_or(kDefaultSkinFraction * 2.0 * max_radius);
  const char* axis[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (!(d.hi[k] > d.lo[k]))
      rd.fail("domain.hi", std::string("must exceed domain.lo along ") + axis[k] + " (a box of positive size)");
    const double reach = 2.0 * max_radius + skin;
    if (d.periodic[k] && !(d.hi[k] - d.lo[k] > 2.0 * reach)) {
      std::ostringstream o;
      o << "periodic along " << axis[k] << ": the length " << d.hi[k] - d.lo[k]
        << " m must exceed twice the contact reach 2 R_max + skin = " << reach << " m (nearest-image contacts)";
      rd.fail("domain.periodic", o.str());
    }
    if (d.periodic[k] && c.gravity[k] != 0.0)
      rd.fail("domain.periodic", std::string("gravity along the periodic axis ") + axis[k] +
                                     " has no potential energy to book (valid: gravity normal to periodic axes)");
  }
  for (std::size_t a = 0; a < c.particles.size(); ++a) {
    const Vec3& x = c.particles[a].position;
    for (int k = 0; k < 3; ++k)
      if (x[k] < d.lo[k] || x[k] > d.hi[k])
        rd.fail("particles." + std::to_string(a) + ".position",
                "particle " + std::to_string(c.particles[a].id) + " starts outside the domain along " + axis[k]);
  }
  c.domain = d;
}


/// The name is the run's folder (runs/NAME): letters, digits, '_', '-', '.', not leading '.' or '-'.
void check_name(const Reader& rd, const std::string& name) {
  const auto safe = [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' ||
           ch == '.';
  };
  const bool ok = !name.empty() && name.size() <= kMaxNameChars && std::all_of(name.begin(), name.end(), safe) &&
                  name.front() != '.' && name.front() != '-';
  if (!ok) {
    std::string shown = name.substr(0, 40);
    for (char& ch : shown)
      if (!safe(ch)) ch = '?';
    rd.fail("name", "'" + shown + (name.size() > 40 ? "...'" : "'") + " is not a safe folder name (valid: 1 to " +
                        std::to_string(kMaxNameChars) +
                        " of the characters A-Z a-z 0-9 _ - ., not starting with '.' or '-')");
  }
}

/// Every particle's mass 4/3 pi R^3 rho and inertia 2/5 m R^2 are positive finite numbers.
void check_masses(const Reader& rd, const Case& c, bool from_file) {
  for (std::size_t k = 0; k < c.particles.size(); ++k) {
    const CaseParticle& p = c.particles[k];
    const int m = c.material_index(p.material);
    if (m < 0) continue;
    const double rho = c.materials[static_cast<std::size_t>(m)].material.density;
    const double mass = sphere_mass(p.radius, rho);
    const double inertia = kInertiaFactor * mass * p.radius * p.radius;
    if (!(mass > 0.0) || !std::isfinite(mass) || !(inertia > 0.0) || !std::isfinite(inertia)) {
      std::ostringstream o;
      o << "particle " << p.id << ": radius " << p.radius << " m with density " << rho
        << " kg/m^3 gives mass " << mass << " kg and inertia " << inertia
        << " kg m^2 (valid: both positive and finite in double precision)";
      rd.fail(from_file ? "particles_file" : "particles." + std::to_string(k) + ".radius", o.str());
    }
  }
}

void check_initial_overlaps(const Reader& rd, const Case& c) {
  // candidates closer than R_i + R_j (a neighbour list with a vanishing skin), in the order of the pairs
  Scene s;
  for (const CaseParticle& cp : c.particles) {
    Particle p;
    p.radius = cp.radius;
    p.x = cp.position;
    s.particles.push_back(p);
  }
  NeighborList touching(std::numeric_limits<double>::min());
  touching.update(s);
  std::size_t next = 0;
  const auto& pairs = touching.pairs();
  for (std::size_t a = 0; a < c.particles.size(); ++a) {
    const CaseParticle& p = c.particles[a];
    for (; next < pairs.size() && pairs[next].first == a; ++next) {
      const std::size_t b = pairs[next].second;
      const CaseParticle& q = c.particles[b];
      const double overlap = p.radius + q.radius - (p.position - q.position).norm();
      const double limit = kMaxInitialOverlapFraction * std::min(p.radius, q.radius);
      if (overlap > limit) {
        std::ostringstream o;
        o << "particles " << p.id << " and " << q.id << " overlap by " << overlap << " m at t = 0 (allowed: up to "
          << kMaxInitialOverlapFraction << " of the smaller radius, " << limit << " m)";
        rd.fail("particles." + std::to_string(b) + ".position", o.str());
      }
    }
    for (std::size_t w = 0; w < c.walls.size(); ++w) {
      const double overlap = p.radius - (p.position - c.walls[w].point).dot(c.walls[w].normal);
      const double limit = kMaxInitialOverlapFraction * p.radius;
      if (overlap > limit) {
        std::ostringstream o;
        o << "particle " << p.id << " overlaps wall " << w << " by " << overlap << " m at t = 0 (allowed: up to "
          << kMaxInitialOverlapFraction << " of its radius, " << limit << " m)";
        rd.fail("particles." + std::to_string(a) + ".position", o.str());
      }
    }
  }
}

}  // namespace

int Case::material_index(const std::string& n) const {
  for (std::size_t k = 0; k < materials.size(); ++k)
    if (materials[k].name == n) return static_cast<int>(k);
  return -1;
}

/// The case from its YAML tree (overrides applied): every field read and validated.
Case read_case(const YAML::Node& root, const std::string& file, const std::vector<std::string>& override_paths);

Case parse_case(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  check_text(text, file, "the case file");
  for (const auto& o : overrides) check_text(o, "--set", "the override (case file " + file + ")");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw CaseError(file + ":" + std::to_string(e.mark.line + 1), "",
                    "malformed YAML: nested deeper than the parser allows (" + e.msg + ")");
  } catch (const YAML::ParserException& e) {
    throw CaseError(file + ":" + std::to_string(e.mark.line + 1), "", "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw CaseError(file, "", "malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw CaseError(file, "", "a case file must be a YAML mapping (see cases/README.md)");
  // an error in an override, or in a field an override set, names the --set argument
  const auto blame_override = [&](const CaseError& e, const std::string& assignment) {
    return CaseError("--set '" + assignment + "'", e.field(), e.problem() + " (case file " + file + ")");
  };
  for (const auto& o : overrides) {
    try {
      apply_override(root, file, o);
    } catch (const CaseError& e) {
      throw blame_override(e, o);
    } catch (const YAML::Exception& e) {
      throw CaseError("--set '" + o + "'", "", "cannot apply the override: " + e.msg + " (case file " + file + ")");
    }
  }
  try {
    std::vector<std::string> path;
    std::size_t count = 0;
    check_tree(root, file, path, count);
    try {
      std::vector<std::string> override_paths;
      for (const auto& o : overrides) override_paths.push_back(o.substr(0, o.find('=')));
      return read_case(root, file, override_paths);
    } catch (const YAML::Exception& e) {  // a shape no check above foresaw: still the file's error, not a crash
      throw CaseError(file, "", "unexpected YAML structure: " + e.msg);
    }
  } catch (const CaseError& e) {
    for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {  // the last override of a field wins
      const std::string path = o->substr(0, o->find('='));
      const std::string& f = e.field();
      if (!path.empty() && f.rfind(path, 0) == 0 && (f.size() == path.size() || f[path.size()] == '.'))
        throw blame_override(e, *o);
    }
    throw;
  }
}

Case read_case(const YAML::Node& root, const std::string& file, const std::vector<std::string>& override_paths) {
  const Reader rd(file);
  rd.check_keys(root, "", kTopKeys);
  Case c;
  c.file = file;
  c.name = rd.text(root, "", "name", true);
  check_name(rd, c.name);
  c.description = rd.text(root, "", "description", false);
  read_time(rd, root, c);
  c.gravity = rd.vector3(root, "", "gravity", false);
  read_materials(rd, root, c);
  read_contact_section(rd, root, override_paths, c);
  read_particles(rd, root, c);
  check_masses(rd, c, !Reader::is_null(root["particles_file"]));
  read_walls(rd, root, c);
  read_output(rd, root, c);
  read_neighbor(rd, root, c);
  read_domain(rd, root, c);
  check_initial_overlaps(rd, c);
  c.as_run = root;
  return c;
}

Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw CaseError(path, "", "cannot open the case file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_case(ss.str(), path, overrides);
}

}  // namespace demv
