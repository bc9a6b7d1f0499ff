# LAMMPS `damping velocity` on a wall (gamma_n = c), natively with its raw coefficient. Linear law, constant
# gamma_n, the wall's normal fixed: model/MODEL.md §2/§7.1, zeta = c / (2 sqrt(k_n m)) = 0.0489, e = 0.85754,
# t_c = 3.2187e-5 s (dt = t_c / 3219).
name: oblique_wall_60_hooke_velocity
description: "glass sphere (R = 1 mm) hits a glass plane at 1 m/s, 60 degrees from the normal, linear law kn = 1e5 N/m, LAMMPS damping velocity c = 0.1 N s/m (e = 0.858)"
time: {dt: 1.0e-8, steps: 3800}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  kt_over_kn: 0.2857142857142857
  damping: velocity
  damping_coefficient: 0.1
  tangential: proposed
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.001e-3], velocity: [0.8660254037844386, 0, -0.5]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
oracles:
  analytical: [linear_normal_impact]
  cross_code:
    tolerance: 1.0e-9
    replicas: [lammps:lammps_linear_history]
