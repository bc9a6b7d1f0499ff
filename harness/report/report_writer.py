"""One report, two renderings: report.md and a self-contained index.html
(relative links to PNG files, inline CSS, no scripts: works offline).

The HTML page: a side bar with the table of contents (the level-2 sections,
wrapping), the body beside it; every id unique (a repeated heading gets -2,
-3, ...); wide tables scroll inside their own box; cases fold in <details>.
"""
import html
import re
from pathlib import Path

CSS = """*{box-sizing:border-box}
body{font-family:sans-serif;margin:0;color:#222;line-height:1.35}
nav.toc{position:fixed;top:0;left:0;width:230px;height:100vh;overflow-y:auto;padding:0.8em;background:#f5f5f5;
border-right:1px solid #ddd;font-size:13px}
nav.toc a{display:block;margin:0.15em 0;overflow-wrap:anywhere;color:#124}
nav.toc a.sub{margin-left:1em;font-size:12px}
main{margin-left:230px;padding:0 1.5em 3em 1.5em;max-width:1130px}
@media (max-width:900px){nav.toc{position:static;width:auto;height:auto}main{margin-left:0}}
.scroll{overflow-x:auto;max-width:100%}
table{border-collapse:collapse;margin:0.6em 0;font-size:12px}th,td{border:1px solid #bbb;padding:2px 6px;
text-align:left;vertical-align:top}th{background:#eee}
img{max-width:100%;height:auto;margin:0.4em 0;border:1px solid #ddd}
figure{margin:0.6em 0}figcaption{font-size:12px;color:#444;max-width:900px}
td.FAIL,td.ERROR{background:#f6c6c6}td.pass{background:#d8f0d8}
h2{border-bottom:2px solid #888;margin-top:1.6em}
details{border:1px solid #ccc;border-radius:4px;margin:0.5em 0;padding:0.2em 0.8em}
details>summary{cursor:pointer;font-weight:bold;padding:0.3em 0}
.provenance{font-size:12px;color:#333;background:#fafafa;border:1px solid #ddd;padding:0.4em 0.8em}
.findings li{margin:0.3em 0}
table.matrix td{text-align:center;min-width:3.6em}table.matrix th{font-size:11px}table.matrix td.rowhead{text-align:left;white-space:nowrap}
.legend{font-size:12px;color:#444}
"""


def _inline(md):
    """**bold**, `code` and [text](#anchor) to HTML, the rest escaped."""
    s = html.escape(md, quote=False)
    s = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", s)
    s = re.sub(r"\[([^\]]+)\]\((#[a-z0-9-]+)\)", r'<a href="\2">\1</a>', s)
    return re.sub(r"`(.+?)`", lambda m: "<code>" + m.group(1).replace("_", "_<wbr>") + "</code>", s)


def slug(text):
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-") or "section"


class Report:
    def __init__(self, title):
        self.title = title
        self.md = [f"# {title}", ""]
        self.html = []
        self.toc = []            # (anchor, text, level)
        self._ids = {"top"}

    def anchor(self, wanted):
        """A unique id from `wanted` (a repeated one gets -2, -3, ...)."""
        base = slug(wanted)
        a, k = base, 1
        while a in self._ids:
            k += 1
            a = f"{base}-{k}"
        self._ids.add(a)
        return a

    def heading(self, text, level, anchor=None, toc=None):
        """A heading; level-2 headings go into the table of contents (and level 3 when toc=True).
        Returns its id."""
        self.md += [f"{'#' * level} {text}", ""]
        a = self.anchor(anchor or text)
        if toc if toc is not None else level == 2:
            self.toc.append((a, text, level))
        self.html.append(f'<h{level} id="{a}">{html.escape(text)}</h{level}>')
        return a

    def open_details(self, summary, anchor, opened=False, in_toc=True):
        """A folding block (a case); its id is in the table of contents as a sub-entry. Returns the id."""
        a = self.anchor(anchor)
        if in_toc:
            self.toc.append((a, summary, 3))
        self.md += [f"### {summary}", ""]
        self.html.append(f'<details id="{a}"{" open" if opened else ""}><summary>{html.escape(summary)}</summary>')
        return a

    def close_details(self):
        self.html.append("</details>")

    def paragraph(self, text, cls=None):
        self.md += [text, ""]
        c = f' class="{cls}"' if cls else ""
        self.html.append(f"<p{c}>{_inline(text)}</p>")

    def bullets(self, items, cls=None):
        self.md += [f"- {t}" for t in items] + [""]
        c = f' class="{cls}"' if cls else ""
        self.html.append(f"<ul{c}>" + "".join(f"<li>{_inline(t)}</li>" for t in items) + "</ul>")

    def raw(self, html_text, md_text):
        """A block written by another module in both renderings (e.g. the coloured matrices)."""
        self.md += [md_text, ""]
        self.html.append(html_text)

    def markdown(self, text):
        """A block of markdown from another module: tables and paragraphs."""
        self.md += [text, ""]
        lines = [line for line in text.splitlines()]
        k = 0
        while k < len(lines):
            if lines[k].startswith("|"):
                block = []
                while k < len(lines) and lines[k].startswith("|"):
                    block.append(lines[k])
                    k += 1
                cells = [[c.strip() for c in row.strip("|").split("|")] for row in block]
                body = [r for r in cells[1:] if not all(set(c) <= set("-: ") for c in r)]
                self._html_table(cells[0], body)
            else:
                if lines[k].strip():
                    self.html.append(f"<p>{_inline(lines[k].lstrip('#').strip())}</p>")
                k += 1

    def table(self, header, rows):
        self.md.append("| " + " | ".join(header) + " |")
        self.md.append("|" + "---|" * len(header))
        for r in rows:
            self.md.append("| " + " | ".join(str(c).replace("|", "/") for c in r) + " |")
        self.md.append("")
        self._html_table(header, rows)

    def _html_table(self, header, rows):
        out = ['<div class="scroll"><table><tr>' + "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
               + "</tr>"]
        for r in rows:
            cells = []
            for c in r:
                c = str(c)
                cls = c.split(" ")[0] if c.split(" ")[0] in ("FAIL", "ERROR", "pass") else ""
                cells.append(f'<td class="{cls}">{_inline(c)}</td>' if cls else f"<td>{_inline(c)}</td>")
            out.append("<tr>" + "".join(cells) + "</tr>")
        self.html.append("\n".join(out) + "</table></div>")

    def image(self, rel_path, caption):
        rel = Path(rel_path).as_posix()
        self.md += [f"![{caption}]({rel})", ""]
        self.html.append(f'<figure><img src="{html.escape(rel)}" alt="{html.escape(caption)}" loading="lazy">'
                         f"<figcaption>{_inline(caption)}</figcaption></figure>")

    def write(self, out_dir):
        out_dir = Path(out_dir)
        (out_dir / "report.md").write_text("\n".join(self.md) + "\n")
        toc = ('<nav class="toc"><b>Contents</b>'
               + "".join(f'<a href="#{a}"{" class=sub" if level > 2 else ""}>{html.escape(t)}</a>'
                         for a, t, level in self.toc) + "</nav>")
        page = (f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
                f"<meta name='viewport' content='width=device-width, initial-scale=1'>"
                f"<title>{html.escape(self.title)}</title><style>{CSS}</style></head><body>{toc}<main>"
                f"<h1 id='top'>{html.escape(self.title)}</h1>"
                + "\n".join(self.html) + "</main></body></html>\n")
        (out_dir / "index.html").write_text(page)
