"""Differences between two runs of one case, with the one comparator (comparator.py).

Every quantity is judged by relative_error(a, b, scale, floor) = |a - b| / max(scale, floor),
the scale being the largest magnitude the quantity takes in either run:

  x       positions, as displacements from the first run's start: against the largest
          displacement; floor NEGLIGIBLE times the smallest radius
  v       velocity components: against the largest component
  w       angular velocity components: against the largest component; floor NEGLIGIBLE
          times the largest velocity component over the smallest radius (a spin that
          vanishes in both runs but for round-off is judged against the speeds)
  fn, ft  the contact forces of the contacts both runs list at a step (contacts.csv):
          fn against the largest |fn|, ft components against the largest component, with
          the floor NEGLIGIBLE times the fn scale (a tangential force that vanishes but for
          round-off is judged against the normal force)
  energy  every column of energy.csv (terms, total, residual): |a - b| / |E0|, E0 the
          first run's first total
  contact steps: every contact (i, j) listed at the same steps in both contacts.csv
  observables (observables.py): each relative to itself

Runs on the same steps are joined on them; otherwise the second run is interpolated
onto the first one's times (align.py, `interpolated`). `diff_runs` serves
`harness compare` and the report (every run against its replica and against the
proposed model) and, through `replica_verdicts`, the replica gate of `harness
replicas` and `harness verify` (native replica against the reference code: x, v, w,
energy, force and the contact steps).
"""
import numpy as np

from harness.analysis.align import align
from harness.analysis.comparator import DEFAULT_FLOOR, relative_error
from harness.analysis.observables import impact_observables
from harness.core.runs import ENERGY_TERMS, Run

GROUPS = {"x": ["x", "y", "z"], "v": ["vx", "vy", "vz"], "w": ["wx", "wy", "wz"]}
ENERGY_COLUMNS = ENERGY_TERMS + ["total", "residual"]
#: a quantity is judged at least against this fraction of its natural scale (module docstring): where it
#: vanishes in both runs but for round-off (~1e-15 of that scale, e.g. the tangential force the replay of
#: a head-on impact leaves), the error stays near 1e-11, below any replica tolerance; where it is real
#: (in cases/: spin R w above 6e-2 of the speeds, tangential force above 1.4e-2 of the normal one), its
#: own scale is far above the floor
NEGLIGIBLE = 1e-4
#: what the replica gate judges against the case's tolerance: max_rel_<name>
REPLICA_QUANTITIES = ("x", "v", "w", "energy", "force")


def _worst(err, steps):
    """(max, step, row index) of an error array whose rows are the steps; (0, None, None) when empty."""
    err = np.asarray(err, dtype=float)
    if not err.size:
        return 0.0, None, None
    flat = err.reshape(len(err), -1)
    k = int(np.argmax(np.max(flat, axis=1)))
    return float(np.max(flat[k])), int(steps[k]), k


def _group_errors(al, cols, floor, displacement=False):
    """(max, final, step and particle of the max) of the relative error of a vector quantity over all
    particles, against the largest magnitude it takes in either run."""
    def values(df, pid):
        v = df[cols].values
        return v - al.a[pid][cols].values[0] if displacement else v

    scale = 0.0
    for pid in al.a:
        for df in (al.a[pid], al.b[pid]):
            scale = max(scale, float(np.max(np.abs(values(df, pid)))) if len(df) else 0.0)
    worst, final, at = 0.0, 0.0, (None, None)
    for pid in al.a:
        err = relative_error(values(al.a[pid], pid), values(al.b[pid], pid), scale=scale, floor=floor)
        m, step, _ = _worst(err, al.steps)
        if step is not None and (at[0] is None or m > worst):
            worst, at = m, (step, f"particle {pid}")
        final = max(final, float(np.max(err[-1])) if err.size else 0.0)
    return worst, final, at, scale


def _smallest_radius(run: Run):
    return min(float(p["radius"]) for p in run.summary["case"]["particles"])


def _contact_force_errors(a: Run, b: Run):
    """fn and ft errors of the contacts both runs list at a step; None when they have none in common."""
    ca, cb = a.contacts, b.contacts
    if not len(ca) or not len(cb):
        return None
    m = ca.merge(cb, on=["step", "i", "j"], suffixes=("_a", "_b"))
    if not len(m):
        return None
    fn_scale = float(max(np.max(np.abs(ca.fn)), np.max(np.abs(cb.fn))))
    ft_cols = ["ftx", "fty", "ftz"]
    ft_scale = float(max(np.max(np.abs(ca[ft_cols].values)), np.max(np.abs(cb[ft_cols].values))))
    steps = m.step.values
    errs = {"fn": relative_error(m.fn_a.values, m.fn_b.values, scale=fn_scale, floor=DEFAULT_FLOOR),
            "ft": relative_error(m[[f"{c}_a" for c in ft_cols]].values, m[[f"{c}_b" for c in ft_cols]].values,
                                 scale=ft_scale, floor=max(NEGLIGIBLE * fn_scale, DEFAULT_FLOOR))}
    out = {"matched_rows": int(len(m)), "rows_a": int(len(ca)), "rows_b": int(len(cb)), "force": 0.0}
    for q, err in errs.items():
        worst, step, k = _worst(err, steps)
        out[q] = worst
        if step is not None and (out.get("force_step") is None or worst > out["force"]):
            out.update(force=worst, force_step=step, force_where=f"{int(m.i.values[k])}-{int(m.j.values[k])} {q}")
    return out


def _energy_errors(al):
    """Per energy.csv column: max |a - b| / |E0|; and the largest with its step and column."""
    ea, eb = al.energy_a, al.energy_b
    if not len(ea) or not len(eb):
        return None
    e0 = abs(float(ea.total.iloc[0]))
    out = {"energy": 0.0, "energy_step": None, "energy_where": None}
    for col in ENERGY_COLUMNS:
        worst, step, _ = _worst(relative_error(ea[col].values, eb[col].values, scale=e0, floor=DEFAULT_FLOOR),
                                al.steps)
        out[col] = worst
        if step is not None and (out["energy_step"] is None or worst > out["energy"]):
            out.update(energy=worst, energy_step=step, energy_where=col)
    return out


def contact_steps(contacts):
    """The steps at which each contact (i, j) of a contacts.csv table is listed."""
    return {(int(i), int(j)): frozenset(g["step"].astype(int)) for (i, j), g in contacts.groupby(["i", "j"])}


def step_ranges(steps, stride=1):
    """Sorted steps as "a-b,c-d" runs of consecutive outputs ("none" when empty)."""
    s = sorted(steps)
    if not s:
        return "none"
    out, a, b = [], s[0], s[0]
    for q in s[1:]:
        if q == b + stride:
            b = q
        else:
            out.append(f"{a}-{b}")
            a = b = q
    out.append(f"{a}-{b}")
    return ",".join(out)


def diff_runs(a: Run, b: Run):
    al = align(a, b)
    d = {"a": a.label, "b": b.label, "interpolated": al.interpolated, "steps": int(len(al.times))}
    r_min = _smallest_radius(a)
    floors = {"x": NEGLIGIBLE * r_min, "v": DEFAULT_FLOOR}
    for name, cols in GROUPS.items():
        if name == "w":
            floors["w"] = max(NEGLIGIBLE * d["scale_v"] / r_min, DEFAULT_FLOOR)
        d[f"max_rel_{name}"], d[f"final_rel_{name}"], (d[f"{name}_step"], d[f"{name}_where"]), d[f"scale_{name}"] = \
            _group_errors(al, cols, floors[name], displacement=name == "x")
    f = _contact_force_errors(a, b)
    if f:
        d["max_rel_fn"], d["max_rel_ft"] = f["fn"], f["ft"]
        d["max_rel_force"], d["force_step"], d["force_where"] = f["force"], f.get("force_step"), f.get("force_where")
    sa, sb = contact_steps(a.contacts), contact_steps(b.contacts)
    d["contact_steps_equal"] = sa == sb
    stride = int(np.min(np.diff(al.steps))) if len(al.steps) > 1 else 1
    d["contacts"] = {f"{k[0]}-{k[1]}": (step_ranges(sa.get(k, ()), stride), step_ranges(sb.get(k, ()), stride))
                     for k in sorted(set(sa) | set(sb))}
    e = _energy_errors(al)
    if e:
        for col in ENERGY_COLUMNS:
            d[f"max_rel_{col}"] = e[col]
        d["max_rel_energy"], d["energy_step"], d["energy_where"] = e["energy"], e["energy_step"], e["energy_where"]
    oa, ob = impact_observables(a), impact_observables(b)
    for k in sorted(set(oa) & set(ob)):
        d[f"obs_{k}"] = float(relative_error(oa[k], ob[k], floor=DEFAULT_FLOOR))
    return d


def replica_verdicts(d, tolerance):
    """The replica gate on a diff (native replica, reference code): [(quantity, value, passed)] for
    max_rel_err_<q> of every REPLICA_QUANTITIES the runs have (energy: with a ledger; force: with
    contacts) against `tolerance`, and contact_steps_equal."""
    out = [(f"max_rel_err_{q}", d[f"max_rel_{q}"], d[f"max_rel_{q}"] <= tolerance)
           for q in REPLICA_QUANTITIES if d.get(f"max_rel_{q}") is not None]
    out.append(("contact_steps_equal", float(d["contact_steps_equal"]), bool(d["contact_steps_equal"])))
    return out
