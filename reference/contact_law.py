"""The native contact law (model/kernel/normal_force.h, materials.h), in Python.

The reference adapters need it to split what the codes output into the
ledger's parts: the elastic normal force and potential of an overlap, the
tangential stiffness k_t and the damping coefficients. parameter_mapping.py
chooses each code's input so that the code's law IS this law; the converter
checks that on every step (the per-contact forces it recovers must add up to
the forces the code dumped), so a mapping error cannot go unnoticed.

  hooke: F_e = k_n delta, S_n = k_n, U = 1/2 k_n delta^2,  k_t = kappa k_n
  hertz: a = sqrt(R* delta), k_n = 4/3 E* a, F_e = k_n delta, S_n = 2 E* a,
         U = 2/5 k_n delta^2 = 8/15 E* sqrt(R*) delta^(5/2),  k_t = kappa 8 G* a
  gamma_n: liggghts hooke -2 beta sqrt(m* k_n); hertz -2 sqrt(5/6) beta sqrt(S_n m*)
           velocity c; mass_velocity c m*; viscoelastic c m* a; tsuji alpha(c) sqrt(m* k_n)
  gamma_t = r_t gamma_n, r_t = tangential_damping_ratio or sqrt(k_t / S_n)
  F_n = F_e - gamma_n v_n, clamped at 0 with limit_force.
"""
import math
from dataclasses import dataclass

SQRT_FIVE_SIXTHS = math.sqrt(5.0 / 6.0)


@dataclass
class NormalResult:
    a: float
    kn: float  # secant stiffness F_e / delta
    sn: float  # tangent stiffness
    f_elastic: float
    potential: float
    kt: float
    gamma_n: float
    gamma_t: float


def normal_law(p, overlap, r_eff, m_eff):
    """Everything of the native normal slot that does not depend on the velocity."""
    a = math.sqrt(r_eff * overlap)  # hooke too: viscoelastic damping and the _rescale models use it
    if p.normal == "hooke":
        kn = p.kn
        sn = p.kn
        f_elastic = p.kn * overlap
        potential = 0.5 * p.kn * overlap * overlap
        kt = p.kt_factor * p.kn
    else:
        kn = 4.0 / 3.0 * p.youngs_eff * a
        sn = 2.0 * p.youngs_eff * a
        f_elastic = kn * overlap
        potential = 0.4 * kn * overlap * overlap
        kt = p.kt_factor * 8.0 * p.shear_eff * a
    if p.damping == "liggghts":
        if p.normal == "hooke":
            gamma_n = -2.0 * p.beta * math.sqrt(m_eff * kn)
        else:
            gamma_n = -2.0 * SQRT_FIVE_SIXTHS * p.beta * math.sqrt(sn * m_eff)
    elif p.damping == "velocity":
        gamma_n = p.damping_coefficient
    elif p.damping == "mass_velocity":
        gamma_n = p.damping_coefficient * m_eff
    elif p.damping == "viscoelastic":
        gamma_n = p.damping_coefficient * m_eff * a
    elif p.damping == "tsuji":
        gamma_n = p.damping_coefficient * math.sqrt(m_eff * kn)
    else:
        raise ValueError(f"unknown damping model {p.damping}")
    if p.tangential_damping_ratio is not None and p.tangential_damping_ratio >= 0.0:
        ratio = p.tangential_damping_ratio
    else:
        ratio = math.sqrt(kt / sn) if sn > 0.0 else 0.0
    return NormalResult(a, kn, sn, f_elastic, potential, kt, gamma_n, ratio * gamma_n)


def sphere_mass(radius, density):
    """materials.h sphere_mass: 4/3 pi r^3 rho, in the native operation order."""
    return 4.0 / 3.0 * math.pi * radius * radius * radius * density


def effective_mass(mi, mj):
    return mi * mj / (mi + mj)


def effective_radius(ri, rj):
    return ri * rj / (ri + rj)
