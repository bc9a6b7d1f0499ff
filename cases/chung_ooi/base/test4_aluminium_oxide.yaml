# written by cases/chung_ooi/generate.py (the base case of the family ../test4_aluminium_oxide.yaml)
name: test4_aluminium_oxide
description: 'Chung & Ooi test 4: aluminium oxide sphere (R = 2.5 mm) on a rigid plane, 3.9 m/s at an incidence angle, e = 0.98, mu = 0.092'
time: {dt: 1.2218479004244093e-08, duration: 9.896967993437717e-06}
materials:
  aluminium_oxide: {youngs_modulus: 380000000000.0, poisson_ratio: 0.23, density: 4000.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 0.98, friction: 0.092, limit_force: true}
particles:
- id: 1
  material: aluminium_oxide
  radius: 0.0025
  position: [0.0, 0.0, 0.002500474707376108]
  velocity: [0.33990739671586684, 0.0, -3.8851593225578074]
  angular_velocity: [0.0, 0.0, 0.0]
walls:
- type: plane
  point: [0.0, 0.0, 0.0]
  normal: [0.0, 0.0, 1.0]
  material: aluminium_oxide
  rigid: true
output: {every: 1, energy: true}
