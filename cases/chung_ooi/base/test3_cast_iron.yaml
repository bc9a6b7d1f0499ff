# written by cases/chung_ooi/generate.py (the base case of the family ../test3_cast_iron.yaml)
name: test3_cast_iron
description: 'Chung & Ooi test 3: cast iron sphere (R = 2.5 mm) on a rigid plane at 3.9 m/s, linear spring-dashpot of the Hertz contact time'
time: {dt: 2.5944471367018276e-08, duration: 2.1015021807284803e-05}
materials:
  cast_iron: {youngs_modulus: 100000000000.0, poisson_ratio: 0.25, density: 7000.0}
contact: {normal: hooke, damping: liggghts, tangential: proposed, restitution: 0.5, friction: 0.0, limit_force: false, kn: 26870562.615969624, tangential_damping_ratio: 0.0}
particles:
- id: 1
  material: cast_iron
  radius: 0.0025
  position: [0.0, 0.0, 0.0025010118343833138]
  velocity: [0.0, 0.0, -3.9]
  angular_velocity: [0.0, 0.0, 0.0]
walls:
- type: plane
  point: [0.0, 0.0, 0.0]
  normal: [0.0, 0.0, 1.0]
  material: cast_iron
  rigid: true
output: {every: 1, energy: true}
