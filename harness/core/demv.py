"""Calling the native runner (paths.DEMV, i.e. build/bin/demv or DEMV_BIN), and its `demv law` queries
(model/app/law_query.h): the kernel's laws for given parameters and states, so that the harness and the
adapters use the kernel's formulas rather than copies of them."""
import json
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


def _pair_object(pair):
    """The pair as `demv law` reads it: a resolved_case.PairParameters, or the pair object exactly as
    `demv resolve` prints it under "pairs" (a dict)."""
    if isinstance(pair, dict):
        return pair
    return {"normal": pair.normal, "damping": pair.damping, "kn": pair.kn, "youngs_eff": pair.youngs_eff,
            "shear_eff": pair.shear_eff, "beta": pair.beta,
            "damping_coefficient_applied": pair.damping_coefficient, "kt_over_kn": pair.kt_over_kn, "kt": pair.kt,
            "tangential_damping_ratio": pair.tangential_damping_ratio, "limit_force": pair.limit_force}


def normal_law(pair, queries):
    """The kernel's normal slot for `pair` (a resolved_case.PairParameters, or a pair object of `demv
    resolve`) at each query (overlap, r_eff, m_eff, vn): `demv law` (model/app/law_query.h). Returns
    LawResults (kt and gamma_t are the Mindlin-type stiffness of tangential_stiffness.h)."""
    body = {"pair": _pair_object(pair), "queries": [[float(q) for q in query] for query in queries]}
    out = call_with_input(["law"], json.dumps(body), what="the normal law")
    return [LawResult(r) for r in json.loads(out, parse_int=float)]  # "-0" is -0.0


def effective(items):
    """R* and m* as the kernel mixes them (model/kernel/materials.h), one (r_eff, m_eff) per item:
    (R_i, m_i, R_j, m_j) for two particles, (R_i, m_i) for a particle on a wall. One `demv law` call."""
    items = [[float(v) for v in item] for item in items]
    if not items:
        return []
    out = call_with_input(["law"], json.dumps({"effective": items}), what="R* and m* (demv law)")
    return [(r["r_eff"], r["m_eff"]) for r in json.loads(out, parse_int=float)["effective"]]


def friction_limit(model, mu, fn):
    """F_lim of the tangential model `model` (its friction_limit_of, model/kernel/model_info.h) at each normal
    force of `fn` (a sequence), for friction coefficient mu. One `demv law` call."""
    fn = [float(v) for v in fn]
    if not fn:
        return []
    body = {"friction_limit": {"model": model, "mu": float(mu), "fn": fn}}
    out = call_with_input(["law"], json.dumps(body), what="the friction limit (demv law)")
    return json.loads(out, parse_int=float)["friction_limit"]
