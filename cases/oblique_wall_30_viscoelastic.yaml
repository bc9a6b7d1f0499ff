# LAMMPS `damping viscoelastic` on a wall, natively with its raw coefficient: gamma_n = c m a, a = sqrt(R delta),
# with Hertz (e about 0.72 at this speed, no closed form).
name: oblique_wall_30_viscoelastic
description: "glass sphere (R = 1 mm) hits a glass plane at 1 m/s, 30 degrees from the normal, Hertz, LAMMPS damping viscoelastic c = 3e9 1/(m s) (e about 0.72)"
time: {dt: 1.0e-8, steps: 1500}
materials:
  glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  damping: viscoelastic
  damping_coefficient: 3.0e9
  tangential: proposed
  friction: 0.3
particles:
  - {id: 1, material: glass, radius: 1.0e-3, position: [0, 0, 1.001e-3], velocity: [0.5, 0, -0.8660254037844386]}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: glass}
oracles:
  cross_code:
    tolerance: 1.0e-9
    replicas: [lammps:lammps_mindlin]
