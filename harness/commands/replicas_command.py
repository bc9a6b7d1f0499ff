"""`harness replicas [CASE.yaml ...] [--pair CODE:MODEL] [--check] [--out DIR]`

Runs each case's replica pairs (its `oracles.cross_code.replicas`): the native
replica of a reference code's model and that code itself, on the same case,
and prints the agreement table: max relative error of positions (against the
displacement over the run), velocities and angular velocities (against their
largest magnitude) over every dumped step, and whether every contact starts
and ends at the same steps. With --check, exits non-zero when a pair misses
its tolerance, saying which number and by how much.
"""
import json
import sys
import tempfile
from pathlib import Path

from harness.core import paths
from harness.core.errors import HarnessError
from harness.execution.execute import RunSpec, execute
from harness.verification.oracles import Replica, load_oracles
from reference.compare_tool import compare_runs


def register(sub):
    p = sub.add_parser("replicas", help="native replicas against the reference codes", description=__doc__)
    p.add_argument("cases", nargs="*", type=Path)
    p.add_argument("--pair", action="append", default=[], metavar="CODE:MODEL",
                   help="only these pairs (default: the case's oracles.cross_code.replicas)")
    p.add_argument("--check", action="store_true", help="exit 1 when a pair misses its tolerance")
    p.add_argument("--out", type=Path, help="keep the runs and write replicas.json here")
    p.set_defaults(func=run)


def agreement(case, replica, out_dir):
    native = execute(case, RunSpec("native", replica.model), [], out_dir / f"native__{replica.model}")
    ref = execute(case, RunSpec(replica.code, replica.model), [], out_dir / f"{replica.code}__{replica.model}")
    return compare_runs(ref, native)


def run(args):
    cases = args.cases or sorted(paths.CASES.glob("*.yaml"))
    rows, failures = [], []
    with tempfile.TemporaryDirectory(prefix="demv_replicas_") as tmp:
        base = args.out or Path(tmp)
        for case in cases:
            oracles = load_oracles(case)
            pairs = [Replica(*p.split(":", 1)) for p in args.pair] if args.pair else oracles.replicas
            for rep in pairs:
                try:
                    r = agreement(case, rep, base / case.stem)
                except HarnessError as e:
                    failures.append(f"{case.name} {rep.label}: {e}")
                    rows.append((case.stem, rep.label, None, oracles.replica_tolerance))
                    continue
                rows.append((case.stem, rep.label, r, oracles.replica_tolerance))
                worst = max(r["x"], r["v"], r["w"])
                if worst > oracles.replica_tolerance or not r["contact_steps_equal"]:
                    failures.append(
                        f"{case.name} {rep.label}: max rel err x {r['x']:.3e}, v {r['v']:.3e}, w {r['w']:.3e} "
                        f"(tolerance {oracles.replica_tolerance:.1e}); contact steps "
                        f"{'equal' if r['contact_steps_equal'] else 'DIFFER: ' + str(r['contacts'])}")
        print(f"{'case':<28} {'pair':<36} {'x':>9} {'v':>9} {'w':>9}  contact steps  verdict")
        for case, label, r, tol in rows:
            if r is None:
                print(f"{case:<28} {label:<36} {'-':>9} {'-':>9} {'-':>9}  {'-':<13}  ERROR")
                continue
            ok = max(r["x"], r["v"], r["w"]) <= tol and r["contact_steps_equal"]
            print(f"{case:<28} {label:<36} {r['x']:>9.2e} {r['v']:>9.2e} {r['w']:>9.2e}  "
                  f"{'equal' if r['contact_steps_equal'] else 'DIFFER':<13}  {'pass' if ok else 'FAIL'}")
        if args.out:
            args.out.mkdir(parents=True, exist_ok=True)
            (args.out / "replicas.json").write_text(json.dumps(
                [{"case": c, "pair": l, "tolerance": t, **(r or {"error": True})} for c, l, r, t in rows], indent=1))
    for f in failures:
        print(f"harness: {f}", file=sys.stderr)
    return 1 if (failures and args.check) else 0
