"""The critical time step predictions (harness/analysis/critical_dt.py) against hand-computed numbers."""
import math
import unittest

from harness.analysis import critical_dt as cd
from harness.core.resolved_case import Material, PairParameters, Particle, ResolvedCase, Wall


def hooke_wall_case(z, vz, kn=1e5, mass=1e-5, beta=-0.75, kappa=2.0 / 7.0, gravity=(0.0, 0.0, 0.0),
                    youngs=1e3, tangential="proposed", friction=0.5):
    """A sphere of radius 1e-3 above the plane z = 0, linear spring-dashpot (liggghts damping:
    gamma_n = -2 beta sqrt(m k), so zeta_n = -beta)."""
    pair = PairParameters(normal="hooke", damping="liggghts", kn=kn, youngs_eff=youngs, shear_eff=youngs / 3.0,
                          beta=beta, damping_coefficient=0.0, kt_over_kn=kappa, tangential_damping_ratio=None,
                          limit_force=False)
    return ResolvedCase(
        file="synthetic.yaml", name="synthetic", case_json_text="{}", case={}, dt=1e-7, steps=1000, output_every=1,
        output_energy=True, tangential=tangential, coulomb_check="elastic",
        materials=[Material("m", youngs, 0.25, 2500.0)],
        particles=[Particle(0, 1, 0, 1e-3, mass, [0.0, 0.0, z], [0.0, 0.0, vz], [0.0, 0.0, 0.0])],
        walls=[Wall(0, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], 0)], pairs=[[pair]], friction=friction,
        gravity=list(gravity), restitution=0.5)


class Formulas(unittest.TestCase):
    def test_rayleigh_glass_1mm(self):
        # G = 7e10 / 2.5 = 2.8e10; sqrt(2500 / 2.8e10) = 2.988072e-4; pi * 1e-3 * that = 9.387253e-7;
        # 0.1631 * 0.25 + 0.8766 = 0.917375  ->  1.023279e-6 s
        self.assertAlmostEqual(cd.rayleigh_dt(1e-3, 2500.0, 7e10, 0.25) / 1.023279e-6, 1.0, places=6)

    def test_hertz_contact_time(self):
        # m* = 32, R* = E* = v = 1: (32^2)^(1/5) = 4, t_c = 2.868 * 4
        self.assertAlmostEqual(cd.hertz_contact_time(1.0, 32.0, 1.0, 1.0), 11.472, places=12)
        # delta_max = (15 * 32 / 16)^(2/5) = 30^0.4 = 3.898060
        self.assertAlmostEqual(cd.hertz_max_overlap(1.0, 32.0, 1.0, 1.0), 3.898060, places=6)

    def test_oscillator_limits(self):
        # k = 1e10, m = 1: omega = 1e5, 2/omega = 2e-5; zeta = 0.75: sqrt(1.5625) - 0.75 = 0.5
        undamped, damped = cd.oscillator_dt(1e10, 1.0, 0.75)
        self.assertAlmostEqual(undamped, 2e-5, places=18)
        self.assertAlmostEqual(damped, 1e-5, places=18)
        self.assertEqual(cd.oscillator_dt(1e10, 1.0)[1], cd.oscillator_dt(1e10, 1.0)[0])

    def test_damping_ratio_and_tangential_mass(self):
        self.assertAlmostEqual(cd.damping_ratio(2.0 * 0.75 * math.sqrt(3.0 * 5.0), 3.0, 5.0), 0.75, places=15)
        self.assertAlmostEqual(cd.tangential_mass(7.0), 2.0, places=15)

    def test_linear_contact_time(self):
        # k/m = 1e10, zeta = 0.75: pi / (1e5 sqrt(1 - 0.5625)) = 4.749642e-5
        gamma = 2.0 * 0.75 * math.sqrt(1e-5 * 1e5)
        self.assertAlmostEqual(cd.linear_contact_time(1e5, 1e-5, gamma) / 4.749642e-5, 1.0, places=6)
        self.assertEqual(cd.linear_contact_time(1e5, 1e-5, 10.0 * gamma), math.inf)


class FirstTouch(unittest.TestCase):
    def test_straight_approach(self):
        # gap 1e-6 m closed at 2 m/s: touch at 5e-7 s with impact speed 2
        t = cd.first_touches(hooke_wall_case(1e-3 + 1e-6, -2.0))
        self.assertEqual(len(t), 1)
        self.assertAlmostEqual(t[0].time, 5e-7, places=16)
        self.assertAlmostEqual(t[0].impact_speed, 2.0, places=9)

    def test_falling_under_gravity(self):
        # dropped from 1 mm above touch: t = sqrt(2 h / g) = 0.0142784 s, v = g t = 0.1400714 m/s
        t = cd.first_touches(hooke_wall_case(2e-3, 0.0, gravity=(0.0, 0.0, -9.81)))
        self.assertAlmostEqual(t[0].time, 0.0142784, places=7)
        self.assertAlmostEqual(t[0].impact_speed, 0.1400714, places=7)

    def test_receding_never_touches(self):
        self.assertEqual(cd.first_touches(hooke_wall_case(2e-3, +1.0)), [])

    def test_initial_overlap_gives_the_energy_equivalent_speed(self):
        # at rest, overlap 1e-6 m: 1/2 m v^2 = 1/2 k delta^2 -> v = sqrt(k/m) delta = 1e5 * 1e-6 = 0.1
        t = cd.first_touches(hooke_wall_case(1e-3 - 1e-6, 0.0))
        self.assertAlmostEqual(t[0].time, 0.0)
        self.assertAlmostEqual(t[0].impact_speed, 0.1, places=9)


class Prediction(unittest.TestCase):
    def test_hooke_wall_limits_and_binding(self):
        # k_n = 1e5, m = 1e-5: 2/omega_n = 2e-5, zeta_n = 0.75 -> damped 1e-5.
        # kappa = 2/7, m_t = 2/7 m: omega_t = omega_n, 2/omega_t = 2e-5; gamma_t = sqrt(k_t/k_n) gamma_n,
        # zeta_t = 0.75 sqrt(7/2) = 1.403122 -> 2e-5 (sqrt(1 + 1.96875) - 1.403122) = 6.397691e-6.
        # E = 1e3 makes the Rayleigh time (0.03 s) irrelevant.
        p = cd.predict(hooke_wall_case(1e-3 + 1e-6, -1.0))
        self.assertEqual(p.t_c_formula, "linear")
        self.assertAlmostEqual(p.t_c / 4.749642e-5, 1.0, places=6)
        self.assertAlmostEqual(p.dt_osc_normal, 2e-5, places=15)
        self.assertAlmostEqual(p.dt_osc_normal_damped, 1e-5, places=15)
        self.assertAlmostEqual(p.dt_osc_tangential, 2e-5, places=15)
        self.assertAlmostEqual(p.zeta_tangential, 1.403122, places=6)
        self.assertAlmostEqual(p.dt_osc_tangential_damped / 6.397691e-6, 1.0, places=6)
        self.assertEqual(p.binding, "oscillator_normal_damped")
        self.assertEqual(p.predicted, p.dt_osc_normal_damped)
        self.assertEqual(p.binding_integrator, "oscillator_tangential_damped")

    def test_rayleigh_binds_for_a_stiff_material(self):
        # E = 7e10 (R = 1 mm, rho = 2500): dt_R = 1.023e-6 s < 1e-5 s
        p = cd.predict(hooke_wall_case(1e-3 + 1e-6, -1.0, youngs=7e10))
        self.assertEqual(p.binding, "rayleigh")
        self.assertAlmostEqual(p.dt_rayleigh / 1.023279e-6, 1.0, places=6)

    def test_no_tangential_limit_without_friction(self):
        p = cd.predict(hooke_wall_case(1e-3 + 1e-6, -1.0, friction=0.0))
        self.assertIsNone(p.dt_osc_tangential)
        self.assertEqual(p.binding_integrator, "oscillator_normal_damped")

    def test_no_contact_is_an_error(self):
        with self.assertRaises(ValueError):
            cd.predict(hooke_wall_case(2e-3, +1.0))


if __name__ == "__main__":
    unittest.main()


class WarnedBeforeTheRun(unittest.TestCase):
    """`harness run` prints the dt warning before the run starts, not after (issue: a dt of twice the
    contact time ran to its end first), and does not repeat it after the run."""

    def test_order(self):
        import contextlib
        import io
        import tempfile
        from pathlib import Path
        from types import SimpleNamespace
        from unittest import mock

        from harness.commands import run_command

        case = hooke_wall_case(z=1.05e-3, vz=-1.0)  # t_c = pi sqrt(m/k) ~ 3.1e-5 s
        case.dt = 2.0 * cd.predict(case).t_c
        err = io.StringIO()
        seen_at_run = []

        def fake_run(case_path, code, overrides, out, plugin=False):
            seen_at_run.append(err.getvalue())
            (out / "summary.json").write_text('{"warnings": []}')
            return 0

        with tempfile.TemporaryDirectory() as tmp, contextlib.redirect_stderr(err), \
                mock.patch.object(run_command, "run_code", fake_run), \
                mock.patch.object(run_command.resolved_case, "resolve", lambda *a, **k: case):
            args = SimpleNamespace(case=Path("synthetic.yaml"), code="native", overrides=[], out=Path(tmp),
                                   plugin=False)
            self.assertEqual(run_command.run(args), 0)
            summary = (Path(tmp) / "summary.json").read_text()
        self.assertIn("exceeds the predicted critical time step", seen_at_run[0])
        self.assertEqual(err.getvalue().count("exceeds the predicted critical time step"), 1)
        self.assertIn("exceeds the predicted critical time step", summary)
