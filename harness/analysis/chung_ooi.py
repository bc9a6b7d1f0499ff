"""The quantities Chung & Ooi (2011) plot, measured on one run (MODEL.md §8, cases/chung_ooi/data/README.md).

Geometry of the families (cases/chung_ooi/generate.py): the normal along +z (from sphere 2 or the wall to
sphere 1), the tangential direction +x, spins about y. Before and after the impact are the first and last
rows of the trajectory (the run starts before the touch and ends after the separation; no gravity). With
particle 1 (`i`) and particle 2 (`j`, absent on a wall), u = v_i - v_j:

    v_n   = -u_z (approach speed, > 0),            v_n' = u_z' (separation speed)
    v_t   = u_x (centre),                           v_ct = u_x - R_i w_iy - R_j w_jy (contact point)

The paper's signs (data/README.md): w' is reported as -w_iy (negative in tests 4 and 5 with this geometry);
the contact-point quantities are signed along +x, the direction of the incoming contact-point velocity.
"""
import math

import numpy as np

from harness.analysis.observables import first_episode_extremes
from harness.core.runs import Run

#: the table's measured columns, in order
COLUMNS = ["vn_before", "vt_before", "vct_before", "w_before", "vn_after", "vt_after", "vct_after", "w_after",
           "restitution_measured", "max_overlap", "max_normal_force", "contact_time", "contact_episodes",
           # the paper's quantities and normalisations (data/README.md, "Files")
           "overlap_um", "normal_force_kN", "contact_time_us", "max_normal_force_N",
           "et_centre", "omega_after_paper", "rebound_angle_contact_deg", "incidence_deg",
           "vt_over_mu_vn", "vtc_after_over_mu_vn_after", "r_omega_after_over_mu_vn",
           "x_3p5_mu_1pe_vn_over_vt", "beta_contact", "tan_incidence_contact", "tan_recoil_contact",
           "omega_initial", "sliding_ratio", "friction_impulse_ratio"]


def _radius(run: Run, pid):
    for p in run.summary["case"]["particles"]:
        if int(p["id"]) == int(pid):
            return float(p["radius"])
    raise KeyError(pid)


def _ratio(a, b):
    return a / b if b != 0.0 else math.nan


def measure(run: Run):
    """The row of measured quantities of one run (COLUMNS; nan where a quantity does not apply)."""
    case = run.summary["case"]
    contact = case.get("contact") or {}
    mu = float(contact.get("friction", 0.0))
    e_nominal = float(contact.get("restitution", 1.0))
    ids = run.particle_ids
    pi = run.particle(ids[0])
    pj = run.particle(ids[1]) if len(ids) > 1 else None
    ri = _radius(run, ids[0])
    rj = _radius(run, ids[1]) if pj is not None else 0.0

    def state(row):
        a = pi.iloc[row]
        v = np.array([a.vx, a.vy, a.vz])
        w = a.wy
        if pj is not None:
            b = pj.iloc[row]
            v = v - np.array([b.vx, b.vy, b.vz])
            wj = b.wy
        else:
            wj = 0.0
        return v, w, v[0] - ri * w - rj * wj

    u0, w0, vct0 = state(0)
    u1, w1, vct1 = state(len(pi) - 1)
    out = {k: math.nan for k in COLUMNS}
    vn0, vn1 = -u0[2], u1[2]
    out.update(vn_before=vn0, vt_before=u0[0], vct_before=vct0, w_before=-w0, vn_after=vn1, vt_after=pi.iloc[-1].vx,
               vct_after=vct1, w_after=-w1, restitution_measured=_ratio(vn1, vn0))
    episodes = run.summary.get("contacts") or []
    out["contact_episodes"] = float(run.summary.get("contact_episodes", len(episodes)))
    first = first_episode_extremes(run)
    out["max_overlap"] = first.get("max_overlap", math.nan)
    out["max_normal_force"] = first.get("max_normal_force", math.nan)
    out["contact_time"] = first.get("contact_duration", math.nan)
    out["overlap_um"] = out["max_overlap"] * 1e6
    out["normal_force_kN"] = out["max_normal_force"] * 1e-3
    out["max_normal_force_N"] = out["max_normal_force"]
    out["contact_time_us"] = out["contact_time"] * 1e6
    # test 4: centre restitution, spin, rebound angle of the contact point, against the incidence angle
    out["et_centre"] = _ratio(u1[0], u0[0])
    out["omega_after_paper"] = -w1
    out["omega_initial"] = -w0
    out["rebound_angle_contact_deg"] = math.degrees(math.atan2(vct1, vn1)) if vn1 > 0 else math.nan
    out["incidence_deg"] = math.degrees(math.atan2(u0[0], vn0))
    if mu > 0 and vn0 > 0:
        # test 5: the incidence and the responses normalised by mu V_n (e = 1 there)
        out["vt_over_mu_vn"] = u0[0] / (mu * vn0)
        out["vtc_after_over_mu_vn_after"] = _ratio(vct1, mu * vn1)
        out["r_omega_after_over_mu_vn"] = ri * (-w1) / (mu * vn0)
        # tests 6, 8: x = 3.5 mu (1 + e) V_n / V_tc with the input e (the paper's axis)
        out["x_3p5_mu_1pe_vn_over_vt"] = _ratio(3.5 * mu * (1 + e_nominal) * vn0, vct0)
        # tan(theta_c) over the rigid-body onset 3.5 mu (1 + e) with the measured e: > 1 slides throughout
        out["sliding_ratio"] = _ratio(abs(vct0) / vn0, 3.5 * mu * (1 + out["restitution_measured"]))
    # the tangential impulse over mu times the normal impulse, summed over the contact steps: 1 when the
    # tangential force sits on mu F_n throughout (the rigid-body theory's assumption, MODEL.md §8.4)
    c = run.contacts
    if mu > 0 and not c.empty:
        out["friction_impulse_ratio"] = float(np.hypot(np.hypot(c.ftx, c.fty), c.ftz).sum() /
                                              (mu * np.abs(c.fn).sum()))
    out["beta_contact"] = -_ratio(vct1, vct0)
    out["tan_incidence_contact"] = _ratio(vct0, vn0)
    out["tan_recoil_contact"] = _ratio(vct1, vn1)
    return out


def force_curve(run: Run):
    """The first contact's (time from first touch in us, overlap in um, normal force in kN), step by step."""
    c = run.contacts
    if c.empty:
        return np.zeros((0, 3))
    first = c[(c.i == c.i.iloc[0]) & (c.j == c.j.iloc[0])]
    start = float((run.summary.get("contacts") or [{}])[0].get("start_time", first.time.iloc[0]))
    return np.column_stack([(first.time.values - start) * 1e6, first.overlap.values * 1e6, first.fn.values * 1e-3])
