"""`harness report [CASE.yaml ...] [--out reports/latest] [--runs DIR] [--sweeps DIR] [--stability DIR]`

Runs every case with every code and model, checks its oracles and baseline,
and writes the comparison report: reports/latest/index.html and report.md,
with PNG figures beside them (the HTML works offline). A summary table first
(every case, every code and model: pass or fail against its oracles, the
energy each loses without a mechanism), then per case: trajectories overlaid,
the energy terms stacked, the residual over time, the tangential force against
the friction limit, and the diff tables. Work-precision and stability sections
are added from the sweep and stability outputs when they exist, a performance
section from runs/bench/bench.csv (`harness bench`) when it exists.
"""
import shutil
from pathlib import Path

from harness.analysis import stability, work_precision
from harness.bench import tables as bench_tables
from harness.core import models as registry
from harness.core import paths
from harness.execution.case_runs import print_progress
from harness.report import plots
from harness.report.report_writer import Report
from harness.report.tables import diff_rows, friction_limit_of, observable_rows, summary_rows
from harness.verification.case import run_case

DEFAULT_OUT = paths.REPO / "reports" / "latest"
DEFAULT_RUNS = paths.REPO / "runs" / "report"


def register(sub):
    p = sub.add_parser("report", help="run every case and write the comparison report", description=__doc__)
    p.add_argument("cases", nargs="*", type=Path, help="case files (default: every case in cases/)")
    p.add_argument("--out", type=Path, default=DEFAULT_OUT, help="report folder (default reports/latest)")
    p.add_argument("--runs", type=Path, default=DEFAULT_RUNS, help="where the runs are kept")
    p.add_argument("--sweeps", type=Path, default=paths.REPO / "runs" / "sweep",
                   help="harness sweep outputs to include (default runs/sweep)")
    p.add_argument("--stability", type=Path, default=paths.REPO / "runs" / "stability",
                   help="harness stability outputs to include (default runs/stability)")
    p.add_argument("--bench", type=Path, default=paths.REPO / "runs" / "bench",
                   help="harness bench output to include (default runs/bench)")
    p.set_defaults(func=run)


def featured(labels):
    """The runs the figures show: the native runs of the project's own models (no reference code offers
    them), every reference code's run, and the native replica of the first of these (the others agree
    with their codes to round-off); the energy stacks: the own models, that code run and its replica."""
    own = [f"native:{m.name}" for m in registry.models() if m.native_only]
    codes = [label for label in labels if not label.startswith("native:")]
    replica = [f"native:{codes[0].split(':', 1)[1]}"] if codes else []
    shown = [label for label in labels if label in own + codes + replica]
    stacks = [label for label in own + codes[:1] + replica if label in labels]
    return shown, stacks


def case_figures(result, fig_dir):
    runs = {k: v for k, v in result.runs.items() if not isinstance(v, str)}
    shown, stacks = featured(list(runs))
    mu = float(result.resolved["friction"])
    figs = [plots.trajectories([runs[label] for label in shown], fig_dir / "trajectories.png")]
    for label in stacks:
        figs.append(plots.energy_stack(runs[label], fig_dir / f"energy_{label.replace(':', '_')}.png"))
    figs.append(plots.residuals(list(runs.values()), fig_dir / "residual.png"))
    limits = {label: friction_limit_of(label, mu) for label in runs}
    figs.append(plots.friction_limit([runs[label] for label in shown], fig_dir / "friction_limit.png", limits))
    return figs


def run(args):
    cases = args.cases or sorted(paths.CASES.glob("*.yaml"))
    out = args.out
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    report = Report("demv verification report")
    summary, sections = [], []
    for n, case in enumerate(cases, 1):
        print_progress(f"[{n}/{len(cases)}] {case.name}")
        result = run_case(case, args.runs / case.stem, progress=print_progress)
        summary += summary_rows(result)
        fig_dir = out / case.stem
        fig_dir.mkdir(parents=True, exist_ok=True)
        sections.append((result, case_figures(result, fig_dir)))
    report.heading("Summary", 2)
    report.paragraph("Every case with every code and model. Verdict: against the case's oracles (analytical, "
                     "energy closure, cross-code; cases/*.yaml `oracles`). Energy without a mechanism: "
                     "max and final |residual| and lost_at_separation, over E0 (MODEL.md §5).")
    report.table(["case", "run", "verdict", "max abs residual / E0", "final residual / E0",
                  "lost at separation / E0", "failed checks"], summary)
    _extra_sections(report, args, out)
    for result, figs in sections:
        c = result.resolved["case"]
        report.heading(result.case.stem, 2)
        report.paragraph(str(c.get("description", "")))
        report.paragraph(f"dt = {result.resolved['dt']:.3g} s, {result.resolved['steps']} steps. Case verdict: "
                         f"**{'PASS' if result.passed else 'FAIL'}**.")
        if result.checks:
            report.table(["oracle", "run", "quantity", "value", "expected", "tolerance", "verdict"],
                         [[ch.oracle, ch.run, ch.quantity, f"{ch.value:.6g}", f"{ch.expected:.6g}",
                           f"{ch.tolerance:.3g}", ch.verdict + (f" ({ch.known_deviation})" if ch.known_deviation
                                                               else "")]
                          for ch in result.checks])
        for m in result.baseline_messages:
            report.paragraph("FAIL baseline: " + m)
        for f in figs:
            report.image(f.relative_to(out), f.stem.replace("_", " "))
        head, rows = observable_rows(result)
        report.heading("Post-collision observables", 3)
        report.table(head, rows)
        head, rows = diff_rows(result)
        report.heading("Differences between runs (relative, one comparator)", 3)
        report.table(head, rows)
    report.write(out)
    print(f"report: {out / 'index.html'} and {out / 'report.md'}")
    return 0


def _extra_sections(report, args, out):
    """Work-precision, stability and performance sections from their outputs, when present."""
    if args.sweeps.exists() and any(args.sweeps.iterdir()):
        report.heading("Work-precision", 2)
        for d in sorted(p for p in args.sweeps.iterdir() if p.is_dir()):
            report.heading(d.name, 3)
            report.markdown(work_precision.summary_markdown(d))
            for f in work_precision.make_figures(d):
                dest = out / "work_precision" / d.name / Path(f).name
                dest.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy(f, dest)
                report.image(dest.relative_to(out), Path(f).stem)
    if args.stability.exists() and any(args.stability.iterdir()):
        report.heading("Stability", 2)
        report.markdown(stability.summary_markdown(args.stability))
        for f in stability.make_maps(args.stability):
            dest = out / "stability" / Path(f).name
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(f, dest)
            report.image(dest.relative_to(out), Path(f).stem)
    bench = bench_tables.report_section(args.bench)
    if bench:
        report.heading("Performance", 2)
        report.markdown(bench)
