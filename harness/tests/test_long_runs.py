"""Long runs (issue 13): results written atomically, the progress log that
--resume reads, and a reference run that hangs, crashes or is the wrong version
(reference/code_runner.py, with fake binaries: no reference code is run)."""
import argparse
import os
import tempfile
import time
import unittest
from pathlib import Path
from unittest import mock

import pandas as pd

from harness.commands.study import PROGRESS_FILE, Study
from harness.core import atomic
from harness.core.errors import HarnessError
from reference import code_runner
from reference.tests.fakes import fake_binary, restore_environment, saved_environment



class Atomic(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_write_replaces_whole_and_leaves_no_partial_file(self):
        p = self.dir / "t.csv"
        atomic.write_text(p, "old\n")
        atomic.write_csv(p, pd.DataFrame({"a": [1.5, 2.0]}), "%.3g")
        self.assertEqual(p.read_text(), "a\n1.5\n2\n")
        self.assertEqual(sorted(x.name for x in self.dir.iterdir()), ["t.csv"])

    def test_interrupted_write_keeps_the_old_file(self):
        p = self.dir / "t.txt"
        atomic.write_text(p, "complete\n")
        with mock.patch("harness.core.atomic.os.replace", side_effect=KeyboardInterrupt):
            with self.assertRaises(KeyboardInterrupt):
                atomic.write_text(p, "half")
        self.assertEqual(p.read_text(), "complete\n")
        self.assertEqual(sorted(x.name for x in self.dir.iterdir()), ["t.txt"])

    def test_progress_resumes_and_ignores_a_torn_line(self):
        p = self.dir / "progress.jsonl"
        prog = atomic.Progress(p, {"points": 10}, resume=False)
        prog.record("a", row={"x": 1.0})
        prog.record("b", failure="crash: exited with status 3")
        with open(p, "a") as fh:
            fh.write('{"key": "c", "row"')  # killed while writing
        again = atomic.Progress(p, {"points": 10}, resume=True)
        self.assertEqual(again.get("a")["row"], {"x": 1.0})
        self.assertEqual(again.get("b")["failure"], "crash: exited with status 3")
        self.assertIsNone(again.get("c"))
        with self.assertRaises(HarnessError) as ctx:
            atomic.Progress(p, {"points": 12}, resume=True)
        self.assertIn("other settings", str(ctx.exception))
        fresh = atomic.Progress(p, {"points": 12}, resume=False)  # no --resume: starts over
        self.assertIsNone(fresh.get("a"))


class StudyArguments(unittest.TestCase):
    def test_resume_and_timeout_reach_the_study(self):
        with tempfile.TemporaryDirectory() as d:
            saved = saved_environment(code_runner.TIMEOUT_ENV)
            try:
                args = argparse.Namespace(codes="native", models="proposed", out=Path(d), resume=False, timeout=42.0,
                                          points=10)
                s = Study.from_args(args, Path(d))
                self.assertEqual(code_runner.timeout_seconds(), 42.0)
                s.progress.record("native__proposed__100", row={"dt": 1e-7})
                args.resume = True
                again = Study.from_args(args, Path(d))
                self.assertEqual(again.progress.get("native__proposed__100")["row"]["dt"], 1e-7)
                self.assertTrue((Path(d) / PROGRESS_FILE).exists())
                args.timeout = -1.0
                with self.assertRaises(HarnessError):
                    Study.from_args(args, Path(d))
            finally:
                restore_environment(saved)


class ReferenceBinaries(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.saved = saved_environment("LIGGGHTS_BIN", "LAMMPS_BIN", code_runner.TIMEOUT_ENV)
        self.run_dir = Path(self.tmp.name) / "run"
        self.run_dir.mkdir()

    def tearDown(self):
        restore_environment(self.saved)
        self.tmp.cleanup()

    def test_hang_is_stopped_with_the_log_tail(self):
        os.environ["LAMMPS_BIN"] = fake_binary(self.tmp.name, "echo 'LAMMPS (29 Sep 2021)' > log.txt\n"
                                                              "echo 'Step 5000 still going' >> log.txt\n"
                                                              "sleep 60 & wait\n")
        code_runner.set_timeout(0.5)
        t0 = time.perf_counter()
        with self.assertRaises(HarnessError) as ctx:
            code_runner.run_code("lammps", "run 1\n", self.run_dir)
        self.assertLess(time.perf_counter() - t0, 10.0)
        msg = str(ctx.exception)
        for part in ("timed out", "after 0.5 s", "Step 5000 still going", os.environ["LAMMPS_BIN"],
                     "LAMMPS (29 Sep 2021)"):
            self.assertIn(part, msg)

    def test_wrong_version_names_binary_and_version(self):
        os.environ["LIGGGHTS_BIN"] = fake_binary(self.tmp.name, "echo 'LIGGGHTS (Version LIGGGHTS-PUBLIC 3.7.0)' "
                                                                "> log.txt\n")
        with self.assertRaises(HarnessError) as ctx:
            code_runner.run_code("liggghts", "run 1\n", self.run_dir)
        msg = str(ctx.exception)
        for part in ("wrong version", os.environ["LIGGGHTS_BIN"], "LIGGGHTS-PUBLIC 3.7.0", "3.8.0"):
            self.assertIn(part, msg)

    def test_crash_by_signal_is_named_with_the_version(self):
        os.environ["LAMMPS_BIN"] = fake_binary(self.tmp.name, "echo 'LAMMPS (29 Sep 2021)' > log.txt\nkill -ABRT $$\n")
        with self.assertRaises(HarnessError) as ctx:
            code_runner.run_code("lammps", "run 1\n", self.run_dir)
        msg = str(ctx.exception)
        self.assertIn("SIGABRT", msg)
        self.assertIn("LAMMPS (29 Sep 2021)", msg)

    def test_missing_binary(self):
        os.environ["LAMMPS_BIN"] = "/nonexistent/lmp"
        with self.assertRaises(HarnessError) as ctx:
            code_runner.run_code("lammps", "run 1\n", self.run_dir)
        self.assertIn("/nonexistent/lmp", str(ctx.exception))

    def test_right_version_runs(self):
        os.environ["LAMMPS_BIN"] = fake_binary(self.tmp.name, "echo 'LAMMPS (29 Sep 2021 - Update 2)' > log.txt\n")
        r = code_runner.run_code("lammps", "run 1\n", self.run_dir)
        self.assertEqual(r.version, "LAMMPS (29 Sep 2021 - Update 2)")


if __name__ == "__main__":
    unittest.main()
