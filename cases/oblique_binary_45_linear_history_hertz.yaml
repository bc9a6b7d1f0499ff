name: oblique_binary_45_linear_history_hertz
description: the LAMMPS linear_history replica with the Hertz normal law (constant k_t = 2e5 N/m, no tangential damping), two glass spheres, R = 1 mm, 1 m/s at 45 degrees
time: {dt: 1.0e-8, steps: 1500}
gravity: [0, 0, 0]
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: liggghts
  tangential: lammps_linear_history
  kt: 2.0e5
  tangential_damping_ratio: 0
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [-7.0810678118654752e-4, 0, -7.0710678118654752e-4], velocity: [0.5, 0, 0]}
  - {id: 2, material: glass, radius: 1.0e-3, position: [7.0810678118654752e-4, 0, 7.0710678118654752e-4], velocity: [-0.5, 0, 0]}
output: {every: 1}
oracles:
  cross_code:
    tolerance: 1.0e-9
    replicas: [lammps:lammps_linear_history]
