"""Regression gating (harness/verification/baseline.py) and oracle verdicts (harness/verification/checks.py)
on synthetic numbers."""
import unittest

from harness.verification import baseline
from harness.verification.checks import Check


class _FakeRun:
    def __init__(self, code, version):
        self.summary = {"code": code, "code_version": version}


class StampedVersions(unittest.TestCase):
    base = {"stamp": {"codes": {"lammps": "LAMMPS (29 Sep 2021 - Update 2)",
                                "liggghts": "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled x)"}},
            "regenerate": "build/bin/harness baseline --update cases/x.yaml", "numbers": {}}

    def test_same_versions_pass(self):
        runs = {"lammps:lammps_mindlin": _FakeRun("lammps", "LAMMPS (29 Sep 2021 - Update 2)"), "native:x": "failed"}
        self.assertEqual(baseline.version_mismatches("x.yaml", self.base, runs), [])

    def test_another_version_names_both(self):
        runs = {"lammps:lammps_mindlin": _FakeRun("lammps", "LAMMPS (29 Sep 2021 - Update 3)")}
        msgs = baseline.version_mismatches("x.yaml", self.base, runs)
        self.assertEqual(len(msgs), 1)
        self.assertIn("Update 2", msgs[0])
        self.assertIn("Update 3", msgs[0])
        self.assertIn("harness baseline --update cases/x.yaml", msgs[0])


class Moved(unittest.TestCase):
    def setUp(self):
        self.base = {"tolerance": 1e-8, "floor": 1e-12, "regenerate": "build/bin/harness baseline --update cases/x.yaml",
                     "numbers": {"native:proposed.normal_restitution": 0.9, "native:proposed.lost_over_E0": 0.0}}

    def test_unchanged_numbers_pass(self):
        self.assertEqual(baseline.moved("x.yaml", dict(self.base["numbers"]), self.base), [])

    def test_a_moved_number_names_itself_the_change_and_the_command(self):
        now = dict(self.base["numbers"], **{"native:proposed.normal_restitution": 0.9 * (1 + 1e-6)})
        msgs = baseline.moved("x.yaml", now, self.base)
        self.assertEqual(len(msgs), 1)
        self.assertIn("native:proposed.normal_restitution", msgs[0])
        self.assertIn("+9.000e-07", msgs[0])
        self.assertIn("harness baseline --update cases/x.yaml", msgs[0])

    def test_within_tolerance_passes(self):
        now = dict(self.base["numbers"], **{"native:proposed.normal_restitution": 0.9 * (1 + 1e-10)})
        self.assertEqual(baseline.moved("x.yaml", now, self.base), [])

    def test_zero_stays_zero_to_the_floor(self):
        ok = dict(self.base["numbers"], **{"native:proposed.lost_over_E0": 1e-21})
        self.assertEqual(baseline.moved("x.yaml", ok, self.base), [])
        bad = dict(self.base["numbers"], **{"native:proposed.lost_over_E0": 1e-6})
        self.assertEqual(len(baseline.moved("x.yaml", bad, self.base)), 1)

    def test_a_vanished_number_fails(self):
        now = {"native:proposed.normal_restitution": 0.9}
        msgs = baseline.moved("x.yaml", now, self.base)
        self.assertEqual(len(msgs), 1)
        self.assertIn("not computed now", msgs[0])


class KnownDeviation(unittest.TestCase):
    def test_a_failure_with_a_reason_counts_as_ok(self):
        c = Check("rigid_body_sliding", "native:proposed", "spin", 383.0, 368.8, 0.02, False, "a stated reason")
        self.assertTrue(c.ok)
        self.assertEqual(c.verdict, "known deviation")

    def test_a_known_deviation_that_passes_fails(self):
        c = Check("rigid_body_sliding", "native:proposed", "spin", 369.0, 368.8, 0.02, True, "a stated reason")
        self.assertFalse(c.ok)
        self.assertIn("remove it", c.text())

    def test_plain_checks(self):
        self.assertTrue(Check("o", "r", "q", 1.0, 1.0, 0.1, True).ok)
        self.assertFalse(Check("o", "r", "q", 2.0, 1.0, 0.1, False).ok)




class StickOscillator(unittest.TestCase):
    """MODEL.md §7.2 from raw case parameters: p = sqrt(7 kappa / 2) for solid spheres, binary or on a wall."""

    @staticmethod
    def case(kappa, r2=1e-3, rho2=2500.0):
        return {"materials": {"a": {"density": 2500.0}, "b": {"density": rho2}},
                "contact": {"kn": 1e5, "kt_over_kn": kappa},
                "particles": [{"id": 1, "material": "a", "radius": 1e-3}, {"id": 2, "material": "b", "radius": r2}]}

    def test_values_of_model_md(self):
        from harness.analysis.analytical import stick_oscillator
        for kappa, beta in ((0.2, 0.871), (0.5, 0.528), (1.0, -0.919), (2.0, 0.442)):
            o = stick_oscillator(self.case(kappa), 1, 2)
            self.assertAlmostEqual(o["p"], (3.5 * kappa) ** 0.5, places=12)
            self.assertAlmostEqual(o["tangential_restitution"], beta, places=3)

    def test_unequal_spheres_and_wall_keep_p(self):
        from harness.analysis.analytical import stick_oscillator
        for o in (stick_oscillator(self.case(1.0, r2=5e-4, rho2=7800.0), 1, 2), stick_oscillator(self.case(1.0), 1)):
            self.assertAlmostEqual(o["p"], 3.5 ** 0.5, places=12)
            self.assertAlmostEqual(o["m_t"], 2.0 / 7.0 * o["m_eff"], delta=1e-12 * o["m_eff"])


class SecondLaw(unittest.TestCase):
    """MODEL.md §7.4: a dissipation column that decreases beyond round-off fails; one that grows passes."""

    @staticmethod
    def run_with(diss_normal):
        import pandas as pd
        from harness.core.runs import CONTACT_COLUMNS, ENERGY_COLUMNS, TRAJECTORY_COLUMNS, Run
        n = len(diss_normal)
        energy = pd.DataFrame({c: [0.0] * n for c in ENERGY_COLUMNS})
        energy["step"] = list(range(n))
        energy["diss_normal"] = diss_normal
        return Run(path=None, summary={"dt": 1e-7, "energy": {"E0": 1.0}, "case": {"output": {"every": 1}}},
                   trajectory=pd.DataFrame(columns=TRAJECTORY_COLUMNS), energy=energy,
                   contacts=pd.DataFrame(columns=CONTACT_COLUMNS), label="native:none")

    def checks(self, diss_normal):
        from harness.verification.checks import second_law_checks
        resolved = {"case": {"contact": {"normal": "hooke", "kn": 1e5}, "particles": []}}
        out = second_law_checks(resolved, {"native:none": self.run_with(diss_normal)})
        self.assertEqual(len(out), 3)
        return {c.quantity: c for c in out}

    def test_growth_passes(self):
        self.assertTrue(all(c.passed for c in self.checks([0.0, 0.1, 0.1, 0.3]).values()))

    def test_a_decrease_beyond_round_off_fails(self):
        c = self.checks([0.0, 0.1, 0.1 - 1e-9, 0.3])["diss_normal_max_decrease_over_E0"]
        self.assertFalse(c.passed)
        self.assertAlmostEqual(c.value, 1e-9, delta=1e-15)

    def test_round_off_passes(self):
        self.assertTrue(self.checks([0.0, 0.1, 0.1 - 1e-17, 0.3])["diss_normal_max_decrease_over_E0"].passed)


class BaselineOfACaseOutsideCases(unittest.TestCase):
    def test_a_case_elsewhere_keeps_its_baseline_beside_it_and_is_told_its_own_path(self):
        from pathlib import Path

        from harness.core import paths
        from harness.verification import baseline
        self.assertEqual(baseline.baseline_path(paths.CASES / "oblique_binary_45.yaml"),
                         paths.CASES / "baselines" / "oblique_binary_45.json")
        elsewhere = Path("/tmp/my_cases/oblique_binary_45.yaml")
        self.assertEqual(baseline.baseline_path(elsewhere), Path("/tmp/my_cases/baselines/oblique_binary_45.json"))
        self.assertEqual(baseline.regenerate_command(elsewhere),
                         "build/bin/harness baseline --update /tmp/my_cases/oblique_binary_45.yaml")
        self.assertEqual(baseline.regenerate_command(paths.CASES / "three_particle.yaml"),
                         "build/bin/harness baseline --update cases/three_particle.yaml")


if __name__ == "__main__":
    unittest.main()
