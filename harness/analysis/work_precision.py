"""Work-precision: the error of a run against its cost, and the convergence order.

What is measured (harness sweep, harness/commands/sweep_command.py):

* observables of a run (`measure`): the post-collision velocities of every
  particle (`post_velocity`, a vector error judged against the largest final
  speed), their spin as the surface speed R w (`post_spin`, judged against the
  largest final R |w|), the normal and tangential restitution, the rebound
  angle, the maximum overlap and normal force, the contact duration
  (harness/analysis/observables.py), and the energy residual max|residual| / E0 of the
  ledger (`energy_residual`);
* error against the fine reference of the same model: the native run at
  dt = t_c/20000 (`err_ref_*`), every error through the one comparator
  (harness/analysis/comparator.py); the reference codes are judged against the native
  replica of their model (they agree to round-off, reference/README.md). The
  reference's own error is estimated from the native run at t_c/10000:
  |Q(t_c/10000) - Q(t_c/20000)| (the error of the t_c/20000 run for a
  first-order quantity, three times it for a second-order one);
* error against the analytical value where there is one (`err_ana_*`): Hertz
  impact (undamped: delta_max, F_max, t_c; a damped contact differs by a model
  error, so these errors plateau), the linear contact time (damped, exact),
  the restitution e of the `liggghts` damping (exact for hooke, the design
  value for hertz), and 0 for the energy residual;
* the convergence order per observable: least squares of log(err) on log(dt)
  (`fit_order`) over the points whose error lies above the floor (three times
  the reference's estimated error, and 1e-13 for round-off) and below 0.1 (the
  pre-asymptotic range is left out); the fit range is reported with it, and the
  slope between the two finest points above the floor (`local_slope_fine`),
  which shows a plateau as a slope near 0.
"""
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from harness.analysis import analytical
from harness.analysis.comparator import relative_error
from harness.analysis.observables import impact_observables
from harness.core import models as registry

#: (name, what it is) of every observable the sweep measures
OBSERVABLES = [
    ("post_velocity", "post-collision velocities (all particles)"),
    ("post_spin", "post-collision spin R w (all particles)"),
    ("normal_restitution", "normal restitution e_n"),
    ("tangential_restitution", "tangential restitution e_t"),
    ("rebound_angle_deg", "rebound angle"),
    ("max_overlap", "maximum overlap"),
    ("max_normal_force", "maximum normal force"),
    ("contact_duration", "contact duration"),
    ("energy_residual", "energy residual max|res|/E0"),
]
OBSERVABLE_NAMES = [n for n, _ in OBSERVABLES]
SCALARS = ["normal_restitution", "tangential_restitution", "rebound_angle_deg", "max_overlap", "max_normal_force",
           "contact_duration"]
#: errors below this are round-off: they do not enter a fit
ROUNDOFF_FLOOR = 1e-13
#: errors above this are pre-asymptotic: they do not enter a fit
FIT_MAX_ERROR = 0.1
#: the fit floor is this many times the reference's own estimated error (a first-order quantity has at
#: t_c/2000 ten times the error of the t_c/20000 reference: a factor 3 keeps that point, biased by ~10 %)
REFERENCE_FLOOR_FACTOR = 3.0
#: a slope between the two finest points below this (in magnitude) is a plateau
PLATEAU_SLOPE = 0.3


def measure(run):
    """The observables of a run: scalars by name, plus the final velocity and R w of every particle."""
    o = impact_observables(run)
    out = {k: o.get(k) for k in SCALARS}
    radii = {int(p["id"]): float(p["radius"]) for p in run.summary["case"]["particles"]}
    t = run.trajectory
    first = t[t.step == t.step.min()]
    last = t[t.step == t.step.max()]
    out["_v"] = {int(r.id): np.array([r.vx, r.vy, r.vz], float) for r in last.itertuples()}
    out["_s"] = {int(r.id): radii[int(r.id)] * np.array([r.wx, r.wy, r.wz], float) for r in last.itertuples()}
    v0 = [np.linalg.norm([r.vx, r.vy, r.vz]) for r in first.itertuples()]
    out["_speed0"] = float(max(v0)) if v0 else 0.0
    en = run.summary.get("energy") or {}
    if en.get("E0"):
        out["energy_residual"] = float(en["max_abs_residual"]) / abs(float(en["E0"]))
    else:
        out["energy_residual"] = None
    return out


def _vector_error(a, b, scale):
    ids = sorted(set(a) & set(b))
    if not ids or set(a) != set(b):
        return math.nan
    va = np.stack([a[i] for i in ids])
    vb = np.stack([b[i] for i in ids])
    return float(np.max(relative_error(va, vb, scale=scale)))


def errors_against_reference(obs, ref):
    """err of every observable of `obs` against the reference run's `ref` (both from `measure`)."""
    err = {}
    vscale = max([float(np.linalg.norm(v)) for v in ref["_v"].values()] + [1e-300])
    floor = 1e-12 * max(ref["_speed0"], vscale)
    err["post_velocity"] = _vector_error(obs["_v"], ref["_v"], max(vscale, floor))
    sscale = max([float(np.linalg.norm(s)) for s in ref["_s"].values()] + [0.0])
    err["post_spin"] = _vector_error(obs["_s"], ref["_s"], max(sscale, floor, 1e-300))
    for k in SCALARS:
        a, b = obs.get(k), ref.get(k)
        err[k] = math.nan if a is None or b is None else float(relative_error(a, b))
    a, b = obs.get("energy_residual"), ref.get("energy_residual")
    # both are already relative to E0: the difference itself
    err["energy_residual"] = math.nan if a is None or b is None else float(relative_error(a, b, scale=1.0))
    return err


def analytical_values(case, prediction):
    """Analytical values of the observables for the case's first contact, with their basis.
    case: harness.core.resolved_case.ResolvedCase; prediction: critical_dt.Prediction."""
    lead = next(c for c in prediction.contacts if c["contact"] == prediction.contact)
    vals, basis = {"energy_residual": 0.0}, {"energy_residual": "exact: 0"}
    p = case.pair(*lead["materials"])
    r_eff, m_eff, v = lead["r_eff"], lead["m_eff"], lead["impact_speed"]
    undamped = case.restitution >= 1.0 if p.damping == "liggghts" else p.damping_coefficient == 0.0
    if p.normal == "hertz":
        # the damped Hertz impact has no closed form: against the undamped overlap, force and duration a
        # damped case would show its damping as a plateau a reader takes for a model error
        if undamped:
            h = analytical.hertz_impact(r_eff, m_eff, p.youngs_eff, v)
            for k in ("max_overlap", "max_normal_force", "contact_duration"):
                vals[k] = h[k]
                basis[k] = "Hertz, undamped"
        if p.damping == "liggghts":
            vals["normal_restitution"] = case.restitution
            basis["normal_restitution"] = "e (design value of the liggghts damping)"
    elif p.damping == "liggghts":
        lin = analytical.linear_impact(p.kn, m_eff, p.beta, case.restitution)
        vals["contact_duration"] = lin["contact_duration"]
        basis["contact_duration"] = "linear spring-dashpot, exact"
        vals["normal_restitution"] = case.restitution
        basis["normal_restitution"] = "e (exact for the linear spring-dashpot)"
    return vals, basis


def errors_against_analytical(obs, values):
    err = {}
    for k in OBSERVABLE_NAMES:
        if k not in values or obs.get(k) is None:
            err[k] = math.nan
        elif k == "energy_residual":
            err[k] = float(relative_error(obs[k], 0.0, scale=1.0))
        else:
            err[k] = float(relative_error(obs[k], values[k]))
    return err


@dataclass
class Fit:
    order: float
    intercept: float   # log10 of the error at dt = 1 (in the fit's dt unit)
    n: int
    x_min: float       # fit range (in the unit of x given)
    x_max: float
    r2: float


def fit_order(x, err, floor=0.0, max_err=FIT_MAX_ERROR, min_points=3):
    """Least squares of log10(err) = order log10(x) + c over the points with floor < err <= max_err.
    Returns a Fit with order nan when fewer than min_points qualify."""
    x = np.asarray(x, float)
    e = np.asarray(err, float)
    ok = np.isfinite(x) & np.isfinite(e) & (x > 0) & (e > max(floor, 0.0)) & (e > 0) & (e <= max_err)
    n = int(ok.sum())
    if n < min_points:
        return Fit(math.nan, math.nan, n, math.nan, math.nan, math.nan)
    lx, le = np.log10(x[ok]), np.log10(e[ok])
    a = np.vstack([lx, np.ones_like(lx)]).T
    (order, c), *_ = np.linalg.lstsq(a, le, rcond=None)
    pred = a @ np.array([order, c])
    ss_res = float(np.sum((le - pred) ** 2))
    ss_tot = float(np.sum((le - le.mean()) ** 2))
    r2 = 1.0 - ss_res / ss_tot if ss_tot > 0 else 1.0
    return Fit(float(order), float(c), n, float(x[ok].min()), float(x[ok].max()), r2)


def local_slope(x, err):
    """Slope of log(err) on log(x) between the two smallest x with a finite, positive error."""
    x = np.asarray(x, float)
    e = np.asarray(err, float)
    ok = np.isfinite(e) & (e > 0) & np.isfinite(x) & (x > 0)
    if ok.sum() < 2:
        return math.nan
    idx = np.argsort(x[ok])[:2]
    xs, es = x[ok][idx], e[ok][idx]
    return float((math.log10(es[1]) - math.log10(es[0])) / (math.log10(xs[1]) - math.log10(xs[0])))


def _above(x, err, floor):
    x, e = np.asarray(x, float), np.asarray(err, float)
    keep = np.isfinite(e) & (e > floor)
    return x[keep], e[keep]


def orders(sweep, reference_uncertainty):
    """Rows of orders.csv from the sweep table. reference_uncertainty: {model: {observable: err}}."""
    rows = []
    for (code, model), g in sweep.groupby(["code", "model"], sort=False):
        g = g.sort_values("dt")
        for name in OBSERVABLE_NAMES:
            for against in ("reference", "analytical"):
                col = f"err_{'ref' if against == 'reference' else 'ana'}_{name}"
                if col not in g or not np.isfinite(g[col].values).any():
                    continue
                unc = (reference_uncertainty.get(model) or {}).get(name, math.nan) if against == "reference" else 0.0
                floor = max(ROUNDOFF_FLOOR, REFERENCE_FLOOR_FACTOR * unc if np.isfinite(unc) else 0.0)
                f = fit_order(g.dt_over_tc.values, g[col].values, floor=floor)
                rows.append({"code": code, "model": model, "observable": name, "against": against,
                             "order": f.order, "r2": f.r2, "n_points": f.n,
                             "fit_dt_over_tc_min": f.x_min, "fit_dt_over_tc_max": f.x_max,
                             "fit_floor": floor, "reference_uncertainty": unc,
                             "local_slope_fine": local_slope(*_above(g.dt_over_tc.values, g[col].values, floor)),
                             "error_finest": float(g[col].values[0]), "error_coarsest": float(g[col].values[-1]),
                             "intercept_log10": f.intercept})
    return pd.DataFrame(rows)


# ----------------------------------------------------------------------------- figures

CODE_STYLE = {"native": ("o", "-"), "liggghts": ("s", "--"), "lammps": ("^", ":")}
#: the colour of each model: the registry's first model (the subject, proposed) black and drawn thicker,
#: then this palette in registry order (matplotlib's tab10); a model the registry does not list: OTHER_COLOR
SUBJECT_COLOR = "#000000"
PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22")
OTHER_COLOR = "#17becf"


def model_color(model):
    """(colour, is the subject) of a model from its index in the registry (no table of names)."""
    k = registry.names().index(model) if model in registry.names() else None
    if k is None:
        return OTHER_COLOR, False
    return (SUBJECT_COLOR, True) if k == 0 else (PALETTE[(k - 1) % len(PALETTE)], False)


def _style(code, model):
    marker, ls = CODE_STYLE.get(code, ("x", "-."))
    color, subject = model_color(model)
    return dict(color=color, marker=marker, ls=ls,
                lw=2.0 if subject else 1.2, ms=5 if code == "native" else 6,
                mfc="none" if code != "native" else None)


def _load(sweep_dir):
    d = Path(sweep_dir)
    sweep = pd.read_csv(d / "sweep.csv")
    orders_df = pd.read_csv(d / "orders.csv") if (d / "orders.csv").exists() else pd.DataFrame()
    meta = json.loads((d / "meta.json").read_text()) if (d / "meta.json").exists() else {}
    return d, sweep, orders_df, meta


def _positive(v):
    v = np.asarray(v, float)
    return np.where(np.isfinite(v) & (v > 0), v, np.nan)


def _compute_time(g):
    """The reference codes' run time without start-up that the diagrams plot: the code's own loop time
    (loop_s) where the log gave it, else wall_s - wall_s_zero_step. The zero-step difference is kept in
    sweep.csv; for a two-particle collision it is below the noise of the ~0.4 s start-up (measured:
    loop time 1.5 ms for 4682 LAMMPS steps, zero-step differences between -3 and +7 ms)."""
    if "loop_s" in g and np.isfinite(g.loop_s.values.astype(float)).all():
        return g.loop_s
    return g.wall_s_no_startup


def make_figures(sweep_dir, observables=None):
    """Work-precision diagrams (error against run time, log-log; left without the start-up, right with it)
    and error against dt/t_c with the fitted slope, one PNG each per observable (default: all of
    OBSERVABLE_NAMES). Returns the PNG paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d, sweep, orders_df, meta = _load(sweep_dir)
    case = meta.get("case", d.name)
    paths = []
    labels = dict(OBSERVABLES)
    pairs = list(dict.fromkeys(zip(sweep.code, sweep.model)))
    for name in observables or OBSERVABLE_NAMES:
        col = f"err_ref_{name}"
        if col not in sweep or not np.isfinite(_positive(sweep[col])).any():
            continue
        # ---- work-precision (the energy residual: its own value, the error against the exact 0)
        wcol = "err_ana_energy_residual" if name == "energy_residual" and "err_ana_energy_residual" in sweep else col
        fig, axes = plt.subplots(1, 2, figsize=(13.0, 5.0), sharey=True)
        for code, model in pairs:
            g = sweep[(sweep.code == code) & (sweep.model == model)].sort_values("dt")
            st = _style(code, model)
            t_compute = g.wall_s if code == "native" else _compute_time(g)
            t_total = g.wall_s_process if code == "native" else g.wall_s
            for ax, tt in zip(axes, (t_compute, t_total)):
                ax.plot(_positive(tt), _positive(g[wcol]), label=f"{code}:{model}", **st)
        axes[0].set_xlabel("run time without start-up [s]\n(native: engine wall_seconds; "
                           "LIGGGHTS/LAMMPS: the code's loop time)")
        axes[1].set_xlabel("run time with start-up [s]\n(process wall time, min of the repeats)")
        axes[0].set_ylabel("max |residual| / E0" if wcol != col else "error vs native t_c/20000 run of the same model")
        for ax in axes:
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.grid(True, which="major", alpha=0.3)
        fig.suptitle(f"{case}: work-precision, {labels[name]}", fontsize=11)
        handles, labs = axes[0].get_legend_handles_labels()
        fig.legend(handles, labs, loc="center right", fontsize=8, frameon=False)
        fig.tight_layout(rect=(0, 0, 0.80, 0.95))
        p = d / f"wp_{name}.png"
        fig.savefig(p, dpi=100)
        plt.close(fig)
        paths.append(p)
        # ---- error against dt with the fitted slope
        has_ana = f"err_ana_{name}" in sweep and np.isfinite(_positive(sweep[f"err_ana_{name}"])).any()
        nrows = 2 if has_ana else 1
        fig, axes = plt.subplots(nrows, 1, figsize=(11.5, 4.4 * nrows + 0.6), squeeze=False)
        for ax, against, pre in zip(axes[:, 0], ("reference", "analytical"), ("err_ref_", "err_ana_")):
            c = pre + name
            for code, model in pairs:
                g = sweep[(sweep.code == code) & (sweep.model == model)].sort_values("dt")
                st = _style(code, model)
                lab = f"{code}:{model}"
                if len(orders_df):
                    o = orders_df[(orders_df.code == code) & (orders_df.model == model) &
                                  (orders_df.observable == name) & (orders_df.against == against)]
                    if len(o) and np.isfinite(o.order.iloc[0]):
                        r = o.iloc[0]
                        if against == "analytical" and not abs(r.local_slope_fine) >= PLATEAU_SLOPE:
                            lab += f"  plateau {r.error_finest:.2g}"
                        else:
                            lab += f"  p={r.order:.2f}"
                            xs = np.array([r.fit_dt_over_tc_min, r.fit_dt_over_tc_max])
                            ax.plot(xs, 10 ** (r.intercept_log10 + r.order * np.log10(xs)), color=st["color"],
                                    lw=3.0, alpha=0.35, solid_capstyle="butt")
                ax.plot(g.dt_over_tc, _positive(g[c]), label=lab, **st)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("dt / t_c")
            ax.grid(True, which="major", alpha=0.3)
            ax.set_title(f"against {'the native t_c/20000 run' if against == 'reference' else 'the analytical value'}"
                         + (f" ({meta.get('analytical_basis', {}).get(name, '')})" if against == "analytical" else ""),
                         fontsize=9)
            if against == "reference":
                ax.set_ylabel("error")
            ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
        fig.suptitle(f"{case}: {labels[name]} error against dt (shaded: least-squares fit, p = order)", fontsize=11)
        fig.tight_layout(rect=(0, 0, 1, 0.96))
        p = d / f"dt_{name}.png"
        fig.savefig(p, dpi=100)
        plt.close(fig)
        paths.append(p)
    return [str(p) for p in paths]


def orders_table(sweep_dir, against="reference"):
    """Markdown: fitted order per code:model (rows) and observable (columns); '-' when no fit; a plateau
    (slope between the two finest points below PLATEAU_SLOPE) is marked with the finest error."""
    d, sweep, o, meta = _load(sweep_dir)
    if not len(o):
        return ""
    o = o[o.against == against]
    names = [n for n in OBSERVABLE_NAMES if n in set(o.observable)]
    head = "| code:model | " + " | ".join(names) + " |"
    sep = "|---|" + "---|" * len(names)
    lines = [head, sep]
    for (code, model), g in o.groupby(["code", "model"], sort=False):
        cells = []
        for n in names:
            r = g[g.observable == n]
            if not len(r) or not np.isfinite(r.order.iloc[0]):
                cells.append("-")
            elif not abs(r.local_slope_fine.iloc[0]) >= PLATEAU_SLOPE:
                plateau = f"plateau {r.error_finest.iloc[0]:.1e}"
                cells.append(plateau if against == "analytical" else f"{r.order.iloc[0]:.2f} ({plateau})")
            else:
                cells.append(f"{r.order.iloc[0]:.2f}")
        lines.append(f"| {code}:{model} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def cost_table(sweep_dir):
    """Markdown: per code:model, the run time without and with start-up at the coarsest and the finest dt,
    the CPU time, and for the reference codes the zero-step run and the difference to it."""
    d, sweep, o, meta = _load(sweep_dir)
    lines = ["| code:model | steps (coarsest / finest) | s without start-up, coarsest / finest | s total, coarsest / "
             "finest | cpu s, finest | zero-step run s | total - zero-step s, finest |",
             "|---|---|---|---|---|---|---|"]
    for (code, model), g in sweep.groupby(["code", "model"], sort=False):
        g = g.sort_values("dt")
        fine, coarse = g.iloc[0], g.iloc[-1]
        comp = g.wall_s if code == "native" else _compute_time(g)
        tot = g.wall_s_process if code == "native" else g.wall_s
        zero = "-" if code == "native" else f"{fine.wall_s_zero_step:.3g}"
        diff = "-" if code == "native" else f"{fine.wall_s_no_startup:.2g}"
        lines.append(f"| {code}:{model} | {int(coarse.steps)} / {int(fine.steps)} | {comp.iloc[-1]:.3g} / "
                     f"{comp.iloc[0]:.3g} | {tot.iloc[-1]:.3g} / {tot.iloc[0]:.3g} | {fine.cpu_s:.3g} | {zero} | "
                     f"{diff} |")
    lines += ["", "Without start-up: native, the engine's wall_seconds (no output but the first and last step, "
                  "ledger compiled out); LIGGGHTS/LAMMPS, the code's own loop time (their inputs without dumps). "
                  "Total: the process wall time. All: the minimum of the repeats."]
    return "\n".join(lines)


def summary_table(sweep_dir):
    """The markdown the report shows: orders against the fine reference, then the run times."""
    d, sweep, o, meta = _load(sweep_dir)
    parts = [f"Convergence orders, `{meta.get('case', d.name)}` (least squares on log-log against the native "
             f"t_c/20000 run of the same model; t_c = {meta.get('t_c', float('nan')):.4g} s):", "",
             orders_table(sweep_dir), "", "Run time:", "", cost_table(sweep_dir)]
    return "\n".join(parts)


def summary_markdown(sweep_dir):
    """The work-precision section's text for one sweep: orders against the fine reference and against the
    analytical values, the run times, and what was measured how."""
    d, sweep, o, meta = _load(sweep_dir)
    parts = [summary_table(sweep_dir)]
    ana = orders_table(sweep_dir, against="analytical")
    if ana:
        parts += ["", "Orders against the analytical values (a plateau, order near 0, is the model's distance "
                      "from the analytical solution: " +
                  "; ".join(f"{k}: {v}" for k, v in (meta.get("analytical_basis") or {}).items()) + "):", "", ana]
    if meta.get("cost"):
        parts += ["", f"Cost: {meta['cost']}."]
    for n in meta.get("notes") or []:
        parts.append(f"- {n}")
    return "\n".join(parts)
