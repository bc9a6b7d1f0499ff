"""Running one case with one code and one tangential model into a directory."""
from dataclasses import dataclass
from pathlib import Path

from harness.core import demv
from harness.core.errors import HarnessError
from harness.core.models import RunName, parse_run_name
from reference import run_reference


@dataclass(frozen=True)
class RunSpec:
    code: str
    model: str
    extra: tuple = ()  # further --set overrides
    plugin: bool = False  # LIGGGHTS: the model through the plugin (`tangential demv/NAME`, model/liggghts)

    @property
    def label(self):
        """CODE:MODEL, or liggghts:demv/MODEL through the plugin."""
        return RunName(self.code, self.model, self.plugin).label

    @property
    def dirname(self):
        """CODE__MODEL, or liggghts__demv_MODEL through the plugin."""
        return RunName(self.code, self.model, self.plugin).dirname

    @classmethod
    def parse(cls, text):
        """A RunSpec from its label CODE:MODEL or liggghts:demv/MODEL (models.parse_run_name)."""
        n = parse_run_name(text)
        return cls(n.code, n.model, plugin=n.plugin)


def run_native(case, overrides, out, quiet=False):
    """`demv run CASE --out OUT [--set ...]`; prints its output unless quiet. Raises HarnessError."""
    args = ["run", case, "--out", out]
    for o in overrides:
        args += ["--set", o]
    text = demv.call(args, "a native run")
    if not quiet:
        print(text, end="")
    return 0


def run_code(case, code, overrides, out, quiet=False, plugin=False):
    """Runs the case with `code` (native, liggghts, lammps) into `out`; plugin: LIGGGHTS through the plugin
    even where it has a keyword of its own for the model. Raises HarnessError."""
    if code == "native":
        if plugin:
            raise HarnessError("the plugin (tangential demv/NAME) is a LIGGGHTS model: use --code liggghts")
        return run_native(case, overrides, out, quiet=quiet)
    return run_reference.run(case, code, overrides, out, quiet=quiet, plugin=plugin)


def execute(case: Path, spec: RunSpec, overrides, out: Path, quiet=True):
    """Runs `spec` on `case`; returns the output directory. Raises HarnessError."""
    sets = list(overrides) + [f"contact.tangential={spec.model}"] + list(spec.extra)
    run_code(case, spec.code, sets, out, quiet=quiet, plugin=spec.plugin)
    return out
