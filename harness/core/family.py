"""A case family: one base case and a sweep of `--set` overrides (cases/README.md, "Families").

    family: test4_aluminium_oxide         # names the family and its output folder
    test: 4                               # optional: the published test it reproduces (harness/analysis/chung_ooi.py)
    material: aluminium oxide             # optional, for tables and reports
    description: ...
    source: ...                           # where the parameters come from
    base: base/test4_aluminium_oxide.yaml # the base case, relative to the family file
    sweep:
      variable: incidence_deg             # the swept variable's name (a column of the table)
      unit: deg
      points:                             # one run per point and model; `set`: any --set paths, linked
        - {value: 5, set: {particles.0.velocity: [0.34, 0, -3.885], time.duration: 9.9e-6}}
      # or, for one path: path: contact.restitution, values: [0.2, 0.4]
    paper:                                # optional: digitised curves the table is compared with
      - {file: data/X.csv, series: "...", curve: "XCOLUMN:YCOLUMN", kind: paper}
    known_deviations:                     # optional: models whose failed theory checks are reported, not failed
      - {models: [proposed], reason: "..."}

A point's `set` values are written as `--set path=value` with the value in YAML flow form
([a, b, c] for a vector), so anything `demv run --set` takes can be swept.
"""
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional

import yaml

from harness.core.errors import HarnessError

KEYS = {"family", "test", "material", "description", "source", "base", "sweep", "paper", "time_step",
        "known_deviations"}
SWEEP_KEYS = {"variable", "unit", "points", "path", "values"}
PAPER_KEYS = {"file", "series", "curve", "value", "kind", "graph"}


@dataclass
class Point:
    index: int
    value: float
    sets: Dict[str, object]

    def overrides(self) -> List[str]:
        """The point's `--set path=value` strings."""
        return [f"{k}={_flow(v)}" for k, v in self.sets.items()]


@dataclass
class PaperCurve:
    file: Path
    series: str
    kind: str
    x: Optional[str] = None   # table column on the x axis (curve: "X:Y")
    y: Optional[str] = None
    value: Optional[str] = None  # a single value column of the file (e.g. a maximum force)
    graph: Optional[int] = None


@dataclass
class Family:
    path: Path
    name: str
    base: Path
    variable: str
    unit: str
    points: List[Point]
    test: Optional[int] = None
    material: str = ""
    description: str = ""
    source: str = ""
    paper: List[PaperCurve] = field(default_factory=list)
    known_deviations: List[dict] = field(default_factory=list)  # {models: [...], reason: ...}

    def known_deviation(self, model):
        """The reason a failed theory check of `model` is a known deviation, or None."""
        for d in self.known_deviations:
            if model in d["models"]:
                return d["reason"]
        return None


def _flow(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_flow(x) for x in v) + "]"
    return json.dumps(v) if isinstance(v, str) and any(c in v for c in ",[]{}: ") else str(v)


def _fail(path, fieldname, why):
    raise HarnessError(f"{path}: {fieldname}: {why}")


def load(path) -> Family:
    """Reads and checks a family file; an unknown or missing field is a HarnessError naming file and field."""
    path = Path(path)
    if not path.exists():
        raise HarnessError(f"{path}: no such family file")
    try:
        doc = yaml.safe_load(path.read_text())
    except yaml.YAMLError as e:
        raise HarnessError(f"{path}: not YAML ({e})") from None
    if not isinstance(doc, dict):
        _fail(path, "(top)", "must be a mapping")
    for k in doc:
        if k not in KEYS:
            _fail(path, k, f"unknown field (valid: {', '.join(sorted(KEYS))})")
    for k in ("family", "base", "sweep"):
        if doc.get(k) is None:
            _fail(path, k, "missing required field")
    base = (path.parent / str(doc["base"])).resolve()
    if not base.exists():
        _fail(path, "base", f"no such case file {base}")
    sw = doc["sweep"]
    if not isinstance(sw, dict):
        _fail(path, "sweep", "must be a mapping")
    for k in sw:
        if k not in SWEEP_KEYS:
            _fail(path, f"sweep.{k}", f"unknown field (valid: {', '.join(sorted(SWEEP_KEYS))})")
    points = []
    if "points" in sw:
        if "path" in sw or "values" in sw:
            _fail(path, "sweep", "give either points or path and values")
        if not isinstance(sw["points"], list) or not sw["points"]:
            _fail(path, "sweep.points", "must be a non-empty list")
        for k, p in enumerate(sw["points"]):
            if not isinstance(p, dict) or "value" not in p:
                _fail(path, f"sweep.points.{k}", "must be a mapping with value and set")
            sets = p.get("set") or {}
            if not isinstance(sets, dict):
                _fail(path, f"sweep.points.{k}.set", "must be a mapping of --set paths to values")
            points.append(Point(k, float(p["value"]), dict(sets)))
        variable = str(sw.get("variable") or "value")
    else:
        if "path" not in sw or not isinstance(sw.get("values"), list) or not sw["values"]:
            _fail(path, "sweep", "needs points, or path and a non-empty list values")
        points = [Point(k, float(v), {str(sw["path"]): v}) for k, v in enumerate(sw["values"])]
        variable = str(sw.get("variable") or sw["path"])
    paper = []
    for k, c in enumerate(doc.get("paper") or []):
        where = f"paper.{k}"
        if not isinstance(c, dict):
            _fail(path, where, "must be a mapping")
        for key in c:
            if key not in PAPER_KEYS:
                _fail(path, f"{where}.{key}", f"unknown field (valid: {', '.join(sorted(PAPER_KEYS))})")
        f = (path.parent / str(c.get("file", ""))).resolve()
        if not f.is_file():
            _fail(path, f"{where}.file", f"no such file {f}")
        x = y = None
        if c.get("curve"):
            parts = str(c["curve"]).split(":")
            if len(parts) != 2:
                _fail(path, f"{where}.curve", "must be XCOLUMN:YCOLUMN")
            x, y = parts
        elif not c.get("value"):
            _fail(path, where, "needs curve or value")
        paper.append(PaperCurve(f, str(c.get("series", "")), str(c.get("kind", "paper")), x, y,
                                c.get("value"), c.get("graph")))
    known = []
    for k, d in enumerate(doc.get("known_deviations") or []):
        if not isinstance(d, dict) or not isinstance(d.get("models"), list) or not d.get("reason"):
            _fail(path, f"known_deviations.{k}", "must be {models: [NAME, ...], reason: TEXT}")
        known.append({"models": [str(m) for m in d["models"]], "reason": str(d["reason"])})
    return Family(path=path, known_deviations=known, name=str(doc["family"]), base=base, variable=variable, unit=str(sw.get("unit", "")),
                  points=points, test=int(doc["test"]) if doc.get("test") is not None else None,
                  material=str(doc.get("material", "")), description=str(doc.get("description", "")),
                  source=str(doc.get("source", "")), paper=paper)
