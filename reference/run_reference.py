"""`harness run CASE.yaml --code liggghts|lammps [--set ...] --out DIR`.

1. reads the case through `demv resolve` (harness.core.resolved_case),
2. maps its physics to the code's input (liggghts_mapping.py, lammps_mapping.py) and writes the
   script (liggghts_input.py / lammps_input.py),
3. runs the Debian binary serially in a temporary directory (code_runner.py),
4. reads its dumps (dumps.py) into a steps file: what the code did at every
   step (positions, velocities, the force and torque of every atom, its wall
   forces, its tangential history and its list of touching pairs), and
5. hands it to `demv replay` (model/app/replay.h): the kernel recovers each
   contact's force, derives the elastic force, the slip state and lambda with
   the replica model, books the ledger and the episodes and writes
   trajectory.csv, contacts.csv, energy.csv and summary.json exactly as a
   native run does. No physics is computed here.

The temporary directory is removed after a successful run (kept with
DEMV_KEEP_REFERENCE_RUN=1) and kept after a failure, whose message names it.
"""
import json
import os
import shutil
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Dict

import numpy as np

from harness.core import demv, resolved_case
from harness.core.errors import HarnessError

from . import code_runner, lammps_input, lammps_mapping, liggghts_input, liggghts_mapping
from .dumps import DumpError, per_atom_arrays, read_dump
from .input_common import ATOMS_DUMP, PAIRS_DUMP, TRAJECTORY_COLUMNS

STEPS_FILE = "steps.demv"


@dataclass
class CodeData:
    """The dumps of one run, as arrays (steps 0..N, particles in the case's order)."""
    traj: np.ndarray  # (N+1, np, 15): x v w f t
    pairs: Dict[int, list]  # step -> [(i, j, shear or None)] (i, j indices as the code lists them)
    wall_force: Dict[int, np.ndarray]  # wall index -> (N+1, np, 3)
    wall_history: Dict[int, np.ndarray]  # LIGGGHTS only: wall index -> (N+1, np, 3)


def _pairs_by_step(dump, with_shear):
    out = {}
    slices = dump.block_slices()
    i1 = dump.columns.index("id1" if with_shear else "c_pp[1]")
    i2 = dump.columns.index("id2" if with_shear else "c_pp[2]")
    for step, sl in slices.items():
        rows = dump.data[sl]
        lst = []
        for r in rows:
            a, b = int(round(r[i1])) - 1, int(round(r[i2])) - 1
            if a < 0 or b < 0:
                continue
            shear = (float(r[3]), float(r[4]), float(r[5])) if with_shear else None
            lst.append((a, b, shear))
        out[step] = lst
    return out


def load_liggghts(case, directory):
    nump, n = len(case.particles), case.steps
    atoms = read_dump(directory / ATOMS_DUMP)
    traj = per_atom_arrays(atoms, nump, n, TRAJECTORY_COLUMNS)
    wall_force, wall_history = {}, {}
    for w in case.walls:
        fid = liggghts_input.wall_fix_id(w.index)
        wall_force[w.index] = per_atom_arrays(atoms, nump, n, [f"f_force_{fid}[{k}]" for k in (1, 2, 3)])
        wall_history[w.index] = per_atom_arrays(atoms, nump, n, [f"f_history_{fid}[{k}]" for k in (1, 2, 3)])
    pairs_dump = read_dump(directory / PAIRS_DUMP)
    pairs_dump.columns = list(liggghts_input.PAIR_COLUMNS)
    return CodeData(traj, _pairs_by_step(pairs_dump, True), wall_force, wall_history)


def load_lammps(case, mapping, directory):
    nump, n = len(case.particles), case.steps
    atoms = read_dump(directory / ATOMS_DUMP)
    traj = per_atom_arrays(atoms, nump, n, TRAJECTORY_COLUMNS)
    wall_force = {w.index: np.zeros((n + 1, nump, 3)) for w in case.walls}
    for wf in mapping.wall_fixes:
        fid = lammps_input.wall_fix_id(wf.wall, wf.material)
        wall_force[wf.wall] += per_atom_arrays(atoms, nump, n, [f"f_{fid}[{k}]" for k in (2, 3, 4)])
    pairs_dump = read_dump(directory / PAIRS_DUMP)
    return CodeData(traj, _pairs_by_step(pairs_dump, False), wall_force, {})


def write_steps(path: Path, code: str, case, data: CodeData) -> None:
    """The steps file `demv replay` reads (its format: model/app/replay.h). Numbers as repr(): exact."""
    nump, nwall = len(case.particles), len(case.walls)
    zero = np.zeros((case.steps + 1, nump, 3))
    with open(path, "w", newline="\n") as f:
        f.write(f"demv-steps 1\ncode {code}\nparticles {nump}\nwalls {nwall}\n")
        for k in range(case.steps + 1):
            lines = [f"step {k}"]
            for row in data.traj[k].tolist():
                lines.append("a " + " ".join(map(repr, row)))
            for w in case.walls:
                force = data.wall_force[w.index][k].tolist()
                history = data.wall_history.get(w.index, zero)[k].tolist()
                for p in range(nump):
                    lines.append("w " + " ".join(map(repr, force[p] + history[p])))
            for (a, b, shear) in data.pairs.get(k, []):
                sx, sy, sz = shear if shear is not None else (0.0, 0.0, 0.0)
                lines.append(f"c {a} {b} {sx!r} {sy!r} {sz!r}")
            f.write("\n".join(lines) + "\n")
        f.write("end\n")


def replay(case_path, overrides, code, steps_path: Path, out_dir: Path, code_run) -> dict:
    """`demv replay`: the native outputs from the steps file; returns summary.json."""
    args = ["replay", case_path] + [x for o in overrides for x in ("--set", o)]
    args += ["--code", code, "--steps", steps_path, "--out", out_dir,
             "--wall-seconds", repr(code_run.wall_seconds), "--code-version", code_run.version]
    demv.call(args, what=f"converting the {code} run")
    return json.loads((Path(out_dir) / "summary.json").read_text())


def run(case_path, code, overrides, out_dir, quiet=False):
    """Runs the case with `code` into out_dir; returns 0, raises HarnessError. quiet: no summary lines."""
    case = resolved_case.resolve(case_path, overrides)
    if code == "liggghts":
        mapping = liggghts_mapping.liggghts_mapping(case)
        script = liggghts_input.script(case, mapping)
    elif code == "lammps":
        mapping = lammps_mapping.lammps_mapping(case)
        script = lammps_input.script(case, mapping)
    else:
        raise HarnessError(f"unknown reference code '{code}' (valid: liggghts, lammps)")
    code_runner.find_binary(code)
    preload = code_runner.plugin_path() if code == "liggghts" and mapping.plugin else None
    work = Path(tempfile.mkdtemp(prefix=f"demv-{code}-{case.name}-"))
    keep = bool(os.environ.get("DEMV_KEEP_REFERENCE_RUN"))
    try:
        code_run = code_runner.run_code_cached(code, script, work, preload)
        try:
            data = load_liggghts(case, work) if code == "liggghts" else load_lammps(case, mapping, work)
        except DumpError as e:
            raise HarnessError(f"{e}\n  (run kept in {work}); last lines of the {code} log:\n"
                               f"{code_runner.log_tail(work)}") from None
        steps_path = work / STEPS_FILE
        write_steps(steps_path, code, case, data)
        try:
            summary = replay(case_path, overrides, code, steps_path, Path(out_dir), code_run)
        except HarnessError as e:
            raise HarnessError(f"{e}\n  (the {code} run is kept in {work})") from None
    except HarnessError as e:
        keep = True
        if str(work) not in str(e):
            raise HarnessError(f"{e}\n  (the {code} run is kept in {work})") from None
        raise
    except Exception:
        keep = True
        print(f"harness: the {code} run is kept in {work}", file=sys.stderr)
        raise
    finally:
        if not keep:
            shutil.rmtree(work, ignore_errors=True)
    if quiet:
        return 0
    c = summary["replay_checks"]
    energy = summary["energy"]
    print(f"{case.name}: {code} ({code_run.version.split(',')[0]}), {case.tangential}, {case.steps} steps of "
          f"{case.dt:.6g} s, {len(summary['contacts'])} contact episode(s), {code_run.wall_seconds:.3f} s -> {out_dir}")
    if energy and energy["E0"]:
        e0 = abs(energy["E0"])
        print(f"  E0 = {energy['E0']:.6g} J, max|residual|/E0 = {energy['max_abs_residual'] / e0:.3e}, "
              f"lost_at_separation/E0 = {energy['lost_at_separation'] / e0:.3e}")
    print(f"  force balance of the recovered contacts: {c['max_balance_residual']:.1e}, "
          f"normal force vs the law: {c['max_normal_mismatch']:.1e}"
          + (f"; {int(c['state_disagreements'])} step(s) where the code's history contradicts the slip rule"
             if c["state_disagreements"] else "")
          + (f"; {int(c['underdetermined_steps'])} underdetermined step(s)" if c["underdetermined_steps"] else ""))
    if keep:
        print(f"  the {code} run is kept in {work}")
    return 0
