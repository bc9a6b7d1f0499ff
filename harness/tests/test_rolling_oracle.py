"""The rolling-stop oracle (harness/analysis/rolling.py, MODEL.md §9.3) against its closed forms,
and the adapters' refusals of a rolling model they cannot map (reference/mapping.py)."""
import math
import unittest
from types import SimpleNamespace

from harness.analysis.rolling import rolling_stop
from reference.mapping import rolling_problem


class RollingStopTest(unittest.TestCase):
    def test_reduces_to_seven_tenths_v0_squared_over_mu_r_g(self):
        # a = R, F = m g, w0 = v0 / R: s = v0^2 / (2 (5/7) mu_r g)
        m, r, g, mu_r, v0 = 2.0e-3, 5.0e-3, 9.81, 0.04, 0.3
        ref = rolling_stop(v0, v0 / r, r, m, r, mu_r, m * g)
        self.assertAlmostEqual(ref["distance"] / (7.0 * v0 * v0 / (10.0 * mu_r * g)), 1.0, places=14)
        self.assertAlmostEqual(ref["stop_time"] / (v0 / (5.0 / 7.0 * mu_r * g)), 1.0, places=14)
        ke = 0.5 * m * v0 * v0 + 0.5 * (0.4 * m * r * r) * (v0 / r) ** 2
        self.assertAlmostEqual(ref["dissipated"] / ke, 1.0, places=14)

    def test_the_arm_enters_as_the_rolling_constraint(self):
        # w0 = v0 / a with a = R - delta/2: s = v0^2 (I + m a^2) / (2 a mu_r F R)
        m, r, mu_r, f, v0 = 1.0e-5, 1.0e-3, 0.05, 1.0e-4, 0.02
        a = r - 0.5e-7
        ref = rolling_stop(v0, v0 / a, r, m, a, mu_r, f)
        expected = v0 * v0 * (0.4 * m * r * r + m * a * a) / (2.0 * a * mu_r * f * r)
        self.assertAlmostEqual(ref["distance"] / expected, 1.0, places=13)

    def test_spin_and_speed_apart_share_the_angular_momentum(self):
        # a sphere sliding without spin: L0 = m a v0, it rolls at w = L0 / (7/5 m R^2), v = 5/7 v0
        m, r, mu_r, f, v0 = 1.0, 1.0, 0.1, 1.0, 1.0
        ref = rolling_stop(v0, 0.0, r, m, r, mu_r, f)
        self.assertAlmostEqual(ref["stop_time"], m * r * v0 / (mu_r * f * r), places=14)
        self.assertAlmostEqual(ref["distance"], 0.5 * (5.0 / 7.0) * v0 * ref["stop_time"], places=14)


class RollingRefusalTest(unittest.TestCase):
    def test_lammps_and_the_plugin_refuse_with_the_reason(self):
        case = SimpleNamespace(rolling="cdt")
        self.assertIn("sds", rolling_problem("lammps", case))
        self.assertIn("plugin", rolling_problem("liggghts", case, plugin="liggghts_history"))
        self.assertIsNone(rolling_problem("liggghts", case, plugin="proposed"))
        self.assertIsNone(rolling_problem("liggghts", case))
        self.assertIsNone(rolling_problem("lammps", SimpleNamespace(rolling="none")))


if __name__ == "__main__":
    unittest.main()
