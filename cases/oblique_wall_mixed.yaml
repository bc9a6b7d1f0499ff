name: oblique_wall_mixed
description: "glass sphere (R = 1 mm) hits a steel plane at 1 m/s, 45 degrees from the normal, Hertz"
time: {dt: 1.0e-8, steps: 1500}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
  steel: {youngs_modulus: 2.1e11, poisson_ratio: 0.3, density: 7800}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.001e-3], velocity: [0.7071067811865475, 0, -0.7071067811865476], angular_velocity: [0, 0, 0]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
oracles:
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_mindlin, lammps:lammps_mindlin_rescale, lammps:lammps_mindlin_force, lammps:lammps_mindlin_rescale_force]
