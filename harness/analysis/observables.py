"""Post-collision observables of a run (MODEL.md §7 vocabulary).

For an impact of two spheres, or of a sphere on a wall, with n the unit
normal at first touch (from j to i) and the contact-point velocity
v_c = (v_i - v_j) - (R_i w_i + R_j w_j) x n:
  normal restitution      e_n = -v_n' / v_n,              v_n = v_c . n
  tangential restitution  e_t = -|v_ct'| / |v_ct| with the sign of v_ct' . v_ct
  rebound angle           atan2(|v_t'|, v_n') of the relative centre velocity (deg)
  spin                    final angular velocities
Also the contact duration, maximum overlap and force (summary.json).
"""
import math

import numpy as np

from harness.core.runs import Run


def _state(run: Run, pid, row):
    p = run.particle(pid)
    r = p.iloc[row]
    return (np.array([r.x, r.y, r.z]), np.array([r.vx, r.vy, r.vz]), np.array([r.wx, r.wy, r.wz]))


def _radius(run: Run, pid):
    for p in run.summary["case"]["particles"]:
        if int(p["id"]) == int(pid):
            return float(p["radius"])
    raise KeyError(pid)


def _wall_normal(run: Run, index):
    w = run.summary["case"]["walls"][index]
    n = np.array(w["normal"], dtype=float)
    return n / np.linalg.norm(n)


def first_episode_extremes(run: Run):
    """max_overlap, max_normal_force and (when it ended) contact_duration of the run's first
    contact episode (summary.json); {} when it has none."""
    episodes = run.summary.get("contacts") or []
    if not episodes:
        return {}
    e = episodes[0]
    out = {"max_overlap": float(e["max_overlap"]), "max_normal_force": float(e["max_normal_force"])}
    if e.get("end_time") is not None:
        out["contact_duration"] = float(e["end_time"]) - float(e["start_time"])
    return out


def impact_observables(run: Run):
    """Observables of the first contact episode; {} when the run has none."""
    episodes = run.summary.get("contacts") or []
    out = first_episode_extremes(run)
    ids = run.particle_ids
    if len(episodes) != 1 or (len(ids) > 2):
        return out
    e = episodes[0]
    i, j = int(e["i"]), int(e["j"])
    steps = run.particle(i).step.values
    # the normal at first touch: from the positions at the last step before it
    touch_row = max(int(np.searchsorted(run.particle(i).time.values, float(e["start_time"]))) - 1, 0)
    xi, _, _ = _state(run, i, touch_row)
    _, vi0, wi0 = _state(run, i, 0)
    _, vi1, wi1 = _state(run, i, len(steps) - 1)
    ri = _radius(run, i)
    if j < 0:
        n = _wall_normal(run, -j - 1)
        vj0 = vj1 = wj0 = wj1 = np.zeros(3)
        rj = 0.0
    else:
        xj, _, _ = _state(run, j, touch_row)
        n = (xi - xj) / np.linalg.norm(xi - xj)
        _, vj0, wj0 = _state(run, j, 0)
        _, vj1, wj1 = _state(run, j, len(steps) - 1)
        rj = _radius(run, j)

    def split(vi, vj, wi, wj):
        vr = vi - vj
        vc = vr - np.cross(ri * wi + rj * wj, n)
        vn = float(vc @ n)
        return vr, vn, vc - vn * n

    vr0, vn0, vt0 = split(vi0, vj0, wi0, wj0)
    vr1, vn1, vt1 = split(vi1, vj1, wi1, wj1)
    if vn0 != 0.0:
        out["normal_restitution"] = -vn1 / vn0
    if np.linalg.norm(vt0) > 0.0:
        sign = 1.0 if float(vt1 @ vt0) >= 0.0 else -1.0
        out["tangential_restitution"] = -sign * float(np.linalg.norm(vt1) / np.linalg.norm(vt0))
    vrt1 = vr1 - float(vr1 @ n) * n
    out["rebound_angle_deg"] = math.degrees(math.atan2(float(np.linalg.norm(vrt1)), float(vr1 @ n)))
    out["incidence_angle_deg"] = math.degrees(math.atan2(float(np.linalg.norm(vr0 - float(vr0 @ n) * n)),
                                                         -float(vr0 @ n)))
    out["normal_velocity_before"] = vn0
    out["tangential_velocity_before"] = float(np.linalg.norm(vr0 - float(vr0 @ n) * n))
    out["tangential_velocity_after"] = float(np.linalg.norm(vrt1))
    out["spin_i"] = float(np.linalg.norm(wi1))
    if j >= 0:
        out["spin_j"] = float(np.linalg.norm(wj1))
    return out

