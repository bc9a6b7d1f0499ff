"""The report as a reader meets it, in headless Chromium at 1366 px (ctest label `report`):
the page checker finds each fault it exists for, and the report the harness writes for a
small case set, with a small sweep and stability study, has none of them."""
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from harness.core import paths
from harness.report import page_check
from harness.report.report_writer import Report

FAULTY = """<!DOCTYPE html><html><head><meta charset='utf-8'></head><body>
<h2 id="a">one</h2><h2 id="a">two</h2>
<a href="#nowhere">a link to nothing</a>
<img src="missing.png" alt="missing">
<div style="width:2400px">a block wider than the window</div>
<script>console.error("boom");</script>
</body></html>"""


def harness(*args):
    p = subprocess.run([sys.executable, "-m", "harness", *map(str, args)], cwd=paths.REPO, capture_output=True,
                       text=True, timeout=1800)
    if p.returncode != 0:
        raise AssertionError(f"harness {' '.join(map(str, args))} failed ({p.returncode}):\n{p.stderr[-3000:]}")
    return p


class PageCheckerFindsEachFault(unittest.TestCase):
    def test_faulty_page(self):
        with tempfile.TemporaryDirectory() as d:
            page = Path(d) / "index.html"
            page.write_text(FAULTY)
            r = page_check.check(page)
            self.assertTrue(r["overflow"], r)
            self.assertEqual(r["duplicate_ids"], ["a"])
            self.assertEqual(r["broken_anchors"], ["nowhere"])
            self.assertEqual(r["broken_images"], ["missing.png"])
            self.assertTrue(any("boom" in e for e in r["errors"]), r["errors"])
            self.assertTrue(any("missing.png" in e for e in r["errors"]), r["errors"])
            self.assertTrue(any(w.startswith("div") for w in r["wide"]), r["wide"])

    def test_writer_page_with_a_wide_table_holds(self):
        """A table far wider than the window scrolls inside its box; repeated headings get unique ids."""
        with tempfile.TemporaryDirectory() as d:
            rep = Report("t")
            rep.heading("Same", 2)
            rep.heading("Same", 2)
            rep.open_details("a case", "case-a")
            rep.table([f"column_number_{k}" for k in range(60)], [[f"value_{k}_{k}" for k in range(60)]])
            rep.close_details()
            rep.write(d)
            self.assertEqual(page_check.problems(page_check.check(Path(d) / "index.html")), [])


class GeneratedReportHolds(unittest.TestCase):
    def test_small_report(self):
        with tempfile.TemporaryDirectory(prefix="demv-report-test-") as d:
            d = Path(d)
            case = paths.CASES / "oblique_binary_45.yaml"
            harness("sweep", case, "--codes", "native", "--models", "proposed,liggghts_history", "--points", 8,
                    "--repeats", 1, "--out", d / "sweep" / case.stem)
            fam = d / "families.yaml"
            fam.write_text(
                "defaults: {tolerance: 0.02, energy_tolerance: 0.05, "
                "observables: [post_velocity, post_spin, normal_restitution, max_overlap], periods: 4, "
                "reference_fraction: 1000, ladder: {min: 0.05, ratio: 1.5874010519681994, beyond: 2.0}}\n"
                "families:\n  stiff:\n"
                f"    case: {paths.CASES / 'stability' / 'stiff_wall.yaml'}\n"
                "    parameter: youngs_modulus\n    unit: Pa\n    set: materials.glass.youngs_modulus\n"
                "    values: [1.0e9]\ncases: {}\n")
            harness("stability", "--families", fam, "--codes", "native", "--models", "proposed,liggghts_history",
                    "--out", d / "stability")
            harness("report", case, paths.CASES / "three_particle.yaml", "--out", d / "report", "--runs", d / "runs",
                    "--sweeps", d / "sweep", "--stability", d / "stability", "--bench", d / "no_bench")
            page = d / "report" / "index.html"
            text = page.read_text()
            for section in ("key-findings", "matrices", "cases", "work-precision", "stability"):
                self.assertIn(f'id="{section}"', text)
            self.assertIn("name='viewport'", text)
            self.assertEqual(page_check.problems(page_check.check(page)), [])


if __name__ == "__main__":
    unittest.main()
