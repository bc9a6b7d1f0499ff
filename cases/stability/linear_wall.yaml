name: stability_linear_wall
description: glass sphere (R = 1 mm) on a glass plane, 1 m/s at 30 degrees, linear spring-dashpot (kn = 1e6 N/m, kappa = 2/7, so omega_t = omega_n); starts 0.1 um above the plane (not exactly touching, where the codes and the native differ for hooke, whose damping force is finite at zero overlap)
time: {dt: 1.017e-07, steps: 401}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e6
  kt_over_kn: 0.2857142857142857
  damping: liggghts
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.0001e-3], velocity: [0.5, 0, -0.8660254037844386]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
output: {every: 1}
