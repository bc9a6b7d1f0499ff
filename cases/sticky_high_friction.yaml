name: sticky_high_friction
description: "oblique binary impact at 45 degrees with mu = 2: the contact sticks, Hertz"
time: {dt: 1.0e-8, steps: 1500}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.9
  friction: 2.0
particles:
  - {id: 1, material: glass, radius: 0.001, position: [-0.0007078138879677341, 0, -0.000707813887967734], velocity: [0.5, 0, 0], angular_velocity: [0, 0, 0]}
  - {id: 2, material: glass, radius: 0.001, position: [0.0007078138879677341, 0, 0.000707813887967734], velocity: [-0.5, 0, 0], angular_velocity: [0, 0, 0]}
oracles:
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_mindlin, lammps:lammps_mindlin_rescale, lammps:lammps_mindlin_force, lammps:lammps_mindlin_rescale_force]
