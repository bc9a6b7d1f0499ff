"""`harness verify CASE.yaml [--out DIR]`: runs the case with every code and
model, checks its oracles and its baseline; exit 1 on any failure, with a
message that names the number, how far it moved, and the command that
regenerates the baseline. (ctest label `verification`: one test per case.)"""
import sys
import tempfile
from pathlib import Path

from harness.verification.case import run_case


def register(sub):
    p = sub.add_parser("verify", help="check one case against its oracles and baseline", description=__doc__)
    p.add_argument("case", type=Path, help="the case file (CASE.yaml)")
    p.add_argument("--out", type=Path, help="keep the runs here (default: a temporary folder, removed)")
    p.add_argument("--no-baseline", action="store_true",
                   help="check the oracles only, not the stored baseline (what the oracles catch on their own)")
    p.set_defaults(func=run)


def report(result, stream=sys.stdout):
    for c in result.checks:
        print(("  " if c.ok else "  FAIL ") + c.text(), file=stream)
    for label, err in result.run_errors.items():
        print(f"  FAIL run {label}: {err}", file=stream)
    for m in result.baseline_messages:
        print(f"  FAIL baseline {m}", file=stream)


def run(args):
    with tempfile.TemporaryDirectory(prefix="demv_verify_") as tmp:
        result = run_case(args.case, args.out or Path(tmp), with_baseline=not args.no_baseline)
        ok_runs = len(result.runs) - len(result.run_errors)
        print(f"{args.case.name}: {ok_runs} runs, {len(result.checks)} oracle checks, "
              f"{len(result.numbers)} verified numbers")
        report(result)
        print(f"{args.case.name}: {'PASS' if result.passed else 'FAIL'}")
    return 0 if result.passed else 1
