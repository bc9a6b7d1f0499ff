# written by cases/chung_ooi/generate.py (the base case of the family ../test1_glass.yaml)
name: test1_glass
description: 'Chung & Ooi test 1: two glass spheres (R = 10 mm), 10 m/s each, head-on, elastic (e = 1), Hertz'
time: {dt: 8.067987619378279e-08, duration: 6.535069971696406e-05}
materials:
  glass: {youngs_modulus: 48000000000.0, poisson_ratio: 0.2, density: 2800.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 1.0, friction: 0.35, limit_force: true}
particles:
- id: 1
  material: glass
  radius: 0.01
  position: [0.0, 0.0, 0.01000806798761938]
  velocity: [0.0, 0.0, -10.0]
  angular_velocity: [0.0, 0.0, 0.0]
- id: 2
  material: glass
  radius: 0.01
  position: [0.0, 0.0, -0.01000806798761938]
  velocity: [0.0, 0.0, 10.0]
  angular_velocity: [0.0, 0.0, 0.0]
output: {every: 1, energy: true}
