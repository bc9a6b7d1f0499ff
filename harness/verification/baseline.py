"""Baselines: the verified numbers of each case, stored in the repository
(cases/baselines/CASE.json), stamped with the code versions and the tolerance.

A baseline is written only by `harness baseline --update`, never by a test.
A number moves when relative_error(new, old, floor=FLOOR) > TOLERANCE; the
numbers are dimensionless (harness/verification/numbers.py), so one floor fits them all.
"""
import datetime
import json
import subprocess
from pathlib import Path

from harness.analysis.comparator import relative_error
from harness.core import paths

BASELINES = paths.CASES / "baselines"
#: runs are deterministic on one build: a verified number may move by this much
TOLERANCE = 1e-8
#: numbers below this magnitude count as zero (all numbers are dimensionless)
FLOOR = 1e-12


def baseline_path(case):
    """cases/baselines/NAME.json for a case of cases/; for a case elsewhere, baselines/NAME.json beside it
    (so that a copy of a case never meets the original's baseline)."""
    case = Path(case)
    if case.resolve().parent == paths.CASES.resolve():
        return BASELINES / f"{case.stem}.json"
    return case.parent / "baselines" / f"{case.stem}.json"


def regenerate_command(case):
    """The command that rewrites the case's baseline, with the case's path as a user would type it."""
    case = Path(case)
    try:
        shown = case.resolve().relative_to(paths.REPO.resolve()).as_posix()
    except ValueError:
        shown = str(case.resolve())
    return f"build/bin/harness baseline --update {shown}"


def _git_commit():
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=paths.REPO, capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def stamp(runs):
    versions = {}
    for r in runs.values():
        if not isinstance(r, str) and r.summary.get("code"):
            versions[r.summary["code"]] = r.summary.get("code_version", "unknown")
    return {"demv_commit": _git_commit(), "codes": versions,
            "generated": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}


def write(case, numbers, runs):
    baseline_path(case).parent.mkdir(parents=True, exist_ok=True)
    doc = {"case": Path(case).stem, "stamp": stamp(runs), "tolerance": TOLERANCE, "floor": FLOOR,
           "regenerate": regenerate_command(case),
           "numbers": dict(sorted(numbers.items()))}
    baseline_path(case).write_text(json.dumps(doc, indent=1) + "\n")
    return baseline_path(case)


def load(case):
    p = baseline_path(case)
    return json.loads(p.read_text()) if p.exists() else None


def moved(case, numbers, baseline):
    """Messages for every number that moved beyond its tolerance, or vanished."""
    out = []
    tol = float(baseline.get("tolerance", TOLERANCE))
    floor = float(baseline.get("floor", FLOOR))
    regen = baseline.get("regenerate", regenerate_command(case))
    for key, old in baseline["numbers"].items():
        if key not in numbers:
            out.append(f"{key}: in the baseline ({old:.12g}) but not computed now (a run failed or vanished); "
                       f"if intended, regenerate with `{regen}`")
            continue
        new = numbers[key]
        err = float(relative_error(new, old, scale=max(abs(new), abs(old)), floor=floor))
        if err > tol:
            out.append(f"{key}: {new:.12g}, baseline {old:.12g}: moved by {new - old:+.3e} (relative {err:.3e} > "
                       f"tolerance {tol:.1e}); if the change is intended, regenerate with `{regen}`")
    return out


def version_mismatches(case, baseline, runs):
    """Messages for every reference code whose version now differs from the one the baseline was stamped
    with (stamp.codes): its numbers were verified with that version, not this one."""
    stamped = (baseline.get("stamp") or {}).get("codes") or {}
    now = stamp(runs)["codes"]
    regen = baseline.get("regenerate", f"build/bin/harness baseline --update cases/{Path(case).name}")
    out = []
    for code, version in sorted(now.items()):
        old = stamped.get(code)
        if old is not None and version != old:
            out.append(f"{code}: the baseline was stamped with '{old}', this run used '{version}': the verified "
                       f"numbers belong to the stamped version; install it, or check the numbers and regenerate "
                       f"with `{regen}`")
    return out
