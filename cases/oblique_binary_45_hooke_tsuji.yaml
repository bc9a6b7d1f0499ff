# LAMMPS `damping tsuji` natively with its raw coefficient c = 0.8: gamma_n = alpha(c) sqrt(m* k_n), alpha as the
# pair style evaluates it (model/kernel/normal_damping.h tsuji_alpha_pair); with hooke zeta = alpha(c)/2 = 0.0564,
# e = 0.8375 head-on (model/MODEL.md §2). Oblique: the normal turns, so no linear_normal_impact here.
name: oblique_binary_45_hooke_tsuji
description: "two glass spheres, linear law (kn = 1e5 N/m, kappa = 2/7), LAMMPS damping tsuji c = 0.8 (e = 0.84 head-on), relative speed 1 m/s at 45 degrees"
time: {dt: 1.0e-7, steps: 400}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  kt_over_kn: 0.2857142857142857
  damping: tsuji
  damping_coefficient: 0.8
  tangential: proposed
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [-7.0810678118654752e-4, 0, -7.0710678118654752e-4], velocity: [0.5, 0, 0]}
  - {id: 2, material: glass, radius: 1.0e-3, position: [7.0810678118654752e-4, 0, 7.0710678118654752e-4], velocity: [-0.5, 0, 0]}
oracles:
  cross_code:
    tolerance: 1.0e-9
    replicas: [lammps:lammps_linear_history]
