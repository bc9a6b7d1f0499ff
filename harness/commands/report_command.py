"""`harness report [CASE.yaml ...] [--out reports/latest] [--runs DIR] [--sweeps DIR] [--stability DIR] [--bench DIR]`

Runs every case with every code and model, checks its oracles and baseline,
and writes the comparison report: reports/latest/index.html and report.md,
with PNG figures beside them (the HTML works offline).

In order: what was run (date, commit, machine, the codes' versions); the key
findings, written from the data (harness/report/findings.py); the case x model
matrices (verdict, energy residual, replica agreement); every case, folded
(trajectories of every particle, the energy terms stacked, the residual on a
log axis, the tangential force against the friction limit, the oracles'
checks, the observables, the differences between runs, the parameter mapping of each reference run:
which formula turned the case into each number of the code's input, its mapping.md); then the studies:
work-precision (from --sweeps), stability (from --stability) and performance
(from --bench, `harness bench`). A study section whose outputs are missing
says which command produces them. How to read it: docs/reading-the-report.md.
"""
import os
import shutil
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from harness.analysis import stability, work_precision
from harness.bench import tables as bench_tables
from harness.core import models as registry
from harness.core import paths
from harness.execution.case_runs import print_progress
from harness.report import chung_ooi_section, findings, matrices, plots, provenance
from harness.report.digest import digest
from harness.report.report_writer import Report, slug
from harness.report.tables import diff_rows, friction_limit_of, observable_rows
from harness.verification.case import run_case
from reference import code_runner
from reference.mapping import MAPPING_FILE, notes_rows

DEFAULT_OUT = paths.REPO / "reports" / "latest"
DEFAULT_RUNS = paths.REPO / "runs" / "report"


def register(sub):
    p = sub.add_parser("report", help="run every case and write the comparison report", description=__doc__)
    p.add_argument("cases", nargs="*", type=Path, help="case files (default: every case in cases/)")
    p.add_argument("--out", type=Path, default=DEFAULT_OUT, help="report folder (default reports/latest)")
    p.add_argument("--runs", type=Path, default=DEFAULT_RUNS, help="where the runs are kept (default runs/report)")
    p.add_argument("--sweeps", type=Path, default=paths.REPO / "runs" / "sweep",
                   help="harness sweep outputs to include, one folder per case (default runs/sweep)")
    p.add_argument("--stability", type=Path, default=paths.REPO / "runs" / "stability",
                   help="harness stability output to include (default runs/stability)")
    p.add_argument("--bench", type=Path, default=paths.REPO / "runs" / "bench",
                   help="harness bench output to include (default runs/bench)")
    p.add_argument("--families", type=Path, default=paths.REPO / "runs" / "families",
                   help="harness family outputs of cases/chung_ooi/ to include (default runs/families)")
    p.add_argument("--timeout", type=float, default=code_runner.DEFAULT_TIMEOUT,
                   help=f"seconds one reference-code run may take before it is stopped and reported with the tail "
                        f"of its log (default {code_runner.DEFAULT_TIMEOUT:g}; 0: no limit)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                   help="cases run at a time, each in its own process (default: the number of cores); the "
                        "report is the same for every value")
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


CAPTIONS = {
    "trajectories": "Velocity and spin of each particle against time, every featured run overlaid (solid: the "
                    "native engine; dashed: a reference code, in the colour of its native replica). A replica "
                    "hides under its code's curve; the models part in the tangential components during contact.",
    "residual": "|residual| / E0 on a log axis: the energy a run creates or loses without a booked mechanism "
                "(model/MODEL.md §5, the energy ledger). About 1e-16 is round-off; a closing model stays orders "
                "below the stock models' percent-level jump at separation. Runs without a ledger are absent. A "
                "panel per group of runs: first the subject and the reference codes' stock models, then the rest.",
    "friction_limit": "|F_t| of the first contact against time; dotted, in the same colour: that model's "
                      "friction limit. Where the solid curve meets the dotted one, the contact slides. A panel per "
                      "group of runs, as in the residual figure.",
}


def _caption(name, label=""):
    if name.startswith("energy_"):
        return (f"Energy ledger of `{label}`, each term over E0, stacked: kinetic and rotational energy, the "
                "springs' potential energy, what damping and friction dissipated. The dashed total stays at 1 "
                "while the balance closes.")
    return CAPTIONS.get(name, name.replace("_", " "))


def case_figures(result, fig_dir):
    """[(path, caption)] of a case's figures."""
    runs = {k: v for k, v in result.runs.items() if not isinstance(v, str)}
    if not runs:
        return []
    shown, stacks = featured(list(runs))
    mu = float(result.resolved["friction"])
    figs = [(plots.trajectories([runs[label] for label in shown], fig_dir / "trajectories.png"),
             _caption("trajectories"))]
    for label in stacks:
        f = plots.energy_stack(runs[label], fig_dir / f"energy_{label.replace(':', '_')}.png")
        figs.append((f, _caption("energy_", label)))
    figs.append((plots.residuals(list(runs.values()), fig_dir / "residual.png"), _caption("residual")))
    limits = {label: friction_limit_of(label, mu) for label in runs}
    figs.append((plots.friction_limit([runs[label] for label in shown], fig_dir / "friction_limit.png", limits),
                 _caption("friction_limit")))
    return figs


def run(args):
    cases = args.cases or sorted(paths.CASES.glob("*.yaml"))
    code_runner.set_timeout(args.timeout)       # inherited by the worker processes
    out = args.out
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    jobs = max(1, min(args.jobs, len(cases)))
    tasks = [(n, len(cases), case, args.runs / case.stem, out / case.stem) for n, case in enumerate(cases, 1)]
    if jobs == 1:
        done = [_one_case(t) for t in tasks]
    else:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            done = list(pool.map(_one_case, tasks))      # in case order, whatever finishes first
    results, digests, figures = (list(x) for x in zip(*done))
    report = Report("demv verification report")
    report.paragraph(" ".join(provenance.lines(results)), cls="provenance")
    anchors = {d.case: f"case-{slug(d.case)}" for d in digests}
    _key_findings(report, args, digests)
    _matrices(report, digests, anchors)
    report.heading("Cases", 2, anchor="cases")
    report.paragraph(f"{len(results)} cases, each folded: open one for its figures and tables. The case files "
                     "and what each field means: `cases/README.md`; one line per case: `docs/cases.md`.")
    for result, dg, figs in zip(results, digests, figures):
        _case_section(report, result, dg, figs, anchors[dg.case], out)
    _studies(report, args, out)
    report.write(out)
    print(f"report: {out / 'index.html'} and {out / 'report.md'}")
    return 0


def _one_case(task):
    """Runs one case and draws its figures (in a worker process when --jobs > 1)."""
    n, total, case, runs_dir, fig_dir = task
    print_progress(f"[{n}/{total}] {case.name}")
    result = run_case(case, runs_dir, progress=print_progress)
    fig_dir.mkdir(parents=True, exist_ok=True)
    return result, digest(result), case_figures(result, fig_dir)


def _key_findings(report, args, digests):
    report.heading("Key findings", 2, anchor="key-findings")
    failing = [f"`{d.case}` {label}" for d in digests for label, r in d.runs.items() if r.verdict in ("FAIL", "ERROR")]
    verdicts = (f"**Verdicts:** {sum(len(d.runs) for d in digests)} runs on {len(digests)} cases; "
                + (f"{len(failing)} fail or did not run: " + ", ".join(failing[:12]) + (" ..." if len(failing) > 12
                                                                                          else "")
                   if failing else "none fails its oracles")
                + " (the [matrices](#matrices)).")
    report.bullets([findings.energy_headline(digests), findings.replica_headline(digests),
                    findings.stability_headline(args.stability), findings.efficiency_headline(args.sweeps),
                    verdicts], cls="findings")
    report.paragraph(f"Written from this report's data (harness/report/findings.py). A model closes the energy "
                     f"balance when its largest |residual|/E0 over every case stays below "
                     f"{findings.CLOSES_BELOW:g}; a final residual above that is energy created, below its "
                     "negative energy lost without a mechanism. How to read the report: "
                     "`docs/reading-the-report.md`.", cls="legend")
    for title, (head, rows) in (("Energy balance per native model", findings.energy_table(digests)),
                                ("Replica agreement per reference code and model", findings.replica_table(digests)),
                                ("Stability limits per code and model", findings.stability_table(args.stability)),
                                ("Most efficient run at each accuracy", findings.efficiency_table(args.sweeps))):
        if rows:
            report.paragraph(f"**{title}**")
            report.table(head, rows)


def _matrices(report, digests, anchors):
    report.heading("Matrices", 2, anchor="matrices")
    report.paragraph(matrices.LEGEND, cls="legend")
    for make in (matrices.verdicts, matrices.residuals, matrices.replica_agreement):
        h, md = make(digests, anchors)
        report.raw(h, md)


def _case_section(report, result, dg, figs, anchor, out):
    c = result.resolved["case"]
    verdict = "PASS" if result.passed else "FAIL"
    report.open_details(f"{result.case.stem} ({verdict})", anchor)
    report.paragraph(str(c.get("description", "")))
    report.paragraph(f"dt = {result.resolved['dt']:.3g} s, {result.resolved['steps']} steps. Case verdict: "
                     f"**{verdict}**.")
    for label, e in result.run_errors.items():
        report.paragraph(f"ERROR {label}: {e.splitlines()[0][:300] if e else 'failed'}")
    for f, caption in figs:
        report.image(Path(f).relative_to(out), caption)
    if dg.runs and any(not isinstance(r, str) for r in result.runs.values()):
        head, rows = observable_rows(result)
        report.heading("Post-collision observables", 4, anchor=f"{anchor}-observables")
        report.table(head, rows)
        head, rows = diff_rows(result, dg.diffs)
        report.heading("Differences between runs (relative, one comparator with a floor)", 4,
                       anchor=f"{anchor}-differences")
        report.table(head, rows)
    _mapping_notes(report, result, anchor)
    if result.checks:
        failed = sum(not ch.ok for ch in result.checks)
        known = sum(bool(ch.known_deviation) and ch.ok for ch in result.checks)
        report.open_details(f"{result.case.stem}: the {len(result.checks)} oracle checks ({failed} failed, "
                            f"{known} known deviations)", f"{anchor}-checks", in_toc=False)
        report.table(["oracle", "run", "quantity", "value", "expected", "tolerance", "verdict"],
                     [[ch.oracle, ch.run, ch.quantity, f"{ch.value:.6g}", f"{ch.expected:.6g}",
                       f"{ch.tolerance:.3g}", ch.verdict + (f" ({ch.known_deviation})" if ch.known_deviation
                                                           else "")]
                      for ch in result.checks])
        report.close_details()
    report.close_details()


def _mapping_notes(report, result, anchor):
    """The reference runs' mapping.md (reference/run_reference.py), folded: each number of the code's input,
    its value and the formula that made it from the case."""
    mapped = [(label, run.path / MAPPING_FILE) for label, run in result.runs.items()
              if not isinstance(run, str) and (run.path / MAPPING_FILE).exists()]
    if not mapped:
        return
    report.open_details(f"{result.case.stem}: how the case became each code's input ({len(mapped)} reference "
                        "runs)", f"{anchor}-mapping", in_toc=False)
    report.paragraph("The parameter mapping of each reference run (reference/liggghts_mapping.py, "
                     "reference/lammps_mapping.py, the exact-input solvers of reference/exact_inputs.py): every "
                     "number of the code's input with the formula that turned the case into it, as the run folder's "
                     f"`{MAPPING_FILE}` has it. The replay checks the result on every step (the normal force "
                     "against the native law: `replay_checks` in summary.json, "
                     "docs/why-does-a-reference-run-differ.md).", cls="legend")
    for label, path in mapped:
        report.paragraph(f"**{label}**")
        report.table(["quantity", "value", "formula"], notes_rows(path.read_text()))
    report.close_details()


def _studies(report, args, out):
    """Work-precision, stability and performance sections: always the first two (saying how to produce
    them when their outputs are missing), performance when runs/bench exists."""
    report.heading("Work-precision", 2, anchor="work-precision")
    sweeps = sorted(p for p in args.sweeps.iterdir() if p.is_dir() and (p / "sweep.csv").exists()) \
        if args.sweeps.exists() else []
    if not sweeps:
        report.paragraph("No sweep output in `" + str(args.sweeps) + "`: `build/bin/harness sweep CASE.yaml` "
                         "writes one (the main job runs a small one; `DEMV_FULL=1` the full ones).")
    for d in sweeps:
        report.heading(d.name, 3, anchor=f"work-precision-{d.name}", toc=True)
        report.markdown(work_precision.summary_markdown(d))
        for f in work_precision.make_figures(d):
            dest = out / "work_precision" / d.name / Path(f).name
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(f, dest)
            report.image(dest.relative_to(out), _study_caption(Path(f).stem, d.name))
    report.heading("Stability", 2, anchor="stability")
    if args.stability.exists() and (args.stability / "stability.csv").exists():
        report.markdown(stability.summary_markdown(args.stability))
        for f in stability.make_maps(args.stability):
            dest = out / "stability" / Path(f).name
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(f, dest)
            report.image(dest.relative_to(out), _study_caption(Path(f).stem))
    else:
        report.paragraph("No stability output in `" + str(args.stability) + "`: `build/bin/harness stability` "
                         "writes one (the main job runs a small one; `DEMV_FULL=1` the full study).")
    _chung_ooi(report, args, out)
    bench = bench_tables.report_section(args.bench)
    if bench:
        report.heading("Performance", 2, anchor="performance")
        report.markdown(bench)


def _chung_ooi(report, args, out):
    """The eight published benchmark tests (Chung & Ooi 2011; cases/chung_ooi/, model/MODEL.md §8), one
    sub-section each; a test without family output says which command makes it."""
    report.heading("Chung & Ooi benchmarks", 2, anchor="chung-ooi")
    report.paragraph("The eight benchmark tests of Chung and Ooi (2011, Granular Matter 13:643-656), each a family "
                     "of runs (`build/bin/harness family cases/chung_ooi/*.yaml`), against the theory where it is "
                     "exact, the paper's digitised curves and, for test 4, the experiment of Kharaz, Gorham and "
                     "Salman (2001). Data and their source: `cases/chung_ooi/data/SOURCE.md`.")
    html_text = chung_ooi_section.sections_html(args.families, figure_dir=out / "chung_ooi", figure_href="chung_ooi")
    md_text = chung_ooi_section.sections_markdown(args.families, figure_dir=out / "chung_ooi",
                                                  figure_href="chung_ooi")
    for test, title in chung_ooi_section.TITLES.items():
        a = report.anchor(f"chung-ooi-test-{test}")
        report.toc.append((a, title.split(":")[0], 3))
    report.raw(html_text, md_text)


def _study_caption(stem, case=""):
    if stem.startswith("wp_"):
        return (f"Work-precision on `{case}`, {stem[3:].replace('_', ' ')}: error against the fine reference "
                "(log) against run time (log), one curve per code and model over the time-step sweep; lower "
                "left is better, and a curve's slope is its order.")
    if stem.startswith("dt_"):
        return (f"Error against dt/t_c on `{case}`, {stem[3:].replace('_', ' ')} (log-log): the slope is the "
                "order of convergence; a plateau is the error floor of the model against its own fine run.")
    if stem.startswith("map_"):
        return (f"Stability map of `{stem[4:].replace('__', ':')}`: each run's class over dt/t_c (log) and the "
                "swept parameter; the lines are the predicted critical time steps.")
    return stem.replace("_", " ")
