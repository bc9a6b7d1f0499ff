name: belt_sphere_hooke
description: "a glass sphere (R = 1 mm) set at rest on a belt moving at 5 cm/s under gravity, linear spring-dashpot kn = 1e3 N/m, e = 0.5, mu = 0.3: it slips, then rolls at v = 2U/7, omega R = 5U/7; the belt does 2/7 m U^2 of work, half dissipated by friction (MODEL.md §7.8)"
time: {dt: 5.0e-6, steps: 4000}
gravity: [0, 0, -9.81]
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e3
  tangential: proposed
  restitution: 0.5
  friction: 0.3
  kt_over_kn: 0.2857142857142857
particles:
  # at the equilibrium overlap m g / kn, at rest
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 0.0009998972699202277], velocity: [0, 0, 0]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass, velocity: [0.05, 0, 0]}
output: {every: 20}
oracles:
  analytical: [belt_rolling]
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_linear_history]
