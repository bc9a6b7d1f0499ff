"""The plugin's `demv_work_by_walls` on a belt (MODEL.md §7.8), against the
analytical result: a solid sphere set at rest on a plane moving in itself at U
slips, then rolls at v = 2U/7, R w = 5U/7, and the belt has done W = 2/7 m U^2
of work, KE = W/2, whatever the normal force did meanwhile (cases/belt_sphere_hooke.yaml:
R = 1 mm, glass, hooke kn = 1e3 N/m, e = 0.5, mu = 0.3, dt = 5e-6 s). Stock
LIGGGHTS with the plugin preloaded, `tangential proposed energy_ledger on`:

  case   the case: primitive zplane with `shear x U`, the sphere set at rest at
         its equilibrium overlap, 4000 steps
  and dropped from 0.1 mm above the plane (it bounces a few times, so its
  contact also separates from the moving wall; no contact at the set-up pass),
  8000 steps, on
  shear  the primitive zplane with `shear x U`
  mesh   a mesh square moved in its plane by `fix move/mesh ... linear U 0 0`
  rest   the primitive plane at rest, the sphere moving at -U: the belt's run
         in the belt's frame

and each belt once more in its own frame, `rest`: the primitive plane at rest,
the sphere moving at -U from the start.

Checks:
  - case: v/U, R w/U, W/(m U^2), (ke + ke_rot)/W against 2/7, -5/7, 2/7, 1/2 to
    --tolerance (default 1e-3; the analytical values hold for a sphere that
    stays in contact, not exactly through the bounces of the dropped runs);
  - every belt: W = m U (v_x(end) - v_x(0)) to 1e-9 relative: velocity Verlet's
    kicks sum the force by the same trapezoid, so the booked work of F . U is the
    momentum the belt gave times U;
  - every belt against its run at rest: the contact's own terms (pe_normal,
    pe_tangential, coupling, diss_normal, diss_tangential, diss_friction,
    lost_at_separation) and the residual of the balance (total - total(0),
    total = ke + ke_rot + pe_grav + the seven ledger terms - work_by_walls)
    equal at every thermo step to 1e-9 of W: the contact sees only the velocity
    relative to the wall, the ledger books its dampers and separations with that
    velocity too, and work_by_walls is what the change of frame moves;
  - at rest work_by_walls is exactly 0 at every thermo step;
  - the residual itself within --balance-tolerance (default 5e-4) of E0 + W
    (the start at rest on a moving belt is a jump of the relative velocity:
    measured 1.7e-4 of W, the same as that start on a wall at rest).

    /usr/bin/python3 model/liggghts/tests/belt_work.py [--plugin build/lib/libdemv_liggghts.so] [--binary liggghts]
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from thermo_log import thermo_rows

R = 1.0e-3
DENSITY = 2500.0
MASS = DENSITY * 4.0 / 3.0 * math.pi * R**3
KN = 1.0e3
KT = KN * 2.0 / 7.0
E_REST = 0.5
G = 9.81
U = 0.05
DT = 5.0e-6
STEPS = 4000
Z0 = R - MASS * G / KN  # at the equilibrium overlap
LN_E = math.log(E_REST)
GAMMA_N = -2.0 * LN_E * math.sqrt(MASS * KN) / math.sqrt(math.pi**2 + LN_E**2)
GAMMA_T = 0.5 * GAMMA_N
DROP = 1.0e-4
TERMS = ["pe_normal", "pe_tangential", "coupling", "diss_normal", "diss_tangential", "diss_friction",
         "lost_at_separation", "work_by_walls"]
CONTACT_TERMS = TERMS[:7]

STL = """solid belt
facet normal 0 0 1
outer loop
vertex -0.05 -0.05 0
vertex 0.05 -0.05 0
vertex 0.05 0.05 0
endloop
endfacet
facet normal 0 0 1
outer loop
vertex -0.05 -0.05 0
vertex 0.05 0.05 0
vertex -0.05 0.05 0
endloop
endfacet
endsolid belt
"""


def script(wall: str, drop: bool) -> str:
    model = "model hooke/stiffness tangential proposed"
    settings = "absolute_damping on tangential_damping on limitForce off energy_ledger on"
    if wall == "shear":
        walls = [f"fix belt all wall/gran {model} primitive type 2 zplane 0.0 shear x {U!r} {settings}"]
    elif wall == "mesh":
        walls = ["fix plane all mesh/surface file belt.stl type 2",
                 f"fix belt all wall/gran {model} mesh n_meshes 1 meshes plane {settings}",
                 f"fix move all move/mesh mesh plane linear {U!r} 0.0 0.0"]
    else:
        walls = [f"fix belt all wall/gran {model} primitive type 2 zplane 0.0 {settings}"]
    v0 = -U if wall == "rest" else 0.0
    z = R + DROP if drop else Z0
    steps = 2 * STEPS if drop else STEPS
    terms = " ".join(f"f_demv_{t}" for t in TERMS)
    cols = " ".join(f"c_led[{k}]" for k in range(1, len(TERMS) + 1))
    pair = lambda name, v: f"fix {name} all property/global {name} peratomtypepair 2 {v!r} {v!r} {v!r} {v!r}"
    lines = [
        "atom_style granular", "atom_modify map array", "boundary f f f", "newton off",
        "communicate single vel yes", "units si",
        "region box block -0.06 0.06 -0.06 0.06 -0.002 0.01 units box", "create_box 2 box",
        "neighbor 0.0002 bin", "neigh_modify delay 0",
        "fix m1 all property/global youngsModulus peratomtype 7.0e10 7.0e10",
        "fix m2 all property/global poissonsRatio peratomtype 0.25 0.25",
        "fix m3 all property/global coefficientFriction peratomtypepair 2 0.3 0.3 0.3 0.3",
        pair("kn", KN), pair("kt", KT), pair("gamman_abs", GAMMA_N), pair("gammat_abs", GAMMA_T),
        f"pair_style gran {model} {settings}", "pair_coeff * *",
        *walls,
        # off the mesh square's diagonal (its two triangles' shared edge)
        f"create_atoms 1 single 0.01 -0.01 {z!r} units box",
        f"set type 1 diameter {2 * R!r} density {DENSITY!r}",
        f"velocity all set {v0!r} 0.0 0.0 units box",
        f"fix gravi all gravity {G!r} vector 0.0 0.0 -1.0", "fix integr all nve/sphere",
        f"timestep {DT!r}",
        "compute ke all ke", "compute rke all erotate/sphere",
        f"variable zpe atom mass*{G!r}*z", "compute pegrav all reduce sum v_zpe",
        f"compute led all reduce sum {terms}",
        "variable vx equal vx[1]", "variable wy equal omegay[1]",
        f"thermo_style custom step atoms c_ke c_rke c_pegrav v_vx v_wy {cols}",
        "thermo_modify format float %.17e norm no", f"thermo {steps // 20}",
        f"run {steps}",
    ]
    return "\n".join(lines) + "\n"


def run(wall: str, drop: bool, binary: str, plugin: str, tmp: Path):
    d = tmp / (wall + ("_drop" if drop else ""))
    d.mkdir()
    (d / "belt.stl").write_text(STL)
    (d / "in.belt").write_text(script(wall, drop))
    env = dict(os.environ)
    if plugin:
        env["LD_PRELOAD"] = plugin
    proc = subprocess.run([binary, "-in", "in.belt", "-log", "log.txt", "-screen", "screen.txt"], cwd=d, env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
    log = (d / "log.txt").read_text().splitlines()
    if proc.returncode != 0:
        sys.exit(f"{wall}: liggghts failed ({proc.returncode}):\n" + "\n".join(log[-20:]) + proc.stdout[-2000:])
    rows = thermo_rows(log)
    return [{"step": r["Step"], "ke": r["ke"], "rke": r["rke"], "pegrav": r["pegrav"], "vx": r["vx"], "wy": r["wy"],
             **{t: r[f"led[{k + 1}]"] for k, t in enumerate(TERMS)}} for r in rows]


def total(r):
    return r["ke"] + r["rke"] + r["pegrav"] + sum(r[t] for t in TERMS[:7]) - r["work_by_walls"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--plugin", default=str(Path(__file__).resolve().parents[3] / "build/lib/libdemv_liggghts.so"))
    ap.add_argument("--binary", default="liggghts")
    ap.add_argument("--tolerance", type=float, default=1e-3)
    ap.add_argument("--balance-tolerance", type=float, default=5e-4)
    args = ap.parse_args()
    w_exact = 2.0 / 7.0 * MASS * U**2
    failed = []

    def check(label, value, expected, tol):
        ok = abs(value - expected) <= tol
        print(f"  {label:<34} {value:+.9e}  expected {expected:+.9e}  |diff| {abs(value - expected):.2e}"
              f" (<= {tol:.1e}){'' if ok else '  FAIL'}")
        if not ok:
            failed.append(label)

    runs = {}
    with tempfile.TemporaryDirectory(prefix="demv_belt_") as tmp:
        for drop in (False, True):
            for wall in ("shear", "mesh", "rest") if drop else ("shear", "rest"):
                runs[(wall, drop)] = run(wall, drop, args.binary, args.plugin, Path(tmp))
    print(f"belt: m = {MASS:.6e} kg, U = {U} m/s, 2/7 m U^2 = {w_exact:.9e} J, dt = {DT} s")
    for (wall, drop), rows in runs.items():
        if wall == "rest":
            continue
        rest = runs[("rest", drop)]
        end = rows[-1]
        work = end["work_by_walls"]
        e0 = total(rows[0])
        print(f"{wall}, {'dropped' if drop else 'set at rest (the case)'}: after {int(end['step'])} steps")
        if not drop:
            check("v / U", end["vx"] / U, 2.0 / 7.0, args.tolerance)
            check("R w_y / U", R * end["wy"] / U, -5.0 / 7.0, args.tolerance)
            check("work_by_walls / (m U^2)", work / (MASS * U**2), 2.0 / 7.0, args.tolerance)
            check("(ke + ke_rot) / work_by_walls", (end["ke"] + end["rke"]) / work, 0.5, args.tolerance)
        check("work_by_walls / (m U dv_x) - 1", work / (MASS * U * (end["vx"] - rows[0]["vx"])) - 1.0, 0.0, 1e-9)
        diff = max(abs(r[t] - q[t]) for r, q in zip(rows, rest) for t in CONTACT_TERMS) / work
        check("max |contact terms - rest's| / W", diff, 0.0, 1e-9)
        diff = max(abs((total(r) - e0) - (total(q) - total(rest[0]))) for r, q in zip(rows, rest)) / work
        check("max |residual - rest's| / W", diff, 0.0, 1e-9)
        worst = max(abs(total(r) - e0) for r in rows)
        check("max |residual| / (E0 + W)", worst / (e0 + work), 0.0, args.balance_tolerance)
        print(f"  {'(max |residual| / W':<34} {worst / work:.3e})")
    for drop in (False, True):
        rest = runs[("rest", drop)]
        exact_zero = all(r["work_by_walls"] == 0.0 for r in rest)
        print(f"rest, {'dropped' if drop else 'set at rest'}: work_by_walls exactly 0 at every thermo step: "
              f"{exact_zero}{'' if exact_zero else '  FAIL'}")
        if not exact_zero:
            failed.append("rest work_by_walls")
    print("FAILED: " + ", ".join(failed) if failed else "all checks pass")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
