"""`tangential proposed` in the stock LIGGGHTS with the plugin preloaded: the
syntax of the issue (pair style, primitive and mesh walls, the settings) runs,
and what is not supported is refused with a LIGGGHTS error naming it.

    /usr/bin/python3 model/liggghts/tests/syntax.py [--plugin build/lib/libdemv_liggghts.so] [--binary liggghts]
"""
import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

HEAD = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block -0.01 0.01 -0.01 0.01 -0.001 0.01 units box
create_box 2 box
neighbor 0.0002 bin
fix m1 all property/global youngsModulus peratomtype 5.0e7 5.0e7
fix m2 all property/global poissonsRatio peratomtype 0.25 0.25
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.6 0.6 0.6 0.6
fix m4 all property/global coefficientFriction peratomtypepair 2 0.4 0.4 0.4 0.4
fix m5 all property/global kn peratomtypepair 2 1e3 1e3 1e3 1e3
fix m6 all property/global kt peratomtypepair 2 5e2 5e2 5e2 5e2
fix m7 all property/global gamman_abs peratomtypepair 2 1e-3 1e-3 1e-3 1e-3
fix m8 all property/global gammat_abs peratomtypepair 2 1e-3 1e-3 1e-3 1e-3
fix m9 all property/global cohesionEnergyDensity peratomtypepair 2 1.0 1.0 1.0 1.0
fix m10 all property/global coefficientRollingFriction peratomtypepair 2 0.1 0.1 0.1 0.1
fix m11 all property/global gamman peratomtypepair 2 1e-3 1e-3 1e-3 1e-3
fix m12 all property/global gammat peratomtypepair 2 1e-3 1e-3 1e-3 1e-3
"""
TAIL = """create_atoms 1 single 0.0 0.0 0.0015 units box
create_atoms 1 single 0.0005 0.0 0.0035 units box
set type 1 diameter 0.002 density 2500
velocity all set 0.1 0.0 -0.5 units box
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix integr all nve/sphere
timestep 5.0e-6
run 2000
"""
STL = """solid plane
facet normal 0 0 1
outer loop
vertex -0.01 -0.01 0
vertex 0.01 -0.01 0
vertex 0.01 0.01 0
endloop
endfacet
facet normal 0 0 1
outer loop
vertex -0.01 -0.01 0
vertex 0.01 0.01 0
vertex -0.01 0.01 0
endloop
endfacet
endsolid plane
"""

LEDGER = ("compute led all reduce sum f_demv_pe_normal f_demv_pe_tangential f_demv_coupling f_demv_diss_normal "
          "f_demv_diss_tangential f_demv_diss_friction f_demv_lost_at_separation\n"
          "thermo_style custom step atoms ke c_led[1] c_led[4] c_led[6]\nthermo 500\n")

CASES = [
    # (name, contact lines, expected: None = runs, else a text the error must contain)
    ("pair hertz, primitive wall, ledger",
     "pair_style gran model hertz tangential proposed energy_ledger on\npair_coeff * *\n"
     "fix w all wall/gran model hertz tangential proposed primitive type 2 zplane 0.0 energy_ledger on\n" + LEDGER,
     None),
    ("pair hooke/stiffness, total check, mesh wall",
     "pair_style gran model hooke/stiffness tangential proposed absolute_damping on coulomb_check_total on\n"
     "pair_coeff * *\nfix plane all mesh/surface file plane.stl type 2\n"
     "fix w all wall/gran model hooke/stiffness tangential proposed mesh n_meshes 1 meshes plane "
     "absolute_damping on coulomb_check_total on\n", None),
    ("pair hertz/stiffness, mesh wall, ledger",
     "pair_style gran model hertz/stiffness tangential proposed energy_ledger on\npair_coeff * *\n"
     "fix plane all mesh/surface file plane.stl type 2\n"
     "fix w all wall/gran model hertz/stiffness tangential proposed mesh n_meshes 1 meshes plane energy_ledger on\n"
     + LEDGER, None),
    ("cohesion refused", "pair_style gran model hertz tangential proposed cohesion sjkr\npair_coeff * *\n",
     "'cohesion sjkr'"),
    ("rolling friction other than cdt, epsd2 refused",
     "pair_style gran model hertz tangential proposed rolling_friction epsd\npair_coeff * *\n",
     "'rolling_friction epsd'"),
    ("rolling friction refused by a model without a keyword of its own",
     "pair_style gran model hertz tangential demv/liggghts_history rolling_friction cdt\npair_coeff * *\n",
     "'rolling_friction cdt'"),
    ("normal model refused", "pair_style gran model hooke/hysteresis tangential proposed\npair_coeff * *\n",
     "'model hooke/hysteresis'"),
    ("wall refused",
     "pair_style gran model hertz tangential proposed\npair_coeff * *\n"
     "fix w all wall/gran model hertz tangential proposed cohesion sjkr primitive type 2 zplane 0.0\n",
     "'cohesion sjkr'"),
    ("unknown setting refused",
     "pair_style gran model hertz tangential proposed energy_ledger maybe\npair_coeff * *\n", "energy_ledger"),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--plugin", default="build/lib/libdemv_liggghts.so")
    ap.add_argument("--binary", default="liggghts")
    args = ap.parse_args()
    env = dict(os.environ, LD_PRELOAD=str(Path(args.plugin).resolve()), OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    failed = 0
    with tempfile.TemporaryDirectory(prefix="demv_syntax_") as tmp:
        d = Path(tmp)
        (d / "plane.stl").write_text(STL)
        for k, (name, contact, expect) in enumerate(CASES):
            (d / "in.test").write_text(HEAD + contact + TAIL)
            screen = d / f"screen{k}.txt"
            proc = subprocess.run([args.binary, "-in", "in.test", "-log", "none", "-screen", screen.name], cwd=d,
                                  env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            out = (screen.read_text(errors="replace") if screen.exists() else "") + proc.stdout
            if expect is None:
                ok = proc.returncode == 0 and "Loop time" in out
            else:
                errors = [ln for ln in out.splitlines() if "ERROR" in ln]
                ok = proc.returncode != 0 and any(expect in ln for ln in errors)
            first_error = next((ln for ln in out.splitlines() if "ERROR" in ln), "")
            print(f"{'pass' if ok else 'FAIL'}: {name}" + (f"  [{first_error.strip()}]" if first_error else ""))
            if not ok:
                failed += 1
                print("\n".join("    " + ln for ln in out.splitlines()[-15:]))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
