name: oblique_binary_45_hooke_mindlin
description: the LAMMPS mindlin replicas with the linear normal law (k_t = kappa 8 G* a, kappa = 0.01; gamma_t = 0.3 gamma_n), two glass spheres at 45 degrees, kn = 1e5 N/m
time: {dt: 1.0e-7, steps: 400}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  kt_over_kn: 0.01
  tangential_damping_ratio: 0.3
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [-7.0810678118654752e-4, 0, -7.0710678118654752e-4], velocity: [0.5, 0, 0]}
  - {id: 2, material: glass, radius: 1.0e-3, position: [7.0810678118654752e-4, 0, 7.0710678118654752e-4], velocity: [-0.5, 0, 0]}
oracles:
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_linear_history, lammps:lammps_mindlin, lammps:lammps_mindlin_rescale,
               lammps:lammps_mindlin_force, lammps:lammps_mindlin_rescale_force]
