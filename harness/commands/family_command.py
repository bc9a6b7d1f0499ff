"""`harness family FAMILY.yaml ... [--codes native,liggghts,lammps] [--models m1,m2] [--out DIR] [--check] [--keep-runs] [--jobs N]`

Runs a case family (a base case and a sweep of `--set` overrides: cases/README.md, "Families") with every
code and tangential model of the selection that the codes offer for the case's normal law (the model
registry, harness/core/models.py; default: every model with a tangential force, all three codes), and
writes into DIR/<family name>/ (default DIR: runs/families):

  table.csv        one row per point, code and model: the swept value, what the run measured
                   (harness/analysis/chung_ooi.py: velocities before and after, the paper's
                   normalisations) and, for a published test (`test:` in the family file), the theory
                   beside it (theory_* columns, harness/verification/chung_ooi_theory.py)
  oracles.csv      the theory checks of every row where the theory is exact (MODEL.md §8.5)
  departures.csv   the departure of every code:model from each digitised paper series of the family
  departures.md    the same as a table, with the digitisation error beside it
  curves/          tests 1 and 2: each run's force curve (time_us, overlap_um, normal_force_kN)
  family.json      the family, the pairs run and skipped, run times, failures

and DIR/summary.csv, DIR/summary.md over every family folder in DIR: per test, family, code and model, the
largest error against the theory (with the known deviations counted) and the largest and mean departure
from the paper's curves and from the experiment, over the y span. --jobs N runs N runs at a time (threads,
each run one process); the rows come in the same order for every N.

Prints one line per family (runs, failures, oracle checks passed, seconds). With --check the command exits
with 1 when a run fails or an oracle check fails (the ctest label `benchmark-published` runs it so).
"""
import argparse
import json
from concurrent.futures import ThreadPoolExecutor
import math
import time
from pathlib import Path

import numpy as np
import pandas as pd

from harness.analysis import chung_ooi, paper_departure
from harness.core import family as family_file
from harness.core import models as registry
from harness.core import paths, resolved_case
from harness.core.errors import HarnessError
from harness.execution import family_runs
from harness.verification import chung_ooi_theory

DEFAULT_OUT = "runs/families"


def register(sub):
    p = sub.add_parser("family", help="run a case family (a base case and a --set sweep) through codes and models",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("families", nargs="+", type=Path, help="family files (e.g. cases/chung_ooi/*.yaml)")
    p.add_argument("--codes", default="native,liggghts,lammps", help="comma-separated (default: all three)")
    p.add_argument("--models", default=None,
                   help="comma-separated tangential models (default: every model with a tangential force)")
    p.add_argument("--out", type=Path, help=f"output directory; each family writes DIR/<family> (default "
                                            f"{DEFAULT_OUT})")
    p.add_argument("--check", action="store_true", help="exit 1 when a run or an oracle check fails")
    p.add_argument("--keep-runs", action="store_true", help="keep every run directory under DIR/<family>/runs")
    p.add_argument("--jobs", type=int, default=1, help="runs at a time (default 1; each run is one process)")
    p.set_defaults(func=run)


def _split(text, valid, what):
    items = [s.strip() for s in text.split(",") if s.strip()]
    for s in items:
        if s not in valid:
            raise HarnessError(f"unknown {what} '{s}' (valid: {', '.join(valid)})")
    return items


def run(args):
    codes = _split(args.codes, registry.CODES, "code")
    models = _split(args.models, registry.names(), "model") if args.models else \
        [m.name for m in registry.models() if m.tangential_force]
    out_root = args.out or (paths.REPO / DEFAULT_OUT)
    failed = False
    for path in args.families:
        fam = family_file.load(path)
        ok = run_family(fam, codes, models, out_root / fam.name, keep=args.keep_runs, jobs=max(1, args.jobs))
        failed = failed or not ok
    write_summary(out_root)
    return 1 if (failed and args.check) else 0


def write_summary(root: Path):
    """DIR/summary.csv and summary.md over every family folder in DIR: per test, family, code and model, the
    largest error against the theory where it is exact (oracles.csv), the largest and mean departure from the
    paper's curves and (test 4) from the experiment (departures.csv, over the y span)."""
    rows = []
    for d in sorted(p for p in root.iterdir() if (p / "family.json").exists()):
        def read(name):
            f = d / name
            return pd.read_csv(f) if f.exists() and f.stat().st_size > 1 else pd.DataFrame()
        try:  # another process may be writing this family (ctest -j): skip what cannot be read
            meta = json.loads((d / "family.json").read_text())
            orc, dep = read("oracles.csv"), read("departures.csv")
        except Exception:  # noqa: BLE001 (a half-written file of a concurrent run)
            continue
        keys = set()
        for df in (orc, dep):
            if not df.empty:
                keys |= set(zip(df.code, df.model))
        for code, model in sorted(keys):
            row = {"test": meta.get("test"), "family": meta["family"], "code": code, "model": model}
            if not orc.empty:
                g = orc[(orc.code == code) & (orc.model == model)]
                if not g.empty:
                    w = g.loc[g.error.idxmax()]
                    row.update(theory_checks=len(g), theory_passed=int(g.passed.sum()),
                               theory_known=int((g.known_deviation.fillna("") != "").sum()), theory_max_error=w.error,
                               theory_error_kind=w.error_kind, theory_worst=f"{w.quantity} at {w.value:g}")
            if not dep.empty:
                for kind, col in (("paper", "paper"), ("experiment", "experiment"), ("FEM", "fem")):
                    g = dep[(dep.code == code) & (dep.model == model) & (dep.kind == kind)]
                    if g.empty:
                        continue
                    w = g.loc[g.max_over_span.idxmax()] if g.max_over_span.notna().any() else g.iloc[0]
                    row.update({f"{col}_max_over_span": w.max_over_span, f"{col}_mean_over_span": g.mean_over_span.mean(),
                                f"{col}_worst": f"{w.y} ({w.series})", f"{col}_max": w.max_departure})
            rows.append(row)
    if not rows:
        return
    df = pd.DataFrame(rows).sort_values(["test", "family", "code", "model"])
    _write_atomic(root / "summary.csv", df.to_csv(index=False, float_format="%.6g"))
    lines = ["# Chung & Ooi families: theory checks and departures", "",
             f"Departures are over the digitised series' y span; digitisation error {paper_departure.DIGITISATION_ERROR}.",
             "", "| test | family | code:model | theory passed | largest theory error | paper: max / mean (span) | "
             "experiment: max / mean (span) |", "|---|---|---|---|---|---|---|"]
    for _, r in df.iterrows():
        th = (f"{int(r['theory_passed'])}/{int(r['theory_checks'])}"
              + (f" ({int(r['theory_known'])} known dev.)" if r.get("theory_known") else "")
              if pd.notna(r.get("theory_checks")) else "-")
        te = (f"{r['theory_max_error']:.3g}{' rel.' if r.get('theory_error_kind') == 'relative' else ''} "
              f"({r['theory_worst']})" if pd.notna(r.get("theory_max_error")) else "-")
        pp = (f"{_pct(r['paper_max_over_span'])} / {_pct(r['paper_mean_over_span'])}"
              if pd.notna(r.get("paper_max_over_span")) else "-")
        ex = (f"{_pct(r['experiment_max_over_span'])} / {_pct(r['experiment_mean_over_span'])}"
              if pd.notna(r.get("experiment_max_over_span")) else "-")
        lines.append(f"| {r['test']} | {r['family']} | {r['code']}:{r['model']} | {th} | {te} | {pp} | {ex} |")
    _write_atomic(root / "summary.md", "\n".join(lines) + "\n")


def _write_atomic(path: Path, text: str):
    tmp = path.with_name(f".{path.name}.{__import__('os').getpid()}.partial")
    tmp.write_text(text)
    tmp.replace(path)


def _measure_and_curve(run):
    return chung_ooi.measure(run), chung_ooi.force_curve(run)


def run_family(fam, codes, models, out: Path, keep=False, progress=print, jobs=1):
    """Runs and writes one family (module doc); returns True when every run and oracle check passed."""
    t0 = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    work = out / "runs"
    case = resolved_case.resolve(fam.base, fam.points[0].overrides())
    pairs, notes = family_runs.pairs(codes, models, case.pair(0, 0))
    rows, failures, curves, seconds = [], [], {}, {}
    tasks = [(point, code, model) for point in fam.points for code, model in pairs]

    def one(task):
        point, code, model = task
        return family_runs.run_point(fam, point, code, model, work, keep=keep, reader=_measure_and_curve)

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(one, tasks))  # in task order: the table's rows do not depend on --jobs
    for (point, code, model), (got, s) in zip(tasks, results):
        seconds[f"{code}:{model}"] = seconds.get(f"{code}:{model}", 0.0) + s
        if isinstance(got, str):
            failures.append({"point": point.index, "value": point.value, "code": code, "model": model,
                             "error": got})
            continue
        measured, curve = got
        row = {"family": fam.name, "test": fam.test, "material": fam.material, "variable": fam.variable,
               "value": point.value, "point": point.index, "code": code, "model": model}
        row.update(measured)
        if fam.test is not None:
            row.update(chung_ooi_theory.theory_columns(fam, row))
        rows.append(row)
        if fam.test in (1, 2):
            curves[(code, model)] = curve
            (out / "curves").mkdir(exist_ok=True)
            pd.DataFrame(curve, columns=["time_us", "overlap_um", "normal_force_kN"]).to_csv(
                out / "curves" / f"{code}__{model}__p{point.index:02d}.csv", index=False, float_format="%.10g")
    table = pd.DataFrame(rows)
    table.to_csv(out / "table.csv", index=False, float_format="%.12g")
    checks = chung_ooi_theory.check_family(fam, table) if (fam.test is not None and not table.empty) else []
    pd.DataFrame(checks, columns=["family", "test", "point", "value", "code", "model", "quantity", "measured",
                                  "theory", "error", "error_kind", "tolerance", "passed", "known_deviation"]).to_csv(
        out / "oracles.csv", index=False, float_format="%.10g")
    deps = paper_departure.family_departures(fam, table, curves) if not table.empty else []
    dep = pd.DataFrame(deps)
    dep.to_csv(out / "departures.csv", index=False, float_format="%.6g")
    (out / "departures.md").write_text(departures_markdown(fam, dep))
    n_fail_checks = sum(1 for c in checks if not c["passed"] and not c["known_deviation"])
    n_known = sum(1 for c in checks if c["known_deviation"])
    meta = {"family": fam.name, "file": str(fam.path), "base": str(fam.base), "test": fam.test,
            "material": fam.material, "description": fam.description, "source": fam.source,
            "variable": fam.variable, "unit": fam.unit, "points": len(fam.points),
            "pairs": [f"{c}:{m}" for c, m in pairs], "skipped": notes, "failures": failures,
            "oracle_checks": len(checks), "oracle_failures": n_fail_checks, "known_deviations": n_known,
            "seconds_by_pair": seconds, "seconds": time.perf_counter() - t0}
    _write_atomic(out / "family.json", json.dumps(meta, indent=1) + "\n")
    progress(f"family {fam.name}: {len(rows)} runs ({len(failures)} failed), oracle checks "
             f"{len(checks) - n_fail_checks - n_known}/{len(checks)} passed, {n_known} known deviations, "
             f"{meta['seconds']:.1f} s")
    for n in notes:
        progress(f"  note: {n}")
    for f in failures[:5]:
        progress(f"  FAILED p{f['point']} {f['code']}:{f['model']}: {f['error'][:300]}")
    for c in [c for c in checks if not c["passed"] and not c["known_deviation"]][:10]:
        progress(f"  oracle FAILED p{c['point']} ({c['value']:g}) {c['code']}:{c['model']} {c['quantity']}: "
                 f"measured {c['measured']:.6g}, theory {c['theory']:.6g}, error {c['error']:.3g} > "
                 f"{c['tolerance']:.3g}")
    return not failures and n_fail_checks == 0


def departures_markdown(fam, dep):
    lines = [f"# {fam.name}: departure from the paper's digitised curves", "",
             f"Digitisation error: {paper_departure.DIGITISATION_ERROR}. A result, not a check.", ""]
    if dep.empty:
        lines.append("No digitised curve for this family.")
        return "\n".join(lines) + "\n"
    lines += ["| code:model | series | y | max | mean | points | max / span | mean / span |",
              "|---|---|---|---|---|---|---|---|"]
    for _, r in dep.iterrows():
        lines.append(f"| {r['code']}:{r['model']} | {r['series']} ({r['kind']}) | {r['y']} | "
                     f"{r['max_departure']:.4g} | {r['mean_departure']:.4g} | {int(r['points'])} | "
                     f"{_pct(r['max_over_span'])} | {_pct(r['mean_over_span'])} |")
    return "\n".join(lines) + "\n"


def _pct(x):
    return "n/a" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{100 * x:.2f} %"
