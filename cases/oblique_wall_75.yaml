name: oblique_wall_75
description: "glass sphere (R = 1 mm) hits a glass plane at 1 m/s, 75 degrees from the normal, Hertz"
time: {dt: 1.0e-8, steps: 1500}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.001e-3], velocity: [0.9659258262890683, 0, -0.25881904510252074], angular_velocity: [0, 0, 0]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
oracles:
  analytical: [rigid_body_sliding]
  energy_closure: {max_residual: 0.0001}
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, lammps:lammps_mindlin, lammps:lammps_mindlin_rescale, lammps:lammps_mindlin_force, lammps:lammps_mindlin_rescale_force]
  known_deviations:
    - {oracle: rigid_body_sliding, run: "native:proposed", quantity: tangential_velocity_change, reason: "the proposed model applies lambda F_v on the steps where slip starts inside the step: in gross sliding under a rising normal force every step is one, so the total tangential force exceeds mu F_n by lambda gamma_t |v_t| (with gamma_t = 0 the spin matches to 0.1 %)"}
    - {oracle: rigid_body_sliding, run: "native:proposed", quantity: spin, reason: "the proposed model applies lambda F_v on the steps where slip starts inside the step: in gross sliding under a rising normal force every step is one, so the total tangential force exceeds mu F_n by lambda gamma_t |v_t| (with gamma_t = 0 the spin matches to 0.1 %)"}
    - {oracle: rigid_body_sliding, run: "liggghts:proposed", quantity: tangential_velocity_change, reason: "the same model and kernel as native:proposed (the LIGGGHTS plugin, model/liggghts), the same deviation: the proposed model applies lambda F_v on the steps where slip starts inside the step: in gross sliding under a rising normal force every step is one, so the total tangential force exceeds mu F_n by lambda gamma_t |v_t| (with gamma_t = 0 the spin matches to 0.1 %)"}
    - {oracle: rigid_body_sliding, run: "liggghts:proposed", quantity: spin, reason: "the same model and kernel as native:proposed (the LIGGGHTS plugin, model/liggghts), the same deviation: the proposed model applies lambda F_v on the steps where slip starts inside the step: in gross sliding under a rising normal force every step is one, so the total tangential force exceeds mu F_n by lambda gamma_t |v_t| (with gamma_t = 0 the spin matches to 0.1 %)"}
