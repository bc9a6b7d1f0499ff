"""A run directory as data: trajectory, energy, contacts and summary."""
import json
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

TRAJECTORY_COLUMNS = ["step", "time", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz",
                      "fx", "fy", "fz", "tx", "ty", "tz"]
ENERGY_TERMS = ["ke_trans", "ke_rot", "pe_grav", "pe_normal", "pe_tangential", "coupling", "diss_normal",
                "diss_tangential", "diss_friction", "lost_at_separation", "diss_rolling", "pe_rolling", "work_by_walls"]
ENERGY_COLUMNS = ["step", "time"] + ENERGY_TERMS + ["total", "residual"]
CONTACT_COLUMNS = ["step", "time", "i", "j", "overlap", "fn", "ftx", "fty", "ftz", "fex", "fey", "fez", "lambda",
                   "state"]


class RunFormatError(Exception):
    """A run directory whose files are missing or do not have the contract columns."""


def _read(path, columns, required=True):
    if not path.exists():
        if required:
            raise RunFormatError(f"{path}: missing")
        return pd.DataFrame(columns=columns)
    df = pd.read_csv(path, float_precision="round_trip")  # 17 digits read back exactly
    if list(df.columns) != columns:
        raise RunFormatError(f"{path}: columns {list(df.columns)} differ from the contract {columns}")
    return df


@dataclass
class Run:
    path: Path
    summary: dict
    trajectory: pd.DataFrame
    energy: pd.DataFrame
    contacts: pd.DataFrame
    label: str = field(default="")

    @property
    def dt(self):
        return float(self.summary["dt"])

    def particle(self, pid):
        t = self.trajectory
        return t[t.id == pid].reset_index(drop=True)

    @property
    def particle_ids(self):
        return sorted(self.trajectory.id.unique())


def load_run(path, label=""):
    path = Path(path)
    summary_path = path / "summary.json"
    if not summary_path.exists():
        raise RunFormatError(f"{summary_path}: missing")
    summary = json.loads(summary_path.read_text())
    return Run(path=path, summary=summary,
               trajectory=_read(path / "trajectory.csv", TRAJECTORY_COLUMNS),
               energy=_read(path / "energy.csv", ENERGY_COLUMNS, required=False),
               contacts=_read(path / "contacts.csv", CONTACT_COLUMNS),
               label=label or path.name)
