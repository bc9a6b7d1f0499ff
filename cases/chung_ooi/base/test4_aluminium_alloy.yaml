# written by cases/chung_ooi/generate.py (the base case of the family ../test4_aluminium_alloy.yaml)
name: test4_aluminium_alloy
description: 'Chung & Ooi test 4: aluminium alloy sphere (R = 2.5 mm) on a rigid plane, 3.9 m/s at an incidence angle, e = 0.98, mu = 0.092'
time: {dt: 2.0045879781200065e-08, duration: 1.6237162622772054e-05}
materials:
  aluminium_alloy: {youngs_modulus: 70000000000.0, poisson_ratio: 0.33, density: 2700.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 0.98, friction: 0.092, limit_force: true}
particles:
- id: 1
  material: aluminium_alloy
  radius: 0.0025
  position: [0.0, 0.0, 0.002500778814367108]
  velocity: [0.33990739671586684, 0.0, -3.8851593225578074]
  angular_velocity: [0.0, 0.0, 0.0]
walls:
- type: plane
  point: [0.0, 0.0, 0.0]
  normal: [0.0, 0.0, 1.0]
  material: aluminium_alloy
  rigid: true
output: {every: 1, energy: true}
