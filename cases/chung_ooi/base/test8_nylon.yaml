# written by cases/chung_ooi/generate.py (the base case of the family ../test8_nylon.yaml)
name: test8_nylon
description: 'Chung & Ooi test 8: spinning nylon sphere (R = 0.1 m) hits a sphere of R = 0.5 m at rest (1000 x density, 1000 x E: Kratos'' choice), Vn = 0.2 m/s, e = 0.5, mu = 0.4'
time: {dt: 3.748247108043955e-06, duration: 0.003036080157515604}
materials:
  nylon: {youngs_modulus: 2500000000.0, poisson_ratio: 0.4, density: 1000.0}
  nylon_x1000: {youngs_modulus: 2500000000000.0, poisson_ratio: 0.4, density: 1000000.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 0.5, friction: 0.4, limit_force: true}
particles:
- id: 1
  material: nylon
  radius: 0.1
  position: [0.0, 0.0, 0.600007496494216]
  velocity: [0.0, 0.0, -0.2]
  angular_velocity: [0.0, 0.0, 0.0]
- id: 2
  material: nylon_x1000
  radius: 0.5
  position: [0.0, 0.0, 0.0]
  velocity: [0.0, 0.0, 0.0]
  angular_velocity: [0.0, 0.0, 0.0]
output: {every: 1, energy: true}
