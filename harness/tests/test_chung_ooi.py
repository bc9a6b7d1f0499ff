"""The Chung & Ooi theory (MODEL.md §8), the family file reader and the departure measure, without runs."""
import math
import tempfile
import unittest
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from harness.analysis import paper_departure
from harness.core import family as family_file
from harness.core.errors import HarnessError
from harness.verification import chung_ooi_theory as th

FAMILIES = Path(__file__).resolve().parents[2] / "cases" / "chung_ooi"


class HertzNumbers(unittest.TestCase):
    def test_glass_pair(self):  # data/README.md: 274.1 um, 10.70 kN, 40.34 us
        b = th.Body(0.01, 4 / 3 * math.pi * 0.01 ** 3 * 2800, 4.8e10, 0.2)
        h = th.hertz(*th.effective(b, b), 20.0)
        self.assertAlmostEqual(h["max_overlap"] * 1e6, 274.1, delta=0.1)
        self.assertAlmostEqual(h["max_normal_force"] * 1e-3, 10.70, delta=0.01)
        self.assertAlmostEqual(h["contact_time"] * 1e6, 40.34, delta=0.02)

    def test_alloy_rigid_plane(self):  # 49.72 um, 11.37 kN, 731.7 us
        b = th.Body(0.1, 4 / 3 * math.pi * 0.1 ** 3 * 2699, 7.0e10, 0.3)
        h = th.hertz(*th.effective(b, None), 0.2)
        self.assertAlmostEqual(h["max_overlap"] * 1e6, 49.72, delta=0.01)
        self.assertAlmostEqual(h["max_normal_force"] * 1e-3, 11.37, delta=0.01)
        self.assertAlmostEqual(h["contact_time"] * 1e6, 731.7, delta=0.2)

    def test_force_time_curve_ends(self):
        b = th.Body(0.01, 4 / 3 * math.pi * 0.01 ** 3 * 2800, 4.8e10, 0.2)
        t, d, f = th.hertz_force_time(*th.effective(b, b), 20.0)
        h = th.hertz(*th.effective(b, b), 20.0)
        self.assertAlmostEqual(t[-1], h["contact_time"], delta=1e-12)
        self.assertAlmostEqual(max(f), h["max_normal_force"], delta=1e-6 * h["max_normal_force"])


class RigidImpact(unittest.TestCase):
    def setUp(self):
        self.b = th.Body(0.0025, 4 / 3 * math.pi * 0.0025 ** 3 * 4000, 3.8e11, 0.23)

    def test_sliding_limits_test4(self):
        # data/README.md at 50 deg: et 0.8471, |w'| 456.7; its rebound "29.18" does not follow from
        # atan((tan 50 - 3.5 mu (1 + e)) / e) = atan(0.565504) = 29.488 deg, which is checked here
        mu, e, th_ = 0.092, 0.98, math.radians(50)
        vn, vt = 3.9 * math.cos(th_), 3.9 * math.sin(th_)
        a, sliding = th.rigid_impact(self.b, None, mu, e, vn, vt, vt, 0.0)
        self.assertTrue(sliding)
        self.assertAlmostEqual(a["vt"] / vt, 0.8471, delta=1e-4)
        self.assertAlmostEqual(a["w1"], -456.7, delta=0.1)
        self.assertAlmostEqual(math.degrees(math.atan2(a["vct"], a["vn"])), 29.488, delta=0.001)

    def test_rolling_end_below_onset(self):
        a, sliding = th.rigid_impact(self.b, None, 0.092, 0.98, 3.9, 0.1, 0.1, 0.0)
        self.assertFalse(sliding)
        self.assertAlmostEqual(a["vct"], 0.0, delta=1e-15)
        self.assertAlmostEqual(a["vt"] / 0.1, 5 / 7, delta=1e-12)

    def test_binary_same_contact_point_limit(self):  # §8.4: m_t = 2/7 m* for any two solid spheres
        b2 = th.Body(0.5, 4 / 3 * math.pi * 0.5 ** 3 * 2.7e6, 7e13, 0.33)
        b1 = th.Body(0.1, 4 / 3 * math.pi * 0.1 ** 3 * 2700, 7e10, 0.33)
        vn, vct = 0.2, 2.0
        a, _ = th.rigid_impact(b1, b2, 0.4, 0.5, vn, 0.0, vct, -vct / 0.1)
        self.assertAlmostEqual(-a["vct"] / vct, 3.5 * 0.4 * 1.5 * vn / vct - 1, delta=1e-12)


class FamilyFiles(unittest.TestCase):
    def test_every_family_reads(self):
        files = sorted(FAMILIES.glob("*.yaml"))
        self.assertEqual(len(files), 16)
        tests = {family_file.load(f).test for f in files}
        self.assertEqual(tests, set(range(1, 9)))

    def test_unknown_field_named(self):
        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / "f.yaml"
            p.write_text("family: x\nbase: nothere.yaml\nsweep: {path: a, values: [1]}\n")
            with self.assertRaisesRegex(HarnessError, "base"):
                family_file.load(p)
            (Path(d) / "b.yaml").write_text("name: b\n")
            p.write_text("family: x\nbase: b.yaml\nsweep: {path: a, values: [1]}\nswep: 1\n")
            with self.assertRaisesRegex(HarnessError, "swep: unknown field"):
                family_file.load(p)

    def test_linked_sets(self):
        fam = family_file.load(FAMILIES / "test7_copper.yaml")
        o = fam.points[0].overrides()
        self.assertTrue(any(s.startswith("particles.0.angular_velocity=[") for s in o))
        self.assertTrue(any(s.startswith("particles.1.angular_velocity=[") for s in o))


class Departure(unittest.TestCase):
    def test_interpolated_inside_range_only(self):
        mx, mean, n = paper_departure.departure(np.array([0, 1, 2.0]), np.array([0, 1, 2.0]),
                                                np.array([0.5, 1.5, 5.0]), np.array([0.6, 1.5, 0.0]))
        self.assertEqual(n, 2)
        self.assertAlmostEqual(mx, 0.1)
        self.assertAlmostEqual(mean, 0.05)


class ReportSections(unittest.TestCase):
    def test_eight_sections_without_output(self):
        from harness.report.chung_ooi_section import sections_html
        with tempfile.TemporaryDirectory() as d:
            h = sections_html(Path(d), Path(d) / "fig")
        for k in range(1, 9):
            self.assertIn(f'id="chung-ooi-test-{k}"', h)


class ReadableWithManyModels(unittest.TestCase):
    """The figures of a registry of 12 models (a fixture of `demv models --json`): at most MAX_LEGEND_ENTRIES
    legend entries a row of panels, the subject and the stock references in the first row."""
    STOCK = ("proposed", "liggghts_history", "lammps_mindlin", "lammps_mindlin_force", "none")

    def setUp(self):
        from harness.core import models
        from harness.tests.test_models import entry, fixture
        own = [entry(f"own_{k}") for k in range(7)]
        stock = [entry("proposed", closes=True, offered_by={"liggghts": ["hertz"]}, keywords={"liggghts": "proposed"}),
                 entry("liggghts_history", offered_by={"liggghts": ["hertz"]}, keywords={"liggghts": "history"}),
                 entry("lammps_mindlin", offered_by={"lammps": ["hertz"]}, keywords={"lammps": "mindlin"}),
                 entry("lammps_mindlin_force", offered_by={"lammps": ["hertz"]}, keywords={"lammps": "mindlin/force"}),
                 entry("none", offered_by={"lammps": ["hertz"]}, keywords={"lammps": "linear_nohistory"})]
        # the subject first, the stock models between the project's own ones
        self.saved = models._registry
        models._registry = models.parse(fixture(stock[0], own[0], stock[1], own[1], own[2], stock[2], own[3], own[4],
                                                stock[3], own[5], own[6], stock[4]))
        self.addCleanup(setattr, models, "_registry", self.saved)
        self.names = models.names()
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def write_family(self, name, columns):
        import pandas as pd
        d = Path(self.dir.name) / name
        d.mkdir()
        rows = [dict({"code": "native", "model": m, "value": v}, **{c: v * (k + 1) for c in columns})
                for k, m in enumerate(self.names) for v in (10.0, 40.0, 70.0)]
        pd.DataFrame(rows).to_csv(d / "table.csv", index=False)
        if name.startswith("test1"):
            (d / "curves").mkdir()
            for k, m in enumerate(self.names):
                pd.DataFrame({"overlap_um": [0, 100, 0], "time_us": [0, 20, 40],
                              "normal_force_kN": [0, k + 1.0, 0]}).to_csv(d / "curves" / f"native__{m}.csv",
                                                                            index=False)

    def legends(self, fig):
        """[(title of the row, legend labels)] of each row of panels."""
        out = []
        for ax in fig.axes:
            if ax.get_legend() is not None:
                row = [a for a in fig.axes if a.get_subplotspec().rowspan == ax.get_subplotspec().rowspan]
                out.append((row[0].get_title(loc="left"), [t.get_text() for t in ax.get_legend().get_texts()]))
        return out

    def check(self, fig, references):
        import matplotlib.pyplot as plt
        from harness.report.plots import MAX_LEGEND_ENTRIES
        legends = self.legends(fig)
        plt.close(fig)
        self.assertTrue(legends)
        shown = set()
        for title, labels in legends:
            self.assertLessEqual(len(labels), MAX_LEGEND_ENTRIES, f"{title}: {labels}")
            runs = [label for label in labels if label.startswith("native:")]
            shown |= set(runs)
            self.assertLessEqual(len(labels) - len(runs), references, f"{title}: {labels}")
        self.assertEqual(shown, {f"native:{m}" for m in self.names})
        first = [label.split(":")[1] for label in legends[0][1] if label.startswith("native:")]
        self.assertEqual(first[:len(self.STOCK)], list(self.STOCK)[:len(first)])
        self.assertGreaterEqual(len(first), 4)
        return legends

    def test_oblique_impact_panels(self):
        from harness.report import chung_ooi_section as co
        for f in ("test4_aluminium_oxide", "test4_aluminium_alloy"):
            self.write_family(f, ("incidence_deg", "et_centre", "omega_after_paper", "rebound_angle_contact_deg"))
        fams = co._families(Path(self.dir.name))[4]
        legends = self.check(co._draw_panels(4, fams), references=3)  # theory, the paper, the experiment
        self.assertEqual([title.split(":")[0] for title, _ in legends][:2], ["aluminium alloy", "aluminium oxide"])

    def test_case_figures_overlaying_the_models(self):
        from unittest import mock

        import pandas as pd

        from harness.report import plots
        runs = []
        for k, m in enumerate(self.names):
            energy = pd.DataFrame({"time": [0.0, 1e-6], "total": [1.0, 1.0], "residual": [0.0, 1e-9 * (k + 1)]})
            contacts = pd.DataFrame({"time": [0.0, 1e-6], "i": [1, 1], "j": [2, 2], "fn": [1.0, 2.0],
                                     "ftx": [0.1, 0.2], "fty": [0.0, 0.0], "ftz": [0.0, 0.0]})
            runs.append(SimpleNamespace(label=f"native:{m}", energy=energy, contacts=contacts))
        for draw in (lambda p: plots.residuals(runs, p),
                     lambda p: plots.friction_limit(runs, p, {r.label: (lambda fn: fn) for r in runs})):
            with mock.patch("harness.report.plots.plt.close") as close:
                draw(Path(self.dir.name) / "f.png")
            legends = self.legends(close.call_args[0][0])
            self.assertEqual(len(legends), 2)
            for _, labels in legends:
                self.assertLessEqual(len(labels), plots.MAX_LEGEND_ENTRIES)
            self.assertEqual([label.split(":")[-1] for label in legends[0][1][:5]], list(self.STOCK))

    def test_hertz_panels(self):
        from harness.report import chung_ooi_section as co
        self.write_family("test1_glass", ())
        fams = co._families(Path(self.dir.name))[1]
        self.check(co._draw_hertz(1, fams), references=2)  # the Hertz theory, the paper's curve


if __name__ == "__main__":
    unittest.main()
