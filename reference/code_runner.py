"""Running a reference binary on an input script in a directory, serially (no MPI launcher).

A run is stopped at a time limit (TIMEOUT_ENV, default DEFAULT_TIMEOUT seconds;
the long-running commands set it from their --timeout) and reported with the
tail of its log; a run killed by a signal names the signal; a binary whose log
names another version than the one this project's inputs and baselines are
written for (EXPECTED_VERSIONS) is refused, naming the binary and the version
found.

With DEMV_REFERENCE_CACHE=DIR (set for the tests by CMakeLists.txt) a run is
kept in DIR under the hash of the code, the binary (path, size, mtime), a preloaded plugin (path, content) and the
input script, and the same run asked for again (another test of the same case)
is read from there instead of run twice. Only the code's own files are cached:
the conversion (`demv replay`) is redone every time, so a change of the native
ledger reaches every reference run. Commands that measure run time (sweeps,
benchmarks) leave the variable unset and run the code every time.
"""
import fcntl
import hashlib
import json
import os
import shutil
import signal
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


#: `tangential proposed` for LIGGGHTS (model/liggghts): preloaded into the stock binary
PLUGIN_NAME = "libdemv_liggghts.so"


def plugin_path() -> Path:
    """The built LIGGGHTS plugin; a HarnessError saying how to build it when it is missing."""
    from harness.core import paths
    lib = Path(os.environ.get("DEMV_LIGGGHTS_PLUGIN", paths.BUILD / "lib" / PLUGIN_NAME))
    if not lib.is_file():
        raise HarnessError(f"LIGGGHTS `tangential proposed` needs the plugin {lib}, which is not built: install "
                           "the LIGGGHTS headers (apt-get install libliggghts-dev, or bash scripts/setup.sh) and "
                           "build (bash scripts/build.sh; CMake builds model/liggghts when it finds them)")
    return lib


#: the start of the version line each code's log must have: the version the inputs, the parameter
#: mapping and the baselines (cases/baselines/, stamp.codes) are written for
EXPECTED_VERSIONS = {
    "liggghts": "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0",
    "lammps": "LAMMPS (29 Sep 2021",
}
#: environment variable with the time limit of one reference run, seconds (0: none)
TIMEOUT_ENV = "DEMV_REFERENCE_TIMEOUT"
DEFAULT_TIMEOUT = 600.0


def timeout_seconds() -> float:
    """The time limit of one reference run: $DEMV_REFERENCE_TIMEOUT, else DEFAULT_TIMEOUT; 0 or less: none."""
    text = os.environ.get(TIMEOUT_ENV)
    if not text:
        return DEFAULT_TIMEOUT
    try:
        return float(text)
    except ValueError:
        raise HarnessError(f"{TIMEOUT_ENV}={text!r} is not a number of seconds") from None


def set_timeout(seconds) -> None:
    """Sets the time limit of every reference run of this process and of the processes it starts."""
    os.environ[TIMEOUT_ENV] = repr(float(seconds))


def version_problem(code: str, binary: str, version: str):
    """None, or why `version` (the log's version line) is not the one this project is written for."""
    expected = EXPECTED_VERSIONS.get(code)
    if expected is None or version.startswith(expected):
        return None
    _, _, what = BINARIES[code]
    return (f"{binary} is not {what}: its log says '{version}' (expected a version line starting "
            f"'{expected}'; the inputs, the parameter mapping and the baselines are written for {what})")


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


def run_code(code: str, script: str, directory: Path, preload=None, files=None) -> CodeRun:
    """Runs the binary on `script` in `directory`; `preload`: a shared library (the plugin) put in LD_PRELOAD;
    `files`: {name: text} the script reads (a mesh), written beside it."""
    binary = find_binary(code)
    directory = Path(directory)
    (directory / INPUT_FILE).write_text(script)
    for name, text in (files or {}).items():
        (directory / name).write_text(text)
    env = dict(os.environ)
    if preload:
        env["LD_PRELOAD"] = str(preload)
    env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    env["OMP_NUM_THREADS"] = "1"
    cmd = [binary, "-in", INPUT_FILE, "-log", LOG_FILE, "-screen", SCREEN_FILE]
    limit = timeout_seconds()
    t0 = time.perf_counter()
    try:
        # its own process group, so that a time-out stops whatever it started
        proc = subprocess.Popen(cmd, cwd=directory, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, start_new_session=True)
    except OSError as e:
        raise HarnessError(f"cannot start {binary}: {e}") from None
    try:
        out, err = proc.communicate(timeout=limit if limit > 0 else None)
    except subprocess.TimeoutExpired:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except OSError:
            pass
        proc.communicate()
        raise HarnessError(f"{binary} timed out: stopped after {limit:g} s (the limit: --timeout or "
                           f"{TIMEOUT_ENV}; input and log kept in {directory}); version "
                           f"{read_version(directory, code)}; last lines of its log:\n{log_tail(directory)}") from None
    seconds = time.perf_counter() - t0
    version = read_version(directory, code)
    if proc.returncode != 0:
        extra = (err or out or "").strip()
        how = f"exited with status {proc.returncode}"
        if proc.returncode < 0:
            try:
                how = f"exited with status {proc.returncode} (killed by {signal.Signals(-proc.returncode).name})"
            except ValueError:
                pass
        raise HarnessError(f"{binary} {how} (version {version}; input and log kept in {directory}); "
                           f"last lines of its log:\n{log_tail(directory)}"
                           + (f"\n  stderr: {extra[-2000:]}" if extra else ""))
    why = version_problem(code, binary, version)
    if why:
        raise HarnessError(f"wrong version: {why}")
    return CodeRun(binary, directory, seconds, version)


CACHE_ENV = "DEMV_REFERENCE_CACHE"
CACHE_META = "demv-cache.json"


def _cache_key(code: str, binary: str, script: str, preload=None, files=None) -> str:
    st = os.stat(binary)
    parts = [code, os.path.realpath(binary), str(st.st_size), str(st.st_mtime_ns), script]
    for name, text in sorted((files or {}).items()):
        parts += [name, text]
    if preload:  # by content: a rebuild that changes nothing in the plugin keeps its runs
        with open(preload, "rb") as f:
            parts += [os.path.realpath(preload), hashlib.sha256(f.read()).hexdigest()]
    h = hashlib.sha256()
    for part in parts:
        h.update(part.encode())
        h.update(b"\0")
    return h.hexdigest()[:32]


def run_code_cached(code: str, script: str, directory: Path, preload=None, files=None) -> CodeRun:
    """run_code, or its earlier result from the cache named by DEMV_REFERENCE_CACHE (copied into
    `directory`). Concurrent callers of one run wait for the first (a lock per run)."""
    root = os.environ.get(CACHE_ENV)
    if not root:
        return run_code(code, script, directory, preload, files)
    binary = find_binary(code)
    root = Path(root)
    root.mkdir(parents=True, exist_ok=True)
    key = _cache_key(code, binary, script, preload, files)
    entry = root / key
    with open(root / f"{key}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (entry / CACHE_META).exists():
            run = run_code(code, script, directory, preload, files)
            tmp = root / f".{key}.partial"
            shutil.rmtree(tmp, ignore_errors=True)
            shutil.copytree(directory, tmp)
            (tmp / CACHE_META).write_text(json.dumps({"binary": run.binary, "wall_seconds": run.wall_seconds,
                                                      "version": run.version}))
            os.replace(tmp, entry)
            return run
    meta = json.loads((entry / CACHE_META).read_text())
    why = version_problem(code, binary, meta["version"])
    if why:
        raise HarnessError(f"wrong version (cached run {entry}): {why}")
    shutil.copytree(entry, directory, dirs_exist_ok=True)
    (Path(directory) / CACHE_META).unlink()
    return CodeRun(meta["binary"], Path(directory), meta["wall_seconds"], meta["version"])
