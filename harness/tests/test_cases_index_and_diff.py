"""The case index in docs/ is current, and `harness diff` compares two run folders with the one
comparator: identical folders differ by nothing; a perturbed copy is found, at its step and particle,
and fails a tolerance."""
import contextlib
import io
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

import pandas as pd

from harness.commands import cli
from harness.commands.cases_command import index_markdown
from harness.core import paths


def harness(*args):
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        rc = cli.main([str(a) for a in args])
    return rc, out.getvalue()


class CaseIndex(unittest.TestCase):
    def test_docs_index_is_current(self):
        current = (paths.REPO / "docs" / "cases.md").read_text()
        self.assertEqual(current, index_markdown(),
                         "docs/cases.md is stale: build/bin/harness cases --markdown > docs/cases.md")

    def test_every_top_level_case_is_listed(self):
        text = index_markdown()
        for f in paths.CASES.glob("*.yaml"):
            self.assertIn(f"`cases/{f.name}`", text)
        self.assertNotIn("`cases/stability/families.yaml`", text)
        self.assertNotIn("`cases/stability/quick.yaml`", text)


class DiffOfTwoRunFolders(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="demv-diff-test-"))
        subprocess.run([str(paths.BUILD / "bin" / "demv"), "run", str(paths.CASES / "oblique_binary_45.yaml"),
                        "--out", str(cls.tmp / "a")], check=True, capture_output=True)
        shutil.copytree(cls.tmp / "a", cls.tmp / "b")
        t = pd.read_csv(cls.tmp / "b" / "trajectory.csv", float_precision="round_trip")
        k = t.index[(t.step == 700) & (t.id == 2)][0]
        t.loc[k, "vx"] *= 1.0 + 1e-3
        t.to_csv(cls.tmp / "b" / "trajectory.csv", index=False, float_format="%.17g")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_identical_folders_differ_by_nothing(self):
        rc, out = harness("diff", self.tmp / "a", self.tmp / "a", "--tolerance", 0)
        self.assertEqual(rc, 0, out)
        self.assertIn("velocities                0.000e+00", out)

    def test_a_perturbed_velocity_is_found_and_fails_the_tolerance(self):
        rc, out = harness("diff", self.tmp / "a", self.tmp / "b", "--tolerance", 1e-6)
        self.assertEqual(rc, 1, out)
        line = next(s for s in out.splitlines() if s.startswith("velocities"))
        self.assertIn("700", line)
        self.assertIn("particle 2", line)
        largest = float(line.split()[1])
        self.assertGreater(largest, 1e-5)      # 1e-3 of vx, judged against the run's largest speed
        self.assertLess(largest, 1e-3)

    def test_a_folder_without_the_files_is_refused_with_the_contract(self):
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            rc = cli.main(["diff", str(self.tmp), str(self.tmp / "a")])
        self.assertEqual(rc, 1)
        self.assertIn("run folder", err.getvalue())
        self.assertIn("summary.json: missing", err.getvalue())


if __name__ == "__main__":
    unittest.main()
