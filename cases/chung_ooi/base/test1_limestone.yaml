# written by cases/chung_ooi/generate.py (the base case of the family ../test1_limestone.yaml)
name: test1_limestone
description: 'Chung & Ooi test 1: two limestone spheres (R = 10 mm), 10 m/s each, head-on, elastic (e = 1), Hertz'
time: {dt: 1.0840330621973602e-07, duration: 8.780667803798618e-05}
materials:
  limestone: {youngs_modulus: 20000000000.0, poisson_ratio: 0.25, density: 2500.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 1.0, friction: 0.35, limit_force: true}
particles:
- id: 1
  material: limestone
  radius: 0.01
  position: [0.0, 0.0, 0.010010840330621974]
  velocity: [0.0, 0.0, -10.0]
  angular_velocity: [0.0, 0.0, 0.0]
- id: 2
  material: limestone
  radius: 0.01
  position: [0.0, 0.0, -0.010010840330621974]
  velocity: [0.0, 0.0, 10.0]
  angular_velocity: [0.0, 0.0, 0.0]
output: {every: 1, energy: true}
