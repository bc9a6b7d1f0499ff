"""A case as the native runner reads it: the output of `demv resolve CASE.yaml [--set ...]`.

The reference adapters never parse the YAML themselves: `demv resolve` applies
the overrides, validates the case exactly as `demv run` does and prints it as
JSON with the derived numbers (masses, E*, G*, beta, per material pair
parameters). Numbers come with 17 significant digits, so they round-trip
exactly into Python floats.
"""
import json
from dataclasses import dataclass, field
from typing import List, Optional

from harness.core import demv
from harness.core.errors import HarnessError


@dataclass
class Material:
    name: str
    youngs_modulus: float
    poisson_ratio: float
    density: float


@dataclass
class Particle:
    index: int  # position in the case's particle list (the native order)
    id: int
    material: int
    radius: float
    mass: float
    position: List[float]
    velocity: List[float]
    angular_velocity: List[float]


def is_moving(velocity) -> bool:
    """A wall's velocity (walls[k].velocity, absent: at rest) that moves it."""
    return any(float(c) != 0.0 for c in velocity)


@dataclass
class Wall:
    index: int  # wall w is contact partner j = -1 - w
    point: List[float]
    normal: List[float]
    material: int
    rigid: bool = False  # rigid plane: the contact takes the sphere's compliance alone (case.pair(m, RIGID))
    velocity: List[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])  # m/s: the plane translates

    @property
    def moving(self):
        return is_moving(self.velocity)


@dataclass
class PairParameters:
    """`NormalParameters` of the native kernel (model/kernel/normal_force.h) for one material pair."""

    normal: str  # hooke | hertz
    damping: str  # liggghts | tsuji | viscoelastic | mass_velocity | velocity
    kn: float  # hooke: N/m
    youngs_eff: float  # E*
    shear_eff: float  # G* (LIGGGHTS' form)
    beta: float  # ln(e)/sqrt(ln(e)^2 + pi^2) <= 0
    damping_coefficient: float  # LAMMPS raw coefficient; for tsuji already alpha(c)
    kt_over_kn: float  # kappa
    tangential_damping_ratio: Optional[float]  # r_t; None: sqrt(k_t / S_n)
    limit_force: bool
    kt: Optional[float] = None  # N/m: the constant k_t of lammps_linear_history (contact.kt)


#: the partner "material" of a rigid plane in ResolvedCase.pair: pair(m, RIGID) is a sphere of material m against
#: a rigid plane (E* = E/(1 - nu^2), G* of the sphere alone; `rigid_wall_pairs` of `demv resolve`)
RIGID = -1


@dataclass
class ResolvedCase:
    file: str
    name: str
    case_json_text: str  # the case after overrides, as the native summary.json writes it
    case: dict
    dt: float
    steps: int
    output_every: int
    output_energy: bool
    tangential: str
    coulomb_check: str
    materials: List[Material]
    particles: List[Particle]
    walls: List[Wall]
    pairs: List[List[PairParameters]]  # [material a][material b]
    friction: float
    gravity: List[float]
    restitution: Optional[float]  # contact.restitution; None with a LAMMPS damping law (the case may not give it)
    damping_coefficient_input: Optional[float] = None  # contact.damping_coefficient as given
    raw: dict = field(default_factory=dict)
    rigid_wall_pairs: List[PairParameters] = field(default_factory=list)  # by particle material
    skin: Optional[float] = None  # the neighbour list's Verlet skin, m: neighbor.skin or the native default
    rolling: str = "none"  # contact.rolling: none | cdt | epsd2 (model/kernel/rolling_resistance.h)
    rolling_friction: float = 0.0  # contact.rolling_friction, mu_r

    def pair(self, ma: int, mb: int) -> PairParameters:
        """The parameters of material pair (ma, mb); mb = RIGID: material ma against a rigid plane."""
        if mb == RIGID:
            return self.rigid_wall_pairs[ma]
        return self.pairs[ma][mb]

    def wall_partner(self, wall) -> int:
        """The second index of pair() for a sphere touching `wall`: its material, or RIGID."""
        return RIGID if wall.rigid else wall.material


def _yaml_bool(v, default=True):
    """output.energy as the case's YAML gave it (yaml-cpp's bool spellings)."""
    if v is None:
        return default
    if isinstance(v, bool):
        return v
    s = str(v).strip().lower()
    if s in ("true", "yes", "y", "on"):
        return True
    if s in ("false", "no", "n", "off"):
        return False
    return default


def _case_text(doc_text: str) -> str:
    """The raw JSON text of the "case" member, exactly as demv printed it."""
    key = '"case":'
    at = doc_text.find(key)
    if at < 0:
        raise HarnessError("demv resolve printed no \"case\" member")
    start = at + len(key)
    _, end = json.JSONDecoder().raw_decode(doc_text, start)
    return doc_text[start:end]


def parse_resolved(text: str) -> ResolvedCase:
    doc = json.loads(text)
    case = doc["case"]
    contact = case.get("contact", {})
    output = case.get("output") or {}
    materials = [Material(m["name"], m["youngs_modulus"], m["poisson_ratio"], m["density"]) for m in doc["materials"]]
    particles = [
        Particle(k, p["id"], p["material"], p["radius"], p["mass"], p["position"], p["velocity"], p["angular_velocity"])
        for k, p in enumerate(doc["particles"])
    ]
    walls = [Wall(k, w["point"], w["normal"], w["material"], bool(w.get("rigid", False)),
                  list(w.get("velocity", [0.0, 0.0, 0.0])))
             for k, w in enumerate(doc["walls"])]
    nm = len(materials)
    pairs = [[None] * nm for _ in range(nm)]
    def pair_parameters(p):
        return PairParameters(
            normal=p["normal"],
            damping=p["damping"],
            kn=p["kn"],
            youngs_eff=p["youngs_eff"],
            shear_eff=p["shear_eff"],
            beta=p["beta"],
            damping_coefficient=p["damping_coefficient_applied"],
            kt_over_kn=p["kt_over_kn"],
            tangential_damping_ratio=p["tangential_damping_ratio"],
            kt=p.get("kt"),
            limit_force=p["limit_force"],
        )

    for p in doc["pairs"]:
        a, b = p["materials"]
        pairs[a][b] = pair_parameters(p)
    rigid_pairs = [None] * nm
    for p in doc.get("rigid_wall_pairs") or []:
        rigid_pairs[p["materials"][0]] = pair_parameters(p)
    coefficient = contact.get("damping_coefficient")
    return ResolvedCase(
        file=doc["file"],
        name=case["name"],
        case_json_text=_case_text(text),
        case=case,
        dt=doc["dt"],
        steps=doc["steps"],
        output_every=doc["output_every"],
        output_energy=_yaml_bool(output.get("energy"), True),
        tangential=doc["tangential"],
        coulomb_check=doc["coulomb_check"],
        materials=materials,
        particles=particles,
        walls=walls,
        pairs=pairs,
        friction=doc["friction"],
        gravity=doc["gravity"],
        restitution=None if contact.get("restitution") is None else float(contact["restitution"]),
        damping_coefficient_input=None if coefficient is None else float(coefficient),
        raw=doc,
        rigid_wall_pairs=rigid_pairs if doc.get("rigid_wall_pairs") else [],
        skin=doc.get("skin"),
        rolling=(doc.get("rolling") or {}).get("model", "none"),
        rolling_friction=float((doc.get("rolling") or {}).get("rolling_friction", 0.0)),
    )


def resolve(case_path, overrides) -> ResolvedCase:
    """Runs `demv resolve` and returns the validated case; a case error becomes a HarnessError."""
    args = ["resolve", case_path]
    for o in overrides:
        args += ["--set", o]
    text = demv.call(args, "reading a case (`demv resolve`)")
    try:
        return parse_resolved(text)
    except (ValueError, KeyError, TypeError) as e:
        raise HarnessError(f"cannot read the output of `demv resolve {case_path}`: {e}") from e
