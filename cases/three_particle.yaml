name: three_particle
description: two glass spheres strike a third at rest from both sides, off-centre and with spin, Hertz
time: {dt: 1.0e-8, steps: 1500}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [-1.9616329931972493e-3, 0, -0.4e-3], velocity: [0.8, 0, 0], angular_velocity: [0, 0, 200]}
  - {id: 2, material: glass, radius: 1.0e-3, position: [0, 0, 0]}
  - {id: 3, material: glass, radius: 1.0e-3, position: [1.9575517873098532e-3, 0.3e-3, 0.3e-3], velocity: [-0.6, 0, 0]}
oracles:
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_mindlin, lammps:lammps_mindlin_rescale, lammps:lammps_mindlin_force, lammps:lammps_mindlin_rescale_force]
