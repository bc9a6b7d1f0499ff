"""The case's physics as a LAMMPS 29Sep2021 input (`pair_style granular`, `fix wall/gran granular`).

The tangential model's keyword is the model registry's (`keywords.lammps`, from the model's header); what
LAMMPS offers with which normal law is the registry's too (`offered_by`, `requires`).

* normal hertz -> `hertz/material E' damp nu'`: LAMMPS stores 4/3 E'/(2(1-nu'^2))
  for the pair; E', nu' are the material's own (same material) or chosen so that
  the stored value equals the native E* exactly (two materials; exact_inputs.py).
  normal hooke -> `hooke kn damp`.
* damping liggghts -> `damping tsuji` with the input e' solving
  alpha(e') = sqrt(5) |beta| (hertz: tsuji gamma = alpha sqrt(m* 4/3 E* a) and
  the native -2 sqrt(5/6) beta sqrt(2 E* a m*) give alpha = -sqrt(5) beta) or
  alpha(e') = 2 |beta| (hooke: gamma = alpha sqrt(m* k_n) vs -2 beta sqrt(m* k_n)),
  beta the pair's (`demv resolve`), alpha(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3
  + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6 as LAMMPS evaluates it (exact_inputs.py).
  e' is not a restitution coefficient.
  damping tsuji|viscoelastic|mass_velocity|velocity: the case's coefficient as is.
* tangential: `linear_history kt xgammat mu`, kt = kappa k_n (hooke) or the case's constant
  contact.kt (required with hertz: LAMMPS' kt is constant); `mindlin|mindlin_rescale|mindlin/force|
  mindlin_rescale/force kt xgammat mu` with the explicit kt = kappa 8 G* (LAMMPS multiplies it by a,
  with hooke too), not NULL, so that the wall (whose NULL means something else) and kappa work alike;
  where k_t / S_n is not constant (linear_history with hertz, mindlin with hooke) the case must give
  tangential_damping_ratio, since xgammat is a constant; a model without tangential force ->
  `linear_nohistory 0 0`.
  xgammat multiplies the normal damping prefactor: xgammat = r_t =
  tangential_damping_ratio or sqrt(k_t/S_n) (hertz sqrt(8 kappa G* / (2 E*)),
  hooke sqrt(kappa); mapping.py tangential_damping_ratio).
* `limit_damping` when limit_force.
* walls: fix wall/gran granular stores 1.333333333333333 E'/(2(1-nu')) (1-nu, not
  1-nu^2, and a truncated 4/3) for hertz/material: E', nu' are chosen so that
  the stored value equals 4/3 E* of the particle-wall pair exactly. Its tsuji
  polynomial uses pow(): e' is solved with that form. One fix per (wall,
  particle material), on a group of the particles of that material. A rigid wall
  (`walls[k].rigid`) takes the rigid pair's E* and G* (case.pair(m, RIGID)): E' gives
  4/3 E*_rigid exactly, KT = kappa 8 G*_rigid.
"""
import math
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

from harness.core.errors import HarnessError

from .exact_inputs import (lammps_pair_material, lammps_pair_tsuji_alpha, lammps_wall_material,
                           lammps_wall_tsuji_alpha, num, tsuji_input_for)
from .mapping import MappingNote, check_offered, tangential_damping_ratio


@dataclass
class LammpsWallFix:
    wall: int
    material: int  # the particle material its group holds
    model: str  # the model keywords of `fix wall/gran granular`


@dataclass
class LammpsMapping:
    particle_type: List[int]  # atom type = material index + 1
    ntypes: int
    pair_coeffs: Dict[Tuple[int, int], str]
    wall_fixes: List[LammpsWallFix]
    notes: List[MappingNote] = field(default_factory=list)




def _lammps_damping(case, p, wall: bool):
    """(keyword, coefficient, note) of the normal damping."""
    alpha = lammps_wall_tsuji_alpha if wall else lammps_pair_tsuji_alpha
    if p.damping == "liggghts":
        target = -math.sqrt(5.0) * p.beta if p.normal == "hertz" else -2.0 * p.beta
        cor = tsuji_input_for(target, alpha)
        formula = ("alpha(e') = -sqrt(5) beta" if p.normal == "hertz" else "alpha(e') = -2 beta") + \
            f" = {target!r} (alpha(e') = {alpha(cor)!r})"
        return "tsuji", cor, formula
    if p.damping == "tsuji":
        c = case.damping_coefficient_input
        return "tsuji", c, "the case's coefficient (LAMMPS applies alpha itself)"
    return p.damping, p.damping_coefficient, "the case's coefficient"


def _lammps_model(case, entry, p, mats, wall: bool) -> Tuple[str, List[MappingNote]]:
    notes = []
    where = "wall" if wall else "pair"
    damping, coefficient, dnote = _lammps_damping(case, p, wall)
    if p.normal == "hertz":
        if wall:
            e, nu, how = lammps_wall_material(4.0 / 3.0 * p.youngs_eff)
        else:
            e, nu, how = lammps_pair_material(p.youngs_eff, mats)
        normal = f"hertz/material {num(e)} {num(coefficient)} {num(nu)}"
        notes.append(MappingNote(f"{where} hertz/material E', nu'", f"{num(e)}, {num(nu)}", how))
    else:
        normal = f"hooke {num(p.kn)} {num(coefficient)}"
        notes.append(MappingNote(f"{where} hooke kn", num(p.kn), "k_n"))
    notes.append(MappingNote(f"{where} damping {damping}", num(coefficient), dnote))
    model = entry.keyword("lammps")  # lammps_mapping checked the offer
    if not entry.tangential_force:  # LAMMPS: linear_nohistory xgammat mu
        tangential = f"{model} 0.0 0.0"
    else:
        if model == "linear_history":  # LAMMPS: a constant k_t
            if p.normal == "hertz" and p.kt is None:
                raise HarnessError("LAMMPS linear_history has a constant k_t: with normal: hertz the case must give "
                                   "it as contact.kt (N/m; without it the native lammps_linear_history takes the "
                                   "Mindlin-type kappa 8 G* a, which LAMMPS cannot express)")
            kt = p.kt if p.kt is not None else p.kt_over_kn * p.kn
            ktnote = "kt = contact.kt" if p.kt is not None else "kt = kappa k_n"
            constant_ratio = p.normal == "hooke"  # k_t / S_n constant: hooke only
        else:  # LAMMPS: k_t = kt a (a = sqrt(R* delta)), with either normal law
            kt = p.kt_over_kn * 8.0 * p.shear_eff
            ktnote = "kt = kappa 8 G* (LAMMPS: k_t = kt a)"
            constant_ratio = p.normal == "hertz"  # k_t / S_n = kappa 8 G* / (2 E*)
        if p.tangential_damping_ratio is None and not constant_ratio:
            raise HarnessError(f"LAMMPS {model} with normal: {p.normal} has gamma_t = xgammat gamma_n with a constant "
                               f"xgammat, while the native default r_t = sqrt(k_t / S_n) varies with the overlap "
                               f"here: give contact.tangential_damping_ratio (e.g. 0)")
        xgt = tangential_damping_ratio(p)
        tangential = f"{model} {num(kt)} {num(xgt)} {num(case.friction)}"
        notes.append(MappingNote(f"{where} tangential {model} kt", num(kt), ktnote))
        notes.append(MappingNote(f"{where} xgammat", num(xgt),
                                 "tangential_damping_ratio" if p.tangential_damping_ratio is not None
                                 else ("sqrt(kappa 8 G* / (2 E*))" if p.normal == "hertz" else "sqrt(kappa)")))
    text = f"{normal} damping {damping} tangential {tangential}"
    if p.limit_force:
        text += " limit_damping"
    return text, notes


def lammps_mapping(case) -> LammpsMapping:
    entry = check_offered("lammps", case)  # the model (registry entry)
    nt = len(case.materials)
    pair_coeffs = {}
    notes = []
    for a in range(nt):
        for b in range(a, nt):
            text, n = _lammps_model(case, entry, case.pair(a, b), (case.materials[a], case.materials[b]), wall=False)
            pair_coeffs[(a + 1, b + 1)] = text
            notes += [MappingNote(f"types {a + 1} {b + 1}: " + x.quantity, x.value, x.formula) for x in n]
    wall_fixes = []
    used = sorted({p.material for p in case.particles})
    for w in case.walls:
        for m in used:
            p = case.pair(m, case.wall_partner(w))  # a rigid wall: E*, G* of the sphere alone (hertz/material E')
            text, n = _lammps_model(case, entry, p, (case.materials[m], case.materials[w.material]), wall=True)
            wall_fixes.append(LammpsWallFix(w.index, m, text))
            notes += [MappingNote(f"wall {w.index} / material {m}: " + x.quantity, x.value, x.formula) for x in n]
    return LammpsMapping([p.material + 1 for p in case.particles], nt, pair_coeffs, wall_fixes, notes)
