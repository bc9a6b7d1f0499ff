"""Every harness sub-command has a description and every argument a help text; `demv COMMAND --help`
answers for every command (and does not take --help for a file name)."""
import argparse
import contextlib
import io
import subprocess
import unittest

from harness.commands.cli import build_parser, main
from harness.core import paths


class HarnessHelp(unittest.TestCase):
    def test_every_subcommand_and_argument_is_described(self):
        parser = build_parser()
        sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
        self.assertGreater(len(sub.choices), 10)
        for name, p in sub.choices.items():
            with self.subTest(command=name):
                self.assertTrue((p.description or "").strip(), f"harness {name} has no description")
                for a in p._actions:
                    if isinstance(a, argparse._HelpAction):
                        continue
                    self.assertTrue((a.help or "").strip(), f"harness {name}: argument {a.dest} has no help")


class MissingCaseFile(unittest.TestCase):
    def test_every_command_names_a_missing_case_file(self):
        missing = "/nonexistent/dir/no_case.yaml"
        for argv in (["verify", missing], ["run", missing, "--out", "/tmp/unused"], ["compare", missing, "--out", "/tmp/u"],
                     ["replicas", missing], ["baseline", "--update", missing], ["report", missing], ["list-tests", missing]):
            with self.subTest(argv=argv):
                err = io.StringIO()
                with contextlib.redirect_stderr(err):
                    code = main(argv)
                self.assertEqual(code, 1)
                self.assertIn(f"{missing}: no such case file", err.getvalue())


class DemvHelp(unittest.TestCase):
    def test_every_command_answers_help(self):
        demv = str(paths.BUILD / "bin" / "demv")
        for cmd in ("run", "suite", "resolve", "models", "replay", "law"):
            with self.subTest(command=cmd):
                p = subprocess.run([demv, cmd, "--help"], capture_output=True, text=True, timeout=30)
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertIn(cmd, p.stdout)
                self.assertNotIn("cannot open", p.stdout + p.stderr)


if __name__ == "__main__":
    unittest.main()
