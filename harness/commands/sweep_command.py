"""`harness sweep CASE.yaml [--codes native,liggghts,lammps] [--models m1,m2] [--points N] [--repeats K] [--out DIR]`

Runs each code and tangential model over a time-step sweep from t_c/10 to
t_c/2000 (log-spaced, N points, default 10) and measures each run's error and
cost (harness/analysis/work_precision.py says what and how).

t_c: the Hertz (or linear) contact time of the case's first contact at the
normal approach speed at first touch (harness/analysis/critical_dt.py). Each dt is
rounded so that a whole number of steps covers the case's run length exactly.

Error: against the native run of the same model at t_c/20000 (the fine
reference; its own error is estimated from a run at t_c/10000), and against
the analytical value where there is one.

Cost: each run is repeated K times (default 3) for its cost, without per-step
output, and the minimum is kept:
  native: `demv run` with output.every = steps and output.energy = false (the
    ledger compiled out, as the reference codes have none). wall_s = the
    engine's wall_seconds (summary.json, no start-up), wall_s_process = the
    process wall time, cpu_s = user + system of the process
    (getrusage(RUSAGE_CHILDREN) deltas);
  liggghts, lammps: the adapters' input script with its dump commands removed,
    run by the binary (reference/code_runner.py). wall_s = the binary's wall
    time, cpu_s its user + system time, wall_s_zero_step / cpu_s_zero_step the
    same script with `run 0` (start-up: reading the input, set-up), and
    wall_s_no_startup = wall_s - wall_s_zero_step (cpu_s_no_startup alike);
    loop_s: the code's own "Loop time" from its log (the time stepping
    alone, min of the repeats).
  wall_s_dumped: the wall time of the run the errors come from, with every
    step written (native: engine with output; reference: the binary with dumps).
The work-precision diagrams plot wall_s (native) / loop_s (reference) on the
left and wall_s_process / wall_s on the right: for a two-particle collision
the zero-step difference is below the noise of the reference codes' ~0.4 s
start-up, their loop time is not (work_precision._compute_time).

A run that fails (crash, time-out: --timeout, default 600 s, unreadable or
non-finite output) is listed in DIR/failures.csv with its reason and its pair's
finer steps are skipped; the other pairs go on. --resume skips the runs an
interrupted sweep finished (DIR/progress.jsonl; the fine native references are
run again).

Writes DIR/sweep.csv (a row per code, model, dt), DIR/orders.csv (fitted order
per code, model, observable, against reference|analytical, with the fit range),
DIR/meta.json, DIR/wp_*.png and DIR/dt_*.png; prints a progress line per run
and the table of orders. Pairs a reference code does not offer are skipped
with a note. Default DIR: runs/sweep/<case name>.
"""
import json
import math
import re
import resource
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

from harness.analysis import work_precision
from harness.analysis.critical_dt import describe, predict
from harness.commands.study import Study, add_parser, time_sets
from harness.core import atomic, paths, resolved_case
from harness.core.errors import HarnessError
from harness.core.runs import RunFormatError
from reference import code_runner, lammps_input, lammps_mapping, liggghts_input, liggghts_mapping

DEFAULT_POINTS = 10
DEFAULT_REPEATS = 3
COARSEST, FINEST = 10.0, 2000.0      # dt = t_c / factor
REFERENCE_FACTOR = 20000.0           # the fine reference: native at t_c / 20000
CHECK_FACTOR = 10000.0               # its error estimate


def register(sub):
    p = add_parser(sub, "sweep", "error against run time over a time-step sweep (work-precision)", __doc__,
                   "runs/sweep/<case name>")
    p.add_argument("case", type=Path, help="the case file")
    p.add_argument("--points", type=int, default=DEFAULT_POINTS, help=f"dt values (>= 8; default {DEFAULT_POINTS})")
    p.add_argument("--repeats", type=int, default=DEFAULT_REPEATS,
                   help=f"timing repeats, the minimum is kept (default {DEFAULT_REPEATS})")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE",
                   help="overrides one field of the case in every run (repeatable)")
    p.add_argument("--keep-runs", action="store_true", help="keep every run directory under DIR/runs")
    p.set_defaults(func=run)


def _rusage_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def time_native(case_path, sets, steps, repeats, tmp):
    """(engine wall, process wall, cpu) minima of `repeats` native runs without per-step output."""
    cmd = [str(paths.DEMV), "run", str(case_path), "--out", str(tmp / "t")]
    for s in list(sets) + [f"output.every={steps}", "output.energy=false"]:
        cmd += ["--set", s]
    best = [math.inf, math.inf, math.inf]
    for _ in range(repeats):
        c0, t0 = _rusage_cpu(), time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        cpu = _rusage_cpu() - c0
        if proc.returncode != 0:
            raise HarnessError(proc.stderr.strip() or f"demv exited with {proc.returncode}")
        engine = float(json.loads((tmp / "t" / "summary.json").read_text())["wall_seconds"])
        best = [min(best[0], engine), min(best[1], wall), min(best[2], cpu)]
    shutil.rmtree(tmp / "t", ignore_errors=True)
    return best


def _strip_dumps(script):
    return "\n".join(l for l in script.splitlines() if l.split()[:1] not in (["dump"], ["dump_modify"]))


def _zero_steps(script):
    out, n = re.subn(r"(?m)^run(\s+)\d+\s*$", r"run\g<1>0", script)
    if n != 1:
        raise HarnessError("cannot find the one `run N` line of the reference input to make a zero-step run")
    return out


def time_reference(code, case_path, sets, repeats, tmp):
    """(wall, cpu, wall zero-step, cpu zero-step) minima of `repeats` runs of the code's binary on the
    adapters' input without dumps."""
    case = resolved_case.resolve(case_path, list(sets))
    if code == "liggghts":
        mapping = liggghts_mapping.liggghts_mapping(case)
        script = liggghts_input.script(case, mapping)
    else:
        mapping = lammps_mapping.lammps_mapping(case)
        script = lammps_input.script(case, mapping)
    preload = code_runner.plugin_path() if getattr(mapping, "plugin", False) else None  # the plugin's models
    script = _strip_dumps(script)
    zero = _zero_steps(script)
    out = []
    for text in (script, zero):
        best_w, best_c, best_loop = math.inf, math.inf, math.inf
        for _ in range(repeats):
            work = Path(tempfile.mkdtemp(prefix=f"demv-sweep-{code}-", dir=tmp))
            c0 = _rusage_cpu()
            r = code_runner.run_code(code, text, work, preload)
            cpu = _rusage_cpu() - c0
            best_w, best_c = min(best_w, r.wall_seconds), min(best_c, cpu)
            best_loop = min(best_loop, _loop_time(work / code_runner.LOG_FILE))
            shutil.rmtree(work, ignore_errors=True)
        out += [best_w, best_c]
        if text is script:
            loop = best_loop
    return out + [loop]


def _loop_time(log):
    """The code's own "Loop time of X on 1 procs for N steps" (the time stepping alone), nan if absent."""
    try:
        m = re.findall(r"Loop time of ([0-9.eE+-]+) on", Path(log).read_text(errors="replace"))
    except OSError:
        return math.nan
    return float(m[-1]) if m else math.nan


def failure_reason(e):
    """One line: why a run failed (time-out, crash, wrong version, unreadable output), from its error."""
    text = str(e).strip()
    first = text.splitlines()[0] if text else type(e).__name__
    if isinstance(e, RunFormatError) or isinstance(e, ValueError):
        return f"unreadable output: {first}"
    if "timed out" in first:
        return f"time-out: {first}"
    if "wrong version" in first:
        return f"wrong version: {first}"
    if "exited with status" in first:
        return f"crash: {first}"
    return first


def _row_errors(row, obs, ref, ana_values):
    for k, v in work_precision.errors_against_reference(obs, ref).items():
        row[f"err_ref_{k}"] = v
    for k, v in work_precision.errors_against_analytical(obs, ana_values).items():
        row[f"err_ana_{k}"] = v
    for k in work_precision.SCALARS + ["energy_residual"]:
        row[f"val_{k}"] = obs.get(k) if obs.get(k) is not None else math.nan


def run(args):
    if not args.case.exists():
        raise HarnessError(f"{args.case}: no such case file")
    if args.points < 8:
        raise HarnessError("--points must be at least 8")
    if args.repeats < 1:
        raise HarnessError("--repeats must be at least 1")
    case = resolved_case.resolve(args.case, args.overrides)
    try:
        pred = predict(case)
    except ValueError as e:
        raise HarnessError(str(e))
    default_out = paths.REPO / "runs" / "sweep" / case.name
    out = args.out or default_out
    with Study.from_args(args, default_out, keep=out / "runs" if args.keep_runs else None) as study:
        return _sweep(args, study, case, pred)


def _sweep(args, study, case, pred):
    out = study.out
    t_c = pred.t_c
    T = case.steps * case.dt
    print(f"sweep {case.name}: run length {T:.4g} s")
    print(describe(pred))
    pairs = study.pairs(case.pair(0, 0))
    for n in study.notes:
        print(f"  {n}")

    def grid(factor):
        steps = max(1, int(round(T / (t_c / factor))))
        return T / steps, steps

    factors = np.logspace(math.log10(COARSEST), math.log10(FINEST), args.points)
    ladder = [grid(f) for f in factors]
    ana_values, ana_basis = work_precision.analytical_values(case, pred)

    rows, ref_obs, ref_unc, failures = [], {}, {}, []
    # fine references, one per model that is swept
    for model in dict.fromkeys(m for _, m in pairs):
        obs = {}
        for factor in (REFERENCE_FACTOR, CHECK_FACTOR):
            dt, steps = grid(factor)
            t0 = time.perf_counter()
            obs[factor] = work_precision.measure(study.run(args.case, "native", model, list(args.overrides) +
                                                           time_sets(case, dt, steps),
                                                           f"reference__{model}__{int(factor)}"))
            print(f"  reference native:{model} dt = t_c/{factor:.0f} ({steps} steps): "
                  f"{time.perf_counter() - t0:.2f} s", flush=True)
        ref_obs[model] = obs[REFERENCE_FACTOR]
        ref_unc[model] = work_precision.errors_against_reference(obs[CHECK_FACTOR], obs[REFERENCE_FACTOR])
    total = len(pairs) * len(ladder)
    k = 0
    for code, model in pairs:
        skip = None
        for dt, steps in ladder:
            k += 1
            if skip:
                continue
            sets = list(args.overrides) + time_sets(case, dt, steps)
            key = f"{code}__{model}__{steps}"
            done = study.progress.get(key)
            if done is not None:  # --resume: finished by an earlier, interrupted sweep
                if "failure" in done:
                    skip = done["failure"]
                    failures.append({"code": code, "model": model, "dt": dt, "steps": steps, "reason": skip})
                    study.notes.append(f"skipped {code}:{model} from dt = {dt:.4g} s on: {skip}")
                else:
                    rows.append(done["row"])
                print(f"  [{k}/{total}] {code}:{model} dt = t_c/{t_c / dt:.1f}: finished earlier (--resume)",
                      flush=True)
                continue
            t0 = time.perf_counter()
            try:
                run_ = study.run(args.case, code, model, sets, f"{code}__{model}__{steps}")
                obs = work_precision.measure(run_)
                row = {"code": code, "model": model, "dt": dt, "dt_over_tc": dt / t_c, "steps": steps,
                       "wall_s_dumped": float(run_.summary["wall_seconds"])}
                spec_sets = sets + [f"contact.tangential={model}"]
                if code == "native":
                    row["wall_s"], row["wall_s_process"], row["cpu_s"] = time_native(
                        args.case, spec_sets, steps, args.repeats, study.tmp)
                    row["wall_s_no_startup"] = row["wall_s"]
                    row["cpu_s_no_startup"] = math.nan
                    row["wall_s_zero_step"] = row["cpu_s_zero_step"] = row["loop_s"] = math.nan
                else:
                    w, c, w0, c0, loop = time_reference(code, args.case, spec_sets, args.repeats, study.tmp)
                    row.update(wall_s=w, wall_s_process=w, cpu_s=c, wall_s_zero_step=w0, cpu_s_zero_step=c0,
                               wall_s_no_startup=w - w0, cpu_s_no_startup=c - c0, loop_s=loop)
            except (HarnessError, RunFormatError, ValueError) as e:
                skip = failure_reason(e)
                study.notes.append(f"skipped {code}:{model} from dt = {dt:.4g} s on: {skip}")
                failures.append({"code": code, "model": model, "dt": dt, "steps": steps, "reason": skip})
                study.progress.record(key, failure=skip)
                print(f"  [{k}/{total}] {code}:{model}: {skip} -- skipping the pair", flush=True)
                if "\n" in str(e):
                    print("\n".join("    " + t for t in str(e).splitlines()[1:9]), flush=True)
                continue
            _row_errors(row, obs, ref_obs[model], ana_values)
            rows.append(row)
            study.progress.record(key, row=row)
            print(f"  [{k}/{total}] {code}:{model} dt = t_c/{t_c / dt:.1f} ({steps} steps): wall "
                  f"{row['wall_s']:.3g} s (no start-up {row['wall_s_no_startup']:.3g} s), "
                  f"err post_velocity {row['err_ref_post_velocity']:.2e}, "
                  f"energy residual {row['val_energy_residual']:.2e} [{time.perf_counter() - t0:.1f} s]",
                  flush=True)
    study.write([("failures.csv", pd.DataFrame(failures, columns=["code", "model", "dt", "steps", "reason"]),
                  "%.10g")])
    if not rows:
        raise HarnessError("no run of the sweep succeeded" + (f" (failures: {out / 'failures.csv'})" if failures else ""))
    sweep = pd.DataFrame(rows)
    orders_df = work_precision.orders(sweep, ref_unc)
    study.write([("sweep.csv", sweep, "%.10g"), ("orders.csv", orders_df, "%.6g")])
    meta = {"case": case.name, "case_file": str(args.case), "overrides": list(args.overrides), "t_c": t_c,
            "run_length": T, "prediction": pred.as_dict(), "reference": f"native at t_c/{REFERENCE_FACTOR:.0f}",
            "reference_check": f"native at t_c/{CHECK_FACTOR:.0f}", "repeats": args.repeats,
            "analytical": ana_values, "analytical_basis": ana_basis, "notes": study.notes,
            "reference_uncertainty": ref_unc,
            "cost": "native: wall_s = engine wall_seconds, output only at the first and last step, ledger "
                    "compiled out; reference codes: binary wall time, dumps removed, wall_s_no_startup = "
                    "wall_s - wall of the same input with run 0, loop_s = the code's own loop time (plotted); "
                    "all: min of the repeats"}
    atomic.write_text(out / "meta.json", json.dumps(meta, indent=1, default=float))
    figs = work_precision.make_figures(out)
    print()
    print(work_precision.summary_table(out))
    study.print_notes()
    print(f"wrote {out / 'sweep.csv'}, {out / 'orders.csv'} and {len(figs)} figures")
    return 0
