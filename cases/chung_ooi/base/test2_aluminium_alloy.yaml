# written by cases/chung_ooi/generate.py (the base case of the family ../test2_aluminium_alloy.yaml)
name: test2_aluminium_alloy
description: 'Chung & Ooi test 2: aluminium alloy sphere (R = 0.1 m) on a rigid plane at 0.2 m/s, elastic, Hertz'
time: {dt: 1.4633307806005018e-06, duration: 0.0011852979322864066}
materials:
  aluminium_alloy_t2: {youngs_modulus: 70000000000.0, poisson_ratio: 0.3, density: 2699.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 1.0, friction: 0.0, limit_force: true}
particles:
- id: 1
  material: aluminium_alloy_t2
  radius: 0.1
  position: [0.0, 0.0, 0.1000029266615612]
  velocity: [0.0, 0.0, -0.2]
  angular_velocity: [0.0, 0.0, 0.0]
walls:
- type: plane
  point: [0.0, 0.0, 0.0]
  normal: [0.0, 0.0, 1.0]
  material: aluminium_alloy_t2
  rigid: true
output: {every: 1, energy: true}
