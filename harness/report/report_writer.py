"""One report, two renderings: report.md and a self-contained index.html
(relative links to PNG files, inline CSS, no scripts: works offline)."""
import html
import re
from pathlib import Path

CSS = """body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:0.6em 0;font-size:12px}th,td{border:1px solid #bbb;padding:2px 6px;
text-align:left}th{background:#eee}img{max-width:100%;margin:0.4em 0;border:1px solid #ddd}
td.FAIL,td.ERROR{background:#f6c6c6}td.pass{background:#d8f0d8}h2{border-bottom:2px solid #888;margin-top:2em}
.toc a{margin-right:1em}"""


def _inline(md):
    """**bold** and `code` to HTML, the rest escaped."""
    s = html.escape(md, quote=False)
    s = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", s)
    return re.sub(r"`(.+?)`", r"<code>\1</code>", s)


class Report:
    def __init__(self, title):
        self.title = title
        self.md = [f"# {title}", ""]
        self.html = []
        self.toc = []

    def heading(self, text, level):
        self.md += [f"{'#' * level} {text}", ""]
        anchor = re.sub(r"[^a-z0-9]+", "-", text.lower())
        if level == 2:
            self.toc.append((anchor, text))
        self.html.append(f'<h{level} id="{anchor}">{html.escape(text)}</h{level}>')

    def paragraph(self, text):
        self.md += [text, ""]
        self.html.append(f"<p>{_inline(text)}</p>")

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
                    self.html.append(f"<p>{_inline(lines[k])}</p>")
                k += 1

    def table(self, header, rows):
        self.md.append("| " + " | ".join(header) + " |")
        self.md.append("|" + "---|" * len(header))
        for r in rows:
            self.md.append("| " + " | ".join(str(c).replace("|", "/") for c in r) + " |")
        self.md.append("")
        self._html_table(header, rows)

    def _html_table(self, header, rows):
        out = ["<table><tr>" + "".join(f"<th>{html.escape(str(h))}</th>" for h in header) + "</tr>"]
        for r in rows:
            cells = []
            for c in r:
                c = str(c)
                cls = c.split(" ")[0] if c.split(" ")[0] in ("FAIL", "ERROR", "pass") else ""
                cells.append(f'<td class="{cls}">{_inline(c)}</td>' if cls else f"<td>{_inline(c)}</td>")
            out.append("<tr>" + "".join(cells) + "</tr>")
        self.html.append("\n".join(out) + "</table>")

    def image(self, rel_path, caption):
        rel = Path(rel_path).as_posix()
        self.md += [f"![{caption}]({rel})", ""]
        self.html.append(f'<figure><img src="{html.escape(rel)}" alt="{html.escape(caption)}">'
                         f"<figcaption>{html.escape(caption)}</figcaption></figure>")

    def write(self, out_dir):
        out_dir = Path(out_dir)
        (out_dir / "report.md").write_text("\n".join(self.md) + "\n")
        toc = '<p class="toc">' + "".join(f'<a href="#{a}">{html.escape(t)}</a>' for a, t in self.toc) + "</p>"
        page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(self.title)}</title>"
                f"<style>{CSS}</style></head><body><h1>{html.escape(self.title)}</h1>{toc}"
                + "\n".join(self.html) + "</body></html>\n")
        (out_dir / "index.html").write_text(page)
