"""What a case is checked against: its `oracles` section (cases/README.md).

    oracles:
      analytical: [hertz_normal_impact | linear_normal_impact | rigid_body_sliding
                   | stick_tangential_restitution | belt_rolling | approaching_wall_restitution
                   | rolling_stop, ...]
      analytical_tolerance: 0.005          # relative, default per oracle
      analytical_models: [proposed, ...]   # the models the analytical oracles apply to (default: every one)
      energy_closure:                      # applies to every closes_ledger model; the section may be left out
        max_residual: 1.0e-4               # max |residual| / |E0|; default DEFAULT_MAX_RESIDUAL
        except:                            # the models it does not hold for here, each with its reason
          - {model: NAME, reason: "..."}
      cross_code:
        tolerance: 1.0e-9                  # replica vs reference code: x, v, w, energy, forces
        replicas: [liggghts:liggghts_history, lammps:lammps_mindlin, ...]   # liggghts:demv/NAME: the plugin
      known_deviations:                    # checks that fail for a stated physical reason
        - {oracle: rigid_body_sliding, run: native:proposed, quantity: spin, reason: "..."}

A known deviation is strict: it is reported with its reason, and it fails the
case once it no longer deviates (so that the entry is removed, not forgotten).

The energy-closure oracle applies by the registry, not by the case: on every
case, to every native model whose registry entry says `closes_ledger: true`
(`demv models --json`, harness/core/models.py), at the case's max_residual, or
at DEFAULT_MAX_RESIDUAL when the case has no energy_closure section or gives
none (so a new model that closes the ledger is energy-checked everywhere
without a case being touched). An exception is strict as a known deviation is:
its model is still checked, the failure is reported with the reason, and a
model that closes after all fails the case (remove the exception); an exception
for a model the registry does not know, or one that does not close the ledger
by design, is refused when the case is verified. The old form, a list of
`models`, is refused with the new form in the message.

`demv` does not read this section; the harness reads it straight from the
file and rejects unknown keys, naming the file and the field.
"""
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from harness.core.errors import HarnessError
from harness.core.models import REFERENCE_CODES, RunName, parse_run_name

ANALYTICAL = ("hertz_normal_impact", "linear_normal_impact", "rigid_body_sliding", "stick_tangential_restitution",
              "belt_rolling", "approaching_wall_restitution", "rolling_stop")
DEFAULT_REPLICA_TOLERANCE = 1e-9
ORACLE_KEYS = ("analytical", "analytical_tolerance", "analytical_models", "energy_closure", "cross_code", "known_deviations")
DEVIATION_KEYS = ("oracle", "run", "quantity", "reason")
ENERGY_KEYS = ("max_residual", "except")
EXCEPTION_KEYS = ("model", "reason")
#: max |residual| / |E0| of the energy-closure oracle where the case gives none (or has no energy_closure section)
DEFAULT_MAX_RESIDUAL = 1e-4


@dataclass
class Replica:
    code: str
    model: str
    plugin: bool = False  # liggghts:demv/MODEL: the model through the LIGGGHTS plugin (model/liggghts)

    @property
    def label(self):
        return RunName(self.code, self.model, self.plugin).label

    @classmethod
    def parse(cls, text):
        """CODE:MODEL or liggghts:demv/MODEL (a HarnessError otherwise)."""
        n = parse_run_name(text)
        if n.code not in REFERENCE_CODES:
            raise HarnessError(f"'{text}' is not CODE:MODEL with CODE one of {', '.join(REFERENCE_CODES)}")
        return cls(n.code, n.model, n.plugin)


@dataclass
class Oracles:
    analytical: list = field(default_factory=list)
    analytical_tolerance: float = None
    analytical_models: list = None  # None: every run's model
    max_residual: float = DEFAULT_MAX_RESIDUAL  # of the energy-closure oracle
    energy_exceptions: dict = field(default_factory=dict)  # model -> reason: the closes_ledger models it fails
    replicas: list = field(default_factory=list)
    replica_tolerance: float = DEFAULT_REPLICA_TOLERANCE
    known_deviations: list = field(default_factory=list)  # dicts with DEVIATION_KEYS
    path: Path = None  # the case file, named by the errors found when the oracles are applied

    def energy_models(self, models):
        """The models of `models` (registry Models) the energy-closure oracle applies to: every one that closes
        the ledger by design, exceptions included (they are checked too, as known deviations). An exception
        naming a model not among `models`, or one that does not close the ledger, is a HarnessError naming
        the file and the field."""
        by_name = {m.name: m for m in models}
        for k, name in enumerate(self.energy_exceptions):
            where = f"energy_closure.except.{k}.model"
            if name not in by_name:
                _fail(self.path, where, f"unknown tangential model '{name}' (valid: {', '.join(by_name)})")
            if not by_name[name].closes_ledger:
                _fail(self.path, where, f"'{name}' does not close the ledger by design (its registry entry says "
                                        "closes_ledger: false), so the oracle does not apply to it: remove the "
                                        "exception")
        return [m.name for m in models if m.closes_ledger]


def _fail(path, fld, problem):
    raise HarnessError(f"{path}: field 'oracles.{fld}': {problem}")


def _check_keys(path, where, d, allowed):
    if not isinstance(d, dict):
        _fail(path, where, f"must be a mapping with keys {', '.join(allowed)}")
    for k in d:
        if k not in allowed:
            _fail(path, f"{where}.{k}" if where else k, f"unknown field (valid: {', '.join(allowed)})")


def _energy_closure(path, ec, o):
    """energy_closure: {max_residual, except: [{model, reason}, ...]} into o (absent: the defaults)."""
    if ec is None:
        return
    if isinstance(ec, dict) and "models" in ec:
        _fail(path, "energy_closure.models", "the oracle applies to every model whose registry entry says "
                                             "closes_ledger: true; a case lists only its exceptions, each with its "
                                             "reason: energy_closure: {max_residual: 1.0e-4, except: [{model: NAME, "
                                             "reason: \"...\"}]} (cases/README.md)")
    _check_keys(path, "energy_closure", ec, ENERGY_KEYS)
    if ec.get("max_residual") is not None:
        try:
            o.max_residual = float(ec["max_residual"])
        except (TypeError, ValueError):
            o.max_residual = float("nan")
        if not 0 < o.max_residual < float("inf"):
            _fail(path, "energy_closure.max_residual", f"{ec['max_residual']!r} must be a number in (0, inf)")
    exceptions = ec.get("except")
    if exceptions is None:
        return
    if not isinstance(exceptions, list):
        _fail(path, "energy_closure.except", "must be a list of {model: NAME, reason: \"...\"}")
    for k, item in enumerate(exceptions):
        where = f"energy_closure.except.{k}"
        _check_keys(path, where, item, EXCEPTION_KEYS)
        missing = [key for key in EXCEPTION_KEYS if not item.get(key)]
        if missing:
            _fail(path, where, f"missing {', '.join(missing)} (every exception states its reason)")
        name = str(item["model"])
        if name in o.energy_exceptions:
            _fail(path, f"{where}.model", f"'{name}' is excepted twice")
        o.energy_exceptions[name] = str(item["reason"])


def load_oracles(path) -> Oracles:
    path = Path(path)
    try:
        doc = yaml.safe_load(path.read_text())
    except yaml.YAMLError as e:
        raise HarnessError(f"{path}: malformed YAML: {e}")
    raw = (doc or {}).get("oracles") or {}
    o = Oracles(path=path)
    if not raw:
        return o
    _check_keys(path, "", raw, ORACLE_KEYS)
    for name in raw.get("analytical") or []:
        if name not in ANALYTICAL:
            _fail(path, "analytical", f"unknown oracle '{name}' (valid: {', '.join(ANALYTICAL)})")
        o.analytical.append(name)
    if raw.get("analytical_tolerance") is not None:
        o.analytical_tolerance = float(raw["analytical_tolerance"])
    if raw.get("analytical_models") is not None:
        if not isinstance(raw["analytical_models"], list) or not raw["analytical_models"]:
            _fail(path, "analytical_models", "must be a non-empty list of model names")
        o.analytical_models = [str(m) for m in raw["analytical_models"]]
    _energy_closure(path, raw.get("energy_closure"), o)
    cc = raw.get("cross_code")
    if cc:
        _check_keys(path, "cross_code", cc, ("tolerance", "replicas"))
        if cc.get("tolerance") is not None:
            o.replica_tolerance = float(cc["tolerance"])
            if not o.replica_tolerance > 0:
                _fail(path, "cross_code.tolerance", "must be in (0, inf)")
        for item in cc.get("replicas") or []:
            try:
                o.replicas.append(Replica.parse(item))
            except HarnessError:
                _fail(path, "cross_code.replicas", f"'{item}' is not CODE:MODEL with CODE one of "
                                                   f"{', '.join(REFERENCE_CODES)} (or liggghts:demv/MODEL, the "
                                                   "model through the LIGGGHTS plugin)")
    for k, dev in enumerate(raw.get("known_deviations") or []):
        _check_keys(path, f"known_deviations.{k}", dev, DEVIATION_KEYS)
        missing = [key for key in DEVIATION_KEYS if not dev.get(key)]
        if missing:
            _fail(path, f"known_deviations.{k}", f"missing {', '.join(missing)}")
        o.known_deviations.append({key: str(dev[key]) for key in DEVIATION_KEYS})
    return o
