"""Time alignment (harness/analysis/align.py) and run diffs (harness/analysis/diff.py) on
synthetic runs with known differences."""
import unittest

import numpy as np
import pandas as pd

from harness.analysis.align import align
from harness.analysis.diff import diff_runs
from harness.core.runs import CONTACT_COLUMNS, ENERGY_COLUMNS, Run, TRAJECTORY_COLUMNS


def synthetic_run(dt, steps, label, dv=0.0):
    """One particle moving at vx = 1 + dv t: x = t + dv t^2 / 2."""
    t = np.arange(steps + 1) * dt
    traj = pd.DataFrame(0.0, index=range(len(t)), columns=TRAJECTORY_COLUMNS)
    traj["step"], traj["time"], traj["id"] = np.arange(len(t)), t, 1
    traj["x"], traj["vx"] = t + 0.5 * dv * t * t, 1.0 + dv * t
    energy = pd.DataFrame(0.0, index=range(len(t)), columns=ENERGY_COLUMNS)
    energy["step"], energy["time"], energy["total"] = np.arange(len(t)), t, 1.0
    summary = {"dt": dt, "case": {"particles": [{"id": 1, "radius": 1.0}]}, "contacts": []}
    return Run(path=None, summary=summary, trajectory=traj, energy=energy,
               contacts=pd.DataFrame(columns=CONTACT_COLUMNS), label=label)


class Align(unittest.TestCase):
    def test_same_steps_join_exactly(self):
        al = align(synthetic_run(0.1, 10, "a"), synthetic_run(0.1, 10, "b"))
        self.assertFalse(al.interpolated)
        self.assertEqual(len(al.times), 11)

    def test_other_dt_is_interpolated_and_says_so(self):
        al = align(synthetic_run(0.1, 10, "a"), synthetic_run(0.05, 20, "b"))
        self.assertTrue(al.interpolated)
        np.testing.assert_allclose(al.b[1]["vx"].values, al.a[1]["vx"].values, rtol=0, atol=1e-15)


class Diff(unittest.TestCase):
    def test_identical_runs_differ_by_nothing(self):
        d = diff_runs(synthetic_run(0.1, 10, "a"), synthetic_run(0.1, 10, "b"))
        self.assertEqual(d["max_rel_v"], 0.0)
        self.assertEqual(d["max_rel_x"], 0.0)
        self.assertTrue(d["contact_steps_equal"])

    def test_known_velocity_difference(self):
        # vx = 1 vs 1 + 0.1 t over t in [0, 1]: max |dv| = 0.1 at the end, scale max |v| = 1.1
        d = diff_runs(synthetic_run(0.1, 10, "a"), synthetic_run(0.1, 10, "b", dv=0.1))
        self.assertAlmostEqual(d["max_rel_v"], 0.1 / 1.1, places=12)
        self.assertAlmostEqual(d["final_rel_v"], 0.1 / 1.1, places=12)
        # positions: displacement 1 vs 1.05 at the end, judged against the largest displacement 1.05
        self.assertAlmostEqual(d["max_rel_x"], 0.05 / 1.05, places=12)


if __name__ == "__main__":
    unittest.main()
