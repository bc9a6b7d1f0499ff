"""Evaluating a case's oracles (harness/verification/oracles.py) on its runs."""
from dataclasses import dataclass

from harness.analysis import analytical
from harness.analysis.comparator import relative_error
from harness.analysis.diff import diff_runs, replica_verdicts
from harness.analysis.observables import impact_observables
from harness.core import models as registry

DEFAULT_TOLERANCE = {"hertz_normal_impact": 0.005, "linear_normal_impact": 0.005, "rigid_body_sliding": 0.02,
                     "stick_tangential_restitution": None}  # None: the error budget of MODEL.md §7.2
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
                t += " -- no longer deviates: remove it from oracles.known_deviations"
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
        ref = analytical.linear_impact(pair["kn"], m_eff, resolved["case"]["contact"]["restitution"])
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
    out = []
    for model in oracles.energy_models:
        label = f"native:{model}"
        run = runs.get(label)
        if run is None or isinstance(run, str):
            out.append(Check("energy_closure", label, "run", 0.0, 1.0, 0.0, False))
            continue
        e = run.summary["energy"]
        value = float(e["max_abs_residual"]) / abs(float(e["E0"]))
        out.append(Check("energy_closure", label, "max_abs_residual_over_E0", value, 0.0, oracles.max_residual,
                         value <= oracles.max_residual))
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
            model = label.split(":", 1)[1]
            if oracles.analytical_models is not None and model not in oracles.analytical_models:
                continue
            if name in ("rigid_body_sliding", "stick_tangential_restitution") and \
                    not registry.model(model).tangential_force:
                continue  # no tangential force: nothing slides against friction, nothing sticks
            checks += analytical_checks(name, tol, resolved, label, run)
    checks += energy_checks(oracles, runs)
    checks += replica_checks(oracles, runs)
    for c in checks:
        for dev in oracles.known_deviations:
            if (dev["oracle"], dev["run"], dev["quantity"]) == (c.oracle, c.run, c.quantity):
                c.known_deviation = dev["reason"]
    return checks
