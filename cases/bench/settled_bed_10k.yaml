# Benchmark scene (harness bench; cases/bench/README.md): not run by the verification suite.
# Particles: settled_bed_10k.csv, converted from /work/shared/reference-notes/settled-bed-10k.data.gz
# (python3 -m harness.bench.beds convert): a jittered simple-cubic lattice of 10,000 spheres settled
# under gravity with e = 0.3 for 50,000 steps of 5e-6 s.
name: settled_bed_10k
description: 10,000 spheres (R = 1 mm) settled on a bottom wall, periodic in x and y, Hertz
time: {dt: 1.0e-6, steps: 2000}
gravity: [0, 0, -9.81]
materials:
  bead: {youngs_modulus: 5.0e7, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles_file: settled_bed_10k.csv
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: bead}
domain: {lo: [0, 0, 0], hi: [0.044, 0.044, 0.1], periodic: [true, true, false]}
neighbor: {skin: 1.0e-4}
output: {every: 2000, energy: true, contacts: false, trajectory: false}
