# LAMMPS `damping tsuji` on a wall, natively with its raw coefficient c = 0.7: LAMMPS' fix wall/gran evaluates
# alpha(c) with pow(), its pair style with multiplications (model/kernel/normal_damping.h tsuji_alpha_wall,
# tsuji_alpha_pair). Linear law, gamma_n = alpha(c) sqrt(m k_n) constant, the wall's normal fixed: the closed
# form of model/MODEL.md §2/§7.1 holds at any incidence, zeta = alpha(c)/2 = 0.0892, e = 0.75476,
# t_c = 3.2277e-5 s (dt = t_c / 3228).
name: oblique_wall_30_hooke_tsuji
description: "glass sphere (R = 1 mm) hits a glass plane at 1 m/s, 30 degrees from the normal, linear law kn = 1e5 N/m, LAMMPS damping tsuji c = 0.7 (e = 0.755)"
time: {dt: 1.0e-8, steps: 3600}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  kt_over_kn: 0.2857142857142857
  damping: tsuji
  damping_coefficient: 0.7
  tangential: proposed
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.001e-3], velocity: [0.5, 0, -0.8660254037844386]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
oracles:
  analytical: [linear_normal_impact]
  cross_code:
    tolerance: 1.0e-9
    replicas: [lammps:lammps_linear_history]
