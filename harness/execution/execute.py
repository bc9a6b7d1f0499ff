"""Running one case with one code and one tangential model into a directory."""
from dataclasses import dataclass
from pathlib import Path

from harness.core import demv
from reference import run_reference

@dataclass(frozen=True)
class RunSpec:
    code: str
    model: str
    extra: tuple = ()  # further --set overrides

    @property
    def label(self):
        return f"{self.code}:{self.model}"

    @property
    def dirname(self):
        return f"{self.code}__{self.model}"


def run_native(case, overrides, out, quiet=False):
    """`demv run CASE --out OUT [--set ...]`; prints its output unless quiet. Raises HarnessError."""
    args = ["run", case, "--out", out]
    for o in overrides:
        args += ["--set", o]
    text = demv.call(args, "a native run")
    if not quiet:
        print(text, end="")
    return 0


def run_code(case, code, overrides, out, quiet=False):
    """Runs the case with `code` (native, liggghts, lammps) into `out`. Raises HarnessError."""
    if code == "native":
        return run_native(case, overrides, out, quiet=quiet)
    return run_reference.run(case, code, overrides, out, quiet=quiet)


def execute(case: Path, spec: RunSpec, overrides, out: Path, quiet=True):
    """Runs `spec` on `case`; returns the output directory. Raises HarnessError."""
    sets = list(overrides) + [f"contact.tangential={spec.model}"] + list(spec.extra)
    run_code(case, spec.code, sets, out, quiet=quiet)
    return out
