# written by cases/chung_ooi/generate.py (the base case of the family ../test6_aluminium_alloy.yaml)
name: test6_aluminium_alloy
description: 'Chung & Ooi test 6: spinning aluminium alloy sphere (R = 0.1 m) on a rigid plane, Vn = 0.2 m/s, contact-point speed R w0 = 0.2 tan(theta), e = 0.5, mu = 0.4'
time: {dt: 1.4513123144659693e-06, duration: 0.0011755629747174352}
materials:
  aluminium_alloy: {youngs_modulus: 70000000000.0, poisson_ratio: 0.33, density: 2700.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 0.5, friction: 0.4, limit_force: true}
particles:
- id: 1
  material: aluminium_alloy
  radius: 0.1
  position: [0.0, 0.0, 0.10000290262462894]
  velocity: [0.0, 0.0, -0.2]
  angular_velocity: [0.0, -0.17497732705184801, 0.0]
walls:
- type: plane
  point: [0.0, 0.0, 0.0]
  normal: [0.0, 0.0, 1.0]
  material: aluminium_alloy
  rigid: true
output: {every: 1, energy: true}
