"""Analytical references (MODEL.md §7), from a resolved case (`demv resolve`).

Hertz normal impact, relative normal speed v0:
    delta_max = (15 m* v0^2 / (16 E* sqrt(R*)))^(2/5)
    F_max     = 4/3 E* sqrt(R*) delta_max^(3/2)
    t_c       = 2.868 (m*^2 / (R* E*^2 v0))^(1/5)
Linear spring-dashpot:
    t_c = pi / sqrt(k_n/m* - (gamma_n / (2 m*))^2), restitution e
Rigid-body oblique impact on a plane in gross sliding:
    v_t' = v_t - mu (1 + e) v_n,  w' = w + 5/2 mu (1 + e) v_n / R
    sliding throughout when tan(theta) > 7/2 mu (1 + e) (theta from the normal)
Time-step limits:
    Rayleigh dt_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu))
"""
import math

#: t_c = HERTZ_CONTACT_TIME_FACTOR (m*^2 / (R* E*^2 v0))^(1/5); 2.868 = 2.94328 (15/16)^(2/5)
HERTZ_CONTACT_TIME_FACTOR = 2.868
#: Rayleigh wave speed fit c_R / c_S = 0.1631 nu + 0.8766
RAYLEIGH_A, RAYLEIGH_B = 0.1631, 0.8766


def beta(e):
    l = math.log(e)
    return l / math.sqrt(l * l + math.pi * math.pi)


def effective_pair(resolved, i_index=0, j_index=1, wall=None):
    """R*, m*, E*, G* of particles i, j (indices into resolved['particles']) or of
    particle i on wall `wall` (index into resolved['walls'])."""
    p = resolved["particles"]
    nm = len(resolved["materials"])
    pi = p[i_index]
    if wall is not None:
        mj = resolved["walls"][wall]["material"]
        r_eff, m_eff = pi["radius"], pi["mass"]
    else:
        pj = p[j_index]
        mj = pj["material"]
        r_eff = pi["radius"] * pj["radius"] / (pi["radius"] + pj["radius"])
        m_eff = pi["mass"] * pj["mass"] / (pi["mass"] + pj["mass"])
    pair = resolved["pairs"][pi["material"] * nm + mj]
    return r_eff, m_eff, pair


def hertz_impact(r_eff, m_eff, e_eff, v0):
    delta_max = (15.0 * m_eff * v0 * v0 / (16.0 * e_eff * math.sqrt(r_eff))) ** 0.4
    return {
        "max_overlap": delta_max,
        "max_normal_force": 4.0 / 3.0 * e_eff * math.sqrt(r_eff) * delta_max ** 1.5,
        "contact_duration": HERTZ_CONTACT_TIME_FACTOR * (m_eff * m_eff / (r_eff * e_eff * e_eff * v0)) ** 0.2,
    }


def linear_impact(kn, m_eff, e):
    gamma = -2.0 * beta(e) * math.sqrt(m_eff * kn)
    return {
        "contact_duration": math.pi / math.sqrt(kn / m_eff - (gamma / (2.0 * m_eff)) ** 2),
        "normal_restitution": e,
    }


def rigid_sliding(vn, vt, mu, e, radius):
    """Velocities after a sphere slides throughout its impact on a plane.
    vn > 0 the approach speed, vt >= 0 the tangential speed of the contact point."""
    dv = mu * (1.0 + e) * vn
    return {"tangential_velocity_after": vt - dv, "spin": 2.5 * dv / radius,
            "sliding_throughout": vt / vn > 3.5 * mu * (1.0 + e)}


def rayleigh_time_step(radius, density, youngs, poisson):
    shear = youngs / (2.0 * (1.0 + poisson))
    return math.pi * radius * math.sqrt(density / shear) / (RAYLEIGH_A * poisson + RAYLEIGH_B)
