"""The inputs of a benchmark run (`harness bench`) on LIGGGHTS 3.8.0 and LAMMPS 29Sep2021: a data file
and an input script for a bed in a box (cases/bench), written for speed, not for the replay.

Unlike liggghts_input.py / lammps_input.py (every step dumped, a box shrink-wrapped around a few
particles) these take the case's `domain` (box and periodic axes: `boundary p p f`), read the particles
from a data file (`read_data`), dump nothing during the run and sample the physics only every
`thermo_every` steps:

  thermo  step, atoms, c_ke (translational kinetic energy, `compute ke`), c_erot (`compute
          erotate/sphere`), v_npair (touching pairs: `compute contact/atom` summed over the atoms,
          halved) and v_nwall (atoms touching a wall plane: centre closer than the radius, an
          atom-style variable summed over the atoms; the radius is the bed's one);
  after the run (outside the loop time)  `write_dump ... final.dump`: id x y z of every atom.

The contact parameters are the ones of the verification runs (parameter_mapping.py: LIGGGHTS `model
hertz tangential history`; LAMMPS `hertz/material ... damping tsuji ... tangential mindlin`, constants
chosen to match LIGGGHTS' damping); the neighbour settings are those of the native run: bins with the
case's skin (neighbor.skin or 0.1 x the largest diameter), rebuilt when a particle has moved half of it.
With more than one rank the box is split along x only (`processors * 1 1`: a flat bed has all its atoms
in the lower part of a tall box).
"""
import dataclasses
import math
from typing import List, Tuple

from harness.core.errors import HarnessError

from . import liggghts_input
from .input_common import axis_plane, gravity_magnitude
from .parameter_mapping import lammps_mapping, liggghts_mapping, num

DATA_FILE = "bed.data"
INPUT_FILE = "in.bench"
LOG_FILE = "log.txt"
SCREEN_FILE = "screen.txt"
FINAL_DUMP = "final.dump"
THERMO_COLUMNS = ["Step", "Atoms", "c_ke", "c_erot", "v_npair", "v_nwall"]


def domain_of(case) -> Tuple[List[float], List[float], List[bool]]:
    d = case.case.get("domain") if isinstance(case.case, dict) else None
    if not d:
        raise HarnessError(f"case '{case.name}': a benchmark scene needs a domain (box and periodic axes)")
    return [float(v) for v in d["lo"]], [float(v) for v in d["hi"]], [bool(v) for v in d["periodic"]]


def skin_of(case) -> float:
    n = case.case.get("neighbor") or {}
    if n.get("skin") is not None:
        return float(n["skin"])
    return 0.1 * 2.0 * max(p.radius for p in case.particles)


def _without_domain(case):
    """The case as the contact-parameter mapping reads it: the mapping refuses a domain because the
    verification adapters have no box; the contact parameters do not depend on it and this module
    writes the box itself."""
    return dataclasses.replace(case, case={k: v for k, v in case.case.items() if k != "domain"})


def bed_radius(case) -> float:
    radii = {p.radius for p in case.particles}
    if len(radii) != 1:
        raise HarnessError(f"case '{case.name}': the benchmark inputs count wall contacts with one radius; the "
                           f"bed has {len(radii)} different radii")
    return radii.pop()


def data_file(case, particle_type: List[int], ntypes: int, title: str, atoms_comment: str) -> str:
    """A data file: Atoms (id type diameter density x y z), then Velocities (id vx vy vz wx wy wz)."""
    lo, hi, _ = domain_of(case)
    out = [title, "", f"{len(case.particles)} atoms", f"{ntypes} atom types", ""]
    for k, name in enumerate("xyz"):
        out.append(f"{num(lo[k])} {num(hi[k])} {name}lo {name}hi")
    out += ["", "Atoms" + (f" # {atoms_comment}" if atoms_comment else ""), ""]
    for p in case.particles:
        rho = case.materials[p.material].density
        x = p.position
        out.append(f"{p.id} {particle_type[p.index]} {num(2.0 * p.radius)} {num(rho)} {num(x[0])} {num(x[1])} "
                   f"{num(x[2])}")
    out += ["", "Velocities", ""]
    for p in case.particles:
        v, w = p.velocity, p.angular_velocity
        out.append(f"{p.id} {num(v[0])} {num(v[1])} {num(v[2])} {num(w[0])} {num(w[1])} {num(w[2])}")
    return "\n".join(out) + "\n"


def _wall_variable(case) -> List[str]:
    """v_nwall: atoms whose centre is closer to a wall plane than the radius."""
    r = bed_radius(case)
    terms = []
    for w in case.walls:
        plane = axis_plane(w)
        c = "xyz"[plane.axis]
        terms.append(f"({c}<{num(plane.position + r)})" if plane.sign > 0 else f"({c}>{num(plane.position - r)})")
    expr = "+".join(terms) if terms else "0"
    return [f'variable wc atom "{expr}"', "compute wcs all reduce sum v_wc", "variable nwall equal c_wcs"]


def boundary_of(case) -> str:
    return " ".join("p" if p else "f" for p in domain_of(case)[2])


def _physics_lines(case, thermo_every: int) -> List[str]:
    return ["compute ke all ke", "compute erot all erotate/sphere", "compute cn all contact/atom",
            "compute cns all reduce sum c_cn", "variable npair equal c_cns/2"] + _wall_variable(case) + [
        "thermo_style custom step atoms c_ke c_erot v_npair v_nwall",
        "thermo_modify norm no format float %.16g",
        f"thermo {thermo_every}"]


def _gravity(case) -> List[str]:
    g = gravity_magnitude(case)
    if g == 0.0:
        return []
    gv = [c / g for c in case.gravity]
    return [f"fix grav all gravity {num(g)} vector {num(gv[0])} {num(gv[1])} {num(gv[2])}"]


def liggghts(case, steps: int, thermo_every: int, ledger: bool = False) -> Tuple[str, str]:
    """(data file, input script) for LIGGGHTS, `tangential history` (case model liggghts_history) or
    `tangential proposed` (case model proposed: the plugin of model/liggghts, preloaded by the caller)
    with `energy_ledger` on when `ledger`."""
    mapping = liggghts_mapping(_without_domain(case))
    nt = len(mapping.types)
    boundary = boundary_of(case)
    pairs = [(k, v) for k, v in mapping.settings if k != "energy_ledger"]
    if mapping.tangential == "proposed":
        pairs.append(("energy_ledger", "on" if ledger else "off"))
    settings = " ".join(f"{k} {v}" for k, v in pairs)
    model = f"model {mapping.model} tangential {mapping.tangential}"
    lines = [f"# LIGGGHTS 3.8.0 benchmark input generated by reference/bench_inputs.py from case '{case.name}'",
             "units si"]
    if mapping.hard_particles:
        lines.append("hard_particles yes")
    lines += ["atom_style granular", "atom_modify map array", f"boundary {boundary}", "newton off",
              "communicate single vel yes", "processors * 1 1", f"read_data {DATA_FILE}",
              f"neighbor {num(skin_of(case))} bin", "neigh_modify delay 0 every 1 check yes", ""]
    lines += liggghts_input.material_fixes(mapping)
    lines += [f"pair_style gran {model} {settings}", "pair_coeff * *", f"timestep {num(case.dt)}"]
    for w in case.walls:
        plane = axis_plane(w)
        lines.append(f"fix w{w.index} all wall/gran {model} primitive type {mapping.wall_type[w.index]} "
                     f"{plane.name} {num(plane.position)} {settings}")
    lines += _gravity(case) + ["fix integr all nve/sphere", ""] + _physics_lines(case, thermo_every)
    lines += [f"run {steps}",
              f'write_dump all custom {FINAL_DUMP} id x y z modify sort id format "%d %.16e %.16e %.16e"', ""]
    particle_type = mapping.particle_type
    data = data_file(case, particle_type, nt, f"LIGGGHTS data file of case '{case.name}' "
                                              "(reference/bench_inputs.py)", "")
    return data, "\n".join(lines)


def lammps(case, steps: int, thermo_every: int) -> Tuple[str, str]:
    """(data file, input script) for LAMMPS `pair_style granular` (the case's tangential model: one of the
    LAMMPS replicas, e.g. lammps_mindlin)."""
    mapping = lammps_mapping(_without_domain(case))
    boundary = boundary_of(case)
    lines = [f"# LAMMPS 29Sep2021 benchmark input generated by reference/bench_inputs.py from case '{case.name}'",
             "units si", "atom_style sphere", "atom_modify map array", f"boundary {boundary}", "newton off",
             "comm_modify vel yes", "processors * 1 1", f"read_data {DATA_FILE}",
             f"neighbor {num(skin_of(case))} bin", "neigh_modify delay 0 every 1 check yes", "",
             "pair_style granular"]
    lines += [f"pair_coeff {a} {b} {text}" for (a, b), text in sorted(mapping.pair_coeffs.items())]
    lines.append(f"timestep {num(case.dt)}")
    groups = sorted({wf.material for wf in mapping.wall_fixes})
    lines += [f"group mat{m} type {m + 1}" for m in groups]
    for wf in mapping.wall_fixes:
        plane = axis_plane(case.walls[wf.wall])
        bounds = f"{num(plane.position)} NULL" if plane.sign > 0 else f"NULL {num(plane.position)}"
        lines.append(f"fix w{wf.wall}_{wf.material} mat{wf.material} wall/gran granular {wf.model} {plane.name} "
                     f"{bounds}")
    lines += _gravity(case) + ["fix integr all nve/sphere", ""] + _physics_lines(case, thermo_every)
    lines += [f"run {steps}",
              f"write_dump all custom {FINAL_DUMP} id x y z modify sort id format float %.16e", ""]
    data = data_file(case, mapping.particle_type, mapping.ntypes,
                     f"LAMMPS data file of case '{case.name}' (reference/bench_inputs.py)", "sphere")
    return data, "\n".join(lines)


def thermo_every_for(steps: int, samples: int = 20) -> int:
    """The sampling interval: about `samples` samples over the run (at least every step of a short run)."""
    return max(1, int(math.ceil(steps / samples)))
