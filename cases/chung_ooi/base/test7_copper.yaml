# written by cases/chung_ooi/generate.py (the base case of the family ../test7_copper.yaml)
name: test7_copper
description: 'Chung & Ooi test 7: two copper spheres (R = 0.1 m), 0.2 m/s each, head-on, equal and opposite spins, e = 0.5, mu = 0.4'
time: {dt: 1.8735546579508551e-06, duration: 0.0015175792729401928}
materials:
  copper: {youngs_modulus: 120000000000.0, poisson_ratio: 0.35, density: 8900.0}
contact: {normal: hertz, damping: liggghts, tangential: proposed, restitution: 0.5, friction: 0.4, limit_force: true}
particles:
- id: 1
  material: copper
  radius: 0.1
  position: [0.0, 0.0, 0.10000374710931591]
  velocity: [0.0, 0.0, -0.2]
  angular_velocity: [0.0, 0.0, 0.0]
- id: 2
  material: copper
  radius: 0.1
  position: [0.0, 0.0, -0.10000374710931591]
  velocity: [0.0, 0.0, 0.2]
  angular_velocity: [0.0, 0.0, 0.0]
output: {every: 1, energy: true}
