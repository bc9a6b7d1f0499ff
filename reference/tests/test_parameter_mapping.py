"""The case -> code input mapping (reference/exact_inputs.py, liggghts_mapping.py, lammps_mapping.py) against
numbers computed by hand from the formulas in reference/README.md."""
import math
import unittest

from harness.core import paths
from harness.core.resolved_case import resolve
from reference import liggghts_input
from reference import exact_inputs as ex
from reference import lammps_mapping, liggghts_mapping

GLASS_E, GLASS_NU = 7.0e10, 0.25


def beta(e):
    return math.log(e) / math.sqrt(math.log(e) ** 2 + math.pi ** 2)


class TsujiInput(unittest.TestCase):
    def test_polynomial(self):
        # alpha(1) = sum of the coefficients
        self.assertAlmostEqual(ex.lammps_pair_tsuji_alpha(1.0),
                               1.2728 - 4.2783 + 11.087 - 22.348 + 27.467 - 18.022 + 4.8218, places=13)
        self.assertAlmostEqual(ex.lammps_pair_tsuji_alpha(0.0), 1.2728, places=15)

    def test_hertz_restitution_0_9(self):
        # alpha(e') = sqrt(5) |beta(0.9)| = 0.0749486...; the reference notes found e' = 0.86212215106833523
        target = math.sqrt(5.0) * abs(beta(0.9))
        self.assertAlmostEqual(target, 0.074950, places=6)
        e_prime = ex.tsuji_input_for(target)
        self.assertAlmostEqual(e_prime, 0.86212215106833523, places=14)
        self.assertAlmostEqual(ex.lammps_pair_tsuji_alpha(e_prime), target, places=15)

    def test_out_of_range_is_refused(self):
        with self.assertRaises(Exception):
            ex.tsuji_input_for(-1.0)  # below the polynomial's minimum, -0.0324


class LammpsMaterials(unittest.TestCase):
    def test_mixing_of_one_material(self):
        # E* = E / (2 (1 - nu^2)) = 7e10 / 1.875
        self.assertAlmostEqual(ex.lammps_mix_e(GLASS_E, GLASS_NU, GLASS_E, GLASS_NU) / (7.0e10 / 1.875), 1.0,
                               places=15)

    def test_wall_coefficient_uses_one_minus_nu(self):
        # fix wall/gran: E/(2(1-nu)) * 1.333333333333333
        self.assertEqual(ex.lammps_wall_kn_coefficient(GLASS_E, GLASS_NU), 7.0e10 / 1.5 * 1.333333333333333)

    def test_wall_material_gives_four_thirds_e_star(self):
        target = 4.0 / 3.0 * 7.0e10 / 1.875
        e, nu, _ = ex.lammps_wall_material(target)
        self.assertEqual(ex.lammps_wall_kn_coefficient(e, nu), target)
        self.assertAlmostEqual(e / 7.4666666666666672e10, 1.0, places=12)


class CaseMappings(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.hertz = resolve(paths.CASES / "oblique_binary_45.yaml", [])
        cls.hooke = resolve(paths.CASES / "oblique_binary_45_hooke.yaml", [])

    def test_lammps_hertz_mindlin(self):
        case = resolve(paths.CASES / "oblique_binary_45.yaml", ["contact.tangential=lammps_mindlin"])
        text = lammps_mapping.lammps_mapping(case).pair_coeffs[(1, 1)]
        g_star = GLASS_E / (4.0 * (2.0 - GLASS_NU) * (1.0 + GLASS_NU))  # 8e9
        e_star = GLASS_E / (2.0 * (1.0 - GLASS_NU ** 2))
        xgammat = math.sqrt(8.0 * g_star / (2.0 * e_star))              # sqrt(2 (1 - nu) / (2 - nu)) = 0.9258...
        self.assertAlmostEqual(xgammat, 0.92582009977255, places=13)
        words = text.split()
        self.assertEqual(words[0], "hertz/material")
        self.assertEqual(float(words[1]), GLASS_E)
        self.assertAlmostEqual(float(words[2]), 0.86212215106833523, places=14)
        self.assertEqual(float(words[3]), GLASS_NU)
        self.assertEqual(words[4:6], ["damping", "tsuji"])
        i = words.index("mindlin")
        self.assertAlmostEqual(float(words[i + 1]) / (8.0 * g_star), 1.0, places=14)
        self.assertAlmostEqual(float(words[i + 2]), xgammat, places=14)
        self.assertEqual(float(words[i + 3]), 0.3)

    def test_lammps_hooke_linear_history(self):
        case = resolve(paths.CASES / "oblique_binary_45_hooke.yaml", ["contact.tangential=lammps_linear_history"])
        words = lammps_mapping.lammps_mapping(case).pair_coeffs[(1, 1)].split()
        self.assertEqual(words[:2], ["hooke", "100000.0"])
        # alpha(e') = 2 |beta(0.9)|
        self.assertAlmostEqual(ex.lammps_pair_tsuji_alpha(float(words[2])), 2.0 * abs(beta(0.9)), places=14)
        i = words.index("linear_history")
        self.assertAlmostEqual(float(words[i + 1]), 1.0e5 * 2.0 / 7.0, places=8)   # kt = kappa kn
        self.assertAlmostEqual(float(words[i + 2]), math.sqrt(2.0 / 7.0), places=14)  # xgammat = sqrt(kappa)

    def test_liggghts_hooke_stiffness_damping(self):
        case = resolve(paths.CASES / "oblique_binary_45_hooke.yaml", ["contact.tangential=liggghts_history"])
        m = liggghts_mapping.liggghts_mapping(case)
        self.assertEqual(m.model, "hooke/stiffness")
        mass = 4.0 / 3.0 * math.pi * 1e-9 * 2500.0
        m_eff = 0.5 * mass
        gn = -2.0 * beta(0.9) * math.sqrt(m_eff * 1.0e5)
        self.assertAlmostEqual(m.per_type_pair["gamman_abs"][0][0] / gn, 1.0, places=13)
        self.assertAlmostEqual(m.per_type_pair["gammat_abs"][0][0] / (math.sqrt(2.0 / 7.0) * gn), 1.0, places=13)
        self.assertAlmostEqual(m.per_type_pair["kt"][0][0], 1.0e5 * 2.0 / 7.0, places=8)

    def test_liggghts_runs_every_other_model_through_the_plugin(self):
        """A model without a LIGGGHTS keyword: `tangential demv/NAME`, the plugin preloaded, the ledger on, no
        Coulomb-check setting for a model without the switch; its history: the model's, the stamp, the ledger."""
        case = resolve(paths.CASES / "oblique_binary_45.yaml", ["contact.tangential=incremental_rescale"])
        m = liggghts_mapping.liggghts_mapping(case)
        self.assertEqual((m.tangential, m.plugin, m.history_size), ("demv/incremental_rescale", True, 3))
        self.assertIn(("energy_ledger", "on"), m.settings)
        self.assertNotIn("coulomb_check_total", [k for k, _ in m.settings])
        self.assertEqual(liggghts_input.contact_history_values(m), 3 + 1 + 21)
        script = liggghts_input.script(case, m)
        self.assertIn("tangential demv/incremental_rescale tangential_damping on limitForce off energy_ledger on",
                      script)
        self.assertIn("c_cpl[6] c_cpl[29]", script)  # id1 id2 periodic F_e(3), then the overlap after 25 values
        case = resolve(paths.CASES / "oblique_binary_45.yaml", ["contact.tangential=none"])
        m = liggghts_mapping.liggghts_mapping(case)
        self.assertEqual((m.tangential, m.history_size, liggghts_input.contact_history_values(m)), ("demv/none", 0, 22))
        self.assertIn("pairs.dump c_cpl[1] c_cpl[2] c_cpl[3] c_cpl[26]", liggghts_input.script(case, m))

    def test_liggghts_stock_keyword_or_forced_plugin(self):
        case = resolve(paths.CASES / "oblique_binary_45.yaml", ["contact.tangential=liggghts_history"])
        m = liggghts_mapping.liggghts_mapping(case)
        self.assertEqual((m.tangential, m.plugin, liggghts_input.contact_history_values(m)), ("history", False, 3))
        self.assertNotIn("energy_ledger", [k for k, _ in m.settings])
        m = liggghts_mapping.liggghts_mapping(case, plugin=True)
        self.assertEqual((m.tangential, m.plugin, liggghts_input.contact_history_values(m)),
                         ("demv/liggghts_history", True, 25))

    def test_liggghts_refuses_a_law_the_plugin_does_not_offer(self):
        """lammps_mindlin's k_t = kappa 8 G* a with hooke too: LIGGGHTS hooke/stiffness has a constant k_t."""
        case = resolve(paths.CASES / "oblique_binary_45_hooke.yaml", ["contact.tangential=lammps_mindlin",
                                                                       "contact.tangential_damping_ratio=0"])
        with self.assertRaisesRegex(Exception, "demv/lammps_mindlin.*normal: hertz only.*the case has normal: hooke"):
            liggghts_mapping.liggghts_mapping(case)

    def test_stock_keywords_are_the_installed_ones(self):
        import glob
        import re
        headers = glob.glob("/usr/include/liggghts/tangential_model_*.h")
        if not headers:
            self.skipTest("no LIGGGHTS headers (libliggghts-dev)")
        names = set()
        for h in headers:
            with open(h) as f:
                names |= set(re.findall(r"^TANGENTIAL_MODEL\(\w+,\s*([\w/]+)\s*,", f.read(), re.M))
        self.assertEqual(set(liggghts_mapping.STOCK_TANGENTIAL), names)

    def test_liggghts_proposed_is_the_plugin(self):
        """`tangential proposed` (model/liggghts) with the case's Coulomb check and the ledger on."""
        for check, flag in (("elastic", "off"), ("total", "on")):
            case = resolve(paths.CASES / "oblique_binary_45.yaml",
                           ["contact.tangential=proposed", f"contact.coulomb_check={check}"])
            m = liggghts_mapping.liggghts_mapping(case)
            self.assertEqual((m.tangential, m.plugin), ("proposed", True))
            self.assertIn(("coulomb_check_total", flag), m.settings)
            self.assertIn(("energy_ledger", "on"), m.settings)
            script = liggghts_input.script(case, m)
            self.assertIn("tangential proposed", script)
            self.assertIn(f"coulomb_check_total {flag} energy_ledger on", script)


if __name__ == "__main__":
    unittest.main()
