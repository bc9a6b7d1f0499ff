"""Command line of the harness: one sub-command per module."""
import argparse
import sys

from harness.commands import (baseline_command, bench_command, cases_command, compare_command, diff_command,
                              family_command, list_tests_command, replicas_command, report_command, run_command,
                              stability_command, sweep_command, verify_command)
from harness.core.errors import HarnessError


def build_parser():
    parser = argparse.ArgumentParser(prog="harness", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    run_command.register(sub)
    replicas_command.register(sub)
    list_tests_command.register(sub)
    verify_command.register(sub)
    baseline_command.register(sub)
    report_command.register(sub)
    compare_command.register(sub)
    sweep_command.register(sub)
    stability_command.register(sub)
    bench_command.register(sub)
    diff_command.register(sub)
    cases_command.register(sub)
    family_command.register(sub)
    return parser


def check_case_paths(args):
    """Every case file named on the command line exists (a HarnessError naming the first that does not)."""
    for name in ("case", "cases"):
        value = getattr(args, name, None)
        for path in value if isinstance(value, list) else [value] if value is not None else []:
            if not path.is_file():
                raise HarnessError(f"{path}: no such case file")


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        check_case_paths(args)
        return args.func(args)
    except HarnessError as e:
        print(f"harness: {e}", file=sys.stderr)
        return 1
