// scene.h — particles, walls, gravity and contact parameters of one run.
//
// Particles are solid spheres, I = 2/5 m R^2 (materials.h). Walls are planes
// through `point` with unit `normal` pointing into the domain; a wall is a
// sphere of infinite radius and mass (MODEL.md §1).
#pragma once

#include <cstddef>
#include <vector>

#include "../kernel/materials.h"
#include "../kernel/rolling_resistance.h"
#include "../kernel/tangential_stiffness.h"
#include "domain.h"
#include "../kernel/vec3.h"

namespace demv {

/// The fields the contact loop reads and writes come first and together (x, v, w, f, t: the
/// stepper gathers x, v, w of a contact's particles and adds to f and t), so that they share as
/// few cache lines as the 144 bytes of a particle allow.
struct Particle {
  Vec3 x = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  Vec3 w = Vec3::Zero();
  Vec3 f = Vec3::Zero();
  Vec3 t = Vec3::Zero();
  double radius = 0.0;
  double mass = 0.0;
  int id = 0;
  int material = 0;
  double inertia() const { return kInertiaFactor * mass * radius * radius; }
};

/// A plane wall. A moving wall translates at `velocity` (in its plane: a belt): at time t its point is
/// origin + t velocity (set_time, from the origin each step: no drift), and its contacts take the
/// surface's velocity as particle j's (MODEL.md §7.8).
struct Wall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  int material = 0;
  bool rigid = false;  // rigid plane: the contact takes the sphere's compliance alone (rigid_wall_parameters)
  Vec3 velocity = Vec3::Zero();  // m/s
  Vec3 origin = Vec3::Zero();    // the point at t = 0

  bool moving() const { return velocity != Vec3::Zero(); }
  void set_time(double t) {
    if (moving()) point = origin + t * velocity;
  }
};

struct Scene {
  std::vector<Particle> particles;
  std::vector<Wall> walls;
  Vec3 gravity = Vec3::Zero();
  double dt = 0.0;
  long steps = 0;
  double mu = 0.0;
  RollingParameters rolling;  // the rolling slot (rolling_stage.h): none unless the case chooses one
  double skin = 0.0;  // Verlet skin of the neighbour list, m (neighbor_list.h)
  Domain domain;      // unbounded unless the case gives one
  int threads = 1;    // OpenMP threads of the stepper; results do not depend on it (stepper.h)
  int material_count = 0;
  /// both slots' parameters by material pair, row-major material_count^2
  std::vector<PairParameters> pair_parameters;

  bool any_moving_wall() const {
    for (const Wall& w : walls)
      if (w.moving()) return true;
    return false;
  }
  /// Every moving wall's point at time t.
  void set_wall_time(double t) {
    for (Wall& w : walls) w.set_time(t);
  }

  const PairParameters& parameters(int mi, int mj) const {
    return pair_parameters[static_cast<std::size_t>(mi) * static_cast<std::size_t>(material_count) +
                           static_cast<std::size_t>(mj)];
  }

  /// both slots' parameters of a sphere of material mi against a rigid plane, by mi (materials.h:
  /// rigid_plane_youngs_modulus); empty when no wall is rigid
  std::vector<PairParameters> rigid_wall_parameters;

  /// the parameters of a sphere of material mi touching wall w
  /// both slots' parameters of a sphere of material mi against a wall of material mj, by material
  /// pair as pair_parameters, where a wall's differ from a pair's (tsuji damping: LAMMPS' wall fix
  /// evaluates alpha with pow(), the pair style with products: normal_damping.h); empty: the pairs'
  std::vector<PairParameters> wall_pair_parameters;

  const PairParameters& wall_parameters(int mi, const Wall& w) const {
    if (w.rigid) return rigid_wall_parameters[static_cast<std::size_t>(mi)];
    if (wall_pair_parameters.empty()) return parameters(mi, w.material);
    return wall_pair_parameters[static_cast<std::size_t>(mi) * static_cast<std::size_t>(material_count) +
                                static_cast<std::size_t>(w.material)];
  }
};

}  // namespace demv
