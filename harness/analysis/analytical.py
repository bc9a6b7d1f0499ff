"""Analytical references (MODEL.md §7), from a resolved case (`demv resolve`).

Hertz normal impact, relative normal speed v0:
    delta_max = (15 m* v0^2 / (16 E* sqrt(R*)))^(2/5)
    F_max     = 4/3 E* sqrt(R*) delta_max^(3/2)
    t_c       = 2.868 (m*^2 / (R* E*^2 v0))^(1/5)
Linear spring-dashpot, gamma_n constant, the contact ended where the overlap returns to zero (MODEL.md §7.1):
    omega_d = sqrt(k_n/m* - (gamma_n / (2 m*))^2),  t_c = pi / omega_d,  e = exp(-pi gamma_n / (2 m* omega_d))
    liggghts damping: gamma_n = -2 beta sqrt(m* k_n), restitution e exactly
    (beta = ln e / sqrt(ln^2 e + pi^2), the pair's, from `demv resolve`);
    tsuji, mass_velocity, velocity: gamma_n the kernel's (`demv law`), constant with hooke
Rigid-body oblique impact on a plane in gross sliding:
    v_t' = v_t - mu (1 + e) v_n,  w' = w + 5/2 mu (1 + e) v_n / R
    sliding throughout when tan(theta) > 7/2 mu (1 + e) (theta from the normal)
Stick throughout, linear law, e = 1 (MODEL.md §7.2), from the case's raw parameters:
    m = 4/3 pi R^3 rho,  I = 2/5 m R^2,  1/m* = 1/m_i + 1/m_j,  1/m_t = 1/m* + R_i^2/I_i + R_j^2/I_j
    omega_n = sqrt(k_n / m*),  t_c = pi / omega_n,  omega_t = sqrt(kappa k_n / m_t)
    beta_t = -cos(omega_t t_c)   (a wall: m_j, I_j infinite)
Time-step limits:
    Rayleigh dt_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu))

What the kernel computes is asked of it: R*, m* (`demv law` effective, effective_pair), beta (`demv resolve`),
the gamma_n of LAMMPS' damping laws (`demv law`: their forms are checked against LAMMPS by the cross_code
replicas; the oracle checks the dynamics of the impact they damp).
The formulas that remain here are the analytical references themselves, independent of the kernel on
purpose (they are what a run is checked against): the Hertz impact, the linear spring-dashpot (the liggghts
damping -2 beta sqrt(m* k_n) included), rigid-body sliding, the stick oscillator of §7.2 (which takes the masses,
m* and m_t from the raw case, not from `demv resolve`, so that a wrong mass in the kernel's case reading
shows), its error budget and the Rayleigh time step. harness/verification/chung_ooi_theory.py is another
such independent oracle.
"""
import math

from harness.core import demv
from harness.core.errors import HarnessError

#: t_c = HERTZ_CONTACT_TIME_FACTOR (m*^2 / (R* E*^2 v0))^(1/5); 2.868 = 2.94328 (15/16)^(2/5)
HERTZ_CONTACT_TIME_FACTOR = 2.868
#: Rayleigh wave speed fit c_R / c_S = 0.1631 nu + 0.8766
RAYLEIGH_A, RAYLEIGH_B = 0.1631, 0.8766


def effective_pair(resolved, i_index=0, j_index=1, wall=None):
    """R*, m* (the kernel's mixing, `demv law` effective) and the pair parameters (E*, G*, ... as `demv
    resolve` prints them) of particles i, j (indices into resolved['particles']) or of particle i on wall
    `wall` (index into resolved['walls'])."""
    p = resolved["particles"]
    nm = len(resolved["materials"])
    pi = p[i_index]
    if wall is not None:
        w = resolved["walls"][wall]
        (r_eff, m_eff), = demv.effective([[pi["radius"], pi["mass"]]])
        if w.get("rigid"):  # a rigid plane (cases/README.md): the pair of `rigid_wall_pairs`
            return r_eff, m_eff, resolved["rigid_wall_pairs"][pi["material"]]
        mj = w["material"]
    else:
        pj = p[j_index]
        mj = pj["material"]
        (r_eff, m_eff), = demv.effective([[pi["radius"], pi["mass"], pj["radius"], pj["mass"]]])
    pair = resolved["pairs"][pi["material"] * nm + mj]
    return r_eff, m_eff, pair


def hertz_impact(r_eff, m_eff, e_eff, v0):
    delta_max = (15.0 * m_eff * v0 * v0 / (16.0 * e_eff * math.sqrt(r_eff))) ** 0.4
    return {
        "max_overlap": delta_max,
        "max_normal_force": 4.0 / 3.0 * e_eff * math.sqrt(r_eff) * delta_max ** 1.5,
        "contact_duration": HERTZ_CONTACT_TIME_FACTOR * (m_eff * m_eff / (r_eff * e_eff * e_eff * v0)) ** 0.2,
    }


def linear_impact(kn, m_eff, beta, e):
    """The linear spring-dashpot's contact time and restitution with liggghts damping; beta: the pair's
    (`demv resolve`) for the restitution e."""
    out = spring_dashpot_impact(kn, m_eff, -2.0 * beta * math.sqrt(m_eff * kn))
    out["normal_restitution"] = e  # the design value: exp(-pi zeta / sqrt(1 - zeta^2)) with zeta = -beta
    return out


def spring_dashpot_impact(kn, m_eff, gamma):
    """Head-on impact of the linear spring-dashpot m* delta'' = -k_n delta - gamma delta' with a constant
    gamma >= 0, the contact ended where the overlap returns to zero (MODEL.md §7.1): contact time
    pi / omega_d and restitution exp(-pi gamma / (2 m* omega_d)) = exp(-pi zeta / sqrt(1 - zeta^2)),
    zeta = gamma / (2 sqrt(k_n m*)). An overdamped pair (zeta >= 1) has no rebound: a HarnessError."""
    omega_d_sq = kn / m_eff - (gamma / (2.0 * m_eff)) ** 2
    if not omega_d_sq > 0.0:
        raise HarnessError(f"linear spring-dashpot with k_n = {kn!r}, m* = {m_eff!r}, gamma_n = {gamma!r} is "
                           "critically damped or overdamped (zeta >= 1): the overlap does not return to zero")
    omega_d = math.sqrt(omega_d_sq)
    return {"contact_duration": math.pi / omega_d,
            "normal_restitution": math.exp(-math.pi * gamma / (2.0 * m_eff * omega_d)),
            "damping_ratio": gamma / (2.0 * math.sqrt(kn * m_eff))}


def constant_normal_damping(pair, r_eff, m_eff, max_overlap):
    """The kernel's gamma_n (`demv law`) for `pair` (a pair object of `demv resolve`) and R*, m*, asked at
    the overlaps 0, max_overlap/2 and max_overlap; a HarnessError unless it is the same at all three (the
    closed form of spring_dashpot_impact needs a constant gamma_n: hooke with liggghts, tsuji, mass_velocity
    or velocity damping; viscoelastic damps with c m* a, a = sqrt(R* delta)) and the law is hooke without
    limit_force (the clamp ends the contact where the force, not the overlap, returns to zero)."""
    if pair["normal"] != "hooke" or pair["limit_force"]:
        raise HarnessError(f"the linear spring-dashpot oracle needs normal: hooke and limit_force: false (the "
                           f"case has {pair['normal']}, limit_force {str(pair['limit_force']).lower()})")
    overlaps = (0.0, 0.5 * max_overlap, max_overlap)
    gammas = [r.gamma_n for r in demv.normal_law(pair, [(d, r_eff, m_eff, 0.0) for d in overlaps])]
    if max(gammas) != min(gammas):
        raise HarnessError(f"the linear spring-dashpot oracle needs a gamma_n that does not depend on the overlap; "
                           f"damping {pair['damping']} gives {gammas!r} at overlaps {list(overlaps)!r}")
    return gammas[0]


def rigid_sliding(vn, vt, mu, e, radius):
    """Velocities after a sphere slides throughout its impact on a plane.
    vn > 0 the approach speed, vt >= 0 the tangential speed of the contact point."""
    dv = mu * (1.0 + e) * vn
    return {"tangential_velocity_after": vt - dv, "spin": 2.5 * dv / radius,
            "sliding_throughout": vt / vn > 3.5 * mu * (1.0 + e)}


def _sphere(case, particle):
    """Mass and moment of inertia of a solid sphere, from its radius and its material's density."""
    rho = float(case["materials"][particle["material"]]["density"])
    r = float(particle["radius"])
    m = 4.0 / 3.0 * math.pi * r ** 3 * rho
    return r, m, 0.4 * m * r * r


def stick_oscillator(case, i_id, j_id=None):
    """The contact-point oscillator of §7.2 for particles i_id, j_id (ids) or particle i_id on a wall
    (j_id None), from the raw case file `case` (materials, radii, contact.kn, contact.kt_over_kn) only."""
    by_id = {int(p["id"]): p for p in case["particles"]}
    kn = float(case["contact"]["kn"])
    kappa = case["contact"].get("kt_over_kn")
    kappa = 1.0 if kappa is None else float(kappa)
    ri, mi, ii = _sphere(case, by_id[int(i_id)])
    inv_m = 1.0 / mi                      # 1/m*
    inv_mt = 1.0 / mi + ri * ri / ii      # 1/m_t with arms R
    arm_rate = ri / ii                    # -d(1/m_t)/d(delta) with arms R - delta/2: sum of c/I
    if j_id is not None:
        rj, mj, ij = _sphere(case, by_id[int(j_id)])
        inv_m += 1.0 / mj
        inv_mt += 1.0 / mj + rj * rj / ij
        arm_rate += rj / ij
    omega_n = math.sqrt(kn * inv_m)
    omega_t = math.sqrt(kappa * kn * inv_mt)
    t_c = math.pi / omega_n
    p = omega_t / omega_n
    return {"m_eff": 1.0 / inv_m, "m_t": 1.0 / inv_mt, "omega_n": omega_n, "omega_t": omega_t,
            "contact_duration": t_c, "p": p, "kappa": kappa, "arm_rate": arm_rate / inv_mt,
            "tangential_restitution": -math.cos(omega_t * t_c)}


def stick_error_budget(osc, vn0, vt0, mu, dt, centre_distance=None):
    """The neglected terms of §7.2, as bounds on |beta_t measured - beta_t| (absolute):
    arms R - delta/2 (phase pi p lower by p eps delta_max, eps = sum(c/I) m_t), velocity Verlet's dispersion
    (phase pi p (p^2 - 1)(omega_n dt)^2 / 24), a phase error d moving beta_t = -cos(pi p) by at most
    |sin(pi p)| d + d^2 / 2; the final slip of a non-integer p, kappa tan(theta_c) sin^2(pi p) / (2 mu);
    binary: the normal turning by about 2 v_t0 t_c / (R_i + R_j), which mixes v_n into the first-touch frame
    (times v_n0 / v_t0). vn0 > 0, vt0 > 0 the approach speeds of the contact point."""
    p = osc["p"]
    delta_max = vn0 / osc["omega_n"]
    arm_phase = p * osc["arm_rate"] * delta_max
    dt_phase = math.pi * p * abs(p * p - 1.0) * (osc["omega_n"] * dt) ** 2 / 24.0
    s = abs(math.sin(math.pi * p))
    terms = {"arms": s * arm_phase + arm_phase ** 2 / 2.0,
             "integrator": s * dt_phase + dt_phase ** 2 / 2.0,
             "final_slip": osc["kappa"] * (vt0 / vn0) * s * s / (2.0 * mu) if mu > 0 else float("inf"),
             "normal_rotation": 0.0}
    if centre_distance is not None:
        terms["normal_rotation"] = (2.0 * vt0 * osc["contact_duration"] / centre_distance) * (vn0 / vt0)
    terms["total"] = sum(terms.values())
    return terms


def rayleigh_time_step(radius, density, youngs, poisson):
    shear = youngs / (2.0 * (1.0 + poisson))
    return math.pi * radius * math.sqrt(density / shear) / (RAYLEIGH_A * poisson + RAYLEIGH_B)
