"""The report's eight Chung & Ooi (2011) sections, from the output folder of `harness family`.

    from harness.report.chung_ooi_section import sections_html
    html = sections_html(Path("runs/families"), figure_dir=Path("reports/latest/chung_ooi"),
                         figure_href="chung_ooi")

reads DIR/<family>/{table.csv, oracles.csv, departures.csv, family.json, curves/} of every family that
`harness family cases/chung_ooi/*.yaml --out DIR` wrote, draws one figure per test into `figure_dir`
(PNG, matplotlib Agg) and returns the HTML of eight <section id="chung-ooi-test-N"> blocks: the paper's
digitised curves (and the Kharaz 2001 experiment, test 4; FEM, test 5), every code and model of the
families, the theory curves of MODEL.md §8, axes in the paper's normalisations and units, the legend
outside the data; then the oracle results and the departures from the paper. A test without output gets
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
from harness.report.plots import style  # noqa: E402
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


def _legend(fig, axes):
    handles, labels = [], []
    for ax in np.atleast_1d(axes).flat:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    fig.legend(handles, labels, loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=7, frameon=False)


def _paper_points(ax, fam_list, x, y, seen):
    """The digitised series of the families' paper entries whose table columns are (x, y)."""
    k = 0
    for fam, *_ in fam_list:
        for c in fam.paper:
            if c.x != x or c.y != y:
                continue
            key = (c.file.name, c.series)
            if key in seen:
                continue
            seen.add(key)
            xp, yp = paper_departure.read_series(c)
            label = f"{c.series}" + (f" (graph {c.graph})" if c.graph else "")
            ax.plot(xp, yp, ls="none", marker=MARKERS[k % len(MARKERS)], ms=5, mfc="none",
                    color="black" if c.kind == "paper" else ("tab:red" if c.kind == "experiment" else "tab:brown"),
                    label=label, zorder=5)
            k += 1


def _runs(ax, fam, table, x, y, ls_by_family):
    for k, ((code, model), g) in enumerate(table.groupby(["code", "model"], sort=False)):
        g = g.sort_values(x)
        st = style(k, f"{code}:{model}")
        ax.plot(g[x], g[y], marker=".", ms=3, ls=st["ls"], lw=st["lw"], color=st["color"],
                label=f"{code}:{model}" + ls_by_family[1], alpha=ls_by_family[0])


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
    panels = [("overlap_um", "overlap δ (µm)" + (" (total approach)" if test == 1 else " (sphere displacement)")),
              ("time_us", "time from first contact (µs)")]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    seen = set()
    for fi, (fam, d, table, *_rest) in enumerate(fams):
        alpha, suffix = (1.0, f" [{fam.material}]")
        t, dl, f = _hertz_curves(fam)
        loading = slice(0, int(np.argmax(dl)) + 1)
        axes[0].plot(dl[loading], f[loading], color="grey", lw=3, alpha=0.5, label=f"Hertz theory [{fam.material}]")
        axes[1].plot(t, f, color="grey", lw=3, alpha=0.5)
        for k, cf in enumerate(sorted((d / "curves").glob("*.csv")) if (d / "curves").exists() else []):
            code, model = cf.stem.split("__")[:2]
            cur = pd.read_csv(cf)
            st = style(k, f"{code}:{model}")
            kw = dict(color=st["color"], ls=st["ls"], lw=st["lw"], label=f"{code}:{model}")
            axes[0].plot(cur.overlap_um, cur.normal_force_kN, **kw)
            axes[1].plot(cur.time_us, cur.normal_force_kN, **kw)
        for c in fam.paper:
            if c.x in ("overlap_um", "time_us"):
                xp, yp = paper_departure.read_series(c)
                ax = axes[0] if c.x == "overlap_um" else axes[1]
                ax.plot(xp, yp, "ko", mfc="none", ms=5, label=c.series, zorder=5)
            elif c.value:
                ref = pd.read_csv(c.file)
                ref = ref[ref["material"] == fam.material]
                if not ref.empty:
                    for ax in axes:
                        ax.axhline(float(ref[c.value].iloc[0]) * 1e-3, color="k", ls=":", lw=1,
                                   label=f"{c.series} [{fam.material}]")
    axes[0].set_xlabel(panels[0][1])
    axes[1].set_xlabel(panels[1][1])
    for ax in axes:
        ax.set_ylabel("normal contact force (kN)")
        ax.grid(alpha=0.3)
    _legend(fig, axes)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)


def _figure_panels(test, fams, path):
    panels = PANELS[test]
    ncols = len(panels)
    nrows = len(fams) if test in (6, 8) else 1
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.2 * ncols, 4.0 * nrows), squeeze=False)
    for row in range(nrows):
        group = [fams[row]] if nrows > 1 else fams
        for col, (x, y, xl, yl) in enumerate(panels):
            ax = axes[row][col]
            seen = set()
            for fi, (fam, d, table, *_rest) in enumerate(group):
                if table.empty:
                    continue
                suffix = f" [{fam.material}]" if len(group) > 1 else ""
                _runs(ax, fam, table, x, y, (1.0 if fi == 0 else 0.55, suffix))
                tx, ty = _theory_curve(fam, x, y)
                ax.plot(tx, ty, color="grey", lw=3, alpha=0.45, zorder=0,
                        label="theory (rigid body, MODEL.md §8.4)" + suffix if test in (4, 5, 6, 8)
                        else "theory (MODEL.md §8)" + suffix)
            _paper_points(ax, group, x, y, seen)
            ax.set_xlabel(xl)
            ax.set_ylabel(yl)
            ax.grid(alpha=0.3)
            if nrows > 1:
                ax.set_title(group[0][0].material, fontsize=9)
            if test in (6, 8) and col == 0:
                ax.set_xscale("log")  # x = 2.1 / tan(theta) spans 0.18-24 over 5-85 degrees
            if test in (6, 8) and col == 1:
                ax.set_xlim(0, 8)
                ax.set_ylim(-4, 12)
    _legend(fig, axes)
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
                 "every code and model of the families (lines), and the theory (black), under the paper's "
                 "normalisations.</figcaption></figure>")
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
