"""What both input generators share: the box, the neighbour skin, walls as axis planes, file names."""
import math
from dataclasses import dataclass

from harness.core.errors import HarnessError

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
