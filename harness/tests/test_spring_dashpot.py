"""The linear spring-dashpot's restitution (MODEL.md §2 and §7.1, harness/analysis/analytical.py): the closed
form e = exp(-pi gamma / (2 m* omega_d)) against a fine integration of the oscillator with the contact ended
where the overlap returns to zero (the native criterion), the other criterion (force zero: limit_force) apart
from it, the liggghts damping's design value, and the kernel's gamma_n of each LAMMPS law (`demv law`) as the
oracle asks for it."""
import math
import unittest

from harness.analysis import analytical
from harness.core.errors import HarnessError

KN, M = 1.0e5, 5.235987755982988e-06  # N/m; m* of two glass spheres of R = 1 mm (kg)


def _rk4(kn, m, gamma, d, v, h):
    def acc(d, v):
        return -(kn * d + gamma * v) / m
    k1d, k1v = v, acc(d, v)
    k2d, k2v = v + 0.5 * h * k1v, acc(d + 0.5 * h * k1d, v + 0.5 * h * k1v)
    k3d, k3v = v + 0.5 * h * k2v, acc(d + 0.5 * h * k2d, v + 0.5 * h * k2v)
    k4d, k4v = v + h * k3v, acc(d + h * k3d, v + h * k3v)
    return d + h / 6.0 * (k1d + 2 * k2d + 2 * k3d + k4d), v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)


def integrate(kn, m, gamma, v0=1.0, end="overlap", steps=4000):
    """(contact time, restitution) of m delta'' = -kn delta - gamma delta', delta(0) = 0, delta'(0) = v0, by
    RK4 at `steps` steps per pi/omega_0, the end (`end`: "overlap" delta = 0, "force" kn delta + gamma delta'
    = 0) located by bisection on the last step's length."""
    h = math.pi / math.sqrt(kn / m) / steps
    def ended(d, v):
        return d <= 0.0 if end == "overlap" else kn * d + gamma * v <= 0.0
    t, d, v = 0.0, 0.0, v0
    for _ in range(100 * steps):
        d1, v1 = _rk4(kn, m, gamma, d, v, h)
        if ended(d1, v1):
            lo, hi = 0.0, h
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                if ended(*_rk4(kn, m, gamma, d, v, mid)):
                    hi = mid
                else:
                    lo = mid
            d1, v1 = _rk4(kn, m, gamma, d, v, hi)
            return t + hi, -v1 / v0
        t, d, v = t + h, d1, v1
    raise AssertionError("the contact did not end")


def force_end(kn, m, gamma):
    """MODEL.md §2: the force k delta + gamma delta' vanishes at omega_d t_F = pi/2 + atan((1 - 2 zeta^2) /
    (2 zeta sqrt(1 - zeta^2))); e_F = -delta'(t_F) / v0."""
    w0 = math.sqrt(kn / m)
    z = gamma / (2.0 * math.sqrt(kn * m))
    wd = w0 * math.sqrt(1.0 - z * z)
    t = (0.5 * math.pi + math.atan((1.0 - 2.0 * z * z) / (2.0 * z * math.sqrt(1.0 - z * z)))) / wd
    s = z * w0
    return t, -math.exp(-s * t) * (math.cos(wd * t) - s / wd * math.sin(wd * t))


class ClosedForm(unittest.TestCase):
    ZETAS = (0.02, 0.0723, 0.11, 0.3, 0.6, 0.75, 0.9)

    def test_overlap_end_is_the_closed_form(self):
        for z in self.ZETAS:
            gamma = 2.0 * z * math.sqrt(KN * M)
            ref = analytical.spring_dashpot_impact(KN, M, gamma)
            t, e = integrate(KN, M, gamma)
            self.assertAlmostEqual(ref["damping_ratio"], z, delta=1e-15)
            self.assertAlmostEqual(e, ref["normal_restitution"], delta=1e-10, msg=f"zeta {z}")
            self.assertAlmostEqual(t / ref["contact_duration"], 1.0, delta=1e-10, msg=f"zeta {z}")
            self.assertAlmostEqual(ref["normal_restitution"], math.exp(-math.pi * z / math.sqrt(1.0 - z * z)),
                                   delta=1e-15)

    def test_force_end_rebounds_faster(self):
        """limit_force: the contact ends earlier and the spheres leave faster; MODEL.md's t_F and e_F."""
        for z in self.ZETAS:
            gamma = 2.0 * z * math.sqrt(KN * M)
            t, e = integrate(KN, M, gamma, end="force")
            t_f, e_f = force_end(KN, M, gamma)
            ref = analytical.spring_dashpot_impact(KN, M, gamma)
            self.assertAlmostEqual(e, e_f, delta=1e-10, msg=f"zeta {z}")
            self.assertAlmostEqual(t / t_f, 1.0, delta=1e-10, msg=f"zeta {z}")
            self.assertGreater(e_f - ref["normal_restitution"], 1e-3 * z, msg=f"zeta {z}")
            self.assertLess(t_f, ref["contact_duration"])

    def test_liggghts_damping_gives_e(self):
        for e in (0.5, 0.7, 0.9, 0.99):
            beta = math.log(e) / math.sqrt(math.log(e) ** 2 + math.pi ** 2)
            ref = analytical.spring_dashpot_impact(KN, M, -2.0 * beta * math.sqrt(M * KN))
            self.assertAlmostEqual(ref["normal_restitution"], e, delta=1e-14)
            self.assertAlmostEqual(ref["damping_ratio"], -beta, delta=1e-15)
            lin = analytical.linear_impact(KN, M, beta, e)
            self.assertEqual(lin["normal_restitution"], e)
            self.assertEqual(lin["contact_duration"], ref["contact_duration"])

    def test_tsuji_restitution_of_model_md(self):
        """tsuji with hooke: zeta = alpha(c)/2, e from c alone (MODEL.md §2's table)."""
        from reference.exact_inputs import lammps_pair_tsuji_alpha
        for c, e in ((0.5, 0.58090), (0.7, 0.75476), (0.8, 0.83751), (0.9, 0.92024)):
            for m in (M, 2.0 * M):
                gamma = lammps_pair_tsuji_alpha(c) * math.sqrt(m * KN)
                self.assertAlmostEqual(analytical.spring_dashpot_impact(KN, m, gamma)["normal_restitution"], e,
                                       delta=5e-6)

    def test_overdamped_is_refused(self):
        with self.assertRaises(HarnessError):
            analytical.spring_dashpot_impact(KN, M, 2.0 * math.sqrt(KN * M))


def _pair(damping, c, normal="hooke", limit_force=False):
    """A pair object as `demv resolve` prints it (damping_coefficient_applied: tsuji's alpha(c))."""
    from reference.exact_inputs import lammps_pair_tsuji_alpha
    return {"materials": [0, 0], "normal": normal, "damping": damping, "kn": KN if normal == "hooke" else 0.0,
            "youngs_eff": 3.7333333333333336e10, "shear_eff": 1.4e10, "beta": -0.1,
            "damping_coefficient_applied": lammps_pair_tsuji_alpha(c) if damping == "tsuji" else c,
            "kt_over_kn": 1.0, "kt": None, "tangential_damping_ratio": None, "limit_force": limit_force}


class KernelDamping(unittest.TestCase):
    """constant_normal_damping asks the kernel (`demv law`) and refuses what the closed form does not cover."""
    R_EFF, DELTA = 5.0e-4, 2.0e-6

    def gamma(self, pair, m=M):
        return analytical.constant_normal_damping(pair, self.R_EFF, m, self.DELTA)

    def test_each_constant_law(self):
        from reference.exact_inputs import lammps_pair_tsuji_alpha
        for m in (M, 2.0 * M):
            self.assertEqual(self.gamma(_pair("velocity", 0.16), m), 0.16)
            self.assertAlmostEqual(self.gamma(_pair("mass_velocity", 2.0e4), m), 2.0e4 * m, delta=1e-15 * 2.0e4 * m)
            tsuji = lammps_pair_tsuji_alpha(0.7) * math.sqrt(m * KN)
            self.assertAlmostEqual(self.gamma(_pair("tsuji", 0.7), m), tsuji, delta=1e-15 * tsuji)
            liggghts = -2.0 * -0.1 * math.sqrt(m * KN)
            self.assertAlmostEqual(self.gamma(_pair("liggghts", 0.0), m), liggghts, delta=1e-15 * liggghts)

    def test_what_the_closed_form_does_not_cover_is_refused(self):
        for pair, word in ((_pair("viscoelastic", 3.0e9), "depend on the overlap"),
                           (_pair("velocity", 0.16, normal="hertz"), "hertz"),
                           (_pair("velocity", 0.16, limit_force=True), "limit_force")):
            with self.assertRaises(HarnessError) as cm:
                self.gamma(pair)
            self.assertIn(word, str(cm.exception))


if __name__ == "__main__":
    unittest.main()
