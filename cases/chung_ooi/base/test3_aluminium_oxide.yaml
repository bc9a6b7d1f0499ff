# written by cases/chung_ooi/generate.py (the base case of the family ../test3_aluminium_oxide.yaml)
name: test3_aluminium_oxide
description: 'Chung & Ooi test 3: aluminium oxide sphere (R = 2.5 mm) on a rigid plane at 3.9 m/s, linear spring-dashpot of the Hertz contact time'
time: {dt: 1.2209165817345567e-08, duration: 9.88942431204991e-06}
materials:
  aluminium_oxide: {youngs_modulus: 380000000000.0, poisson_ratio: 0.23, density: 4000.0}
contact: {normal: hooke, damping: liggghts, tangential: proposed, restitution: 0.5, friction: 0.0, limit_force: false, kn: 69335616.13673274, tangential_damping_ratio: 0.0}
particles:
- id: 1
  material: aluminium_oxide
  radius: 0.0025
  position: [0.0, 0.0, 0.0025004761574668765]
  velocity: [0.0, 0.0, -3.9]
  angular_velocity: [0.0, 0.0, 0.0]
walls:
- type: plane
  point: [0.0, 0.0, 0.0]
  normal: [0.0, 0.0, 1.0]
  material: aluminium_oxide
  rigid: true
output: {every: 1, energy: true}
