name: stability_grazing_89_5
description: glass sphere on a glass plane, 1 m/s at 89.5 degrees from the normal (grazing); starts touching
time: {dt: 1.772e-07, steps: 401}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: liggghts
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.0e-3], velocity: [0.99996192306417131, 0, -0.0087265354983739347]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
output: {every: 1}
