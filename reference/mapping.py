"""What the two code mappings (liggghts_mapping.py, lammps_mapping.py) share: the notes that say which
formula turned the case into each number of a code's input (MappingNote; written into the run folder as
mapping.md by run_reference.py, shown in the report's case section), the check that the code offers the
case's model, and r_t, the constant ratio gamma_t / gamma_n both codes take as one number.

Every number written into a LIGGGHTS or LAMMPS input comes from the two mappings, with the formula behind
it; the exact-input solvers they use are exact_inputs.py. The target is always the native law
(model/kernel/normal_force.h): a mapping is right when the code computes the same forces as the native
replica of it, and the replay (`demv replay`) checks that on every step. What a code's input means is taken
from its installed sources (LIGGGHTS 3.8.0 headers in /usr/include/liggghts, LAMMPS 29Sep2021 update 2
src/GRANULAR) and was measured where the name says something else (README.md).
"""
import math
from dataclasses import dataclass
from typing import List, Optional

from harness.core import models as registry
from harness.core.errors import HarnessError
from .input_common import axis_plane

#: the notes of a reference run, in its folder (run_reference.py)
MAPPING_FILE = "mapping.md"


@dataclass
class MappingNote:
    quantity: str
    value: str
    formula: str


def _cell(text) -> str:
    return str(text).replace("|", "/").replace("\n", " ")


def notes_markdown(title: str, notes: List[MappingNote]) -> str:
    """The notes as a markdown table (quantity, value, formula) under `title` (mapping.md)."""
    lines = [f"# {title}", "", "| quantity | value | formula |", "|---|---|---|"]
    lines += [f"| {_cell(n.quantity)} | {_cell(n.value)} | {_cell(n.formula)} |" for n in notes]
    return "\n".join(lines) + "\n"


def notes_rows(text: str) -> List[List[str]]:
    """The rows (quantity, value, formula) of a mapping.md (notes_markdown)."""
    rows = []
    for line in text.splitlines():
        if line.startswith("| ") and not line.startswith("| quantity |"):
            rows.append([c.strip() for c in line.strip().strip("|").split("|")])
    return rows


def refuse_domain(code, case) -> None:
    if isinstance(case.case, dict) and case.case.get("domain") is not None:
        raise HarnessError(f"the {code} adapter does not map a domain (box, periodic axes): the case sets "
                           "domain; run it with --code native")
    refuse_moving_walls(code, case)
    why = rolling_problem(code, case)
    if why:
        raise HarnessError(why)


def mesh_motion(wall):
    """The velocity of a wall that moves along its normal (LIGGGHTS: a mesh plane moved by `fix move/mesh
    ... linear`, MODEL.md §7.8), None for a wall at rest or a belt (a velocity in its plane)."""
    if not wall.moving:
        return None
    v = [float(c) for c in wall.velocity]
    return v if v[axis_plane(wall).axis] != 0.0 else None


def wall_shear(wall, code="lammps"):
    """(axis letter, speed) of a belt the codes express as `fix wall/gran ... shear DIM V` (LAMMPS and
    LIGGGHTS: a primitive plane moving in its own plane along one axis), None for a wall at rest, or (LIGGGHTS)
    for a wall that moves along its normal (mesh_motion); a HarnessError for a motion the code cannot express."""
    if not wall.moving:
        return None
    v = [float(c) for c in wall.velocity]
    plane = axis_plane(wall)
    moving_axes = [k for k in range(3) if v[k] != 0.0]
    if plane.axis in moving_axes:
        if code == "liggghts":
            return None  # a mesh plane moved by fix move/mesh (mesh_motion)
        raise HarnessError(f"walls.{wall.index}.velocity {v} moves the plane along its normal: LAMMPS' wall fix "
                           "moves a plane only in itself (`shear`) or sinusoidally (`wiggle`, not a constant "
                           "velocity); run it with --code native or --code liggghts (a mesh plane moved by "
                           "`fix move/mesh ... linear`)")
    if len(moving_axes) != 1:
        raise HarnessError(f"walls.{wall.index}.velocity {v}: `fix wall/gran ... shear` moves a plane along one "
                           "axis only; run it with --code native")
    return "xyz"[moving_axes[0]], v[moving_axes[0]]


#: the reference codes' rolling resistance as the adapters map it (MODEL.md §9)
ROLLING_MAPPED = {"liggghts": ("cdt", "epsd2")}


#: LIGGGHTS 3.8.0's own tangential models (the TANGENTIAL_MODEL(...) lines of its installed
#: tangential_model_*.h): a registry keyword among them runs without the plugin; a model of the plugin
#: with a keyword of its own (not among them) takes rolling friction
STOCK_TANGENTIAL = ("history", "no_history", "tan_luding")


def plugin_takes_rolling(model_name) -> bool:
    """The LIGGGHTS plugin registers rolling_friction cdt|epsd2 for a model with a keyword of its own
    (`proposed`; model/liggghts/register_model.h takes_rolling)."""
    kw = registry.model(model_name).keyword("liggghts")
    return kw is not None and kw not in STOCK_TANGENTIAL


def rolling_problem(code, case, plugin=None):
    """Why `code` cannot run the case's rolling model (contact.rolling), or None; plugin: the model's name
    when LIGGGHTS runs it through the plugin."""
    rolling = getattr(case, "rolling", "none")
    if rolling == "none":
        return None
    if code == "lammps":
        return (f"contact.rolling {rolling}: LAMMPS pair granular's rolling sub-model is sds (a spring-dashpot-"
                "slider with its own damping), not LIGGGHTS' cdt or epsd2; the adapter does not map it: run the case "
                "with --code native or --code liggghts")
    if plugin and not plugin_takes_rolling(plugin):
        return (f"contact.rolling {rolling}: the LIGGGHTS plugin (model/liggghts) takes rolling_friction with the "
                f"models of a keyword of their own (proposed), not {plugin}; run the case with liggghts:proposed or "
                "a stock LIGGGHTS model (liggghts:liggghts_history)")
    if rolling not in ROLLING_MAPPED.get(code, ()):
        return f"contact.rolling {rolling}: the {code} adapter does not map it"
    return None


def refuse_moving_walls(code, case) -> None:
    """A moving wall the code cannot express (wall_shear) is refused with the reason."""
    for w in case.walls:
        wall_shear(w, code)


def moving_wall_problem(case, code="lammps"):
    """Why `code` cannot run the case's moving walls, or None."""
    try:
        refuse_moving_walls(code, case)
    except HarnessError as e:
        return str(e)
    return None


def check_offered(code, case) -> registry.Model:
    """The case's tangential model; a HarnessError when the model registry says `code` does not offer it with
    the case's normal law (or offers it without a keyword)."""
    refuse_domain(code, case)
    pair = case.pair(0, 0)
    normal = pair.normal
    why = registry.offer_problem(code, case.tangential, pair)
    if why:
        others = [c for c in registry.REFERENCE_CODES if c != code and
                  registry.model(case.tangential).offered(c, normal)] if case.tangential in registry.names() else []
        offered = registry.offered(code, pair)
        hint = (f"add --set contact.tangential={offered[0]} to run {code}'s "
                + (f"model (it offers {', '.join(offered)})" if len(offered) > 1 else "model")
                if offered else f"{code} offers no tangential model with normal: {normal}")
        raise HarnessError(f"{why} with normal: {normal}; {hint}, or run {case.tangential} with --code "
                           + " or --code ".join(["native"] + others))
    m = registry.model(case.tangential)
    if not m.keyword(code):
        raise HarnessError(f"the model registry says {code} offers {case.tangential} but gives no {code} keyword "
                           "for it (its header's offered_by, model/kernel/model_info.h)")
    return m


def tangential_damping_ratio(p) -> Optional[float]:
    """r_t = gamma_t / gamma_n as the native law takes it (tangential_stiffness.h with_damping: the given ratio,
    else sqrt(k_t / S_n)), where it is a constant: hooke sqrt(kappa k_n / k_n), hertz sqrt(kappa 8 G* / (2 E*))
    (the a of k_t = kappa 8 G* a and S_n = 2 E* a cancelled). A formula copy on purpose: both codes take r_t
    as one number (LIGGGHTS gammat, LAMMPS xgammat), and the kernel only evaluates sqrt(k_t / S_n) at a
    contact state, where the cancelled a would leave round-off in the codes' inputs."""
    if p.tangential_damping_ratio is not None:
        return p.tangential_damping_ratio
    if p.normal == "hooke":
        return math.sqrt(p.kt_over_kn * p.kn / p.kn)
    return math.sqrt(p.kt_over_kn * 8.0 * p.shear_eff / (2.0 * p.youngs_eff))
