"""The project's output files, in exactly the native formats (model/app/run_writer.cpp).

Numbers: 17 significant digits as the native std::to_chars(general, 17), which is
C's "%.17g" (so "1e-08", "0.037762607828142426", "-0", "nan", "inf"). Every file
is written as DIR/.NAME.partial and renamed at the end, so a failed run never
leaves a file that looks whole.
"""
import json
import math
import os
from pathlib import Path

TRAJECTORY_HEADER = "step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz"
ENERGY_HEADER = ("step,time,ke_trans,ke_rot,pe_grav,pe_normal,pe_tangential,coupling,diss_normal,diss_tangential,"
                 "diss_friction,lost_at_separation,total,residual")
CONTACTS_HEADER = "step,time,i,j,overlap,fn,ftx,fty,ftz,fex,fey,fez,lambda,state"


def fmt(v: float) -> str:
    return "%.17g" % v


def json_number(v: float) -> str:
    return fmt(v) if math.isfinite(v) else "null"


def temporary_name(final: Path) -> Path:
    return final.parent / f".{final.name}.partial"


class RunFiles:
    """Opens the partial files; `finish` renames them into place."""

    def __init__(self, directory: Path, energy: bool):
        self.dir = Path(directory)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.names = ["trajectory.csv", "contacts.csv"] + (["energy.csv"] if energy else [])
        self.files = {}
        headers = {"trajectory.csv": TRAJECTORY_HEADER, "contacts.csv": CONTACTS_HEADER, "energy.csv": ENERGY_HEADER}
        for n in self.names:
            f = open(temporary_name(self.dir / n), "w", newline="\n")
            f.write(headers[n] + "\n")
            self.files[n] = f

    def trajectory(self, step, time, pid, x, v, w, f, t):
        vals = list(x) + list(v) + list(w) + list(f) + list(t)
        self.files["trajectory.csv"].write(f"{step},{fmt(time)},{pid}," + ",".join(fmt(q) for q in vals) + "\n")

    def contact(self, step, time, c):
        vals = [c.overlap, c.fn] + list(c.ft) + list(c.fe) + [c.lam]
        self.files["contacts.csv"].write(f"{step},{fmt(time)},{c.i_id},{c.j_id}," + ",".join(fmt(q) for q in vals)
                                         + f",{c.state}\n")

    def energy(self, step, time, row):
        self.files["energy.csv"].write(f"{step},{fmt(time)}," + ",".join(fmt(q) for q in row) + "\n")

    def finish(self, summary_text: str):
        tmp = temporary_name(self.dir / "summary.json")
        with open(tmp, "w", newline="\n") as f:
            f.write(summary_text)
        for n in self.names:
            self.files[n].close()
            os.replace(temporary_name(self.dir / n), self.dir / n)
        os.replace(tmp, self.dir / "summary.json")

    def abandon(self):
        """Closes and removes the partial files after a failure."""
        for n, f in self.files.items():
            f.close()
            try:
                temporary_name(self.dir / n).unlink()
            except FileNotFoundError:
                pass


def summary_json(case, model_detail, wall_seconds, episodes, ledger, code, code_version) -> str:
    """summary.json with the native keys (run_writer.cpp summary_json) plus code and code_version."""
    out = ["{"]
    parts = [
        '"case":' + case.case_json_text,
        '"model":' + json.dumps(case.tangential, ensure_ascii=False),
        '"model_detail":{' + ",".join([
            '"normal":' + json.dumps(model_detail["normal"], ensure_ascii=False),
            '"damping":' + json.dumps(model_detail["damping"], ensure_ascii=False),
            '"tangential":' + json.dumps(case.tangential, ensure_ascii=False),
            '"coulomb_check":' + json.dumps(case.coulomb_check, ensure_ascii=False),
            '"limit_force":' + ("true" if model_detail["limit_force"] else "false"),
            '"compiled_features":[' + ",".join(json.dumps(x, ensure_ascii=False) for x in model_detail["features"]) + "]",
        ]) + "}",
        '"dt":' + json_number(case.dt),
        '"steps":' + str(case.steps),
        '"wall_seconds":' + json_number(wall_seconds),
    ]
    eps = []
    for e in episodes:
        eps.append("{" + ",".join([
            f'"i":{e.i}', f'"j":{e.j}',
            '"start_time":' + json_number(e.start_time),
            '"end_time":' + ("null" if e.end_time is None else json_number(e.end_time)),
            '"max_overlap":' + json_number(e.max_overlap),
            '"max_normal_force":' + json_number(e.max_normal_force),
        ]) + "}")
    parts.append('"contacts":[' + ",".join(eps) + "]")
    if ledger is None:
        parts.append('"energy":null')
    else:
        from .ledger import TERM_NAMES
        total = ledger.total()
        items = ['"E0":' + json_number(ledger.e0), '"max_abs_residual":' + json_number(ledger.max_abs_residual)]
        items += [f'"{k}":' + json_number(ledger.terms[k]) for k in TERM_NAMES]
        items += ['"total":' + json_number(total), '"residual":' + json_number(total - ledger.e0)]
        parts.append('"energy":{' + ",".join(items) + "}")
    parts.append('"code":' + json.dumps(code, ensure_ascii=False))
    parts.append('"code_version":' + json.dumps(code_version, ensure_ascii=False))
    out.append(",".join(parts))
    out.append("}\n")
    return "".join(out)
