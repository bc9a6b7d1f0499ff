name: stability_initial_overlap
description: glass sphere on a glass plane, starting with an overlap of 0.99 % of its radius (the limit is 1 %), sliding at 0.5 m/s along the plane, no normal velocity
time: {dt: 4.784e-08, steps: 401}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: liggghts
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 0.9901e-3], velocity: [0.5, 0, 0]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
output: {every: 1}
