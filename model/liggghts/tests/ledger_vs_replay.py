"""The plugin's own energy ledger (its per-atom `demv_*` vectors, summed in the
LIGGGHTS log) against the native contact book on the same run (the replay's
energy.csv, model/engine/contact_book.h).

    /usr/bin/python3 model/liggghts/tests/ledger_vs_replay.py CASE.yaml [--set KEY=VALUE ...] [--tolerance 1e-12]

Runs `harness run CASE --code liggghts --set contact.tangential=proposed` with the
LIGGGHTS run kept, reads the thermo lines of its log (c_demvledger[1..10], every
tenth of the run; reference/liggghts_input.py) and compares each term with
energy.csv, relative to |E0|: pe_normal, pe_tangential, coupling, diss_friction,
lost_at_separation, pe_rolling, epsd2's diss_rolling and work_by_walls (0 with walls
at rest, the belt's work on a belt: the wall's power F . U is a full-step value, booked
at the evaluation) at the same step; diss_normal, diss_tangential and cdt's
diss_rolling, which the plugin books one step late (model/liggghts/README.md), with
the step before.
Exit 0 when every difference is within --tolerance.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd

from thermo_log import thermo_table

REPO = Path(__file__).resolve().parents[3]
TERMS = ["pe_normal", "pe_tangential", "coupling", "diss_normal", "diss_tangential", "diss_friction",
         "lost_at_separation", "diss_rolling", "pe_rolling", "work_by_walls"]
LATE = {"diss_normal", "diss_tangential"}
#: the rolling model whose diss_rolling the plugin books one step late too (its power at the full steps)
LATE_ROLLING = {"cdt"}


def rolling_of(case, overrides):
    """contact.rolling of the case file, or of a --set."""
    import yaml
    rolling = (yaml.safe_load(case.read_text()).get("contact") or {}).get("rolling", "none")
    for o in overrides:
        key, _, value = o.partition("=")
        if key == "contact.rolling":
            rolling = value
    return rolling


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", type=Path)
    ap.add_argument("--set", action="append", default=[], dest="overrides")
    ap.add_argument("--tolerance", type=float, default=1e-12)
    args = ap.parse_args()
    harness = Path(os.environ.get("DEMV_BUILD_DIR", REPO / "build")) / "bin" / "harness"
    with tempfile.TemporaryDirectory(prefix="demv_ledger_") as tmp:
        out = Path(tmp) / "run"
        # every step in energy.csv: the late terms are compared with the step before the thermo step
        cmd = [str(harness), "run", str(args.case), "--code", "liggghts", "--set", "contact.tangential=proposed",
               "--set", "output.every=1", "--out", str(out)] + [x for o in args.overrides for x in ("--set", o)]
        env = dict(os.environ, DEMV_KEEP_REFERENCE_RUN="1")
        env.pop("DEMV_REFERENCE_CACHE", None)
        proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if proc.returncode != 0:
            sys.exit(f"harness run failed:\n{proc.stdout[-3000:]}")
        m = re.search(r"kept in (\S+)", proc.stdout)
        if not m:
            sys.exit(f"no kept LIGGGHTS run named in:\n{proc.stdout[-2000:]}")
        work = Path(m.group(1).rstrip(")"))
        log = (work / "log.txt").read_text().splitlines()
        rows = thermo_table(log)[1]  # by position: step atoms ke demvledger[1..]
        energy = pd.read_csv(out / "energy.csv", float_precision="round_trip").set_index("step")
        e0 = abs(float(energy["total"].iloc[0])) or 1.0
        worst = {t: (0.0, 0) for t in TERMS}
        late = LATE | ({"diss_rolling"} if rolling_of(args.case, args.overrides) in LATE_ROLLING else set())
        for r in rows:
            step = int(r[0])
            for k, t in enumerate(TERMS):
                ref_step = step - 1 if t in late and step > 0 else step
                err = abs(r[3 + k] - float(energy.loc[ref_step, t])) / e0
                if err > worst[t][0]:
                    worst[t] = (err, step)
        subprocess.run(["rm", "-rf", str(work)])
    print(f"{args.case.name} {' '.join(args.overrides)}: plugin ledger against the native book, "
          f"{len(rows)} thermo steps, max |difference| / |E0|:")
    failed = False
    for t in TERMS:
        err, step = worst[t]
        ok = err <= args.tolerance
        failed |= not ok
        print(f"  {t:<20} {err:.2e}" + (f" (step {step})" if err > 0 else "") + ("" if ok else "  FAIL"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
