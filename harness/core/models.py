"""The registry of tangential models, as the native code defines it (model/engine/model_registry.h).

`demv models --json` prints it: a JSON array, one object per tangential model, every word of it
a static member of the model's header (model/kernel/model_info.h):

    {"name": "liggghts_history", "description": "...", "history_size": 3, "history": "shear displacement s",
     "history_layout": [{"name": "s", "kind": "shear_displacement", "size": 3}],
     "friction_limit": "mu |F_n|", "coulomb_check": "elastic", "coulomb_checks": [], "arms": "liggghts",
     "closes_ledger": false, "fields": ["friction", "kt_over_kn", "tangential_damping_ratio"],
     "offered_by": {"liggghts": ["hertz", "hooke"]}, "keywords": {"liggghts": "history"},
     "requires": {"liggghts": {"hertz": [], "hooke": []}},
     "plugin": {"keyword": "demv/liggghts_history", "normal_laws": ["hertz", "hooke"]}}

`offered_by` maps a reference code to the normal laws with which it offers the
model (a code that is absent, or has no laws, does not offer it) and `keywords`
to the code's keyword for it; `requires` maps a code and a normal law to the
contact fields a case must give for the code to express the model (e.g. LAMMPS
linear_history with hertz needs the constant `kt`). `plugin` is the model inside
LIGGGHTS through the project's plugin (model/liggghts: `tangential demv/NAME`,
with the normal laws whose k_t LIGGGHTS computes as the model does).
`coulomb_checks` are the values contact.coulomb_check takes with the model ([]:
its one check, `coulomb_check`); `fields` the contact fields it reads;
`closes_ledger` whether it closes the energy ledger by design (MODEL.md §5.5).

The harness and the reference adapters hold no list of models, offers, keywords
or formulas of their own: they ask this module, which runs `demv models --json`
once per process, when first asked.
"""
import json
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

from harness.core import demv
from harness.core.errors import HarnessError

#: the codes the harness runs: the native runner and the reference codes it has adapters for (reference/)
REFERENCE_CODES = ("liggghts", "lammps")
CODES = ("native",) + REFERENCE_CODES
#: the fields every entry has
FIELDS = ("name", "description", "history_size", "history", "history_layout", "friction_limit", "coulomb_check",
          "coulomb_checks", "arms", "closes_ledger", "fields", "offered_by", "keywords", "plugin")
#: friction_limit of a model without tangential force
NO_FRICTION = "none"
#: the code the plugin (model/liggghts) puts every model into, and its name for model NAME: demv/NAME
#: (model_registry.h kPluginPrefix; parse checks every entry's plugin keyword against it)
PLUGIN_CODE = "liggghts"
PLUGIN_PREFIX = "demv/"


@dataclass(frozen=True)
class HistoryEntry:
    """One value or vector of a contact's history (model_info.h HistoryEntry)."""
    name: str
    kind: str   # elastic_force | shear_displacement | contact_radius
    size: int   # 3: a vector (changes sign with the pair's order), 1: a scalar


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
    history: str = ""                        # what the history holds, in words
    history_layout: Tuple[HistoryEntry, ...] = ()
    coulomb_checks: Tuple[str, ...] = ()     # the values contact.coulomb_check takes (): the one check)
    closes_ledger: bool = False
    fields: Tuple[str, ...] = ()             # the contact fields it reads
    keywords: Dict[str, str] = field(default_factory=dict)  # reference code -> its keyword for the model
    plugin_keyword: Optional[str] = None     # `tangential demv/NAME` of the LIGGGHTS plugin
    plugin_laws: Tuple[str, ...] = ()        # the normal laws the plugin runs it with
    index: int = 0                           # its position in the registry

    def missing_fields(self, code: str, pair) -> Tuple[str, ...]:
        """The contact fields `pair` (a resolved PairParameters) lacks for `code` to run the model."""
        if pair is None or isinstance(pair, str):
            return ()
        need = (self.requires or {}).get(code, {}).get(pair.normal, ())
        return tuple(f for f in need if getattr(pair, f, None) is None)

    def offered(self, code: str, normal=None) -> bool:
        """Whether `code` offers the model; `normal` is the normal law, or the case's PairParameters (then the
        fields the code needs must be given too). Native always does. The plugin's models are not counted
        here (plugin_offers): a code offers what its registry entry `offered_by` says."""
        if code == "native":
            return True
        laws = self.offered_by.get(code, ())
        law = getattr(normal, "normal", normal)
        return bool(laws) and (law is None or law in laws) and not self.missing_fields(code, normal)

    def plugin_offers(self, normal=None) -> bool:
        """Whether the LIGGGHTS plugin runs the model (`tangential demv/NAME`) with the normal law `normal`
        (or the case's PairParameters' law; None: with any)."""
        law = getattr(normal, "normal", normal)
        return bool(self.plugin_keyword) and (law is None or law in self.plugin_laws)

    def keyword(self, code: str) -> Optional[str]:
        """The code's keyword for the model (e.g. liggghts: history, lammps: mindlin/force), None without one."""
        return self.keywords.get(code)

    def reads(self, contact_field: str) -> bool:
        """Whether the model reads the contact field (contact.NAME), e.g. reads("coulomb_check")."""
        return contact_field in self.fields

    @property
    def coulomb_switch(self) -> bool:
        """The model takes the case's contact.coulomb_check (its coulomb_checks are not empty)."""
        return bool(self.coulomb_checks)

    def coulomb_check_for(self, case_check: Optional[str]) -> str:
        """The force the limit is checked on in a run of the model: the case's contact.coulomb_check where the
        model takes it (its first value when the case gives none), else the model's own."""
        if self.coulomb_switch:
            return case_check or self.coulomb_checks[0]
        return self.coulomb_check

    def history_offset(self, kind: str) -> Optional[int]:
        """Where the entry of `kind` starts in the history, None when there is none."""
        at = 0
        for e in self.history_layout:
            if e.kind == kind:
                return at
            at += e.size
        return None

    @property
    def native_only(self) -> bool:
        """No reference code offers it: one of the project's own models."""
        return not any(self.offered_by.values())

    @property
    def tangential_force(self) -> bool:
        return self.friction_limit != NO_FRICTION


def _strings(value, what, name):
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise HarnessError(f"`demv models --json`: {what} of {name} is not a list of names")
    return tuple(value)


def _entry(k: int, m) -> Model:
    missing = [f for f in FIELDS if not isinstance(m, dict) or f not in m]
    if missing:
        raise HarnessError(f"`demv models --json`: model {k} has no {', '.join(missing)}"
                           + (" (the build is older than the harness: rebuild the project, README.md)"
                              if isinstance(m, dict) and "name" in m else ""))
    name = str(m["name"])
    offers = m["offered_by"] or {}
    if not isinstance(offers, dict) or not all(isinstance(v, list) for v in offers.values()):
        raise HarnessError(f"`demv models --json`: offered_by of {name} is not a map of code to normal laws")
    keywords = m["keywords"] or {}
    if not isinstance(keywords, dict) or not all(isinstance(v, str) for v in keywords.values()):
        raise HarnessError(f"`demv models --json`: keywords of {name} is not a map of code to keyword")
    plugin = m["plugin"] or {}
    if not isinstance(plugin, dict):
        raise HarnessError(f"`demv models --json`: plugin of {name} is not an object {{keyword, normal_laws}}")
    layout = m["history_layout"]
    if not isinstance(layout, list) or not all(isinstance(e, dict) and {"name", "kind", "size"} <= set(e)
                                               for e in layout):
        raise HarnessError(f"`demv models --json`: history_layout of {name} is not a list of {{name, kind, size}}")
    entries = tuple(HistoryEntry(str(e["name"]), str(e["kind"]), int(e["size"])) for e in layout)
    if sum(e.size for e in entries) != int(m["history_size"]):
        raise HarnessError(f"`demv models --json`: the history_layout of {name} holds "
                           f"{sum(e.size for e in entries)} values, its history_size is {m['history_size']}")
    if plugin.get("keyword") and plugin["keyword"] != PLUGIN_PREFIX + name:
        raise HarnessError(f"`demv models --json`: the plugin keyword of {name} is {plugin['keyword']}, the harness "
                           f"spells the plugin's models {PLUGIN_PREFIX}NAME (harness/core/models.py PLUGIN_PREFIX)")
    requires = m.get("requires") or {}
    return Model(name, str(m["description"]), int(m["history_size"]), str(m["friction_limit"]),
                 str(m["coulomb_check"]), str(m["arms"]),
                 {str(c): tuple(str(n) for n in laws) for c, laws in offers.items()},
                 {str(c): {str(n): tuple(str(f) for f in fields) for n, fields in by_law.items()}
                  for c, by_law in requires.items()},
                 history=str(m["history"]), history_layout=entries,
                 coulomb_checks=_strings(m["coulomb_checks"], "coulomb_checks", name),
                 closes_ledger=bool(m["closes_ledger"]), fields=_strings(m["fields"], "fields", name),
                 keywords={str(c): str(v) for c, v in keywords.items()},
                 plugin_keyword=str(plugin["keyword"]) if plugin.get("keyword") else None,
                 plugin_laws=_strings(plugin.get("normal_laws") or [], "plugin normal_laws", name),
                 index=k)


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
    return [_entry(k, m) for k, m in enumerate(doc)]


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


def plugin_models(normal=None) -> List[str]:
    """The models the LIGGGHTS plugin runs with the normal law `normal` (or the case's PairParameters)."""
    return [m.name for m in models() if m.plugin_offers(normal)]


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


@dataclass(frozen=True)
class RunName:
    """A run's CODE:MODEL spelling. `liggghts:demv/NAME` is model NAME through the LIGGGHTS plugin
    (model/liggghts: `tangential demv/NAME`) even where LIGGGHTS has a keyword of its own for it."""
    code: str
    model: str
    plugin: bool = False

    @property
    def label(self) -> str:
        return f"{self.code}:{PLUGIN_PREFIX if self.plugin else ''}{self.model}"

    @property
    def dirname(self) -> str:
        """The run's folder name: CODE__MODEL, or CODE__demv_MODEL through the plugin (no slash)."""
        return self.label.replace(":", "__").replace("/", "_")


def parse_run_name(text: str) -> RunName:
    """CODE:MODEL or liggghts:demv/MODEL as a RunName (the spelling only: the registry is not asked, so that
    the case files' oracles read without a build); a HarnessError for another form."""
    code, _, rest = str(text).partition(":")
    if not code or not rest:
        raise HarnessError(f"'{text}' is not CODE:MODEL")
    if rest.startswith(PLUGIN_PREFIX):
        if code != PLUGIN_CODE:
            raise HarnessError(f"'{text}': {PLUGIN_PREFIX}MODEL is a model of the {PLUGIN_CODE} plugin "
                               f"(model/liggghts): {PLUGIN_CODE}:{rest}")
        return RunName(code, rest[len(PLUGIN_PREFIX):], True)
    if "/" in rest:
        raise HarnessError(f"'{text}': a model name has no '/' (the plugin's models: {PLUGIN_CODE}:{PLUGIN_PREFIX}MODEL)")
    return RunName(code, rest)


def model_of_label(label: str) -> Model:
    """The model of a run label CODE:MODEL or liggghts:demv/MODEL."""
    return model(parse_run_name(label).model)
