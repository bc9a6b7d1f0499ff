name: normal_binary_hertz
description: head-on impact of two glass spheres (R = 1 mm) at 1 m/s, Hertz with restitution 0.9
time: {dt: 1.0e-8, steps: 1000}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [-1.0005e-3, 0, 0], velocity: [0.5, 0, 0]}
  - {id: 2, material: glass, radius: 1.0e-3, position: [1.0005e-3, 0, 0], velocity: [-0.5, 0, 0]}
