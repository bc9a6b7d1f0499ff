name: stability_mass_ratio_1e4
description: two spheres of R = 1 mm and the same elastic constants, densities 2500 and 2.5e7 kg/m^3 (mass ratio 1e4); the light one hits the heavy one at rest at 1 m/s, 45 degrees from the normal; starts touching
time: {dt: 8.454e-08, steps: 400}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
  heavy: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2.5e7}
contact:
  normal: hertz
  damping: liggghts
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [-1.4142135623730951e-3, 0, -1.4142135623730951e-3], velocity: [1.0, 0, 0]}
  - {id: 2, material: heavy, radius: 1.0e-3, position: [0, 0, 0]}
output: {every: 1}
