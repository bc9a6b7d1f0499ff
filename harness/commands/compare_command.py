"""`harness compare CASE.yaml [--codes native,liggghts,lammps] [--models M,...] --out DIR`

Runs the case through every requested code and model and diffs the runs: each
reference code against its native replica, and every run against the proposed
model. Runs are aligned in time on their common steps; where the steps differ
(another dt or output interval) the second run is interpolated linearly onto
the first one's times, and the table says so (`interpolated`). Per pair: max
and final relative difference of positions, velocities, angular velocities,
contact forces and energy terms, the contact steps, and the post-collision
observables. Writes DIR/CODE__MODEL/ (the runs), DIR/diffs.csv,
DIR/observables.csv, DIR/summary.csv, DIR/checks.csv.
"""
import csv
from pathlib import Path

from harness.execution.case_runs import print_progress
from harness.report.tables import diff_rows, observable_rows, summary_rows
from harness.verification.case import run_case


def register(sub):
    p = sub.add_parser("compare", help="run a case through codes and models and diff them", description=__doc__)
    p.add_argument("case", type=Path, help="the case file")
    p.add_argument("--codes", default="native,liggghts,lammps", help="comma-separated codes (default: all three)")
    p.add_argument("--models", default=None, help="comma-separated tangential models (default: all)")
    p.add_argument("--out", type=Path, required=True, help="output folder: the runs and the diff tables")
    p.set_defaults(func=run)


def _write(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def _print(title, header, rows):
    print(f"\n{title}")
    widths = [max(len(str(h)), *(len(str(r[k])) for r in rows)) if rows else len(str(h))
              for k, h in enumerate(header)]
    print("  ".join(str(h).ljust(w) for h, w in zip(header, widths)))
    for r in rows:
        print("  ".join(str(c).ljust(w) for c, w in zip(r, widths)))


def run(args):
    codes = [c for c in args.codes.split(",") if c]
    models = [m for m in args.models.split(",") if m] if args.models else None
    result = run_case(args.case, args.out, codes=codes, models=models, progress=print_progress, with_baseline=False)
    head = ["case", "run", "verdict", "max abs residual / E0", "final residual / E0", "lost at separation / E0",
            "failed checks"]
    rows = summary_rows(result)
    _write(args.out / "summary.csv", head, rows)
    _print("runs", head, rows)
    ohead, orows = observable_rows(result)
    _write(args.out / "observables.csv", ohead, orows)
    _print("post-collision observables", ohead, orows)
    dhead, drows = diff_rows(result)
    _write(args.out / "diffs.csv", dhead, drows)
    _print("differences (relative)", dhead[:7] + dhead[-2:], [r[:7] + r[-2:] for r in drows])
    _write(args.out / "checks.csv", ["oracle", "run", "quantity", "value", "expected", "tolerance", "verdict"],
           [[c.oracle, c.run, c.quantity, c.value, c.expected, c.tolerance, c.verdict] for c in result.checks])
    print(f"\nwritten: {args.out}/diffs.csv, observables.csv, summary.csv, checks.csv")
    return 0
