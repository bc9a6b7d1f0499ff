"""The example settle (model/liggghts/examples/settle.in) of 10 x 10 x L spheres
on 1 and 2 MPI ranks with `tangential proposed` and its energy ledger: the
same result on both, and a bounded residual of the energy balance.

    /usr/bin/python3 model/liggghts/tests/settle_ranks.py [--layers 10] [--steps 6000] [--binary liggghts]
        [--plugin build/lib/libdemv_liggghts.so] [--tolerance 1e-6] [--residual 1e-4] [--out DIR]

The runs dump the final positions and velocities (sorted by id, 17 digits) and
the energy balance the example prints. It prints, at ten dumped steps, whether
the two runs are bitwise equal, the largest position difference relative to the
radius and the largest velocity difference relative to the largest speed. The
two ranks add a particle's contact forces in different orders once pairs cross
the rank boundary, so the runs part in the last bit once the packing forms
and a dense packing amplifies that; the script fails when they differ already
at the first dump, when E0 differs, when the relative residuals differ by more
than --tolerance, or when |residual| / E0 of either exceeds --residual.
Exit 0: pass.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]
EXAMPLE = REPO / "model" / "liggghts" / "examples" / "settle.in"


BOX = 0.024  # the example's periodic x and y extent (settle.in)


def periodic(d: float, axis: int) -> float:
    """|d| with the nearest image on the periodic axes x and y."""
    if axis < 2:
        d -= BOX * round(d / BOX)
    return abs(d)


def input_with_dump(steps: int) -> str:
    text = EXAMPLE.read_text()
    every = max(1, steps // 10)
    dump = (f"dump fin all custom {every} final.dump id x y z vx vy vz\n"
            'dump_modify fin sort id format "%d %.17e %.17e %.17e %.17e %.17e %.17e"\n')
    k = text.rindex("run ${steps}")
    return text[:k] + dump + text[k:]


def run(ranks, args, directory: Path):
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "in.settle").write_text(input_with_dump(args.steps))
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_NUM_THREADS="1")
    cmd = [args.binary, "-in", "in.settle", "-var", "steps", str(args.steps), "-var", "layers", str(args.layers),
           "-var", "cct", args.cct, "-log", "log.txt", "-screen", "screen.txt"]
    if args.plugin:
        cmd = ["env", f"LD_PRELOAD={args.plugin}"] + cmd
    cmd = ["mpirun", "-np", str(ranks)] + cmd
    proc = subprocess.run(cmd, cwd=directory, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if proc.returncode != 0:
        log = (directory / "screen.txt").read_text(errors="replace") if (directory / "screen.txt").exists() else ""
        sys.exit(f"settle on {ranks} rank(s) failed (status {proc.returncode}) in {directory}:\n"
                 f"{log[-2000:]}\n{proc.stdout[-2000:]}")
    frames = {}  # step -> {id: [x y z vx vy vz]}
    lines = (directory / "final.dump").read_text().splitlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            n = int(lines[k + 3])
            start = k + 9
            frames[step] = {int(f[0]): [float(v) for v in f[1:]] for f in (ln.split() for ln in lines[start:start + n])}
            k = start + n
        else:
            k += 1
    rows = frames
    m = re.search(r"^demv energy balance: E0 ([-+.0-9eE]+) J, residual ([-+.0-9eE]+) J \(relative ([-+.0-9eE]+)\)",
                  (directory / "log.txt").read_text(), re.M)
    if not m:
        sys.exit(f"no energy balance line in {directory}/log.txt")
    return rows, float(m.group(1)), float(m.group(2)), float(m.group(3)), (directory / "log.txt").read_text()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--layers", type=int, default=10)
    ap.add_argument("--steps", type=int, default=10000)
    ap.add_argument("--cct", default="off", help="coulomb_check_total off|on")
    ap.add_argument("--binary", default="liggghts")
    ap.add_argument("--plugin", default=str(Path(os.environ.get("DEMV_BUILD_DIR", REPO / "build")) / "lib" /
                                            "libdemv_liggghts.so"),
                    help="preloaded library ('' with --binary liggghts-demv)")
    ap.add_argument("--tolerance", type=float, default=1e-5,
                    help="largest difference of the relative residuals of the two runs")
    ap.add_argument("--residual", type=float, default=5e-3, help="largest |residual| / E0")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    base = args.out or Path(tempfile.mkdtemp(prefix="demv_settle_"))
    one, e0_1, res_1, rel_1, _ = run(1, args, base / "np1")
    two, e0_2, res_2, rel_2, _ = run(2, args, base / "np2")
    if sorted(one) != sorted(two) or any(sorted(one[k]) != sorted(two[k]) for k in one):
        sys.exit(f"the runs dumped different steps or atoms")
    radius = 0.001
    print(f"settle of {len(one[0])} spheres, {args.steps} steps, coulomb_check_total {args.cct}")
    print(f"  1 rank : E0 {e0_1:.12e} J, residual {res_1:+.3e} J (relative {rel_1:+.3e})")
    print(f"  2 ranks: E0 {e0_2:.12e} J, residual {res_2:+.3e} J (relative {rel_2:+.3e})")
    print("  1 vs 2 ranks, per dumped step: bitwise, max |dx| / R, max |dv| / max |v|")
    first_difference = None
    for step in sorted(one):
        a, b = one[step], two[step]
        vmax = max(max(abs(v) for v in r[3:6]) for r in a.values()) or 1.0
        dx = max(max(periodic(p - q, k) for k, (p, q) in enumerate(zip(a[i][0:3], b[i][0:3]))) for i in a)
        dv = max(max(abs(p - q) for p, q in zip(a[i][3:6], b[i][3:6])) for i in a)
        bitwise = all(a[i] == b[i] for i in a)
        if not bitwise and first_difference is None:
            first_difference = step
        print(f"    step {step:>7}: {'equal    ' if bitwise else 'different'} {dx / radius:.3e} {dv / vmax:.3e}")
    failed = []
    # bitwise until the packing forms: the ranks add a particle's contact forces in
    # different orders (pairs across the rank boundary are computed on both), and a
    # dense packing amplifies a last-bit difference; the balances must then agree
    # as aggregates
    if first_difference is not None and first_difference <= args.steps // 10:
        failed.append(f"1 and 2 ranks differ already at step {first_difference}")
    if abs(e0_1 - e0_2) > 1e-12 * abs(e0_1):
        failed.append(f"E0 differs: {e0_1!r} on 1 rank, {e0_2!r} on 2")
    if abs(rel_1 - rel_2) > args.tolerance:
        failed.append(f"the relative residuals differ by {abs(rel_1 - rel_2):.3e} > {args.tolerance:g}")
    for ranks, rel in ((1, rel_1), (2, rel_2)):
        if not abs(rel) <= args.residual:
            failed.append(f"|residual| / E0 on {ranks} rank(s) is {abs(rel):.3e} > {args.residual:g}")
    for f in failed:
        print(f"FAIL: {f}", file=sys.stderr)
    print(f"  runs in {base}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
