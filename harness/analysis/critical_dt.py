"""The critical time step a case predicts, before it is run (MODEL.md §7).

Three limits, each with its formula:

* Rayleigh time of the smallest particle (the usual DEM rule, from the speed
  of surface waves):
      dt_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu))
* Hertz contact time at the case's largest impact speed v (normal approach
  speed at first touch):
      t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5)
  (hooke: the linear contact time pi / sqrt(k_n/m* - (gamma_n / (2 m*))^2)).
  t_c is also the unit of every dt/t_c the harness reports.
* the explicit integrator's limit for the damped linear oscillator at the
  contact's peak stiffness:
      omega = sqrt(k_peak / m),  dt_osc = 2 / omega            (undamped)
      dt_osc,damped = 2 / omega (sqrt(1 + zeta^2) - zeta),  zeta = gamma / (2 sqrt(m k_peak))
  (central difference / velocity Verlet with the damping force evaluated at the
  half-step velocity). Normal direction: k_peak = S_n = 2 E* sqrt(R* delta_max)
  at the analytical Hertz delta_max (hooke: k_n), m = m*, gamma = gamma_n of the
  native law at delta_max. Tangential direction (in stick, with rotation): the
  contact-point velocity of two free spheres (I = 2/5 m R^2) responds to a
  tangential force with the mass m_t = 2/7 m* (1/m_t = 1/m* + R_i^2/I_i + R_j^2/I_j),
  k_peak = k_t at delta_max, gamma = gamma_t. The tangential limit is given as
  extra information (absent when the case has no tangential force).

`predicted` is the smallest of dt_R, t_c and the damped normal dt_osc (the
three the issue names), `binding` says which; `predicted_integrator` is the
smaller of the damped normal and tangential oscillator limits, the prediction
for where the integration itself goes unstable.

Impact speed: each particle pair and particle-wall pair is moved ballistically
(pairs: straight lines; walls: with gravity) to its first touch; the normal
approach speed there is the impact speed. A pair that overlaps at t = 0 is
given the energy-equivalent speed sqrt(v_n^2 + 2 U(delta_0) / m*) (U the
elastic potential of the initial overlap), so that delta_max and t_c describe
the contact it starts.
"""
import math
from dataclasses import asdict, dataclass, field
from typing import List, Optional

import numpy as np

from harness.analysis import analytical
from harness.core import demv
from harness.core import models as registry

#: the tangential mass of a contact between free spheres, in units of m*
TANGENTIAL_MASS_FACTOR = 2.0 / 7.0


def rayleigh_dt(radius, density, youngs, poisson):
    """dt_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu))."""
    return analytical.rayleigh_time_step(radius, density, youngs, poisson)


def hertz_contact_time(r_eff, m_eff, e_eff, v0):
    """t_c = 2.868 (m*^2 / (R* E*^2 v0))^(1/5)."""
    return analytical.hertz_impact(r_eff, m_eff, e_eff, v0)["contact_duration"]


def hertz_max_overlap(r_eff, m_eff, e_eff, v0):
    """delta_max = (15 m* v0^2 / (16 E* sqrt(R*)))^(2/5)."""
    return analytical.hertz_impact(r_eff, m_eff, e_eff, v0)["max_overlap"]


def linear_contact_time(kn, m_eff, gamma_n):
    """pi / sqrt(k_n/m* - (gamma_n/(2 m*))^2); inf when overdamped."""
    w2 = kn / m_eff - (gamma_n / (2.0 * m_eff)) ** 2
    return math.pi / math.sqrt(w2) if w2 > 0.0 else math.inf


def damping_ratio(gamma, mass, stiffness):
    """zeta = gamma / (2 sqrt(m k))."""
    return gamma / (2.0 * math.sqrt(mass * stiffness))


def oscillator_dt(stiffness, mass, zeta=0.0):
    """(2/omega, 2/omega (sqrt(1 + zeta^2) - zeta)) with omega = sqrt(k/m)."""
    undamped = 2.0 / math.sqrt(stiffness / mass)
    return undamped, undamped * (math.sqrt(1.0 + zeta * zeta) - zeta)


def tangential_mass(m_eff):
    """m_t = 2/7 m*: 1/m_t = 1/m* + 5/2 (1/m_i + 1/m_j) = 7/(2 m*) for two spheres (also on a wall)."""
    return TANGENTIAL_MASS_FACTOR * m_eff


@dataclass
class Touch:
    """The first touch of a pair (j >= 0: particle index; j < 0: wall -1-j)."""
    i: int
    j: int
    time: float
    normal_speed: float          # approach speed along the normal at touch (> 0 approaching)
    initial_overlap: float       # delta at t = 0 (> 0: overlapping at the start)
    r_eff: float
    m_eff: float
    materials: tuple
    label: str
    impact_speed: float = 0.0    # normal_speed, or the energy-equivalent speed for an initial overlap


@dataclass
class Prediction:
    t_c: float                   # contact time at the largest impact speed (unit of dt/t_c)
    t_c_formula: str             # hertz | linear
    impact_speed: float
    contact: str                 # which pair gives t_c
    touch_time: float            # first touch of that pair
    dt_rayleigh: float
    rayleigh_particle: int       # id of the particle it is computed for
    dt_hertz: float              # = t_c
    dt_osc_normal: float         # 2/omega_n, min over the contacts
    dt_osc_normal_damped: float
    zeta_normal: float
    dt_osc_tangential: Optional[float]
    dt_osc_tangential_damped: Optional[float]
    zeta_tangential: Optional[float]
    predicted: float
    binding: str
    predicted_integrator: float
    binding_integrator: str
    contacts: List[dict] = field(default_factory=list)

    def as_dict(self):
        d = asdict(self)
        d.pop("contacts")
        return d


def _ballistic_pair(xi, vi, ri, xj, vj, rj):
    """(touch time, normal at touch, initial overlap) of two spheres on straight lines, or None."""
    d0 = np.asarray(xi, float) - np.asarray(xj, float)
    u = np.asarray(vi, float) - np.asarray(vj, float)
    s = ri + rj
    dist = float(np.linalg.norm(d0))
    overlap0 = s - dist
    if overlap0 >= 0.0:
        return 0.0, d0 / dist, overlap0
    a, b, c = float(u @ u), 2.0 * float(d0 @ u), float(d0 @ d0) - s * s
    if a == 0.0:
        return None
    disc = b * b - 4.0 * a * c
    if disc < 0.0:
        return None
    t = (-b - math.sqrt(disc)) / (2.0 * a)
    if t < 0.0:
        return None
    d = d0 + u * t
    return t, d / np.linalg.norm(d), overlap0


def _ballistic_wall(x, v, r, point, normal, gravity):
    """(touch time, approach speed, initial overlap) of a sphere and a plane, or None."""
    n = np.asarray(normal, float)
    n = n / np.linalg.norm(n)
    h0 = float((np.asarray(x, float) - np.asarray(point, float)) @ n)
    vn0 = float(np.asarray(v, float) @ n)
    gn = float(np.asarray(gravity, float) @ n)
    overlap0 = r - h0
    if overlap0 >= 0.0:
        return 0.0, -vn0, overlap0
    # h0 + vn0 t + gn t^2 / 2 = r, smallest t >= 0
    c = h0 - r
    if gn == 0.0:
        if vn0 >= 0.0:
            return None
        t = -c / vn0
    else:
        disc = vn0 * vn0 - 2.0 * gn * c
        if disc < 0.0:
            return None
        roots = sorted([(-vn0 - math.sqrt(disc)) / gn, (-vn0 + math.sqrt(disc)) / gn])
        roots = [t for t in roots if t >= 0.0]
        if not roots:
            return None
        t = roots[0]
    return t, -(vn0 + gn * t), overlap0


def first_touches(case) -> List[Touch]:
    """Every pair that touches when moved ballistically, with its normal approach speed at touch.
    `case` is a harness.core.resolved_case.ResolvedCase."""
    ps = case.particles
    out, mixing = [], []
    for a in range(len(ps)):
        for b in range(a + 1, len(ps)):
            pi, pj = ps[a], ps[b]
            hit = _ballistic_pair(pi.position, pi.velocity, pi.radius, pj.position, pj.velocity, pj.radius)
            if hit is None:
                continue
            t, n, ov = hit
            u = np.asarray(pi.velocity, float) - np.asarray(pj.velocity, float)
            out.append(Touch(a, b, t, -float(u @ n), ov, 0.0, 0.0, (pi.material, pj.material), f"{pi.id}-{pj.id}"))
            mixing.append([pi.radius, pi.mass, pj.radius, pj.mass])
    for a, p in enumerate(ps):
        for w in case.walls:
            hit = _ballistic_wall(p.position, p.velocity, p.radius, w.point, w.normal, case.gravity)
            if hit is None:
                continue
            t, vn, ov = hit
            out.append(Touch(a, -1 - w.index, t, vn, ov, 0.0, 0.0, (p.material, case.wall_partner(w)),
                             f"{p.id}-wall{w.index}"))
            mixing.append([p.radius, p.mass])
    for c, (r_eff, m_eff) in zip(out, demv.effective(mixing)):  # R*, m*: the kernel's (`demv law`)
        c.r_eff, c.m_eff = r_eff, m_eff
    for c in out:
        vn = c.normal_speed
        if c.initial_overlap > 0.0:
            law = demv.normal_law(case.pair(*c.materials), [(c.initial_overlap, c.r_eff, c.m_eff, 0.0)])[0]
            c.impact_speed = math.sqrt(vn * vn + 2.0 * law.potential / c.m_eff)
        else:
            c.impact_speed = max(vn, 0.0)
    return [c for c in out if c.impact_speed > 0.0]


def contact_limits(pair, r_eff, m_eff, v, tangential=True):
    """Contact time, peak stiffness and oscillator limits of one contact at impact speed v.
    `pair` is a harness.core.resolved_case.PairParameters; the law is the kernel's (`demv law`)."""
    if pair.normal == "hertz":
        delta = hertz_max_overlap(r_eff, m_eff, pair.youngs_eff, v)
        law = demv.normal_law(pair, [(delta, r_eff, m_eff, 0.0)])[0]
        t_c, formula = hertz_contact_time(r_eff, m_eff, pair.youngs_eff, v), "hertz"
    else:
        delta = v / math.sqrt(pair.kn / m_eff)  # undamped peak; k is constant anyway
        law = demv.normal_law(pair, [(delta, r_eff, m_eff, 0.0)])[0]
        t_c, formula = linear_contact_time(pair.kn, m_eff, law.gamma_n), "linear"
    zn = damping_ratio(law.gamma_n, m_eff, law.sn)
    dn, dnd = oscillator_dt(law.sn, m_eff, zn)
    out = {"t_c": t_c, "t_c_formula": formula, "impact_speed": v, "max_overlap": delta, "k_normal": law.sn,
           "gamma_normal": law.gamma_n, "zeta_normal": zn, "dt_osc_normal": dn, "dt_osc_normal_damped": dnd,
           "k_tangential": None, "zeta_tangential": None, "dt_osc_tangential": None,
           "dt_osc_tangential_damped": None}
    if tangential and law.kt > 0.0:
        mt = tangential_mass(m_eff)
        zt = damping_ratio(law.gamma_t, mt, law.kt)
        dt_, dtd = oscillator_dt(law.kt, mt, zt)
        out.update(k_tangential=law.kt, zeta_tangential=zt, dt_osc_tangential=dt_, dt_osc_tangential_damped=dtd)
    return out


def _min_named(items):
    items = [(v, k) for k, v in items if v is not None]
    return min(items)


def predict(case, until=None) -> Prediction:
    """The prediction for a resolved case (harness.core.resolved_case.ResolvedCase), from the pairs that touch
    before `until` (default: the case's run length steps * dt). Raises ValueError when none does."""
    until = case.steps * case.dt if until is None else until
    touches = [t for t in first_touches(case) if t.time <= until]
    if not touches:
        raise ValueError(f"{case.name}: no pair touches (moved ballistically) before {until:.4g} s: "
                         "no contact to predict for")
    tangential = registry.model(case.tangential).tangential_force and case.friction > 0.0
    rows = []
    for t in touches:
        lim = contact_limits(case.pair(*t.materials), t.r_eff, t.m_eff, t.impact_speed, tangential)
        lim.update(contact=t.label, touch_time=t.time, normal_speed=t.normal_speed,
                   initial_overlap=t.initial_overlap, r_eff=t.r_eff, m_eff=t.m_eff, materials=t.materials)
        rows.append(lim)
    lead = max(rows, key=lambda r: r["impact_speed"])
    smallest = min(case.particles, key=lambda p: (p.radius, p.mass))
    m = case.materials[smallest.material]
    dt_r = rayleigh_dt(smallest.radius, m.density, m.youngs_modulus, m.poisson_ratio)
    worst_n = min(rows, key=lambda r: r["dt_osc_normal_damped"])
    t_rows = [r for r in rows if r["dt_osc_tangential_damped"] is not None]
    worst_t = min(t_rows, key=lambda r: r["dt_osc_tangential_damped"]) if t_rows else None
    predicted, binding = _min_named([("rayleigh", dt_r), ("hertz_contact_time", lead["t_c"]),
                                     ("oscillator_normal_damped", worst_n["dt_osc_normal_damped"])])
    integ, binding_i = _min_named([("oscillator_normal_damped", worst_n["dt_osc_normal_damped"]),
                                   ("oscillator_tangential_damped",
                                    worst_t["dt_osc_tangential_damped"] if worst_t else None)])
    return Prediction(
        t_c=lead["t_c"], t_c_formula=lead["t_c_formula"], impact_speed=lead["impact_speed"], contact=lead["contact"],
        touch_time=lead["touch_time"], dt_rayleigh=dt_r, rayleigh_particle=smallest.id, dt_hertz=lead["t_c"],
        dt_osc_normal=worst_n["dt_osc_normal"], dt_osc_normal_damped=worst_n["dt_osc_normal_damped"],
        zeta_normal=worst_n["zeta_normal"],
        dt_osc_tangential=worst_t["dt_osc_tangential"] if worst_t else None,
        dt_osc_tangential_damped=worst_t["dt_osc_tangential_damped"] if worst_t else None,
        zeta_tangential=worst_t["zeta_tangential"] if worst_t else None,
        predicted=predicted, binding=binding, predicted_integrator=integ, binding_integrator=binding_i,
        contacts=rows)


def describe(p: Prediction) -> str:
    """Lines that state every limit, its formula and which binds."""
    def f(v):
        return "-" if v is None else f"{v:.4g} s ({v / p.t_c:.4f} t_c)"
    lines = [
        f"t_c = {p.t_c:.4g} s ({p.t_c_formula} contact time at the largest impact speed {p.impact_speed:.4g} m/s, "
        f"contact {p.contact}, first touch at {p.touch_time:.4g} s)",
        f"  Rayleigh dt_R (particle {p.rayleigh_particle}) = {f(p.dt_rayleigh)}",
        f"  Hertz contact time                  = {f(p.dt_hertz)}",
        f"  2/omega_n (undamped)                = {f(p.dt_osc_normal)}",
        f"  2/omega_n (sqrt(1+z^2)-z), z={p.zeta_normal:.3f} = {f(p.dt_osc_normal_damped)}",
    ]
    if p.dt_osc_tangential is not None:
        lines += [f"  2/omega_t (stick, m_t = 2/7 m*)     = {f(p.dt_osc_tangential)}",
                  f"  2/omega_t damped, z={p.zeta_tangential:.3f}      = {f(p.dt_osc_tangential_damped)}"]
    lines.append(f"  binds: {p.binding} ({f(p.predicted)}); integrator limit: {p.binding_integrator} "
                 f"({f(p.predicted_integrator)})")
    return "\n".join(lines)
