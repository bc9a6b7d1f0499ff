"""The theory of the eight Chung & Ooi (2011) tests (MODEL.md §8), and the oracles that gate them.

Independent of what it checks: every number here comes from the family's base case file read as YAML
(materials, radii, restitution, friction: nothing from `demv resolve`, the kernel or
harness/analysis/analytical.py), and from the measured velocities before the impact and the measured
normal restitution where the derivation takes them as given.

    hertz(...)          §8.1  maximum overlap, maximum force, contact time, and the loading curve F(delta)
    rigid_impact(...)   §8.3  rigid-body impulses: gross sliding or rolling at the end, wall or two spheres
    check_family(...)   the oracle rows of one family's table (test, point, code, model, quantity, error, tolerance)

The formula copies that remain in the Python tree, and why (everything the kernel computes is otherwise asked
of it: R* and m* and the normal law through `demv law`, beta, E*, G* and the skin through `demv resolve`, a
model's friction limit, keywords and history through `demv models --json`):
  * this module: Hertz (E*, R*, m* mixed from the raw case), the rigid-body impulses: an independent oracle;
  * harness/analysis/analytical.py: the Hertz impact, the linear spring-dashpot (-2 beta sqrt(m* k_n) with the
    resolved beta), rigid-body sliding, the stick oscillator of MODEL.md §7.2 from the raw case and its error
    budget, the Rayleigh time step: the analytical references the runs are checked against;
  * harness/analysis/critical_dt.py: the predicted limits (contact time, oscillator limits, m_t = 2/7 m*):
    predictions made before a run, from the kernel's law at the predicted overlap;
  * reference/exact_inputs.py: LAMMPS' own formulas (its tsuji polynomial, its E* mixing, its wall's
    1.333333333333333), evaluated as LAMMPS evaluates them to find the inputs that reproduce the kernel;
  * reference/liggghts_mapping.py, lammps_mapping.py: the codes' input definitions (kn = 4/3 E*, kt = kappa 8 G*,
    kappa k_n) and reference/mapping.py r_t = sqrt(k_t/S_n) as one constant (both codes take it as a number,
    the kernel only evaluates it at a contact state);
  * reference/bench_inputs.py: LAMMPS gran/hertz/history's constants (approximate by design, its docstring).
"""
import math
from dataclasses import dataclass

import yaml

#: integral_0^1 dx / sqrt(1 - x^(5/2)) = (2/5) B(2/5, 1/2) (MODEL.md §8.1)
LOADING_INTEGRAL = 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)

# Tolerances (MODEL.md §8.5 says where each comes from)
TOL_HERTZ = 0.005          # relative: dt = t_c/500 and the interpolated zero crossings
TOL_RESTITUTION = 2.0e-3   # absolute: the linear dashpot's first-order jumps at touch and separation
TOL_SLIDING = 0.02         # absolute on the normalised quantities (and the rebound angle in rad)
SLIDING_MARGIN = 1.5       # the sliding oracle applies where tan(theta_c) >= 1.5 x 3.5 mu (1 + e)
TOL_SYMMETRIC = 1.0e-9     # test 7: relative to the initial contact-point speed / spin


@dataclass
class Body:
    radius: float
    mass: float
    youngs: float
    poisson: float

    @property
    def inertia(self):
        return 0.4 * self.mass * self.radius ** 2


def bodies(base_case_path):
    """(sphere 1, sphere 2 or None for a rigid plane, mu, e) from the base case file as written."""
    doc = yaml.safe_load(open(base_case_path).read())
    mats = doc["materials"]

    def body(p):
        m = mats[p["material"]]
        r = float(p["radius"])
        return Body(r, 4.0 / 3.0 * math.pi * r ** 3 * float(m["density"]), float(m["youngs_modulus"]),
                    float(m["poisson_ratio"]))

    ps = doc["particles"]
    c = doc["contact"]
    return body(ps[0]), (body(ps[1]) if len(ps) > 1 else None), float(c.get("friction", 0.0)), \
        float(c.get("restitution", 1.0))


def effective(b1: Body, b2):
    """R*, m*, E* of the pair (b2 None: a rigid plane, E* = E/(1 - nu^2) of the sphere alone)."""
    if b2 is None:
        return b1.radius, b1.mass, b1.youngs / (1.0 - b1.poisson ** 2)
    r = b1.radius * b2.radius / (b1.radius + b2.radius)
    m = b1.mass * b2.mass / (b1.mass + b2.mass)
    e = 1.0 / ((1.0 - b1.poisson ** 2) / b1.youngs + (1.0 - b2.poisson ** 2) / b2.youngs)
    return r, m, e


def hertz(r_eff, m_eff, e_eff, v0):
    """§8.1: delta_max, F_max, t_c of an elastic Hertz impact at the approach speed v0."""
    k = 4.0 / 3.0 * e_eff * math.sqrt(r_eff)
    d = (5.0 * m_eff * v0 * v0 / (4.0 * k)) ** 0.4
    return {"max_overlap": d, "max_normal_force": k * d ** 1.5, "contact_time": 2.0 * LOADING_INTEGRAL * d / v0,
            "k": k}


def hertz_force_time(r_eff, m_eff, e_eff, v0, n=400):
    """§8.1: F(t) over the contact, from t(delta) = (delta_max/v0) integral_0^x dx/sqrt(1 - x^(5/2)) (loading)
    and its mirror (unloading); returns lists (t, delta, F)."""
    h = hertz(r_eff, m_eff, e_eff, v0)
    d, tc = h["max_overlap"], h["contact_time"]
    xs = [(k / n) for k in range(n + 1)]
    ts = []
    acc, prev = 0.0, 0.0
    for x in xs:  # midpoint rule in s = sqrt(1 - x^(5/2))-free form: substitute x = 1 - s^2 near the end
        if x > 0:
            m = 0.5 * (prev + x)
            acc += (x - prev) / math.sqrt(max(1.0 - m ** 2.5, 1e-300))
        ts.append(acc * d / v0)
        prev = x
    scale = 0.5 * tc / ts[-1]  # the quadrature's end singularity: rescale to the exact half time
    ts = [t * scale for t in ts]
    t_all = ts + [tc - t for t in reversed(ts[:-1])]
    x_all = xs + list(reversed(xs[:-1]))
    return t_all, [x * d for x in x_all], [h["k"] * (x * d) ** 1.5 for x in x_all]


def rigid_impact(b1: Body, b2, mu, e, vn, vt, vct, w1):
    """§8.3: rigid-body impact with J_n = m* (1 + e) v_n and Coulomb friction; returns (after, sliding):
    after = {vt, vct, w1, vn} (relative centre and contact-point velocities along +x, spin of sphere 1 in the
    paper's sign, -w_y), sliding = the contact point still slides at the end."""
    _, m_eff, _ = effective(b1, b2)
    inv_mt = 1.0 / b1.mass + b1.radius ** 2 / b1.inertia
    inv_m = 1.0 / b1.mass
    if b2 is not None:
        inv_mt += 1.0 / b2.mass + b2.radius ** 2 / b2.inertia
        inv_m += 1.0 / b2.mass
    jn = m_eff * (1.0 + e) * vn
    j_stop = abs(vct) / inv_mt          # the tangential impulse that stops the contact point
    sliding = mu * jn < j_stop
    jt = (mu * jn if sliding else j_stop) * (1.0 if vct > 0 else -1.0)  # against +x motion of the contact point
    # sphere 1 gets -jt along x; its spin about y changes by -(R/I) (n x F)_y... with F = -jt x: torque
    # -R n x F = -R z x (-jt x) = R jt (z x x) = R jt y, so w_y grows by R jt / I; paper sign w = -w_y
    return {"vt": vt - jt * inv_m, "vct": vct - jt * inv_mt, "w1": w1 - b1.radius * jt / b1.inertia,
            "vn": e * vn}, sliding


def _row(fam, r, quantity, measured, theory, tol, kind="absolute"):
    err = abs(measured - theory) if kind == "absolute" else abs(measured - theory) / abs(theory)
    passed = bool(err <= tol)
    known = None if passed else fam.known_deviation(r["model"])
    if known and math.isfinite(r.get("friction_impulse_ratio", math.nan)):
        known += f" (this run: tangential impulse / (mu J_n) = {r['friction_impulse_ratio']:.4f})"
    return {"family": fam.name, "test": fam.test, "point": int(r["point"]), "value": r["value"], "code": r["code"],
            "model": r["model"], "quantity": quantity, "measured": measured, "theory": theory, "error": err,
            "error_kind": kind, "tolerance": tol, "passed": passed, "known_deviation": known or ""}


def theory_columns(fam, row):
    """The theory values beside a measured row (nan where no exact theory applies)."""
    b1, b2, mu, e_in = bodies(fam.base)
    out = {}
    if fam.test in (1, 2):
        r, m, es = effective(b1, b2)
        h = hertz(r, m, es, row["vn_before"])
        out.update(theory_max_overlap=h["max_overlap"], theory_max_normal_force=h["max_normal_force"],
                   theory_contact_time=h["contact_time"])
    if fam.test == 3:
        out["theory_restitution"] = float(row["value"])
    if fam.test in (4, 5, 6, 8):
        e = row["restitution_measured"]
        after, sliding = rigid_impact(b1, b2, mu, e, row["vn_before"], row["vt_before"], row["vct_before"],
                                      row["w_before"])
        vn1 = after["vn"]
        out.update(theory_sliding=float(sliding),
                   theory_et_centre=after["vt"] / row["vt_before"] if row["vt_before"] else math.nan,
                   theory_omega_after_paper=after["w1"],
                   theory_rebound_angle_contact_deg=math.degrees(math.atan2(after["vct"], vn1)),
                   theory_vtc_after_over_mu_vn_after=after["vct"] / (mu * vn1),
                   theory_r_omega_after_over_mu_vn=b1.radius * after["w1"] / (mu * row["vn_before"]),
                   theory_beta_contact=-after["vct"] / row["vct_before"],
                   theory_tan_recoil_contact=after["vct"] / vn1)
    if fam.test == 7:
        out.update(theory_vt_after=0.0, theory_omega_after_paper=row["w_before"])
    return out


def check_family(fam, table):
    """The oracle rows of a family's table (a DataFrame of measured rows with theory_* columns)."""
    rows = []
    for _, r in table.iterrows():
        if fam.test in (1, 2):
            for q in ("max_overlap", "max_normal_force", "contact_time"):
                rows.append(_row(fam, r, q, r[q], r[f"theory_{q}"], TOL_HERTZ, "relative"))
        elif fam.test == 3:
            rows.append(_row(fam, r, "restitution", r["restitution_measured"], r["theory_restitution"],
                             TOL_RESTITUTION))
        elif fam.test in (4, 5, 6, 8):
            if not (r["sliding_ratio"] >= SLIDING_MARGIN):
                continue
            # normalised so that the tolerance reads alike: spin by mu (1 + e) v_n / R, angles in rad
            b1, b2, mu, _ = bodies(fam.base)
            e = r["restitution_measured"]
            vn = r["vn_before"]
            w_scale = mu * (1.0 + e) * vn / b1.radius
            # §8.4: a torque arm R - delta/2 (the liggghts convention) lowers the spin impulse by up to
            # eps = delta_max / (2 R); each quantity's tolerance adds its sensitivity times eps
            eps = hertz(*effective(b1, b2), vn)["max_overlap"] / (2.0 * b1.radius)
            tan_i = r["tan_incidence_contact"]

            def tol(sensitivity):
                return TOL_SLIDING + sensitivity * eps

            if fam.test == 4:
                rows.append(_row(fam, r, "et_centre", r["et_centre"], r["theory_et_centre"], tol(0.0)))
                rows.append(_row(fam, r, "omega_after / (mu (1+e) vn / R)", r["omega_after_paper"] / w_scale,
                                 r["theory_omega_after_paper"] / w_scale, tol(2.5)))
                rows.append(_row(fam, r, "rebound_angle_contact (rad)", math.radians(r["rebound_angle_contact_deg"]),
                                 math.radians(r["theory_rebound_angle_contact_deg"]), tol(2.5 * mu * (1 + e) / e)))
            elif fam.test == 5:
                rows.append(_row(fam, r, "vtc_after_over_mu_vn_after", r["vtc_after_over_mu_vn_after"],
                                 r["theory_vtc_after_over_mu_vn_after"], tol(2.5 * (1 + e) / e)))
                rows.append(_row(fam, r, "r_omega_after_over_mu_vn", r["r_omega_after_over_mu_vn"],
                                 r["theory_r_omega_after_over_mu_vn"], tol(2.5 * (1 + e))))
            else:
                rows.append(_row(fam, r, "beta_contact", r["beta_contact"], r["theory_beta_contact"],
                                 tol(2.5 * mu * (1 + e) / tan_i)))
                # recoil over the incidence, so that large angles weigh alike
                rows.append(_row(fam, r, "tan_recoil_contact / tan_incidence_contact",
                                 r["tan_recoil_contact"] / tan_i, r["theory_tan_recoil_contact"] / tan_i,
                                 tol(2.5 * mu * (1 + e) / (e * tan_i))))
        elif fam.test == 7:
            scale = abs(r["w_before"])
            b1, _, _, _ = bodies(fam.base)
            rows.append(_row(fam, r, "vt_after / (R w0)", r["vt_after"] / (b1.radius * scale), 0.0, TOL_SYMMETRIC))
            rows.append(_row(fam, r, "omega_after / w0", r["omega_after_paper"] / scale, 1.0, TOL_SYMMETRIC))
    return rows
