// case.h — one collision setup as read from a case file (cases/README.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "../engine/tangential_models.h"
#include "../kernel/materials.h"
#include "../kernel/normal_force.h"
#include "../kernel/rolling_resistance.h"
#include "../kernel/vec3.h"

namespace demv {

/// Default Verlet skin of the neighbour list: this fraction of the largest particle diameter.
inline constexpr double kDefaultSkinFraction = 0.1;

/// Largest initial overlap a case may have, as a fraction of the smaller radius.
inline constexpr double kMaxInitialOverlapFraction = 0.01;

struct CaseMaterial {
  std::string name;
  Material material;
};

struct CaseContact {
  NormalLaw normal = NormalLaw::hertz;
  DampingModel damping = DampingModel::liggghts;
  std::optional<double> damping_coefficient;
  ModelChoice model;
  double restitution = 1.0;
  double friction = 0.0;
  std::optional<double> kn;
  std::optional<double> kt_over_kn;
  std::optional<double> kt;  // N/m: the constant k_t of lammps_linear_history (else its Mindlin-type k_t)
  std::optional<double> tangential_damping_ratio;
  bool limit_force = false;
  RollingParameters rolling;  // contact.rolling, contact.rolling_friction (rolling_resistance.h)
};

struct CaseParticle {
  int id = 0;
  std::string material;
  double radius = 0.0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

/// walls[k].type: the wall shapes a case can choose (the first is the default).
inline constexpr std::array<std::string_view, 1> kWallTypes = {"plane"};

struct CaseWall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit length after reading
  std::string material;
  bool rigid = false;  // rigid plane: E* = E/(1 - nu^2), G* of the sphere alone (cases/README.md)
  Vec3 velocity = Vec3::Zero();  // m/s: the plane translates (in its plane: a belt)
};

struct CaseDomain {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  std::array<bool, 3> periodic{false, false, false};
};

struct Case {
  std::string file;
  std::string name;
  std::string description;
  double dt = 0.0;
  long steps = 0;
  Vec3 gravity = Vec3::Zero();
  std::vector<CaseMaterial> materials;
  CaseContact contact;
  std::vector<CaseParticle> particles;
  std::vector<CaseWall> walls;
  long output_every = 1;
  bool output_energy = true;
  bool output_contacts = true;    // contacts.csv
  bool output_trajectory = true;  // trajectory.csv
  bool output_final = false;      // final.csv: the last step's positions and velocities
  std::optional<CaseDomain> domain;  // absent: unbounded
  std::optional<double> skin;     // neighbor.skin, m; absent: kDefaultSkinFraction of the largest diameter
  YAML::Node as_run;  // the case after --set overrides
  /// contact fields of the file that a --set made unread (contact_section.h): (field, why)
  std::vector<std::pair<std::string, std::string>> ignored_fields;

  int material_index(const std::string& name) const;
};

/// Reads and validates a case file, applying `key.path=value` overrides first.
/// Throws CaseError naming the file, the field and the valid range.
Case load_case(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from text already in memory (`file` names it in errors).
Case parse_case(const std::string& text, const std::string& file, const std::vector<std::string>& overrides = {});

}  // namespace demv
