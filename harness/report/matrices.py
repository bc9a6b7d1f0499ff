"""Case x model matrices a reader scans: the verdict, the energy residual on a
log scale, the replica agreement on a log scale. Each is an HTML table with
coloured cells (every cell a link to its case section) and the same table in
markdown. Colours: matplotlib's RdYlGn_r, log10 of the value between LOG_RANGE."""
import html
import math

import matplotlib

matplotlib.use("Agg")
from matplotlib import colormaps, colors  # noqa: E402

VERDICT_COLOURS = {"pass": "#cfeccf", "known": "#fbe7b5", "FAIL": "#f3b3b3", "ERROR": "#e08080",
                   "baseline only": "#e4e4f4"}
#: log10 range of the colour scales: from round-off (1e-16) to the whole of E0 or the quantity (1)
LOG_RANGE = (-16.0, 0.0)
_CMAP = colormaps["RdYlGn_r"]


def _log_colour(x):
    if x is None or not math.isfinite(x):
        return "#ffffff"
    v = math.log10(max(abs(x), 10 ** LOG_RANGE[0]))
    f = (min(max(v, LOG_RANGE[0]), LOG_RANGE[1]) - LOG_RANGE[0]) / (LOG_RANGE[1] - LOG_RANGE[0])
    r, g, b, _ = _CMAP(0.1 + 0.8 * f)
    return colors.to_hex((0.55 + 0.45 * r, 0.55 + 0.45 * g, 0.55 + 0.45 * b))


def _breakable(name):
    """A run label that may wrap after ':' and '_' (the headers of 16 columns fit the page)."""
    return html.escape(name).replace(":", ":<wbr>").replace("_", "_<wbr>")


def _matrix(title, rows, columns, cell, anchors):
    """rows: case names; columns: labels; cell(case, label) -> (text, colour) or None."""
    head = "".join(f"<th>{_breakable(c)}</th>" for c in columns)
    body, md = [], ["| case | " + " | ".join(columns) + " |", "|" + "---|" * (len(columns) + 1)]
    for case in rows:
        tds, mds = [], []
        for label in columns:
            v = cell(case, label)
            if v is None:
                tds.append("<td>-</td>")
                mds.append("-")
            else:
                text, colour = v
                tds.append(f'<td style="background:{colour}"><a href="#{anchors[case]}">{html.escape(text)}</a></td>')
                mds.append(text)
        body.append(f'<tr><td class="rowhead"><a href="#{anchors[case]}">{_breakable(case)}</a></td>'
                    + "".join(tds) + "</tr>")
        md.append(f"| {case} | " + " | ".join(mds) + " |")
    h = (f'<p><b>{html.escape(title)}</b></p><div class="scroll"><table class="matrix"><tr><th>case</th>{head}</tr>'
         + "".join(body) + "</table></div>")
    return h, f"**{title}**\n\n" + "\n".join(md)


def _columns(digests, pick):
    seen = []
    for d in digests:
        for label in pick(d):
            if label not in seen:
                seen.append(label)
    native = [c for c in seen if c.startswith("native:")]
    return native + sorted(c for c in seen if not c.startswith("native:"))


def verdicts(digests, anchors):
    cols = _columns(digests, lambda d: d.runs)
    by = {d.case: d for d in digests}

    def cell(case, label):
        r = by[case].runs.get(label)
        return None if r is None else (r.verdict, VERDICT_COLOURS.get(r.verdict, "#ffffff"))
    return _matrix("Verdict against the case's oracles", list(by), cols, cell, anchors)


def residuals(digests, anchors):
    cols = _columns(digests, lambda d: [k for k, r in d.runs.items() if math.isfinite(r.max_abs_residual)])
    by = {d.case: d for d in digests}

    def cell(case, label):
        r = by[case].runs.get(label)
        if r is None or not math.isfinite(r.max_abs_residual):
            return None
        return f"{r.max_abs_residual:.1e}", _log_colour(r.max_abs_residual)
    return _matrix("Largest |energy residual| / E0 during the run (log colour scale)", list(by), cols, cell, anchors)


def replica_agreement(digests, anchors):
    cols = _columns(digests, lambda d: d.replica)
    by = {d.case: d for d in digests}

    def cell(case, label):
        v = by[case].replica.get(label)
        if v is None or not math.isfinite(v[0]):
            return None
        return f"{v[0]:.1e}", _log_colour(v[0])
    return _matrix("Reference code against its native replica: largest relative difference (log colour scale)",
                   list(by), cols, cell, anchors)


LEGEND = ("Verdicts: **pass** every oracle of the case that applies to the run holds; **known** an oracle fails "
          "as the case declares (a documented deviation); **FAIL** an oracle fails, or a declared deviation no "
          "longer deviates; **baseline only** the case has no oracle for this run, so the run is checked only "
          "against its stored baseline (`cases/baselines/`); **ERROR** the run did not complete. "
          "Log colour scales: green at round-off (1e-16), red at 1 (the whole of E0, or of the quantity). "
          "Every cell links to its case.")
