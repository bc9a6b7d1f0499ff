"""`harness run CASE.yaml --code liggghts|lammps [--set ...] --out DIR`.

1. reads the case through `demv resolve` (resolved_case.py),
2. maps its physics to the code's input (parameter_mapping.py) and writes the
   script (liggghts_input.py / lammps_input.py),
3. runs the Debian binary serially in a temporary directory (code_runner.py),
4. reads its dumps (dumps.py), recovers per contact what the code did
   (contact_reconstruction.py), rebuilds the energy ledger (ledger.py), and
5. writes trajectory.csv, contacts.csv, energy.csv and summary.json into DIR in
   the native formats (output_files.py).

The temporary directory is removed after a successful run (kept with
DEMV_KEEP_REFERENCE_RUN=1) and kept after a failure, whose message names it.
"""
import os
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

from harness.core import resolved_case
from harness.core.errors import HarnessError

from . import code_runner, lammps_input, liggghts_input, parameter_mapping
from .contact_reconstruction import CodeData, Reconstructor
from .dumps import DumpError, per_atom_arrays, read_dump
from .input_common import ATOMS_DUMP, PAIRS_DUMP, TRAJECTORY_COLUMNS
from .ledger import Ledger
from .output_files import RunFiles, summary_json

# The per-atom forces must be explained by the recovered contact forces to this
# relative accuracy; beyond it the converted contacts would be wrong (a missing
# contact, a wrong lever arm): the run fails. Round-off gives ~1e-16.
BALANCE_ERROR = 1e-8
# The normal force of the law must match the recovered one: round-off, plus up to
# 1e-10 mu of LAMMPS' unrotated history (contact_reconstruction.py).
NORMAL_ERROR = 1e-8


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


def features(case):
    """The native required_features (model/engine/run_scene.cpp)."""
    f = []
    if case.output_energy:
        f.append("ledger")
    rotation = case.tangential != "none" or any(any(c != 0.0 for c in p.angular_velocity) for p in case.particles)
    if rotation:
        f.append("rotation")
    if case.walls:
        f.append("walls")
    if any(c != 0.0 for c in case.gravity):
        f.append("gravity")
    return f


def convert(case, code, data, out_dir, code_run):
    feats = features(case)
    rec = Reconstructor(case, code, data)
    ledger = Ledger(case, rotation="rotation" in feats, gravity="gravity" in feats)
    files = RunFiles(out_dir, case.output_energy)
    try:
        for k in range(case.steps + 1):
            s = rec.step(k)
            ledger.book_step(s, rec)
            if k % case.output_every:
                continue
            time = k * case.dt
            for p in case.particles:
                q = p.index
                files.trajectory(k, time, p.id, s.x[q], s.v[q], s.w[q], s.f[q], s.t[q])
            for c in s.contacts:
                files.contact(k, time, c)
            if case.output_energy:
                files.energy(k, time, ledger.row())
        if rec.checks.max_balance_residual > BALANCE_ERROR:
            raise HarnessError(
                f"the {code} forces are not explained by its contacts: at step {rec.checks.worst_step} the "
                f"per-atom force balance leaves {rec.checks.max_balance_residual:.3e} of the force scale "
                f"(allowed {BALANCE_ERROR:g}); the parameter mapping or the contact list is wrong")
        if rec.checks.max_normal_mismatch > NORMAL_ERROR:
            raise HarnessError(
                f"the {code} normal force differs from the native law by {rec.checks.max_normal_mismatch:.3e} of the "
                f"contact force (allowed {NORMAL_ERROR:g}): the parameter mapping is wrong for this case")
        p0 = case.pair(0, 0)
        detail = {"normal": p0.normal, "damping": p0.damping, "limit_force": p0.limit_force, "features": feats}
        files.finish(summary_json(case, detail, code_run.wall_seconds, ledger.episodes,
                                  ledger if case.output_energy else None, code, code_run.version))
    except BaseException:
        files.abandon()
        raise
    return rec, ledger


def run(case_path, code, overrides, out_dir, quiet=False):
    """Runs the case with `code` into out_dir; returns 0, raises HarnessError. quiet: no summary lines."""
    case = resolved_case.resolve(case_path, overrides)
    if code == "liggghts":
        mapping = parameter_mapping.liggghts_mapping(case)
        script = liggghts_input.script(case, mapping)
    elif code == "lammps":
        mapping = parameter_mapping.lammps_mapping(case)
        script = lammps_input.script(case, mapping)
    else:
        raise HarnessError(f"unknown reference code '{code}' (valid: liggghts, lammps)")
    code_runner.find_binary(code)
    work = Path(tempfile.mkdtemp(prefix=f"demv-{code}-{case.name}-"))
    keep = bool(os.environ.get("DEMV_KEEP_REFERENCE_RUN"))
    try:
        code_run = code_runner.run_code(code, script, work)
        try:
            data = load_liggghts(case, work) if code == "liggghts" else load_lammps(case, mapping, work)
        except DumpError as e:
            raise HarnessError(f"{e}\n  (run kept in {work}); last lines of the {code} log:\n"
                               f"{code_runner.log_tail(work)}") from None
        rec, ledger = convert(case, code, data, Path(out_dir), code_run)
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
    c = rec.checks
    print(f"{case.name}: {code} ({code_run.version.split(',')[0]}), {case.tangential}, {case.steps} steps of "
          f"{case.dt:.6g} s, {len(ledger.episodes)} contact episode(s), {code_run.wall_seconds:.3f} s -> {out_dir}")
    if case.output_energy and ledger.e0:
        print(f"  E0 = {ledger.e0:.6g} J, max|residual|/E0 = {ledger.max_abs_residual / abs(ledger.e0):.3e}, "
              f"lost_at_separation/E0 = {ledger.terms['lost_at_separation'] / abs(ledger.e0):.3e}")
    print(f"  force balance of the recovered contacts: {c.max_balance_residual:.1e}, "
          f"normal force vs the law: {c.max_normal_mismatch:.1e}"
          + (f"; {c.state_disagreements} step(s) where the code's history contradicts the slip rule"
             if c.state_disagreements else "")
          + (f"; {c.underdetermined_steps} underdetermined step(s)" if c.underdetermined_steps else ""))
    if keep:
        print(f"  the {code} run is kept in {work}")
    return 0
