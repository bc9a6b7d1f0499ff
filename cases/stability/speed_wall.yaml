name: stability_speed_wall
description: glass sphere (R = 1 mm) on a glass plane at 100 m/s, 30 degrees from the normal (base of the speed family; harness stability sweeps 1e-6..100 m/s, cases/stability/families.yaml); starts touching
time: {dt: 2.813e-08, steps: 401}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: liggghts
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.0e-3], velocity: [50.0, 0, -86.60254037844386]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
output: {every: 1}
