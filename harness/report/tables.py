"""The tables of a case's runs, shared by `harness compare` and `harness report`."""
import numpy as np

from harness.analysis.diff import diff_runs
from harness.analysis.observables import impact_observables
from harness.core import demv
from harness.core import models as registry
from harness.report.digest import comparison_pairs
from harness.verification.numbers import energy_numbers


def friction_limit_of(label, mu):
    """The friction limit the run's model uses, as a function of an array of normal forces: the model's own
    friction_limit_of (`demv law`, one call for the whole array); None for a model without tangential force."""
    m = registry.model_of_label(label)
    if not m.tangential_force:
        return None
    return lambda fn: np.asarray(demv.friction_limit(m.name, mu, np.asarray(fn, dtype=float).ravel()), dtype=float)


def _fmt(v, spec=".3e"):
    return "-" if v is None else format(v, spec)


def summary_rows(result):
    """Per run: verdict against the oracles, energy without a mechanism."""
    rows = []
    for label, run in result.runs.items():
        if isinstance(run, str):
            rows.append([result.case.stem, label, "ERROR", "-", "-", "-", run.splitlines()[0][:160]])
            continue
        mine = [c for c in result.checks if c.run == label]
        failed = [c for c in mine if not c.ok]
        known = [c for c in mine if c.known_deviation and not c.passed]
        verdict = "FAIL" if failed else ("pass (known deviation)" if known else ("pass" if mine else "baseline only"))
        e = energy_numbers(run)
        rows.append([result.case.stem, label, verdict, _fmt(e.get("max_abs_residual_over_E0")),
                     _fmt(e.get("final_residual_over_E0")), _fmt(e.get("lost_at_separation_over_E0")),
                     "; ".join(f"{c.oracle} {c.quantity}" for c in failed)])
    return rows


def observable_rows(result):
    keys = ["normal_restitution", "tangential_restitution", "rebound_angle_deg", "spin_i", "contact_duration",
            "max_overlap", "max_normal_force"]
    rows = []
    for label, run in result.runs.items():
        if isinstance(run, str):
            continue
        o = impact_observables(run)
        rows.append([label] + [_fmt(o.get(k), ".6g") for k in keys])
    return ["run"] + keys, rows


def diff_rows(result, diffs=None):
    """The differences table: native replica against each reference run, then native:proposed against every
    other run. `diffs` maps (a, b) to diff_runs(a, b) when already computed (harness/report/digest.py)."""
    runs = {k: v for k, v in result.runs.items() if not isinstance(v, str)}
    pairs = comparison_pairs(list(runs))
    cols = ["max_rel_x", "max_rel_v", "max_rel_w", "max_rel_fn", "max_rel_ft", "final_rel_v", "final_rel_w",
            "obs_normal_restitution", "obs_rebound_angle_deg", "obs_spin_i", "obs_contact_duration",
            "max_rel_residual"]
    rows = []
    for a, b in pairs:
        d = diffs[(a, b)] if diffs and (a, b) in diffs else diff_runs(runs[a], runs[b])
        rows.append([a, b] + [_fmt(d.get(c), ".2e") for c in cols] +
                    ["yes" if d["contact_steps_equal"] else "no", "yes" if d["interpolated"] else "no"])
    return ["a", "b"] + cols + ["contact steps equal", "interpolated"], rows
