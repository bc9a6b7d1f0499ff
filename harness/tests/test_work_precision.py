"""Order fitting and errors (harness/analysis/work_precision.py) on synthetic data with a known slope, and the
stability classification rules (harness/analysis/stability.py) on synthetic run data."""
import math
import unittest
from pathlib import Path

import numpy as np
import pandas as pd

from harness.analysis import stability
from harness.analysis import work_precision as wp
from harness.core.runs import CONTACT_COLUMNS, ENERGY_COLUMNS, ENERGY_TERMS, TRAJECTORY_COLUMNS, Run


class FitOrder(unittest.TestCase):
    dt = np.logspace(-4, -1, 10)

    def test_exact_power_law(self):
        f = wp.fit_order(self.dt, 3.0 * self.dt ** 2, max_err=1.0)
        self.assertAlmostEqual(f.order, 2.0, places=12)
        self.assertAlmostEqual(f.intercept, math.log10(3.0), places=12)
        self.assertEqual(f.n, 10)
        self.assertAlmostEqual(f.r2, 1.0, places=12)
        self.assertAlmostEqual(f.x_min, 1e-4)
        self.assertAlmostEqual(f.x_max, 1e-1)

    def test_noisy_first_order(self):
        rng = np.random.default_rng(7)
        err = 0.5 * self.dt * np.exp(rng.normal(0.0, 0.05, self.dt.size))
        f = wp.fit_order(self.dt, err, max_err=1.0)
        self.assertAlmostEqual(f.order, 1.0, delta=0.05)

    def test_floor_and_preasymptotic_points_are_left_out(self):
        # order 2 down to a plateau of 1e-6 (the reference's error), and a pre-asymptotic point above 0.1
        err = np.maximum(10.0 * self.dt ** 2, 1e-6)
        err[-1] = 0.5
        f = wp.fit_order(self.dt, err, floor=1.5e-6, max_err=0.1)
        self.assertAlmostEqual(f.order, 2.0, places=10)
        kept = (err > 1.5e-6) & (err <= 0.1)
        self.assertEqual(f.n, 7)
        self.assertEqual(f.n, int(kept.sum()))
        self.assertAlmostEqual(f.x_min, self.dt[kept].min())
        self.assertAlmostEqual(f.x_max, self.dt[kept].max())
        # without the floor the plateau flattens the fit
        self.assertLess(wp.fit_order(self.dt, err, floor=0.0).order, 1.9)

    def test_too_few_points_give_no_order(self):
        f = wp.fit_order(self.dt[:2], self.dt[:2] ** 2, max_err=1.0)
        self.assertTrue(math.isnan(f.order))
        self.assertEqual(f.n, 2)
        self.assertTrue(math.isnan(wp.fit_order(self.dt, np.zeros_like(self.dt)).order))

    def test_local_slope_shows_a_plateau(self):
        err = np.maximum(self.dt ** 2, 1e-5)
        self.assertAlmostEqual(wp.local_slope(self.dt, err), 0.0, places=12)
        self.assertAlmostEqual(wp.local_slope(self.dt, self.dt ** 2), 2.0, places=12)

    def test_orders_table_rows(self):
        rows = []
        for dt in self.dt:
            rows.append({"code": "native", "model": "proposed", "dt": dt, "dt_over_tc": dt,
                         "err_ref_post_velocity": 2.0 * dt, "err_ana_energy_residual": 5.0 * dt ** 2})
        o = wp.orders(pd.DataFrame(rows), {"proposed": {"post_velocity": 1e-6}})
        pv = o[(o.observable == "post_velocity") & (o.against == "reference")].iloc[0]
        self.assertAlmostEqual(pv.order, 1.0, places=10)
        floor = wp.REFERENCE_FLOOR_FACTOR * 1e-6  # a multiple of the reference's estimated error
        self.assertAlmostEqual(pv.fit_floor, floor)
        self.assertEqual(pv.n_points, int(((2.0 * self.dt > floor) & (2.0 * self.dt <= 0.1)).sum()))
        er = o[(o.observable == "energy_residual") & (o.against == "analytical")].iloc[0]
        self.assertAlmostEqual(er.order, 2.0, places=10)


def _obs(v, s, speed0=1.0, **scalars):
    o = {"_v": {1: np.array(v, float)}, "_s": {1: np.array(s, float)}, "_speed0": speed0,
         "energy_residual": scalars.pop("energy_residual", 1e-6)}
    for k in wp.SCALARS:
        o[k] = scalars.get(k)
    return o


class Errors(unittest.TestCase):
    def test_against_reference(self):
        ref = _obs([3.0, 0.0, 4.0], [0.0, 2.0, 0.0], normal_restitution=0.9, max_overlap=2e-6)
        run = _obs([3.0, 0.0, 4.05], [0.0, 2.02, 0.0], normal_restitution=0.891, max_overlap=2.2e-6,
                   energy_residual=3e-6)
        e = wp.errors_against_reference(run, ref)
        self.assertAlmostEqual(e["post_velocity"], 0.05 / 5.0, places=12)   # against the final speed 5
        self.assertAlmostEqual(e["post_spin"], 0.02 / 2.0, places=12)       # against the reference's max |R w|
        self.assertAlmostEqual(e["normal_restitution"], 0.009 / 0.9, places=12)
        self.assertAlmostEqual(e["max_overlap"], 0.2e-6 / 2.2e-6, places=12)
        self.assertAlmostEqual(e["energy_residual"], 2e-6, places=15)
        self.assertTrue(math.isnan(e["contact_duration"]))

    def test_against_analytical(self):
        run = _obs([0, 0, 1], [0, 0, 0], normal_restitution=0.88, energy_residual=4e-5)
        e = wp.errors_against_analytical(run, {"normal_restitution": 0.9, "energy_residual": 0.0})
        self.assertAlmostEqual(e["normal_restitution"], 0.02 / 0.9, places=12)
        self.assertAlmostEqual(e["energy_residual"], 4e-5, places=15)
        self.assertTrue(math.isnan(e["max_overlap"]))


def synthetic_run(vx_final=0.5, total_factor=None, nan_at=None, summary_inf=False, rise_in="ke_trans"):
    """A sphere (id 1, R = 1 mm) hitting the plane z = 0: 5 dumped steps; the final velocity vx_final;
    ledger total multiplied by total_factor per step (None: constant), the rise booked in `rise_in`."""
    steps = np.arange(5)
    times = steps * 1e-7
    traj = []
    for k, t in zip(steps, times):
        vz = -1.0 if k < 2 else 0.9
        vx = 0.5 if k < 2 else vx_final
        traj.append([k, t, 1, 0.0, 0.0, 1e-3 + vz * t, vx, 0.0, vz, 0.0, 0.0, 0.0, 0, 0, 0, 0, 0, 0])
    trajectory = pd.DataFrame(traj, columns=TRAJECTORY_COLUMNS, dtype=float)
    if nan_at is not None:
        trajectory.loc[nan_at, "vx"] = math.nan
    e0 = 1.0
    rows = []
    for k, t in zip(steps, times):
        total = e0 * (total_factor ** k if total_factor else 1.0)
        terms = {n: 0.0 for n in ENERGY_TERMS}
        terms["ke_trans"] = e0
        terms[rise_in] += total - e0
        rows.append([k, t] + [terms[n] for n in ENERGY_TERMS] + [total, total - e0])
    energy = pd.DataFrame(rows, columns=ENERGY_COLUMNS)
    contacts = pd.DataFrame(columns=CONTACT_COLUMNS)
    summary = {"case": {"particles": [{"id": 1, "radius": 1e-3}],
                        "walls": [{"point": [0, 0, 0], "normal": [0, 0, 1]}]},
               "dt": 1e-7, "steps": 4, "wall_seconds": 0.0,
               "contacts": [{"i": 1, "j": -1, "start_time": 0.5e-7, "end_time": 2.5e-7, "max_overlap": 1e-7,
                             "max_normal_force": 1.0}],
               "energy": {"E0": e0, "max_abs_residual": float(np.max(np.abs(energy.residual))),
                          "residual": float(energy.residual.iloc[-1])}}
    if summary_inf:
        summary["energy"]["residual"] = math.inf
    return Run(path=Path("synthetic"), summary=summary, trajectory=trajectory, energy=energy, contacts=contacts)


class Classification(unittest.TestCase):
    def setUp(self):
        self.ref = wp.measure(synthetic_run())

    def assess(self, run, reference_rise=0.0):
        return stability.assess(run, self.ref, tolerance=0.02, energy_tolerance=0.05, reference_rise=reference_rise)

    def test_identical_run_is_accurate(self):
        a = self.assess(synthetic_run())
        self.assertEqual(a.cls, "accurate")
        self.assertEqual(a.error, 0.0)

    def test_velocity_error_above_tolerance_is_inaccurate(self):
        # judged against the reference's largest speed, the initial sqrt(0.5^2 + 1^2) = 1.1180:
        # vx off by 0.05 -> 0.0447 > 0.02; off by 0.01 -> 0.0089
        a = self.assess(synthetic_run(vx_final=0.55))
        self.assertEqual(a.cls, "inaccurate")
        self.assertEqual(a.worst, "post_velocity")
        self.assertAlmostEqual(a.error, 0.05 / math.sqrt(1.25), places=12)
        self.assertEqual(self.assess(synthetic_run(vx_final=0.51)).cls, "accurate")

    def test_energy_growth(self):
        a = self.assess(synthetic_run(total_factor=1.05))  # total 1.05^4 = 1.2155 E0
        self.assertEqual(a.cls, "energy_growth")
        self.assertAlmostEqual(a.energy_rise, 1.05 ** 4 - 1.0, places=12)   # at the end
        # a ledger rise the fine reference of the model shows too is the model's, not the time step's
        # (here booked in `coupling`, as the stock models' unbooked k_t change shows)
        self.assertEqual(self.assess(synthetic_run(total_factor=1.05, rise_in="coupling"),
                                     reference_rise=0.2).cls, "accurate")
        self.assertEqual(self.assess(synthetic_run(total_factor=1.05, rise_in="coupling")).cls, "energy_growth")
        # the mechanical criterion subtracts nothing
        self.assertEqual(self.assess(synthetic_run(total_factor=1.05), reference_rise=0.2).cls, "energy_growth")
        # a falling total (dissipation booked short) is no growth
        self.assertEqual(self.assess(synthetic_run(total_factor=0.9)).cls, "accurate")

    def test_a_transient_rise_that_returns_is_no_growth(self):
        run = synthetic_run()
        run.energy.loc[2, ["ke_trans", "total"]] = 1.3      # 30 % above E0 at one step, back at the end
        run.energy.loc[2, "residual"] = 0.3
        a = self.assess(run)
        self.assertEqual((a.cls, a.cls_mechanical), ("accurate", "accurate"))
        self.assertAlmostEqual(a.energy_rise_max, 0.3, places=12)
        self.assertAlmostEqual(a.energy_rise, 0.0, places=12)

    def test_the_two_energy_criteria(self):
        # the ledger books 21.6 % more dissipation than there was: ledger criterion only
        a = self.assess(synthetic_run(total_factor=1.05, rise_in="diss_normal"))
        self.assertEqual((a.cls, a.cls_ledger, a.cls_mechanical), ("energy_growth", "energy_growth", "accurate"))
        self.assertEqual(a.mechanical_rise, 0.0)
        # kinetic energy created and booked as negative dissipation: the ledger total stays at E0
        run = synthetic_run()
        run.energy.loc[4, "ke_trans"] = 1.2
        run.energy.loc[4, "diss_tangential"] = -0.2
        b = self.assess(run)
        self.assertEqual((b.cls, b.cls_ledger, b.cls_mechanical), ("energy_growth", "accurate", "energy_growth"))
        self.assertAlmostEqual(b.mechanical_rise, 0.2, places=12)

    def test_non_finite(self):
        self.assertEqual(self.assess(synthetic_run(nan_at=3)).cls, "non_finite")
        self.assertEqual(self.assess(synthetic_run(summary_inf=True)).cls, "non_finite")
        self.assertIn("trajectory.csv", self.assess(synthetic_run(nan_at=3)).detail)

    def test_precedence_of_the_rules(self):
        self.assertEqual(stability.classify(True, False, 10.0, 0.05, math.inf, 0.02), "crash")
        self.assertEqual(stability.classify(False, False, 10.0, 0.05, math.inf, 0.02), "non_finite")
        self.assertEqual(stability.classify(False, True, 10.0, 0.05, math.inf, 0.02), "energy_growth")
        self.assertEqual(stability.classify(False, True, 0.0, 0.05, math.inf, 0.02), "inaccurate")
        self.assertEqual(stability.classify(False, True, 0.0, 0.05, math.nan, 0.02), "inaccurate")
        self.assertEqual(stability.classify(False, True, None, 0.05, 0.01, 0.02), "accurate")
        self.assertEqual(stability.classify(False, True, 0.0, 0.05, 0.01, 0.02, mechanical_rise=0.06),
                         "energy_growth")
        self.assertEqual(stability.crashed("code: lmp exited with status 1").cls, "crash")

    def test_largest_stable(self):
        ladder = [(0.02, "accurate"), (0.04, "accurate"), (0.08, "inaccurate"), (0.16, "energy_growth"),
                  (0.32, "inaccurate"), (0.64, "not_run")]
        stable, bad, cls, acc = stability.largest_stable(ladder)
        self.assertEqual((stable, bad, cls, acc), (0.08, 0.16, "energy_growth", 0.04))
        self.assertEqual(stability.largest_stable([(0.02, "crash")]), (None, 0.02, "crash", None))
        self.assertEqual(stability.largest_stable([(0.1, "accurate")]), (0.1, None, None, 0.1))


if __name__ == "__main__":
    unittest.main()
