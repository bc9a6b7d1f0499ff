"""Exact inputs: the numbers that make a reference code compute the native value to the last bit, found by
solving the code's own formula as it evaluates it (its operation order, its truncated constants).

* LAMMPS' tsuji polynomial alpha(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 + 27.467 e^4
  - 18.022 e^5 + 4.8218 e^6, in both of LAMMPS' forms (pair_granular.cpp: squares, cubes and powint;
  fix_wall_gran.cpp: pow()), and the input e' whose alpha(e') is closest to a target (bisection, then
  ulp steps): `tsuji_input_for`;
* LAMMPS' material constants: `hertz/material E' DAMP nu'` stores 4/3 E'/(2(1-nu'^2)) for a pair
  (mix_stiffnessE) and 1.333333333333333 E'/(2(1-nu')) for a wall: the E', nu' whose stored value
  equals the native 4/3 E* exactly (`lammps_pair_material`, `lammps_wall_material`), found by ulp
  searches around the closed-form start (`_ulp_search`);
* `num`: a float as input text that reads back to the same double.

The two code mappings (liggghts_mapping.py, lammps_mapping.py) use them; none of them is a contact law.
"""
import math
from typing import Tuple

from harness.core.errors import HarnessError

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
