"""`harness run CASE.yaml --code native|liggghts|lammps [--set ...] --out DIR`."""
import subprocess
from pathlib import Path

from harness import paths


class HarnessError(Exception):
    """Bad input or a failed code, with a message fit for the user."""


def register(sub):
    p = sub.add_parser("run", help="run one case with one code")
    p.add_argument("case", type=Path)
    p.add_argument("--code", choices=["native", "liggghts", "lammps"], default="native")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE")
    p.add_argument("--out", type=Path, required=True)
    p.set_defaults(func=run)


def run_native(case, overrides, out, quiet=False):
    if not paths.DEMV.exists():
        raise HarnessError(f"native runner {paths.DEMV} not found: build the project first (README.md)")
    cmd = [str(paths.DEMV), "run", str(case), "--out", str(out)]
    for o in overrides:
        cmd += ["--set", o]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise HarnessError(proc.stderr.strip() or f"demv exited with {proc.returncode}")
    if not quiet:
        print(proc.stdout, end="")
    return 0


def run(args):
    if args.code == "native":
        return run_native(args.case, args.overrides, args.out)
    from reference import run_reference  # the reference adapters (reference/)

    return run_reference.run(args.case, args.code, args.overrides, args.out)
