"""Aligning two runs in time before they are diffed.

Runs with the same time step and output interval share their steps and are
joined on them exactly. Where the steps differ (another dt, another output
interval), the second run is interpolated linearly onto the first one's times
inside their common span, and the result says so (`interpolated`).
"""
from dataclasses import dataclass

import numpy as np
import pandas as pd

from harness.core.runs import Run

PARTICLE_QUANTITIES = ["x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz", "tx", "ty", "tz"]


@dataclass
class Aligned:
    times: np.ndarray
    steps: np.ndarray  # the first run's step at each of `times`
    a: dict          # particle id -> DataFrame of PARTICLE_QUANTITIES on `times`
    b: dict
    interpolated: bool
    energy_a: pd.DataFrame
    energy_b: pd.DataFrame


def _same_grid(ta, tb):
    return len(ta) == len(tb) and np.allclose(ta, tb, rtol=0.0, atol=1e-9 * max(abs(ta[-1]), 1e-300))


def _on(times, src_t, df, cols):
    return pd.DataFrame({c: np.interp(times, src_t, df[c].values) for c in cols})


def align(a: Run, b: Run) -> Aligned:
    ids = sorted(set(a.particle_ids) & set(b.particle_ids))
    pa0, pb0 = a.particle(ids[0]), b.particle(ids[0])
    ta, tb = pa0.time.values, pb0.time.values
    same = _same_grid(ta, tb)
    if same:
        times, steps = ta, pa0.step.values
    else:
        lo, hi = max(ta[0], tb[0]), min(ta[-1], tb[-1])
        inside = (ta >= lo) & (ta <= hi)
        times, steps = ta[inside], pa0.step.values[inside]
    out_a, out_b = {}, {}
    for pid in ids:
        pa, pb = a.particle(pid), b.particle(pid)
        if same:
            out_a[pid] = pa[PARTICLE_QUANTITIES].reset_index(drop=True)
            out_b[pid] = pb[PARTICLE_QUANTITIES].reset_index(drop=True)
        else:
            out_a[pid] = _on(times, pa.time.values, pa, PARTICLE_QUANTITIES)
            out_b[pid] = _on(times, pb.time.values, pb, PARTICLE_QUANTITIES)
    ea, eb = a.energy, b.energy
    if len(ea) and len(eb):
        cols = [c for c in ea.columns if c not in ("step", "time")]
        ea = _on(times, ea.time.values, ea, cols)
        eb = _on(times, eb.time.values, eb, cols)
    return Aligned(times=times, steps=steps, a=out_a, b=out_b, interpolated=not same, energy_a=ea, energy_b=eb)
