name: oblique_binary_45_hooke_kappa_0p2
description: "two glass spheres, linear law kn = 1e5 N/m, kappa = k_t/k_n = 0.2, 1 m/s at 45 degrees"
time: {dt: 1.0e-7, steps: 400}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  tangential: proposed
  restitution: 0.9
  friction: 0.3
  kt_over_kn: 0.2
particles:
  - {id: 1, material: glass, radius: 0.001, position: [-0.0007078138879677341, 0, -0.000707813887967734], velocity: [0.5, 0, 0], angular_velocity: [0, 0, 0]}
  - {id: 2, material: glass, radius: 0.001, position: [0.0007078138879677341, 0, 0.000707813887967734], velocity: [-0.5, 0, 0], angular_velocity: [0, 0, 0]}
oracles:
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_linear_history]
