name: normal_binary_hooke
description: "head-on impact of two glass spheres (R = 1 mm) at 1 m/s, linear spring-dashpot kn = 1e5 N/m, e = 0.9"
time: {dt: 1.0e-7, steps: 400}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  tangential: proposed
  restitution: 0.9
  friction: 0.3
  kt_over_kn: 0.2857142857142857
particles:
  - {id: 1, material: glass, radius: 0.001, position: [-0.001001, 0, -0.0], velocity: [0.5, 0, 0], angular_velocity: [0, 0, 0]}
  - {id: 2, material: glass, radius: 0.001, position: [0.001001, 0, 0.0], velocity: [-0.5, 0, 0], angular_velocity: [0, 0, 0]}
oracles:
  analytical: [linear_normal_impact]
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_linear_history]
