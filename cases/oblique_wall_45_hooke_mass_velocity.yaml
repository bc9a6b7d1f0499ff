# LAMMPS `damping mass_velocity` on a wall (gamma_n = c m, m* = m), natively with its raw coefficient. Linear
# law, constant gamma_n, the wall's normal fixed: model/MODEL.md §2/§7.1, zeta = (c/2) sqrt(m/k_n) = 0.1535,
# e = 0.61384, t_c = 3.2534e-5 s (dt = t_c / 3253).
name: oblique_wall_45_hooke_mass_velocity
description: "glass sphere (R = 1 mm) hits a glass plane at 1 m/s, 45 degrees from the normal, linear law kn = 1e5 N/m, LAMMPS damping mass_velocity c = 3e4 1/s (e = 0.614)"
time: {dt: 1.0e-8, steps: 3600}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  kt_over_kn: 0.2857142857142857
  damping: mass_velocity
  damping_coefficient: 3.0e4
  tangential: proposed
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.001e-3], velocity: [0.7071067811865476, 0, -0.7071067811865476]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
oracles:
  analytical: [linear_normal_impact]
  cross_code:
    tolerance: 1.0e-9
    replicas: [lammps:lammps_linear_history]
