# written by cases/chung_ooi/generate.py (the base case of the family ../test2_magnesium_alloy.yaml)
name: test2_magnesium_alloy
description: 'Chung & Ooi test 2: magnesium alloy sphere (R = 0.1 m) on a rigid plane at 0.2 m/s, elastic, Hertz'
time: {dt: 1.5341501565883917e-06, duration: 0.0012426616268365975}
materials:
  magnesium_alloy: {youngs_modulus: 40000000000.0, poisson_ratio: 0.35, density: 1800.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 1.0, friction: 0.0, limit_force: true}
particles:
- id: 1
  material: magnesium_alloy
  radius: 0.1
  position: [0.0, 0.0, 0.10000306830031318]
  velocity: [0.0, 0.0, -0.2]
  angular_velocity: [0.0, 0.0, 0.0]
walls:
- type: plane
  point: [0.0, 0.0, 0.0]
  normal: [0.0, 0.0, 1.0]
  material: magnesium_alloy
  rigid: true
output: {every: 1, energy: true}
