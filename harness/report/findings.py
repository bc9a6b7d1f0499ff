"""The key findings: sentences and tables written from the data of a report, never by hand.

  energy       per native model, the largest |residual|/E0 over every case and
               the case; "closes" below CLOSES_BELOW, otherwise whether it
               creates (final residual > 0) or loses (< 0) energy without a
               mechanism (model/MODEL.md §5, the energy ledger)
  replicas     per reference code and model, the largest relative difference
               from its native replica over every case (harness/analysis/diff.py)
  stability    per code and model, the smallest largest-stable dt/t_c over the
               instances of the stability study (runs/stability/limits.csv),
               against the predicted limit of that instance
  efficiency   per sweep and accuracy level, the code and model that reaches it
               at the least run time (runs/sweep/*/sweep.csv)
"""
import math
from pathlib import Path

import pandas as pd

from harness.core import models as registry

#: |residual|/E0 below which a model is said to close the energy balance: more than two orders below the
#: 2 % a stock model leaves on the 45 degree oblique impact (model/MODEL.md), far above round-off
CLOSES_BELOW = 1e-4
#: the accuracy levels of the efficiency finding (relative error against the fine reference)
ACCURACY_LEVELS = (1e-2, 1e-4, 1e-6)


def _g(x):
    return "n/a" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.2g}"


def _model(label):
    return registry.parse_run_name(label).model


# ----------------------------------------------------------------------------- energy

def energy_rows(digests):
    """Per native model with a ledger: (label, worst |residual|/E0, its case, cases, created, lost, largest
    created, largest lost, largest lost at separation)."""
    per = {}
    for d in digests:
        for label, r in d.runs.items():
            if label.startswith("native:") and math.isfinite(r.max_abs_residual):
                per.setdefault(label, []).append((r.max_abs_residual, r.final_residual, r.lost_at_separation,
                                                  d.case))
    rows = []
    for label, rs in per.items():
        worst = max(rs)
        created = [r for r in rs if r[1] > CLOSES_BELOW]
        lost = [r for r in rs if r[1] < -CLOSES_BELOW]
        sep = [abs(r[2]) for r in rs if math.isfinite(r[2])]
        rows.append({"label": label, "worst": worst[0], "case": worst[3], "n": len(rs),
                     "created": len(created), "lost": len(lost),
                     "max_created": max((r[1] for r in created), default=0.0),
                     "max_lost": max((-r[1] for r in lost), default=0.0),
                     "lost_at_separation": max(sep) if sep else float("nan")})
    return sorted(rows, key=lambda r: r["worst"])


def energy_headline(digests):
    rows = energy_rows(digests)
    if not rows:
        return "Energy: no run with an energy ledger."
    closes = [r for r in rows if r["worst"] < CLOSES_BELOW]
    others = [r for r in rows if r["worst"] >= CLOSES_BELOW]
    no_ft = {m.name for m in registry.models() if not m.tangential_force}
    names = ", ".join(f"`{_model(r['label'])}`" + (" (no tangential force)" if _model(r["label"]) in no_ft else "")
                      for r in closes)
    s = (f"**Energy:** {len(closes)} of {len(rows)} native models close the balance on every case "
         f"(largest |residual|/E0 at most {_g(max((r['worst'] for r in closes), default=float('nan')))}): {names}.")
    if others:
        w = others[-1]
        s += (f" The other {len(others)} leave {_g(others[0]['worst'])} to {_g(w['worst'])} of E0 unbooked; the "
              f"largest: `{_model(w['label'])}` on `{w['case']}`.")
    return s


def energy_table(digests):
    head = ["model", "largest |residual|/E0", "on case", "cases that create energy", "cases that lose energy",
            "largest created / E0", "largest lost / E0", "largest lost at separation / E0"]
    rows = [[f"`{r['label']}`", _g(r["worst"]), f"`{r['case']}`", f"{r['created']} of {r['n']}",
             f"{r['lost']} of {r['n']}", _g(r["max_created"]), _g(r["max_lost"]), _g(r["lost_at_separation"])]
            for r in energy_rows(digests)]
    return head, rows


# ----------------------------------------------------------------------------- replicas

def replica_rows(digests):
    per = {}
    for d in digests:
        for label, (err, key) in d.replica.items():
            if math.isfinite(err):
                per.setdefault(label, []).append((err, key, d.case))
    return [(label, max(v), len(v)) for label, v in sorted(per.items())]


def replica_headline(digests):
    rows = replica_rows(digests)
    if not rows:
        return "**Replicas:** no reference code was run."
    worst = max(rows, key=lambda r: r[1][0])
    codes = sorted({r[0].split(":")[0] for r in rows})
    return (f"**Replicas:** {len(rows)} reference code/model pairs ({', '.join(codes)}) agree with the native "
            f"replicas to at most {_g(worst[1][0])} (largest relative difference over every case and quantity: "
            f"`{worst[0]}`, {worst[1][1].replace('max_rel_', '')} on `{worst[1][2]}`).")


def replica_table(digests):
    return (["reference run", "largest relative difference from its native replica", "quantity", "on case",
             "cases"],
            [[f"`{label}`", _g(w[0]), w[1].replace("max_rel_", ""), f"`{w[2]}`", n]
             for label, w, n in replica_rows(digests)])


# ----------------------------------------------------------------------------- stability

def stability_rows(stability_dir):
    f = Path(stability_dir) / "limits.csv"
    if not f.exists():
        return []
    lim = pd.read_csv(f)
    rows = []
    for (code, model), g in lim.groupby(["code", "model"], sort=False):
        s = g.largest_stable_dt_over_tc.astype(float)
        if not s.notna().any():
            rows.append((f"{code}:{model}", float("nan"), "", float("nan"), len(g)))
            continue
        k = s.idxmin()
        rows.append((f"{code}:{model}", float(s.min()), str(g.loc[k, "instance"]),
                     float(g.loc[k, "largest_stable_dt_over_tc"]) / float(g.loc[k, "predicted_dt_over_tc"]), len(g)))
    return rows


def stability_headline(stability_dir):
    rows = [r for r in stability_rows(stability_dir) if math.isfinite(r[1])]
    if not rows:
        return "**Stability:** no stability study in this report (`build/bin/harness stability`)."
    lo, hi = min(rows, key=lambda r: r[1]), max(rows, key=lambda r: r[1])
    return (f"**Stability:** over {rows[0][4]} instances, the largest stable dt ranges from {_g(lo[1])} t_c "
            f"(`{lo[0]}`, on `{lo[2]}`) to {_g(hi[1])} t_c (`{hi[0]}`); see the [stability study](#stability).")


def stability_table(stability_dir):
    return (["code:model", "largest stable dt / t_c (smallest over the instances)", "on instance",
             "over the predicted limit there", "instances"],
            [[f"`{label}`", _g(s), f"`{inst}`" if inst else "-", _g(ratio), n]
             for label, s, inst, ratio, n in stability_rows(stability_dir)])


# ----------------------------------------------------------------------------- efficiency

def _cost(s):
    """The run time the work-precision diagrams plot: native wall_s, the reference codes' loop time."""
    if "loop_s" in s:
        return s.loop_s.where(s.code != "native", s.wall_s).astype(float)
    return s.wall_s.astype(float)


def efficiency_rows(sweep_root):
    """Per sweep and accuracy level: the cheapest (code:model, seconds) whose largest error of the observables
    against the fine reference is at most the level."""
    root = Path(sweep_root)
    out = []
    for f in sorted(root.glob("*/sweep.csv")) if root.exists() else []:
        s = pd.read_csv(f)
        err_cols = [c for c in s.columns if c.startswith("err_ref_") and c != "err_ref_energy_residual"]
        if not err_cols or "wall_s" not in s:
            continue
        s = s.assign(err=s[err_cols].max(axis=1, skipna=True), cost=_cost(s))
        for level in ACCURACY_LEVELS:
            ok = s[(s.err <= level) & s.cost.notna()]
            if len(ok):
                best = ok.groupby(["code", "model"]).cost.min().sort_values()
                out.append((f.parent.name, level, f"{best.index[0][0]}:{best.index[0][1]}", float(best.iloc[0])))
            else:
                out.append((f.parent.name, level, "", float("nan")))
    return out


def efficiency_headline(sweep_root):
    rows = efficiency_rows(sweep_root)
    if not rows:
        return "**Efficiency:** no work-precision sweep in this report (`build/bin/harness sweep CASE.yaml`)."
    by = {}
    for case, level, label, t in rows:
        by.setdefault(case, []).append(f"{_g(level)}: `{label}` ({_g(t)} s)" if label else f"{_g(level)}: none")
    return ("**Efficiency** (cheapest run reaching each relative error of the observables against the fine "
            "reference): " + " ".join(f"on `{c}`, " + "; ".join(v) + "." for c, v in by.items()))


def efficiency_table(sweep_root):
    return (["sweep", "accuracy (largest relative error)", "cheapest code:model", "run time [s]"],
            [[f"`{c}`", _g(level), f"`{label}`" if label else "none reaches it", _g(t)]
             for c, level, label, t in efficiency_rows(sweep_root)])
