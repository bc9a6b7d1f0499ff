name: rolling_sphere_cdt_hooke
description: "a glass sphere (R = 1 mm) rolling without slip at 2 cm/s on a plane under gravity, linear spring-dashpot kn = 1e3 N/m, e = 0.5, mu = 0.3, rolling resistance cdt with mu_r = 0.05: the torque mu_r m g R stops it after v0^2 (I + m a^2) / (2 a mu_r m g R), about 7 v0^2 / (10 mu_r g) = 0.571 mm, in 57 ms; all its kinetic energy goes to diss_rolling (MODEL.md §9.3)"
time: {dt: 5.0e-6, steps: 14000}
gravity: [0, 0, -9.81]
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e3
  tangential: proposed
  restitution: 0.5
  friction: 0.3
  rolling: cdt
  rolling_friction: 0.05
particles:
  # at the equilibrium overlap m g / kn, rolling: omega_y = v0 / (R - delta/2), the contact point at rest
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 0.0009998972699202277], velocity: [0.02, 0, 0], angular_velocity: [0, 20.001027353567782, 0]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
output: {every: 100}
oracles:
  analytical: [rolling_stop]
  # the lammps_mindlin* models take k_t = 8 G* a (6.4e5 N/m here, 640 k_n): their tangential period,
  # 2 pi sqrt(2/7 m / k_t) = 4.2e-6 s, is below dt, so their contact point slips and the oracle's rolling
  # without slip does not hold (measured: 1.2e-3 off); the oracle applies to the models whose k_t is kappa k_n
  analytical_models: [proposed, liggghts_history, incremental_rescale, lammps_linear_history]
  cross_code:
    tolerance: 1.0e-9
    replicas: [liggghts:liggghts_history, liggghts:proposed]
