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

The contact parameters are the ones of the verification runs (liggghts_mapping.py, lammps_mapping.py: LIGGGHTS `model
hertz tangential history`; LAMMPS `hertz/material ... damping tsuji ... tangential mindlin`, constants
chosen to match LIGGGHTS' damping); the neighbour settings are those of the native run: bins with the
case's skin (`demv resolve` "skin": neighbor.skin or the native default), rebuilt when a particle has moved half of it.
With more than one rank the box is split along x only (`processors * 1 1`: a flat bed has all its atoms
in the lower part of a tall box).

LAMMPS' specialised `pair_style gran/hertz/history` (bench model lammps_gran_hertz_history; `lammps_gran_
hertz_history` below) is a peer for speed, not a verification mapping: it has no native replica and its
damping cannot be LIGGGHTS', so its constants are chosen here (liggghts_mapping.py and lammps_mapping.py keep the exact
mappings) and its physics is judged by the bench's physics columns. What LAMMPS 29Sep2021 computes
(src/GRANULAR/pair_gran_hertz_history.cpp and fix_wall_gran.cpp `hertz_history`; doc/src/pair_gran.rst
and fix_wall_gran.rst), with a = sqrt(R* delta), R* = R_i R_j / (R_i + R_j) for a pair and R (the
sphere's radius) for a flat wall, m* = m_i m_j / (m_i + m_j) for a pair and m_i for a wall:

  F_n = a (Kn delta - m* gamma_n v_n)       (ccel = [Kn delta / r - m* gamma_n v_n / r^2] a)
  F_t = -a (Kt s + m* gamma_t v_t)          (s: the tangential displacement, summed v_t dt and projected
                                             onto the contact plane each step)
  |F_t| <= xmu |F_n|                        (F_n with its damping term; s rescaled when it slides)

Kn, Kt in pressure units (divided by nktv2p = 1 in `units si`), gamma_n, gamma_t in 1/(s m); dampflag 1
keeps the tangential damping; `limit_damping` (pair and wall fix) sets F_n to 0 where it would pull.
Against the case's Hertz law with LIGGGHTS damping (liggghts_mapping.py: k_n = 4/3 E* a, k_t = 8 G* a,
gamma_n = -2 sqrt(5/6) beta sqrt(2 E* a m*), gamma_t = r_t gamma_n):

  Kn = 4/3 E*                exact: the same Hertz force (pair_gran.rst: Kn = 4G/(3(1-nu)) = 4/3 E* for
                             one material); the wall fix takes the E* of the sphere-wall pair
  Kt = kappa 8 G*            exact: the same tangential stiffness k_t = 8 G* a (pair_gran.rst: Kt =
                             4G/(2-nu) = 8 G* for one material)
  xmu = mu, dampflag = 1, limit_damping when contact.limit_force
  gamma_n                    APPROXIMATE. The viscous coefficient is m* gamma_n a, proportional to
                             delta^(1/2), where LIGGGHTS' is proportional to delta^(1/4): no constant
                             gamma_n gives e at every impact speed (with gran/hertz/history 1 - e grows
                             with the speed). gamma_n is chosen so that a head-on collision whose
                             largest overlap is the bed's typical overlap delta_typ rebounds with the
                             case's e: m* delta'' = -Kn sqrt(R*) delta^(3/2) - m* gamma_n sqrt(R*)
                             delta^(1/2) delta' in units of the undamped largest overlap delta_0 and
                             time (m* / (Kn sqrt(R*) delta_0^(1/2)))^(1/2) is x'' = -x^(3/2) - zeta
                             x^(1/2) x', x(0) = 0, x'(0) = sqrt(4/5), with zeta = gamma_n (R* delta_0)^(1/4)
                             sqrt(m* / Kn); zeta_e (e = 0.9: 0.0943) and the largest x, x_m (0.9595), are
                             solved once (RK4, bisection: `restitution_zeta`), then delta_0 = delta_typ /
                             x_m and gamma_n = zeta_e / ((R* delta_0)^(1/4) sqrt(m* / Kn)). Against the
                             case's law the viscous coefficient of a contact at overlap delta is
                             (delta / delta_typ)^(1/4) times the one that gives the same e at delta_typ.
  delta_typ                  the median overlap of the bed's touching pairs at the start (pairs:
                             harness.bench.beds.pair_overlaps, periodic images; a wall: the spheres
                             touching it); with no such contact (a scene that starts apart, e.g.
                             collapse_10k) the largest overlap of an undamped Hertz impact at the root
                             mean square of the spheres' speeds, (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
  gamma_t = r_t gamma_n      the case's ratio r_t = gamma_t / gamma_n (tangential_damping_ratio or
                             sqrt(kappa 8 G* / (2 E*)), as reference/mapping.py), so the tangential
                             damping is as approximate as the normal one

gran/hertz/history has one set of constants for every pair: the bed must have one particle material and
one radius. The wall fix has its own constants (its E*, G*, m* = m, R* = R and its own delta_typ).
"""
import dataclasses
import functools
import math
from typing import List, Tuple

import numpy as np

from harness.bench import beds
from harness.core.errors import HarnessError

from . import liggghts_input
from .input_common import axis_plane, gravity_magnitude
from .exact_inputs import num
from .lammps_mapping import lammps_mapping
from .liggghts_mapping import liggghts_mapping
from .mapping import tangential_damping_ratio as damping_ratio

DATA_FILE = "bed.data"
INPUT_FILE = "in.bench"
LOG_FILE = "log.txt"
SCREEN_FILE = "screen.txt"
FINAL_DUMP = "final.dump"
THERMO_COLUMNS = ["Step", "Atoms", "c_ke", "c_erot", "v_npair", "v_nwall"]
#: the bench's model name of LAMMPS `pair_style gran/hertz/history` (bench.csv `model`; a contract)
GRAN_HERTZ_HISTORY = "lammps_gran_hertz_history"
#: what bench.md says of the gran/hertz/history rows (the formulas: this module's docstring)
GRAN_HERTZ_HISTORY_NOTE = (
    "`lammps_gran_hertz_history` is LAMMPS' specialised `pair_style gran/hertz/history` with `fix wall/gran "
    "hertz/history`, a peer for speed whose physics is approximately the case's (reference/bench_inputs.py): "
    "Kn = 4/3 E* and Kt = 8 G* give the same Hertz force and tangential stiffness, xmu = mu, but its "
    "damping m* gamma_n sqrt(R* delta) grows as delta^(1/2) where LIGGGHTS' grows as delta^(1/4), so "
    "gamma_n is chosen for e = 0.9 only in a head-on collision whose largest overlap is the bed's median "
    "overlap at the start (the damping of a contact at overlap delta is (delta / delta_typ)^(1/4) times "
    "that one; gamma_t = r_t gamma_n as the case). Its physics columns are compared like every run's.")


def domain_of(case) -> Tuple[List[float], List[float], List[bool]]:
    d = case.case.get("domain") if isinstance(case.case, dict) else None
    if not d:
        raise HarnessError(f"case '{case.name}': a benchmark scene needs a domain (box and periodic axes)")
    return [float(v) for v in d["lo"]], [float(v) for v in d["hi"]], [bool(v) for v in d["periodic"]]


def skin_of(case) -> float:
    """The native run's Verlet skin (`demv resolve` "skin": neighbor.skin, or the native default)."""
    if case.skin is None:
        raise HarnessError(f"case '{case.name}': `demv resolve` gave no neighbour skin: the build is older than the "
                           "harness, rebuild the project (README.md)")
    return float(case.skin)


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
    if mapping.plugin:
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


# ---- LAMMPS pair_style gran/hertz/history (approximate; the module docstring) ----------------------


@functools.lru_cache(maxsize=None)
def restitution_zeta(e: float, clip: bool = False, h: float = 1e-3) -> Tuple[float, float]:
    """(zeta_e, x_m): the damping number of x'' = -x^(3/2) - zeta x^(1/2) x' (x(0) = 0, x'(0) = sqrt(4/5):
    a Hertz impact in units of its undamped largest overlap) whose rebound speed is e times the impact
    speed, and the largest x of that collision. RK4 with step h (its error in e: below 1e-6 at 1e-3),
    the end of the contact interpolated at x = 0; bisection on zeta. clip: the force is never attractive
    (`limit_damping`)."""
    if not 0.0 < e < 1.0:
        raise HarnessError(f"gran/hertz/history damping: restitution {e!r} is not between 0 and 1")
    v0 = math.sqrt(0.8)

    def collide(zeta):
        def acc(x, v):
            x = max(x, 0.0)
            f = x ** 1.5 + zeta * math.sqrt(x) * v
            return 0.0 if clip and f < 0.0 else -f

        x, v, top = 0.0, v0, 0.0
        while True:
            k1x, k1v = v, acc(x, v)
            k2x, k2v = v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v)
            k3x, k3v = v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v)
            k4x, k4v = v + h * k3v, acc(x + h * k3x, v + h * k3v)
            xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x)
            vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
            if xn <= 0.0:
                return -(v + x / (x - xn) * (vn - v)) / v0, top
            x, v, top = xn, vn, max(top, xn)

    lo, hi = 0.0, 1.0
    while collide(hi)[0] > e:
        hi *= 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if collide(mid)[0] > e:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-12 * hi:
            break
    zeta = 0.5 * (lo + hi)
    return zeta, collide(zeta)[1]


def gamma_n_for(e: float, kn: float, r_eff: float, m_eff: float, overlap: float, clip: bool = False) -> float:
    """gamma_n of gran/hertz/history for restitution e in a head-on collision whose largest overlap is
    `overlap` (m* delta'' = -Kn sqrt(R*) delta^(3/2) - m* gamma_n sqrt(R*) delta^(1/2) delta')."""
    zeta, x_m = restitution_zeta(e, clip)
    delta0 = overlap / x_m
    return zeta / ((r_eff * delta0) ** 0.25 * math.sqrt(m_eff / kn))


def impact_overlap(kn: float, r_eff: float, m_eff: float, speed: float) -> float:
    """The largest overlap of an undamped Hertz impact at `speed`: 1/2 m* v^2 = 2/5 Kn sqrt(R*) delta^(5/2)."""
    return (5.0 * m_eff * speed * speed / (4.0 * kn * math.sqrt(r_eff))) ** 0.4


@dataclasses.dataclass
class GranConstants:
    """The constants of one gran/hertz/history contact kind (the pair style, or one wall's fix)."""
    where: str           # "pairs" | "wall K"
    kn: float            # Pa
    kt: float            # Pa
    gamman: float        # 1/(s m)
    gammat: float        # 1/(s m)
    xmu: float
    dampflag: int
    limit_damping: bool
    overlap: float       # delta_typ, m
    overlap_from: str    # how delta_typ was found
    r_eff: float
    m_eff: float

    def args(self) -> str:
        """The six arguments (and `limit_damping`) of `pair_style gran/hertz/history` / the wall fix."""
        return (f"{num(self.kn)} {num(self.kt)} {num(self.gamman)} {num(self.gammat)} {num(self.xmu)} "
                f"{self.dampflag}" + (" limit_damping" if self.limit_damping else ""))

    def note(self) -> str:
        return (f"{self.where}: Kn {self.kn:.6g} Pa, Kt {self.kt:.6g} Pa, gamma_n {self.gamman:.6g} 1/(s m), "
                f"gamma_t {self.gammat:.6g} 1/(s m), xmu {self.xmu:g}, dampflag {self.dampflag}"
                + (", limit_damping" if self.limit_damping else "")
                + f"; delta_typ {self.overlap:.4g} m ({self.overlap_from})")


def _gran_constants(case, p, where, r_eff, m_eff, overlaps, speed) -> GranConstants:
    if p.normal != "hertz" or p.damping != "liggghts":
        raise HarnessError(f"gran/hertz/history constants are derived for normal: hertz with damping: liggghts "
                           f"(the bench scenes'); this case has {p.normal} with {p.damping}")
    kn = 4.0 / 3.0 * p.youngs_eff
    if len(overlaps):
        overlap = float(np.median(overlaps))
        how = f"median of {len(overlaps)} contacts at the start"
    else:
        if not speed > 0.0:
            raise HarnessError(f"gran/hertz/history damping ({where}): no contact at the start and no motion, so "
                               "no typical overlap")
        overlap = impact_overlap(kn, r_eff, m_eff, speed)
        how = f"no contact at the start: undamped impact at the rms speed {speed:.4g} m/s"
    gamman = gamma_n_for(case.restitution, kn, r_eff, m_eff, overlap, p.limit_force)
    return GranConstants(where, kn, p.kt_over_kn * 8.0 * p.shear_eff, gamman, damping_ratio(p) * gamman,
                         float(case.friction), 1, bool(p.limit_force), overlap, how, r_eff, m_eff)


def gran_hertz_history_constants(case) -> Tuple[GranConstants, List[GranConstants]]:
    """(pair constants, one per wall) of gran/hertz/history for a bed of one material and one radius
    (the module docstring has the formulas)."""
    materials = {p.material for p in case.particles}
    if len(materials) != 1:
        raise HarnessError(f"case '{case.name}': gran/hertz/history has one set of constants for every pair; the "
                           f"bed has {len(materials)} particle materials")
    m = materials.pop()
    r = bed_radius(case)
    mass = case.particles[0].mass
    lo, hi, periodic = domain_of(case)
    x = np.array([p.position for p in case.particles], float)
    v = np.array([p.velocity for p in case.particles], float)
    speed = float(np.sqrt((v * v).sum(axis=1).mean())) if len(v) else 0.0
    lengths = [h - l for l, h in zip(lo, hi)]
    pair = _gran_constants(case, case.pair(m, m), "pairs", 0.5 * r, 0.5 * mass,
                           beds.pair_overlaps(x, r, lengths, periodic), speed)
    walls = []
    for w in case.walls:
        plane = axis_plane(w)
        gap = plane.sign * (x[:, plane.axis] - plane.position)
        walls.append(_gran_constants(case, case.pair(m, case.wall_partner(w)), f"wall {w.index}", r, mass,
                                     r - gap[gap < r], speed))
    return pair, walls


def lammps_gran_hertz_history(case, steps: int, thermo_every: int) -> Tuple[str, str, List[GranConstants]]:
    """(data file, input script, [pair constants, wall constants...]) for LAMMPS `pair_style
    gran/hertz/history` with one `fix wall/gran hertz/history` per wall (bench model
    lammps_gran_hertz_history: approximate, the module docstring)."""
    pair, walls = gran_hertz_history_constants(case)
    boundary = boundary_of(case)
    lines = [f"# LAMMPS 29Sep2021 benchmark input generated by reference/bench_inputs.py from case '{case.name}'",
             "# pair_style gran/hertz/history: approximately the case's Hertz law with LIGGGHTS damping (Kn = 4/3 E*,",
             "# Kt = kappa 8 G* exact; gamma_n for e at the typical overlap delta_typ only; gamma_t = r_t gamma_n)"]
    lines += ["# " + c.note() for c in [pair] + walls]
    lines += ["units si", "atom_style sphere", "atom_modify map array", f"boundary {boundary}", "newton off",
              "comm_modify vel yes", "processors * 1 1", f"read_data {DATA_FILE}",
              f"neighbor {num(skin_of(case))} bin", "neigh_modify delay 0 every 1 check yes", "",
              f"pair_style gran/hertz/history {pair.args()}", "pair_coeff * *", f"timestep {num(case.dt)}"]
    for w, c in zip(case.walls, walls):
        plane = axis_plane(w)
        bounds = f"{num(plane.position)} NULL" if plane.sign > 0 else f"NULL {num(plane.position)}"
        lines.append(f"fix w{w.index} all wall/gran hertz/history {c.args()} {plane.name} {bounds}")
    lines += _gravity(case) + ["fix integr all nve/sphere", ""] + _physics_lines(case, thermo_every)
    lines += [f"run {steps}",
              f"write_dump all custom {FINAL_DUMP} id x y z modify sort id format float %.16e", ""]
    data = data_file(case, [1] * len(case.particles), 1,
                     f"LAMMPS data file of case '{case.name}' (reference/bench_inputs.py, gran/hertz/history)",
                     "sphere")
    return data, "\n".join(lines), [pair] + walls


def thermo_every_for(steps: int, samples: int = 20) -> int:
    """The sampling interval: about `samples` samples over the run (at least every step of a short run)."""
    return max(1, int(math.ceil(steps / samples)))
