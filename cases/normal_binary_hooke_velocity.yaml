# LAMMPS `damping velocity` (gamma_n = c) natively, with its raw coefficient. Linear law with a constant
# gamma_n: the restitution has the closed form of model/MODEL.md §2/§7.1, e = exp(-pi gamma_n / (2 m* omega_d)),
# zeta = c / (2 sqrt(k_n m*)) = 0.1106, e = 0.70506, t_c = 2.2873e-5 s; dt = t_c / 2287 keeps the first-order
# error of the dashpot's switch-on and switch-off (about zeta pi / steps, MODEL.md §7.1) near 1e-4.
name: normal_binary_hooke_velocity
description: "head-on impact of two glass spheres (R = 1 mm) at 1 m/s, linear law kn = 1e5 N/m, LAMMPS damping velocity c = 0.16 N s/m (e = 0.705)"
time: {dt: 1.0e-8, steps: 2700}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  damping: velocity
  damping_coefficient: 0.16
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
