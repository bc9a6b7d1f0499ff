name: approaching_wall_hooke
description: "a glass sphere (R = 1 mm) moving at 0.1 m/s meets a plane approaching it at 0.2 m/s, head-on, linear spring-dashpot kn = 1e3 N/m, e = 0.8: in the plane's frame it rebounds with e times its approach speed, 0.44 m/s in the lab (MODEL.md §7.8)"
time: {dt: 5.0e-7, steps: 3000}
output: {every: 10}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hooke
  kn: 1.0e3
  tangential: proposed
  restitution: 0.8
  friction: 0.3
  kt_over_kn: 0.2857142857142857
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.1e-3], velocity: [0, 0, -0.1]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass, velocity: [0, 0, 0.2]}
oracles:
  analytical: [approaching_wall_restitution]
  cross_code:
    tolerance: 1.0e-9
    # LIGGGHTS: a mesh plane moved by fix move/mesh linear (reference/liggghts_input.py); LAMMPS' wall fix
    # cannot move a plane along its normal at a constant velocity (reference/mapping.py wall_shear)
    replicas: [liggghts:liggghts_history]
