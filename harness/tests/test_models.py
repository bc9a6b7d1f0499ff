"""The model registry reader (harness/core/models.py) on a fixture of `demv models --json`."""
import unittest
from unittest import mock

from harness.core import models
from harness.core.errors import HarnessError


def entry(name, history_size=3, layout=None, friction_limit="mu |F_n|", coulomb_check="elastic", checks=(),
          arms="liggghts", closes=False, fields=("friction", "kt_over_kn", "tangential_damping_ratio"),
          offered_by=None, keywords=None, plugin_laws=("hertz", "hooke"), description="", history="", **extra):
    """One registry entry as `demv models --json` prints it."""
    layout = [{"name": "s", "kind": "shear_displacement", "size": 3}] if layout is None else layout
    e = {"name": name, "description": description or name, "history_size": history_size, "history": history,
         "history_layout": layout, "friction_limit": friction_limit, "coulomb_check": coulomb_check,
         "coulomb_checks": list(checks), "arms": arms, "closes_ledger": closes, "fields": list(fields),
         "offered_by": offered_by or {}, "keywords": keywords or {},
         "plugin": {"keyword": f"demv/{name}", "normal_laws": list(plugin_laws)}}
    e.update(extra)
    return e


def fixture(*entries):
    import json
    return json.dumps(list(entries))


FIXTURE = fixture(
    entry("proposed", layout=[{"name": "F_e", "kind": "elastic_force", "size": 3}], friction_limit="mu max(F_n, 0)",
          checks=("elastic", "total"), closes=True, fields=("friction", "kt_over_kn", "tangential_damping_ratio",
                                                            "coulomb_check"),
          offered_by={"liggghts": ["hertz", "hooke"]}, keywords={"liggghts": "proposed"}),
    entry("liggghts_history", offered_by={"liggghts": ["hertz", "hooke"]}, keywords={"liggghts": "history"}),
    entry("lammps_mindlin_rescale", history_size=4,
          layout=[{"name": "h", "kind": "shear_displacement", "size": 3},
                  {"name": "a_old", "kind": "contact_radius", "size": 1}],
          coulomb_check="total", arms="lammps", offered_by={"lammps": ["hertz"], "liggghts": []},
          keywords={"lammps": "mindlin_rescale"}, plugin_laws=("hertz",)),
    entry("none", history_size=0, layout=[], friction_limit="none", coulomb_check="none", closes=True, fields=(),
          offered_by={"lammps": ["hertz", "hooke"]}, keywords={"lammps": "linear_nohistory"}, history="none"),
)


class Parse(unittest.TestCase):
    def test_fields_and_order(self):
        ms = models.parse(FIXTURE)
        self.assertEqual([m.name for m in ms], ["proposed", "liggghts_history", "lammps_mindlin_rescale", "none"])
        self.assertEqual([m.index for m in ms], [0, 1, 2, 3])
        m = ms[1]
        self.assertEqual((m.history_size, m.friction_limit, m.coulomb_check, m.arms),
                         (3, "mu |F_n|", "elastic", "liggghts"))
        self.assertEqual(m.offered_by, {"liggghts": ("hertz", "hooke")})

    def test_new_keys(self):
        proposed, history, rescale, none = models.parse(FIXTURE)
        self.assertEqual(rescale.history_layout, (models.HistoryEntry("h", "shear_displacement", 3),
                                                  models.HistoryEntry("a_old", "contact_radius", 1)))
        self.assertEqual(rescale.history_offset("contact_radius"), 3)
        self.assertIsNone(rescale.history_offset("elastic_force"))
        self.assertEqual(proposed.coulomb_checks, ("elastic", "total"))
        self.assertTrue(proposed.coulomb_switch)
        self.assertFalse(history.coulomb_switch)
        self.assertTrue(proposed.closes_ledger)
        self.assertFalse(history.closes_ledger)
        self.assertTrue(proposed.reads("coulomb_check"))
        self.assertFalse(history.reads("coulomb_check"))
        self.assertFalse(none.reads("friction"))
        self.assertEqual(history.keyword("liggghts"), "history")
        self.assertEqual(rescale.keyword("lammps"), "mindlin_rescale")
        self.assertIsNone(rescale.keyword("liggghts"))
        self.assertEqual((rescale.plugin_keyword, rescale.plugin_laws), ("demv/lammps_mindlin_rescale", ("hertz",)))

    def test_coulomb_check_of_a_run(self):
        proposed, history, rescale, _ = models.parse(FIXTURE)
        self.assertEqual(proposed.coulomb_check_for("total"), "total")
        self.assertEqual(proposed.coulomb_check_for(None), "elastic")
        self.assertEqual(history.coulomb_check_for("total"), "elastic")  # fixed: the model's own
        self.assertEqual(rescale.coulomb_check_for("elastic"), "total")

    def test_offers(self):
        proposed, history, mindlin, none = models.parse(FIXTURE)
        self.assertFalse(proposed.native_only)
        self.assertFalse(history.native_only)
        self.assertTrue(proposed.offered("native", "hooke"))
        self.assertTrue(history.offered("liggghts", "hooke"))
        self.assertFalse(history.offered("lammps"))
        self.assertTrue(mindlin.offered("lammps", "hertz"))
        self.assertFalse(mindlin.offered("lammps", "hooke"))
        self.assertFalse(mindlin.offered("liggghts"))  # an empty list: not offered (the plugin is counted apart)
        self.assertTrue(mindlin.plugin_offers("hertz"))
        self.assertFalse(mindlin.plugin_offers("hooke"))
        self.assertTrue(mindlin.plugin_offers(mock.Mock(normal="hertz")))
        self.assertTrue(mindlin.tangential_force)
        self.assertFalse(none.tangential_force)

    def test_not_json_says_to_rebuild(self):
        with self.assertRaisesRegex(HarnessError, "rebuild"):
            models.parse("proposed\nliggghts_history\n")

    def test_missing_field_is_named(self):
        with self.assertRaisesRegex(HarnessError, "offered_by"):
            models.parse('[{"name": "x", "description": "", "history_size": 0, "friction_limit": "none", '
                         '"coulomb_check": "none", "arms": "liggghts"}]')

    def test_an_older_build_is_told_to_rebuild(self):
        old = entry("x")
        for key in ("history_layout", "keywords", "plugin", "closes_ledger"):
            del old[key]
        with self.assertRaisesRegex(HarnessError, "history_layout.*keywords.*plugin.*rebuild"):
            models.parse(fixture(old))

    def test_layout_must_hold_history_size(self):
        with self.assertRaisesRegex(HarnessError, "holds 3 values, its history_size is 4"):
            models.parse(fixture(entry("x", history_size=4)))

    def test_plugin_keyword_is_checked(self):
        bad = entry("x")
        bad["plugin"]["keyword"] = "other/x"
        with self.assertRaisesRegex(HarnessError, "plugin keyword"):
            models.parse(fixture(bad))


REQUIRES = fixture(entry("lammps_linear_history", coulomb_check="total", arms="lammps",
                         offered_by={"lammps": ["hooke", "hertz"]}, keywords={"lammps": "linear_history"},
                         requires={"lammps": {"hooke": [], "hertz": ["kt", "tangential_damping_ratio"]}}))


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


class RunNames(unittest.TestCase):
    """CODE:MODEL and liggghts:demv/MODEL, read without the registry."""

    def test_spellings(self):
        n = models.parse_run_name("liggghts:liggghts_history")
        self.assertEqual((n.code, n.model, n.plugin, n.label, n.dirname),
                         ("liggghts", "liggghts_history", False, "liggghts:liggghts_history",
                          "liggghts__liggghts_history"))
        n = models.parse_run_name("liggghts:demv/liggghts_history")
        self.assertEqual((n.code, n.model, n.plugin, n.label, n.dirname),
                         ("liggghts", "liggghts_history", True, "liggghts:demv/liggghts_history",
                          "liggghts__demv_liggghts_history"))

    def test_bad_spellings(self):
        with self.assertRaisesRegex(HarnessError, "liggghts plugin"):
            models.parse_run_name("lammps:demv/lammps_mindlin")
        with self.assertRaisesRegex(HarnessError, "no '/'"):
            models.parse_run_name("lammps:mindlin/force")
        with self.assertRaisesRegex(HarnessError, "CODE:MODEL"):
            models.parse_run_name("proposed")


class Registry(unittest.TestCase):
    def setUp(self):
        self.saved = models._registry
        models._registry = None

    def tearDown(self):
        models._registry = self.saved

    def test_read_once_per_process(self):
        with mock.patch("harness.core.demv.call", return_value=FIXTURE) as call:
            self.assertEqual(models.names(), ["proposed", "liggghts_history", "lammps_mindlin_rescale", "none"])
            self.assertEqual(models.offered("lammps", "hooke"), ["none"])
            self.assertEqual(models.offered("liggghts", "hertz"), ["proposed", "liggghts_history"])
            self.assertEqual(models.offered("native", "hertz"), models.names())
            self.assertEqual(models.plugin_models("hooke"), ["proposed", "liggghts_history", "none"])
            self.assertEqual(models.model("none").friction_limit, "none")
            self.assertEqual(models.model_of_label("liggghts:demv/none").name, "none")
        call.assert_called_once()
        self.assertEqual(call.call_args[0][0], ["models", "--json"])

    def test_why_a_code_does_not_run_a_model(self):
        with mock.patch("harness.core.demv.call", return_value=FIXTURE):
            self.assertIsNone(models.offer_problem("lammps", "lammps_mindlin_rescale", "hertz"))
            self.assertIsNone(models.offer_problem("native", "proposed", "hooke"))
            self.assertEqual(models.offer_problem("lammps", "proposed", "hertz"), "lammps does not offer proposed")
            self.assertIn("only with normal: hertz", models.offer_problem("lammps", "lammps_mindlin_rescale", "hooke"))
            self.assertIn("no model", models.offer_problem("native", "unknown", "hooke"))
            with self.assertRaisesRegex(HarnessError, "unknown tangential model"):
                models.model("unknown")


class TheBuiltRegistry(unittest.TestCase):
    """The registry of this build: every entry parses, and every word the harness reads is there."""

    def test_every_model_describes_itself(self):
        ms = models.models()
        self.assertTrue(ms)
        for m in ms:
            self.assertEqual(sum(e.size for e in m.history_layout), m.history_size, m.name)
            self.assertEqual(m.plugin_keyword, models.PLUGIN_PREFIX + m.name)
            for code in m.offered_by:
                if m.offered_by[code]:
                    self.assertTrue(m.keyword(code), f"{m.name}: offered by {code} without a keyword")


if __name__ == "__main__":
    unittest.main()
