name: stability_dt_beyond_critical
description: glass sphere on a glass plane, 1 m/s at 30 degrees, with dt = 1.5 times the predicted normal oscillator limit (2/omega_n damped, harness/critical_dt.py), beyond every prediction; starts touching
time: {dt: 5.103e-06, steps: 6}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: liggghts
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.0e-3], velocity: [0.5, 0, -0.8660254037844386]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
output: {every: 1}
