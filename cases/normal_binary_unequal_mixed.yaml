name: normal_binary_unequal_mixed
description: "glass sphere R = 1 mm and steel sphere R = 0.5 mm, head-on at 1 m/s, Hertz, e = 1"
time: {dt: 1.0e-8, steps: 1000}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
  steel: {youngs_modulus: 2.1e11, poisson_ratio: 0.3, density: 7800}
contact:
  normal: hertz
  tangential: proposed
  restitution: 1.0
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 0.001, position: [0, 0, 0], velocity: [0.0, 0, 0.5], angular_velocity: [0, 0, 0]}
  - {id: 2, material: steel, radius: 0.0005, position: [0, 0, 0.001501], velocity: [-0.0, 0, -0.5], angular_velocity: [0, 0, 0]}
oracles:
  analytical: [hertz_normal_impact]
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_mindlin, lammps:lammps_mindlin_rescale, lammps:lammps_mindlin_force, lammps:lammps_mindlin_rescale_force]
