"""What a case is checked against: its `oracles` section (cases/README.md).

    oracles:
      analytical: [hertz_normal_impact | linear_normal_impact | rigid_body_sliding
                   | stick_tangential_restitution | belt_rolling | approaching_wall_restitution, ...]
      analytical_tolerance: 0.005          # relative, default per oracle
      analytical_models: [proposed, ...]   # the models the analytical oracles apply to (default: every one)
      energy_closure: {models: [proposed], max_residual: 1.0e-4}
      cross_code:
        tolerance: 1.0e-9                  # replica vs reference code: x, v, w, energy, forces
        replicas: [liggghts:liggghts_history, lammps:lammps_mindlin, ...]   # liggghts:demv/NAME: the plugin
      known_deviations:                    # checks that fail for a stated physical reason
        - {oracle: rigid_body_sliding, run: native:proposed, quantity: spin, reason: "..."}

A known deviation is strict: it is reported with its reason, and it fails the
case once it no longer deviates (so that the entry is removed, not forgotten).

`demv` does not read this section; the harness reads it straight from the
file and rejects unknown keys, naming the file and the field.
"""
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from harness.core.errors import HarnessError
from harness.core.models import REFERENCE_CODES, RunName, parse_run_name

ANALYTICAL = ("hertz_normal_impact", "linear_normal_impact", "rigid_body_sliding", "stick_tangential_restitution",
              "belt_rolling", "approaching_wall_restitution")
DEFAULT_REPLICA_TOLERANCE = 1e-9
ORACLE_KEYS = ("analytical", "analytical_tolerance", "analytical_models", "energy_closure", "cross_code", "known_deviations")
DEVIATION_KEYS = ("oracle", "run", "quantity", "reason")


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
    energy_models: list = field(default_factory=list)
    max_residual: float = None
    replicas: list = field(default_factory=list)
    replica_tolerance: float = DEFAULT_REPLICA_TOLERANCE
    known_deviations: list = field(default_factory=list)  # dicts with DEVIATION_KEYS


def _fail(path, fld, problem):
    raise HarnessError(f"{path}: field 'oracles.{fld}': {problem}")


def _check_keys(path, where, d, allowed):
    if not isinstance(d, dict):
        _fail(path, where, f"must be a mapping with keys {', '.join(allowed)}")
    for k in d:
        if k not in allowed:
            _fail(path, f"{where}.{k}" if where else k, f"unknown field (valid: {', '.join(allowed)})")


def load_oracles(path) -> Oracles:
    path = Path(path)
    try:
        doc = yaml.safe_load(path.read_text())
    except yaml.YAMLError as e:
        raise HarnessError(f"{path}: malformed YAML: {e}")
    raw = (doc or {}).get("oracles") or {}
    o = Oracles()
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
    ec = raw.get("energy_closure")
    if ec:
        _check_keys(path, "energy_closure", ec, ("models", "max_residual"))
        o.energy_models = list(ec.get("models") or [])
        o.max_residual = float(ec["max_residual"]) if ec.get("max_residual") is not None else None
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
