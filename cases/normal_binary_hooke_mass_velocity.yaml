# LAMMPS `damping mass_velocity` (gamma_n = c m*) natively, with its raw coefficient. Linear law with a
# constant gamma_n: e = exp(-pi gamma_n / (2 m* omega_d)) (model/MODEL.md §2/§7.1), zeta = (c/2) sqrt(m*/k_n)
# = 0.0724, e = 0.79619, t_c = 2.2792e-5 s (dt = t_c / 2279).
name: normal_binary_hooke_mass_velocity
description: "head-on impact of two glass spheres (R = 1 mm) at 1 m/s, linear law kn = 1e5 N/m, LAMMPS damping mass_velocity c = 2e4 1/s (e = 0.796)"
time: {dt: 1.0e-8, steps: 2700}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  damping: mass_velocity
  damping_coefficient: 2.0e4
  tangential: proposed
  friction: 0.3
  kt_over_kn: 0.2857142857142857
particles:
  - {id: 1, material: glass, radius: 0.001, position: [-0.001001, 0, -0.0], velocity: [0.5, 0, 0], angular_velocity: [0, 0, 0]}
  - {id: 2, material: glass, radius: 0.001, position: [0.001001, 0, 0.0], velocity: [-0.5, 0, 0], angular_velocity: [0, 0, 0]}
oracles:
  analytical: [linear_normal_impact]
  cross_code:
    tolerance: 1.0e-9
    replicas: [lammps:lammps_linear_history]
