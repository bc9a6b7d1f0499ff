"""A reference code that is missing, crashes, or writes a dump that cannot be
read gives a clear error, with the tail of its log."""
import os
import tempfile
import time
import unittest
from pathlib import Path

from harness.core import paths
from harness.core.errors import HarnessError
from reference import code_runner, run_reference
from reference.tests.fakes import fake_binary, restore_environment, saved_environment

CASE = paths.CASES / "oblique_binary_45.yaml"



class CodeFailures(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = Path(self.tmp.name) / "out"
        self.saved = saved_environment("LIGGGHTS_BIN", "LAMMPS_BIN", "DEMV_LIGGGHTS_PLUGIN",
                                                     code_runner.TIMEOUT_ENV, code_runner.CACHE_ENV)
        os.environ.pop(code_runner.CACHE_ENV, None)  # the fakes must run, not be read from a cache

    def tearDown(self):
        restore_environment(self.saved)
        self.tmp.cleanup()

    def test_missing_binary_names_it(self):
        os.environ["LIGGGHTS_BIN"] = "/nonexistent/liggghts"
        with self.assertRaises(HarnessError) as ctx:
            run_reference.run(CASE, "liggghts", ["contact.tangential=liggghts_history"], self.out, quiet=True)
        msg = str(ctx.exception)
        self.assertIn("binary missing", msg)
        self.assertIn("/nonexistent/liggghts", msg)
        self.assertFalse((self.out / "summary.json").exists())

    def test_missing_plugin_says_how_to_build_it(self):
        os.environ["DEMV_LIGGGHTS_PLUGIN"] = "/nonexistent/libdemv_liggghts.so"
        with self.assertRaises(HarnessError) as ctx:
            run_reference.run(CASE, "liggghts", ["contact.tangential=proposed"], self.out, quiet=True)
        msg = str(ctx.exception)
        self.assertIn("/nonexistent/libdemv_liggghts.so", msg)
        self.assertIn("libliggghts-dev", msg)
        self.assertIn("scripts/build.sh", msg)
        self.assertFalse((self.out / "summary.json").exists())

    def test_crash_reports_status_and_log_tail(self):
        os.environ["LAMMPS_BIN"] = fake_binary(self.tmp.name, "echo 'LAMMPS (fake)' > log.txt\n"
                                                              "echo 'ERROR: simulated failure at step 3' >> log.txt\n"
                                                              "exit 3\n")
        with self.assertRaises(HarnessError) as ctx:
            run_reference.run(CASE, "lammps", ["contact.tangential=lammps_mindlin"], self.out, quiet=True)
        msg = str(ctx.exception)
        self.assertIn("exited with status 3", msg)
        self.assertIn("ERROR: simulated failure at step 3", msg)
        self.assertFalse((self.out / "trajectory.csv").exists())

    def test_unreadable_dump_names_the_file(self):
        os.environ["LIGGGHTS_BIN"] = fake_binary(self.tmp.name, "echo 'LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, "
                                                                "fake)' > log.txt\n"
                                                                "echo 'ITEM: TIMESTEP' > atoms.dump\n"
                                                                "echo 'not a number' >> atoms.dump\n"
                                                                "exit 0\n")
        with self.assertRaises(HarnessError) as ctx:
            run_reference.run(CASE, "liggghts", ["contact.tangential=liggghts_history"], self.out, quiet=True)
        msg = str(ctx.exception)
        self.assertIn("atoms.dump", msg)
        self.assertFalse((self.out / "trajectory.csv").exists())

    def test_wrong_version_names_binary_and_version(self):
        os.environ["LAMMPS_BIN"] = fake_binary(self.tmp.name, "echo 'LAMMPS (2 Aug 2023)' > log.txt\nexit 0\n")
        with self.assertRaises(HarnessError) as ctx:
            run_reference.run(CASE, "lammps", ["contact.tangential=lammps_mindlin"], self.out, quiet=True)
        msg = str(ctx.exception)
        self.assertIn("wrong version", msg)
        self.assertIn(os.environ["LAMMPS_BIN"], msg)
        self.assertIn("LAMMPS (2 Aug 2023)", msg)
        self.assertIn("LAMMPS (29 Sep 2021", msg)

    def test_signal_is_named(self):
        os.environ["LAMMPS_BIN"] = fake_binary(self.tmp.name, "echo 'LAMMPS (29 Sep 2021)' > log.txt\n"
                                                              "kill -SEGV $$\n")
        with self.assertRaises(HarnessError) as ctx:
            run_reference.run(CASE, "lammps", ["contact.tangential=lammps_mindlin"], self.out, quiet=True)
        msg = str(ctx.exception)
        self.assertIn("SIGSEGV", msg)
        self.assertIn("LAMMPS (29 Sep 2021)", msg)

    def test_hang_is_stopped_at_the_timeout_with_the_log_tail(self):
        os.environ["LIGGGHTS_BIN"] = fake_binary(self.tmp.name, "echo 'LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0)' "
                                                                "> log.txt\necho 'Step 100 hanging' >> log.txt\n"
                                                                "sleep 60 & wait\n")
        code_runner.set_timeout(1.0)
        t0 = time.perf_counter()
        with self.assertRaises(HarnessError) as ctx:
            run_reference.run(CASE, "liggghts", ["contact.tangential=liggghts_history"], self.out, quiet=True)
        self.assertLess(time.perf_counter() - t0, 20.0)
        msg = str(ctx.exception)
        self.assertIn("timed out", msg)
        self.assertIn("after 1 s", msg)
        self.assertIn("Step 100 hanging", msg)

    def test_timeout_default_is_stated(self):
        os.environ.pop(code_runner.TIMEOUT_ENV, None)
        self.assertEqual(code_runner.timeout_seconds(), code_runner.DEFAULT_TIMEOUT)
        os.environ[code_runner.TIMEOUT_ENV] = "abc"
        with self.assertRaises(HarnessError):
            code_runner.timeout_seconds()


if __name__ == "__main__":
    unittest.main()
