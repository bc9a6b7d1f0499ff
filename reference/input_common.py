"""What both input generators share: the script's skeleton (set-up, box, neighbour
settings, atoms, gravity, integrator, dumps, thermo, run), the box, the neighbour
skin, walls as axis planes, file names. Each code's module says in a Dialect
what it writes its own way."""
import math
from dataclasses import dataclass
from typing import Callable, List

from harness.core.errors import HarnessError

from .exact_inputs import num

ATOMS_DUMP = "atoms.dump"
PAIRS_DUMP = "pairs.dump"
LOG_FILE = "log.txt"
SCREEN_FILE = "screen.txt"
INPUT_FILE = "in.reference"

TRAJECTORY_COLUMNS = ["x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz",
                      "fx", "fy", "fz", "tqx", "tqy", "tqz"]


@dataclass
class AxisPlane:
    axis: int  # 0, 1, 2
    name: str  # xplane | yplane | zplane
    position: float
    sign: int  # +1: the domain is on the positive side (normal +axis)


def axis_plane(wall) -> AxisPlane:
    """A case wall as an axis-aligned plane; anything else is not offered by the reference codes' primitives."""
    n = wall.normal
    for axis in range(3):
        others = [n[k] for k in range(3) if k != axis]
        if abs(n[axis]) == 1.0 and all(v == 0.0 for v in others):
            return AxisPlane(axis, "xyz"[axis] + "plane", wall.point[axis], 1 if n[axis] > 0 else -1)
    raise HarnessError(f"wall {wall.index}: normal {n} is not along x, y or z; the reference adapters drive "
                       "LIGGGHTS/LAMMPS primitive planes (xplane/yplane/zplane) only")


def run_box(case):
    """(lo, hi) of the initial box: the particles and walls plus two radii.

    The boundary is shrink-wrapped with this box as its minimum (`m m m`): it grows with
    the particles, so none is ever lost, and it never becomes larger than they need
    (a box sized for the whole run can exceed the codes' limit on neighbour bins).
    """
    rmax = max(p.radius for p in case.particles)
    margin = 2.0 * rmax + neighbor_skin(case)
    lo = [min(p.position[k] for p in case.particles) - margin for k in range(3)]
    hi = [max(p.position[k] for p in case.particles) + margin for k in range(3)]
    for w in case.walls:
        plane = axis_plane(w)
        lo[plane.axis] = min(lo[plane.axis], plane.position - margin)
        hi[plane.axis] = max(hi[plane.axis], plane.position + margin)
    return lo, hi


def neighbor_style(case) -> str:
    """N^2 neighbour search for few particles (no bins: any box size is fine), bins for many."""
    return "nsq" if len(case.particles) <= 1000 else "bin"


def neighbor_skin(case) -> float:
    return 0.25 * min(p.radius for p in case.particles)


def gravity_magnitude(case) -> float:
    return math.sqrt(sum(c * c for c in case.gravity))


def command(name: str, args: str, pad: bool = True) -> str:
    """One input line: the command padded to 16 columns (or followed by one space) and its arguments."""
    return f"{name:<15} {args}" if pad else f"{name} {args}"


@dataclass
class Dialect:
    """What a code's input script says its own way; `script` writes the rest once."""
    title: str                     # the first comment line
    setup: List[tuple]             # (command, arguments) after `units si`: atom style, atom modify, ...
    communicate: tuple             # (command, arguments): ghost atoms carry velocities
    ntypes: int
    pad: bool                      # pad the commands after the set-up block too
    contact: List[str]             # the comment and lines of the contact model (pair style, coefficients)
    particle_type: List[int]       # atom type of each particle
    size_in_one_set: bool          # `set atom N diameter D density R` in one line (else two)
    omega: Callable[[list], str]   # the `set atom N ...` arguments of an angular velocity
    walls: List[str]               # the comment and lines of the walls (empty without walls)
    dump_comment: str
    atom_columns: List[str]        # of the per-atom dump
    atom_format: str               # the per-atom dump's number format (`dump_modify d sort id format ...`)
    pair_dump: List[str]           # computes and dump of the pairs
    thermo: List[str]              # computes and thermo_style
    bins: bool = False             # bins in the neighbour search whatever the particle count (LIGGGHTS' mesh walls)


def script(case, d: Dialect) -> str:
    """The input script of a case: every step dumped (the ledger needs every step), one `run`."""
    def cmd(name, args):
        return command(name, args, d.pad)

    lo, hi = run_box(case)
    out = [d.title, command("units", "si")]
    out += [command(name, args) for name, args in d.setup]
    out += [
        command("boundary", "m m m"),
        command("newton", "off"),
        command(*d.communicate),
        command("region", f"domain block {num(lo[0])} {num(hi[0])} {num(lo[1])} {num(hi[1])} {num(lo[2])} "
                          f"{num(hi[2])} units box"),
        command("create_box", f"{d.ntypes} domain"),
        command("neighbor", f"{num(neighbor_skin(case))} {'bin' if d.bins else neighbor_style(case)}"),
        command("neigh_modify", "delay 0 every 1 check yes"),
        "",
    ]
    out += d.contact
    out += [cmd("timestep", num(case.dt)), "", "# particles: atom id = position in the case's list + 1"]
    for p in case.particles:
        x = p.position
        out.append(cmd("create_atoms", f"{d.particle_type[p.index]} single {num(x[0])} {num(x[1])} {num(x[2])} "
                                       "units box"))
    for p in case.particles:
        size = [f"diameter {num(2.0 * p.radius)}", f"density {num(case.materials[p.material].density)}"]
        v = p.velocity
        sets = ([" ".join(size)] if d.size_in_one_set else size) + \
            [f"mass {num(p.mass)}", f"vx {num(v[0])} vy {num(v[1])} vz {num(v[2])}", d.omega(p.angular_velocity)]
        out += [cmd("set", f"atom {p.index + 1} {s}") for s in sets]
    if d.walls:
        out += [""] + d.walls
    g = gravity_magnitude(case)
    if g > 0.0:
        gv = case.gravity
        out.append(cmd("fix", f"grav all gravity {num(g)} vector {num(gv[0])} {num(gv[1])} {num(gv[2])}"))
    out += [
        cmd("fix", "integr all nve/sphere"),
        "",
        d.dump_comment,
        cmd("dump", f"d all custom 1 {ATOMS_DUMP} " + " ".join(d.atom_columns)),
        cmd("dump_modify", f"d sort id format {d.atom_format}"),
    ]
    out += d.pair_dump + d.thermo
    out += [cmd("thermo", str(max(case.steps // 10, 1))), cmd("run", str(case.steps)), ""]
    return "\n".join(out)
