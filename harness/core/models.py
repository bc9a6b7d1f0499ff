"""The registry of tangential models, as the native code defines it (model/engine/model_registry.h).

`demv models --json` prints it: a JSON array, one object per tangential model,

    {"name": "liggghts_history", "description": "...", "history_size": 3,
     "friction_limit": "mu |F_n|", "coulomb_check": "elastic", "arms": "liggghts",
     "offered_by": {"liggghts": ["hertz", "hooke"]}}

`offered_by` maps a reference code to the normal laws with which it offers the
model (a code that is absent, or has no laws, does not offer it); `requires`
maps a code and a normal law to the contact fields a case must give for the
code to express the model (e.g. LAMMPS linear_history with hertz needs the
constant `kt`). The harness
and the reference adapters hold no list of models or offers of their own: they
ask this module, which runs `demv models --json` once per process, when first
asked.
"""
import json
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

from harness.core import demv
from harness.core.errors import HarnessError

#: the codes the harness runs: the native runner and the reference codes it has adapters for (reference/)
REFERENCE_CODES = ("liggghts", "lammps")
CODES = ("native",) + REFERENCE_CODES
#: the fields every entry has
FIELDS = ("name", "description", "history_size", "friction_limit", "coulomb_check", "arms", "offered_by")
#: friction_limit of a model without tangential force
NO_FRICTION = "none"


@dataclass(frozen=True)
class Model:
    name: str
    description: str
    history_size: int
    friction_limit: str                      # F_lim as a formula, e.g. "mu max(F_n, 0)", "mu |F_n|", "none"
    coulomb_check: str                       # which force the limit is checked on
    arms: str                                # contact-arm convention
    offered_by: Dict[str, Tuple[str, ...]]   # reference code -> normal laws it offers the model with
    requires: Dict[str, Dict[str, Tuple[str, ...]]] = None  # code -> normal law -> contact fields needed

    def missing_fields(self, code: str, pair) -> Tuple[str, ...]:
        """The contact fields `pair` (a resolved PairParameters) lacks for `code` to run the model."""
        if pair is None or isinstance(pair, str):
            return ()
        need = (self.requires or {}).get(code, {}).get(pair.normal, ())
        return tuple(f for f in need if getattr(pair, f, None) is None)

    def offered(self, code: str, normal=None) -> bool:
        """Whether `code` offers the model; `normal` is the normal law, or the case's PairParameters (then the
        fields the code needs must be given too). Native always does."""
        if code == "native":
            return True
        laws = self.offered_by.get(code, ())
        law = getattr(normal, "normal", normal)
        return bool(laws) and (law is None or law in laws) and not self.missing_fields(code, normal)

    @property
    def native_only(self) -> bool:
        """No reference code offers it: one of the project's own models."""
        return not any(self.offered_by.values())

    @property
    def tangential_force(self) -> bool:
        return self.friction_limit != NO_FRICTION


def parse(text: str) -> List[Model]:
    """The registry from the text `demv models --json` printed; a malformed one is a HarnessError."""
    try:
        doc = json.loads(text)
    except ValueError as e:
        raise HarnessError(f"`demv models --json` printed no JSON ({e}; first line: "
                           f"{text.strip().splitlines()[0] if text.strip() else 'nothing'!r}): "
                           "the build is older than the harness, rebuild the project (README.md)") from None
    if not isinstance(doc, list) or not doc:
        raise HarnessError("`demv models --json` printed no array of models")
    out = []
    for k, m in enumerate(doc):
        missing = [f for f in FIELDS if not isinstance(m, dict) or f not in m]
        if missing:
            raise HarnessError(f"`demv models --json`: model {k} has no {', '.join(missing)}")
        offers = m["offered_by"] or {}
        if not isinstance(offers, dict) or not all(isinstance(v, list) for v in offers.values()):
            raise HarnessError(f"`demv models --json`: offered_by of {m['name']} is not a map of code to normal laws")
        requires = m.get("requires") or {}
        out.append(Model(str(m["name"]), str(m["description"]), int(m["history_size"]), str(m["friction_limit"]),
                         str(m["coulomb_check"]), str(m["arms"]),
                         {str(c): tuple(str(n) for n in laws) for c, laws in offers.items()},
                         {str(c): {str(n): tuple(str(f) for f in fields) for n, fields in by_law.items()}
                          for c, by_law in requires.items()}))
    return out


_registry: Optional[List[Model]] = None


def models() -> List[Model]:
    """Every tangential model, in the native code's order (read from demv once per process)."""
    global _registry
    if _registry is None:
        _registry = parse(demv.call(["models", "--json"], "the registry of tangential models"))
    return _registry


def names() -> List[str]:
    return [m.name for m in models()]


def model(name: str) -> Model:
    for m in models():
        if m.name == name:
            return m
    raise HarnessError(f"unknown tangential model '{name}' (valid: {', '.join(names())})")


def offered(code: str, normal) -> List[str]:
    """The models `code` runs with the normal law `normal`, or for the case's PairParameters `normal` (then
    with the contact fields it gives; native: every model)."""
    return [m.name for m in models() if m.offered(code, normal)]


def offer_problem(code: str, name: str, normal) -> Optional[str]:
    """None when `code` runs the model `name` with the normal law `normal` (or the case's PairParameters),
    else why not."""
    m = next((m for m in models() if m.name == name), None)
    if m is None:
        return f"the native runner has no model {name}"
    if m.offered(code, normal):
        return None
    laws = m.offered_by.get(code, ())
    law = getattr(normal, "normal", normal)
    if not laws:
        return f"{code} does not offer {name}"
    if law in laws:
        missing = m.missing_fields(code, normal)
        return (f"{code} runs {name} with normal: {law} only when the case gives "
                + ", ".join(f"contact.{f}" for f in missing))
    return f"{code} offers {name} only with normal: {', '.join(laws)} (the case has {law})"
