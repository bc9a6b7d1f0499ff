"""Writes the Chung & Ooi (2011) case families of this folder: one base case (base/NAME.yaml) and one
family file (NAME.yaml) per test and material. Run from the repository root:

    /usr/bin/python3 cases/chung_ooi/generate.py

The parameters are those of data/parameters.csv (Chung & Ooi 2011 via the Kratos Multiphysics project's
inputs, data/README.md). The geometry is the project's choice: the normal along +z, the tangential
direction +x, spins about y; a sphere starts a small gap (2 % of its contact time at its normal speed)
from its partner, so the run covers the approach, the contact and the rebound; no gravity. The time step
is the Hertz contact time (MODEL.md §7.1) at the family's fastest normal impact over 500; the run length of
each point is the approach plus 1.6 contact times at its own normal speed.
"""
import math
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
STEPS_PER_CONTACT = 500
TC_FACTOR = 2.8683  # MODEL.md §7.1: t_c = 2.8683 (m*^2 / (R* E*^2 v))^(1/5)

MATERIALS = {  # E, nu, rho (data/parameters.csv)
    "glass": (4.8e10, 0.20, 2800.0),
    "limestone": (2.0e10, 0.25, 2500.0),
    "aluminium_alloy_t2": (7.0e10, 0.30, 2699.0),
    "magnesium_alloy": (4.0e10, 0.35, 1800.0),
    "aluminium_oxide": (3.8e11, 0.23, 4000.0),
    "cast_iron": (1.0e11, 0.25, 7000.0),
    "aluminium_alloy": (7.0e10, 0.33, 2700.0),
    "steel": (2.08e11, 0.30, 7850.0),
    "polyethylene": (1.0e9, 0.40, 1400.0),
    "nylon": (2.5e9, 0.40, 1000.0),
    "copper": (1.2e11, 0.35, 8900.0),
}
LABEL = {"aluminium_alloy_t2": "aluminium alloy", "aluminium_oxide": "aluminium oxide", "cast_iron": "cast iron",
         "magnesium_alloy": "magnesium alloy", "aluminium_alloy": "aluminium alloy"}
ANGLES = list(range(5, 90, 5))


def mass(r, rho):
    return 4.0 / 3.0 * math.pi * r ** 3 * rho


def e_star(mat_a, mat_b=None):
    ea, na, _ = MATERIALS[mat_a]
    if mat_b is None:  # rigid plane
        return ea / (1 - na * na)
    eb, nb, _ = mat_b
    return 1.0 / ((1 - na * na) / ea + (1 - nb * nb) / eb)


def hertz_tc(m_eff, r_eff, es, v):
    return TC_FACTOR * (m_eff * m_eff / (r_eff * es * es * v)) ** 0.2


def r17(x):
    return float(f"{x:.17g}")


def write(name, base, family):
    (HERE / "base").mkdir(exist_ok=True)
    (HERE / "base" / f"{name}.yaml").write_text(
        "# written by cases/chung_ooi/generate.py (the base case of the family ../" + name + ".yaml)\n" +
        yaml.safe_dump(base, sort_keys=False, default_flow_style=None, width=200))
    (HERE / f"{name}.yaml").write_text(
        "# written by cases/chung_ooi/generate.py; format: cases/README.md (families)\n" +
        yaml.safe_dump(family, sort_keys=False, default_flow_style=None, width=200))


def material_block(*names, scale=None):
    out = {}
    for n in names:
        e, nu, rho = MATERIALS[n]
        out[n] = {"youngs_modulus": e, "poisson_ratio": nu, "density": rho}
    return out


def contact(normal="hertz", e=1.0, mu=0.0, **extra):
    """The contact block; every Hertz family clamps the normal force at 0 (limit_force, MODEL.md §8.4: an
    attractive end of a damped contact adds friction impulse the rigid-body theory does not have)."""
    c = {"normal": normal, "damping": "liggghts", "tangential": "proposed", "restitution": e, "friction": mu,
         "limit_force": normal == "hertz"}
    c.update(extra)
    return c


def wall_point(mat, r, vt, vn, m_eff, es, dt, w0=0.0):
    """The --set overrides of one sphere-on-rigid-plane point: position, velocity, spin, duration."""
    tc = hertz_tc(m_eff, r, es, vn)
    gap = 0.02 * tc * vn
    return {"particles.0.position": [0.0, 0.0, r17(r + gap)],
            "particles.0.velocity": [r17(vt), 0.0, r17(-vn)],
            "particles.0.angular_velocity": [0.0, r17(w0), 0.0],
            "time.duration": r17(gap / vn + 1.6 * tc)}


#: tests 6 and 8 (e = 0.5, a strongly damped contact): models whose tangential impulse is not mu J_n, so that
#: the rigid-body limit (MODEL.md §8.4) does not hold for them; measured in every run (friction_impulse_ratio)
DAMPED_SLIDING_DEVIATIONS = [
    {"models": ["proposed", "liggghts_history", "incremental_rescale"],
     "reason": "Coulomb's limit on the elastic force alone: the tangential viscous force adds to mu F_n on the "
               "steps it acts (MODEL.md §7.3, §8.4), so the tangential impulse exceeds mu J_n in a damped contact"},
    {"models": ["lammps_linear_history", "lammps_mindlin", "lammps_mindlin_rescale"],
     "reason": "displacement history with the total-force check: the tangential force falls below mu F_n on "
               "part of the damped contact (measured stick steps), so the tangential impulse is below mu J_n"},
]


def family_doc(name, test, material, description, variable, unit, points, paper, dt_note, known=None):
    doc = {"family": name, "test": test, "material": LABEL.get(material, material).replace("_", " "),
            "description": description,
            "source": "Chung & Ooi (2011) Granular Matter 13:643-656, test %d; parameters: data/parameters.csv "
                      "(via the Kratos Multiphysics project, data/README.md)" % test,
            "base": f"base/{name}.yaml", "time_step": dt_note,
            "sweep": {"variable": variable, "unit": unit, "points": points},
            "paper": paper}
    if known:
        doc["known_deviations"] = known
    return doc


def wall_base(name, desc, mat, r, e, mu, dt, normal="hertz", **extra):
    return {"name": name, "description": desc, "time": {"dt": r17(dt), "duration": r17(1000 * dt)},
            "materials": material_block(mat),
            "contact": contact(normal, e, mu, **extra),
            "particles": [{"id": 1, "material": mat, "radius": r, "position": [0.0, 0.0, r * 1.001],
                           "velocity": [0.0, 0.0, -1.0], "angular_velocity": [0.0, 0.0, 0.0]}],
            "walls": [{"type": "plane", "point": [0.0, 0.0, 0.0], "normal": [0.0, 0.0, 1.0], "material": mat,
                       "rigid": True}],
            "output": {"every": 1, "energy": True}}


def head_on_pair(name, desc, mat, r, v, e, mu):
    """Two equal spheres of `mat` closing head-on along z at v each, a gap of 2 % of the
    Hertz contact time apart; the run lasts until 1.6 contact times after the touch."""
    e_, nu, rho = MATERIALS[mat]
    m = mass(r, rho)
    es = e_star(mat, MATERIALS[mat])
    tc = hertz_tc(m / 2, r / 2, es, 2 * v)
    dt = tc / STEPS_PER_CONTACT
    gap = 0.02 * tc * 2 * v
    return {"name": name, "description": desc,
            "time": {"dt": r17(dt), "duration": r17(gap / (2 * v) + 1.6 * tc)},
            "materials": material_block(mat), "contact": contact("hertz", e, mu),
            "particles": [{"id": 1, "material": mat, "radius": r, "position": [0.0, 0.0, r17(r + gap / 2)],
                           "velocity": [0.0, 0.0, -v], "angular_velocity": [0.0, 0.0, 0.0]},
                          {"id": 2, "material": mat, "radius": r, "position": [0.0, 0.0, r17(-r - gap / 2)],
                           "velocity": [0.0, 0.0, v], "angular_velocity": [0.0, 0.0, 0.0]}],
            "output": {"every": 1, "energy": True}}


def test1(mat):
    name = f"test1_{mat}"
    r, v = 0.010, 10.0
    base = head_on_pair(name, f"Chung & Ooi test 1: two {mat} spheres (R = 10 mm), 10 m/s each, head-on, "
                              "elastic (e = 1), Hertz", mat, r, v, 1.0, 0.35)
    paper = []
    if mat == "glass":
        paper = [{"file": "data/test1_normal_force_vs_overlap.csv", "series": "Chung-Ooi figure curve glass",
                  "curve": "overlap_um:normal_force_kN", "kind": "paper"},
                 {"file": "data/test1_normal_force_vs_time.csv", "series": "Chung-Ooi figure curve glass",
                  "curve": "time_us:normal_force_kN", "kind": "paper"}]
    else:
        paper = [{"file": "data/test1_test2_max_normal_force_reference.csv", "series": "Kratos reference value "
                  "(equals Hertz theory)", "value": "max_normal_force_N", "kind": "reference value"}]
    write(name, base, family_doc(name, 1, mat, f"test 1, {mat}: one head-on impact (the paper's single point)",
                                 "impact_speed", "m/s", [{"value": v, "set": {}}], paper, "t_c/500"))


def test2(mat, label):
    name = f"test2_{label}"
    r, v = 0.10, 0.2
    e_, nu, rho = MATERIALS[mat]
    m = mass(r, rho)
    es = e_star(mat)
    tc = hertz_tc(m, r, es, v)
    dt = tc / STEPS_PER_CONTACT
    base = wall_base(name, f"Chung & Ooi test 2: {label.replace('_', ' ')} sphere (R = 0.1 m) on a rigid plane at "
                           "0.2 m/s, elastic, Hertz", mat, r, 1.0, 0.0, dt)
    pt = wall_point(mat, r, 0.0, v, m, es, dt)
    base["particles"][0]["position"] = pt["particles.0.position"]
    base["particles"][0]["velocity"] = pt["particles.0.velocity"]
    base["time"]["duration"] = pt["time.duration"]
    if label == "aluminium_alloy":
        paper = [{"file": "data/test2_normal_force_vs_displacement.csv",
                  "series": "Chung-Ooi figure curve aluminium alloy", "curve": "overlap_um:normal_force_kN",
                  "kind": "paper"}]
    else:
        paper = [{"file": "data/test1_test2_max_normal_force_reference.csv", "series": "Kratos reference value "
                  "(equals Hertz theory)", "value": "max_normal_force_N", "kind": "reference value"}]
    write(name, base, family_doc(name, 2, label, f"test 2, {label.replace('_', ' ')}: one normal impact on a rigid "
                                 "plane", "impact_speed", "m/s", [{"value": v, "set": {}}], paper, "t_c/500"))


def test3(mat):
    name = f"test3_{mat}"
    r, v = 0.0025, 3.9
    e_, nu, rho = MATERIALS[mat]
    m = mass(r, rho)
    tc = hertz_tc(m, r, e_star(mat), v)
    kn = m * (math.pi / tc) ** 2  # the linear spring of the same contact time (MODEL.md §8.2)
    dt = tc / STEPS_PER_CONTACT
    base = wall_base(name, f"Chung & Ooi test 3: {mat.replace('_', ' ')} sphere (R = 2.5 mm) on a rigid plane at "
                           "3.9 m/s, linear spring-dashpot of the Hertz contact time", mat, r, 0.5, 0.0, dt,
                     normal="hooke", kn=r17(kn), tangential_damping_ratio=0.0)
    gap = 0.02 * tc * v
    base["particles"][0]["position"] = [0.0, 0.0, r17(r + gap)]
    base["particles"][0]["velocity"] = [0.0, 0.0, -v]
    base["time"]["duration"] = r17(gap / v + 1.6 * tc)
    points = [{"value": e, "set": {"contact.restitution": e}} for e in (0.2, 0.4, 0.6, 0.8, 1.0)]
    write(name, base, family_doc(name, 3, mat, f"test 3, {mat.replace('_', ' ')}: the input restitution swept "
                                 "(0 is outside the case format's (0, 1])", "restitution_input", "-", points, [],
                                 "t_c/500"))


def test4(mat):
    name = f"test4_{mat}"
    r, speed, e, mu = 0.0025, 3.9, 0.98, 0.092
    e_, nu, rho = MATERIALS[mat]
    m = mass(r, rho)
    es = e_star(mat)
    dt = hertz_tc(m, r, es, speed * math.cos(math.radians(5))) / STEPS_PER_CONTACT
    base = wall_base(name, f"Chung & Ooi test 4: {mat.replace('_', ' ')} sphere (R = 2.5 mm) on a rigid plane, "
                           "3.9 m/s at an incidence angle, e = 0.98, mu = 0.092", mat, r, e, mu, dt)
    points = []
    for a in ANGLES:
        th = math.radians(a)
        points.append({"value": a, "set": wall_point(mat, r, speed * math.sin(th), speed * math.cos(th), m, es, dt)})
    base["particles"][0].update(position=points[0]["set"]["particles.0.position"],
                                velocity=points[0]["set"]["particles.0.velocity"])
    base["time"]["duration"] = points[0]["set"]["time.duration"]
    lab = LABEL[mat]
    paper = []
    for f, y in (("test4_tangential_restitution_vs_incidence.csv", "et_centre"),
                 ("test4_final_angular_velocity_vs_incidence.csv", "omega_after_paper"),
                 ("test4_rebound_angle_vs_incidence.csv", "rebound_angle_contact_deg")):
        paper.append({"file": f"data/{f}", "series": f"Chung-Ooi DEM {lab}", "curve": f"incidence_deg:{y}",
                      "kind": "paper"})
        if mat == "aluminium_oxide":
            paper.append({"file": f"data/{f}", "series": "Kharaz 2001 experiment", "curve": f"incidence_deg:{y}",
                          "kind": "experiment"})
    write(name, base, family_doc(name, 4, mat, f"test 4, {lab}: incidence angle 5-85 degrees at 3.9 m/s",
                                 "incidence_deg", "deg", points, paper, "t_c/500 at 5 degrees"))


def test5(mat):
    name = f"test5_{mat}"
    r, vn, e, mu = 1.0e-5, 5.0, 1.0, 0.3
    e_, nu, rho = MATERIALS[mat]
    m = mass(r, rho)
    es = e_star(mat)
    dt = hertz_tc(m, r, es, vn) / STEPS_PER_CONTACT
    base = wall_base(name, f"Chung & Ooi test 5: {mat} sphere (R = 10 um) on a rigid plane, Vn = 5 m/s, "
                           "tangential speed swept, e = 1, mu = 0.3", mat, r, e, mu, dt)
    xs = [0.1, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 14.0, 20.0]
    points = [{"value": x, "set": wall_point(mat, r, x * mu * vn, vn, m, es, dt)} for x in xs]
    base["particles"][0].update(position=points[0]["set"]["particles.0.position"],
                                velocity=points[0]["set"]["particles.0.velocity"])
    base["time"]["duration"] = points[0]["set"]["time.duration"]
    paper = [{"file": "data/test5_normalised_recoil_vs_normalised_incidence.csv", "series": f"Chung-Ooi DEM {mat}",
              "curve": "vt_over_mu_vn:vtc_after_over_mu_vn_after", "kind": "paper"},
             {"file": "data/test5_normalised_angular_velocity_vs_normalised_incidence.csv",
              "series": f"Chung-Ooi DEM {mat}", "curve": "vt_over_mu_vn:r_omega_after_over_mu_vn", "kind": "paper"},
             {"file": "data/test5_normalised_recoil_vs_normalised_incidence.csv", "series": "FEM",
              "curve": "vt_over_mu_vn:vtc_after_over_mu_vn_after", "kind": "FEM"},
             {"file": "data/test5_normalised_angular_velocity_vs_normalised_incidence.csv", "series": "FEM",
              "curve": "vt_over_mu_vn:r_omega_after_over_mu_vn", "kind": "FEM"}]
    write(name, base, family_doc(name, 5, mat, f"test 5, {mat}: Vt/(mu Vn) from 0.1 to 20 at Vn = 5 m/s",
                                 "vt_over_mu_vn", "-", points, paper, "t_c/500"))


def spin_points_wall(mat, r, vn, m, es, dt):
    pts = []
    for a in ANGLES:
        w0 = vn * math.tan(math.radians(a)) / r
        pts.append({"value": a, "set": wall_point(mat, r, 0.0, vn, m, es, dt, w0=-w0)})
    return pts


def test6(mat):
    name = f"test6_{mat}"
    r, vn, e, mu = 0.10, 0.2, 0.5, 0.4
    e_, nu, rho = MATERIALS[mat]
    m = mass(r, rho)
    es = e_star(mat)
    dt = hertz_tc(m, r, es, vn) / STEPS_PER_CONTACT
    base = wall_base(name, f"Chung & Ooi test 6: spinning {mat.replace('_', ' ')} sphere (R = 0.1 m) on a rigid "
                           "plane, Vn = 0.2 m/s, contact-point speed R w0 = 0.2 tan(theta), e = 0.5, mu = 0.4",
                     mat, r, e, mu, dt)
    points = spin_points_wall(mat, r, vn, m, es, dt)
    base["particles"][0].update(position=points[0]["set"]["particles.0.position"],
                                velocity=points[0]["set"]["particles.0.velocity"],
                                angular_velocity=points[0]["set"]["particles.0.angular_velocity"])
    base["time"]["duration"] = points[0]["set"]["time.duration"]
    lab = LABEL.get(mat, mat)
    paper = [{"file": "data/test6_contact_tangential_restitution_vs_x.csv", "series": f"Chung-Ooi DEM {lab}",
              "curve": "x_3p5_mu_1pe_vn_over_vt:beta_contact", "kind": "paper"},
             {"file": "data/test6_tan_recoil_vs_tan_incidence.csv", "series": f"Chung-Ooi DEM {lab}",
              "curve": "tan_incidence_contact:tan_recoil_contact", "kind": "paper"}]
    write(name, base, family_doc(name, 6, mat, f"test 6, {lab}: initial spin w0 = 2 tan(theta), theta 5-85 deg",
                                 "theta_deg", "deg", points, paper, "t_c/500",
                                 known=DAMPED_SLIDING_DEVIATIONS))


def test7(mat):
    name = f"test7_{mat}"
    r, v, e, mu = 0.10, 0.2, 0.5, 0.4
    base = head_on_pair(name, f"Chung & Ooi test 7: two {mat.replace('_', ' ')} spheres (R = 0.1 m), "
                              "0.2 m/s each, head-on, equal and opposite spins, e = 0.5, mu = 0.4", mat, r, v, e, mu)
    points = []
    for a in ANGLES:
        w0 = v * math.tan(math.radians(a)) / r  # = 2 tan(theta)
        points.append({"value": r17(w0), "set": {"particles.0.angular_velocity": [0.0, r17(-w0), 0.0],
                                                 "particles.1.angular_velocity": [0.0, r17(w0), 0.0]}})
    paper = [{"file": "data/test7_final_tangential_velocity_vs_initial_angular_velocity.csv",
              "series": "analytical expectation tabulated by Kratos (not digitised)",
              "curve": "omega_initial:vt_after", "kind": "analytical table"},
             {"file": "data/test7_final_angular_velocity_vs_initial_angular_velocity.csv",
              "series": "analytical expectation tabulated by Kratos (not digitised)",
              "curve": "omega_initial:omega_after_paper", "kind": "analytical table"}]
    write(name, base, family_doc(name, 7, mat, f"test 7, {mat.replace('_', ' ')}: spins +-w0, w0 = 2 tan(theta), "
                                 "theta 5-85 deg", "omega_initial", "rad/s", points, paper, "t_c/500"))


def test8(mat, graphs):
    name = f"test8_{mat}"
    r1, r2, vn, e, mu = 0.10, 0.50, 0.2, 0.5, 0.4
    e_, nu, rho = MATERIALS[mat]
    heavy = (1000 * e_, nu, 1000 * rho)  # sphere 2 (Kratos' choice, data/README.md: unverified against the paper)
    m1, m2 = mass(r1, rho), mass(r2, heavy[2])
    m_eff, r_eff = m1 * m2 / (m1 + m2), r1 * r2 / (r1 + r2)
    es = e_star(mat, heavy)
    tc = hertz_tc(m_eff, r_eff, es, vn)
    dt = tc / STEPS_PER_CONTACT
    gap = 0.02 * tc * vn
    big = mat + "_x1000"
    base = {"name": name, "description": f"Chung & Ooi test 8: spinning {mat.replace('_', ' ')} sphere (R = 0.1 m) "
                                         "hits a sphere of R = 0.5 m at rest (1000 x density, 1000 x E: Kratos' "
                                         "choice), Vn = 0.2 m/s, e = 0.5, mu = 0.4",
            "time": {"dt": r17(dt), "duration": r17(gap / vn + 1.6 * tc)},
            "materials": {**material_block(mat), big: {"youngs_modulus": heavy[0], "poisson_ratio": nu,
                                                       "density": heavy[2]}},
            "contact": contact("hertz", e, mu),
            "particles": [{"id": 1, "material": mat, "radius": r1, "position": [0.0, 0.0, r17(r1 + r2 + gap)],
                           "velocity": [0.0, 0.0, -vn], "angular_velocity": [0.0, 0.0, 0.0]},
                          {"id": 2, "material": big, "radius": r2, "position": [0.0, 0.0, 0.0],
                           "velocity": [0.0, 0.0, 0.0], "angular_velocity": [0.0, 0.0, 0.0]}],
            "output": {"every": 1, "energy": True}}
    points = []
    for a in ANGLES:
        w0 = vn * math.tan(math.radians(a)) / r1
        points.append({"value": a, "set": {"particles.0.angular_velocity": [0.0, r17(-w0), 0.0]}})
    paper = []
    for g, f, curve in graphs:
        for s in ("Chung-Ooi DEM two spheres case A", "Chung-Ooi DEM two spheres case B"):
            paper.append({"file": f"data/{f}", "series": s, "curve": curve, "kind": "paper", "graph": g})
    write(name, base, family_doc(name, 8, mat, f"test 8, {mat.replace('_', ' ')}: sphere 1 spinning at "
                                 "w0 = 2 tan(theta), theta 5-85 deg", "theta_deg", "deg", points, paper, "t_c/500",
                                 known=DAMPED_SLIDING_DEVIATIONS))


def main():
    test1("glass"); test1("limestone")
    test2("aluminium_alloy_t2", "aluminium_alloy"); test2("magnesium_alloy", "magnesium_alloy")
    test3("aluminium_oxide"); test3("cast_iron")
    test4("aluminium_oxide"); test4("aluminium_alloy")
    test5("steel"); test5("polyethylene")
    test6("aluminium_alloy"); test6("nylon")
    test7("aluminium_alloy"); test7("copper")
    beta, recoil = "x_3p5_mu_1pe_vn_over_vt:beta_contact", "tan_incidence_contact:tan_recoil_contact"
    test8("aluminium_alloy", [(1, "test8_graph1_contact_tangential_restitution_vs_x.csv", beta),
                              (2, "test8_graph2_tan_recoil_vs_tan_incidence.csv", recoil)])
    test8("nylon", [(3, "test8_graph3_contact_tangential_restitution_vs_x.csv", beta),
                    (4, "test8_graph4_tan_recoil_vs_tan_incidence.csv", recoil)])


if __name__ == "__main__":
    main()
