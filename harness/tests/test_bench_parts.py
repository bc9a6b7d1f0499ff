"""harness bench's pure parts: the beds (conversion, tiling, lattice, overlaps), the log parsing, the bench.csv columns,
the LAMMPS gran/hertz/history input (its text and constants, no run) and the ratio tables."""
import dataclasses
import json
import math
import tempfile
import unittest
from pathlib import Path

import numpy as np

from harness.bench import beds, measure, scenes, tables
from harness.commands import bench_command
from harness.core.errors import HarnessError
from harness.core.resolved_case import Material, PairParameters, Particle, ResolvedCase, Wall
from reference import bench_inputs

DATA = """LAMMPS data file via write_data, version 29 Sep 2021, timestep = 50000

3 atoms
1 atom types

0 0.01 xlo xhi
0 0.01 ylo yhi
0 0.1 zlo zhi

Atoms # sphere

2 1 0.002 2500 0.003 0.004 0.001 0 0 0
1 1 0.002 2500 0.0095 0.002 0.001 -1 0 0
3 1 0.002 2500 0.005 0.0099 0.00299 0 1 0

Velocities

1 1e-3 0 0 0 0 5
2 0 -2e-3 0 1 0 0
3 0 0 0 0 0 0
"""

LIGGGHTS_LOG = """Setting up run at Wed Dec 16 16:56:33 2026

Memory usage per processor = 10.9057 Mbytes
    Step    Atoms             ke           erot          npair          nwall 
       0    10000 1.071546807664473e-09 2.30828616900557e-08 24277 389 
     100    10000 2.303117936907739e-08 2.308522459944658e-08 24276 389 
     200    10000 7.812706395539587e-08 2.315713139810717e-08 24270 390 
Loop time of 0.400592 on 1 procs for 200 steps with 10000 atoms, finish time Wed Dec 16 16:56:33 2026
"""

LAMMPS_LOG = """Per MPI rank memory allocation (min/avg/max) = 12.32 | 12.32 | 12.32 Mbytes
   Step        Atoms        c_ke         c_erot       v_npair        v_nwall
Step Atoms c_ke c_erot v_npair v_nwall 
       0    10000 1e-09 2e-08 100 10 
      10    10000 2e-09 2e-08 102 12 
      20    10000 3e-09 2e-08 104 10 
Loop time of 0.412661 on 2 procs for 20 steps with 10000 atoms

95.5% CPU use with 2 MPI tasks x 1 OpenMP threads
"""


def pair_count(x, radius, lengths):
    """Touching pairs, nearest image along x and y (brute force)."""
    d = x[:, None, :] - x[None, :, :]
    for a in (0, 1):
        d[..., a] -= lengths[a] * np.round(d[..., a] / lengths[a])
    r = np.sqrt((d * d).sum(axis=2))
    i, j = np.triu_indices(len(x), 1)
    return int((r[i, j] < 2.0 * radius).sum())


class Beds(unittest.TestCase):
    def test_lammps_data_with_images_and_velocities(self):
        with tempfile.TemporaryDirectory() as tmp:
            p = Path(tmp) / "bed.data"
            p.write_text(DATA)
            bed = beds.read_lammps_data(p)
        self.assertEqual(bed.ids.tolist(), [1, 2, 3])
        np.testing.assert_array_equal(bed.radius, [0.001] * 3)
        self.assertEqual(bed.x[0, 0], 0.0095 - 0.01)  # image flag -1 along x
        self.assertEqual(bed.x[2, 1], 0.0099 + 0.01)
        self.assertEqual(bed.v[1].tolist(), [0.0, -2e-3, 0.0])
        self.assertEqual(bed.w[0].tolist(), [0.0, 0.0, 5.0])
        folded = beds.wrap(bed, bed.box_lo, (0.01, 0.01, 0.1))
        self.assertTrue(((folded.x[:, :2] >= 0) & (folded.x[:, :2] < 0.01)).all())

    def test_csv_round_trip_is_exact(self):
        bed = beds.jittered_lattice((3, 3, 2), (2.5e-3, 2.5e-3, 2.5e-3), (1.25e-3, 1.25e-3, 1.2e-3),
                                    (0.1e-3, 0.1e-3, 0.1e-3), 15, 1e-3, seed=7, speed=0.3)
        with tempfile.TemporaryDirectory() as tmp:
            p = Path(tmp) / "p.csv"
            beds.write_particles_csv(bed, p)
            self.assertEqual(p.read_text().splitlines()[0], ",".join(beds.CSV_COLUMNS))
            back = beds.read_particles_csv(p)
        np.testing.assert_array_equal(back.ids, bed.ids)
        np.testing.assert_array_equal(back.x, bed.x)
        np.testing.assert_array_equal(back.v, bed.v)
        self.assertEqual(back.material, "bead")

    def test_lattice_is_seeded_and_free_of_overlaps(self):
        make = lambda: beds.jittered_lattice((4, 4, 5), (2.1e-3, 2.1e-3, 2.2e-3), (1.05e-3, 1.05e-3, 1.1e-3),  # noqa
                                             (0.04e-3, 0.04e-3, 0.08e-3), 75, 1e-3, seed=3, speed=0.1)
        a, b = make(), make()
        np.testing.assert_array_equal(a.x, b.x)
        np.testing.assert_array_equal(a.v, b.v)
        self.assertEqual(len(a), 75)
        self.assertEqual(pair_count(a.x, 1e-3, (4 * 2.1e-3, 4 * 2.1e-3)), 0)
        with self.assertRaises(ValueError):
            beds.jittered_lattice((2, 2, 2), (2.0e-3, 2.1e-3, 2.1e-3), (0, 0, 0), (0.1e-3, 0, 0), 8, 1e-3, seed=1)

    def test_tiling_is_exactly_periodic(self):
        # a dense random periodic bed with contacts across the faces
        rng = np.random.Generator(np.random.PCG64(11))
        lengths = (8e-3, 6e-3)
        n = 40
        x = np.column_stack([rng.uniform(0, lengths[0], n), rng.uniform(0, lengths[1], n), rng.uniform(1e-3, 4e-3, n)])
        bed = beds.Bed(ids=np.arange(1, n + 1), radius=np.full(n, 1e-3), x=x, v=rng.normal(size=(n, 3)),
                       w=np.zeros((n, 3)), box_lo=(0.0, 0.0, 0.0), box_hi=(lengths[0], lengths[1], 0.1))
        small = pair_count(x, 1e-3, lengths)
        self.assertGreater(small, 0)
        for nx, ny in ((3, 1), (5, 2)):
            t = beds.tile(bed, lengths, nx, ny)
            self.assertEqual(len(t), nx * ny * n)
            self.assertEqual(len(set(t.ids.tolist())), nx * ny * n)
            self.assertEqual(t.box_hi[:2], (nx * lengths[0], ny * lengths[1]))
            np.testing.assert_array_equal(t.ids[:n], bed.ids)  # copy (0, 0) keeps its ids
            for b in range(ny):
                for a in range(nx):
                    k = (a + nx * b) * n
                    np.testing.assert_array_equal(t.x[k:k + n], x + np.array([a * lengths[0], b * lengths[1], 0.0]))
                    np.testing.assert_array_equal(t.v[k:k + n], bed.v)
            big = (nx * lengths[0], ny * lengths[1])
            self.assertEqual(pair_count(t.x, 1e-3, big), nx * ny * small)
            self.assertEqual(beds.min_image_max_distance(t.x[:n], x, big + (0.1,), (True, True, False)), 0.0)

    def test_pair_overlaps_match_brute_force(self):
        rng = np.random.Generator(np.random.PCG64(5))
        for lengths, n in (((8e-3, 6e-3), 60), ((5e-3, 4.5e-3), 20)):  # the second box: two cells along x, y
            x = np.column_stack([rng.uniform(0, lengths[0], n), rng.uniform(0, lengths[1], n),
                                 rng.uniform(1e-3, 5e-3, n)])
            ov = beds.pair_overlaps(x, 1e-3, lengths + (0.1,), (True, True, False))
            self.assertEqual(len(ov), pair_count(x, 1e-3, lengths))
            d = x[:, None, :] - x[None, :, :]
            for a in (0, 1):
                d[..., a] -= lengths[a] * np.round(d[..., a] / lengths[a])
            r = np.sqrt((d * d).sum(axis=2))[np.triu_indices(n, 1)]
            np.testing.assert_allclose(np.sort(ov), np.sort(2e-3 - r[r < 2e-3]), rtol=0, atol=1e-18)
        self.assertEqual(len(beds.pair_overlaps(x[:1], 1e-3, (1, 1, 1), (True, True, False))), 0)

    def test_min_image_distance(self):
        a = np.array([[0.0001, 0.5, 0.2]])
        b = np.array([[0.9999, 0.5, 0.2]])
        self.assertAlmostEqual(beds.min_image_max_distance(a, b, (1.0, 1.0, 1.0), (True, False, False)), 2e-4, 15)
        self.assertAlmostEqual(beds.min_image_max_distance(a, b, (1.0, 1.0, 1.0), (False, False, False)), 0.9998, 15)


class Logs(unittest.TestCase):
    def test_loop_time(self):
        lt = measure.parse_loop_time(LIGGGHTS_LOG)
        self.assertEqual((lt.seconds, lt.procs, lt.steps, lt.atoms), (0.400592, 1, 200, 10000))
        lt = measure.parse_loop_time(LAMMPS_LOG)
        self.assertEqual((lt.seconds, lt.procs, lt.steps, lt.atoms), (0.412661, 2, 20, 10000))
        self.assertIsNone(measure.parse_loop_time("ERROR: Lost atoms: original 10 current 9"))

    def test_thermo_and_physics(self):
        t = measure.parse_thermo(LIGGGHTS_LOG)
        self.assertEqual(t.shape, (3, 6))
        mean, z, ke = measure.thermo_physics(t, 10000)
        self.assertEqual(mean, ((24276 + 389) + (24270 + 390)) / 2)  # steps >= 1 only
        self.assertEqual(z, 2 * 24270 / 10000)
        self.assertEqual(ke, 7.812706395539587e-08)
        t = measure.parse_thermo(LAMMPS_LOG)
        self.assertEqual(t[:, 0].tolist(), [0, 10, 20])
        self.assertEqual(measure.thermo_physics(t, 10000)[0], 114.0)
        self.assertTrue(math.isnan(measure.thermo_physics(measure.parse_thermo(""), 10)[0]))

    def test_positions_from_a_dump_and_a_csv(self):
        with tempfile.TemporaryDirectory() as tmp:
            dump = Path(tmp) / "final.dump"
            dump.write_text("ITEM: TIMESTEP\n200\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n0 1\n"
                            "ITEM: ATOMS id x y z\n2 0.5 0.25 0.125\n1 1e-3 2e-3 3e-3\n")
            ids, x = measure.read_positions(dump)
            self.assertEqual(ids.tolist(), [1, 2])
            self.assertEqual(x[1].tolist(), [0.5, 0.25, 0.125])
            csv = Path(tmp) / "final.csv"
            csv.write_text("id,x,y,z,vx,vy,vz,wx,wy,wz\n1,1e-3,2e-3,3e-3,0,0,0,0,0,0\n")
            ids, x = measure.read_positions(csv)
            self.assertEqual((ids.tolist(), x.tolist()), ([1], [[1e-3, 2e-3, 3e-3]]))


class Csv(unittest.TestCase):
    def test_columns_are_the_contract(self):
        self.assertEqual(tables.COLUMNS, ["scene", "code", "model", "ledger", "threads", "particles", "steps",
                                          "wall_seconds", "particle_steps_per_second", "ns_per_contact",
                                          "contacts_mean", "coordination_final", "ke_final", "peak_rss_mb"])

    def test_row_write_read_merge(self):
        c = measure.Config("settled_bed_10k", "native", "proposed", True, 2)
        m = measure.Measured(c, 10000, 200, 0.5, 24000.0, 4.8, 1e-7, 30.0)
        row = tables.row_of(m)
        self.assertEqual(list(row), tables.COLUMNS)
        self.assertEqual(row["particle_steps_per_second"], 10000 * 200 / 0.5)
        self.assertEqual(row["ns_per_contact"], 0.5e9 / (200 * 24000.0))
        self.assertEqual(row["ledger"], "on")
        with tempfile.TemporaryDirectory() as tmp:
            p = Path(tmp) / "bench.csv"
            tables.write_csv(p, [row])
            back = tables.read_csv(p)
            self.assertEqual(p.read_text().splitlines()[0], ",".join(tables.COLUMNS))
        self.assertEqual(back[0], row)
        other = dict(row, code="liggghts", model="liggghts_history", ledger="off")
        again = dict(row, wall_seconds=0.4)
        merged = tables.merge([row, other], [again])
        self.assertEqual(len(merged), 2)
        self.assertIn(again, merged)

    def test_runs_of_a_scene(self):
        cs = bench_command.configs_for("collapse_10k", ["native", "lammps"], [1, 2])
        self.assertEqual([(c.code, c.model, c.ledger, c.threads) for c in cs[:4]],
                         [("native", "liggghts_history", False, 1), ("native", "proposed", False, 1),
                          ("native", "proposed", True, 1), ("lammps", "lammps_mindlin", False, 1)])
        self.assertEqual([(c.code, c.model, c.threads) for c in cs if c.code == "lammps"],
                         [("lammps", "lammps_mindlin", 1), ("lammps", "lammps_gran_hertz_history", 1),
                          ("lammps", "lammps_mindlin", 2), ("lammps", "lammps_gran_hertz_history", 2)])
        self.assertEqual(len(cs), 10)


E, NU, RHO, R = 5.0e7, 0.25, 2500.0, 1.0e-3
E_STAR = E / (2.0 * (1.0 - NU * NU))                  # one material: E* = E / (2 (1 - nu^2))
G_STAR = E / (2.0 * (1.0 + NU)) / (2.0 * (2.0 - NU))  # G* = G / (2 (2 - nu))
MASS = RHO * 4.0 / 3.0 * math.pi * R ** 3
BOX = 8e-3


def bed_case(limit_force=False, second_material=False):
    """A hand-made resolved case of the bench's kind (what `demv resolve` gives): 4 spheres in a periodic
    box on a bottom wall; pair overlaps 1.0 and 1.5 um (the second across the periodic x face), two
    spheres on the wall with 0.5 um."""
    lnb = math.log(0.9)
    beta = lnb / math.sqrt(lnb * lnb + math.pi * math.pi)
    pp = PairParameters(normal="hertz", damping="liggghts", kn=0.0, youngs_eff=E_STAR, shear_eff=G_STAR, beta=beta,
                        damping_coefficient=0.0, kt_over_kn=1.0, tangential_damping_ratio=None,
                        limit_force=limit_force)
    z = R - 0.5e-6
    pos = [(2e-3, 2e-3, z), (2e-3 + 2 * R - 1.0e-6, 2e-3, z), (0.5e-3, 6e-3, 5e-3),
           (0.5e-3 + BOX - (2 * R - 1.5e-6), 6e-3, 5e-3)]
    particles = [Particle(k, k + 1, 1 if (second_material and k == 3) else 0, R, MASS, list(x), [0.0, 0.0, 0.0],
                          [0.0, 0.0, 0.0]) for k, x in enumerate(pos)]
    materials = [Material("bead", E, NU, RHO), Material("other", E, NU, RHO)]
    case = {"domain": {"lo": [0, 0, 0], "hi": [BOX, BOX, 0.1], "periodic": [True, True, False]},
            "neighbor": {"skin": 1e-4}}
    return ResolvedCase(file="bed.yaml", name="bed", case_json_text="{}", case=case, dt=1e-6, steps=100,
                        output_every=100, output_energy=False, tangential="lammps_mindlin", coulomb_check="elastic",
                        materials=materials, particles=particles, walls=[Wall(0, [0, 0, 0], [0, 0, 1], 0)],
                        pairs=[[pp, pp], [pp, pp]], friction=0.3, gravity=[0.0, 0.0, -9.81], restitution=0.9,
                        skin=1e-4)


def rebound(kn, r_eff, m_eff, gamman, overlap_peak, steps=20000):
    """(e, largest overlap) of a head-on collision under gran/hertz/history's normal force, integrated
    directly (velocity Verlet, the damping at the half step's velocity): an independent check of the
    dimensionless solve. The impact speed is the one whose undamped collision would reach overlap_peak /
    x_m."""
    _, x_m = bench_inputs.restitution_zeta(0.9)
    d0 = overlap_peak / x_m
    v0 = math.sqrt(0.8 * kn * math.sqrt(r_eff) * d0 ** 2.5 / m_eff)
    dt = 3.3 * d0 / v0 / steps
    d, v, top = 0.0, v0, 0.0

    def acc(d, v):
        a = math.sqrt(r_eff * max(d, 0.0))
        return -(kn * a * d + m_eff * gamman * a * v) / m_eff

    while True:
        vh = v + 0.5 * dt * acc(d, v)
        d += dt * vh
        if d <= 0.0:
            return -vh / v0, top
        top = max(top, d)
        v = vh + 0.5 * dt * acc(d, vh)


def gran_args(line):
    """The six numbers of `pair_style gran/hertz/history ...` or the wall fix's line."""
    words = line.split()
    k = words.index("gran/hertz/history") + 1 if "gran/hertz/history" in words else words.index("hertz/history") + 1
    return [float(w) for w in words[k:k + 5]] + [int(words[k + 5])], words[k + 6:]


class GranHertzHistoryInput(unittest.TestCase):
    def setUp(self):
        self.data, self.script, self.constants = bench_inputs.lammps_gran_hertz_history(bed_case(), 2000, 100)
        self.lines = self.script.splitlines()

    def line(self, start):
        found = [line for line in self.lines if line.startswith(start)]
        self.assertEqual(len(found), 1, start)
        return found[0]

    def test_the_model_name_is_the_contract(self):
        self.assertEqual(bench_inputs.GRAN_HERTZ_HISTORY, "lammps_gran_hertz_history")
        self.assertEqual(measure.GRAN_HERTZ_HISTORY, "lammps_gran_hertz_history")
        self.assertEqual(measure.resolve_model(measure.Config("s", "lammps", "lammps_gran_hertz_history", False, 1)),
                         "lammps_mindlin")

    def test_script_uses_the_specialised_styles(self):
        self.assertNotIn("pair_style granular", self.script)
        self.assertNotIn("wall/gran granular", self.script)
        for needed in ("units si", "atom_style sphere", "boundary p p f", "newton off", "comm_modify vel yes",
                       "processors * 1 1", f"read_data {bench_inputs.DATA_FILE}", "neighbor 0.0001 bin",
                       "neigh_modify delay 0 every 1 check yes", "pair_coeff * *", "timestep 1e-06",
                       "fix grav all gravity 9.81 vector 0.0 0.0 -1.0", "fix integr all nve/sphere",
                       "thermo_style custom step atoms c_ke c_erot v_npair v_nwall", "thermo 100", "run 2000"):
            self.assertIn(needed, self.lines)
        self.assertTrue(self.line("write_dump all custom final.dump id x y z").endswith("format float %.16e"))
        self.assertLess(self.lines.index("pair_coeff * *"), self.lines.index("run 2000"))
        # one atom type, the data file as the pair granular input writes it
        self.assertIn("1 atom types", self.data.splitlines())
        self.assertIn("Atoms # sphere", self.data.splitlines())

    def test_elastic_constants_are_the_hertz_law(self):
        args, rest = gran_args(self.line("pair_style gran/hertz/history "))
        kn, kt, gamman, gammat, xmu, dampflag = args
        self.assertEqual(rest, [])
        self.assertEqual(kn, 4.0 / 3.0 * E_STAR)   # F = Kn delta sqrt(R* delta) = 4/3 E* sqrt(R*) delta^1.5
        self.assertEqual(kt, 8.0 * G_STAR)         # k_t = Kt sqrt(R* delta) = 8 G* a
        self.assertEqual((xmu, dampflag), (0.3, 1))
        self.assertAlmostEqual(gammat / gamman, math.sqrt(8.0 * G_STAR / (2.0 * E_STAR)), places=14)
        wall, rest = gran_args(self.line("fix w0 all wall/gran hertz/history "))
        self.assertEqual(rest, ["zplane", "0.0", "NULL"])
        self.assertEqual(wall[:2], [kn, kt])        # the wall is of the bed's material: the same E*, G*
        self.assertEqual(wall[4:], [0.3, 1])

    def test_damping_gives_e_at_the_typical_overlap(self):
        pair, wall = self.constants
        self.assertAlmostEqual(pair.overlap, 1.25e-6, delta=1e-15)   # median of 1.0 and 1.5 um
        self.assertAlmostEqual(wall.overlap, 0.5e-6, delta=1e-15)
        self.assertEqual((pair.r_eff, pair.m_eff, wall.r_eff, wall.m_eff), (R / 2, MASS / 2, R, MASS))
        args, _ = gran_args(self.line("pair_style gran/hertz/history "))
        wargs, _ = gran_args(self.line("fix w0 all wall/gran hertz/history "))
        self.assertEqual((args[2], wargs[2]), (pair.gamman, wall.gamman))
        for c in (pair, wall):
            e, top = rebound(c.kn, c.r_eff, c.m_eff, c.gamman, c.overlap)
            self.assertAlmostEqual(e, 0.9, delta=2e-4)
            self.assertAlmostEqual(top / c.overlap, 1.0, delta=2e-4)
        # the local match (the same viscous coefficient as LIGGGHTS' at delta_typ) would be lower: the
        # delta^(1/2) damping is weaker than LIGGGHTS' delta^(1/4) over most of a collision
        a = math.sqrt(pair.r_eff * pair.overlap)
        lnb = math.log(0.9)
        beta = lnb / math.sqrt(lnb * lnb + math.pi * math.pi)
        local = -2.0 * math.sqrt(5.0 / 6.0) * beta * math.sqrt(2.0 * E_STAR * a * pair.m_eff) / (pair.m_eff * a)
        self.assertGreater(pair.gamman, local)
        self.assertLess(pair.gamman, 1.5 * local)

    def test_dimensionless_solution(self):
        zeta, x_m = bench_inputs.restitution_zeta(0.9)
        self.assertAlmostEqual(zeta, 0.0943, delta=2e-4)
        self.assertAlmostEqual(x_m, 0.9595, delta=2e-4)
        self.assertGreater(bench_inputs.restitution_zeta(0.5)[0], zeta)
        with self.assertRaises(HarnessError):
            bench_inputs.restitution_zeta(1.0)

    def test_limit_damping_goes_to_the_pair_and_the_wall(self):
        _, script, _ = bench_inputs.lammps_gran_hertz_history(bed_case(limit_force=True), 100, 10)
        lines = script.splitlines()
        pair = [line for line in lines if line.startswith("pair_style gran/hertz/history ")][0]
        wall = [line for line in lines if line.startswith("fix w0 all wall/gran hertz/history ")][0]
        self.assertEqual(gran_args(pair)[1], ["limit_damping"])
        self.assertEqual(gran_args(wall)[1], ["limit_damping", "zplane", "0.0", "NULL"])
        self.assertNotIn("limit_damping", self.script)

    def test_the_mapping_is_documented_in_the_input(self):
        comments = [line for line in self.lines if line.startswith("#")]
        self.assertTrue(any("approximately" in line for line in comments))
        self.assertTrue(any(line.startswith("# pairs: Kn ") and "median of 2 contacts" in line for line in comments))
        self.assertTrue(any(line.startswith("# wall 0: Kn ") for line in comments))

    def test_refused_beds(self):
        with self.assertRaises(HarnessError):
            bench_inputs.lammps_gran_hertz_history(bed_case(second_material=True), 100, 10)

    def test_a_bed_without_contacts_takes_an_impact(self):
        case = bed_case()
        for p in case.particles:
            p.position[2] += 0.01   # lifted off the wall and apart
        case.particles[1].position[0] += 0.5e-3
        case.particles[3].position[0] -= 0.5e-3
        for p in case.particles:
            p.velocity[2] = -0.5
        pair, (wall,) = bench_inputs.gran_hertz_history_constants(case)
        self.assertIn("no contact at the start", pair.overlap_from)
        self.assertEqual(pair.overlap, bench_inputs.impact_overlap(pair.kn, R / 2, MASS / 2, 0.5))
        self.assertEqual(wall.overlap, bench_inputs.impact_overlap(wall.kn, R, MASS, 0.5))


class GranHertzHistoryTables(unittest.TestCase):
    SCENE = "settled_bed_10k"

    def row(self, code, model, threads, wall, ledger=False):
        m = measure.Measured(measure.Config(self.SCENE, code, model, ledger, threads), 10000, 2000, wall, 24600.0,
                             4.85, 2.3e-8, 20.0)
        return tables.row_of(m)

    def test_ratios_and_notes(self):
        rows = [self.row("native", "proposed", 1, 1.0), self.row("liggghts", "liggghts_history", 1, 1.2),
                self.row("lammps", "lammps_mindlin", 1, 2.0), self.row("lammps", "lammps_gran_hertz_history", 1, 1.6),
                self.row("lammps", "lammps_mindlin", 2, 1.1), self.row("lammps", "lammps_gran_hertz_history", 2, 0.9)]
        rows = tables.sort_rows(rows, scenes.DEFAULT_SCENES)
        ratios = tables.ratio_tables(rows, scenes.DEFAULT_SCENES)
        head = [line for line in ratios if line.startswith("| scene | threads |")][0]
        self.assertIn("native proposed (ledger off, 1 thread) / LAMMPS gran/hertz/history", head)
        one = [line for line in ratios if line.startswith(f"| {self.SCENE} | 1 |")][0].split(" | ")
        two = [line for line in ratios if line.startswith(f"| {self.SCENE} | 2 |")][0].split(" | ")
        self.assertEqual(one[4], tables._g(2.0 / 1.2, 3))     # LAMMPS / LIGGGHTS: pair granular, not gran/hertz
        self.assertEqual(one[7], tables._g(1.0 / 1.6, 3))
        self.assertEqual(one[8].rstrip(" |"), tables._g(1.6 / 2.0, 3))
        self.assertEqual(two[7], tables._g(1.0 / 0.9, 3))     # one native thread against 2 ranks
        self.assertEqual(two[8].rstrip(" |"), tables._g(0.9 / 1.1, 3))
        with tempfile.TemporaryDirectory() as tmp:
            self.assertEqual(tables.gran_notes(Path(tmp), [r for r in rows if r["model"] != "lammps_gran_hertz_history"]),
                             [])
            d = Path(tmp) / tables.RUNS_DIR / self.SCENE / "lammps-lammps_gran_hertz_history-ledger_off-t1"
            d.mkdir(parents=True)
            _, _, constants = bench_inputs.lammps_gran_hertz_history(bed_case(), 100, 10)
            measure_json = [dataclasses.asdict(c) for c in constants]
            (d / measure.GRAN_MAPPING_FILE).write_text(json.dumps(measure_json))
            md = tables.markdown(Path(tmp), rows, [], scenes.DEFAULT_SCENES, ["header"])
        self.assertIn("## Notes", md)
        self.assertIn(bench_inputs.GRAN_HERTZ_HISTORY_NOTE, md)
        self.assertIn(f"- {self.SCENE} gran/hertz/history constants: pairs: Kn 3.55556e+07 Pa", md)
        self.assertIn("wall 0: Kn", md)


class PhysicsCheck(unittest.TestCase):
    REF = {"contacts_mean": 24600.0, "coordination_final": 4.84, "ke_final": 2.3e-8, "steps": 2000}

    def test_a_different_model_passes(self):
        row = dict(self.REF, contacts_mean=24570.0, coordination_final=4.83, ke_final=3.1e-8)
        self.assertEqual(tables.physics_check(row, self.REF, 1.1e-5, 1e-3), "ok")

    def test_a_falling_bed_is_marked(self):
        row = dict(self.REF, ke_final=2.0e-5)
        self.assertTrue(tables.physics_check(row, self.REF, 1.9e-5, 1e-3).startswith("CHECK: ke_final"))
        row = dict(self.REF, contacts_mean=20000.0, coordination_final=4.0)
        check = tables.physics_check(row, self.REF, 2e-4, 1e-3)
        for what in ("contacts_mean", "coordination_final", "displacement"):
            self.assertIn(what, check)
        self.assertIn("unknown", tables.physics_check(dict(self.REF, ke_final=math.nan), self.REF, None, 1e-3))


if __name__ == "__main__":
    unittest.main()
