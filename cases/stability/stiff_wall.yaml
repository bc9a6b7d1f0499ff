name: stability_stiff_wall
description: glass-like sphere (R = 1 mm, rho = 2500) on a plane of the same material, 1 m/s at 30 degrees from the normal, E = 1e12 Pa (base of the stiff family; harness stability sweeps E = 1e7..1e12 Pa, cases/stability/families.yaml); starts touching
time: {dt: 2.439e-08, steps: 401}
materials:
  glass: {youngs_modulus: 1.0e12, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: liggghts
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.0e-3], velocity: [0.5, 0, -0.8660254037844386]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
output: {every: 1}
