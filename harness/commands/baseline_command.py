"""`harness baseline --update [CASE.yaml ...]`: regenerates the baselines of
the cases (default: every case in cases/) from fresh runs. The only way a
baseline changes."""
import tempfile
from pathlib import Path

from harness.core import paths
from harness.core.errors import HarnessError
from harness.execution.case_runs import print_progress
from harness.verification import baseline
from harness.verification.case import run_case


def register(sub):
    p = sub.add_parser("baseline", help="regenerate stored baselines", description=__doc__)
    p.add_argument("cases", nargs="*", type=Path, help="case files (default: every case in cases/)")
    p.add_argument("--update", action="store_true", required=True, help="write cases/baselines/CASE.json")
    p.set_defaults(func=run)


def run(args):
    cases = args.cases or sorted(paths.CASES.glob("*.yaml"))
    for case in cases:
        with tempfile.TemporaryDirectory(prefix="demv_baseline_") as tmp:
            result = run_case(case, Path(tmp), progress=print_progress, with_baseline=False)
            if result.run_errors:
                raise HarnessError(f"{case.name}: not writing a baseline, runs failed: {result.run_errors}")
            failed = result.failed_checks
            path = baseline.write(case, result.numbers, result.runs)
            print(f"{case.name}: {len(result.numbers)} numbers -> {path.relative_to(paths.REPO)}"
                  + (f" ({len(failed)} oracle checks FAIL: the baseline records what is, not what should be)"
                     if failed else ""))
    return 0
