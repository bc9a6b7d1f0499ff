"""The benchmark scenes (cases/bench, README.md there) and how each one's particles are made.

settled_bed_1k    cases/bench/settled_bed_1k.csv, committed: made once by `settle-1k` below (a seeded
                  jittered lattice of 1,000 spheres in a 14 x 14 mm periodic box, settled by the native
                  engine with e = 0.3 for 50,000 steps of 5e-6 s, as the 10k packing was prepared)
settled_bed_10k   cases/bench/settled_bed_10k.csv, committed: converted from
                  /work/shared/reference-notes/settled-bed-10k.data.gz (beds.py `convert`)
settled_bed_30k   3 x 1 copies of the 10k bed (beds.tile), made at bench time into the output folder
settled_bed_100k  5 x 2 copies of the 10k bed, likewise
collapse_10k      a seeded jittered lattice of 20 x 20 x 25 spheres moving down at 0.5 m/s (plus a seeded
                  random velocity of up to 0.1 m/s per component) onto the bottom wall, made at bench time

A made scene is its case file from cases/bench copied into OUT/scenes/NAME/ with the particles CSV it
names written beside it; the same command makes the same file (`python3 -m harness.bench.scenes make
NAME --out DIR` does it alone).
"""
import argparse
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, Optional

import numpy as np
import yaml

from harness.core import paths
from harness.core.errors import HarnessError

from . import beds

BENCH_CASES = paths.CASES / "bench"
BED_10K = BENCH_CASES / "settled_bed_10k.csv"
BOX_10K = (0.044, 0.044)

COLLAPSE_SEED = 20240610
SETTLE_1K_SEED = 20240611


@dataclass
class Scene:
    name: str
    case_file: Path                                  # the case in cases/bench
    make: Optional[Callable[[Path], None]] = None    # writes the particles CSV to the given path; None: committed


def _tiled(nx: int, ny: int) -> Callable[[Path], None]:
    def make(dest: Path):
        bed = beds.tile(beds.read_particles_csv(BED_10K), BOX_10K, nx, ny)
        box = (nx * BOX_10K[0], ny * BOX_10K[1], 0.1)
        beds.write_particles_csv(beds.wrap(bed, (0.0, 0.0, 0.0), box), dest)  # round-off at the faces
    return make


def collapse_bed() -> beds.Bed:
    """20 x 20 columns 2.1 mm apart (box 42 x 42 mm), 25 layers 2.2 mm apart from z = 1.1 mm, jitter up to
    0.04 mm (x, y) and 0.08 mm (z), velocity (0, 0, -0.5) m/s plus up to 0.1 m/s per component."""
    bed = beds.jittered_lattice(counts=(20, 20, 25), spacing=(2.1e-3, 2.1e-3, 2.2e-3),
                                origin=(1.05e-3, 1.05e-3, 1.1e-3), jitter=(0.04e-3, 0.04e-3, 0.08e-3),
                                n=10000, radius=1.0e-3, seed=COLLAPSE_SEED, speed=0.1)
    bed.v[:, 2] -= 0.5
    return bed


def _collapse(dest: Path):
    beds.write_particles_csv(collapse_bed(), dest)


SCENES: Dict[str, Scene] = {s.name: s for s in [
    Scene("settled_bed_1k", BENCH_CASES / "settled_bed_1k.yaml"),
    Scene("settled_bed_10k", BENCH_CASES / "settled_bed_10k.yaml"),
    Scene("settled_bed_30k", BENCH_CASES / "settled_bed_30k.yaml", _tiled(3, 1)),
    Scene("settled_bed_100k", BENCH_CASES / "settled_bed_100k.yaml", _tiled(5, 2)),
    Scene("collapse_10k", BENCH_CASES / "collapse_10k.yaml", _collapse),
]}
DEFAULT_SCENES = list(SCENES)


def particles_file_of(case_file: Path) -> str:
    doc = yaml.safe_load(Path(case_file).read_text())
    name = doc.get("particles_file")
    if not name:
        raise HarnessError(f"{case_file}: a benchmark scene gives its particles as particles_file")
    return name


def prepare(name: str, out: Path) -> Path:
    """The case file to run for scene `name`: the committed one, or a copy in OUT/scenes/NAME with its
    particles made beside it."""
    if name not in SCENES:
        raise HarnessError(f"unknown scene '{name}' (known: {', '.join(SCENES)})")
    scene = SCENES[name]
    if scene.make is None:
        return scene.case_file
    folder = Path(out) / "scenes" / name
    folder.mkdir(parents=True, exist_ok=True)
    case = folder / scene.case_file.name
    shutil.copy(scene.case_file, case)
    scene.make(folder / particles_file_of(scene.case_file))
    return case


# ---- the 1k bed, made once and committed -------------------------------------------------------------

SETTLE_1K_CASE = """\
name: settle_bed_1k
description: settling of the 1k benchmark bed (harness/bench/scenes.py settle-1k)
time: {{dt: 5.0e-6, steps: {steps}}}
gravity: [0, 0, -9.81]
materials:
  bead: {{youngs_modulus: 5.0e7, poisson_ratio: 0.25, density: 2500}}
contact: {{normal: hertz, tangential: liggghts_history, restitution: 0.3, friction: 0.3}}
particles_file: lattice.csv
walls:
  - {{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: bead}}
domain: {{lo: [0, 0, 0], hi: [0.014, 0.014, 0.1], periodic: [true, true, false]}}
neighbor: {{skin: 1.0e-4}}
output: {{every: {steps}, energy: false, contacts: false}}
"""


def settle_lattice_1k() -> beds.Bed:
    """6 x 6 columns 2.333 mm apart (box 14 x 14 mm), 28 layers 2.4 mm apart from z = 1.15 mm (the first
    1,000 sites), jitter up to 0.1 mm per axis, at rest."""
    s = 0.014 / 6.0
    return beds.jittered_lattice(counts=(6, 6, 28), spacing=(s, s, 2.4e-3), origin=(0.5 * s, 0.5 * s, 1.15e-3),
                                 jitter=(0.1e-3, 0.1e-3, 0.1e-3), n=1000, radius=1.0e-3, seed=SETTLE_1K_SEED)


def settle_1k(dest: Path, steps: int = 50000) -> None:
    """Settles the 1k lattice with the native engine (trajectory at steps 0 and N) and writes the final
    state (positions folded into the box, velocities, spins) as a particles CSV."""
    import pandas as pd

    with tempfile.TemporaryDirectory(prefix="demv_settle_") as tmp:
        tmp = Path(tmp)
        beds.write_particles_csv(settle_lattice_1k(), tmp / "lattice.csv")
        (tmp / "settle.yaml").write_text(SETTLE_1K_CASE.format(steps=steps))
        proc = subprocess.run([str(paths.DEMV), "run", str(tmp / "settle.yaml"), "--out", str(tmp / "run")],
                              capture_output=True, text=True)
        if proc.returncode != 0:
            raise HarnessError(f"demv run (settling the 1k bed) failed: {proc.stderr.strip()}")
        t = pd.read_csv(tmp / "run" / "trajectory.csv", float_precision="round_trip")
        last = t[t.step == t.step.max()].sort_values("id")
        bed = beds.Bed(ids=last.id.to_numpy(np.int64), radius=np.full(len(last), 1.0e-3),
                       x=last[["x", "y", "z"]].to_numpy(), v=last[["vx", "vy", "vz"]].to_numpy(),
                       w=last[["wx", "wy", "wz"]].to_numpy())
        bed = beds.wrap(bed, (0.0, 0.0, 0.0), (0.014, 0.014, 0.1))
        beds.write_particles_csv(bed, dest)
        ke = 0.5 * (4.0 / 3.0 * np.pi * 1e-9 * 2500) * float((bed.v ** 2).sum())
        print(f"{dest}: {len(bed)} particles after {steps} steps, top z {bed.x[:, 2].max():.6g} m, "
              f"kinetic energy {ke:.3g} J")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python3 -m harness.bench.scenes", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    m = sub.add_parser("make", help="make a scene's case and particles into DIR/scenes/NAME")
    m.add_argument("name", choices=list(SCENES))
    m.add_argument("--out", type=Path, default=paths.REPO / "runs" / "bench")
    s = sub.add_parser("settle-1k", help="remake cases/bench/settled_bed_1k.csv with the native engine")
    s.add_argument("--dest", type=Path, default=BENCH_CASES / "settled_bed_1k.csv")
    s.add_argument("--steps", type=int, default=50000)
    args = p.parse_args(argv)
    if args.what == "make":
        print(prepare(args.name, args.out))
    else:
        settle_1k(args.dest, args.steps)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
