"""The drum's energy balance converges with the time step: examples/drum.in
with 3 lattice layers (684 spheres) for --time (default 0.1 s) at dt and dt/2
(default 5e-6 s and 2.5e-6 s), on one rank, the residual total - total(0)
(total = ke + ke_rot + pe_grav + the ledger's terms - work_by_walls) read
at the same physical times (the 10 thermo lines of each run); --rolling cdt|epsd2
runs it with rolling resistance (-var rolling, -var mur of drum.in), whose
diss_rolling must then be > 0.

Checks: the drum did work (work_by_walls > 0 at the end); at every thermo time
where the run at dt has a residual above 1e-12 of its scale (E0 + work_by_walls),
|residual(dt/2)| < |residual(dt)|; at the end |residual(dt)| / |residual(dt/2)|
>= --min-ratio (default 3: a second-order ledger gives 4).

    /usr/bin/python3 model/liggghts/tests/drum_dt.py [--plugin build/lib/libdemv_liggghts.so] [--binary liggghts]
"""
import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from thermo_log import thermo_rows

REPO = Path(__file__).resolve().parents[3]
EXAMPLES = REPO / "model" / "liggghts" / "examples"


def run(dt: float, args, tmp: Path):
    log = tmp / f"log_{dt!r}.txt"
    env = dict(os.environ)
    if args.plugin:
        env["LD_PRELOAD"] = args.plugin
    cmd = [args.binary, "-in", str(EXAMPLES / "drum.in"), "-var", "dir", str(EXAMPLES), "-var", "dt", repr(dt),
           "-var", "time", repr(args.time), "-var", "layers", "3", "-var", "rolling", args.rolling,
           "-var", "mur", repr(args.mur), "-log", str(log),
           "-screen", str(tmp / f"screen_{dt!r}.txt")]
    proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
    lines = log.read_text().splitlines() if log.exists() else []
    if proc.returncode != 0:
        sys.exit(f"dt {dt}: liggghts failed ({proc.returncode}):\n" + "\n".join(lines[-20:]) + proc.stdout[-2000:])
    rows = []
    for r in thermo_rows(lines, block="last"):  # the run after `run 0`
        rows.append({"time": r["Step"] * dt, "work": r["led[8]"], "rolling": r["led[9]"], "residual": r["residual"],
                     "scale": r["total"] - r["residual"] + r["led[8]"]})
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--plugin", default=str(REPO / "build/lib/libdemv_liggghts.so"))
    ap.add_argument("--binary", default="liggghts")
    ap.add_argument("--dt", type=float, default=5.0e-6)
    ap.add_argument("--time", type=float, default=0.1)
    ap.add_argument("--min-ratio", type=float, default=3.0)
    ap.add_argument("--rolling", default="off", choices=["off", "cdt", "epsd2"])
    ap.add_argument("--mur", type=float, default=0.05)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="demv_drum_") as tmp:
        coarse = run(args.dt, args, Path(tmp))
        fine = run(0.5 * args.dt, args, Path(tmp))
    failed = []
    print(f"drum, 684 spheres, {args.time} s, rolling_friction {args.rolling}: residual / (E0 + work_by_walls) "
          f"at dt = {args.dt} and dt/2")
    print(f"  {'t [s]':>8} {'work_by_walls [J]':>18} {'dt':>12} {'dt/2':>12} {'ratio':>8}")
    if len(coarse) != len(fine):
        sys.exit(f"{len(coarse)} thermo lines at dt, {len(fine)} at dt/2")
    for c, f in zip(coarse, fine):
        if abs(c["time"] - f["time"]) > 1e-9 * args.time:
            sys.exit(f"thermo times differ: {c['time']} and {f['time']}")
        rc, rf = c["residual"] / c["scale"], f["residual"] / f["scale"]
        ratio = abs(rc / rf) if rf != 0.0 else float("inf")
        bad = abs(rc) > 1e-12 and not abs(rf) < abs(rc)
        print(f"  {c['time']:8.4f} {c['work']:18.9e} {rc:+12.4e} {rf:+12.4e} {ratio:8.3f}{'  FAIL' if bad else ''}")
        if bad:
            failed.append(f"t = {c['time']}")
    end_ratio = abs(coarse[-1]["residual"] / fine[-1]["residual"])
    if not coarse[-1]["work"] > 0.0:
        failed.append("work_by_walls not > 0")
    if args.rolling != "off":
        print(f"  diss_rolling at the end: {coarse[-1]['rolling']:.6e} J (dt), {fine[-1]['rolling']:.6e} J (dt/2)")
        if not coarse[-1]["rolling"] > 0.0:
            failed.append("diss_rolling not > 0")
    ok = end_ratio >= args.min_ratio
    print(f"  at the end |residual(dt)| / |residual(dt/2)| = {end_ratio:.3f} (>= {args.min_ratio}){'' if ok else '  FAIL'}")
    if not ok:
        failed.append("end ratio")
    print("FAILED: " + ", ".join(failed) if failed else "all checks pass")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
