name: normal_binary_hertz
description: "head-on elastic impact (e = 1) of two glass spheres (R = 1 mm) at 1 m/s, Hertz"
time: {dt: 1.0e-8, steps: 1000}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 1.0
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 0.001, position: [-0.001001, 0, -0.0], velocity: [0.5, 0, 0], angular_velocity: [0, 0, 0]}
  - {id: 2, material: glass, radius: 0.001, position: [0.001001, 0, 0.0], velocity: [-0.5, 0, 0], angular_velocity: [0, 0, 0]}
oracles:
  analytical: [hertz_normal_impact]
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_mindlin, lammps:lammps_mindlin_rescale, lammps:lammps_mindlin_force, lammps:lammps_mindlin_rescale_force]
