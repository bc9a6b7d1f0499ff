"""`harness bench [--scenes NAME,...] [--steps N] [--repeats K] [--codes native,liggghts,lammps]
[--threads 1,2] [--out DIR] [--timeout S]`

How fast the native engine runs granular beds, against LIGGGHTS and LAMMPS on the same beds, and
what each run's physics was (a command, not a test: minutes to an hour; nothing is asserted).

Scenes (cases/bench, README.md there): settled_bed_1k, settled_bed_10k, settled_bed_30k,
settled_bed_100k, collapse_10k (default: all). Per scene and thread count:
  native    liggghts_history with the energy ledger compiled out, proposed with the ledger out and in
            (`demv run --set output.energy=false|true --threads N`);
  liggghts  LIGGGHTS 3.8.0 `tangential history` on N MPI ranks, and `tangential proposed` (the plugin of
            model/liggghts, preloaded) with its energy_ledger off and on;
  lammps    LAMMPS `pair granular` hertz/material + tsuji + mindlin (the verification mapping, matched to
            LIGGGHTS' damping; native name lammps_mindlin), and LAMMPS' specialised `pair_style
            gran/hertz/history` with `fix wall/gran hertz/history` (model lammps_gran_hertz_history: Kn,
            Kt exact, gamma_n chosen for e at the bed's typical overlap, so approximate; a peer for
            speed, its physics judged by the physics columns; reference/bench_inputs.py), on N MPI ranks.
Each run is repeated K times (default 3) and the fastest kept. wall_seconds is the loop time alone
(native: summary.json performance.loop_seconds; reference codes: their "Loop time"), no start-up.
--steps overrides the scene's own step count.

Writes DIR/bench.csv (one row per run; rows of an earlier bench in DIR that this one did not redo are
kept), DIR/bench.md (the runs with their physics, the ratios, the failed runs with the tail of their
logs), DIR/failures.json, DIR/runs/SCENE/LABEL (the kept repeat: inputs, logs, final positions) and
DIR/scenes (the scenes made at bench time). A code that is missing or crashes is recorded and the
other runs go on; the exit status is 1 when any run failed. Default DIR: runs/bench.
"""
import argparse
import datetime
import json
import os
import platform
import shutil
import subprocess
import tempfile
from pathlib import Path

from harness.bench import measure, scenes, tables
from harness.bench.measure import Config, RunFailure
from harness.core import atomic, paths
from harness.core.errors import HarnessError

DEFAULT_OUT = paths.REPO / "runs" / "bench"
DEFAULT_REPEATS = 3
DEFAULT_TIMEOUT = 1800.0
CODES = ("native", "liggghts", "lammps")


def register(sub):
    p = sub.add_parser("bench", help="speed of the native engine against LIGGGHTS and LAMMPS on granular beds",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenes", default=",".join(scenes.DEFAULT_SCENES),
                   help=f"comma-separated (default: {','.join(scenes.DEFAULT_SCENES)})")
    p.add_argument("--steps", type=int, default=None, help="steps per run (default: the scene's own)")
    p.add_argument("--repeats", type=int, default=DEFAULT_REPEATS,
                   help=f"repeats per run, the fastest kept (default {DEFAULT_REPEATS})")
    p.add_argument("--codes", default=",".join(CODES), help="comma-separated (default: all three)")
    p.add_argument("--threads", default="1,2", help="native threads / reference MPI ranks (default 1,2)")
    p.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output directory (default runs/bench)")
    p.add_argument("--resume", action="store_true",
                   help="skip the configurations DIR/bench.csv or DIR/failures.json already hold (an interrupted run)")
    p.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT,
                   help=f"seconds before a run is killed and recorded as failed (default {DEFAULT_TIMEOUT:g})")
    p.set_defaults(func=run)


def _items(text, valid, what):
    items = [s.strip() for s in text.split(",") if s.strip()]
    for s in items:
        if valid is not None and s not in valid:
            raise HarnessError(f"unknown {what} '{s}' (valid: {', '.join(valid)})")
    if not items:
        raise HarnessError(f"no {what} given")
    return items


def configs_for(scene: str, codes, threads):
    """The runs of a scene, in order: per thread count native liggghts_history (ledger off), proposed
    (off, on), then LIGGGHTS (`tangential history`, then `tangential proposed` with the plugin, its
    energy_ledger off and on), then LAMMPS (`pair granular` Hertz-Mindlin, then gran/hertz/history)."""
    out = []
    for t in threads:
        if "native" in codes:
            out += [Config(scene, "native", "liggghts_history", False, t), Config(scene, "native", "proposed", False, t),
                    Config(scene, "native", "proposed", True, t)]
        for code in ("liggghts", "lammps"):
            if code in codes:
                out.append(Config(scene, code, measure.REFERENCE_MODEL[code], False, t))
            if code == "liggghts" and code in codes:
                # `tangential proposed` in LIGGGHTS (the plugin, model/liggghts), its ledger off and on
                out += [Config(scene, "liggghts", "proposed", False, t), Config(scene, "liggghts", "proposed", True, t)]
            if code == "lammps" and code in codes:
                # LAMMPS' specialised pair_style gran/hertz/history (approximate constants)
                out.append(Config(scene, "lammps", measure.GRAN_HERTZ_HISTORY, False, t))
    return out


def _machine():
    cpu = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{platform.node() or 'host'}: {os.cpu_count()} logical CPUs{', ' + cpu if cpu else ''}"


def _commit():
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=paths.REPO, capture_output=True,
                             text=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=paths.REPO,
                               capture_output=True, text=True).stdout.strip()
        return rev + (" (with uncommitted changes)" if dirty else "")
    except OSError:
        return "unknown"


def _versions(out: Path):
    """The first version line of a kept log of each reference code."""
    found = {}
    for log in sorted((out / tables.RUNS_DIR).glob("*/*/log.txt")):
        code = log.parent.name.split("-", 1)[0]
        if code in found:
            continue
        for line in log.read_text(errors="replace").splitlines()[:5]:
            if line.startswith("LIGGGHTS (") or line.startswith("LAMMPS ("):
                found[code] = line.strip()
                break
    return found


def _print(text):
    print(text, flush=True)


def _run_one(config, case_file, resolved, steps, repeats, out, timeout, caps):
    """The fastest of `repeats` runs of a configuration (its directory kept as runs/SCENE/LABEL), or the
    first failure."""
    base = out / tables.RUNS_DIR / config.scene
    base.mkdir(parents=True, exist_ok=True)
    best, best_dir = None, None
    for k in range(1, repeats + 1):
        d = base / f"{config.label}.repeat{k}"
        shutil.rmtree(d, ignore_errors=True)
        if config.code == "native":
            if isinstance(caps, str):
                result = RunFailure(config, caps)
            else:
                result = measure.run_native(case_file, config, steps, d, timeout, caps, len(resolved.particles))
        else:
            result = measure.run_reference(resolved, config, steps, d, timeout)
        if isinstance(result, RunFailure):
            keep = base / config.label
            shutil.rmtree(keep, ignore_errors=True)
            if d.exists():
                d.rename(keep)  # the failed run's files, for a look
            if best_dir is not None:
                shutil.rmtree(best_dir, ignore_errors=True)
            return result
        if best is None or result.loop_seconds < best.loop_seconds:
            if best_dir is not None:
                shutil.rmtree(best_dir, ignore_errors=True)
            best, best_dir = result, d
        else:
            shutil.rmtree(d, ignore_errors=True)
    keep = base / config.label
    shutil.rmtree(keep, ignore_errors=True)
    best_dir.rename(keep)
    if best.final_positions is not None:
        best.final_positions = keep / best.final_positions.relative_to(best_dir)
    return best


def run(args):
    scene_names = _items(args.scenes, list(scenes.SCENES), "scene")
    codes = _items(args.codes, CODES, "code")
    try:
        threads = [int(t) for t in _items(args.threads, None, "thread count")]
    except ValueError:
        raise HarnessError(f"--threads takes whole numbers, e.g. 1,2 (got '{args.threads}')") from None
    if any(t < 1 for t in threads) or args.repeats < 1 or (args.steps is not None and args.steps < 1):
        raise HarnessError("--threads, --repeats and --steps must be at least 1")
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    started = datetime.datetime.now().isoformat(timespec="seconds")
    caps = None
    if "native" in codes:
        with tempfile.TemporaryDirectory(prefix="demv_bench_probe_") as tmp:
            try:
                caps = measure.probe_native(Path(tmp))
                if caps.note:
                    _print(f"note: {caps.note}")
            except HarnessError as e:
                caps = str(e)  # every native run fails with this
    rows = tables.read_csv(out / tables.CSV_FILE)
    old_failures = tables.read_failures(out)
    new_rows, new_failures, done = [], [], []
    finished = {tables._key(r) for r in rows} | {tables._key(f) for f in old_failures}
    for scene in scene_names:
        try:
            case_file = scenes.prepare(scene, out)
        except (HarnessError, OSError, ValueError) as e:
            for c in configs_for(scene, codes, threads):
                new_failures.append(tables.failure_record(RunFailure(c, f"scene not made: {e}")))
            continue
        resolved_by_model = {}
        for config in configs_for(scene, codes, threads):
            if args.resume and config.key() in finished:
                _print(f"{scene:18s} {config.label:45s} finished earlier (--resume)")
                continue
            model = measure.resolve_model(config)
            try:
                if model not in resolved_by_model:
                    resolved_by_model[model] = measure.resolve_for(case_file, model)
                resolved = resolved_by_model[model]
            except HarnessError as e:
                result = RunFailure(config, f"demv resolve failed: {e}")
            else:
                steps = args.steps or resolved.steps
                result = _run_one(config, case_file, resolved, steps, args.repeats, out, args.timeout, caps)
            done.append(config.key())
            if isinstance(result, RunFailure):
                new_failures.append(tables.failure_record(result))
                _print(f"{scene:18s} {config.label:45s} FAILED: {result.message}")
                if result.log_tail:
                    _print("\n".join("    " + t for t in result.log_tail.splitlines()[-8:]))
                continue
            row = tables.row_of(result)
            new_rows.append(row)
            _print(f"{scene:18s} {config.label:45s} loop {result.loop_seconds:8.3f} s  "
                   f"{result.particle_steps_per_second:9.3g} particle-steps/s  {result.ns_per_contact:7.4g} ns/contact  "
                   f"contacts {result.contacts_mean:9.6g}  Z {result.coordination_final:6.4g}  "
                   f"ke {result.ke_final:10.4g} J  {result.peak_rss_mb:6.1f} MB"
                   + (f"  ({'; '.join(result.notes)})" if result.notes else ""))
        _write(out, tables.merge(rows, new_rows, _keys(new_failures)),
               tables.merge_failures(old_failures, new_failures, done), args, started)
    _write(out, tables.merge(rows, new_rows, _keys(new_failures)),
           tables.merge_failures(old_failures, new_failures, done), args, started)
    _print(f"bench: {out / tables.CSV_FILE} and {out / tables.MD_FILE} ({len(new_rows)} runs, "
           f"{len(new_failures)} failed)")
    return 1 if new_failures else 0


def _keys(failures):
    return [(f["scene"], f["code"], f["model"], f["ledger"], int(f["threads"])) for f in failures]


def _command_line(args):
    steps = f" --steps {args.steps}" if args.steps else ""
    return (f"harness bench --scenes {args.scenes}{steps} --repeats {args.repeats} --codes {args.codes} "
            f"--threads {args.threads}")


def _write(out, rows, failures, args, started):
    rows = tables.sort_rows(rows, scenes.DEFAULT_SCENES)
    tables.write_csv(out / tables.CSV_FILE, rows)
    atomic.write_text(out / tables.FAILURES_FILE, json.dumps(failures, indent=1) + "\n")
    versions = _versions(out)
    header = [f"Written by `{_command_line(args)}`"
              f" (started {started}); demv {_commit()}; {_machine()}.",
              "Reference codes: " + ("; ".join(f"{k}: {v}" for k, v in sorted(versions.items())) or "none run") + ".",
              "wall_seconds: the loop time alone (native: summary.json performance.loop_seconds; LIGGGHTS, LAMMPS: "
              "their \"Loop time\"). ns_per_contact = wall_seconds 1e9 / (steps contacts_mean). peak MB: largest "
              "resident set of the process tree (for MPI: of one rank). The reference codes' contacts are sampled "
              "by their thermo output (about 20 samples over the run; its cost is in their loop time), the "
              "native engine counts every step."]
    atomic.write_text(out / tables.MD_FILE, tables.markdown(out, rows, failures, scenes.DEFAULT_SCENES, header))
