# LAMMPS `damping viscoelastic` natively with its raw coefficient: gamma_n = c m* a, a = sqrt(R* delta), with
# Hertz (the damping grows with the contact radius; e about 0.79 at this speed, no closed form).
name: oblique_binary_45_viscoelastic
description: "two glass spheres, R = 1 mm, Hertz, LAMMPS damping viscoelastic c = 4e9 1/(m s) (e about 0.79), relative speed 1 m/s at 45 degrees"
time: {dt: 1.0e-8, steps: 1500}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: viscoelastic
  damping_coefficient: 4.0e9
  tangential: proposed
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [-7.0810678118654752e-4, 0, -7.0710678118654752e-4], velocity: [0.5, 0, 0]}
  - {id: 2, material: glass, radius: 1.0e-3, position: [7.0810678118654752e-4, 0, 7.0710678118654752e-4], velocity: [-0.5, 0, 0]}
oracles:
  cross_code:
    tolerance: 1.0e-9
    replicas: [lammps:lammps_mindlin]
