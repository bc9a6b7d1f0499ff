"""The case's physics as a LIGGGHTS 3.8.0 input (`pair_style gran ...`, `fix wall/gran ... primitive`).

The tangential model: LIGGGHTS' own keyword where the model registry gives one that is a stock LIGGGHTS
model (`keywords.liggghts`: liggghts_history -> `tangential history`), else the project's plugin
(model/liggghts, build/lib/libdemv_liggghts.so, preloaded into the stock binary), which registers every
kernel model as `tangential demv/NAME` (the registry's `plugin.keyword`; proposed also under its own
keyword `proposed`). `liggghts_mapping(case, plugin=True)` takes the plugin for a model that has a stock
keyword too (the run spelling liggghts:demv/NAME). A plugin model runs with the normal laws of its
`plugin.normal_laws` only (the laws whose k_t LIGGGHTS computes as the model does); its settings are
`coulomb_check_total off|on` (contact.coulomb_check elastic|total) where the model takes a Coulomb check
(registry `coulomb_checks` not empty), and `energy_ledger on` (its per-atom ledger, compared with the
replay's energy.csv by model/liggghts/tests/ledger_vs_replay.py). Its k_t, gamma_t and F_n are LIGGGHTS'
normal model's, as for `tangential history`.

* hertz + damping liggghts -> `model hertz` (normal_model_hertz.h):
    youngsModulus, poissonsRatio per atom type (E*, G* are mixed by LIGGGHTS
    with the native formulas), coefficientRestitution e per type pair
    (betaeff = ln e / sqrt(ln^2 e + pi^2)), coefficientFriction mu;
    k_n = 4/3 E* a, k_t = 8 G* a, gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*),
    gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*) = sqrt(k_t/S_n) gamma_n.
    kt_over_kn must be 1 and tangential_damping_ratio absent (or 0:
    `tangential_damping off`): the model has no other knob.
* hertz + damping viscoelastic -> `model hertz/stiffness`
    (normal_model_hertz_stiffness.h: k_n = a kn, k_t = a kt, gamma_n = a m* gamman,
    gamma_t = a m* gammat): kn = 4/3 E*, kt = kappa 8 G*, gamman = c, gammat = r_t c.
* hooke -> `model hooke/stiffness absolute_damping on`
    (normal_model_hooke_stiffness.h: k_n = kn, k_t = kt, gamma_n = gamman_abs,
    gamma_t = gammat_abs, all per type pair): kn = k_n, kt = kappa k_n (or the case's
    constant contact.kt, for a model that reads it), gamman_abs = the kernel's gamma_n
    at the type pair's m* (`demv law`: -2 beta sqrt(m* k_n) (liggghts), c (velocity),
    c m* (mass_velocity), alpha(c) sqrt(m* k_n) (tsuji)); gammat_abs = r_t gamman_abs,
    r_t = tangential_damping_ratio or sqrt(k_t/k_n). Because gamma depends on
    m*, atom types are made per (material, mass), so that every type pair has
    exactly one m* (the kernel's, `demv law` effective); walls get types of their own (m* = m_i).
    `model hooke` is not used: its k_n = 16/15 sqrt(R*) E* (15 m* V^2 /
    (16 sqrt(R*) E*))^(1/5) depends on R* and m*, and its k_t = k_n or
    0.285714286 k_n with gamma_t = gamma_n, so it cannot give a case's k_n and
    kappa for every pair.
* `limitForce on` when limit_force; `tangential_damping on|off`.
* a rigid wall (`walls[k].rigid`, MODEL.md §8.2): LIGGGHTS has no rigid plane; the wall's atom type gets
    nu = 0 and E = RIGID_WALL_YOUNGS_FACTOR (1e20) times the case's largest E, so that its term of the
    mixing is below half an ulp of the sphere's and Yeff, Geff are the sphere's alone (E/(1-nu^2),
    E/(2(2-nu)(1+nu))); hooke/stiffness and hertz/stiffness take the rigid pair's kn, kt directly.
"""
from dataclasses import dataclass, field
from typing import Dict, List, Optional

from harness.core import demv
from harness.core import models as registry
from harness.core.errors import HarnessError
from harness.core.resolved_case import RIGID

from .exact_inputs import num
from .mapping import (STOCK_TANGENTIAL, MappingNote, check_offered, refuse_domain, rolling_problem,
                      tangential_damping_ratio)

#: LIGGGHTS has no rigid plane: a rigid wall's atom type gets this factor times the largest E of the case (nu = 0)
RIGID_WALL_YOUNGS_FACTOR = 1.0e20
#: the text of each normal damping's gamma_n, for the notes (the value itself is the kernel's, `demv law`)
DAMPING_FORMULAS = {"liggghts": "-2 beta sqrt(m* k_n)", "velocity": "c", "mass_velocity": "c m*",
                    "tsuji": "alpha(c) sqrt(m* k_n)"}


@dataclass
class LiggghtsType:
    index: int  # 1-based atom type
    material: int
    mass: Optional[float]  # None: a wall's type
    wall: bool
    rigid: bool = False  # a rigid wall's type (RIGID_WALL_YOUNGS_FACTOR)
    radius: Optional[float] = None  # a particle type of hooke/stiffness: its particles' radius


@dataclass
class LiggghtsMapping:
    model: str  # hertz | hertz/stiffness | hooke/stiffness
    settings: List[str]  # e.g. ["tangential_damping", "on"]
    types: List[LiggghtsType]
    particle_type: List[int]
    wall_type: List[int]
    per_type: Dict[str, List[float]]
    per_type_pair: Dict[str, List[List[float]]]
    hard_particles: bool
    notes: List[MappingNote] = field(default_factory=list)
    tangential: str = "history"  # the `tangential` keyword: history, demv/NAME or proposed (the plugin)
    plugin: bool = False  # the keyword is the plugin's (model/liggghts): it is preloaded
    history_size: int = 3  # the model's history values (registry history_size), first in the contact history
    energy_ledger: bool = False  # the plugin's ledger is on: its history has the ledger's values too
    rolling: str = "none"  # `rolling_friction cdt|epsd2` of the pair style and the wall fixes (MODEL.md §9)
    rolling_history: int = 0  # values the rolling model keeps per contact after the tangential history (epsd2: 3)


def tangential_of(case, plugin: bool = False):
    """(model, keyword, through the plugin) of the case's tangential model in LIGGGHTS; a HarnessError
    naming why when LIGGGHTS cannot run it with the case's normal law."""
    refuse_domain("liggghts", case)
    m = registry.model(case.tangential)
    pair = case.pair(0, 0)
    keyword = m.keyword("liggghts")
    if keyword and not plugin:
        check_offered("liggghts", case)
        return m, keyword, keyword not in STOCK_TANGENTIAL
    if not m.plugin_keyword:
        raise HarnessError(f"the model registry has no LIGGGHTS plugin keyword for {m.name}")
    if not m.plugin_offers(pair):
        laws = ", ".join(m.plugin_laws) or "none"
        others = [c for c in registry.REFERENCE_CODES if c != "liggghts" and m.offered(c, pair)]
        raise HarnessError(f"LIGGGHTS runs {m.name} through the plugin (tangential {m.plugin_keyword}, "
                           f"model/liggghts) with normal: {laws} only (its plugin_normal_laws: there LIGGGHTS' k_t "
                           f"is the model's); the case has normal: {pair.normal}; run {m.name} with --code "
                           + " or --code ".join(["native"] + others))
    return m, m.plugin_keyword, True


def through_plugin(model_name: str) -> bool:
    """Whether LIGGGHTS runs the model through the plugin: it has no stock LIGGGHTS keyword for it."""
    return registry.model(model_name).keyword("liggghts") not in STOCK_TANGENTIAL


def _effective_masses(types):
    """m* of every (particle type, particle type) of hooke/stiffness, the kernel's (`demv law` effective)."""
    parts = [t for t in types if not t.wall]
    items = [[a.radius, a.mass, b.radius, b.mass] for a in parts for b in parts]
    out = demv.effective(items) if items else []
    return {(a.index, b.index): out[k][1] for k, (a, b) in enumerate((a, b) for a in parts for b in parts)}


def liggghts_mapping(case, plugin: bool = False) -> LiggghtsMapping:
    """The LIGGGHTS input of the case; plugin: the model through the plugin even where LIGGGHTS has a keyword."""
    m, tangential, via_plugin = tangential_of(case, plugin)
    pairs = [case.pair(a, b) for a in range(len(case.materials)) for b in range(len(case.materials))]
    normal = pairs[0].normal
    damping = pairs[0].damping
    notes = []
    if normal == "hertz" and damping == "liggghts":
        model = "hertz"
        for p in pairs:
            if p.kt_over_kn != 1.0:
                raise HarnessError("LIGGGHTS model hertz has k_t = 8 G* a: contact.kt_over_kn must be 1 "
                                   f"(the case has {p.kt_over_kn!r})")
            if p.tangential_damping_ratio not in (None, 0.0):
                raise HarnessError("LIGGGHTS model hertz has gamma_t = sqrt(k_t/S_n) gamma_n: contact."
                                   "tangential_damping_ratio must be absent or 0 (tangential_damping off)")
        tangential_damping = pairs[0].tangential_damping_ratio != 0.0
    elif normal == "hertz" and damping == "viscoelastic":
        model = "hertz/stiffness"
        tangential_damping = True
    elif normal == "hertz":
        raise HarnessError(f"LIGGGHTS has no hertz model with damping '{damping}' (available: liggghts, "
                           "viscoelastic); use --code lammps")
    elif damping == "viscoelastic":
        raise HarnessError("LIGGGHTS hooke/stiffness cannot give the viscoelastic damping gamma = c m* a "
                           "(a varies with the overlap); use --code lammps")
    else:
        model = "hooke/stiffness"
        tangential_damping = True

    # atom types: hooke/stiffness needs one m* per type pair -> (material, mass); else per material
    types: List[LiggghtsType] = []
    particle_type = []
    key_to_type = {}
    for p in case.particles:
        key = (p.material, p.mass if model == "hooke/stiffness" else None)
        if key not in key_to_type:
            types.append(LiggghtsType(len(types) + 1, p.material, key[1], False,
                                      radius=p.radius if model == "hooke/stiffness" else None))
            key_to_type[key] = types[-1].index
        particle_type.append(key_to_type[key])
    wall_type = []
    wall_key = {}
    for w in case.walls:
        key = (w.material, w.rigid)
        if key not in wall_key:
            types.append(LiggghtsType(len(types) + 1, w.material, None, True, w.rigid))
            wall_key[key] = types[-1].index
        wall_type.append(wall_key[key])
    nt = len(types)

    # a rigid wall: LIGGGHTS has no rigid plane, so its type gets nu = 0 and E = RIGID_WALL_YOUNGS_FACTOR times
    # the stiffest material's: its term of the mixing, (1 - 0^2)/E_w, is below half an ulp of the sphere's
    # (1 - nu^2)/E, so Yeff and Geff come out as the sphere's alone (the replay checks it on every step)
    e_rigid = RIGID_WALL_YOUNGS_FACTOR * max(mat.youngs_modulus for mat in case.materials)
    per_type = {
        "youngsModulus": [e_rigid if t.rigid else case.materials[t.material].youngs_modulus for t in types],
        "poissonsRatio": [0.0 if t.rigid else case.materials[t.material].poisson_ratio for t in types],
    }
    if any(t.rigid for t in types):
        notes.append(MappingNote("rigid wall type", f"E = {num(e_rigid)}, nu = 0",
                                 f"E_w = {RIGID_WALL_YOUNGS_FACTOR:g} max E: Yeff = E/(1-nu^2), Geff = E/(2(2-nu)(1+nu)) "
                                 "of the sphere to round-off"))
    matrix = lambda: [[0.0] * nt for _ in range(nt)]  # noqa: E731
    ptp = {"coefficientFriction": matrix()}
    if case.rolling != "none":
        ptp["coefficientRollingFriction"] = matrix()
    if model == "hertz":
        ptp["coefficientRestitution"] = matrix()
    elif model == "hertz/stiffness":
        for k in ("kn", "kt", "gamman", "gammat"):
            ptp[k] = matrix()
    else:
        for k in ("kn", "kt", "gamman_abs", "gammat_abs"):
            ptp[k] = matrix()
    # the case's constant contact.kt counts for a model that reads it (a file's kt stays in the pair
    # parameters when --set chose another model, which does not use it)
    constant_kt = m.reads("kt")
    if model == "hooke/stiffness":
        if damping not in DAMPING_FORMULAS:
            raise HarnessError(f"damping '{damping}' is not available with LIGGGHTS hooke/stiffness")
        pair_m_eff = _effective_masses(types)
        gamma_queries = {}  # id of the pair parameters -> (the pair, [(i, j, m*)])
    for ta in types:
        for tb in types:
            i, j = ta.index - 1, tb.index - 1
            if tb.rigid and not ta.wall:
                p = case.pair(ta.material, RIGID)
            elif ta.rigid and not tb.wall:
                p = case.pair(tb.material, RIGID)
            else:
                p = case.pair(ta.material, tb.material)
            ptp["coefficientFriction"][i][j] = case.friction
            if case.rolling != "none":
                ptp["coefficientRollingFriction"][i][j] = case.rolling_friction
            if model == "hertz":
                ptp["coefficientRestitution"][i][j] = case.restitution
            elif model == "hertz/stiffness":
                ptp["kn"][i][j] = 4.0 / 3.0 * p.youngs_eff
                ptp["kt"][i][j] = p.kt_over_kn * 8.0 * p.shear_eff
                ptp["gamman"][i][j] = p.damping_coefficient
                ptp["gammat"][i][j] = tangential_damping_ratio(p) * p.damping_coefficient
            else:
                # m* of the type pair: particle-particle the kernel's mixing, particle-wall m_i
                if ta.wall and tb.wall:
                    m_eff = 1.0  # never used: walls do not touch walls
                elif ta.wall or tb.wall:
                    m_eff = tb.mass if ta.wall else ta.mass
                else:
                    m_eff = pair_m_eff[(ta.index, tb.index)]
                ptp["kn"][i][j] = p.kn
                ptp["kt"][i][j] = p.kt if constant_kt and p.kt is not None else p.kt_over_kn * p.kn
                gamma_queries.setdefault(id(p), (p, []))[1].append((i, j, m_eff))
    if model == "hooke/stiffness":
        # gamma_n of hooke does not depend on the overlap or R*: the kernel's law at the type pair's m*
        for p, items in gamma_queries.values():
            given_kt = constant_kt and p.kt is not None
            if given_kt and p.tangential_damping_ratio is None:
                raise HarnessError("with the constant contact.kt LIGGGHTS' gammat_abs needs the ratio "
                                   "gamma_t/gamma_n as a number: give contact.tangential_damping_ratio")
            law = demv.normal_law(p, [(0.0, 0.0, m_eff, 0.0) for _, _, m_eff in items])
            for (i, j, _), r in zip(items, law):
                ptp["gamman_abs"][i][j] = r.gamma_n
                ptp["gammat_abs"][i][j] = r.gamma_t if not given_kt else p.tangential_damping_ratio * r.gamma_n

    settings = [("tangential_damping", "on" if tangential_damping else "off")]
    if model == "hooke/stiffness":
        settings.append(("absolute_damping", "on"))
    settings.append(("limitForce", "on" if pairs[0].limit_force else "off"))
    if via_plugin:
        # the plugin's settings (model/liggghts/tangential_model_demv.h); the ledger on so that its per-atom
        # energy terms exist in the run (energy.csv itself comes from the replay, as for every code)
        if m.coulomb_switch:
            settings.append(("coulomb_check_total", "on" if case.coulomb_check == "total" else "off"))
        settings.append(("energy_ledger", "on"))

    p0 = pairs[0]
    if model == "hertz":
        notes += [
            MappingNote("model", f"hertz tangential {tangential}", "normal_model_hertz.h"),
            MappingNote("youngsModulus, poissonsRatio", "per type: the material's E, nu",
                        "Yeff = 1/((1-nu_i^2)/E_i + (1-nu_j^2)/E_j), Geff = 1/(2(2-nu_i)(1+nu_i)/E_i + ...)"),
            MappingNote("coefficientRestitution", num(case.restitution),
                        "betaeff = ln e / sqrt(ln^2 e + pi^2); gamma_n = -2 sqrt(5/6) betaeff sqrt(2 Yeff a m*)"),
        ]
    elif model == "hertz/stiffness":
        notes += [
            MappingNote("model", f"hertz/stiffness tangential {tangential}", "normal_model_hertz_stiffness.h"),
            MappingNote("kn", "4/3 E* per type pair", "hertz/stiffness: k_n = a kn"),
            MappingNote("kt", "kappa 8 G* per type pair", "k_t = a kt"),
            MappingNote("gamman", num(p0.damping_coefficient), "gamma_n = a m* gamman = c m* a (viscoelastic)"),
            MappingNote("gammat", "r_t c", "gamma_t = a m* gammat"),
        ]
    else:
        notes += [
            MappingNote("model", f"hooke/stiffness tangential {tangential}", "normal_model_hooke_stiffness.h"),
            MappingNote("kn", num(p0.kn), "hooke/stiffness: k_n = kn"),
            MappingNote("kt", num(ptp["kt"][0][0]), "k_t = contact.kt" if constant_kt and p0.kt is not None
                        else "k_t = kappa k_n"),
            MappingNote("atom types", f"{nt}", "one per (material, mass) and per wall material: one m* per type pair"),
        ]
        for ta in types:
            for tb in types:
                if tb.index < ta.index or (ta.wall and tb.wall):
                    continue
                i, j = ta.index - 1, tb.index - 1
                notes.append(MappingNote(f"gamman_abs types {ta.index} {tb.index}", num(ptp["gamman_abs"][i][j]),
                                         f"the kernel's gamma_n (demv law) at m* of the type pair: "
                                         f"{DAMPING_FORMULAS[damping]}, absolute_damping on"))
                notes.append(MappingNote(f"gammat_abs types {ta.index} {tb.index}", num(ptp["gammat_abs"][i][j]),
                                         "r_t gamman_abs, r_t = tangential_damping_ratio or sqrt(kt/kn)"))
    if case.rolling != "none":
        why = rolling_problem("liggghts", case, plugin=m.name if via_plugin else None)
        if why:
            raise HarnessError(why)
        notes.append(MappingNote("rolling_friction", f"{case.rolling}, coefficientRollingFriction "
                                 f"{num(case.rolling_friction)}",
                                 f"rolling_model_{case.rolling}.h (torsionTorque off): MODEL.md §9"))
    notes.append(MappingNote("coefficientFriction", num(case.friction),
                             f"F_lim = {m.friction_limit} (the model's, model/kernel/tangential_{m.name}.h)"))
    if via_plugin:
        notes.append(MappingNote("tangential", f"{tangential} " + " ".join(f"{k} {v}" for k, v in settings
                                                                           if k in ("coulomb_check_total",
                                                                                    "energy_ledger")),
                                 f"the plugin (model/liggghts): the kernel's {m.name} with LIGGGHTS' k_t, gamma_t, "
                                 f"F_n; v_t with the {m.arms} arms (model/kernel/contact_frame.h)"))
    return LiggghtsMapping(model, settings, types, particle_type, wall_type, per_type, ptp,
                           hard_particles=any(mat.youngs_modulus > 1e9 for mat in case.materials), notes=notes,
                           tangential=tangential, plugin=via_plugin, history_size=m.history_size,
                           energy_ledger=via_plugin, rolling=case.rolling,
                           rolling_history=3 if case.rolling == "epsd2" else 0)
