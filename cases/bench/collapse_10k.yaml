# Benchmark scene (harness bench; cases/bench/README.md): not run by the verification suite.
# Particles: a seeded jittered simple-cubic lattice of 20 x 20 x 25 spheres, moving down at 0.5 m/s
# plus a seeded random velocity of up to 0.1 m/s per component, made at bench time into the output
# folder (harness/bench/scenes.py collapse_bed; python3 -m harness.bench.scenes make collapse_10k).
name: collapse_10k
description: a lattice of 10,000 spheres (R = 1 mm) collapsing under gravity onto a bottom wall, periodic in x and y, Hertz
time: {dt: 1.0e-6, steps: 10000}
gravity: [0, 0, -9.81]
materials:
  bead: {youngs_modulus: 5.0e7, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles_file: collapse_10k.csv
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: bead}
domain: {lo: [0, 0, 0], hi: [0.042, 0.042, 0.1], periodic: [true, true, false]}
neighbor: {skin: 1.0e-4}
output: {every: 10000, energy: true, contacts: false, trajectory: false}
