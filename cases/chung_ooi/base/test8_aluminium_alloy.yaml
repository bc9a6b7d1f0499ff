# written by cases/chung_ooi/generate.py (the base case of the family ../test8_aluminium_alloy.yaml)
name: test8_aluminium_alloy
description: 'Chung & Ooi test 8: spinning aluminium alloy sphere (R = 0.1 m) hits a sphere of R = 0.5 m at rest (1000 x density, 1000 x E: Kratos'' choice), Vn = 0.2 m/s, e = 0.5, mu = 0.4'
time: {dt: 1.5058072047536206e-06, duration: 0.0012197038358504329}
materials:
  aluminium_alloy: {youngs_modulus: 70000000000.0, poisson_ratio: 0.33, density: 2700.0}
  aluminium_alloy_x1000: {youngs_modulus: 70000000000000.0, poisson_ratio: 0.33, density: 2700000.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 0.5, friction: 0.4, limit_force: true}
particles:
- id: 1
  material: aluminium_alloy
  radius: 0.1
  position: [0.0, 0.0, 0.6000030116144095]
  velocity: [0.0, 0.0, -0.2]
  angular_velocity: [0.0, 0.0, 0.0]
- id: 2
  material: aluminium_alloy_x1000
  radius: 0.5
  position: [0.0, 0.0, 0.0]
  velocity: [0.0, 0.0, 0.0]
  angular_velocity: [0.0, 0.0, 0.0]
output: {every: 1, energy: true}
