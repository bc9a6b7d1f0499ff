"""Which runs a case gets, and running them.

A plan is a list of RunSpec: the native models asked for, and each reference
code with the models it offers for the case's normal law (the model registry,
harness/core/models.py). A run that fails is kept as its error message, so the
other codes' results survive.
"""
import sys
from pathlib import Path

from harness.core import models as registry
from harness.core.errors import HarnessError
from harness.core.runs import load_run
from harness.execution.execute import RunSpec, execute


def plan(normal, codes=registry.CODES, models=None):
    """The runs of a case whose normal law is `normal` (hooke | hertz, or the case's PairParameters, whose
    given contact fields then count too): the native runs of `models`
    (default: every model), each reference code's of the models it offers with `normal` (of `models`)."""
    specs = []
    for code in codes:
        if code == "native":
            specs += [RunSpec("native", m) for m in (models or registry.names())]
        else:
            specs += [RunSpec(code, m) for m in registry.offered(code, normal) if models is None or m in models]
    return specs


def run_all(case, specs, out_dir: Path, overrides=(), progress=None):
    """Runs every spec into out_dir/<code>__<model>; returns {label: Run or error text}."""
    results = {}
    for k, spec in enumerate(specs, 1):
        if progress:
            progress(f"  [{k}/{len(specs)}] {Path(case).stem} {spec.label}")
        try:
            d = execute(Path(case), spec, list(overrides), out_dir / spec.dirname)
            results[spec.label] = load_run(d, label=spec.label)
        except HarnessError as e:
            results[spec.label] = str(e)
    return results


def print_progress(msg):
    print(msg, file=sys.stderr, flush=True)
