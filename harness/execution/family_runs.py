"""Running a case family (harness/core/family.py): every point with every (code, model) pair.

Each run goes into its own directory under `work` (kept when `keep`, else read and removed); a run that
fails is handed back as its error text, so the other runs go on.
"""
import shutil
import time
from pathlib import Path

from harness.core import models as registry
from harness.core.errors import HarnessError
from harness.core.runs import RunFormatError, load_run
from harness.execution.execute import RunSpec, execute

#: tries of a run whose runner cannot be started (e.g. while it is being rebuilt), 3 s apart
START_TRIES = 5


def pairs(codes, models, normal):
    """The (code, model) pairs of the selection the codes offer for the normal law (or PairParameters)
    `normal`, and the notes of those skipped."""
    out, notes = [], []
    for code in codes:
        for model in models:
            why = registry.offer_problem(code, model, normal)
            if why:
                if code != "native":
                    notes.append(f"skipped {code}:{model}: {why}")
                continue
            out.append((code, model))
    return out, notes


def run_point(fam, point, code, model, work: Path, keep=False, reader=None):
    """Runs one point of the family with code:model; returns (reader(run) or the Run, seconds) or
    (error text, seconds). `reader` turns the loaded run into what is kept before its directory goes."""
    d = work / f"p{point.index:02d}__{code}__{model}"
    t0 = time.perf_counter()
    try:
        for k in range(START_TRIES):
            try:
                execute(fam.base, RunSpec(code, model), point.overrides(), d)
                break
            except OSError:
                if k == START_TRIES - 1:
                    raise
                time.sleep(3.0)
        run = load_run(d, label=f"{code}:{model}")
        return (reader(run) if reader else run), time.perf_counter() - t0
    except (HarnessError, RunFormatError, OSError) as e:
        return f"{type(e).__name__}: {e}", time.perf_counter() - t0
    finally:
        if not keep:
            shutil.rmtree(d, ignore_errors=True)
