"""bench.csv (one row per run: the fastest of its repeats) and bench.md (the speed ratios, beside the
physics of every run, so that a fast wrong run shows as wrong).

The physics of a run: contacts_mean (touching contacts, pair + wall, mean over steps 1..S; the reference
codes' from samples every K steps), coordination_final (2 x pair contacts / particles at step S),
ke_final (translational kinetic energy at step S, J) and, when both final positions exist, the largest
particle displacement difference from the LIGGGHTS run (1 rank) of the same scene, nearest image
along the periodic axes. A run is marked CHECK when, against the LIGGGHTS run (1 rank) of the same
scene and steps, its contacts_mean differs by more than CONTACTS_TOLERANCE (relative; LIGGGHTS' mean
is over samples, the native one over every step), its final coordination by more than
COORDINATION_TOLERANCE (relative, plus 0.01), its final kinetic energy by more than a factor
KE_FACTOR either way, or a particle ends more than DISPLACEMENT_TOLERANCE x R away from where LIGGGHTS
puts it. Different tangential models do not give the same bed, but these bounds are above what they
change in a few thousand steps (measured on settled_bed_10k, 2000 steps, native proposed against
LIGGGHTS: -0.12 % in mean contacts, +33 % in the final kinetic energy of the nearly still bed, 0.011 R
in position; native liggghts_history: 3e-9 m, the kinetic energy to 5 digits) and below what a missing
contact force does (the bed falls freely: 2.3 times the kinetic energy after 200 steps, 900 times
after 2000).
"""
import csv
import json
import math
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np
import yaml

from . import beds
from .measure import GRAN_HERTZ_HISTORY, GRAN_MAPPING_FILE, REFERENCE_MODEL, Measured, RunFailure, read_positions
from reference.bench_inputs import GRAN_HERTZ_HISTORY_NOTE
from .scenes import DEFAULT_SCENES, SCENES

COLUMNS = ["scene", "code", "model", "ledger", "threads", "particles", "steps", "wall_seconds",
           "particle_steps_per_second", "ns_per_contact", "contacts_mean", "coordination_final", "ke_final",
           "peak_rss_mb"]
KEY = ["scene", "code", "model", "ledger", "threads"]
CSV_FILE = "bench.csv"
MD_FILE = "bench.md"
FAILURES_FILE = "failures.json"
RUNS_DIR = "runs"
CONTACTS_TOLERANCE = 0.10
COORDINATION_TOLERANCE = 0.05
KE_FACTOR = 3.0
DISPLACEMENT_TOLERANCE = 0.1
SCENE_SIZES = ["settled_bed_1k", "settled_bed_10k", "settled_bed_30k", "settled_bed_100k"]


def _g(x, digits=6) -> str:
    """A number as table text; nan -> empty."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    return f"{float(x):.{digits}g}"


def row_of(m: Measured) -> dict:
    c = m.config
    return {"scene": c.scene, "code": c.code, "model": c.model, "ledger": "on" if c.ledger else "off",
            "threads": c.threads, "particles": m.particles, "steps": m.steps, "wall_seconds": m.loop_seconds,
            "particle_steps_per_second": m.particle_steps_per_second, "ns_per_contact": m.ns_per_contact,
            "contacts_mean": m.contacts_mean, "coordination_final": m.coordination_final, "ke_final": m.ke_final,
            "peak_rss_mb": m.peak_rss_mb}


def _key(row) -> tuple:
    return (row["scene"], row["code"], row["model"], row["ledger"], int(row["threads"]))


def read_csv(path: Path) -> List[dict]:
    if not Path(path).exists():
        return []
    with open(path, newline="") as fh:
        reader = csv.DictReader(fh)
        if reader.fieldnames != COLUMNS:
            return []  # another layout: replaced
        rows = []
        for r in reader:
            out = dict(r)
            for k in COLUMNS[4:]:
                out[k] = float(r[k]) if r[k] not in ("", "nan") else math.nan
            out["threads"] = int(out["threads"])
            out["particles"] = int(out["particles"])
            out["steps"] = int(out["steps"])
            rows.append(out)
        return rows


def merge(old: List[dict], new: List[dict], failed=()) -> List[dict]:
    """The new rows, and the old ones no new row replaces (same scene, code, model, ledger, threads) and
    whose configuration did not fail this time (keys in `failed`)."""
    keys = {_key(r) for r in new} | {tuple(k) for k in failed}
    return [r for r in old if _key(r) not in keys] + list(new)


def sort_rows(rows: List[dict], scene_order: List[str]) -> List[dict]:
    code_rank = {"native": 0, "liggghts": 1, "lammps": 2}

    def k(r):
        s = scene_order.index(r["scene"]) if r["scene"] in scene_order else len(scene_order)
        return (s, r["scene"], int(r["threads"]), code_rank.get(r["code"], 9), r["model"], r["ledger"])
    return sorted(rows, key=k)


def write_csv(path: Path, rows: List[dict]):
    tmp = Path(path).with_name("." + Path(path).name + ".partial")
    with open(tmp, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([r[c] if c in ("scene", "code", "model", "ledger") else
                        (repr(float(r[c])) if not isinstance(r[c], int) else r[c]) for c in COLUMNS])
    tmp.replace(path)


def label_of(row) -> str:
    return f"{row['code']}-{row['model']}-ledger_{row['ledger']}-t{int(row['threads'])}"


def final_file(out: Path, row) -> Optional[Path]:
    d = Path(out) / RUNS_DIR / row["scene"] / label_of(row)
    for p in (d / "out" / "final.csv", d / "final.dump"):
        if p.exists():
            return p
    return None


def _scene_geometry(out: Path, scene: str):
    """(box lengths, periodic flags, radius) of a scene from its case file (made or committed)."""
    if scene not in SCENES:
        return None
    made = Path(out) / "scenes" / scene / SCENES[scene].case_file.name
    case_file = made if made.exists() else SCENES[scene].case_file
    doc = yaml.safe_load(case_file.read_text())
    d = doc.get("domain") or {}
    if not d:
        return None
    lengths = [float(h) - float(lo) for lo, h in zip(d["lo"], d["hi"])]
    radius = math.nan
    csv_path = case_file.parent / doc.get("particles_file", "")
    if csv_path.is_file():
        with open(csv_path) as fh:
            head = fh.readline().strip().split(",")
            first = fh.readline().strip().split(",")
            if "radius" in head and len(first) == len(head):
                radius = float(first[head.index("radius")])
    return lengths, [bool(p) for p in d["periodic"]], radius


def displacement_differences(out: Path, rows: List[dict]) -> Dict[tuple, float]:
    """Per row key: the largest final displacement difference from LIGGGHTS (1 rank) of the same scene."""
    result = {}
    cache = {}
    for scene in sorted({r["scene"] for r in rows}):
        ref = [r for r in rows if r["scene"] == scene and r["code"] == "liggghts" and
               r["model"] == "liggghts_history" and int(r["threads"]) == 1]
        if not ref:
            continue
        ref_file = final_file(out, ref[0])
        geom = _scene_geometry(out, scene)
        if ref_file is None or geom is None:
            continue
        ref_ids, ref_x = read_positions(ref_file)
        for r in rows:
            if r["scene"] != scene:
                continue
            f = final_file(out, r)
            if f is None:
                continue
            if f not in cache:
                cache[f] = read_positions(f)
            ids, x = cache[f]
            if len(ids) != len(ref_ids) or not np.array_equal(ids, ref_ids):
                result[_key(r)] = math.inf  # not the same particles
                continue
            result[_key(r)] = beds.min_image_max_distance(x, ref_x, geom[0], geom[1])
    return result


def physics_check(row, ref_row, dx, radius) -> str:
    """'ok', or 'CHECK: ...' naming what differs from the LIGGGHTS run beyond the bounds above."""
    if ref_row is None:
        return ""
    problems = []

    def compare(name, tolerance, floor=0.0):
        a, b = float(row[name]), float(ref_row[name])
        if not (math.isfinite(a) and math.isfinite(b)):
            problems.append(f"{name} unknown")
        elif abs(a - b) > tolerance * abs(b) + floor:
            problems.append(f"{name} {a / b - 1:+.1%}" if b != 0 else f"{name} {a:.3g} vs 0")

    compare("contacts_mean", CONTACTS_TOLERANCE)
    compare("coordination_final", COORDINATION_TOLERANCE, 0.01)
    a, b = float(row["ke_final"]), float(ref_row["ke_final"])
    if not (math.isfinite(a) and math.isfinite(b)):
        problems.append("ke_final unknown")
    elif not (b / KE_FACTOR <= a <= b * KE_FACTOR):
        problems.append(f"ke_final x{a / b:.3g}" if b > 0 else f"ke_final {a:.3g} vs {b:.3g}")
    if row["steps"] != ref_row["steps"]:
        problems.append(f"{row['steps']} steps, LIGGGHTS {ref_row['steps']}")
    if dx is not None and math.isfinite(radius) and not dx <= DISPLACEMENT_TOLERANCE * radius:
        problems.append(f"displacement {dx / radius:.3g} R")
    return "CHECK: " + ", ".join(problems) if problems else "ok"


def _find(rows, **kw) -> Optional[dict]:
    for r in rows:
        if all((int(r[k]) == v) if k == "threads" else r[k] == v for k, v in kw.items()):
            return r
    return None


def _ratio(a: Optional[dict], b: Optional[dict], field="wall_seconds") -> str:
    if a is None or b is None:
        return ""
    x, y = float(a[field]), float(b[field])
    return _g(x / y, 3) if y > 0 and math.isfinite(x) and math.isfinite(y) else ""


def run_table(out: Path, rows: List[dict]) -> List[str]:
    """The table of every run: speed, then physics, then the check against LIGGGHTS."""
    dx = displacement_differences(out, rows)
    lines = ["| scene | code | model | ledger | threads | particles | steps | loop s | particle-steps/s | "
             "ns/contact | peak MB | contacts_mean | coordination_final | ke_final J | max displacement diff. vs LIGGGHTS m "
             "| physics |",
             "|" + "---|" * 16]
    radii = {}
    for r in rows:
        if r["scene"] not in radii:
            g = _scene_geometry(out, r["scene"])
            radii[r["scene"]] = g[2] if g else math.nan
        ref = _find(rows, scene=r["scene"], code="liggghts", model="liggghts_history", threads=1)
        d = dx.get(_key(r))
        if ref is r:
            check = "reference"
        else:
            check = physics_check(r, ref, d, radii[r["scene"]]) if ref is not None else ""
        lines.append("| " + " | ".join([
            r["scene"], r["code"], r["model"], r["ledger"], str(int(r["threads"])), str(int(r["particles"])),
            str(int(r["steps"])), _g(r["wall_seconds"], 4), _g(r["particle_steps_per_second"], 3),
            _g(r["ns_per_contact"], 4), _g(r["peak_rss_mb"], 3), _g(r["contacts_mean"], 7),
            _g(r["coordination_final"], 5), _g(r["ke_final"], 6),
            "" if d is None else ("other particles" if math.isinf(d) else _g(d, 3)), check]) + " |")
    return lines


def ratio_tables(rows: List[dict], scene_order: List[str]) -> List[str]:
    scenes = [s for s in scene_order if any(r["scene"] == s for r in rows)]
    scenes += sorted({r["scene"] for r in rows} - set(scenes))
    threads = sorted({int(r["threads"]) for r in rows})
    out = ["### Ratios", "",
           "Wall = loop seconds of the run (bench.csv wall_seconds); a ratio below 1 means the first run is faster.",
           "",
           "| scene | threads | native proposed (ledger off) / LIGGGHTS | native liggghts_history / LIGGGHTS | "
           "LAMMPS / LIGGGHTS | proposed ledger on / off | proposed / native liggghts_history (ledger off) | "
           "native proposed (ledger off, 1 thread) / LAMMPS gran/hertz/history | "
           "LAMMPS gran/hertz/history / pair granular |",
           "|---|---|---|---|---|---|---|---|---|"]
    for s in scenes:
        for t in threads:
            lig = _find(rows, scene=s, code="liggghts", model="liggghts_history", threads=t)
            lig1 = _find(rows, scene=s, code="liggghts", model="liggghts_history", threads=1)
            prop_off = _find(rows, scene=s, code="native", model="proposed", ledger="off", threads=t)
            prop_on = _find(rows, scene=s, code="native", model="proposed", ledger="on", threads=t)
            hist = _find(rows, scene=s, code="native", model="liggghts_history", ledger="off", threads=t)
            lmp = _find(rows, scene=s, code="lammps", model=REFERENCE_MODEL["lammps"], threads=t)
            gran = _find(rows, scene=s, code="lammps", model=GRAN_HERTZ_HISTORY, threads=t)
            prop1 = _find(rows, scene=s, code="native", model="proposed", ledger="off", threads=1)
            if not any((lig, prop_off, prop_on, hist, lmp, gran)):
                continue
            vs_lig = _ratio(prop_off, lig if lig is not None else None)
            if t != 1 and lig1 is not None and prop_off is not None:
                vs_lig += f" (vs 1 rank: {_ratio(prop_off, lig1)})" if vs_lig else f"vs 1 rank: {_ratio(prop_off, lig1)}"
            out.append(f"| {s} | {t} | {vs_lig} | {_ratio(hist, lig)} | {_ratio(lmp, lig)} | "
                       f"{_ratio(prop_on, prop_off)} | {_ratio(prop_off, hist)} | {_ratio(prop1, gran)} | "
                       f"{_ratio(gran, lmp)} |")
    plugin = [(s, t) for s in scenes for t in threads
              if _find(rows, scene=s, code="liggghts", model="proposed", threads=t) is not None]
    if plugin:
        out += ["", "The plugin (`tangential proposed` in LIGGGHTS, model/liggghts) against stock `tangential "
                "history` on the same number of ranks, same run: wall(plugin) / wall(history); cost = the "
                "ratio - 1.", "",
                "| scene | ranks | proposed, ledger off / history | proposed, ledger on / history | "
                "ledger on / off |", "|---|---|---|---|---|"]
        for s, t in plugin:
            hist = _find(rows, scene=s, code="liggghts", model="liggghts_history", threads=t)
            off = _find(rows, scene=s, code="liggghts", model="proposed", ledger="off", threads=t)
            on = _find(rows, scene=s, code="liggghts", model="proposed", ledger="on", threads=t)
            out.append(f"| {s} | {t} | {_ratio(off, hist)} | {_ratio(on, hist)} | {_ratio(on, off)} |")
    if len(threads) > 1:
        out += ["", "Speed-up of 2 threads (native) / 2 ranks (reference codes) over 1: wall(1) / wall(2).", "",
                "| scene | code | model | ledger | " + " | ".join(f"{t} / 1" for t in threads[1:]) + " |",
                "|---|---|---|---|" + "---|" * (len(threads) - 1)]
        seen = set()
        for r in rows:
            k = (r["scene"], r["code"], r["model"], r["ledger"])
            if k in seen or int(r["threads"]) != 1:
                continue
            seen.add(k)
            cells = [_ratio(r, _find(rows, scene=k[0], code=k[1], model=k[2], ledger=k[3], threads=t))
                     for t in threads[1:]]
            out.append(f"| {' | '.join(k)} | " + " | ".join(cells) + " |")
    sized = [s for s in SCENE_SIZES if any(r["scene"] == s for r in rows)]
    if len(sized) > 1:
        out += ["", "Cost per particle-step across bed sizes: ns per particle-step (1e9 / particle_steps_per_second).",
                "", "| code | model | ledger | threads | " + " | ".join(sized) + " |",
                "|---|---|---|---|" + "---|" * len(sized)]
        seen = set()
        for r in rows:
            k = (r["code"], r["model"], r["ledger"], int(r["threads"]))
            if k in seen or r["scene"] not in sized:
                continue
            seen.add(k)
            cells = []
            for s in sized:
                x = _find(rows, scene=s, code=k[0], model=k[1], ledger=k[2], threads=k[3])
                pss = float(x["particle_steps_per_second"]) if x is not None else math.nan
                cells.append(_g(1e9 / pss, 4) if pss > 0 else "")
            out.append(f"| {k[0]} | {k[1]} | {k[2]} | {k[3]} | " + " | ".join(cells) + " |")
    return out


def gran_notes(out: Path, rows: List[dict]) -> List[str]:
    """What bench.md says of the gran/hertz/history rows: that their mapping is approximate and how, and
    the constants of each scene (the mapping.json of a kept run), or nothing when there is no such row."""
    gran = [r for r in rows if r["code"] == "lammps" and r["model"] == GRAN_HERTZ_HISTORY]
    if not gran:
        return []
    lines = [GRAN_HERTZ_HISTORY_NOTE, ""]
    for scene in sorted({r["scene"] for r in gran}, key=lambda s: [r["scene"] for r in rows].index(s)):
        for r in sorted((r for r in gran if r["scene"] == scene), key=lambda r: int(r["threads"])):
            f = Path(out) / RUNS_DIR / scene / label_of(r) / GRAN_MAPPING_FILE
            try:
                constants = json.loads(f.read_text())
            except (OSError, ValueError):
                continue
            parts = []
            for c in constants:
                parts.append(f"{c['where']}: Kn {c['kn']:.6g} Pa, Kt {c['kt']:.6g} Pa, gamma_n {c['gamman']:.6g}, "
                             f"gamma_t {c['gammat']:.6g} 1/(s m), xmu {c['xmu']:g}, dampflag {c['dampflag']}"
                             + (", limit_damping" if c.get("limit_damping") else "")
                             + f" (delta_typ {c['overlap']:.4g} m: {c['overlap_from']})")
            lines.append(f"- {scene} gran/hertz/history constants: " + "; ".join(parts) + ".")
            break
    return lines


def read_failures(out: Path) -> List[dict]:
    p = Path(out) / FAILURES_FILE
    if not p.exists():
        return []
    try:
        return json.loads(p.read_text())
    except ValueError:
        return []


def failure_record(f: RunFailure) -> dict:
    c = f.config
    return {"scene": c.scene, "code": c.code, "model": c.model, "ledger": "on" if c.ledger else "off",
            "threads": c.threads, "message": f.message, "log_tail": f.log_tail}


def merge_failures(old: List[dict], new: List[dict], done_keys) -> List[dict]:
    """Failures of this run, and older ones for configurations this run did not try again."""
    keys = set(done_keys) | {_key(f) for f in new}
    return [f for f in old if _key(f) not in keys] + new


def markdown(out: Path, rows: List[dict], failures: List[dict], scene_order: List[str], header: List[str]) -> str:
    lines = ["# demv benchmark", ""] + header + [""]
    lines += ["## Runs", "", "One row per run: the fastest of its repeats. Physics beside the speed: a run is "
              "marked CHECK when, against LIGGGHTS (1 rank) on the same scene, its mean contacts differ by more "
              f"than {CONTACTS_TOLERANCE:.0%}, its final coordination by more than {COORDINATION_TOLERANCE:.0%} "
              f"(+ 0.01), its final kinetic energy by more than a factor {KE_FACTOR:g}, or a particle ends more than "
              f"{DISPLACEMENT_TOLERANCE:g} R from where LIGGGHTS puts it (harness/bench/tables.py).", ""]
    lines += run_table(out, rows) if rows else ["(no run completed)"]
    lines += [""] + ratio_tables(rows, scene_order) + [""]
    notes = gran_notes(out, rows)
    if notes:
        lines += ["## Notes", ""] + notes + [""]
    if failures:
        lines += ["## Failed runs", ""]
        for f in failures:
            lines.append(f"- {f['scene']} {f['code']} {f['model']} ledger {f['ledger']} threads {f['threads']}: "
                         f"{f['message']}")
            if f.get("log_tail"):
                lines += ["", "  ```"] + ["  " + t for t in f["log_tail"].splitlines()] + ["  ```", ""]
    return "\n".join(lines) + "\n"


def report_section(out: Path) -> Optional[str]:
    """The run table and the ratios of DIR/bench.csv as markdown (the performance section of `harness
    report`), or None when there is no bench.csv."""
    rows = read_csv(Path(out) / CSV_FILE)
    if not rows:
        return None
    rows = sort_rows(rows, DEFAULT_SCENES)
    lines = [f"`harness bench` ({Path(out) / CSV_FILE}); the full tables with the notes: {Path(out) / MD_FILE}.", ""]
    ratios = ["**Ratios.**" if line == "### Ratios" else line for line in ratio_tables(rows, DEFAULT_SCENES)]
    lines += run_table(out, rows) + [""] + ratios  # the report's markdown blocks are tables and paragraphs
    notes = gran_notes(out, rows)
    if notes:
        lines += [""] + [line for line in notes if line]
    return "\n".join(lines) + "\n"
