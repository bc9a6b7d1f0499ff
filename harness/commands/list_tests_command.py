"""`harness list-tests CASE.yaml ...`: the ctest entries the cases declare, one a
line, `LABEL|NAME|CASE|ARGS...` (read by CMakeLists.txt at configure time)."""
from pathlib import Path

from harness.verification.oracles import load_oracles


def register(sub):
    p = sub.add_parser("list-tests", help="ctest entries of the cases (for CMake)", description=__doc__)
    p.add_argument("cases", nargs="+", type=Path, help="case files; prints one LABEL|NAME|ARGS|CASE line per test")
    p.set_defaults(func=run)


def run(args):
    for case in sorted(args.cases):
        o = load_oracles(case)
        print(f"verification|verification.{case.stem}|{case.resolve()}|verify")
        for rep in o.replicas:
            name = f"reference.{case.stem}.{rep.code}.{'demv_' if rep.plugin else ''}{rep.model}"
            print(f"reference|{name}|{case.resolve()}|replicas|--check|--pair|{rep.label}")
    return 0
