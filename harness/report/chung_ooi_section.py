"""The report's eight Chung & Ooi (2011) sections, from the output folder of `harness family`.

    from harness.report.chung_ooi_section import sections_html
    html = sections_html(Path("runs/families"), figure_dir=Path("reports/latest/chung_ooi"),
                         figure_href="chung_ooi")

reads DIR/<family>/{table.csv, oracles.csv, departures.csv, family.json, curves/} of every family that
`harness family cases/chung_ooi/*.yaml --out DIR` wrote, draws one figure per test into `figure_dir`
(PNG, matplotlib Agg) and returns the HTML of eight <section id="chung-ooi-test-N"> blocks: the paper's
digitised curves (and the Kharaz 2001 experiment, test 4; FEM, test 5), every code and model of the
families, the theory curves of MODEL.md §8, axes in the paper's normalisations and units, the legend
outside the data; then the oracle results and the departures from the paper.

A figure has a row of the test's panels per family (material) and group of runs, with one legend a row of
at most plots.MAX_LEGEND_ENTRIES entries, the theory and the paper's series included: the first group holds
the runs a reader compares (plots.prominence, from the registry: the subject, its first model, and the models
a reference code offers as stock, with a keyword in one), the groups after it the rest, the same groups for
every family. A run's colour is its model's place in its group (plots.group_style). A test without output gets
a section saying so. `sections_markdown(...)` (same arguments) gives the same sections as markdown for
report.md (headings "## Test N: ...", the figure link, one table per test).

The main job (scripts/main.sh) writes the families into runs/families:

    ./build/bin/harness family cases/chung_ooi/*.yaml --codes native --jobs 2 --out runs/families
"""
import html
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from harness.analysis import paper_departure  # noqa: E402
from harness.core import family as family_file  # noqa: E402
from harness.core import paths  # noqa: E402
from harness.report.plots import MAX_LEGEND_ENTRIES, group_style, prominent, run_groups  # noqa: E402
from harness.verification import chung_ooi_theory as theory  # noqa: E402

DATA = paths.REPO / "cases" / "chung_ooi" / "data"
FAMILIES = paths.REPO / "cases" / "chung_ooi"
DPI = 100
MARKERS = ["o", "s", "^", "D", "v", "P", "X"]
TITLES = {
    1: "Test 1: elastic normal impact of two identical spheres",
    2: "Test 2: elastic normal impact of a sphere with a rigid plane",
    3: "Test 3: normal impact with different coefficients of restitution",
    4: "Test 4: oblique impact on a rigid plane at constant speed (with the Kharaz 2001 experiment)",
    5: "Test 5: oblique impact at constant normal speed, varying tangential speed",
    6: "Test 6: spinning sphere on a rigid plane",
    7: "Test 7: two identical spheres with equal and opposite spins",
    8: "Test 8: spinning sphere on a larger sphere",
}
#: (x column, y column, x label, y label) of each panel, per test
PANELS = {
    3: [("value", "restitution_measured", "input restitution coefficient e", "measured V'n / Vn")],
    4: [("incidence_deg", "et_centre", "incident angle θ (deg)", "tangential restitution V't / Vt (centre)"),
        ("incidence_deg", "omega_after_paper", "incident angle θ (deg)", "angular velocity after impact ω' (rad/s)"),
        ("incidence_deg", "rebound_angle_contact_deg", "incident angle θ (deg)",
         "rebound angle of the contact point (deg)")],
    5: [("vt_over_mu_vn", "vtc_after_over_mu_vn_after", "normalised incidence Vt / (μ Vn)",
         "normalised recoil V't,c / (μ V'n)"),
        ("vt_over_mu_vn", "r_omega_after_over_mu_vn", "normalised incidence Vt / (μ Vn)",
         "normalised angular velocity R ω' / (μ Vn)")],
    6: [("x_3p5_mu_1pe_vn_over_vt", "beta_contact", "3.5 μ (1 + e) Vn / Vt,c",
         "contact-point tangential restitution β = -V't,c / Vt,c"),
        ("tan_incidence_contact", "tan_recoil_contact", "tan of the incidence Vt,c / Vn",
         "tan of the recoil V't,c / V'n")],
    7: [("omega_initial", "vt_after", "initial angular velocity ω0 (rad/s)", "tangential velocity after impact (m/s)"),
        ("omega_initial", "omega_after_paper", "initial angular velocity ω0 (rad/s)",
         "angular velocity after impact ω' (rad/s)")],
}
PANELS[8] = PANELS[6]


def _families(root: Path):
    """{test: [(Family, out dir, table, oracles, departures, meta)]} of what `harness family` wrote."""
    out = {}
    for d in sorted(p for p in root.iterdir() if (p / "table.csv").exists()) if root.exists() else []:
        f = FAMILIES / f"{d.name}.yaml"
        if not f.exists():
            continue
        fam = family_file.load(f)
        if fam.test is None:
            continue
        read = lambda name: pd.read_csv(d / name) if (d / name).exists() and (d / name).stat().st_size > 1 \
            else pd.DataFrame()  # noqa: E731
        try:
            meta = __import__("json").loads((d / "family.json").read_text())
        except (OSError, ValueError):
            meta = {}
        out.setdefault(fam.test, []).append((fam, d, read("table.csv"), read("oracles.csv"), read("departures.csv"),
                                             meta))
    return out


def _legend(ax_row):
    """One legend for a row of panels, right of its last one (outside the data): every label once."""
    handles, labels = [], []
    for ax in ax_row:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    if handles:
        ax_row[-1].legend(handles, labels, loc="center left", bbox_to_anchor=(1.02, 0.5), fontsize=7,
                          frameon=False)


def _paper_label(c):
    return f"{c.series}" + (f" (graph {c.graph})" if c.graph else "")


def _paper_points(ax, fam, x, y):
    """The digitised series of the family's paper entries whose table columns are (x, y)."""
    for k, c in enumerate(c for c in fam.paper if c.x == x and c.y == y):
        xp, yp = paper_departure.read_series(c)
        ax.plot(xp, yp, ls="none", marker=MARKERS[k % len(MARKERS)], ms=5, mfc="none",
                color="black" if c.kind == "paper" else ("tab:red" if c.kind == "experiment" else "tab:brown"),
                label=_paper_label(c), zorder=5)


def _theory_label(test):
    return "theory (rigid body, MODEL.md §8.4)" if test in (4, 5, 6, 8) else "theory (MODEL.md §8)"


def _references(test, fam):
    """The legend entries a row of the family's panels has besides its runs: the theory, the paper's series."""
    if test in (1, 2):
        return {"Hertz theory"} | {c.series for c in fam.paper if c.x in ("overlap_um", "time_us") or c.value}
    xy = {(x, y) for x, y, *_ in PANELS[test]}
    return {_theory_label(test)} | {_paper_label(c) for c in fam.paper if (c.x, c.y) in xy}


def _rows(test, fams, labels_of):
    """The figure's rows, [(family entry, group, title)]: one per family and group of runs (plots.run_groups:
    the subject and the stock references first, at most MAX_LEGEND_ENTRIES legend entries a row with the
    references), the groups the same for every family, group by group."""
    references = max((len(_references(test, f[0])) for f in fams), default=1)
    groups = run_groups([label for f in fams for label in labels_of(f)], references)
    rows = []
    for k, group in enumerate(groups):
        if k == 0:
            later = any(prominent(label) for g in groups[1:] for label in g)
            what = ("the subject and the reference codes' stock models" + (" (the rest of them below)" if later else "")
                    + (", then the first of the others" if not all(prominent(label) for label in group) else ""))
        else:
            what = f"further models ({k + 1} of {len(groups)})"
        rows += [(f, group, f"{f[0].material}: {what}" if f[0].material else what) for f in fams]
    return rows


def _table_labels(f):
    table = f[2]
    return [] if table.empty else [f"{c}:{m}" for c, m in dict.fromkeys(zip(table.code, table.model))]


def _curve_files(f):
    d = f[1] / "curves"
    return sorted(d.glob("*.csv")) if d.exists() else []


def _curve_label(cf):
    code, model = cf.stem.split("__")[:2]
    return f"{code}:{model}"


def _runs(ax, table, x, y, group):
    if table.empty:
        return
    by_label = {f"{code}:{model}": g for (code, model), g in table.groupby(["code", "model"], sort=False)}
    for label in (label for label in group if label in by_label):
        g = by_label[label].sort_values(x)
        st = group_style(label, group)
        ax.plot(g[x], g[y], marker=".", ms=3, ls=st["ls"], lw=st["lw"], color=st["color"], label=label)


def _theory_curve(fam, x, y):
    """Dense rigid-body (tests 4-6, 8) or exact (3, 7) curve with the nominal e, in the panel's columns."""
    b1, b2, mu, e = theory.bodies(fam.base)
    xs, ys = [], []
    if fam.test == 3:
        return [0.0, 1.0], [0.0, 1.0]
    if fam.test == 7:
        w = np.linspace(0, 23, 50)
        return w, (np.zeros_like(w) if y == "vt_after" else w)
    if fam.test == 4:
        speed = 3.9
        for th in np.linspace(1, 89, 177):
            vn, vt = speed * math.cos(math.radians(th)), speed * math.sin(math.radians(th))
            a, _ = theory.rigid_impact(b1, b2, mu, e, vn, vt, vt, 0.0)
            xs.append(th)
            ys.append({"et_centre": a["vt"] / vt, "omega_after_paper": a["w1"],
                       "rebound_angle_contact_deg": math.degrees(math.atan2(a["vct"], a["vn"]))}[y])
    elif fam.test == 5:
        vn = 5.0
        for xv in np.linspace(0.02, 20, 400):
            vt = xv * mu * vn
            a, _ = theory.rigid_impact(b1, b2, mu, e, vn, vt, vt, 0.0)
            xs.append(xv)
            ys.append(a["vct"] / (mu * a["vn"]) if y == "vtc_after_over_mu_vn_after"
                      else b1.radius * a["w1"] / (mu * vn))
    else:  # 6, 8: spin only
        vn = 0.2
        for th in np.linspace(4.5, 89.5, 400):  # the families' range, 5-85 degrees
            vct = vn * math.tan(math.radians(th))
            a, _ = theory.rigid_impact(b1, b2, mu, e, vn, 0.0, vct, -vct / b1.radius)
            if x == "x_3p5_mu_1pe_vn_over_vt":
                xs.append(3.5 * mu * (1 + e) * vn / vct)
                ys.append(-a["vct"] / vct)
            else:
                xs.append(vct / vn)
                ys.append(a["vct"] / a["vn"])
    return xs, ys


def _hertz_curves(fam):
    b1, b2, _, _ = theory.bodies(fam.base)
    r, m, es = theory.effective(b1, b2)
    v = 20.0 if fam.test == 1 else 0.2
    t, d, f = theory.hertz_force_time(r, m, es, v)
    return np.array(t) * 1e6, np.array(d) * 1e6, np.array(f) * 1e-3


def _figure_hertz(test, fams, path):
    return _save(_draw_hertz(test, fams), path)


def _draw_hertz(test, fams):
    """Tests 1, 2: force against overlap and against time, a row per family and group of runs."""
    xlabels = ["overlap δ (µm)" + (" (total approach)" if test == 1 else " (sphere displacement)"),
               "time from first contact (µs)"]
    rows = _rows(test, fams, lambda f: [_curve_label(cf) for cf in _curve_files(f)])
    fig, axes = plt.subplots(len(rows), 2, figsize=(11, 4.2 * len(rows)), squeeze=False)
    for ax_row, ((fam, d, *_rest), group, title) in zip(axes, rows):
        t, dl, f = _hertz_curves(fam)
        loading = slice(0, int(np.argmax(dl)) + 1)
        ax_row[0].plot(dl[loading], f[loading], color="grey", lw=3, alpha=0.5, label="Hertz theory")
        ax_row[1].plot(t, f, color="grey", lw=3, alpha=0.5)
        files = {_curve_label(cf): cf for cf in _curve_files((fam, d))}
        for label in (label for label in group if label in files):
            cur = pd.read_csv(files[label])
            st = group_style(label, group)
            kw = dict(color=st["color"], ls=st["ls"], lw=st["lw"], label=label)
            ax_row[0].plot(cur.overlap_um, cur.normal_force_kN, **kw)
            ax_row[1].plot(cur.time_us, cur.normal_force_kN, **kw)
        for c in fam.paper:
            if c.x in ("overlap_um", "time_us"):
                xp, yp = paper_departure.read_series(c)
                ax = ax_row[0] if c.x == "overlap_um" else ax_row[1]
                ax.plot(xp, yp, "ko", mfc="none", ms=5, label=c.series, zorder=5)
            elif c.value:
                ref = pd.read_csv(c.file)
                ref = ref[ref["material"] == fam.material]
                if not ref.empty:
                    for ax in ax_row:
                        ax.axhline(float(ref[c.value].iloc[0]) * 1e-3, color="k", ls=":", lw=1, label=c.series)
        for ax, xl in zip(ax_row, xlabels):
            ax.set_xlabel(xl)
            ax.set_ylabel("normal contact force (kN)")
            ax.grid(alpha=0.3)
        ax_row[0].set_title(title, fontsize=9, loc="left")
        _legend(ax_row)
    return fig


def _figure_panels(test, fams, path):
    return _save(_draw_panels(test, fams), path)


def _draw_panels(test, fams):
    """Tests 3-8: the test's panels (PANELS) side by side, a row per family and group of runs."""
    panels = PANELS[test]
    ncols = len(panels)
    rows = _rows(test, fams, _table_labels)
    fig, axes = plt.subplots(len(rows), ncols, figsize=(5.2 * ncols, 4.0 * len(rows)), squeeze=False)
    for ax_row, ((fam, d, table, *_rest), group, title) in zip(axes, rows):
        for col, (x, y, xl, yl) in enumerate(panels):
            ax = ax_row[col]
            _runs(ax, table, x, y, group)
            tx, ty = _theory_curve(fam, x, y)
            ax.plot(tx, ty, color="grey", lw=3, alpha=0.45, zorder=0, label=_theory_label(test))
            _paper_points(ax, fam, x, y)
            ax.set_xlabel(xl)
            ax.set_ylabel(yl)
            ax.grid(alpha=0.3)
            if test in (6, 8) and col == 0:
                ax.set_xscale("log")  # x = 2.1 / tan(theta) spans 0.18-24 over 5-85 degrees
            if test in (6, 8) and col == 1:
                ax.set_xlim(0, 8)
                ax.set_ylim(-4, 12)
        ax_row[0].set_title(title, fontsize=9, loc="left")
        _legend(ax_row)
    return fig


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)


def _table_html(header, rows):
    h = "".join(f"<th>{html.escape(str(c))}</th>" for c in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>" for r in rows)
    return f'<div class="scroll"><table><tr>{h}</tr>{body}</table></div>'


def _g(x):
    try:
        return "n/a" if not math.isfinite(float(x)) else f"{float(x):.3g}"
    except (TypeError, ValueError):
        return str(x)


def _oracle_html(fams):
    rows = []
    for fam, d, table, oracles, deps, meta in fams:
        if oracles.empty:
            rows.append([fam.name, "-", "no check applies", "", "", ""])
            continue
        for (code, model), g in oracles.groupby(["code", "model"], sort=False):
            worst = g.loc[g.error.idxmax()]
            rows.append([fam.name, f"{code}:{model}", f"{int(g.passed.sum())}/{len(g)}",
                         _g(worst.error) + (" (rel.)" if worst.error_kind == "relative" else ""),
                         f"{worst.quantity} at {worst.value:g}", _g(worst.tolerance)])
    return _table_html(["family", "code:model", "passed", "largest error", "where", "tolerance"], rows)


def _departure_html(fams):
    rows = []
    for fam, d, table, oracles, deps, meta in fams:
        if deps.empty:
            continue
        for _, r in deps.iterrows():
            rows.append([fam.name, f"{r.code}:{r.model}", f"{r.series} ({r.kind})", r.y, _g(r.max_departure),
                         _g(r.mean_departure), int(r.points),
                         "n/a" if not math.isfinite(r.max_over_span) else f"{100 * r.max_over_span:.1f} %"])
    if not rows:
        return "<p>No digitised curve for this test (data/README.md).</p>"
    return _table_html(["family", "code:model", "series", "quantity", "largest departure", "mean", "points",
                        "largest / y span"], rows)


def section_html(test, fams, figure_dir: Path, figure_href: str):
    title = TITLES[test]
    parts = [f'<section id="chung-ooi-test-{test}">', f"<h3>{html.escape(title)}</h3>"]
    if not fams:
        parts.append("<p>No family output for this test: run <code>harness family cases/chung_ooi/test"
                     f"{test}_*.yaml</code>.</p></section>")
        return "\n".join(parts)
    figure_dir.mkdir(parents=True, exist_ok=True)
    png = figure_dir / f"chung_ooi_test{test}.png"
    if test in (1, 2):
        _figure_hertz(test, fams, png)
    else:
        _figure_panels(test, fams, png)
    desc = "; ".join(f"{f.name}: {html.escape(f.description)} ({len(m.get('pairs', []))} code:model pairs, "
                     f"{m.get('seconds', float('nan')):.0f} s)" for f, d, t, o, dp, m in fams)
    parts.append(f"<p>{desc}. Parameters: <code>cases/chung_ooi/data/parameters.csv</code>; theory: "
                 "model/MODEL.md §8.</p>")
    skipped = sorted({s for *_x, m in fams for s in m.get("skipped", [])})
    if skipped:
        parts.append("<p>" + html.escape("; ".join(skipped)) + "</p>")
    parts.append(f'<figure><img src="{figure_href}/{png.name}" alt="{html.escape(title)}"><figcaption>'
                 f"{html.escape(title)}: the paper's digitised curves and, for test 4, the experiment (markers), "
                 "every code and model of the families (lines), and the theory (grey), under the paper's "
                 "normalisations. A row per material and group of models: first the subject and the reference "
                 "codes' stock models, then the others, at most "
                 f"{MAX_LEGEND_ENTRIES} legend entries a row.</figcaption></figure>")
    parts.append("<h4>Theory checks (where the theory is exact)</h4>" + _oracle_html(fams))
    parts.append("<h4>Departure from the paper</h4><p>A result, not a check; the digitisation error is "
                 f"{paper_departure.DIGITISATION_ERROR}. Test 8's case A and B are not established "
                 "(data/README.md).</p>" + _departure_html(fams))
    parts.append("</section>")
    return "\n".join(parts)


def sections_html(families_dir: Path, figure_dir: Path = None, figure_href: str = "chung_ooi") -> str:
    """The HTML of the eight sections (ids chung-ooi-test-1 ... chung-ooi-test-8); figures go to figure_dir
    (default families_dir/figures) and are linked as figure_href/NAME.png."""
    families_dir = Path(families_dir)
    figure_dir = Path(figure_dir) if figure_dir else families_dir / "figures"
    by_test = _families(families_dir)
    return "\n".join(section_html(t, by_test.get(t, []), figure_dir, figure_href) for t in range(1, 9))


def sections_markdown(families_dir: Path, figure_dir: Path = None, figure_href: str = "chung_ooi") -> str:
    """The same eight sections as markdown (for report.md): heading, figure link, the theory checks and the
    departures per family and code:model. Draws the figures too (as sections_html does)."""
    families_dir = Path(families_dir)
    figure_dir = Path(figure_dir) if figure_dir else families_dir / "figures"
    by_test = _families(families_dir)
    out = []
    for test in range(1, 9):
        fams = by_test.get(test, [])
        out += [f"## {TITLES[test]}", ""]
        if not fams:
            out += [f"No family output for this test: run `harness family cases/chung_ooi/test{test}_*.yaml`.", ""]
            continue
        figure_dir.mkdir(parents=True, exist_ok=True)
        png = figure_dir / f"chung_ooi_test{test}.png"
        (_figure_hertz if test in (1, 2) else _figure_panels)(test, fams, png)
        out += [f"![{TITLES[test]}]({figure_href}/{png.name})", "",
                "| family | code:model | theory checks passed | largest theory error | largest departure from the "
                "paper (of the y span) |", "|---|---|---|---|---|"]
        for fam, d, table, oracles, deps, meta in fams:
            keys = list(dict.fromkeys(zip(table.code, table.model))) if not table.empty else []
            for code, model in keys:
                o = oracles[(oracles.code == code) & (oracles.model == model)] if not oracles.empty else oracles
                dp = deps[(deps.code == code) & (deps.model == model)] if not deps.empty else deps
                passed = f"{int(o.passed.sum())}/{len(o)}" if len(o) else "-"
                known = int((o.known_deviation.fillna("") != "").sum()) if len(o) and "known_deviation" in o else 0
                if known:
                    passed += f" ({known} known deviations)"
                worst = _g(o.error.max()) if len(o) else "-"
                dep = (f"{100 * dp.max_over_span.max():.1f} %" if len(dp) and dp.max_over_span.notna().any()
                       else "-")
                out.append(f"| {fam.name} | {code}:{model} | {passed} | {worst} | {dep} |")
        out += ["", f"Digitisation error of the paper's curves: {paper_departure.DIGITISATION_ERROR}.", ""]
    return "\n".join(out)
