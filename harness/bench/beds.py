"""Particle sets of the benchmark scenes, as the particles CSV of a case (cases/README.md `particles_file`).

* `read_lammps_data`: a LAMMPS data file (`Atoms # sphere`: id type diameter density x y z
  [ix iy iz], then `Velocities`: id vx vy vz wx wy wz), plain or gzipped;
* `tile`: copies of a bed that is periodic in x and y, side by side (nx by ny boxes): the copy
  (a, b) is the bed shifted by (a Lx, b Ly), so the tiled bed is periodic in the larger box and
  every contact across a face of the small box is a contact across the same face in the large one;
* `jittered_lattice`: a simple-cubic lattice with a seeded uniform jitter (numpy's PCG64), for
  the collapse and for the small bed's settling;
* `write_particles_csv` / `read_particles_csv`: the case format, numbers as the shortest text that
  reads back to the same double;
* `pair_overlaps`: the overlaps of the touching pairs of a bed of one radius (periodic images), for the
  typical overlap that reference/bench_inputs.py maps LAMMPS gran/hertz/history's damping at.

    /usr/bin/python3 -m harness.bench.beds convert SRC.data[.gz] DEST.csv [--material NAME]

converts a data file, folding the positions into the box along x and y (periodic) (the committed cases/bench/settled_bed_10k.csv came from
/work/shared/reference-notes/settled-bed-10k.data.gz this way).
"""
import argparse
import gzip
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional, Tuple

import numpy as np

CSV_COLUMNS = ["id", "material", "radius", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"]


@dataclass
class Bed:
    """Particles as columns; every array has one row per particle."""
    ids: np.ndarray          # (n,) int64
    radius: np.ndarray       # (n,)
    x: np.ndarray            # (n, 3)
    v: np.ndarray            # (n, 3)
    w: np.ndarray            # (n, 3)
    material: str = "bead"
    density: Optional[np.ndarray] = None  # (n,), when the source gives it
    box_lo: Optional[Tuple[float, float, float]] = None
    box_hi: Optional[Tuple[float, float, float]] = None

    def __len__(self):
        return len(self.ids)


class BedError(Exception):
    """A particle file that cannot be read, with the file and line."""


def _open_text(path: Path):
    path = Path(path)
    if path.suffix == ".gz":
        return gzip.open(path, "rt")
    return open(path, "r")


def read_lammps_data(path) -> Bed:
    """The atoms of a LAMMPS data file with atom style sphere (or LIGGGHTS granular)."""
    path = Path(path)
    with _open_text(path) as fh:
        lines = fh.read().splitlines()
    lo = [0.0, 0.0, 0.0]
    hi = [0.0, 0.0, 0.0]
    natoms = None
    section = None
    atoms, vels = {}, {}
    for k, raw in enumerate(lines[1:], start=2):  # the first line is a title
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        words = line.split()
        head = raw.strip()
        if head.startswith("Atoms") or head.startswith("Velocities"):
            section = "atoms" if head.startswith("Atoms") else "velocities"
            if section == "atoms" and "#" in raw and "sphere" not in raw.split("#", 1)[1]:
                raise BedError(f"{path}:{k}: atom style '{raw.split('#', 1)[1].strip()}', expected sphere")
            continue
        if words[0][0].isalpha():  # another section: not read
            section = "other"
            continue
        if section is None:
            if len(words) == 2 and words[1] == "atoms":
                natoms = int(words[0])
            for axis, name in enumerate("xyz"):
                if len(words) == 4 and words[2] == f"{name}lo" and words[3] == f"{name}hi":
                    lo[axis], hi[axis] = float(words[0]), float(words[1])
            continue
        try:
            if section == "atoms":
                if len(words) not in (7, 10):
                    raise BedError(f"{path}:{k}: {len(words)} fields, expected id type diameter density x y z "
                                   "[ix iy iz]")
                image = [int(w) for w in words[7:10]] if len(words) == 10 else [0, 0, 0]
                atoms[int(words[0])] = ([float(w) for w in words[2:7]], image)
            elif section == "velocities":
                if len(words) != 7:
                    raise BedError(f"{path}:{k}: {len(words)} fields, expected id vx vy vz wx wy wz")
                vels[int(words[0])] = [float(w) for w in words[1:7]]
        except ValueError as e:
            raise BedError(f"{path}:{k}: {e}") from None
    if natoms is not None and len(atoms) != natoms:
        raise BedError(f"{path}: the header says {natoms} atoms, the Atoms section has {len(atoms)}")
    if not atoms:
        raise BedError(f"{path}: no Atoms section")
    ids = np.array(sorted(atoms), dtype=np.int64)
    values = np.array([atoms[i][0] for i in ids])
    images = np.array([atoms[i][1] for i in ids], dtype=float)
    lengths = np.array(hi) - np.array(lo)
    x = values[:, 2:5] + images * lengths  # unwrapped as the file says (image flags)
    vw = np.array([vels.get(i, [0.0] * 6) for i in ids])
    return Bed(ids=ids, radius=0.5 * values[:, 0], x=x, v=vw[:, 0:3], w=vw[:, 3:6], density=values[:, 1],
               box_lo=tuple(lo), box_hi=tuple(hi))


def _text(v: float) -> str:
    """The shortest text that reads back to the same double."""
    return repr(float(v))


def write_particles_csv(bed: Bed, path):
    """The particles CSV of a case (header id,material,radius,x,y,z,vx,vy,vz,wx,wy,wz)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    out = [",".join(CSV_COLUMNS)]
    for k in range(len(bed)):
        row = [str(int(bed.ids[k])), bed.material, _text(bed.radius[k])]
        row += [_text(c) for c in bed.x[k]] + [_text(c) for c in bed.v[k]] + [_text(c) for c in bed.w[k]]
        out.append(",".join(row))
    tmp = path.with_name("." + path.name + ".partial")
    tmp.write_text("\n".join(out) + "\n")
    tmp.replace(path)


def read_particles_csv(path, material: Optional[str] = None) -> Bed:
    path = Path(path)
    lines = path.read_text().splitlines()
    if not lines:
        raise BedError(f"{path}: empty")
    cols = lines[0].strip().split(",")
    need = ["id", "material", "radius", "x", "y", "z"]
    for c in need:
        if c not in cols:
            raise BedError(f"{path}:1: no column '{c}'")
    idx = {c: cols.index(c) for c in cols}
    ids, radius, x, v, w, mats = [], [], [], [], [], set()
    for k, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        f = line.split(",")
        if len(f) != len(cols):
            raise BedError(f"{path}:{k}: {len(f)} fields, the header has {len(cols)}")
        try:
            ids.append(int(f[idx["id"]]))
            radius.append(float(f[idx["radius"]]))
            x.append([float(f[idx[c]]) for c in ("x", "y", "z")])
            v.append([float(f[idx[c]]) if c in idx else 0.0 for c in ("vx", "vy", "vz")])
            w.append([float(f[idx[c]]) if c in idx else 0.0 for c in ("wx", "wy", "wz")])
        except ValueError as e:
            raise BedError(f"{path}:{k}: {e}") from None
        mats.add(f[idx["material"]])
    if len(mats) > 1:
        raise BedError(f"{path}: several materials {sorted(mats)}; the benchmark beds have one")
    return Bed(ids=np.array(ids, dtype=np.int64), radius=np.array(radius), x=np.array(x).reshape(-1, 3),
               v=np.array(v).reshape(-1, 3), w=np.array(w).reshape(-1, 3),
               material=material or (mats.pop() if mats else "bead"))


def wrap(bed: Bed, lo, lengths, axes=(0, 1)) -> Bed:
    """Positions folded into [lo, lo + L) along the periodic axes."""
    x = bed.x.copy()
    for a in axes:
        x[:, a] = lo[a] + np.mod(x[:, a] - lo[a], lengths[a])
        x[x[:, a] >= lo[a] + lengths[a], a] = lo[a]  # mod of a tiny negative number can round up to L
    return Bed(bed.ids.copy(), bed.radius.copy(), x, bed.v.copy(), bed.w.copy(), bed.material, bed.density,
               bed.box_lo, bed.box_hi)


def tile(bed: Bed, lengths: Tuple[float, float], nx: int, ny: int) -> Bed:
    """nx by ny copies of a bed periodic in x and y with box lengths (Lx, Ly): copy (a, b) is shifted by
    (a Lx, b Ly); ids are id + (a + nx b) * max(id), so copy (0, 0) keeps the original ids."""
    if nx < 1 or ny < 1:
        raise ValueError("tile: nx and ny must be at least 1")
    span = int(bed.ids.max())
    parts_x, parts_id = [], []
    for b in range(ny):
        for a in range(nx):
            shift = np.array([a * lengths[0], b * lengths[1], 0.0])
            parts_x.append(bed.x + shift)
            parts_id.append(bed.ids + (a + nx * b) * span)
    copies = nx * ny
    lo = bed.box_lo
    hi = None
    if lo is not None and bed.box_hi is not None:
        hi = (lo[0] + nx * lengths[0], lo[1] + ny * lengths[1], bed.box_hi[2])
    return Bed(ids=np.concatenate(parts_id), radius=np.tile(bed.radius, copies), x=np.concatenate(parts_x),
               v=np.tile(bed.v, (copies, 1)), w=np.tile(bed.w, (copies, 1)), material=bed.material,
               density=None if bed.density is None else np.tile(bed.density, copies), box_lo=lo, box_hi=hi)


def jittered_lattice(counts: Tuple[int, int, int], spacing: Tuple[float, float, float],
                     origin: Tuple[float, float, float], jitter: Tuple[float, float, float], n: int,
                     radius: float, seed: int, speed: float = 0.0, material: str = "bead") -> Bed:
    """The first n sites of a simple-cubic lattice (x fastest, then y, then z) of counts[0] x counts[1]
    columns and up to counts[2] layers, each site moved by a uniform jitter in [-j, j] per axis, and, with
    speed > 0, a uniform random velocity in [-speed, speed] per component; seeded (numpy PCG64)."""
    nx, ny, nz = counts
    if n > nx * ny * nz:
        raise ValueError(f"jittered_lattice: {n} sites asked for, the lattice has {nx * ny * nz}")
    for k in range(3):
        if spacing[k] - 2.0 * jitter[k] < 2.0 * radius:
            raise ValueError(f"jittered_lattice: spacing {spacing[k]} along {'xyz'[k]} leaves two jittered "
                             f"spheres of radius {radius} overlapping")
    rng = np.random.Generator(np.random.PCG64(seed))
    k = np.arange(n)
    site = np.stack([k % nx, (k // nx) % ny, k // (nx * ny)], axis=1).astype(float)
    x = np.array(origin) + site * np.array(spacing)
    x += rng.uniform(-1.0, 1.0, size=(n, 3)) * np.array(jitter)
    v = rng.uniform(-speed, speed, size=(n, 3)) if speed > 0.0 else np.zeros((n, 3))
    return Bed(ids=k.astype(np.int64) + 1, radius=np.full(n, radius), x=x, v=v, w=np.zeros((n, 3)),
               material=material)


def min_image_max_distance(a: np.ndarray, b: np.ndarray, lengths, periodic) -> float:
    """The largest |a_k - b_k| over rows, the nearest image along the periodic axes."""
    d = np.asarray(a, float) - np.asarray(b, float)
    for axis in range(3):
        if periodic[axis]:
            d[:, axis] -= lengths[axis] * np.round(d[:, axis] / lengths[axis])
    return float(np.sqrt((d * d).sum(axis=1)).max()) if len(d) else float("nan")


def pair_overlaps(x: np.ndarray, radius: float, lengths, periodic) -> np.ndarray:
    """The overlaps 2R - |x_i - x_j| of every touching pair (each pair once) of spheres of one radius,
    the nearest image along the periodic axes (`lengths`: the box; only its periodic axes are read).
    Cells of at least 2R per axis, the 27 around each sphere's; the pairs are deduplicated, so a box of
    fewer than three cells along a periodic axis is counted right too."""
    x = np.asarray(x, float)
    n = len(x)
    cut = 2.0 * float(radius)
    if n < 2:
        return np.zeros(0)
    cells = np.empty((n, 3), np.int64)
    ncell = []
    for a in range(3):
        if periodic[a]:
            m = max(1, int(lengths[a] // cut))
            cells[:, a] = np.floor(np.mod(x[:, a], lengths[a]) / (lengths[a] / m)).astype(np.int64) % m
        else:
            lo = x[:, a].min()
            m = int((x[:, a].max() - lo) // cut) + 1
            cells[:, a] = np.minimum(((x[:, a] - lo) // cut).astype(np.int64), m - 1)
        ncell.append(m)

    def key(c):
        return (c[:, 2] * ncell[1] + c[:, 1]) * ncell[0] + c[:, 0]

    order = np.argsort(key(cells), kind="stable")
    sorted_keys = key(cells)[order]
    every = np.arange(ncell[0] * ncell[1] * ncell[2])
    start = np.searchsorted(sorted_keys, every)
    count = np.searchsorted(sorted_keys, every, side="right") - start
    found = []
    for shift in np.array(np.meshgrid((-1, 0, 1), (-1, 0, 1), (-1, 0, 1))).T.reshape(-1, 3):
        nb = cells + shift
        ok = np.ones(n, bool)
        for a in range(3):
            if periodic[a]:
                nb[:, a] %= ncell[a]
            else:
                ok &= (nb[:, a] >= 0) & (nb[:, a] < ncell[a])
        i = np.nonzero(ok)[0]
        c = key(nb[i])
        cnt = count[c]
        i_rep = np.repeat(i, cnt)
        within = np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
        j = order[np.repeat(start[c], cnt) + within]
        keep = i_rep < j
        found.append(i_rep[keep] * n + j[keep])
    pairs = np.unique(np.concatenate(found))
    i, j = pairs // n, pairs % n
    d = x[j] - x[i]
    for a in range(3):
        if periodic[a]:
            d[:, a] -= lengths[a] * np.round(d[:, a] / lengths[a])
    r = np.sqrt((d * d).sum(axis=1))
    return cut - r[r < cut]


def main(argv: Optional[List[str]] = None) -> int:
    p = argparse.ArgumentParser(prog="python3 -m harness.bench.beds", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    c = sub.add_parser("convert", help="a LAMMPS data file (atom style sphere) to a particles CSV")
    c.add_argument("source", type=Path)
    c.add_argument("dest", type=Path)
    c.add_argument("--material", default="bead")
    args = p.parse_args(argv)
    bed = read_lammps_data(args.source)
    bed.material = args.material
    lo, hi = np.array(bed.box_lo), np.array(bed.box_hi)
    bed = wrap(bed, lo, hi - lo, axes=(0, 1))  # between two re-neighbourings an atom may sit past a face
    write_particles_csv(bed, args.dest)
    print(f"{args.dest}: {len(bed)} particles, box {bed.box_lo} .. {bed.box_hi}, radius "
          f"{bed.radius.min()!r} .. {bed.radius.max()!r}, density {sorted(set(bed.density.tolist()))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
