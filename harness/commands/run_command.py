"""`harness run CASE.yaml --code native|liggghts|lammps [--set ...] --out DIR`."""
from pathlib import Path

from harness.core.models import CODES
from harness.execution.execute import run_code


def register(sub):
    p = sub.add_parser("run", help="run one case with one code")
    p.add_argument("case", type=Path)
    p.add_argument("--code", choices=CODES, default="native")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE")
    p.add_argument("--out", type=Path, required=True)
    p.set_defaults(func=run)


def run(args):
    return run_code(args.case, args.code, args.overrides, args.out)
