"""Numerical stability: classifying runs, the largest stable dt, stability maps.

Every run of `harness stability` (stability_command.py) gets one class, the
first rule that applies in this order:

  crash          the code exited non-zero (or its adapter refused the output:
                 `detail` says which)
  non_finite     a NaN or inf anywhere in trajectory.csv, energy.csv,
                 contacts.csv or summary.json
  energy_growth  the ledger total rises above E0 by more than the case's
                 energy_tolerance beyond what the fine native run of the same
                 model shows: rise - max(rise_ref, 0) > energy_tolerance with
                 rise = max over the run of (total - E0) / |E0| (none of the
                 cases has a source of energy). The reference's own rise is
                 subtracted because the stock models' ledgers do not close at
                 any dt (reference/README.md, model/README.md: the change of
                 k_t with the displacement history held is not booked; measured
                 6.7 % of E0 for lammps_mindlin in full stick at dt = t_c/50),
                 which is a property of the model, not of the time step; both
                 rises are in stability.csv
  inaccurate     the largest error of the case's accuracy observables against
                 the fine native run of the same model (dt = t_c/1000) is above
                 the case's tolerance
  accurate       otherwise

Accuracy observables (`accuracy_errors`), each through the comparator:
post_velocity (final velocity of every particle, judged against the largest
speed V of the reference run, initial or final), post_spin (final R w, judged
against V), normal_restitution, max_overlap, contact_duration (each relative to
itself). An observable the run lacks while the reference has it (e.g. the
contact broke into several episodes) is an infinite error.

Stable = accurate or inaccurate. The largest stable dt/t_c of a ladder is the
largest rung below which every rung is stable (the first unstable rung is
reported with it).
"""
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from harness.comparator import relative_error
from harness.runs import ENERGY_TERMS

CLASSES = ["accurate", "inaccurate", "energy_growth", "non_finite", "crash"]
STABLE = ("accurate", "inaccurate")
CLASS_COLORS = {"accurate": "#2ca02c", "inaccurate": "#ffbf00", "energy_growth": "#d62728",
                "non_finite": "#9467bd", "crash": "#000000", "not_run": "#d0d0d0"}
CLASS_MARKERS = {"accurate": "o", "inaccurate": "D", "energy_growth": "^", "non_finite": "X", "crash": "s",
                 "not_run": "."}
ACCURACY_OBSERVABLES = ("post_velocity", "post_spin", "normal_restitution", "max_overlap", "contact_duration")
DEFAULT_OBSERVABLES = ["post_velocity", "post_spin", "normal_restitution", "max_overlap"]
MECHANICAL = ["ke_trans", "ke_rot", "pe_grav", "pe_normal", "pe_tangential"]


def classify(crashed, finite, energy_rise, energy_tolerance, error, tolerance, reference_rise=0.0):
    """The class of one run (module docstring): crash > non_finite > energy_growth > inaccurate > accurate.
    energy_rise: max (total - E0)/|E0| of the run, reference_rise that of the fine reference run (only its
    positive part counts); error: the largest accuracy error (inf or nan count as above any tolerance)."""
    if crashed:
        return "crash"
    if not finite:
        return "non_finite"
    base = reference_rise if reference_rise is not None and reference_rise > 0.0 else 0.0
    if energy_rise is not None and not energy_rise - base <= energy_tolerance:
        return "energy_growth"
    if not error <= tolerance:
        return "inaccurate"
    return "accurate"


def _finite_frame(df):
    num = df.select_dtypes(include=[np.number])
    return bool(np.isfinite(num.values).all()) if num.size else True


def _finite_json(x):
    if isinstance(x, float):
        return math.isfinite(x)
    if isinstance(x, dict):
        return all(_finite_json(v) for v in x.values())
    if isinstance(x, (list, tuple)):
        return all(_finite_json(v) for v in x)
    return True


def non_finite_in(run):
    """Where a run holds a NaN or inf (a list of file names; empty when everything is finite)."""
    bad = []
    for name, df in (("trajectory.csv", run.trajectory), ("energy.csv", run.energy), ("contacts.csv", run.contacts)):
        if not _finite_frame(df):
            bad.append(name)
    if not _finite_json(run.summary):
        bad.append("summary.json")
    return bad


def energy_rise(run):
    """max over the run of (ledger total - E0) / |E0|, and the same for the mechanical energy
    (kinetic + potential terms); (None, None) without an energy ledger."""
    e = run.energy
    if not len(e):
        return None, None
    e0 = float(e.total.iloc[0])
    if e0 == 0.0:
        return None, None
    total = float(np.max(e.total.values - e0)) / abs(e0)
    mech = e[MECHANICAL].sum(axis=1).values
    return total, float(np.max(mech - mech[0])) / abs(e0)


def accuracy_errors(obs, ref, names=DEFAULT_OBSERVABLES):
    """{observable: error} of `obs` against `ref` (both from work_precision.measure)."""
    speeds = [float(np.linalg.norm(v)) for v in ref["_v"].values()]
    v_scale = max(speeds + [ref["_speed0"], 1e-300])
    out = {}
    for n in names:
        if n in ("post_velocity", "post_spin"):
            key = "_v" if n == "post_velocity" else "_s"
            a, b = obs[key], ref[key]
            if set(a) != set(b) or not a:
                out[n] = math.inf
                continue
            ids = sorted(a)
            out[n] = float(np.max(relative_error(np.stack([a[i] for i in ids]), np.stack([b[i] for i in ids]),
                                                 scale=v_scale)))
        else:
            a, b = obs.get(n), ref.get(n)
            if b is None:
                continue  # the reference has no such value: not judged
            out[n] = math.inf if a is None else float(relative_error(a, b))
    return out


@dataclass
class Assessment:
    cls: str
    error: float
    worst: str
    energy_rise: float
    mechanical_rise: float
    detail: str


def assess(run, ref_obs, tolerance, energy_tolerance, observables=DEFAULT_OBSERVABLES, reference_rise=0.0):
    """Classify a loaded run (harness.runs.Run) against the reference observables (work_precision.measure
    of the fine run) and the fine run's energy rise."""
    from harness.work_precision import measure

    bad = non_finite_in(run)
    rise, mech = energy_rise(run)
    if bad:
        return Assessment("non_finite", math.inf, "", math.nan if rise is None else rise,
                          math.nan if mech is None else mech, "non-finite values in " + ", ".join(bad))
    errs = accuracy_errors(measure(run), ref_obs, observables)
    worst = max(errs, key=lambda k: (errs[k] if not math.isnan(errs[k]) else math.inf)) if errs else ""
    err = errs[worst] if errs else 0.0
    cls = classify(False, True, rise, energy_tolerance, err, tolerance, reference_rise)
    return Assessment(cls, err, worst, math.nan if rise is None else rise, math.nan if mech is None else mech, "")


def crashed(message):
    return Assessment("crash", math.nan, "", math.nan, math.nan, message)


def largest_stable(ladder):
    """(largest stable dt/t_c, first unstable dt/t_c, its class, largest accurate dt/t_c) of a ladder:
    a list of (dt_over_tc, class) pairs; rungs with class not_run are ignored."""
    rungs = sorted((x, c) for x, c in ladder if c != "not_run")
    stable = first_bad = bad_class = None
    for x, c in rungs:
        if c in STABLE:
            stable = x
        else:
            first_bad, bad_class = x, c
            break
    accurate = None
    for x, c in rungs:
        if c == "accurate":
            accurate = x
        elif c not in STABLE:
            break
    return stable, first_bad, bad_class, accurate


# ----------------------------------------------------------------------------- outputs

def _load(stability_dir):
    d = Path(stability_dir)
    runs = pd.read_csv(d / "stability.csv")
    pred = pd.read_csv(d / "predictions.csv")
    limits = pd.read_csv(d / "limits.csv") if (d / "limits.csv").exists() else None
    return d, runs, pred, limits


def limits_frame(runs, pred):
    """limits.csv: per instance and code:model, the observed limits against the predicted ones."""
    rows = []
    p = pred.set_index("instance")
    for (inst, code, model), g in runs.groupby(["instance", "code", "model"], sort=False):
        stable, bad, bad_cls, acc = largest_stable(list(zip(g.dt_over_tc, g["class"])))
        r = p.loc[inst]
        rows.append({"instance": inst, "case": r.case, "family": r.family, "parameter": r.parameter,
                     "value": r.value, "code": code, "model": model,
                     "largest_stable_dt_over_tc": stable, "first_unstable_dt_over_tc": bad,
                     "first_unstable_class": bad_cls, "largest_accurate_dt_over_tc": acc,
                     "smallest_rung": float(g.dt_over_tc.min()), "largest_rung": float(g.dt_over_tc.max()),
                     "predicted_dt_over_tc": r.predicted_over_tc, "binding": r.binding,
                     "predicted_integrator_dt_over_tc": r.predicted_integrator_over_tc,
                     "binding_integrator": r.binding_integrator,
                     "rayleigh_over_tc": r.rayleigh_over_tc,
                     "osc_normal_damped_over_tc": r.osc_normal_damped_over_tc,
                     "osc_tangential_damped_over_tc": r.osc_tangential_damped_over_tc})
    return pd.DataFrame(rows)


def make_maps(stability_dir):
    """One PNG per code:model: dt/t_c (log) against E for the stiff family, against the impact speed for
    the speed family, and per case for the single cases, coloured by class, with the predicted limits.
    Returns the PNG paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    d, runs, pred, limits = _load(stability_dir)
    if limits is None:
        limits = limits_frame(runs, pred)
    paths = []
    fams = [f for f in ("stiff", "speed") if f in set(pred.family)]
    singles = pred[~pred.family.isin(fams)]
    for (code, model), g in runs.groupby(["code", "model"], sort=False):
        ncol = len(fams) + (1 if len(singles) else 0)
        widths = [1.0] * len(fams) + ([max(1.6, 0.16 * len(singles))] if len(singles) else [])
        fig, axes = plt.subplots(1, ncol, figsize=(4.6 * sum(widths) + 1.0, 5.4), sharey=True,
                                 gridspec_kw={"width_ratios": widths}, squeeze=False)
        axes = axes[0]
        for ax, fam in zip(axes, fams):
            pf = pred[pred.family == fam].sort_values("value")
            for cls in CLASS_COLORS:
                sel = g[(g.family == fam) & (g["class"] == cls)]
                if len(sel):
                    ax.scatter(sel.value, sel.dt_over_tc, c=CLASS_COLORS[cls], marker=CLASS_MARKERS[cls], s=26,
                               edgecolors="k" if cls != "crash" else "none", linewidths=0.3, zorder=3)
            ax.plot(pf.value, pf.rayleigh_over_tc, "b--", lw=1.0, label="Rayleigh dt_R")
            ax.plot(pf.value, pf.osc_normal_damped_over_tc, "k-", lw=1.2, label="2/omega_n damped")
            if pf.osc_tangential_damped_over_tc.notna().any():
                ax.plot(pf.value, pf.osc_tangential_damped_over_tc, "k:", lw=1.2, label="2/omega_t damped")
            lf = limits[(limits.code == code) & (limits.model == model) & (limits.family == fam)].sort_values("value")
            if len(lf):
                ax.plot(lf.value, lf.largest_stable_dt_over_tc, color="#d62728", lw=2.0, alpha=0.6,
                        drawstyle="default", label="largest stable (observed)")
            ax.set_xscale("log")
            ax.set_yscale("log")
            par = pf.parameter.iloc[0] if len(pf) else fam
            unit = pf.unit.iloc[0] if len(pf) and "unit" in pf and isinstance(pf.unit.iloc[0], str) else ""
            ax.set_xlabel(f"{par} [{unit}]" if unit else par)
            ax.set_title(f"{fam} family", fontsize=10)
            ax.grid(True, which="major", alpha=0.3)
        if len(singles):
            ax = axes[-1]
            order = list(singles.instance)
            xpos = {inst: k for k, inst in enumerate(order)}
            gs = g[g.instance.isin(order)]
            for cls in CLASS_COLORS:
                sel = gs[gs["class"] == cls]
                if len(sel):
                    ax.scatter([xpos[i] for i in sel.instance], sel.dt_over_tc, c=CLASS_COLORS[cls],
                               marker=CLASS_MARKERS[cls], s=26, edgecolors="k" if cls != "crash" else "none",
                               linewidths=0.3, zorder=3)
            for inst in order:
                r = singles[singles.instance == inst].iloc[0]
                x = xpos[inst]
                ax.plot([x - 0.4, x + 0.4], [r.rayleigh_over_tc] * 2, "b--", lw=1.0)
                ax.plot([x - 0.4, x + 0.4], [r.osc_normal_damped_over_tc] * 2, "k-", lw=1.2)
                if np.isfinite(r.osc_tangential_damped_over_tc):
                    ax.plot([x - 0.4, x + 0.4], [r.osc_tangential_damped_over_tc] * 2, "k:", lw=1.2)
                lf = limits[(limits.code == code) & (limits.model == model) & (limits.instance == inst)]
                if len(lf) and np.isfinite(lf.largest_stable_dt_over_tc.iloc[0]):
                    ax.plot([x - 0.4, x + 0.4], [lf.largest_stable_dt_over_tc.iloc[0]] * 2, color="#d62728",
                            lw=2.0, alpha=0.6)
            ax.set_xticks(range(len(order)))
            ax.set_xticklabels(order, rotation=60, ha="right", fontsize=8)
            ax.set_xlim(-0.6, len(order) - 0.4)
            ax.set_yscale("log")
            ax.set_title("single cases", fontsize=10)
            ax.grid(True, axis="y", which="major", alpha=0.3)
        axes[0].set_ylabel("dt / t_c")
        handles = [Line2D([], [], ls="", marker=CLASS_MARKERS[c], color=CLASS_COLORS[c], markeredgecolor="k",
                          markeredgewidth=0.3, label=c) for c in CLASS_COLORS if c in set(g["class"]) or c in STABLE]
        handles += [Line2D([], [], color="b", ls="--", label="Rayleigh dt_R / t_c"),
                    Line2D([], [], color="k", ls="-", label="2/omega_n (damped) / t_c"),
                    Line2D([], [], color="k", ls=":", label="2/omega_t (damped, stick) / t_c"),
                    Line2D([], [], color="#d62728", lw=2.0, alpha=0.6, label="largest stable dt/t_c observed")]
        fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=8, frameon=False)
        fig.suptitle(f"stability map: {code}:{model}", fontsize=11)
        fig.tight_layout(rect=(0, 0.08, 1, 0.95))
        p = d / f"map_{code}__{model}.png"
        fig.savefig(p, dpi=100)
        plt.close(fig)
        paths.append(str(p))
    return paths


def _fmt(x):
    return "-" if x is None or (isinstance(x, float) and not np.isfinite(x)) else f"{x:.3g}"


def summary_table(stability_dir):
    """Markdown: per code:model, the largest stable dt/t_c observed (min / median / max over the case
    instances, and the instance of the min) against the predicted integrator limit."""
    d, runs, pred, limits = _load(stability_dir)
    if limits is None:
        limits = limits_frame(runs, pred)
    lines = ["| code:model | largest stable dt/t_c: min (case) | median | max | predicted 2/omega damped "
             "(integrator, min over cases) | first unstable classes |", "|---|---|---|---|---|---|"]
    for (code, model), g in limits.groupby(["code", "model"], sort=False):
        s = g.largest_stable_dt_over_tc.astype(float)
        if s.notna().any():
            k = s.idxmin()
            lo = f"{s.min():.3g} ({g.loc[k, 'instance']})"
        else:
            lo = "-"
        classes = ", ".join(f"{c} {n}" for c, n in g.first_unstable_class.value_counts().items())
        lines.append(f"| {code}:{model} | {lo} | {_fmt(s.median())} | {_fmt(s.max())} | "
                     f"{_fmt(g.predicted_integrator_dt_over_tc.min())} | {classes or 'none unstable'} |")
    return "\n".join(lines)


def limits_table(stability_dir, code_models=None):
    """Markdown: per case instance, the predicted limits and the largest stable dt/t_c of each code:model."""
    d, runs, pred, limits = _load(stability_dir)
    if limits is None:
        limits = limits_frame(runs, pred)
    pairs = code_models or list(dict.fromkeys(zip(limits.code, limits.model)))
    head = ("| case | binds | predicted | 2/w_n damped | 2/w_t damped | " +
            " | ".join(f"{c}:{m}" for c, m in pairs) + " |")
    lines = [head, "|" + "---|" * (5 + len(pairs))]
    for inst, g in limits.groupby("instance", sort=False):
        r = g.iloc[0]
        cells = []
        for c, m in pairs:
            x = g[(g.code == c) & (g.model == m)]
            cells.append(_fmt(float(x.largest_stable_dt_over_tc.iloc[0])) if len(x) else "")
        lines.append(f"| {inst} | {r.binding} | {_fmt(r.predicted_dt_over_tc)} | "
                     f"{_fmt(r.osc_normal_damped_over_tc)} | {_fmt(r.osc_tangential_damped_over_tc)} | "
                     + " | ".join(cells) + " |")
    return "\n".join(lines)


def load_families(path):
    """cases/stability/families.yaml as a dict with `defaults`, `families`, `cases`."""
    import yaml

    doc = yaml.safe_load(Path(path).read_text()) or {}
    return {"defaults": doc.get("defaults") or {}, "families": doc.get("families") or {},
            "cases": doc.get("cases") or {}}


def write_json(path, obj):
    Path(path).write_text(json.dumps(obj, indent=1, default=float))


def summary_markdown(stability_dir):
    """The stability section's text: the per-model table, then the per-case limits."""
    return "\n".join([
        "Largest stable dt/t_c observed (stable: accurate or inaccurate; every smaller rung stable too), per "
        "code:model over the case instances, against the predicted integrator limit:", "",
        summary_table(stability_dir), "",
        "Per case: predicted limits (dt/t_c) and the largest stable dt/t_c of each code:model:", "",
        limits_table(stability_dir)])
