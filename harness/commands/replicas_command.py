"""`harness replicas [CASE.yaml ...] [--pair CODE:MODEL] [--every-plugin-model] [--check] [--out DIR]`

Runs each case's replica pairs (its `oracles.cross_code.replicas`, or the --pair
ones; `liggghts:demv/MODEL` is MODEL through the LIGGGHTS plugin, model/liggghts,
even where LIGGGHTS has a keyword of its own for it; --every-plugin-model: every
model of the registry the plugin runs with the case's normal law, through the
plugin): the native replica of a reference code's model and that code itself, on the same case,
and prints the agreement table (harness/analysis/diff.py, the one comparator),
max over every dumped step of the relative error of positions (against the
displacement over the run), velocities and angular velocities (against their
largest magnitude), of every energy.csv column (against |E0|, with the step and
column of the largest) and of the contact forces fn and ft (against their
largest magnitude, with the step and contact i-j of the largest), and whether
every contact starts and ends at the same steps. With --check, exits non-zero
when a pair misses its tolerance, saying which number and by how much.
"""
import json
import sys
import tempfile
from pathlib import Path

from harness.analysis.diff import diff_runs, replica_verdicts
from harness.core import models as registry
from harness.core import paths, resolved_case
from harness.core.errors import HarnessError
from harness.core.runs import load_run
from harness.execution.execute import RunSpec, execute
from harness.verification.oracles import Replica, load_oracles

#: the table's columns: (title, key of the row, width, number format)
COLUMNS = [("x", "x", 9, ".2e"), ("v", "v", 9, ".2e"), ("w", "w", 9, ".2e"),
           ("max_rel_err_energy", "max_rel_err_energy", 18, ".2e"), ("energy_step", "energy_step", 11, "d"),
           ("energy_where", "energy_where", 18, "s"), ("max_rel_err_force", "max_rel_err_force", 17, ".2e"),
           ("force_step", "force_step", 10, "d"), ("force_where", "force_where", 11, "s")]


def register(sub):
    p = sub.add_parser("replicas", help="native replicas against the reference codes", description=__doc__)
    p.add_argument("cases", nargs="*", type=Path, help="case files (default: every case that declares oracles.cross_code)")
    p.add_argument("--pair", action="append", default=[], metavar="CODE:MODEL",
                   help="only these pairs (default: the case's oracles.cross_code.replicas); liggghts:demv/MODEL: "
                        "MODEL through the LIGGGHTS plugin (model/liggghts)")
    p.add_argument("--every-plugin-model", action="store_true",
                   help="the pairs liggghts:demv/MODEL of every registry model the plugin runs with the case's "
                        "normal law (demv models --json: plugin.normal_laws), instead of the case's replicas")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="overrides",
                   help="case overrides for both runs (as demv run --set), e.g. contact.coulomb_check=total")
    p.add_argument("--check", action="store_true", help="exit 1 when a pair misses its tolerance")
    p.add_argument("--out", type=Path, help="keep the runs and write replicas.json here")
    p.set_defaults(func=run)


def agreement(case, replica, out_dir, tolerance, overrides=()):
    """The row of the table: the native replica against the code, and the failed verdicts."""
    spec = RunSpec(replica.code, replica.model, plugin=replica.plugin)
    native = execute(case, RunSpec("native", replica.model), list(overrides), out_dir / f"native__{replica.model}")
    ref = execute(case, spec, list(overrides), out_dir / spec.dirname)
    d = diff_runs(load_run(native, label=f"native:{replica.model}"), load_run(ref, label=replica.label))
    row = {"steps": d["steps"], "x": d["max_rel_x"], "v": d["max_rel_v"], "w": d["max_rel_w"],
           "max_rel_err_energy": d.get("max_rel_energy"), "energy_step": d.get("energy_step"),
           "energy_where": d.get("energy_where"), "max_rel_err_force": d.get("max_rel_force"),
           "force_step": d.get("force_step"), "force_where": d.get("force_where"),
           "contact_steps_equal": d["contact_steps_equal"],
           "contacts": {k: (code, nat) for k, (nat, code) in d["contacts"].items()}}  # the code's steps first
    where = {"x": d["x_where"], "v": d["v_where"], "w": d["w_where"], "energy": d.get("energy_where"),
             "force": d.get("force_where")}
    steps = {"x": d["x_step"], "v": d["v_step"], "w": d["w_step"], "energy": d.get("energy_step"),
             "force": d.get("force_step")}
    failed = []
    for name, value, passed in replica_verdicts(d, tolerance):
        if passed:
            continue
        if name == "contact_steps_equal":
            failed.append(f"contact steps DIFFER (code, native): {row['contacts']}")
        else:
            q = name.rsplit("_", 1)[1]
            failed.append(f"{name} {value:.3e} at step {steps[q]}, {where[q]} (tolerance {tolerance:.1e})")
    return row, failed


def _cell(row, key, width, spec):
    v = None if row is None else row.get(key)
    return f"{'-' if v is None else format(v, spec):>{width}}"


def run(args):
    cases = args.cases or sorted(paths.CASES.glob("*.yaml"))
    rows, failures = [], []
    with tempfile.TemporaryDirectory(prefix="demv_replicas_") as tmp:
        base = args.out or Path(tmp)
        for case in cases:
            oracles = load_oracles(case)
            if args.every_plugin_model:
                pair = resolved_case.resolve(case, list(args.overrides)).pair(0, 0)
                pairs = [Replica(registry.PLUGIN_CODE, m, plugin=True) for m in registry.plugin_models(pair)]
            else:
                pairs = [Replica.parse(p) for p in args.pair] if args.pair else oracles.replicas
            for rep in pairs:
                try:
                    r, failed = agreement(case, rep, base / case.stem, oracles.replica_tolerance, args.overrides)
                except HarnessError as e:
                    failures.append(f"{case.name} {rep.label}: {e}")
                    rows.append((case.stem, rep.label, None, oracles.replica_tolerance, False))
                    continue
                rows.append((case.stem, rep.label, r, oracles.replica_tolerance, not failed))
                failures += [f"{case.name} {rep.label}: {f}" for f in failed]
        print(f"{'case':<28} {'pair':<36} " + " ".join(f"{t:>{w}}" for t, _, w, _ in COLUMNS)
              + "  contact steps  verdict")
        for case, label, r, tol, ok in rows:
            cells = " ".join(_cell(r, key, w, spec) for _, key, w, spec in COLUMNS)
            if r is None:
                print(f"{case:<28} {label:<36} {cells}  {'-':<13}  ERROR")
                continue
            print(f"{case:<28} {label:<36} {cells}  {'equal' if r['contact_steps_equal'] else 'DIFFER':<13}  "
                  f"{'pass' if ok else 'FAIL'}")
        if args.out:
            args.out.mkdir(parents=True, exist_ok=True)
            (args.out / "replicas.json").write_text(json.dumps(
                [{"case": c, "pair": l, "tolerance": t, **(r or {"error": True})} for c, l, r, t, _ in rows],
                indent=1))
    for f in failures:
        print(f"harness: {f}", file=sys.stderr)
    return 1 if (failures and args.check) else 0
