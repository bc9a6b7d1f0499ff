"""The LIGGGHTS adapter is generic (model/liggghts/tangential_model_demv.h), on one case:

1. stock against plugin: every registry model LIGGGHTS has a stock keyword for (liggghts_history:
   `tangential history`) against the same model through the plugin (`tangential demv/NAME`, the kernel's
   replica of it inside LIGGGHTS): positions, velocities, spins, every energy.csv column and the contact
   forces to STOCK_TOLERANCE, and the same contact steps (harness/analysis/diff.py, the one comparator);
2. plugin against native: every model of the registry the plugin runs with the case's normal law
   (`demv models --json` plugin.normal_laws, read now: a model added to model/kernel/tangential_models.txt
   is covered with no other file touched), `tangential demv/NAME` against native NAME, to the case's
   cross-code tolerance (oracles.cross_code.tolerance, default 1e-9), as `harness replicas
   --every-plugin-model --check` does.

usage: plugin_generic.py CASE.yaml [--out DIR]     exit 1 when a number misses its tolerance
"""
import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))

from harness.analysis.diff import diff_runs, replica_verdicts  # noqa: E402
from harness.commands.replicas_command import agreement  # noqa: E402
from harness.core import models as registry  # noqa: E402
from harness.core import resolved_case  # noqa: E402
from harness.core.runs import load_run  # noqa: E402
from harness.execution.execute import RunSpec, execute  # noqa: E402
from harness.verification.oracles import Replica, load_oracles  # noqa: E402
from reference.liggghts_mapping import STOCK_TANGENTIAL  # noqa: E402

#: stock LIGGGHTS against the kernel's replica of it inside LIGGGHTS: the same code around the same law
STOCK_TOLERANCE = 1e-12


def _numbers(d):
    return (f"x {d['max_rel_x']:.2e}  v {d['max_rel_v']:.2e}  w {d['max_rel_w']:.2e}  "
            f"energy {d.get('max_rel_energy', float('nan')):.2e}  force {d.get('max_rel_force', float('nan')):.2e}  "
            f"contact steps {'equal' if d['contact_steps_equal'] else 'DIFFER'}")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case", type=Path)
    p.add_argument("--out", type=Path, help="keep the runs here")
    args = p.parse_args(argv)
    failures = []
    tolerance = load_oracles(args.case).replica_tolerance
    pair = resolved_case.resolve(args.case, []).pair(0, 0)
    with tempfile.TemporaryDirectory(prefix="demv_plugin_generic_") as tmp:
        out = args.out or Path(tmp)
        stock = [m for m in registry.models() if m.keyword("liggghts") in STOCK_TANGENTIAL and m.plugin_offers(pair)]
        for m in stock:
            a, b = RunSpec("liggghts", m.name), RunSpec("liggghts", m.name, plugin=True)
            runs = [load_run(execute(args.case, s, [], out / s.dirname), label=s.label) for s in (a, b)]
            d = diff_runs(*runs)
            print(f"{args.case.stem}: {a.label} ({m.keyword('liggghts')}) vs {b.label}: {_numbers(d)}")
            failures += [f"{a.label} vs {b.label}: {q} = {v:.3e} (tolerance {STOCK_TOLERANCE:g})"
                         for q, v, ok in replica_verdicts(d, STOCK_TOLERANCE) if not ok]
        models = registry.plugin_models(pair)
        print(f"{args.case.stem}: the plugin runs {len(models)} models with normal: {pair.normal}: {', '.join(models)}")
        for name in models:
            rep = Replica(registry.PLUGIN_CODE, name, plugin=True)
            row, failed = agreement(args.case, rep, out, tolerance)
            print(f"{args.case.stem}: native:{name} vs {rep.label}: x {row['x']:.2e}  v {row['v']:.2e}  "
                  f"w {row['w']:.2e}  energy {row['max_rel_err_energy'] or 0.0:.2e}  "
                  f"force {row['max_rel_err_force'] or 0.0:.2e}  contact steps "
                  f"{'equal' if row['contact_steps_equal'] else 'DIFFER'}")
            failures += [f"native:{name} vs {rep.label}: {f}" for f in failed]
    for f in failures:
        print(f"FAIL {args.case.stem} {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
