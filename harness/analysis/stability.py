"""Numerical stability: classifying runs, the largest stable dt, stability maps.

Every run of `harness stability` (harness/commands/stability_command.py) gets one class, the
first rule that applies in this order:

  crash          the code exited non-zero (or its adapter refused the output:
                 `detail` says which)
  non_finite     a NaN or inf anywhere in trajectory.csv, energy.csv,
                 contacts.csv or summary.json
  energy_growth  the run ends with more energy than it started with, by
                 either of two criteria (none of the cases has a source of
                 energy, and every case ends after its contacts have ended):
                 ledger: the ledger total at the end exceeds E0 by more than
                   the case's energy_tolerance beyond what the fine native run
                   of the same model shows, rise - max(rise_ref, 0) >
                   energy_tolerance with rise = (total_end - E0) / |E0|;
                 mechanical: the kinetic + potential terms at the end exceed
                   their initial sum by more than energy_tolerance |E0|.
                 The second is needed because at a coarse dt the ledger books
                 created energy as negative dissipation (measured: stiff family,
                 proposed model, dt = 0.32 t_c: mechanical energy +42 % of E0 at
                 the end, ledger total +2.9 %); the first catches energy the
                 ledger cannot account for. `class_ledger` and
                 `class_mechanical` give each criterion alone
  inaccurate     the largest error of the case's accuracy observables against
                 the fine native run of the same model (dt = t_c/1000) is above
                 the case's tolerance
  accurate       otherwise

Why the end and not the maximum over the run: during a contact the discrete
energy of velocity Verlet is not conserved even where it is stable (for the
harmonic oscillator it swings by ~(omega dt)^2/4, unboundedly as omega dt -> 2),
the overlap found at the first step of a contact stores up to 1/2 k (v dt)^2
at once, and the ledger's own error is O(dt^2) at every step; the maximum
therefore rises smoothly with dt and would make "energy growth" a ledger
accuracy threshold (measured: the proposed model's ledger total peaks 5.8 % of
E0 above E0 at dt = 0.2 t_c on the stiff family, ends 0.6 % above). Both
maxima are in stability.csv (energy_rise_max, mechanical_rise_max).
The reference's own rise is subtracted because the stock models' ledgers do
not close at any dt (model/README.md: the change of k_t with the displacement
history held is not booked), a property of the model, not of the time step.

limits.csv gives the largest stable dt/t_c under the class and under each
criterion alone. Energies are judged against E0: where the normal motion
carries a small part of E0 (grazing incidence), a normal instability shows as
inaccurate before it shows as energy growth; and energy the integrator creates
in a damped contact shows as energy growth only once it exceeds what the
damping removes (before that, as inaccurate).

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
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from harness.analysis.comparator import relative_error
from harness.analysis.work_precision import measure

STABLE = ("accurate", "inaccurate")
CLASS_COLORS = {"accurate": "#2ca02c", "inaccurate": "#ffbf00", "energy_growth": "#d62728",
                "non_finite": "#9467bd", "crash": "#000000", "not_run": "#d0d0d0"}
CLASS_MARKERS = {"accurate": "o", "inaccurate": "D", "energy_growth": "^", "non_finite": "X", "crash": "s",
                 "not_run": "."}
ACCURACY_OBSERVABLES = ("post_velocity", "post_spin", "normal_restitution", "max_overlap", "contact_duration")
DEFAULT_OBSERVABLES = ["post_velocity", "post_spin", "normal_restitution", "max_overlap"]
MECHANICAL = ["ke_trans", "ke_rot", "pe_grav", "pe_normal", "pe_tangential"]


def classify(crashed, finite, energy_rise, energy_tolerance, error, tolerance, reference_rise=0.0,
             mechanical_rise=None):
    """The class of one run (module docstring): crash > non_finite > energy_growth > inaccurate > accurate.
    energy_rise: (total_end - E0)/|E0| of the run (None: not judged), reference_rise that of the fine reference
    run (only its positive part counts); mechanical_rise: (mechanical_end - mechanical_0)/|E0| (None: not
    judged); error: the largest accuracy error (inf or nan count as above any tolerance)."""
    if crashed:
        return "crash"
    if not finite:
        return "non_finite"
    base = reference_rise if reference_rise is not None and reference_rise > 0.0 else 0.0
    if energy_rise is not None and not energy_rise - base <= energy_tolerance:
        return "energy_growth"
    if mechanical_rise is not None and not mechanical_rise <= energy_tolerance:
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


def energy_rise(run, at="end"):
    """(ledger total - E0) / |E0| and the same for the mechanical energy (kinetic + potential terms,
    against their initial sum), at the end of the run (at="end") or the largest over the run (at="max");
    (None, None) without an energy ledger."""
    e = run.energy
    if not len(e):
        return None, None
    e0 = float(e.total.iloc[0])
    if e0 == 0.0:
        return None, None
    total = e.total.values - e0
    mech = e[MECHANICAL].sum(axis=1).values
    mech = mech - mech[0]
    pick = (lambda v: float(v[-1])) if at == "end" else (lambda v: float(np.max(v)))
    return pick(total) / abs(e0), pick(mech) / abs(e0)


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
    energy_rise: float          # (total_end - E0) / |E0|
    mechanical_rise: float      # (mechanical_end - mechanical_0) / |E0|
    detail: str
    cls_mechanical: str = ""
    energy_rise_max: float = math.nan
    mechanical_rise_max: float = math.nan
    cls_ledger: str = ""

    def __post_init__(self):
        self.cls_mechanical = self.cls_mechanical or self.cls
        self.cls_ledger = self.cls_ledger or self.cls


def _nan(x):
    return math.nan if x is None else x


def assess(run, ref_obs, tolerance, energy_tolerance, observables=DEFAULT_OBSERVABLES, reference_rise=0.0):
    """Classify a loaded run (harness.runs.Run) against the reference observables (work_precision.measure
    of the fine run) and the fine run's energy rise at its end."""
    bad = non_finite_in(run)
    rise, mech = energy_rise(run)
    rise_max, mech_max = energy_rise(run, at="max")
    if bad:
        return Assessment("non_finite", math.inf, "", _nan(rise), _nan(mech), "non-finite values in " + ", ".join(bad),
                          "non_finite", _nan(rise_max), _nan(mech_max))
    errs = accuracy_errors(measure(run), ref_obs, observables)
    worst = max(errs, key=lambda k: (errs[k] if not math.isnan(errs[k]) else math.inf)) if errs else ""
    err = errs[worst] if errs else 0.0
    cls = classify(False, True, rise, energy_tolerance, err, tolerance, reference_rise, mech)
    cls_l = classify(False, True, rise, energy_tolerance, err, tolerance, reference_rise)
    cls_m = classify(False, True, None, energy_tolerance, err, tolerance, mechanical_rise=mech)
    return Assessment(cls, err, worst, _nan(rise), _nan(mech), "", cls_m, _nan(rise_max), _nan(mech_max), cls_l)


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
        stable_m, bad_m, bad_cls_m, _ = largest_stable(list(zip(g.dt_over_tc, g["class_mechanical"])))
        stable_l = largest_stable(list(zip(g.dt_over_tc, g["class_ledger"])))[0]
        r = p.loc[inst]
        rows.append({"instance": inst, "case": r.case, "family": r.family, "parameter": r.parameter,
                     "value": r.value, "code": code, "model": model,
                     "largest_stable_dt_over_tc": stable, "first_unstable_dt_over_tc": bad,
                     "first_unstable_class": bad_cls, "largest_accurate_dt_over_tc": acc,
                     "largest_stable_ledger_dt_over_tc": stable_l,
                     "largest_stable_mechanical_dt_over_tc": stable_m, "first_unstable_mechanical_dt_over_tc": bad_m,
                     "first_unstable_mechanical_class": bad_cls_m,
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
    all_fams = [f for f in ("stiff", "speed") if f in set(pred.family)]
    for (code, model), g in runs.groupby(["code", "model"], sort=False):
        fams = [f for f in all_fams if f in set(g.family)]
        singles = pred[~pred.family.isin(all_fams) & pred.instance.isin(set(g.instance))]
        if not fams and not len(singles):
            continue
        ncol = len(fams) + (1 if len(singles) else 0)
        widths = [1.0] * len(fams) + ([max(1.6, 0.16 * len(singles))] if len(singles) else [])
        fig, axes = plt.subplots(1, ncol, figsize=(max(12.0, 4.6 * sum(widths) + 1.0), 5.4), sharey=True,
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
                ax.plot(lf.value, lf.largest_stable_dt_over_tc, color="#d62728", lw=2.0, alpha=0.6)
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
    lines = ["| code:model | largest stable dt/t_c: min (case) / median / max "
             "| ledger criterion alone | mechanical criterion alone "
             "| predicted integrator limit (min, median) | first unstable classes |", "|---|---|---|---|---|---|"]

    def span(g, col):
        s = g[col].astype(float)
        if not s.notna().any():
            return "-"
        return f"{s.min():.3g} ({g.loc[s.idxmin(), 'instance']}) / {_fmt(s.median())} / {_fmt(s.max())}"

    for (code, model), g in limits.groupby(["code", "model"], sort=False):
        classes = ", ".join(f"{c} {n}" for c, n in g.first_unstable_class.value_counts().items())
        pi = g.predicted_integrator_dt_over_tc.astype(float)
        lines.append(f"| {code}:{model} | {span(g, 'largest_stable_dt_over_tc')} | "
                     f"{span(g, 'largest_stable_ledger_dt_over_tc')} | "
                     f"{span(g, 'largest_stable_mechanical_dt_over_tc')} | {_fmt(pi.min())}, {_fmt(pi.median())} | "
                     f"{classes or 'none unstable'} |")
    return "\n".join(lines)


def limits_table(stability_dir, code_models=None):
    """Markdown: per case instance, the predicted limits and the largest stable dt/t_c of each code:model
    (limits.csv has it per energy criterion too)."""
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


def summary_markdown(stability_dir):
    """The stability section's text: the per-model table, then the per-case limits."""
    return "\n".join([
        "Largest stable dt/t_c observed (stable: accurate or inaccurate; every smaller rung stable too), per "
        "code:model over the case instances, against the predicted integrator limit:", "",
        summary_table(stability_dir), "",
        "Per case: predicted limits (dt/t_c) and the largest stable dt/t_c of each code:model:", "",
        limits_table(stability_dir)])
