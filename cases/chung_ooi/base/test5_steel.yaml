# written by cases/chung_ooi/generate.py (the base case of the family ../test5_steel.yaml)
name: test5_steel
description: 'Chung & Ooi test 5: steel sphere (R = 10 um) on a rigid plane, Vn = 5 m/s, tangential speed swept, e = 1, mu = 0.3'
time: {dt: 7.621405991635847e-11, duration: 6.173338853225038e-08}
materials:
  steel: {youngs_modulus: 208000000000.0, poisson_ratio: 0.3, density: 7850.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 1.0, friction: 0.3, limit_force: true}
particles:
- id: 1
  material: steel
  radius: 1.0e-05
  position: [0.0, 0.0, 1.000381070299582e-05]
  velocity: [0.15, 0.0, -5.0]
  angular_velocity: [0.0, 0.0, 0.0]
walls:
- type: plane
  point: [0.0, 0.0, 0.0]
  normal: [0.0, 0.0, 1.0]
  material: steel
  rigid: true
output: {every: 1, energy: true}
