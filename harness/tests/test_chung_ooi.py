"""The Chung & Ooi theory (MODEL.md §8), the family file reader and the departure measure, without runs."""
import math
import tempfile
import unittest
from pathlib import Path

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


if __name__ == "__main__":
    unittest.main()
