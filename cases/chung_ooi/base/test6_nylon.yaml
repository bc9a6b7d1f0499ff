# written by cases/chung_ooi/generate.py (the base case of the family ../test6_nylon.yaml)
name: test6_nylon
description: 'Chung & Ooi test 6: spinning nylon sphere (R = 0.1 m) on a rigid plane, Vn = 0.2 m/s, contact-point speed R w0 = 0.2 tan(theta), e = 0.5, mu = 0.4'
time: {dt: 3.6125987233908334e-06, duration: 0.0029262049659465753}
materials:
  nylon: {youngs_modulus: 2500000000.0, poisson_ratio: 0.4, density: 1000.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 0.5, friction: 0.4, limit_force: true}
particles:
- id: 1
  material: nylon
  radius: 0.1
  position: [0.0, 0.0, 0.10000722519744679]
  velocity: [0.0, 0.0, -0.2]
  angular_velocity: [0.0, -0.17497732705184801, 0.0]
walls:
- type: plane
  point: [0.0, 0.0, 0.0]
  normal: [0.0, 0.0, 1.0]
  material: nylon
  rigid: true
output: {every: 1, energy: true}
