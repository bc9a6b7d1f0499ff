"""Evaluating a case's oracles (harness/verification/oracles.py) on its runs."""
from dataclasses import dataclass

import numpy as np

from harness.analysis import analytical, moving_walls, rolling
from harness.analysis.comparator import relative_error
from harness.analysis.diff import diff_runs, replica_verdicts
from harness.analysis.observables import impact_observables
from harness.core import demv
from harness.core import models as registry
from harness.core.resolved_case import is_moving

DEFAULT_TOLERANCE = {"hertz_normal_impact": 0.005, "linear_normal_impact": 0.005, "rigid_body_sliding": 0.02,
                     "stick_tangential_restitution": None, "belt_rolling": 0.01,
                     "approaching_wall_restitution": 0.005,
                     "rolling_stop": 1e-4}  # None: the error budget of MODEL.md §7.2; rolling_stop: §9.3
#: the oracles of a sphere and a moving plane (moving_wall_checks)
MOVING_WALL_ORACLES = ("belt_rolling", "approaching_wall_restitution")
#: linear law: the restitution is checked to this absolute error (MODEL.md §7: exactly e)
RESTITUTION_TOLERANCE = 1e-3


@dataclass
class Check:
    oracle: str
    run: str
    quantity: str
    value: float
    expected: float
    tolerance: float
    passed: bool
    known_deviation: str = ""  # the stated reason, when the case declares this check a known deviation

    @property
    def verdict(self):
        if self.known_deviation:
            return "known deviation" if not self.passed else "UNEXPECTED PASS"
        return "pass" if self.passed else "FAIL"

    @property
    def ok(self):
        """Counts as passing: passed, or failed as a declared known deviation."""
        return self.passed != bool(self.known_deviation)

    def text(self):
        t = (f"{self.oracle} {self.run} {self.quantity}: {self.value:.9g} vs {self.expected:.9g} "
             f"(tolerance {self.tolerance:.3g}) {self.verdict}")
        if self.known_deviation:
            t += f" [{self.known_deviation}]"
            if self.passed:
                where = "energy_closure.except" if self.oracle == "energy_closure" else "known_deviations"
                t += f" -- no longer deviates: remove it from oracles.{where}"
        return t


def _rel(oracle, run, q, value, expected, tol):
    err = float(relative_error(value, expected, scale=abs(expected)))
    return Check(oracle, run, q, value, expected, tol, err <= tol)


def _first_contact_setup(resolved, run):
    ep = run.summary["contacts"][0]
    i, j = int(ep["i"]), int(ep["j"])
    ids = [p["id"] for p in resolved["particles"]]
    if j < 0:
        return analytical.effective_pair(resolved, ids.index(i), wall=-j - 1)
    return analytical.effective_pair(resolved, ids.index(i), ids.index(j))


def analytical_checks(name, tol, resolved, label, run):
    if not run.summary.get("contacts"):
        return [Check(name, label, "contact", 0.0, 1.0, 0.0, False)]
    o = impact_observables(run)
    r_eff, m_eff, pair = _first_contact_setup(resolved, run)
    v0 = -o.get("normal_velocity_before", 0.0)
    checks = []
    if name == "hertz_normal_impact":
        ref = analytical.hertz_impact(r_eff, m_eff, pair["youngs_eff"], v0)
        for q in ("max_overlap", "max_normal_force", "contact_duration"):
            checks.append(_rel(name, label, q, o[q], ref[q], tol))
    elif name == "linear_normal_impact":
        if pair["damping"] == "liggghts":  # restitution: the case's e, the design value (MODEL.md §7.1)
            ref = analytical.linear_impact(pair["kn"], m_eff, pair["beta"], resolved["case"]["contact"]["restitution"])
        else:  # LAMMPS' laws: the closed form with the kernel's gamma_n (constant with hooke: tsuji, *velocity)
            gamma = analytical.constant_normal_damping(pair, r_eff, m_eff, o["max_overlap"])
            ref = analytical.spring_dashpot_impact(pair["kn"], m_eff, gamma)
        checks.append(_rel(name, label, "contact_duration", o["contact_duration"], ref["contact_duration"], tol))
        e = ref["normal_restitution"]
        checks.append(Check(name, label, "normal_restitution", o["normal_restitution"], e, RESTITUTION_TOLERANCE,
                            abs(o["normal_restitution"] - e) <= RESTITUTION_TOLERANCE))
    elif name == "rigid_body_sliding":
        mu = resolved["friction"]
        e_n = o["normal_restitution"]
        radius = resolved["particles"][0]["radius"]
        ref = analytical.rigid_sliding(v0, o["tangential_velocity_before"], mu, e_n, radius)
        checks.append(Check(name, label, "sliding_throughout", 1.0 if ref["sliding_throughout"] else 0.0, 1.0, 0.0,
                            ref["sliding_throughout"]))
        # the friction impulse, mu (1 + e_n) v_n per unit mass, and the spin it gives
        checks.append(_rel(name, label, "tangential_velocity_change",
                           o["tangential_velocity_before"] - o["tangential_velocity_after"],
                           o["tangential_velocity_before"] - ref["tangential_velocity_after"], tol))
        checks.append(_rel(name, label, "spin", o["spin_i"], ref["spin"], tol))
    elif name == "stick_tangential_restitution":
        checks += _stick_checks(name, resolved, label, run, o)
    return checks


def _moving_wall(resolved):
    """The case's one moving wall: (unit normal, velocity) from demv resolve."""
    moving = [w for w in resolved["walls"] if is_moving(w.get("velocity", [0, 0, 0]))]
    if len(moving) != 1:
        raise ValueError("the moving-wall oracles need exactly one moving wall")
    n = np.array(moving[0]["normal"], dtype=float)
    return n / np.linalg.norm(n), np.array(moving[0]["velocity"], dtype=float)


def _sphere_mass(resolved):
    p = resolved["particles"][0]
    return float(p["mass"]), float(p["radius"]), int(p["id"])


def moving_wall_checks(name, tol, resolved, label, run):
    """belt_rolling and approaching_wall_restitution (harness/analysis/moving_walls.py, MODEL.md §7.8)
    on a run of one sphere and one moving plane."""
    n, u_wall = _moving_wall(resolved)
    mass, radius, pid = _sphere_mass(resolved)
    traj = run.particle(pid)
    first, last = traj.iloc[0], traj.iloc[-1]
    v_end = np.array([last.vx, last.vy, last.vz])
    w_end = np.array([last.wx, last.wy, last.wz])
    checks = []
    if name == "belt_rolling":
        speed = float(np.linalg.norm(u_wall))
        along = u_wall / speed
        ref = moving_walls.belt_rolling(speed)
        centre = float(v_end @ along)
        surface = float(-radius * (w_end @ np.cross(n, along)))
        checks.append(_rel(name, label, "centre_speed", centre, ref["centre_speed"], tol))
        checks.append(_rel(name, label, "surface_speed", surface, ref["surface_speed"], tol))
        e = run.summary.get("energy")
        if e is not None and "work_by_walls" in e:
            checks.append(_rel(name, label, "work_by_walls_per_mass", float(e["work_by_walls"]) / mass,
                               ref["work_per_mass"], tol))
            lost = float(e["diss_friction"]) + float(e["diss_tangential"])
            checks.append(_rel(name, label, "friction_dissipation_per_mass", lost / mass,
                               ref["dissipated_per_mass"], tol))
        else:
            checks.append(Check(name, label, "work_by_walls", float("nan"), ref["work_per_mass"], tol, False))
    elif name == "approaching_wall_restitution":
        restitution = resolved["case"]["contact"].get("restitution")
        if restitution is None:  # a LAMMPS damping law: no design restitution to compare with
            return [Check(name, label, "restitution_in_wall_frame (needs contact.restitution, damping liggghts)",
                          float("nan"), float("nan"), 0.0, False)]
        e = float(restitution)
        wall_speed = float(u_wall @ n)  # > 0: towards the sphere
        approach = -float(np.array([first.vx, first.vy, first.vz]) @ n)
        rebound = float(v_end @ n)
        relative = (rebound - wall_speed) / (approach + wall_speed)
        checks.append(Check(name, label, "restitution_in_wall_frame", relative, e, RESTITUTION_TOLERANCE,
                            abs(relative - e) <= RESTITUTION_TOLERANCE))
        expected = moving_walls.approaching_wall_rebound(approach, wall_speed, e)
        checks.append(_rel(name, label, "rebound_speed", rebound, expected, tol))
        episodes = run.summary.get("contacts") or []
        if resolved["pairs"][0]["normal"] == "hooke" and episodes and episodes[0].get("end_time") is not None:
            ep = episodes[0]
            pair = resolved["pairs"][0]
            ref = analytical.linear_impact(pair["kn"], mass, pair["beta"], e)
            checks.append(_rel(name, label, "contact_duration", float(ep["end_time"]) - float(ep["start_time"]),
                               ref["contact_duration"], tol))
    return checks


def rolling_stop_checks(name, tol, resolved, label, run):
    """rolling_stop (harness/analysis/rolling.py, MODEL.md §9.3) on a run of one sphere rolling on one plane:
    the distance to its stop (the farthest sample along its initial motion) and diss_rolling against the
    initial kinetic energy."""
    model = (resolved.get("rolling") or {}).get("model", "none")
    if model == "none":
        return [Check(name, label, "rolling_model (needs contact.rolling cdt or epsd2)", float("nan"), float("nan"),
                      0.0, False)]
    mass, radius, pid = _sphere_mass(resolved)
    wall = resolved["walls"][0]
    n = np.array(wall["normal"], dtype=float)
    n /= np.linalg.norm(n)
    traj = run.particle(pid)
    first = traj.iloc[0]
    x0 = np.array([first.x, first.y, first.z])
    v0 = np.array([first.vx, first.vy, first.vz])
    vt = v0 - (v0 @ n) * n
    speed = float(np.linalg.norm(vt))
    along = vt / speed
    overlap = radius - float((x0 - np.array(wall["point"], dtype=float)) @ n)
    pair = resolved["pairs"][0]
    if pair["normal"] == "hooke":
        force = float(pair["kn"]) * overlap
    else:  # Hertz: 4/3 E* sqrt(R) delta^(3/2)
        force = 4.0 / 3.0 * float(pair["youngs_eff"]) * np.sqrt(radius) * overlap ** 1.5
    w0 = np.array([first.wx, first.wy, first.wz])
    spin = float(w0 @ np.cross(n, along))  # the spin that rolls the sphere along `along`
    arms = registry.model(registry.parse_run_name(label).model).arms
    arm = radius - 0.5 * overlap if arms == "liggghts" else radius  # MODEL.md §1
    ref = rolling.rolling_stop(speed, spin, radius, mass, arm, float(resolved["rolling"]["rolling_friction"]), force)
    xs = traj[["x", "y", "z"]].to_numpy(dtype=float)
    distance = float(np.max((xs - x0) @ along))
    checks = [_rel(name, label, "stop_distance", distance, ref["distance"], tol)]
    e = run.summary.get("energy")
    if e is not None:
        checks.append(_rel(name, label, "diss_rolling", float(e["diss_rolling"]), ref["dissipated"], tol))
    return checks


def _stick_checks(name, resolved, label, run, o):
    """MODEL.md §7.2: beta_t = -cos(omega_t t_c) from the raw case (analytical.stick_oscillator), against the
    contact point's measured tangential restitution in the frame of the normal at first touch (no initial
    spin: the centre's tangential speed is the contact point's); absolute tolerance: the sum of the neglected
    terms (analytical.stick_error_budget), not analytical_tolerance."""
    case = resolved["case"]
    ep = run.summary["contacts"][0]
    i, j = int(ep["i"]), int(ep["j"])
    osc = analytical.stick_oscillator(case, i, None if j < 0 else j)
    if "tangential_restitution" not in o:
        return [Check(name, label, "tangential_restitution", float("nan"), osc["tangential_restitution"], 0.0,
                      False)]
    radii = {int(p["id"]): float(p["radius"]) for p in case["particles"]}
    budget = analytical.stick_error_budget(osc, -o["normal_velocity_before"], o["tangential_velocity_before"],
                                           float(case["contact"]["friction"]), float(case["time"]["dt"]),
                                           None if j < 0 else radii[i] + radii[j])
    tolerance = budget["total"]
    value, expected = o["tangential_restitution"], osc["tangential_restitution"]
    return [Check(name, label, "tangential_restitution", value, expected, tolerance,
                  abs(value - expected) <= tolerance)]


def energy_checks(oracles, runs):
    """The energy-closure oracle (oracles.py): max |residual| / |E0| of the native run of every model whose
    registry entry closes the ledger, at most the case's max_residual. A model the case did not run (a
    --models or --codes choice) is not checked; a run that failed fails its check. The case's exceptions
    are checked too and carry their reason, as known deviations do (one that passes fails the case)."""
    out = []
    for model in oracles.energy_models(registry.models()):
        label = f"native:{model}"
        if label not in runs:
            continue
        run = runs[label]
        if isinstance(run, str):
            c = Check("energy_closure", label, "run", 0.0, 1.0, 0.0, False)
        else:
            e = run.summary["energy"]
            value = float(e["max_abs_residual"]) / abs(float(e["E0"]))
            c = Check("energy_closure", label, "max_abs_residual_over_E0", value, 0.0, oracles.max_residual,
                      value <= oracles.max_residual)
        c.known_deviation = oracles.energy_exceptions.get(model, "")
        out.append(c)
    return out


#: the dissipation columns of energy.csv (MODEL.md §7.4: none decreases from one step to the next)
DISSIPATION_TERMS = ("diss_normal", "diss_tangential", "diss_friction")
#: round-off bound on a step's decrease, relative to |E0|: each column is a running sum of O(E0) terms in
#: doubles (unit round-off 1.1e-16), printed with 17 digits; 1e-12 leaves 1e4 ulp for the sum's growth
SECOND_LAW_TOLERANCE = 1e-12


#: MODEL.md §7.4: with the total-force check the friction increment has no sign
TOTAL_CHECK_REASON = ("coulomb_check total (MODEL.md §7.4): the reset spring F_lim T_hat - F_v is not the return of "
                      "the elastic trial, so the friction increment has no sign; a decrease is energy the check creates")


def _tangential_stiffnesses(resolved, contacts):
    """k_t of every row of a contacts.csv table (columns i, j, overlap): the kernel's Mindlin-type k_t
    (tangential_stiffness.h, the stiffness of every elastic-check model) at the row's overlap, from `demv
    law` (one call per contact pair, with its R* and material pair)."""
    index = {int(p["id"]): k for k, p in enumerate(resolved["particles"])}
    kt = np.zeros(len(contacts))
    for (i, j), rows in contacts.groupby(["i", "j"]).indices.items():
        i, j = int(i), int(j)
        r_eff, m_eff, pair = (analytical.effective_pair(resolved, index[i], wall=-j - 1) if j < 0 else
                              analytical.effective_pair(resolved, index[i], index[j]))
        overlaps = contacts.overlap.to_numpy(dtype=float)[rows]
        law = demv.normal_law(pair, [(max(d, 0.0), r_eff, m_eff, 0.0) for d in overlaps])
        kt[rows] = [r.kt for r in law]
    return kt


def _slip_turn_bound(resolved, run):
    """Per energy row, MODEL.md §7.4's bound on a step's friction decrease of the elastic-check models,
    sum over the contacts active at the step of k_t |v_t dt|^2 / 2 (v_t the contact point's tangential
    velocity with arms R, the larger at the step's two ends)."""
    case = resolved["case"]
    steps = run.energy.step.to_numpy()
    bound = np.zeros(len(steps))
    if run.contacts.empty:
        return bound
    stiffness = _tangential_stiffnesses(resolved, run.contacts)
    traj = {pid: run.particle(pid).set_index("step") for pid in run.particle_ids}
    radius = {int(p["id"]): float(p["radius"]) for p in case["particles"]}
    row = {int(s): k for k, s in enumerate(steps)}
    dt = run.dt
    for k, c in enumerate(run.contacts.itertuples()):
        i, j, s = int(c.i), int(c.j), int(c.step)
        vt = 0.0
        for step in (s - 1, s):
            if step not in traj[i].index:
                continue
            a = traj[i].loc[step]
            xi, vi, wi = (np.array([a.x, a.y, a.z]), np.array([a.vx, a.vy, a.vz]), np.array([a.wx, a.wy, a.wz]))
            if j < 0:
                w = case["walls"][-j - 1]
                n = np.array(w["normal"], dtype=float)
                n /= np.linalg.norm(n)
                vc = vi - np.cross(radius[i] * wi, n)
            else:
                b = traj[j].loc[step]
                xj = np.array([b.x, b.y, b.z])
                n = (xi - xj) / np.linalg.norm(xi - xj)
                vc = vi - np.array([b.vx, b.vy, b.vz]) - np.cross(radius[i] * wi + radius[j] * np.array(
                    [b.wx, b.wy, b.wz]), n)
            vt = max(vt, float(np.linalg.norm(vc - (vc @ n) * n)))
        if s in row:
            bound[row[s]] += 0.5 * stiffness[k] * (vt * dt) ** 2
    return bound


def _coulomb_check(resolved, model):
    """The force a run's limit is checked on: the case's contact.coulomb_check for a model that takes it (its
    registry coulomb_checks are not empty), else the model's own coulomb_check."""
    return registry.model(model).coulomb_check_for(resolved["case"]["contact"].get("coulomb_check"))


def second_law_checks(resolved, runs):
    """MODEL.md §7.4 on every native run with an energy ledger: the largest decrease of each dissipation
    column from one output row to the next, over |E0|. diss_normal, diss_tangential: at most the round-off
    bound. diss_friction of the elastic-check models: at most the round-off bound plus k_t |v_t dt|^2 / 2 per
    contact and step (the branch condition's bound; times output.every per row). Total-check runs: a decrease is a
    known deviation of the model class (TOTAL_CHECK_REASON), reported with its size."""
    out = []
    for label, run in runs.items():
        if not label.startswith("native:") or isinstance(run, str) or run.energy.empty or len(run.energy) < 2:
            continue
        model = label.split(":", 1)[1]
        e0 = abs(float(run.summary["energy"]["E0"]))
        if not e0 > 0:
            continue
        for term in DISSIPATION_TERMS:
            d = run.energy[term].to_numpy(dtype=float)
            dip = np.maximum(0.0, -(d[1:] - d[:-1]))
            allowed = np.full(len(dip), SECOND_LAW_TOLERANCE * e0)
            total_check = term == "diss_friction" and _coulomb_check(resolved, model) == "total"
            if term == "diss_friction" and not total_check:
                # output.every > 1: a row spans `every` steps, each bounded (with the row's v_t and k_t)
                every = int((run.summary["case"].get("output") or {}).get("every", 1))
                allowed += every * _slip_turn_bound(resolved, run)[1:]
            k = int(np.argmax(dip / allowed))
            c = Check("second_law", label, f"{term}_max_decrease_over_E0", float(dip[k]) / e0 + 0.0, 0.0,
                      float(allowed[k]) / e0, bool(dip[k] <= allowed[k]))
            if total_check and not c.passed:
                c.known_deviation = TOTAL_CHECK_REASON
            out.append(c)
    return out


def replica_checks(oracles, runs):
    """The replica gate (diff.replica_verdicts: x, v, w, energy, force, contact steps) of every replica pair."""
    out = []
    for rep in oracles.replicas:
        ref, nat = runs.get(rep.label), runs.get(f"native:{rep.model}")
        if ref is None or nat is None or isinstance(ref, str) or isinstance(nat, str):
            out.append(Check("cross_code", rep.label, "run", 0.0, 1.0, 0.0, False))
            continue
        for quantity, value, passed in replica_verdicts(diff_runs(nat, ref), oracles.replica_tolerance):
            steps = quantity == "contact_steps_equal"
            out.append(Check("cross_code", rep.label, quantity, value, 1.0 if steps else 0.0,
                             0.0 if steps else oracles.replica_tolerance, passed))
    return out


def evaluate(oracles, resolved, runs, analytical_runs):
    """Every check of the case. `analytical_runs`: labels the analytical oracles apply to."""
    checks = []
    for name in oracles.analytical:
        tol = oracles.analytical_tolerance or DEFAULT_TOLERANCE[name]
        for label in analytical_runs:
            run = runs.get(label)
            if run is None or isinstance(run, str):
                continue
            model = registry.parse_run_name(label).model
            if oracles.analytical_models is not None and model not in oracles.analytical_models:
                continue
            if name in ("rigid_body_sliding", "stick_tangential_restitution", "belt_rolling", "rolling_stop") and \
                    not registry.model(model).tangential_force:
                continue  # no tangential force: nothing slides against friction, nothing sticks or rolls
            if name in MOVING_WALL_ORACLES:
                checks += moving_wall_checks(name, tol, resolved, label, run)
            elif name == "rolling_stop":
                checks += rolling_stop_checks(name, tol, resolved, label, run)
            else:
                checks += analytical_checks(name, tol, resolved, label, run)
    checks += energy_checks(oracles, runs)
    checks += second_law_checks(resolved, runs)
    checks += replica_checks(oracles, runs)
    for c in checks:
        for dev in oracles.known_deviations:
            if (dev["oracle"], dev["run"], dev["quantity"]) == (c.oracle, c.run, c.quantity):
                c.known_deviation = dev["reason"]
    return checks
