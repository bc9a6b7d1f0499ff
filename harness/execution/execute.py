"""Running one case with one code and one tangential model into a directory."""
from dataclasses import dataclass
from pathlib import Path

from harness import run_command

#: tangential models each reference code has
CODE_MODELS = {
    "liggghts": ["liggghts_history"],
    "lammps": ["lammps_linear_history", "lammps_mindlin", "lammps_mindlin_rescale", "lammps_mindlin_force",
               "lammps_mindlin_rescale_force"],
}
NATIVE_MODELS = ["proposed", "liggghts_history", "incremental_rescale", "lammps_linear_history", "lammps_mindlin",
                 "lammps_mindlin_rescale", "lammps_mindlin_force", "lammps_mindlin_rescale_force", "none"]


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


def execute(case: Path, spec: RunSpec, overrides, out: Path, quiet=True):
    """Runs `spec` on `case`; returns the output directory. Raises HarnessError."""
    sets = list(overrides) + [f"contact.tangential={spec.model}"] + list(spec.extra)
    if spec.code == "native":
        run_command.run_native(case, sets, out, quiet=quiet)
    else:
        from reference import run_reference

        run_reference.run(case, spec.code, sets, out, quiet=quiet)
    return out
