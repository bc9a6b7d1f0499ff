"""Every choice a case can make is exercised by something that gates a change.

The choices come from the case reader itself (`demv schema --json`: the normal and
damping laws, the tangential models, the Coulomb checks, limit_force, the wall
types; and every model's own coulomb_checks from `demv models --json`). A value
counts as exercised when

* a gating case (cases/*.yaml, label `verification` and `reference`) resolves to it
  (`demv resolve`, so defaults count), in one of the runs its plan makes
  (harness/execution/case_runs.py: every native model; each Coulomb check a model
  offers is run where the case sets it), or
* a family's base case (cases/chung_ooi/base/*.yaml, label `benchmark-published`)
  resolves to it.
A unit test that names a value does not count: the ones that do today refuse bad
input (a damping law without its coefficient), they do not run the law.

A new option (a damping law, a wall type, a rolling model) is then either given a
gating case or fails here, naming the field and the value.
"""
import json
import subprocess
import unittest
from pathlib import Path

from harness.core import paths

ROOT = Path(__file__).resolve().parents[2]


def demv_json(*args, stdin=None):
    out = subprocess.run([str(paths.DEMV), *args], input=stdin, capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def resolved(case):
    return demv_json("resolve", str(case))


def values_of_case(r, model_names):
    """(field, value) pairs a resolved case (`demv resolve`'s JSON) exercises in its plan's runs."""
    out = set()
    for pair in r["pairs"]:
        out.add(("contact.normal", pair["normal"]))
        out.add(("contact.damping", pair["damping"]))
        out.add(("contact.limit_force", "true" if pair["limit_force"] else "false"))
    out.add(("contact.coulomb_check", r["coulomb_check"]))
    out.add(("contact.rolling", (r.get("rolling") or {}).get("model", "none")))
    for w in r["case"].get("walls") or []:
        out.add(("walls[k].type", str(w.get("type", "plane"))))
    out.update(("contact.tangential", m) for m in model_names)  # the plan runs every native model
    return out


class OptionCoverage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.schema = demv_json("schema", "--json")["choices"]
        cls.models = demv_json("models", "--json")
        cls.model_names = [m["name"] for m in cls.models]

    def test_schema_lists_the_reader_choices(self):
        fields = {c["field"]: c for c in self.schema}
        for f in ("contact.normal", "contact.damping", "contact.tangential", "contact.coulomb_check",
                  "contact.limit_force", "walls[k].type"):
            self.assertIn(f, fields)
            self.assertTrue(fields[f]["values"], f)
        self.assertEqual(fields["contact.tangential"]["values"], self.model_names)
        self.assertEqual(fields["contact.damping"]["default"], "liggghts")

    def test_a_choice_outside_the_schema_is_refused(self):
        # the schema is the reader's: a value it does not list is refused by `demv resolve`
        case = ROOT / "cases" / "normal_binary_hertz.yaml"
        for c in self.schema:
            if not c["field"].startswith("contact.") or c["field"] == "contact.limit_force":
                continue
            out = subprocess.run([str(paths.DEMV), "resolve", str(case), "--set", f"{c['field']}=no_such_value"],
                                 capture_output=True, text=True)
            self.assertNotEqual(out.returncode, 0, c["field"])
            self.assertIn(c["field"].split(".")[-1], out.stderr)

    def test_every_choice_is_exercised(self):
        fields = {c["field"]: list(c["values"]) for c in self.schema}
        exercised = set()
        for case in sorted((ROOT / "cases").glob("*.yaml")):
            exercised |= values_of_case(resolved(case), self.model_names)
        for base in sorted((ROOT / "cases" / "chung_ooi" / "base").glob("*.yaml")):
            exercised |= values_of_case(resolved(base), [])
        missing = [f"{field} = {v}" for field, values in fields.items() for v in values
                   if (field, v) not in exercised]
        self.assertEqual(missing, [], "choices no gating case or family exercises: "
                         + ", ".join(missing))


if __name__ == "__main__":
    unittest.main()
