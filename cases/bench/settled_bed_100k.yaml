# Benchmark scene (harness bench; cases/bench/README.md): not run by the verification suite.
# Particles: 5 x 2 copies of the periodic settled_bed_10k bed side by side, made at bench time into
# the output folder (harness/bench/scenes.py; python3 -m harness.bench.scenes make settled_bed_100k).
name: settled_bed_100k
description: 100,000 spheres (R = 1 mm) settled on a bottom wall, 5 x 2 tiles of the 10k bed, periodic in x and y, Hertz
time: {dt: 1.0e-6, steps: 2000}
gravity: [0, 0, -9.81]
materials:
  bead: {youngs_modulus: 5.0e7, poisson_ratio: 0.25, density: 2500}
contact:
  normal: hertz
  tangential: proposed
  restitution: 0.9
  friction: 0.3
particles_file: settled_bed_100k.csv
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: bead}
domain: {lo: [0, 0, 0], hi: [0.22, 0.088, 0.1], periodic: [true, true, false]}
neighbor: {skin: 1.0e-4}
output: {every: 2000, energy: true, contacts: false, trajectory: false}
