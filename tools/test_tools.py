#!/usr/bin/env python3
"""Unit tests of the post-processing tools (run by ctest as tools_python)."""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import frenkel  # noqa: E402


class FrenkelTest(unittest.TestCase):
    def test_frenkel_closed_form(self):
        self.assertAlmostEqual(float(frenkel.frenkel(666.0 / 4, 666.0)), 0.5, places=12)

    def test_modified_agrees_with_frenkel_for_small_necks(self):
        t = np.array([1e-4, 1e-3, 1e-2]) * 666.0    # x/r = 0.01 .. 0.1
        x, a = frenkel.modified_frenkel(t, 666.0)
        np.testing.assert_allclose(x, frenkel.frenkel(t, 666.0), rtol=3e-3)
        np.testing.assert_allclose(a, 1.0, atol=1e-3)

    def test_modified_lags_frenkel_and_conserves_volume(self):
        t = np.linspace(10.0, 600.0, 30)
        x, a = frenkel.modified_frenkel(t, 666.0)
        self.assertTrue(np.all(x < frenkel.frenkel(t, 666.0)))
        self.assertTrue(np.all(np.diff(x) > 0))
        # each sphere, truncated at the neck plane (distance a cos(theta) from its
        # centre), keeps its volume: pi a^3 (2 + 3 cos - cos^3) / 3 = 4 pi a0^3 / 3
        c = np.cos(np.arcsin(x / a))
        np.testing.assert_allclose(a**3 * (2 + 3 * c - c**3), 4.0, rtol=1e-12)

    def test_coalescence_limit(self):
        # theta -> pi/2: a/a0 -> 2^(1/3), the radius of the merged sphere
        self.assertAlmostEqual(float(frenkel.radius_ratio(math.pi / 2)), 2 ** (1 / 3), places=12)

    def test_integration_converged(self):
        t = np.array([100.0, 400.0])
        x1, _ = frenkel.modified_frenkel(t, 666.0, steps_per_sample=200)
        x2, _ = frenkel.modified_frenkel(t, 666.0, steps_per_sample=2000)
        np.testing.assert_allclose(x1, x2, rtol=1e-8)


if __name__ == "__main__":
    unittest.main()
