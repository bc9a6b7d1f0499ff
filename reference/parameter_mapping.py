"""The ONE place where a case's physics becomes each reference code's input.

Every number written into a LIGGGHTS or LAMMPS input comes from here, with the
formula behind it. The target is always the native law (model/kernel/normal_force.h):
the mapping is right when the code computes the
same forces as the native replica of it, and the replay (`demv replay`) checks
that on every step. What a code's input means is taken from its installed sources
(LIGGGHTS 3.8.0 headers in /usr/include/liggghts, LAMMPS 29Sep2021 update 2
src/GRANULAR) and was measured where the name says something else (README.md).

LIGGGHTS 3.8.0 (`pair_style gran`, `fix wall/gran ... primitive`)
-----------------------------------------------------------------
`tangential history` (native liggghts_history), and `tangential proposed`
(native proposed: the plugin of model/liggghts, build/lib/libdemv_liggghts.so,
preloaded into the stock binary) with `coulomb_check_total off|on` from
contact.coulomb_check (elastic|total) and `energy_ledger on`; its k_t, gamma_t
and F_n are LIGGGHTS' normal model's, as for `tangential history`.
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
    gamma_t = gammat_abs, all per type pair): kn = k_n, kt = kappa k_n,
    gamman_abs = -2 beta sqrt(m* k_n) (liggghts), c (velocity), c m* (mass_velocity),
    alpha(c) sqrt(m* k_n) (tsuji); gammat_abs = r_t gamman_abs,
    r_t = tangential_damping_ratio or sqrt(k_t/k_n). Because gamma depends on
    m*, atom types are made per (material, mass), so that every type pair has
    exactly one m*; walls get types of their own (m* = m_i).
    `model hooke` is not used: its k_n = 16/15 sqrt(R*) E* (15 m* V^2 /
    (16 sqrt(R*) E*))^(1/5) depends on R* and m*, and its k_t = k_n or
    0.285714286 k_n with gamma_t = gamma_n, so it cannot give a case's k_n and
    kappa for every pair.
* `limitForce on` when limit_force; `tangential_damping on|off`.
* a rigid wall (`walls[k].rigid`, MODEL.md §8.2): LIGGGHTS has no rigid plane; the wall's atom type gets
    nu = 0 and E = RIGID_WALL_YOUNGS_FACTOR (1e20) times the case's largest E, so that its term of the
    mixing is below half an ulp of the sphere's and Yeff, Geff are the sphere's alone (E/(1-nu^2),
    E/(2(2-nu)(1+nu))); hooke/stiffness and hertz/stiffness take the rigid pair's kn, kt directly.

LAMMPS 29Sep2021 (`pair_style granular`, `fix wall/gran granular`)
------------------------------------------------------------------
* normal hertz -> `hertz/material E' damp nu'`: LAMMPS stores 4/3 E'/(2(1-nu'^2))
  for the pair; E', nu' are the material's own (same material) or chosen so that
  the stored value equals the native E* exactly (two materials).
  normal hooke -> `hooke kn damp`.
* damping liggghts -> `damping tsuji` with the input e' solving
  alpha(e') = sqrt(5) |beta| (hertz: tsuji gamma = alpha sqrt(m* 4/3 E* a) and
  the native -2 sqrt(5/6) beta sqrt(2 E* a m*) give alpha = -sqrt(5) beta) or
  alpha(e') = 2 |beta| (hooke: gamma = alpha sqrt(m* k_n) vs -2 beta sqrt(m* k_n)),
  alpha(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 + 27.467 e^4 - 18.022 e^5
  + 4.8218 e^6 as LAMMPS evaluates it. e' is not a restitution coefficient.
  damping tsuji|viscoelastic|mass_velocity|velocity: the case's coefficient as is.
* tangential: lammps_linear_history -> `linear_history kt xgammat mu`, kt = kappa k_n
  (hooke) or the case's constant contact.kt (required with hertz: LAMMPS' kt is
  constant); lammps_mindlin[_rescale][_force] ->
  `mindlin|mindlin_rescale|mindlin/force|mindlin_rescale/force kt xgammat mu` with
  the explicit kt = kappa 8 G* (LAMMPS multiplies it by a, with hooke too), not NULL,
  so that the wall (whose NULL means something else) and kappa work alike;
  where k_t / S_n is not constant (linear_history with hertz, mindlin with hooke)
  the case must give tangential_damping_ratio, since xgammat is a constant;
  none -> `linear_nohistory 0 0`.
  xgammat multiplies the normal damping prefactor: xgammat = r_t =
  tangential_damping_ratio or sqrt(k_t/S_n) (hertz sqrt(8 kappa G* / (2 E*)),
  hooke sqrt(kappa)).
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
from typing import Dict, List, Optional, Tuple

from harness.core import models as registry
from harness.core.errors import HarnessError
from harness.core.resolved_case import RIGID

#: LIGGGHTS has no rigid plane: a rigid wall's atom type gets this factor times the largest E of the case (nu = 0)
RIGID_WALL_YOUNGS_FACTOR = 1.0e20


# the codes' keyword of each tangential model they offer (which they offer, with which normal law: the model
# registry, harness/core/models.py)
LIGGGHTS_TANGENTIAL = {"liggghts_history": "history", "proposed": "proposed"}
LAMMPS_TANGENTIAL = {
    "lammps_linear_history": "linear_history",
    "lammps_mindlin": "mindlin",
    "lammps_mindlin_rescale": "mindlin_rescale",
    "lammps_mindlin_force": "mindlin/force",
    "lammps_mindlin_rescale_force": "mindlin_rescale/force",
    "none": "linear_nohistory",
}
# LAMMPS fix_wall_gran.cpp: #define FOURTHIRDS 1.333333333333333
LAMMPS_WALL_FOURTHIRDS = 1.333333333333333


def num(x: float) -> str:
    """A float as input text that reads back to the same double."""
    return repr(float(x))


# ---- LAMMPS' tsuji polynomial, both forms ------------------------------------------


def lammps_pair_tsuji_alpha(cor: float) -> float:
    """pair_granular.cpp coeff(): square, cube and MathSpecial::powint, left to right."""
    c2 = cor * cor
    c4 = c2 * c2
    return (1.2728 - 4.2783 * cor + 11.087 * c2 - 22.348 * (c2 * cor) + 27.467 * c4
            - 18.022 * (cor * c4) + 4.8218 * (c2 * c4))


def lammps_wall_tsuji_alpha(cor: float) -> float:
    """fix_wall_gran.cpp init(): the same polynomial with pow()."""
    return (1.2728 - 4.2783 * cor + 11.087 * cor ** 2 - 22.348 * cor ** 3 + 27.467 * cor ** 4
            - 18.022 * cor ** 5 + 4.8218 * cor ** 6)


# alpha is strictly decreasing on (-inf, 1.119]; its minimum there is -0.0324.
_TSUJI_HI = 1.119


def tsuji_input_for(alpha_target: float, alpha=lammps_pair_tsuji_alpha) -> float:
    """The tsuji input e' with alpha(e') closest to alpha_target (bisection, then ulp steps)."""
    lo, hi = -2.0, _TSUJI_HI
    if not (alpha(hi) <= alpha_target <= alpha(lo)):
        raise HarnessError(f"LAMMPS damping tsuji cannot give the damping factor {alpha_target!r} "
                           f"(its polynomial spans {alpha(hi)!r} .. {alpha(lo)!r} for inputs {lo} .. {hi})")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if alpha(mid) > alpha_target:
            lo = mid
        else:
            hi = mid
    best = min((lo, hi), key=lambda c: abs(alpha(c) - alpha_target))
    for _ in range(64):  # walk ulps while it gets closer
        improved = False
        for c in (math.nextafter(best, -math.inf), math.nextafter(best, math.inf)):
            if abs(alpha(c) - alpha_target) < abs(alpha(best) - alpha_target):
                best, improved = c, True
        if not improved:
            break
    return best


# ---- LAMMPS material constants that give the native E* exactly -----------------------


def lammps_mix_e(e1, nu1, e2, nu2):
    """pair_granular.cpp mix_stiffnessE."""
    return 1 / ((1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2)


def _ulp_search(start: float, value_of, target: float, span: int = 64) -> Tuple[float, float]:
    """The double near `start` whose value_of is closest to target (exact if one exists)."""
    best = start
    best_err = abs(value_of(start) - target)
    for direction in (-math.inf, math.inf):
        x = start
        for _ in range(span):
            x = math.nextafter(x, direction)
            err = abs(value_of(x) - target)
            if err < best_err:
                best, best_err = x, err
            if best_err == 0.0:
                return best, 0.0
    return best, best_err


def lammps_pair_material(e_star: float, mats) -> Tuple[float, float, str]:
    """(E', nu') for `hertz/material` of a type pair so that mix_stiffnessE(E',E',nu',nu') == E*."""
    a, b = mats
    if a.youngs_modulus == b.youngs_modulus and a.poisson_ratio == b.poisson_ratio:
        e, nu = a.youngs_modulus, a.poisson_ratio
        if lammps_mix_e(e, nu, e, nu) == e_star:
            return e, nu, "the material's own E, nu"
    nu = a.poisson_ratio
    start = e_star * 2.0 * (1.0 - nu * nu)
    e, err = _ulp_search(start, lambda x: lammps_mix_e(x, nu, x, nu), e_star)
    return e, nu, ("E' = 2 (1 - nu'^2) E*, nu' = nu of the first material"
                   + ("" if err == 0.0 else f" (closest double: |E*' - E*| = {err!r})"))


def lammps_wall_kn_coefficient(e, nu):
    """fix_wall_gran.cpp: normal_coeffs[0] = Emod/(2*(1-poiss))*FOURTHIRDS."""
    return e / (2 * (1 - nu)) * LAMMPS_WALL_FOURTHIRDS


def lammps_wall_material(kn_coefficient: float) -> Tuple[float, float, str]:
    """(E', nu') for the wall's `hertz/material` so that it stores exactly kn_coefficient (= 4/3 E*)."""
    best = None
    for nu in (0.0, 0.25, 0.3, 0.2, 0.1, 0.35, 0.4, 0.15, 0.05, 0.45):
        start = kn_coefficient * 2.0 * (1.0 - nu) / LAMMPS_WALL_FOURTHIRDS
        e, err = _ulp_search(start, lambda x: lammps_wall_kn_coefficient(x, nu), kn_coefficient)
        if best is None or err < best[2]:
            best = (e, nu, err)
        if err == 0.0:
            break
    e, nu, err = best
    return e, nu, ("E' = 2 (1 - nu') (4/3 E*) / 1.333333333333333"
                   + ("" if err == 0.0 else f" (closest double: error {err!r})"))


# ---- per-code results ------------------------------------------------------------


@dataclass
class MappingNote:
    quantity: str
    value: str
    formula: str


@dataclass
class LiggghtsType:
    index: int  # 1-based atom type
    material: int
    mass: Optional[float]  # None: a wall's type
    wall: bool
    rigid: bool = False  # a rigid wall's type (RIGID_WALL_YOUNGS_FACTOR)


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
    tangential: str = "history"  # the `tangential` keyword: history | proposed (the plugin, model/liggghts)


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


# ---- LIGGGHTS --------------------------------------------------------------------


def _ratio(p) -> Optional[float]:
    """r_t = gamma_t / gamma_n as the native law takes it, when it is a constant."""
    if p.tangential_damping_ratio is not None:
        return p.tangential_damping_ratio
    if p.normal == "hooke":
        return math.sqrt(p.kt_over_kn * p.kn / p.kn)
    return math.sqrt(p.kt_over_kn * 8.0 * p.shear_eff / (2.0 * p.youngs_eff))


def check_offered(code, case, keywords):
    """The code's keyword of the case's tangential model; a HarnessError when the model registry says the
    code does not offer it with the case's normal law (or the mapping has no keyword for it)."""
    if isinstance(case.case, dict) and case.case.get("domain") is not None:
        raise HarnessError(f"the {code} adapter does not map a domain (box, periodic axes): the case sets "
                           "domain; run it with --code native")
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
    if case.tangential not in keywords:
        raise HarnessError(f"the model registry says {code} offers {case.tangential}, but reference/"
                           f"parameter_mapping.py has no {code} keyword for it")
    return keywords[case.tangential]


def liggghts_mapping(case) -> LiggghtsMapping:
    tangential = check_offered("liggghts", case, LIGGGHTS_TANGENTIAL)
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
            types.append(LiggghtsType(len(types) + 1, p.material, key[1], False))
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
    e_rigid = RIGID_WALL_YOUNGS_FACTOR * max(m.youngs_modulus for m in case.materials)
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
    if model == "hertz":
        ptp["coefficientRestitution"] = matrix()
    elif model == "hertz/stiffness":
        for k in ("kn", "kt", "gamman", "gammat"):
            ptp[k] = matrix()
    else:
        for k in ("kn", "kt", "gamman_abs", "gammat_abs"):
            ptp[k] = matrix()
    # mass of a type pair's m*: particle-particle m_a m_b/(m_a+m_b); particle-wall m_a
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
            if model == "hertz":
                ptp["coefficientRestitution"][i][j] = case.restitution
            elif model == "hertz/stiffness":
                ptp["kn"][i][j] = 4.0 / 3.0 * p.youngs_eff
                ptp["kt"][i][j] = p.kt_over_kn * 8.0 * p.shear_eff
                ptp["gamman"][i][j] = p.damping_coefficient
                ptp["gammat"][i][j] = _ratio(p) * p.damping_coefficient
            else:
                if ta.wall and tb.wall:
                    m_eff = 1.0  # never used: walls do not touch walls
                elif ta.wall or tb.wall:
                    m_eff = tb.mass if ta.wall else ta.mass
                else:
                    m_eff = ta.mass * tb.mass / (ta.mass + tb.mass)  # m*, as the code mixes it per type pair
                kn = p.kn
                kt = p.kt_over_kn * p.kn
                if p.damping == "liggghts":
                    gn = -2.0 * p.beta * math.sqrt(m_eff * kn)
                elif p.damping == "velocity":
                    gn = p.damping_coefficient
                elif p.damping == "mass_velocity":
                    gn = p.damping_coefficient * m_eff
                elif p.damping == "tsuji":
                    gn = p.damping_coefficient * math.sqrt(m_eff * kn)
                else:
                    raise HarnessError(f"damping '{p.damping}' is not available with LIGGGHTS hooke/stiffness")
                ratio = p.tangential_damping_ratio if p.tangential_damping_ratio is not None else math.sqrt(kt / kn)
                ptp["kn"][i][j] = kn
                ptp["kt"][i][j] = kt
                ptp["gamman_abs"][i][j] = gn
                ptp["gammat_abs"][i][j] = ratio * gn

    settings = [("tangential_damping", "on" if tangential_damping else "off")]
    if model == "hooke/stiffness":
        settings.append(("absolute_damping", "on"))
    settings.append(("limitForce", "on" if pairs[0].limit_force else "off"))
    if tangential == "proposed":
        # the plugin's settings (model/liggghts/tangential_model_proposed.h); the ledger on so that its
        # per-atom energy terms exist in the run (energy.csv itself comes from the replay, as for every code)
        settings.append(("coulomb_check_total", "on" if case.coulomb_check == "total" else "off"))
        settings.append(("energy_ledger", "on"))

    p0 = pairs[0]
    if model == "hertz":
        notes += [
            MappingNote("model", "hertz tangential history", "normal_model_hertz.h"),
            MappingNote("youngsModulus, poissonsRatio", "per type: the material's E, nu",
                        "Yeff = 1/((1-nu_i^2)/E_i + (1-nu_j^2)/E_j), Geff = 1/(2(2-nu_i)(1+nu_i)/E_i + ...)"),
            MappingNote("coefficientRestitution", num(case.restitution),
                        "betaeff = ln e / sqrt(ln^2 e + pi^2); gamma_n = -2 sqrt(5/6) betaeff sqrt(2 Yeff a m*)"),
        ]
    elif model == "hertz/stiffness":
        notes += [
            MappingNote("kn", "4/3 E* per type pair", "hertz/stiffness: k_n = a kn"),
            MappingNote("kt", "kappa 8 G* per type pair", "k_t = a kt"),
            MappingNote("gamman", num(p0.damping_coefficient), "gamma_n = a m* gamman = c m* a (viscoelastic)"),
            MappingNote("gammat", "r_t c", "gamma_t = a m* gammat"),
        ]
    else:
        notes += [
            MappingNote("kn", num(p0.kn), "hooke/stiffness: k_n = kn"),
            MappingNote("kt", num(p0.kt_over_kn * p0.kn), "k_t = kappa k_n"),
            MappingNote("gamman_abs", "per type pair", {
                "liggghts": "-2 beta sqrt(m* k_n)", "velocity": "c", "mass_velocity": "c m*",
                "tsuji": "alpha(c) sqrt(m* k_n)"}.get(p0.damping, "?") + ", absolute_damping on"),
            MappingNote("gammat_abs", "per type pair", "r_t gamman_abs, r_t = tangential_damping_ratio or sqrt(kt/kn)"),
            MappingNote("atom types", f"{nt}", "one per (material, mass) and per wall material: one m* per type pair"),
        ]
    notes.append(MappingNote("coefficientFriction", num(case.friction), "F_lim = mu |F_n| (total normal force)"))
    if tangential == "proposed":
        notes.append(MappingNote("tangential", "proposed coulomb_check_total "
                                 + ("on" if case.coulomb_check == "total" else "off") + " energy_ledger on",
                                 "model/liggghts: the kernel's ProposedTangential with LIGGGHTS' k_t, gamma_t, "
                                 "F_n; F_lim = mu max(F_n, 0)"))
    return LiggghtsMapping(model, settings, types, particle_type, wall_type, per_type, ptp,
                           hard_particles=any(m.youngs_modulus > 1e9 for m in case.materials), notes=notes,
                           tangential=tangential)


# ---- LAMMPS ----------------------------------------------------------------------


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


def _lammps_model(case, p, mats, wall: bool) -> Tuple[str, List[MappingNote]]:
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
    model = LAMMPS_TANGENTIAL[case.tangential]  # lammps_mapping checked the offer
    if model == "linear_nohistory":
        tangential = "linear_nohistory 0.0 0.0"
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
        xgt = _ratio(p)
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
    check_offered("lammps", case, LAMMPS_TANGENTIAL)
    nt = len(case.materials)
    pair_coeffs = {}
    notes = []
    for a in range(nt):
        for b in range(a, nt):
            text, n = _lammps_model(case, case.pair(a, b), (case.materials[a], case.materials[b]), wall=False)
            pair_coeffs[(a + 1, b + 1)] = text
            notes += [MappingNote(f"types {a + 1} {b + 1}: " + x.quantity, x.value, x.formula) for x in n]
    wall_fixes = []
    used = sorted({p.material for p in case.particles})
    for w in case.walls:
        for m in used:
            p = case.pair(m, case.wall_partner(w))  # a rigid wall: E*, G* of the sphere alone (hertz/material E')
            text, n = _lammps_model(case, p, (case.materials[m], case.materials[w.material]), wall=True)
            wall_fixes.append(LammpsWallFix(w.index, m, text))
            notes += [MappingNote(f"wall {w.index} / material {m}: " + x.quantity, x.value, x.formula) for x in n]
    return LammpsMapping([p.material + 1 for p in case.particles], nt, pair_coeffs, wall_fixes, notes)
