"""`harness run CASE.yaml --code native|liggghts|lammps [--plugin] [--set ...] --out DIR`."""
import json
import os
import sys
from pathlib import Path

from harness.analysis import critical_dt
from harness.core import resolved_case
from harness.core.models import CODES
from harness.execution.execute import run_code


def register(sub):
    p = sub.add_parser("run", help="run one case with one code",
                       description="Runs one case with one code into DIR: trajectory.csv, contacts.csv, "
                                   "energy.csv, summary.json (cases/README.md: the files and their columns). "
                                   "Warns (stderr and summary.json `warnings`) when dt exceeds the case's "
                                   "predicted critical time step or the energy residual exceeds 10 % of E0.")
    p.add_argument("case", type=Path, help="the case file (cases/README.md: every field)")
    p.add_argument("--code", choices=CODES, default="native",
                   help="native: the C++ engine; liggghts, lammps: the reference code, its dumps replayed "
                        "through the kernel (default native)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE",
                   help="overrides one field of the case, e.g. contact.tangential=liggghts_history or "
                        "time.dt=1e-8 (repeatable)")
    p.add_argument("--plugin", action="store_true",
                   help="--code liggghts: run the model through the plugin (model/liggghts, `tangential "
                        "demv/NAME`) even where LIGGGHTS has a keyword of its own for it (liggghts_history: "
                        "`history`); a model LIGGGHTS has no keyword for always runs through the plugin")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.set_defaults(func=run)


def dt_warning(case):
    """The warning for a dt above the predicted critical time step (harness/analysis/critical_dt.py), or None
    (also when no pair touches: nothing to predict for)."""
    try:
        p = critical_dt.predict(case)
    except ValueError:
        return None
    if case.dt <= p.predicted:
        return None
    return (f"{case.name}: dt = {case.dt:.4g} s exceeds the predicted critical time step {p.predicted:.4g} s "
            f"({p.binding}; t_c = {p.t_c:.4g} s): the run is not to be trusted; try --set time.dt={p.t_c / 50:.3g} "
            f"(t_c/50) or smaller")


def add_warnings(summary_path: Path, warnings):
    """Appends `warnings` to summary.json's `warnings` (written atomically)."""
    if not warnings or not summary_path.exists():
        return
    summary = json.loads(summary_path.read_text())
    summary.setdefault("warnings", [])
    summary["warnings"] += [w for w in warnings if w not in summary["warnings"]]
    tmp = summary_path.with_name("." + summary_path.name + ".partial")
    tmp.write_text(json.dumps(summary, indent=1))
    os.replace(tmp, summary_path)


def run(args):
    # the time step against the predicted limit before the run (a reader can stop a long run at once)
    w = dt_warning(resolved_case.resolve(args.case, args.overrides))
    if w:
        print(f"harness: warning: {w}", file=sys.stderr)
    status = run_code(args.case, args.code, args.overrides, args.out, plugin=args.plugin)
    summary = args.out / "summary.json"
    add_warnings(summary, [w] if w else [])
    if summary.exists():
        for text in json.loads(summary.read_text()).get("warnings", []):
            if text != w:  # the dt warning was printed before the run
                print(f"harness: warning: {text}", file=sys.stderr)
    return status
