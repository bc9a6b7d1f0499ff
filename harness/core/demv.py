"""Calling the native runner (paths.DEMV, i.e. build/bin/demv or DEMV_BIN)."""
import subprocess

from harness.core import paths
from harness.core.errors import HarnessError


def call(args, what="the harness"):
    """Runs `demv ARGS...`; returns its standard output. A missing binary or a non-zero exit (the
    message demv printed, e.g. a bad case) is a HarnessError; `what` says who needs the binary."""
    return call_with_input(args, None, what)


def call_with_input(args, text, what="the harness"):
    """`call` with `text` on demv's standard input."""
    if not paths.DEMV.exists():
        raise HarnessError(f"native runner {paths.DEMV} not found: build the project first (README.md); "
                           f"{what} needs it")
    proc = subprocess.run([str(paths.DEMV)] + [str(a) for a in args], capture_output=True, text=True, input=text)
    if proc.returncode != 0:
        raise HarnessError(proc.stderr.strip() or f"demv {args[0]} exited with {proc.returncode}")
    return proc.stdout


class LawResult:
    """One answer of `demv law`: a, kn, sn, f_elastic, f_damping, f_total, gamma_n, kt, gamma_t, potential."""

    def __init__(self, fields):
        self.__dict__.update(fields)


def normal_law(pair, queries):
    """The kernel's normal slot for `pair` (a resolved_case.PairParameters) at each query
    (overlap, r_eff, m_eff, vn): `demv law` (model/app/law_query.h). Returns LawResults."""
    import json

    body = {"pair": {"normal": pair.normal, "damping": pair.damping, "kn": pair.kn, "youngs_eff": pair.youngs_eff,
                     "shear_eff": pair.shear_eff, "beta": pair.beta,
                     "damping_coefficient_applied": pair.damping_coefficient, "kt_over_kn": pair.kt_over_kn, "kt": pair.kt,
                     "tangential_damping_ratio": pair.tangential_damping_ratio, "limit_force": pair.limit_force},
            "queries": [[float(q) for q in query] for query in queries]}
    out = call_with_input(["law"], json.dumps(body), what="the normal law")
    return [LawResult(r) for r in json.loads(out)]
