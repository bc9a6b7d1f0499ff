"""The comparator (harness/analysis/comparator.py) against hand-computed values."""
import math
import unittest

import numpy as np

from harness.analysis.comparator import relative_error, series_error, within


class RelativeError(unittest.TestCase):
    def test_relative_to_the_larger_magnitude(self):
        self.assertAlmostEqual(float(relative_error(1.0, 1.1)), 0.1 / 1.1, places=15)
        self.assertAlmostEqual(float(relative_error(-2.0, 2.0)), 2.0, places=15)

    def test_identical_values_differ_by_nothing(self):
        self.assertEqual(float(relative_error(0.0, 0.0)), 0.0)
        self.assertEqual(float(relative_error(math.inf, math.inf)), 0.0)
        self.assertEqual(float(relative_error(3.5, 3.5)), 0.0)

    def test_floor_keeps_near_zero_finite(self):
        # a difference of 1e-20 between values near zero: judged against the floor
        self.assertAlmostEqual(float(relative_error(1e-20, 2e-20, floor=1e-10)), 1e-10, places=20)
        self.assertAlmostEqual(float(relative_error(1e-20, 2e-20)), 0.5, places=15)

    def test_given_scale(self):
        self.assertAlmostEqual(float(relative_error(0.1, 0.2, scale=10.0)), 0.01, places=15)

    def test_nan_is_infinitely_wrong(self):
        self.assertEqual(float(relative_error(math.nan, 1.0)), math.inf)
        self.assertEqual(float(relative_error(1.0, math.nan)), math.inf)

    def test_elementwise(self):
        err = relative_error([1.0, 0.0, 2.0], [1.0, 1.0, 1.0])
        np.testing.assert_allclose(err, [0.0, 1.0, 0.5])


class SeriesError(unittest.TestCase):
    def test_judged_against_the_range_of_the_run(self):
        # a velocity through zero: the 1e-3 difference at the crossing counts
        # against the run's largest magnitude, 1
        a = np.array([1.0, 0.5, 0.0, -0.5])
        b = np.array([1.0, 0.5, 1e-3, -0.5])
        self.assertAlmostEqual(series_error(a, b), 1e-3, places=15)

    def test_empty_series(self):
        self.assertEqual(series_error([], []), 0.0)


class Within(unittest.TestCase):
    def test_tolerance_is_inclusive(self):
        self.assertTrue(bool(within(1.0, 1.5, 1.0 / 3.0)))  # 0.5 / 1.5 rounds to 1/3 exactly
        self.assertFalse(bool(within(1.0, 1.1, 0.05)))


if __name__ == "__main__":
    unittest.main()
