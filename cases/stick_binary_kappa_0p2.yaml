# Stick throughout (model/MODEL.md §7.2): linear law, e = 1, mu high enough never to slip: integer p = 1, 2, 3
# stick iff kappa tan(theta_c) <= mu (mu = 10); a non-integer p slips in the last steps, where the limit goes
# to zero with F_t(t_c) != 0 (mu = 1000 makes that term 1e-4). Oracle: beta_t = -cos(omega_t t_c)
# from the radii, densities, kn and kt_over_kn; tolerance: the sum of the neglected terms, computed
# (harness/analysis/analytical.py stick_error_budget): arms R - delta/2, velocity Verlet at this dt,
# the final slip, and for two spheres the normal turning during the contact.
name: stick_binary_kappa_0p2
description: "two glass spheres R = 1 mm, linear law kn = 1e5 N/m, kappa = 0.2 (p = omega_t/omega_n = 0.8367), e = 1, mu = 1000, 0.2 m/s at 45 degrees: sticks throughout"
time: {dt: 1.0e-7, steps: 300}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e5
  tangential: proposed
  restitution: 1.0
  friction: 1000.0
  kt_over_kn: 0.2
particles:
  - {id: 1, material: glass, radius: 0.001, position: [0, 0, 0], velocity: [0.07071067811865475, 0, 0.07071067811865477], angular_velocity: [0, 0, 0]}
  - {id: 2, material: glass, radius: 0.001, position: [0, 0, 0.0020002], velocity: [-0.07071067811865475, 0, -0.07071067811865477], angular_velocity: [0, 0, 0]}
oracles:
  analytical: [stick_tangential_restitution]   # not linear_normal_impact: the normal turns (e_n off by ~1e-3)
  analytical_models: [proposed, incremental_rescale, liggghts_history, lammps_linear_history]
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_linear_history]
