"""One case, end to end: its runs, its oracles, its verified numbers and
their baseline."""
from dataclasses import dataclass, field
from pathlib import Path

from harness.core import models as registry
from harness.core.resolved_case import resolve
from harness.execution import case_runs
from harness.execution.execute import RunSpec
from harness.verification import baseline
from harness.verification.checks import evaluate
from harness.verification.numbers import run_numbers
from harness.verification.oracles import load_oracles
from reference.liggghts_mapping import through_plugin
from reference.mapping import moving_wall_problem, rolling_problem


@dataclass
class CaseResult:
    case: Path
    resolved: dict
    runs: dict                   # label -> Run, or the error text of a run that failed
    checks: list
    numbers: dict                # "label.quantity" -> value
    baseline_messages: list = field(default_factory=list)
    baseline_missing: bool = False

    @property
    def failed_checks(self):
        """Checks that fail the case: failures not declared as known deviations, and
        known deviations that no longer deviate."""
        return [c for c in self.checks if not c.ok]

    @property
    def run_errors(self):
        return {k: v for k, v in self.runs.items() if isinstance(v, str)}

    @property
    def passed(self):
        return not self.failed_checks and not self.baseline_messages and not self.run_errors


def run_case(case, out_dir: Path, codes=("native", "liggghts", "lammps"), models=None, progress=None,
             with_baseline=True):
    case = Path(case)
    oracles = load_oracles(case)
    oracles.energy_models(registry.models())  # an exception the registry refutes is refused before any run
    rc = resolve(case, [])
    resolved = rc.raw  # demv resolve's JSON
    # a wall motion a code cannot express (reference/mapping.py): not run there
    codes = tuple(c for c in codes if c == "native" or not moving_wall_problem(rc, c))
    specs = case_runs.plan(rc.pair(0, 0), codes, models)
    # a declared replica the plan does not run (liggghts:demv/MODEL: the model through the LIGGGHTS plugin)
    specs += [RunSpec(rep.code, rep.model, plugin=rep.plugin) for rep in oracles.replicas
              if rep.code in codes and (models is None or rep.model in models)
              and rep.label not in {s.label for s in specs}]
    # a rolling model a code (or the plugin) does not map (reference/mapping.py): not run there
    specs = [s for s in specs if s.code == "native" or not rolling_problem(
        s.code, rc, s.model if s.plugin or (s.code == "liggghts" and through_plugin(s.model)) else None)]
    runs = case_runs.run_all(case, specs, out_dir, progress=progress)
    numbers = {}
    for label, run in runs.items():
        if not isinstance(run, str):
            numbers.update({f"{label}.{k}": v for k, v in run_numbers(run).items()})
    analytical_runs = [label for label in runs if label.startswith("native:")] + \
        [label for label in runs if not label.startswith("native:")]
    checks = evaluate(oracles, resolved, runs, analytical_runs)
    result = CaseResult(case, resolved, runs, checks, numbers)
    if with_baseline:
        b = baseline.load(case)
        if b is None:
            result.baseline_missing = True
            result.baseline_messages = [f"no baseline for {case.name}: create it with "
                                        f"`{baseline.regenerate_command(case)}`"]
        else:
            result.baseline_messages = baseline.version_mismatches(case, b, runs) + baseline.moved(case, numbers, b)
    return result
