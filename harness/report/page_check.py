"""Checks a generated report page in headless Chromium (Debian `chromium`): what a
reader at 1366 px would meet. Used by the `report` test label.

The page is copied beside itself with a script injected (the report itself
has none) that records every error event (a script error, an image or other
resource that fails to load) and every console.error, opens every <details>,
loads every image, then writes what it found into the DOM, which
`chromium --dump-dom` prints:
  overflow          the page is wider than the window (horizontal scroll)
  wide              elements wider than the window outside a scrolling box
  duplicate_ids     ids used more than once
  broken_anchors    links to #id with no such id
  broken_images     images that do not load (or load empty)
  errors            error events and console errors
"""
import json
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from harness.core.errors import HarnessError

WIDTH, HEIGHT = 1366, 900
#: Chromium's virtual time for loading and the checks (ms): no wall-clock wait
VIRTUAL_TIME_MS = 30000
TIMEOUT_S = 180

_PROBE_HEAD = """<script>
window.__demvErrors = [];
window.addEventListener('error', function (e) {
  var t = e.target;
  if (t && t !== window && (t.src || t.href)) { window.__demvErrors.push('failed to load: ' + (t.src || t.href)); }
  else { window.__demvErrors.push('error: ' + e.message); }
}, true);
(function () { var ce = console.error; console.error = function () {
  window.__demvErrors.push('console.error: ' + Array.prototype.join.call(arguments, ' ')); ce.apply(console, arguments); }; })();
</script>"""

_PROBE_TAIL = """<script>
window.addEventListener('load', function () {
  document.querySelectorAll('details').forEach(function (d) { d.open = true; });
  var imgs = Array.prototype.slice.call(document.images);
  imgs.forEach(function (i) { i.loading = 'eager'; });
  Promise.all(imgs.map(function (i) { return i.complete ? Promise.resolve() : new Promise(function (res) {
      i.addEventListener('load', res); i.addEventListener('error', res); }); })).then(function () {
    var W = window.innerWidth, out = {width: document.documentElement.scrollWidth, window: W, wide: [],
      duplicate_ids: [], broken_anchors: [], broken_images: [], errors: window.__demvErrors};
    out.overflow = out.width > W;
    var ids = {};
    document.querySelectorAll('[id]').forEach(function (e) { ids[e.id] = (ids[e.id] || 0) + 1; });
    out.duplicate_ids = Object.keys(ids).filter(function (k) { return ids[k] > 1; });
    document.querySelectorAll('a[href^="#"]').forEach(function (a) {
      var id = decodeURIComponent(a.getAttribute('href').slice(1));
      if (!document.getElementById(id)) { out.broken_anchors.push(id); } });
    imgs.forEach(function (i) { if (!(i.complete && i.naturalWidth > 0)) { out.broken_images.push(i.getAttribute('src')); } });
    document.querySelectorAll('body *').forEach(function (e) {
      var r = e.getBoundingClientRect();
      if (r.right > W + 1) {
        for (var p = e.parentElement; p; p = p.parentElement) {
          var ox = getComputedStyle(p).overflowX; if (ox === 'auto' || ox === 'scroll' || ox === 'hidden') { return; } }
        out.wide.push(e.tagName.toLowerCase() + (e.id ? '#' + e.id : '') + ' right=' + Math.round(r.right)); } });
    out.wide = out.wide.slice(0, 20);
    var pre = document.createElement('pre'); pre.id = 'demv-page-check'; pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  });
});
</script>"""


def chromium():
    for name in ("chromium", "chromium-browser"):
        p = shutil.which(name)
        if p:
            return p
    raise HarnessError("chromium not found: the report check needs Debian's `chromium` (scripts/setup.sh installs it)")


def check(index_html):
    """The findings of the page check on a report's index.html (a dict, keys as in the module doc)."""
    index_html = Path(index_html)
    page = index_html.read_text()
    probe = page.replace("<head>", "<head>" + _PROBE_HEAD, 1).replace("</body>", _PROBE_TAIL + "</body>", 1)
    copy = index_html.with_name(".page_check.html")
    copy.write_text(probe)
    try:
        with tempfile.TemporaryDirectory(prefix="demv-chromium-") as profile:
            cmd = [chromium(), "--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                   "--no-first-run", f"--user-data-dir={profile}", f"--window-size={WIDTH},{HEIGHT}",
                   f"--virtual-time-budget={VIRTUAL_TIME_MS}", "--allow-file-access-from-files", "--dump-dom",
                   copy.resolve().as_uri()]
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S)
    finally:
        copy.unlink(missing_ok=True)
    m = re.search(r'<pre id="demv-page-check">(.*?)</pre>', p.stdout, re.S)
    if not m:
        tail = "\n".join((p.stderr or "").splitlines()[-15:])
        raise HarnessError(f"chromium did not finish the page check of {index_html} (exit {p.returncode}); "
                           f"its log ends:\n{tail}")
    import html as _html
    return json.loads(_html.unescape(m.group(1)))


def problems(result):
    """The check's findings as messages; empty when the page holds."""
    out = []
    if result["overflow"]:
        out.append(f"horizontal scroll: the page is {result['width']} px wide at a {result['window']} px window")
    out += [f"wider than the window, outside a scrolling box: {w}" for w in result["wide"]]
    out += [f"duplicated id: {i}" for i in result["duplicate_ids"]]
    out += [f"broken anchor: #{a}" for a in result["broken_anchors"]]
    out += [f"broken image: {i}" for i in result["broken_images"]]
    out += [f"console: {e}" for e in result["errors"]]
    return out
