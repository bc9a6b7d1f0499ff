"""The numbers a reader scans, per case and run: the verdict, the energy the run
creates or loses without a mechanism, and how closely each reference code
agrees with its native replica. Computed once per case and shared by the key
findings, the matrices and the case sections.

Verdicts (cases/*.yaml `oracles`, harness/verification/checks.py):
  pass           every oracle of the case that applies to the run holds
  known          an oracle fails as the case declares (a documented deviation)
  FAIL           an oracle fails, or a known deviation no longer deviates
  baseline only  the case has no oracle for this run: it is checked only
                 against its stored baseline (cases/baselines/)
  ERROR          the run did not complete (the message says why)
"""
from dataclasses import dataclass, field

from harness.analysis.diff import diff_runs
from harness.core import models as registry
from harness.verification.numbers import energy_numbers

#: replica agreement: the largest of these relative errors of a reference run against its native replica
REPLICA_KEYS = ("max_rel_x", "max_rel_v", "max_rel_w", "max_rel_energy", "max_rel_force")


@dataclass
class RunDigest:
    verdict: str
    max_abs_residual: float = float("nan")     # max_t |residual| / E0
    final_residual: float = float("nan")       # residual(t_end) / E0 (> 0 created, < 0 lost)
    lost_at_separation: float = float("nan")   # / E0
    error: str = ""


@dataclass
class CaseDigest:
    case: str
    runs: dict = field(default_factory=dict)        # label -> RunDigest
    replica: dict = field(default_factory=dict)     # reference label -> (largest error, which quantity)
    diffs: dict = field(default_factory=dict)       # (a, b) -> diff_runs dict


def verdict_of(result, label):
    mine = [c for c in result.checks if c.run == label]
    if any(not c.ok for c in mine):
        return "FAIL"
    if any(c.known_deviation and not c.passed for c in mine):
        return "known"
    return "pass" if mine else "baseline only"


def comparison_pairs(labels):
    """(native replica, reference run) for every reference run with a replica; then native:proposed
    against every other run."""
    pairs = []
    for label in labels:
        name = registry.parse_run_name(label)
        code, model = name.code, name.model
        if code != "native" and f"native:{model}" in labels:
            pairs.append((f"native:{model}", label))
    # a role, not a per-model table: proposed is the model this project verifies (README.md), so every run is
    # also compared with it
    if "native:proposed" in labels:
        pairs += [("native:proposed", label) for label in labels if label != "native:proposed"]
    return pairs


def digest(result):
    d = CaseDigest(result.case.stem)
    ok = {k: v for k, v in result.runs.items() if not isinstance(v, str)}
    for label, run in result.runs.items():
        if isinstance(run, str):
            d.runs[label] = RunDigest("ERROR", error=run.splitlines()[0][:200] if run else "failed")
            continue
        e = energy_numbers(run)
        d.runs[label] = RunDigest(verdict_of(result, label), e.get("max_abs_residual_over_E0", float("nan")),
                                  e.get("final_residual_over_E0", float("nan")),
                                  e.get("lost_at_separation_over_E0", float("nan")))
    for a, b in comparison_pairs(list(ok)):
        d.diffs[(a, b)] = diff_runs(ok[a], ok[b])
        if not b.startswith("native:") and a == f"native:{b.split(':', 1)[1]}":
            errs = [(float(d.diffs[(a, b)][k]), k) for k in REPLICA_KEYS if d.diffs[(a, b)].get(k) is not None]
            d.replica[b] = max(errs) if errs else (float("nan"), "")
    return d
