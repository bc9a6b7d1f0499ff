# Benchmark scene (harness bench; cases/bench/README.md): not run by the verification suite.
# Particles: settled_bed_1k.csv, made by `python3 -m harness.bench.scenes settle-1k`: a seeded jittered
# lattice of 1,000 spheres in a 14 x 14 mm periodic box settled by the native engine (liggghts_history,
# e = 0.3) for 50,000 steps of 5e-6 s, as the 10k packing was prepared; about as deep as the 10k bed.
name: settled_bed_1k
description: 1,000 spheres (R = 1 mm) settled on a bottom wall, periodic in x and y, Hertz
time: {dt: 1.0e-6, steps: 2000}
gravity: [0, 0, -9.81]
materials:
  bead: {youngs_modulus: 5.0e7, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles_file: settled_bed_1k.csv
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: bead}
domain: {lo: [0, 0, 0], hi: [0.014, 0.014, 0.1], periodic: [true, true, false]}
neighbor: {skin: 1.0e-4}
output: {every: 2000, energy: true, contacts: false, trajectory: false}
