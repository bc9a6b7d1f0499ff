name: stability_size_ratio_100
description: a glass sphere of R = 10 um hits one of R = 1 mm at rest (size ratio 1:100, mass ratio 1e6), relative speed 1 m/s at 45 degrees from the normal; starts touching
time: {dt: 7.374e-10, steps: 401}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: liggghts
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-5, position: [-7.1417784899841305e-4, 0, -7.1417784899841305e-4], velocity: [1.0, 0, 0]}
  - {id: 2, material: glass, radius: 1.0e-3, position: [0, 0, 0]}
output: {every: 1}
