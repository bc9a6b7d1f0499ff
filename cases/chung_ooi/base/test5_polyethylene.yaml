# written by cases/chung_ooi/generate.py (the base case of the family ../test5_polyethylene.yaml)
name: test5_polyethylene
description: 'Chung & Ooi test 5: polyethylene sphere (R = 10 um) on a rigid plane, Vn = 5 m/s, tangential speed swept, e = 1, mu = 0.3'
time: {dt: 3.1322681909718226e-10, duration: 2.537137234687176e-07}
materials:
  polyethylene: {youngs_modulus: 1000000000.0, poisson_ratio: 0.4, density: 1400.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 1.0, friction: 0.3, limit_force: true}
particles:
- id: 1
  material: polyethylene
  radius: 1.0e-05
  position: [0.0, 0.0, 1.001566134095486e-05]
  velocity: [0.15, 0.0, -5.0]
  angular_velocity: [0.0, 0.0, 0.0]
walls:
- type: plane
  point: [0.0, 0.0, 0.0]
  normal: [0.0, 0.0, 1.0]
  material: polyethylene
  rigid: true
output: {every: 1, energy: true}
