"""One timed run of a benchmark scene with one code: what bench.csv records of it.

native    `demv run CASE --out DIR --set contact.tangential=M --set output.energy=true|false
          --set time.steps=S --set output.every=S [--set output.final=true] [--threads N]`;
          the numbers from summary.json "performance" (loop time, contacts, coordination, energy),
          the final positions from DIR/final.csv (id,x,y,z).
liggghts  LIGGGHTS 3.8.0 `tangential history`, or `tangential proposed` (the plugin of model/liggghts,
          preloaded; `energy_ledger` off or on), lammps: LAMMPS `pair granular` Hertz-Mindlin, and
          `pair_style gran/hertz/history` (model lammps_gran_hertz_history: constants close to the case's
          physics, not exact; its run folder keeps them as mapping.json); the inputs of
          reference/bench_inputs.py, `mpirun -np N` for N > 1 ranks. The loop time is the code's
          own "Loop time of X on N procs for S steps" (no start-up, no reading of the data file); the
          contacts are sampled by the thermo output every K steps (the mean over the samples of steps
          1..S), the final kinetic energy is the thermo value at step S, the final positions
          `write_dump`'s, after the loop.
Peak memory: the largest resident set (VmHWM) of the process and its descendants (for mpirun: the
largest rank), polled, in MiB. A run is killed (its process group) after `timeout` seconds.
A run that fails returns a RunFailure with the tail of its log; nothing is raised.
"""
import dataclasses
import json
import math
import os
import re
import shutil
import signal
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import List, Optional

import numpy as np

from harness.core import paths, resolved_case
from harness.core.errors import HarnessError
from reference import bench_inputs, code_runner, liggghts_mapping

#: the tangential model each reference code runs in the benchmark (the bench's choice of configurations, like
#: bench_command.py's list of runs: not a description of the models, which is the registry's)
REFERENCE_MODEL = {"liggghts": "liggghts_history", "lammps": "lammps_mindlin"}
#: LAMMPS' specialised gran/hertz/history (bench.csv model; not a model of the registry: the scene is
#: resolved with RESOLVE_MODEL's and reference/bench_inputs.py takes the material numbers from it)
GRAN_HERTZ_HISTORY = bench_inputs.GRAN_HERTZ_HISTORY
RESOLVE_MODEL = {GRAN_HERTZ_HISTORY: "lammps_mindlin"}
GRAN_MAPPING_FILE = "mapping.json"
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1", "OMP_NUM_THREADS": "1"}
NATIVE_OUT = "out"
FINAL_CSV = "final.csv"


@dataclass
class Config:
    scene: str
    code: str        # native | liggghts | lammps
    model: str       # tangential model
    ledger: bool
    threads: int     # native threads, or MPI ranks of a reference code

    @property
    def label(self) -> str:
        return f"{self.code}-{self.model}-ledger_{'on' if self.ledger else 'off'}-t{self.threads}"

    def key(self):
        return (self.scene, self.code, self.model, "on" if self.ledger else "off", int(self.threads))


@dataclass
class Measured:
    config: Config
    particles: int
    steps: int
    loop_seconds: float
    contacts_mean: float
    coordination_final: float
    ke_final: float
    peak_rss_mb: float
    final_positions: Optional[Path] = None   # a file of id x y z (final.csv or final.dump)
    notes: List[str] = field(default_factory=list)

    @property
    def particle_steps_per_second(self) -> float:
        return self.particles * self.steps / self.loop_seconds if self.loop_seconds > 0 else math.nan

    @property
    def ns_per_contact(self) -> float:
        denom = self.steps * self.contacts_mean
        return self.loop_seconds * 1e9 / denom if denom > 0 else math.nan


@dataclass
class RunFailure:
    config: Config
    message: str
    log_tail: str = ""


# ---- a child process with a time limit and its peak memory ------------------------------------


@dataclass
class ProcessResult:
    returncode: int
    wall_seconds: float
    peak_rss_mb: float
    timed_out: bool


POLL_SECONDS = 0.05


def _tree(pid: int) -> List[int]:
    """pid and its descendants (/proc/PID/task/TID/children)."""
    found, stack = [], [pid]
    while stack:
        p = stack.pop()
        found.append(p)
        try:
            tids = os.listdir(f"/proc/{p}/task")
        except OSError:
            continue
        for tid in tids:
            try:
                with open(f"/proc/{p}/task/{tid}/children") as fh:
                    stack += [int(c) for c in fh.read().split()]
            except (OSError, ValueError):
                pass
    return found


def _peak_kib(pid: int) -> int:
    """VmHWM of a live process (its peak resident set since exec), 0 if unreadable."""
    try:
        with open(f"/proc/{pid}/status") as fh:
            for line in fh:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1])
    except (OSError, ValueError, IndexError):
        pass
    return 0


def run_process(cmd, cwd: Path, timeout: float, env=None) -> ProcessResult:
    """Runs cmd in cwd (stdout.txt, stderr.txt there) in a session of its own, killed (the session) after
    `timeout` seconds. Peak memory: the largest VmHWM of the process and its descendants, read every
    POLL_SECONDS (VmHWM counts from exec; the rusage of a child would also count the pages of this
    Python process it was forked from)."""
    cwd = Path(cwd)
    full_env = dict(os.environ)
    full_env.update(env or {})
    peak = 0
    timed_out = False
    with open(cwd / "stdout.txt", "w") as out, open(cwd / "stderr.txt", "w") as err:
        t0 = time.perf_counter()
        proc = subprocess.Popen([str(c) for c in cmd], cwd=cwd, env=full_env, stdin=subprocess.DEVNULL,
                                stdout=out, stderr=err, start_new_session=True)
        while True:
            done, status, _ = os.wait4(proc.pid, os.WNOHANG)
            if done:
                break
            for p in _tree(proc.pid):
                peak = max(peak, _peak_kib(p))
            if not timed_out and time.perf_counter() - t0 > timeout:
                timed_out = True
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            time.sleep(POLL_SECONDS)
        wall = time.perf_counter() - t0
        proc.returncode = os.waitstatus_to_exitcode(status)
    return ProcessResult(proc.returncode, wall, peak / 1024.0 if peak else math.nan, timed_out)


def _tail(path: Path, lines: int = 15) -> str:
    if not Path(path).exists():
        return ""
    text = Path(path).read_text(errors="replace").rstrip("\n").splitlines()
    return "\n".join(text[-lines:])


# ---- parsing -------------------------------------------------------------------------------------

LOOP_RE = re.compile(r"Loop time of\s+([0-9.eE+-]+)\s+on\s+(\d+)\s+procs?\s+for\s+(\d+)\s+steps\s+with\s+(\d+)\s+atoms")


@dataclass
class LoopTime:
    seconds: float
    procs: int
    steps: int
    atoms: int


def parse_loop_time(text: str) -> Optional[LoopTime]:
    """The last "Loop time of X on N procs for S steps with A atoms" of a LIGGGHTS/LAMMPS log."""
    found = LOOP_RE.findall(text)
    if not found:
        return None
    s, n, steps, atoms = found[-1]
    return LoopTime(float(s), int(n), int(steps), int(atoms))


def parse_thermo(text: str, ncols: int = len(bench_inputs.THERMO_COLUMNS)) -> np.ndarray:
    """The rows of the last thermo table of a log (the lines after a header starting with "Step" whose
    fields are all numbers, up to the loop time line), as an array of ncols columns."""
    rows, current = [], None
    for line in text.splitlines():
        words = line.split()
        if words and words[0] == "Step":
            current = []
            rows.append(current)
            continue
        if current is None:
            continue
        if line.startswith("Loop time"):
            current = None
            continue
        if len(words) == ncols:
            try:
                current.append([float(w) for w in words])
            except ValueError:
                pass
    if not rows or not rows[-1]:
        return np.zeros((0, ncols))
    return np.array(rows[-1])


def thermo_physics(table: np.ndarray, particles: int):
    """(contacts_mean over the sampled steps >= 1, coordination_final, ke_final) from the bench thermo
    columns step, atoms, ke, erot, npair, nwall."""
    if len(table) == 0:
        return math.nan, math.nan, math.nan
    later = table[table[:, 0] >= 1]
    contacts = later[:, 4] + later[:, 5]
    mean = float(contacts.mean()) if len(later) else math.nan
    last = table[-1]
    return mean, 2.0 * last[4] / particles, float(last[2])


def read_positions(path: Path):
    """(ids, positions) of a final.csv (id,x,y,z) or a LAMMPS/LIGGGHTS dump (ITEM: ATOMS id x y z), sorted
    by id."""
    path = Path(path)
    text = path.read_text().splitlines()
    if text and text[0].startswith("ITEM:"):
        start = next(k for k, line in enumerate(text) if line.startswith("ITEM: ATOMS")) + 1
        data = np.array([[float(v) for v in line.split()[:4]] for line in text[start:] if line.strip()])
    else:
        head = text[0].strip().split(",")
        idx = [head.index(c) for c in ("id", "x", "y", "z")]
        data = np.array([[float(line.split(",")[k]) for k in idx] for line in text[1:] if line.strip()])
    if len(data) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros((0, 3))
    order = np.argsort(data[:, 0], kind="stable")
    data = data[order]
    return data[:, 0].astype(np.int64), data[:, 1:4]


# ---- native ---------------------------------------------------------------------------------------


@dataclass
class NativeCapabilities:
    final: bool      # output.final
    threads: bool    # --threads
    note: str = ""


def probe_native(tmp: Path) -> NativeCapabilities:
    """What this demv offers: `output.final` and `--threads`, tried on a one-particle, one-step case."""
    if not paths.DEMV.exists():
        raise HarnessError(f"native runner {paths.DEMV} not found: build the project first (README.md)")
    tmp = Path(tmp)
    tmp.mkdir(parents=True, exist_ok=True)
    case = tmp / "probe.yaml"
    case.write_text("name: probe\ntime: {dt: 1.0e-6, steps: 1}\nmaterials:\n"
                    "  m: {youngs_modulus: 5.0e7, poisson_ratio: 0.25, density: 2500}\n"
                    "contact: {normal: hertz, tangential: proposed, restitution: 0.9, friction: 0.3}\n"
                    "particles:\n  - {id: 1, material: m, radius: 1.0e-3, position: [0, 0, 0]}\n")

    def ok(extra):
        p = subprocess.run([str(paths.DEMV), "run", str(case), "--out", str(tmp / "probe_out")] + extra,
                           capture_output=True, text=True)
        return p.returncode == 0

    caps = NativeCapabilities(final=ok(["--set", "output.final=true"]), threads=ok(["--threads", "1"]))
    missing = [n for n, have in (("output.final (final positions)", caps.final), ("--threads", caps.threads))
               if not have]
    caps.note = ("this demv has no " + " and no ".join(missing)) if missing else ""
    shutil.rmtree(tmp / "probe_out", ignore_errors=True)
    return caps


def run_native(case_path: Path, config: Config, steps: int, run_dir: Path, timeout: float,
               caps: NativeCapabilities, particles: int) -> "Measured | RunFailure":
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    if config.threads != 1 and not caps.threads:
        return RunFailure(config, f"this demv takes no --threads option: {config.threads} threads not run")
    sets = [f"contact.tangential={config.model}", f"output.energy={'true' if config.ledger else 'false'}",
            f"time.steps={steps}", f"output.every={steps}"]
    if caps.final:
        sets.append("output.final=true")
    cmd = [paths.DEMV, "run", Path(case_path).resolve(), "--out", NATIVE_OUT]
    for s in sets:
        cmd += ["--set", s]
    if caps.threads:
        cmd += ["--threads", str(config.threads)]
    pr = run_process(cmd, run_dir, timeout)
    out = run_dir / NATIVE_OUT
    if pr.timed_out:
        return RunFailure(config, f"killed after the time limit of {timeout:g} s", _tail(run_dir / "stderr.txt"))
    if pr.returncode != 0:
        return RunFailure(config, f"demv run exited with status {pr.returncode}",
                          _tail(run_dir / "stderr.txt") or _tail(run_dir / "stdout.txt"))
    try:
        summary = json.loads((out / "summary.json").read_text())
    except (OSError, ValueError) as e:
        return RunFailure(config, f"no readable summary.json: {e}", _tail(run_dir / "stdout.txt"))
    perf = summary.get("performance")
    notes = []
    if isinstance(perf, dict):
        loop = float(perf.get("loop_seconds", math.nan))
        m = Measured(config, int(perf.get("particles", particles)), int(perf.get("steps", steps)), loop,
                     float(perf.get("contacts_mean", math.nan)), float(perf.get("coordination_final", math.nan)),
                     float(perf.get("ke_final", math.nan)), pr.peak_rss_mb, notes=notes)
        if int(perf.get("threads", config.threads)) != config.threads:
            notes.append(f"ran with {perf.get('threads')} threads, {config.threads} asked for")
    else:
        notes.append("summary.json has no \"performance\": loop time = wall_seconds, no contacts or energy")
        m = Measured(config, particles, int(summary.get("steps", steps)), float(summary.get("wall_seconds", math.nan)),
                     math.nan, math.nan, math.nan, pr.peak_rss_mb, notes=notes)
    final = out / FINAL_CSV
    m.final_positions = final if final.exists() else None
    if caps.note:
        notes.append(caps.note)
    return m


# ---- reference codes ------------------------------------------------------------------------------


def reference_command(code: str, ranks: int) -> List[str]:
    binary = code_runner.find_binary(code)  # a HarnessError when missing
    cmd = [binary, "-in", bench_inputs.INPUT_FILE, "-log", bench_inputs.LOG_FILE, "-screen", bench_inputs.SCREEN_FILE]
    if ranks > 1:
        mpirun = shutil.which("mpirun")
        if mpirun is None:
            raise HarnessError("mpirun not found (Debian package openmpi-bin): cannot run with "
                               f"{ranks} ranks")
        cmd = [mpirun, "-np", str(ranks)] + cmd
    return cmd


def resolve_model(config: Config) -> str:
    """The tangential model the scene is resolved with (`demv resolve --set contact.tangential=M`) for a
    configuration: native runs set their own model on the command line (the case's is read as
    proposed); gran/hertz/history takes the numbers of the case as lammps_mindlin resolves it."""
    if config.code == "native":
        return "proposed"
    return RESOLVE_MODEL.get(config.model, config.model)


def write_reference_inputs(code: str, case, steps: int, run_dir: Path, ledger: bool = False,
                           model: Optional[str] = None) -> int:
    """Writes the data file and the input script into run_dir (for gran/hertz/history also its constants,
    mapping.json); returns the thermo interval."""
    every = bench_inputs.thermo_every_for(steps)
    if code == "liggghts":
        data, script = bench_inputs.liggghts(case, steps, every, ledger=ledger)
    elif model == GRAN_HERTZ_HISTORY:
        data, script, constants = bench_inputs.lammps_gran_hertz_history(case, steps, every)
        (run_dir / GRAN_MAPPING_FILE).write_text(json.dumps([dataclasses.asdict(c) for c in constants], indent=1)
                                                 + "\n")
    else:
        data, script = bench_inputs.lammps(case, steps, every)
    (run_dir / bench_inputs.DATA_FILE).write_text(data)
    (run_dir / bench_inputs.INPUT_FILE).write_text(script)
    return every


def run_reference(case, config: Config, steps: int, run_dir: Path, timeout: float) -> "Measured | RunFailure":
    """`case`: the scene resolved with the code's tangential model (resolved_case.resolve)."""
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    env = dict(MPI_ENV)
    try:
        cmd = reference_command(config.code, config.threads)
        if config.code == "liggghts" and liggghts_mapping.through_plugin(config.model):
            env["LD_PRELOAD"] = str(code_runner.plugin_path())  # the plugin's model (model/liggghts)
        every = write_reference_inputs(config.code, case, steps, run_dir, ledger=config.ledger, model=config.model)
    except HarnessError as e:
        return RunFailure(config, str(e))
    pr = run_process(cmd, run_dir, timeout, env=env)
    (run_dir / bench_inputs.DATA_FILE).unlink(missing_ok=True)  # large; the input says how to remake it
    log = run_dir / bench_inputs.LOG_FILE
    screen = run_dir / bench_inputs.SCREEN_FILE
    text = log.read_text(errors="replace") if log.exists() else ""
    tail = _tail(log) or _tail(screen) or _tail(run_dir / "stderr.txt")
    if pr.timed_out:
        return RunFailure(config, f"killed after the time limit of {timeout:g} s", tail)
    if pr.returncode != 0:
        return RunFailure(config, f"{Path(cmd[0]).name} exited with status {pr.returncode}", tail)
    loop = parse_loop_time(text)
    if loop is None:
        return RunFailure(config, "no \"Loop time\" line in the log", tail)
    n = len(case.particles)
    if loop.steps != steps or loop.atoms != n:
        return RunFailure(config, f"the log reports {loop.steps} steps with {loop.atoms} atoms, expected {steps} "
                                  f"with {n} (atoms lost?)", tail)
    if loop.procs != config.threads:
        return RunFailure(config, f"ran on {loop.procs} procs, {config.threads} asked for", tail)
    mean, coordination, ke = thermo_physics(parse_thermo(text), n)
    m = Measured(config, n, steps, loop.seconds, mean, coordination, ke, pr.peak_rss_mb,
                 notes=[f"contacts sampled every {every} steps"])
    if config.model == GRAN_HERTZ_HISTORY:
        m.notes.append("approximate physics: gamma_n for e at the typical overlap only (reference/bench_inputs.py)")
    final = run_dir / bench_inputs.FINAL_DUMP
    m.final_positions = final if final.exists() else None
    return m


def resolve_for(case_path: Path, model: str):
    return resolved_case.resolve(str(case_path), [f"contact.tangential={model}"])
