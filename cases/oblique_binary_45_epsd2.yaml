name: oblique_binary_45_epsd2
description: two glass spheres, R = 1 mm, Hertz, relative speed 1 m/s at 45 degrees, spinning at +-300 rad/s about y, rolling resistance epsd2 with mu_r = 0.2; its spring's k_r = k_t R*^2 changes with the overlap, booked in coupling (MODEL.md §9.2)
time: {dt: 1.0e-8, steps: 1500}
gravity: [0, 0, 0]
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: liggghts
  tangential: proposed
  restitution: 0.9
  friction: 0.3
  rolling: epsd2
  rolling_friction: 0.2
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [-7.0810678118654752e-4, 0, -7.0710678118654752e-4], velocity: [0.5, 0, 0], angular_velocity: [0, 300, 0]}
  - {id: 2, material: glass, radius: 1.0e-3, position: [7.0810678118654752e-4, 0, 7.0710678118654752e-4], velocity: [-0.5, 0, 0], angular_velocity: [0, -300, 0]}
output: {every: 1}
oracles:
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, liggghts:proposed]
