name: stability_head_on_spin
description: glass sphere on a glass plane, head-on at 1 m/s, spinning at 1000 rad/s about an axis in the plane (surface speed 1 m/s); starts touching
time: {dt: 6.867e-08, steps: 400}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: liggghts
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.0e-3], velocity: [0, 0, -1.0], angular_velocity: [0, 1000.0, 0]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
output: {every: 1}
