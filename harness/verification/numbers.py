"""The verified numbers of a run: dimensionless, so one relative tolerance with
one absolute floor judges them all.

  energy    max_abs_residual, final residual, lost_at_separation and every
            dissipation term, over E0
  impact    restitution coefficients, rebound angle (deg), spin_i R_i / |v_n0|,
            contact duration / dt, max overlap / R_i, max normal force R_i / E0
"""
import numpy as np

from harness.analysis.observables import impact_observables


def energy_numbers(run):
    e = run.summary.get("energy")
    if not e:
        return {}
    e0 = abs(float(e["E0"])) or 1.0
    out = {"max_abs_residual_over_E0": float(e["max_abs_residual"]) / e0,
           "final_residual_over_E0": float(e["residual"]) / e0}
    for t in ("lost_at_separation", "diss_normal", "diss_tangential", "diss_friction", "coupling"):
        out[f"{t}_over_E0"] = float(e[t]) / e0
    if float(e.get("diss_rolling", 0.0)) != 0.0 or float(e.get("pe_rolling", 0.0)) != 0.0:  # a rolling model
        out["diss_rolling_over_E0"] = float(e["diss_rolling"]) / e0
    return out


def impact_numbers(run):
    o = impact_observables(run)
    out = {}
    p0 = run.summary["case"]["particles"][0]
    radius = float(p0["radius"])
    e = run.summary.get("energy") or {}
    e0 = abs(float(e.get("E0", 0.0))) or None
    for k in ("normal_restitution", "tangential_restitution", "rebound_angle_deg"):
        if k in o:
            out[k] = o[k]
    if "spin_i" in o and o.get("normal_velocity_before"):
        out["spin_i_R_over_vn0"] = o["spin_i"] * radius / abs(o["normal_velocity_before"])
    if "contact_duration" in o:
        out["contact_duration_over_dt"] = o["contact_duration"] / run.dt
    if "max_overlap" in o:
        out["max_overlap_over_R"] = o["max_overlap"] / radius
    if "max_normal_force" in o and e0:
        out["max_normal_force_R_over_E0"] = o["max_normal_force"] * radius / e0
    out["contact_episodes"] = float(run.summary.get("contact_episodes", len(run.summary.get("contacts") or [])))
    return out


def run_numbers(run):
    out = energy_numbers(run)
    out.update(impact_numbers(run))
    return {k: float(v) for k, v in out.items() if np.isfinite(v)}
