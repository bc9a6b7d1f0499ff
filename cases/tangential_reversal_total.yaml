name: tangential_reversal_total
description: "spinning sphere on a plane at 40 degrees, mu = 0.1, strong damping (e = 0.3): the contact slides, sticks, and its tangential spring reverses the motion of the contact point; coulomb_check total"
time: {dt: 1.0e-8, steps: 1500}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.3
  friction: 0.1
  coulomb_check: total
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.001e-3], velocity: [0.6427876096865393, 0, -0.766044443118978], angular_velocity: [0, -300, 0]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
oracles:
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_mindlin, lammps:lammps_mindlin_rescale, lammps:lammps_mindlin_force, lammps:lammps_mindlin_rescale_force]
