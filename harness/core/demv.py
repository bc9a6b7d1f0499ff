"""Calling the native runner (paths.DEMV, i.e. build/bin/demv or DEMV_BIN)."""
import subprocess

from harness.core import paths
from harness.core.errors import HarnessError


def call(args, what="the harness"):
    """Runs `demv ARGS...`; returns its standard output. A missing binary or a non-zero exit (the
    message demv printed, e.g. a bad case) is a HarnessError; `what` says who needs the binary."""
    if not paths.DEMV.exists():
        raise HarnessError(f"native runner {paths.DEMV} not found: build the project first (README.md); "
                           f"{what} needs it")
    proc = subprocess.run([str(paths.DEMV)] + [str(a) for a in args], capture_output=True, text=True)
    if proc.returncode != 0:
        raise HarnessError(proc.stderr.strip() or f"demv {args[0]} exited with {proc.returncode}")
    return proc.stdout
