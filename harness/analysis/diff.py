"""Differences between two runs of one case, with the one comparator.

Per pair: the max and final relative difference of positions, velocities,
angular velocities and contact forces (each judged against the largest
magnitude the quantity takes over the run), of each energy term (against E0),
of the contact duration and start/end, and of the post-collision observables.
"""
import numpy as np

from harness.analysis.align import align
from harness.analysis.comparator import relative_error, series_error
from harness.analysis.observables import impact_observables
from harness.core.runs import ENERGY_TERMS, Run

GROUPS = {"x": ["x", "y", "z"], "v": ["vx", "vy", "vz"], "w": ["wx", "wy", "wz"]}


def _group_errors(al, cols, displacement=False):
    """max and final relative error of a vector quantity over all particles,
    against the largest magnitude the quantity takes in either run (positions:
    the largest displacement from the start, as the replica checks judge them)."""
    def values(df, pid):
        v = df[cols].values
        return v - al.a[pid][cols].values[0] if displacement else v

    scale = 0.0
    for pid in al.a:
        for df in (al.a[pid], al.b[pid]):
            scale = max(scale, float(np.max(np.abs(values(df, pid)))))
    worst = final = 0.0
    for pid in al.a:
        err = relative_error(values(al.a[pid], pid), values(al.b[pid], pid), scale=scale, floor=1e-300)
        worst = max(worst, float(np.max(err)) if err.size else 0.0)
        final = max(final, float(np.max(err[-1])) if err.size else 0.0)
    return worst, final


def _contact_force_errors(a: Run, b: Run):
    ca, cb = a.contacts, b.contacts
    if not len(ca) or not len(cb):
        return None
    m = ca.merge(cb, on=["step", "i", "j"], suffixes=("_a", "_b"))
    if not len(m):
        return None
    out = {}
    fn_scale = float(max(np.max(np.abs(ca.fn)), np.max(np.abs(cb.fn))))
    out["fn"] = float(np.max(relative_error(m.fn_a, m.fn_b, scale=fn_scale)))
    fta = np.stack([m.ftx_a, m.fty_a, m.ftz_a], axis=1)
    ftb = np.stack([m.ftx_b, m.fty_b, m.ftz_b], axis=1)
    ft_scale = float(max(np.max(np.abs(fta)), np.max(np.abs(ftb)), 1e-300))
    out["ft"] = float(np.max(relative_error(fta, ftb, scale=ft_scale)))
    out["matched_rows"] = int(len(m))
    out["rows_a"], out["rows_b"] = int(len(ca)), int(len(cb))
    return out


def contact_steps(contacts):
    """The steps at which each contact (i, j) of a contacts.csv table is listed."""
    return {(int(i), int(j)): frozenset(g["step"].astype(int)) for (i, j), g in contacts.groupby(["i", "j"])}


def diff_runs(a: Run, b: Run):
    al = align(a, b)
    d = {"a": a.label, "b": b.label, "interpolated": al.interpolated}
    for name, cols in GROUPS.items():
        d[f"max_rel_{name}"], d[f"final_rel_{name}"] = _group_errors(al, cols, displacement=name == "x")
    f = _contact_force_errors(a, b)
    if f:
        d["max_rel_fn"], d["max_rel_ft"] = f["fn"], f["ft"]
    sa, sb = contact_steps(a.contacts), contact_steps(b.contacts)
    d["contact_steps_equal"] = sa == sb
    if len(al.energy_a) and len(al.energy_b):
        e0 = abs(float(al.energy_a.total.iloc[0]))
        for t in ENERGY_TERMS + ["residual"]:
            d[f"max_rel_{t}"] = series_error(al.energy_a[t].values / e0, al.energy_b[t].values / e0, floor=1.0)
    oa, ob = impact_observables(a), impact_observables(b)
    for k in sorted(set(oa) & set(ob)):
        d[f"obs_{k}"] = float(relative_error(oa[k], ob[k], floor=1e-300))
    return d
