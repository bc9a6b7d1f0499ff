"""What a report was made from: date, commit, machine, the codes' versions.

Each item is read from where it lives (git, /proc, /etc/os-release, the
reference runs' own logs through summary.json `code_version`); what cannot
be read says so instead of guessing.
"""
import datetime
import os
import platform
import subprocess

from harness.core import paths


def _git(*args):
    try:
        return subprocess.run(["git", *args], cwd=paths.REPO, capture_output=True, text=True,
                              timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def commit():
    """Short commit id, with ' (modified)' when the working tree differs from it."""
    rev = _git("rev-parse", "--short=10", "HEAD")
    if not rev:
        return "unknown (not a git checkout)"
    dirty = _git("status", "--porcelain", "--untracked-files=no")
    return rev + (" (modified)" if dirty else "")


def machine():
    cpu = "unknown cpu"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    osname = platform.system()
    try:
        with open("/etc/os-release") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    osname = line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return f"{platform.node()}: {cpu}, {os.cpu_count()} cores, {osname}"


def code_versions(results):
    """{code: version} from the reference runs' summary.json (the first line of each code's log)."""
    out = {}
    for r in results:
        for label, run in r.runs.items():
            if isinstance(run, str) or label.startswith("native:"):
                continue
            code = run.summary.get("code", label.split(":", 1)[0])
            out.setdefault(code, run.summary.get("code_version", "unknown"))
    return out


def lines(results, extra=()):
    """The provenance block as short lines."""
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    versions = code_versions(results)
    vs = "; ".join(f"{c}: {v}" for c, v in sorted(versions.items())) or "no reference code was run"
    return [f"Generated {now} from commit `{commit()}` on {machine()}.",
            f"Reference codes: {vs}. Native engine: `build/bin/demv` of this commit.", *extra]
