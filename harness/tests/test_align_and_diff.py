"""Time alignment (harness/analysis/align.py) and run diffs (harness/analysis/diff.py) on
synthetic runs with known differences."""
import unittest

import numpy as np
import pandas as pd

from harness.analysis.align import align
from harness.analysis.diff import NEGLIGIBLE, diff_runs, replica_verdicts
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


def with_contacts(run, fn, ft):
    """`run` with contact 1-(-1) (a wall) listed at steps 2..5, normal forces fn and tangential ft (x component)."""
    steps = [2, 3, 4, 5]
    c = pd.DataFrame(0.0, index=range(len(steps)), columns=CONTACT_COLUMNS)
    c["step"], c["time"], c["i"], c["j"] = steps, [k * run.dt for k in steps], 1, -1
    c["fn"], c["ftx"], c["state"] = fn, ft, "stick"
    run.contacts = c
    return run


class ReplicaDiff(unittest.TestCase):
    """The comparator on what the replica gate judges: energy columns against |E0|, contact forces against
    their largest magnitude, with the step and place of each maximum, and the floors."""

    def test_energy_columns_against_e0_with_step_and_column(self):
        a, b = synthetic_run(0.1, 10, "a"), synthetic_run(0.1, 10, "b")
        a.energy["total"] = b.energy["total"] = -2.0            # |E0| = 2
        a.energy["diss_normal"] = b.energy["diss_normal"] = 1e-3  # a small term: still judged against E0
        b.energy.loc[6, "diss_normal"] += 4e-9
        b.energy.loc[3, "residual"] += 1e-9
        d = diff_runs(a, b)
        self.assertAlmostEqual(d["max_rel_energy"] / (2e-9), 1.0, places=6)
        self.assertEqual((d["energy_step"], d["energy_where"]), (6, "diss_normal"))
        self.assertAlmostEqual(d["max_rel_residual"] / (0.5e-9), 1.0, places=6)
        self.assertEqual(d["max_rel_total"], 0.0)

    def test_contact_forces_relative_to_their_largest_magnitude(self):
        a = with_contacts(synthetic_run(0.1, 10, "a"), [1.0, 4.0, 2.0, 0.5], [0.1, 0.2, 0.4, 0.1])
        b = with_contacts(synthetic_run(0.1, 10, "b"), [1.0, 4.0, 2.0, 0.5], [0.1, 0.2, 0.4, 0.1])
        b.contacts.loc[1, "fn"] += 4e-10      # step 3: against max |fn| = 4
        b.contacts.loc[2, "ftx"] += 2e-10     # step 4: against max |ft| = 0.4
        d = diff_runs(a, b)
        self.assertAlmostEqual(d["max_rel_fn"] / (1e-10), 1.0, places=6)
        self.assertAlmostEqual(d["max_rel_ft"] / (5e-10), 1.0, places=6)
        self.assertAlmostEqual(d["max_rel_force"] / (5e-10), 1.0, places=6)
        self.assertEqual((d["force_step"], d["force_where"]), (4, "1--1 ft"))
        self.assertTrue(d["contact_steps_equal"])

    def test_vanishing_tangential_force_is_judged_against_the_normal_force(self):
        a = with_contacts(synthetic_run(0.1, 10, "a"), [1.0, 4.0, 2.0, 0.5], 0.0)
        b = with_contacts(synthetic_run(0.1, 10, "b"), [1.0, 4.0, 2.0, 0.5], [0.0, 1e-18, 0.0, 0.0])
        self.assertAlmostEqual(diff_runs(a, b)["max_rel_ft"] / (1e-18 / (NEGLIGIBLE * 4.0)), 1.0, places=6)

    def test_vanishing_spin_is_judged_against_the_speeds(self):
        # speeds up to 1 m/s, radius 1 m: the floor of the spin is NEGLIGIBLE * 1 rad/s
        a, b = synthetic_run(0.1, 10, "a"), synthetic_run(0.1, 10, "b")
        b.trajectory.loc[4, "wz"] = 1e-18
        d = diff_runs(a, b)
        self.assertAlmostEqual(d["max_rel_w"] / (1e-18 / NEGLIGIBLE), 1.0, places=6)
        self.assertEqual((d["w_step"], d["w_where"]), (4, "particle 1"))

    def test_contact_steps_that_differ_are_named(self):
        a = with_contacts(synthetic_run(0.1, 10, "a"), 1.0, 0.0)
        b = with_contacts(synthetic_run(0.1, 10, "b"), 1.0, 0.0)
        b.contacts = b.contacts[b.contacts.step != 5]
        d = diff_runs(a, b)
        self.assertFalse(d["contact_steps_equal"])
        self.assertEqual(d["contacts"], {"1--1": ("2-5", "2-4")})

    def test_gate_fails_above_the_tolerance_on_every_quantity(self):
        a = with_contacts(synthetic_run(0.1, 10, "a"), [1.0, 4.0, 2.0, 0.5], [0.1, 0.2, 0.4, 0.1])
        b = with_contacts(synthetic_run(0.1, 10, "b"), [1.0, 4.0, 2.0, 0.5], [0.1, 0.2, 0.4, 0.1])
        verdicts = {q: ok for q, _, ok in replica_verdicts(diff_runs(a, b), 1e-9)}
        self.assertEqual(set(verdicts), {"max_rel_err_x", "max_rel_err_v", "max_rel_err_w", "max_rel_err_energy",
                                         "max_rel_err_force", "contact_steps_equal"})
        self.assertTrue(all(verdicts.values()))
        b.energy.loc[7, "pe_normal"] += 3e-9   # E0 = 1
        b.contacts.loc[0, "fn"] += 8e-9        # against 4: 2e-9
        verdicts = {q: (v, ok) for q, v, ok in replica_verdicts(diff_runs(a, b), 1e-9)}
        self.assertFalse(verdicts["max_rel_err_energy"][1])
        self.assertAlmostEqual(verdicts["max_rel_err_energy"][0] / (3e-9), 1.0, places=6)
        self.assertFalse(verdicts["max_rel_err_force"][1])
        self.assertAlmostEqual(verdicts["max_rel_err_force"][0] / (2e-9), 1.0, places=6)
        self.assertTrue(verdicts["max_rel_err_v"][1])


if __name__ == "__main__":
    unittest.main()
