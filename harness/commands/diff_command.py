"""`harness diff RUN_A RUN_B [--tolerance T] [--csv FILE]`

Compares two run folders with the project's one comparator
(harness/analysis/diff.py, relative error with a floor): the way to compare
your own code's or model's output with a native run or a reference code's.
A run folder holds the native output files (cases/README.md, "Outputs"):
trajectory.csv (required), contacts.csv, energy.csv (optional) and
summary.json (needs at least "dt"). The runs are aligned on their common
steps, interpolating B linearly onto A's times when the steps differ (the
table says so).

Prints, per quantity group (positions, velocities, spins, contact forces,
energy columns over |E0|), the largest and final relative difference with
the step and place of the largest, whether the contacts open and close at
the same steps, and the post-collision observables of each run. With
--tolerance, exits 1 when a largest relative difference exceeds T (exit 0
otherwise), so it can gate a comparison in a script.
"""
import csv
import math
from pathlib import Path

from harness.analysis.diff import diff_runs
from harness.analysis.observables import impact_observables
from harness.core.errors import HarnessError
from harness.core.runs import RunFormatError, load_run

GROUPS = [("x", "positions"), ("v", "velocities"), ("w", "spins"), ("fn", "normal force"),
          ("ft", "tangential force"), ("energy", "energy columns over |E0|")]


def register(sub):
    p = sub.add_parser("diff", help="compare two run folders with the one comparator (your code against ours)",
                       description=__doc__)
    p.add_argument("a", type=Path, help="run folder A (the reference of the relative errors' alignment)")
    p.add_argument("b", type=Path, help="run folder B")
    p.add_argument("--tolerance", type=float, default=None,
                   help="exit 1 when any largest relative difference exceeds this (default: report only)")
    p.add_argument("--csv", type=Path, default=None, help="also write the table as CSV to this file")
    p.set_defaults(func=run)


def _load(path, label):
    try:
        return load_run(path, label)
    except RunFormatError as e:
        raise HarnessError(f"{label} run folder: {e} (the files and columns a run folder needs: "
                           "cases/README.md, \"Outputs\")") from None


def run(args):
    a, b = _load(args.a, str(args.a)), _load(args.b, str(args.b))
    d = diff_runs(a, b)
    rows = []
    for key, name in GROUPS:
        worst = d.get(f"max_rel_{key}")
        if worst is None:
            continue
        final = d.get(f"final_rel_{key}")
        step, where = d.get(f"{key}_step"), d.get(f"{key}_where")
        if key in ("fn", "ft") and str(d.get("force_where") or "").endswith(" " + key):
            step, where = d.get("force_step"), d["force_where"]   # the larger of the two force errors
        rows.append([name, f"{worst:.3e}", "-" if final is None else f"{final:.3e}",
                     "-" if step is None else step, "-" if where is None else where])
    print(f"A: {args.a}\nB: {args.b}\n{d['steps']} common output steps"
          + (" (B interpolated onto A's times)" if d["interpolated"] else ""))
    widths = [max(len(str(r[k])) for r in rows + [["quantity", "largest", "final", "step", "where"]])
              for k in range(5)]
    for r in [["quantity", "largest", "final", "step", "where"]] + rows:
        print("  ".join(str(c).ljust(w) for c, w in zip(r, widths)))
    print(f"contacts open and close at the same steps: {'yes' if d['contact_steps_equal'] else 'no'}")
    for pair, (sa, sb) in d["contacts"].items():
        if sa != sb:
            print(f"  contact {pair}: A {sa}; B {sb}")
    oa, ob = impact_observables(a), impact_observables(b)
    for k in sorted(set(oa) & set(ob)):
        if oa[k] is not None and ob[k] is not None:
            print(f"  {k}: A {oa[k]:.9g}  B {ob[k]:.9g}")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["quantity", "largest_rel", "final_rel", "step", "where"])
            w.writerows(rows)
    if args.tolerance is not None:
        bad = [r[0] for r in rows if not (float(r[1]) <= args.tolerance) or math.isnan(float(r[1]))]
        if bad:
            print(f"exceeds the tolerance {args.tolerance:g}: {', '.join(bad)}")
            return 1
        print(f"every largest relative difference is within {args.tolerance:g}")
    return 0
