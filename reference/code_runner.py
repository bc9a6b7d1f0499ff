"""Running a reference binary on an input script in a directory, serially (no MPI launcher)."""
import os
import shutil
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

from harness.core.errors import HarnessError

from .input_common import INPUT_FILE, LOG_FILE, SCREEN_FILE

BINARIES = {
    # code: (default executable, environment variable that overrides it, what it is)
    "liggghts": ("liggghts", "LIGGGHTS_BIN", "LIGGGHTS 3.8.0"),
    "lammps": ("lmp", "LAMMPS_BIN", "LAMMPS 29Sep2021"),
}


@dataclass
class CodeRun:
    binary: str
    directory: Path
    wall_seconds: float
    version: str  # the first line of the code's log


def find_binary(code: str) -> str:
    default, env, what = BINARIES[code]
    chosen = os.environ.get(env)
    if chosen:
        path = shutil.which(chosen)
        if path is None:
            raise HarnessError(f"{what} binary missing: {env}={chosen} is not an executable")
        return path
    path = shutil.which(default)
    if path is None:
        raise HarnessError(f"{what} binary missing: '{default}' is not on PATH (install the Debian package "
                           f"or set {env} to the executable)")
    return path


def log_tail(directory: Path, lines: int = 20) -> str:
    """The last lines of the code's log (or its screen output when the log is shorter)."""
    best = ""
    for name in (LOG_FILE, SCREEN_FILE):
        p = Path(directory) / name
        if p.exists():
            text = p.read_text(errors="replace")
            if len(text) > len(best):
                best = text
    tail = best.rstrip("\n").splitlines()[-lines:]
    return "\n".join("    " + t for t in tail) if tail else "    (no log written)"


def read_version(directory: Path, code: str) -> str:
    for name in (LOG_FILE, SCREEN_FILE):
        p = Path(directory) / name
        if p.exists():
            for line in p.read_text(errors="replace").splitlines():
                s = line.strip()
                if s.startswith("LIGGGHTS (") or s.startswith("LAMMPS ("):
                    return s
    return f"unknown ({code}: no version line in the log)"


def run_code(code: str, script: str, directory: Path) -> CodeRun:
    binary = find_binary(code)
    directory = Path(directory)
    (directory / INPUT_FILE).write_text(script)
    env = dict(os.environ)
    env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    env["OMP_NUM_THREADS"] = "1"
    cmd = [binary, "-in", INPUT_FILE, "-log", LOG_FILE, "-screen", SCREEN_FILE]
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, cwd=directory, env=env, stdin=subprocess.DEVNULL,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    except OSError as e:
        raise HarnessError(f"cannot start {binary}: {e}") from None
    seconds = time.perf_counter() - t0
    if proc.returncode != 0:
        extra = (proc.stderr or proc.stdout or "").strip()
        raise HarnessError(f"{binary} exited with status {proc.returncode} (input and log kept in {directory}); "
                           f"last lines of its log:\n{log_tail(directory)}"
                           + (f"\n  stderr: {extra[-2000:]}" if extra else ""))
    return CodeRun(binary, directory, seconds, read_version(directory, code))
