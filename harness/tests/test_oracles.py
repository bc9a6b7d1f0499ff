"""The case's oracles section (harness/verification/oracles.py) and the energy-closure oracle applied by the
registry (checks.energy_checks), on case files written here and a fixture of `demv models --json`."""
import tempfile
import unittest
from pathlib import Path
from types import SimpleNamespace

from harness.core import models
from harness.core.errors import HarnessError
from harness.tests.test_models import entry, fixture
from harness.verification.checks import energy_checks
from harness.verification.oracles import DEFAULT_MAX_RESIDUAL, load_oracles

CASES = Path(__file__).resolve().parents[2] / "cases"

#: three models that close the ledger (one of them not in any case file), two that do not
REGISTRY = fixture(entry("proposed", closes=True), entry("liggghts_history"), entry("incremental_rescale", closes=True),
                   entry("newly_closing", closes=True), entry("lammps_mindlin"))


def run(residual, e0=2.0):
    """A native run as energy_checks reads it: its summary's energy."""
    return SimpleNamespace(summary={"energy": {"max_abs_residual": residual * e0, "E0": -e0}})


class _Case(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def case(self, oracles_text):
        p = Path(self.dir.name) / "c.yaml"
        p.write_text("name: c\noracles:\n" + oracles_text)
        return p

    def refused(self, oracles_text, *words):
        p = self.case(oracles_text)
        with self.assertRaises(HarnessError) as e:
            load_oracles(p)
        for w in (str(p),) + words:
            self.assertIn(w, str(e.exception))
        return str(e.exception)


class Parsing(_Case):
    def test_new_form(self):
        o = load_oracles(self.case("  energy_closure:\n    max_residual: 2.0e-5\n    except:\n"
                                   "      - {model: none, reason: 'measured 3e-4: the wall'}\n"))
        self.assertEqual(o.max_residual, 2e-5)
        self.assertEqual(o.energy_exceptions, {"none": "measured 3e-4: the wall"})

    def test_absent_section_applies_at_the_default(self):
        for text in ("  cross_code: {replicas: [lammps:lammps_mindlin]}\n", "  energy_closure: {}\n",
                     "  energy_closure:\n"):
            o = load_oracles(self.case(text))
            self.assertEqual((o.max_residual, o.energy_exceptions), (DEFAULT_MAX_RESIDUAL, {}))
        p = Path(self.dir.name) / "bare.yaml"
        p.write_text("name: bare\n")
        self.assertEqual(load_oracles(p).max_residual, DEFAULT_MAX_RESIDUAL)

    def test_old_form_refused_with_the_new_one(self):
        msg = self.refused("  energy_closure: {models: [proposed], max_residual: 1.0e-4}\n",
                           "oracles.energy_closure.models", "closes_ledger", "except: [{model: NAME, reason:")
        self.assertIn("max_residual", msg)

    def test_unknown_keys_refused(self):
        self.refused("  energy_closure: {max_residual: 1.0e-4, tolerance: 1}\n", "oracles.energy_closure.tolerance",
                     "unknown field")
        self.refused("  energy_closure: {except: [{model: none, reason: r, run: native:none}]}\n",
                     "oracles.energy_closure.except.0.run", "unknown field")

    def test_an_exception_needs_its_reason(self):
        self.refused("  energy_closure: {except: [{model: none}]}\n", "oracles.energy_closure.except.0", "reason")
        self.refused("  energy_closure: {except: [{reason: r}]}\n", "oracles.energy_closure.except.0", "model")
        self.refused("  energy_closure: {except: none}\n", "oracles.energy_closure.except", "list")
        self.refused("  energy_closure: {except: [{model: none, reason: a}, {model: none, reason: b}]}\n",
                     "oracles.energy_closure.except.1.model", "twice")

    def test_bad_tolerance_refused(self):
        for v in ("0", "-1e-4", "inf", "abc"):
            self.refused(f"  energy_closure: {{max_residual: {v}}}\n", "oracles.energy_closure.max_residual")

    def test_every_case_file_reads(self):
        files = sorted(CASES.glob("*.yaml"))
        self.assertGreater(len(files), 30)
        for f in files:
            with self.subTest(case=f.name):
                o = load_oracles(f)
                self.assertGreater(o.max_residual, 0)
                self.assertNotIn("models:", next((line for line in f.read_text().splitlines()
                                                  if "energy_closure" in line), ""))


class AppliedByTheRegistry(_Case):
    def setUp(self):
        super().setUp()
        self.saved = models._registry
        models._registry = models.parse(REGISTRY)
        self.addCleanup(setattr, models, "_registry", self.saved)

    def checks(self, oracles_text, runs):
        return {c.run: c for c in energy_checks(load_oracles(self.case(oracles_text)), runs)}

    def test_every_closing_model_is_checked_none_other(self):
        runs = {f"native:{m}": run(1e-6) for m in models.names()}
        runs["lammps:lammps_mindlin"] = run(1.0)
        out = self.checks("  energy_closure: {max_residual: 1.0e-4}\n", runs)
        self.assertEqual(sorted(out), ["native:incremental_rescale", "native:newly_closing", "native:proposed"])
        self.assertTrue(all(c.passed and c.ok and c.tolerance == 1e-4 for c in out.values()))

    def test_a_closing_model_no_case_names_gets_the_check(self):
        out = self.checks("  analytical: [hertz_normal_impact]\n", {"native:newly_closing": run(3e-4)})
        c = out["native:newly_closing"]
        self.assertEqual((c.quantity, c.tolerance, c.passed, c.ok), ("max_abs_residual_over_E0",
                                                                      DEFAULT_MAX_RESIDUAL, False, False))
        self.assertAlmostEqual(c.value, 3e-4)

    def test_an_exception_is_strict(self):
        text = "  energy_closure: {max_residual: 1.0e-4, except: [{model: newly_closing, reason: the wall}]}\n"
        out = self.checks(text, {"native:newly_closing": run(3e-4), "native:proposed": run(1e-6)})
        c = out["native:newly_closing"]
        self.assertEqual((c.passed, c.ok, c.verdict, c.known_deviation), (False, True, "known deviation", "the wall"))
        c = self.checks(text, {"native:newly_closing": run(1e-6)})["native:newly_closing"]
        self.assertEqual((c.passed, c.ok, c.verdict), (True, False, "UNEXPECTED PASS"))
        self.assertIn("remove it from oracles.energy_closure.except", c.text())

    def test_an_exception_for_a_model_the_oracle_does_not_apply_to_is_refused(self):
        for name, words in (("liggghts_history", "closes_ledger: false"), ("unknown", "unknown tangential model")):
            p = self.case(f"  energy_closure: {{except: [{{model: {name}, reason: r}}]}}\n")
            with self.assertRaises(HarnessError) as e:
                energy_checks(load_oracles(p), {"native:proposed": run(1e-6)})
            for w in (str(p), "oracles.energy_closure.except.0.model", words):
                self.assertIn(w, str(e.exception))

    def test_a_model_not_run_is_not_checked_a_failed_run_fails(self):
        out = self.checks("", {"native:proposed": "demv run failed: ..."})
        self.assertEqual(list(out), ["native:proposed"])
        self.assertEqual((out["native:proposed"].quantity, out["native:proposed"].ok), ("run", False))


if __name__ == "__main__":
    unittest.main()
