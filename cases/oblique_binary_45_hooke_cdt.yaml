name: oblique_binary_45_hooke_cdt
description: two glass spheres, linear spring-dashpot (kn = 1e5 N/m, kappa = 2/7), relative speed 1 m/s at 45 degrees, spinning at +-100 rad/s about y, rolling resistance cdt with mu_r = 0.2 (MODEL.md §9)
time: {dt: 1.0e-7, steps: 400}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  kt_over_kn: 0.2857142857142857
  tangential: proposed
  restitution: 0.9
  friction: 0.3
  rolling: cdt
  rolling_friction: 0.2
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [-7.0810678118654752e-4, 0, -7.0710678118654752e-4], velocity: [0.5, 0, 0], angular_velocity: [0, 100, 0]}
  - {id: 2, material: glass, radius: 1.0e-3, position: [7.0810678118654752e-4, 0, 7.0710678118654752e-4], velocity: [-0.5, 0, 0], angular_velocity: [0, -100, 0]}
oracles:
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, liggghts:proposed]
