"""`harness run CASE.yaml --code liggghts|lammps [--set ...] --out DIR`.

1. reads the case through `demv resolve` (harness.core.resolved_case),
2. maps its physics to the code's input (liggghts_mapping.py / lammps_mapping.py) and writes the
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
6. writes the mapping's notes into the run folder, mapping.md: each number of the code's input with
   the formula that made it from the case (reference/mapping.py MappingNote).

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
from .mapping import MAPPING_FILE, notes_markdown
from .mapping import mesh_motion as mapping_mesh_motion

STEPS_FILE = "steps.demv"
#: the dumped overlap of a LIGGGHTS pair must be R_i + R_j - |x_i - x_j| of the dumped positions to this
#: fraction of the smallest radius (measured: exactly 0 on three cases and models; another history value in its column is
#: not: a wrong history size in liggghts_input.contact_history_values)
OVERLAP_CHECK = 1e-9


@dataclass
class CodeData:
    """The dumps of one run, as arrays (steps 0..N, particles in the case's order)."""
    traj: np.ndarray  # (N+1, np, 15): x v w f t
    pairs: Dict[int, list]  # step -> [(i, j, history or None)] (i, j indices as the code lists them)
    wall_force: Dict[int, np.ndarray]  # wall index -> (N+1, np, 3)
    wall_history: Dict[int, np.ndarray]  # LIGGGHTS only: wall index -> (N+1, np, H)
    history_size: int = 3  # LIGGGHTS: the history values per contact it dumped (the model's history_size)


def _pairs_by_step(dump, history_size=None):
    """step -> [(i, j, history)]: LIGGGHTS (history_size given) with the first history_size history values of
    each pair, LAMMPS with None."""
    out = {}
    slices = dump.block_slices()
    liggghts = history_size is not None
    i1 = dump.columns.index("id1" if liggghts else "c_pp[1]")
    i2 = dump.columns.index("id2" if liggghts else "c_pp[2]")
    for step, sl in slices.items():
        rows = dump.data[sl]
        lst = []
        for r in rows:
            a, b = int(round(r[i1])) - 1, int(round(r[i2])) - 1
            if a < 0 or b < 0:
                continue
            history = tuple(float(v) for v in r[3:3 + history_size]) if liggghts else None
            lst.append((a, b, history))
        out[step] = lst
    return out


def _check_overlaps(case, dump, traj):
    """The pair dump's last column against the overlap of the dumped positions (OVERLAP_CHECK): its index
    is 3 + the whole contact history + 1, so a wrong history size shows here."""
    radius = np.array([p.radius for p in case.particles])
    ia, ib = dump.columns.index("id1"), dump.columns.index("id2")
    limit = OVERLAP_CHECK * float(radius.min())
    for step, sl in dump.block_slices().items():
        rows = dump.data[sl]
        if not len(rows) or not 0 <= step < len(traj):
            continue
        a = np.rint(rows[:, ia]).astype(int) - 1
        b = np.rint(rows[:, ib]).astype(int) - 1
        x = traj[step][:, 0:3]
        geometric = radius[a] + radius[b] - np.linalg.norm(x[a] - x[b], axis=1)
        off = np.abs(rows[:, -1] - geometric)
        if np.any(off > limit):
            k = int(np.argmax(off))
            raise DumpError(f"{dump.path}: at step {step} the pair {a[k] + 1}-{b[k] + 1} has the overlap "
                            f"{rows[k, -1]!r} in its last column, its positions give {geometric[k]!r}: the "
                            "column is not the overlap (the contact history is not the size "
                            "reference/liggghts_input.py contact_history_values says)")


def load_liggghts(case, mapping, directory):
    nump, n = len(case.particles), case.steps
    h = mapping.history_size
    atoms = read_dump(directory / ATOMS_DUMP)
    traj = per_atom_arrays(atoms, nump, n, TRAJECTORY_COLUMNS)
    wall_force, wall_history = {}, {}
    for w in case.walls:
        fid = liggghts_input.wall_fix_id(w.index)
        wall_force[w.index] = per_atom_arrays(atoms, nump, n, [f"f_force_{fid}[{k}]" for k in (1, 2, 3)])
        if mapping_mesh_motion(w) is None:
            wall_history[w.index] = per_atom_arrays(atoms, nump, n, liggghts_input.wall_history_columns(w.index, h))
        else:  # a mesh wall keeps its contacts' history per triangle: none in the dump (MODEL.md §7.8)
            wall_history[w.index] = np.zeros((n + 1, nump, h))
    pairs_dump = read_dump(directory / PAIRS_DUMP)
    if len(pairs_dump.columns) != len(liggghts_input.pair_columns(h)):
        raise DumpError(f"{pairs_dump.path}: {len(pairs_dump.columns)} columns, expected "
                        f"{len(liggghts_input.pair_columns(h))} ({' '.join(liggghts_input.pair_columns(h))})")
    pairs_dump.columns = liggghts_input.pair_columns(h)
    _check_overlaps(case, pairs_dump, traj)
    return CodeData(traj, _pairs_by_step(pairs_dump, h), wall_force, wall_history, h)


def load_lammps(case, mapping, directory):
    nump, n = len(case.particles), case.steps
    atoms = read_dump(directory / ATOMS_DUMP)
    traj = per_atom_arrays(atoms, nump, n, TRAJECTORY_COLUMNS)
    wall_force = {w.index: np.zeros((n + 1, nump, 3)) for w in case.walls}
    for wf in mapping.wall_fixes:
        fid = lammps_input.wall_fix_id(wf.wall, wf.material)
        wall_force[wf.wall] += per_atom_arrays(atoms, nump, n, [f"f_{fid}[{k}]" for k in (2, 3, 4)])
    pairs_dump = read_dump(directory / PAIRS_DUMP)
    return CodeData(traj, _pairs_by_step(pairs_dump), wall_force, {})


def write_steps(path: Path, code: str, case, data: CodeData) -> None:
    """The steps file `demv replay` reads (its format: model/app/replay.h). Numbers as repr(): exact.
    LIGGGHTS: version 2, `history H` with the model's history_size values per contact; LAMMPS (no history
    dumped): version 1, three zeros per contact."""
    nump, nwall = len(case.particles), len(case.walls)
    liggghts = code == "liggghts"
    h = data.history_size if liggghts else 3
    zero = np.zeros((case.steps + 1, nump, h))
    no_history = (0.0,) * h
    with open(path, "w", newline="\n") as f:
        f.write(f"demv-steps {2 if liggghts else 1}\ncode {code}\nparticles {nump}\nwalls {nwall}\n"
                + (f"history {h}\n" if liggghts else ""))
        for k in range(case.steps + 1):
            lines = [f"step {k}"]
            for row in data.traj[k].tolist():
                lines.append("a " + " ".join(map(repr, row)))
            for w in case.walls:
                force = data.wall_force[w.index][k].tolist()
                history = data.wall_history.get(w.index, zero)[k].tolist()
                for p in range(nump):
                    lines.append("w " + " ".join(map(repr, force[p] + history[p])))
            for (a, b, history) in data.pairs.get(k, []):
                lines.append(" ".join([f"c {a} {b}"] + [repr(v) for v in (history or no_history)]))
            f.write("\n".join(lines) + "\n")
        f.write("end\n")


def write_mapping_notes(out_dir: Path, case, code: str, mapping) -> Path:
    """mapping.md in the run folder: the mapping's notes (quantity, value, formula), written atomically."""
    if code == "liggghts":
        title = (f"{case.name}: the LIGGGHTS input (tangential {mapping.tangential}"
                 + (", the plugin of model/liggghts" if mapping.plugin else "") + "), number by number")
    else:
        title = f"{case.name}: the {code.upper() if code == 'lammps' else code} input, number by number"
    out = Path(out_dir) / MAPPING_FILE
    tmp = out.with_name("." + out.name + ".partial")
    tmp.write_text(notes_markdown(title, mapping.notes))
    os.replace(tmp, out)
    return out


def replay(case_path, overrides, code, steps_path: Path, out_dir: Path, code_run) -> dict:
    """`demv replay`: the native outputs from the steps file; returns summary.json."""
    args = ["replay", case_path] + [x for o in overrides for x in ("--set", o)]
    args += ["--code", code, "--steps", steps_path, "--out", out_dir,
             "--wall-seconds", repr(code_run.wall_seconds), "--code-version", code_run.version]
    demv.call(args, what=f"converting the {code} run")
    return json.loads((Path(out_dir) / "summary.json").read_text())


def run(case_path, code, overrides, out_dir, quiet=False, plugin=False):
    """Runs the case with `code` into out_dir; returns 0, raises HarnessError. quiet: no summary lines.
    plugin: LIGGGHTS runs the model through the plugin (`tangential demv/NAME`) even where it has a keyword of
    its own for it."""
    case = resolved_case.resolve(case_path, overrides)
    if plugin and code != "liggghts":
        raise HarnessError(f"the plugin (model/liggghts, tangential demv/NAME) is LIGGGHTS': {code} has none")
    if code == "liggghts":
        mapping = liggghts_mapping.liggghts_mapping(case, plugin=plugin)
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
        files = liggghts_input.mesh_files(case) if code == "liggghts" else {}
        code_run = code_runner.run_code_cached(code, script, work, preload, files)
        try:
            data = load_liggghts(case, mapping, work) if code == "liggghts" else load_lammps(case, mapping, work)
        except DumpError as e:
            raise HarnessError(f"{e}\n  (run kept in {work}); last lines of the {code} log:\n"
                               f"{code_runner.log_tail(work)}") from None
        steps_path = work / STEPS_FILE
        write_steps(steps_path, code, case, data)
        try:
            summary = replay(case_path, overrides, code, steps_path, Path(out_dir), code_run)
        except HarnessError as e:
            raise HarnessError(f"{e}\n  (the {code} run is kept in {work})") from None
        write_mapping_notes(out_dir, case, code, mapping)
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
    elif energy:  # E0 = 0 (at rest, no gravity): no scale, the residual in joules
        print(f"  E0 = 0 J, max|residual| = {energy['max_abs_residual']:.3e} J (E0 = 0), "
              f"lost_at_separation = {energy['lost_at_separation']:.3e} J")
    print(f"  force balance of the recovered contacts: {c['max_balance_residual']:.1e}, "
          f"normal force vs the law: {c['max_normal_mismatch']:.1e}"
          + (f"; {int(c['state_disagreements'])} step(s) where the code's history contradicts the slip rule"
             if c["state_disagreements"] else "")
          + (f"; {int(c['underdetermined_steps'])} underdetermined step(s)" if c["underdetermined_steps"] else ""))
    if keep:
        print(f"  the {code} run is kept in {work}")
    return 0
