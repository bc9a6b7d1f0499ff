"""The model registry reader (harness/core/models.py) on a fixture of `demv models --json`."""
import unittest
from unittest import mock

from harness.core import models
from harness.core.errors import HarnessError

FIXTURE = """[
 {"name": "proposed", "description": "incremental elastic force", "history_size": 3,
  "friction_limit": "mu max(F_n, 0)", "coulomb_check": "elastic", "arms": "liggghts", "offered_by": {}},
 {"name": "liggghts_history", "description": "LIGGGHTS tangential history", "history_size": 3,
  "friction_limit": "mu |F_n|", "coulomb_check": "elastic", "arms": "liggghts",
  "offered_by": {"liggghts": ["hertz", "hooke"]}},
 {"name": "lammps_mindlin", "description": "LAMMPS mindlin", "history_size": 3,
  "friction_limit": "mu |F_n|", "coulomb_check": "total", "arms": "lammps",
  "offered_by": {"lammps": ["hertz"], "liggghts": []}},
 {"name": "none", "description": "no tangential force", "history_size": 0, "history": "none",
  "friction_limit": "none", "coulomb_check": "none", "arms": "liggghts",
  "offered_by": {"lammps": ["hertz", "hooke"]}}
]
"""


class Parse(unittest.TestCase):
    def test_fields_and_order(self):
        ms = models.parse(FIXTURE)
        self.assertEqual([m.name for m in ms], ["proposed", "liggghts_history", "lammps_mindlin", "none"])
        m = ms[1]
        self.assertEqual((m.history_size, m.friction_limit, m.coulomb_check, m.arms),
                         (3, "mu |F_n|", "elastic", "liggghts"))
        self.assertEqual(m.offered_by, {"liggghts": ("hertz", "hooke")})

    def test_offers(self):
        proposed, history, mindlin, none = models.parse(FIXTURE)
        self.assertTrue(proposed.native_only)
        self.assertFalse(history.native_only)
        self.assertTrue(proposed.offered("native", "hooke"))
        self.assertTrue(history.offered("liggghts", "hooke"))
        self.assertFalse(history.offered("lammps"))
        self.assertTrue(mindlin.offered("lammps", "hertz"))
        self.assertFalse(mindlin.offered("lammps", "hooke"))
        self.assertFalse(mindlin.offered("liggghts"))  # an empty list: not offered
        self.assertTrue(mindlin.tangential_force)
        self.assertFalse(none.tangential_force)

    def test_not_json_says_to_rebuild(self):
        with self.assertRaisesRegex(HarnessError, "rebuild"):
            models.parse("proposed\nliggghts_history\n")

    def test_missing_field_is_named(self):
        with self.assertRaisesRegex(HarnessError, "offered_by"):
            models.parse('[{"name": "x", "description": "", "history_size": 0, "friction_limit": "none", '
                         '"coulomb_check": "none", "arms": "liggghts"}]')


REQUIRES = """[
 {"name": "lammps_linear_history", "description": "LAMMPS linear_history", "history_size": 3,
  "friction_limit": "mu |F_n|", "coulomb_check": "total", "arms": "lammps",
  "offered_by": {"lammps": ["hooke", "hertz"]},
  "requires": {"lammps": {"hooke": [], "hertz": ["kt", "tangential_damping_ratio"]}}}
]
"""


class Requires(unittest.TestCase):
    """A code that offers a model with a law only when the case gives some contact fields."""

    def pair(self, normal, kt=None, ratio=None):
        return mock.Mock(normal=normal, kt=kt, tangential_damping_ratio=ratio)

    def test_fields_decide_the_offer(self):
        (m,) = models.parse(REQUIRES)
        self.assertTrue(m.offered("lammps", self.pair("hooke")))
        self.assertFalse(m.offered("lammps", self.pair("hertz")))
        self.assertFalse(m.offered("lammps", self.pair("hertz", kt=2e5)))
        self.assertTrue(m.offered("lammps", self.pair("hertz", kt=2e5, ratio=0.0)))
        self.assertTrue(m.offered("lammps", "hertz"))  # a bare law: the fields are not known
        self.assertEqual(m.missing_fields("lammps", self.pair("hertz", ratio=0.0)), ("kt",))

    def test_problem_names_the_missing_field(self):
        saved = models._registry
        models._registry = models.parse(REQUIRES)
        try:
            why = models.offer_problem("lammps", "lammps_linear_history", self.pair("hertz", ratio=0.0))
            self.assertEqual(why, "lammps runs lammps_linear_history with normal: hertz only when the case gives "
                                  "contact.kt")
            self.assertIsNone(models.offer_problem("lammps", "lammps_linear_history", self.pair("hooke")))
        finally:
            models._registry = saved


class Registry(unittest.TestCase):
    def setUp(self):
        self.saved = models._registry
        models._registry = None

    def tearDown(self):
        models._registry = self.saved

    def test_read_once_per_process(self):
        with mock.patch("harness.core.demv.call", return_value=FIXTURE) as call:
            self.assertEqual(models.names(), ["proposed", "liggghts_history", "lammps_mindlin", "none"])
            self.assertEqual(models.offered("lammps", "hooke"), ["none"])
            self.assertEqual(models.offered("liggghts", "hertz"), ["liggghts_history"])
            self.assertEqual(models.offered("native", "hertz"), models.names())
            self.assertEqual(models.model("none").friction_limit, "none")
        call.assert_called_once()
        self.assertEqual(call.call_args[0][0], ["models", "--json"])

    def test_why_a_code_does_not_run_a_model(self):
        with mock.patch("harness.core.demv.call", return_value=FIXTURE):
            self.assertIsNone(models.offer_problem("lammps", "lammps_mindlin", "hertz"))
            self.assertIsNone(models.offer_problem("native", "proposed", "hooke"))
            self.assertEqual(models.offer_problem("lammps", "proposed", "hertz"), "lammps does not offer proposed")
            self.assertIn("only with normal: hertz", models.offer_problem("lammps", "lammps_mindlin", "hooke"))
            self.assertIn("no model", models.offer_problem("native", "unknown", "hooke"))
            with self.assertRaisesRegex(HarnessError, "unknown tangential model"):
                models.model("unknown")


if __name__ == "__main__":
    unittest.main()
