# Gross sliding without tangential damping (model/MODEL.md §7.3): tan(theta) = 5.67 is 2.8 times the onset
# 7/2 mu (1 + e), so the contact point slides throughout; with tangential_damping_ratio 0 the friction impulse
# and the spin are the rigid-body limits to O(dt): the deficit of the first steps, before the empty spring
# reaches the limit (one step's impulse, dt / t_c = 1e-3), and the spin's torque arm R - delta/2
# (relative delta_max / (2 R) = 3e-4); limit_force removes the attractive end of the damped normal force,
# whose impulse the friction impulse would count (MODEL.md §7.3). analytical_tolerance: their sum, rounded up.
name: sliding_wall_80_hertz_undamped
description: "glass sphere (R = 1 mm) hits a glass plane at 1 m/s, 80 degrees from the normal, Hertz, e = 0.9 with the normal force clamped at 0, mu = 0.3, no tangential damping: slides throughout"
time: {dt: 1.0e-8, steps: 1500}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.9
  friction: 0.3
  tangential_damping_ratio: 0.0
  limit_force: true
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.0002e-3], velocity: [0.984807753012208, 0, -0.17364817766693041], angular_velocity: [0, 0, 0]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
oracles:
  analytical: [rigid_body_sliding]
  analytical_tolerance: 0.0015
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_mindlin, lammps:lammps_mindlin_rescale, lammps:lammps_mindlin_force, lammps:lammps_mindlin_rescale_force]
