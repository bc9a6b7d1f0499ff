"""A study: what `harness sweep` and `harness stability` share.

A study runs every code:model of a selection (--codes, --models) that the
codes offer for the case's normal law over a ladder of time steps, one run at
a time into a directory that is read and removed (kept with --keep-runs), and
writes its tables into one output directory:

    with Study.from_args(args, default_out) as study:
        for code, model in study.pairs(normal):
            run = study.run(case_file, code, model, sets, name)   # a loaded Run
            ...
        study.write([("table.csv", frame, "%.8g"), ...])
        study.print_notes()

Long runs: a failed run (the code crashed, a non-finite value, a time-out) is
the command's to record with its reason and go on. Every finished run is noted
in DIR/progress.jsonl (study.progress: get/record by a key); with --resume a
study skips the runs noted there (successes and recorded failures alike) and
refuses a progress file written with other settings. Tables are written
atomically (harness/core/atomic.py). A reference run is stopped after --timeout
seconds (default reference/code_runner.DEFAULT_TIMEOUT, 600 s) and reported with
the tail of its log.
"""
import argparse
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import pandas as pd

from harness.core import atomic
from harness.core import models as registry
from harness.core.errors import HarnessError
from harness.core.runs import load_run
from harness.execution.execute import RunSpec, execute
from reference import code_runner

#: the finished runs of a study, for --resume
PROGRESS_FILE = "progress.jsonl"

#: tries of a run whose runner cannot be started (e.g. while it is being rebuilt), 3 s apart
START_TRIES = 5


def add_parser(sub, name, help_text, doc, out_default):
    """The sub-command's parser with the study's arguments --codes, --models and --out."""
    p = sub.add_parser(name, help=help_text, description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--codes", default="native,liggghts,lammps", help="comma-separated (default: all three)")
    p.add_argument("--models", default=None,
                   help="comma-separated tangential models (default: every model with a tangential force)")
    p.add_argument("--out", type=Path, help=f"output directory (default {out_default})")
    p.add_argument("--resume", action="store_true",
                   help="skip the runs an interrupted study of the same settings finished (DIR/progress.jsonl)")
    p.add_argument("--timeout", type=float, default=code_runner.DEFAULT_TIMEOUT,
                   help=f"stop a reference run after this many seconds (default {code_runner.DEFAULT_TIMEOUT:g}; "
                        "0: no limit)")
    return p


def split(text, valid, what):
    """The comma-separated items of `text`; one not in `valid` is a HarnessError."""
    items = [s.strip() for s in text.split(",") if s.strip()]
    for s in items:
        if s not in valid:
            raise HarnessError(f"unknown {what} '{s}' (valid: {', '.join(valid)})")
    return items


def time_sets(case, dt, steps):
    """--set overrides for dt and the step count (time.steps or time.duration, as the case gives it)."""
    t = case.case.get("time") or {}
    if t.get("steps") is not None:
        return [f"time.dt={dt!r}", f"time.steps={steps}"]
    return [f"time.dt={dt!r}", f"time.duration={steps * dt!r}"]


@dataclass
class Study:
    codes: list
    models: list
    out: Path
    keep: Optional[Path] = None   # where the run directories are kept; None: each is removed once read
    notes: list = field(default_factory=list)
    tmp: Optional[Path] = None    # the study's temporary directory (while it is open)
    progress: Optional[atomic.Progress] = None  # the finished runs (DIR/progress.jsonl)

    @classmethod
    def from_args(cls, args, default_out, keep=None, settings=None):
        """`settings`: what makes two studies' runs the same (checked on --resume); default: the arguments."""
        codes = split(args.codes, registry.CODES, "code")
        models = split(args.models, registry.names(), "model") if args.models else \
            [m.name for m in registry.models() if m.tangential_force]
        out = args.out or default_out
        out.mkdir(parents=True, exist_ok=True)
        timeout = getattr(args, "timeout", code_runner.DEFAULT_TIMEOUT)
        if timeout is not None:
            if timeout < 0:
                raise HarnessError("--timeout must be >= 0 seconds (0: no limit)")
            code_runner.set_timeout(timeout)
        if settings is None:
            settings = {k: v for k, v in sorted(vars(args).items())
                        if k not in ("func", "resume", "timeout", "out", "keep_runs", "command")}
        study = cls(codes, models, out, keep)
        study.progress = atomic.Progress(out / PROGRESS_FILE, settings, bool(getattr(args, "resume", False)))
        return study

    def __enter__(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="demv_study_"))
        return self

    def __exit__(self, *exc):
        shutil.rmtree(self.tmp, ignore_errors=True)
        return False

    def pairs(self, normal, note=True):
        """The (code, model) pairs of the selection that run with this normal law; the reference codes'
        pairs that do not are noted as skipped (when `note`)."""
        out = []
        for code in self.codes:
            for model in self.models:
                why = registry.offer_problem(code, model, normal)
                if why:
                    if code != "native" and note:
                        self.notes.append(f"skipped {code}:{model}: {why}")
                    continue
                out.append((code, model))
        return out

    def run(self, case_file, code, model, sets, name):
        """Runs code:model on the case file with the --set overrides `sets` into the directory `name`
        (under the kept runs, else under the temporary directory) and returns it loaded. Raises
        HarnessError when the run fails, RunFormatError when its output cannot be read."""
        d = (self.keep or self.tmp) / name
        try:
            for k in range(START_TRIES):
                try:
                    execute(case_file, RunSpec(code, model), sets, d)
                    break
                except OSError:
                    if k == START_TRIES - 1:
                        raise
                    time.sleep(3.0)
            return load_run(d)
        finally:
            if self.keep is None:
                shutil.rmtree(d, ignore_errors=True)

    def write(self, tables):
        """Writes each (file name, DataFrame or list of row dicts, float format) into the output directory."""
        for name, frame, float_format in tables:
            frame = frame if isinstance(frame, pd.DataFrame) else pd.DataFrame(frame)
            atomic.write_csv(self.out / name, frame, float_format)

    def print_notes(self):
        for n in self.notes:
            print(f"note: {n}")
