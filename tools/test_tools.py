#!/usr/bin/env python3
"""Unit tests of the post-processing tools (run by ctest as tools_python)."""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import frenkel  # noqa: E402
import indentation  # noqa: E402
import reduced_modulus  # noqa: E402
import wlf  # noqa: E402
from plot_heating import read_run  # noqa: E402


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


class FreePairTest(unittest.TestCase):
    """the free pair of the sinter model against the lens of its overlap"""

    def test_lens_of_plastic_plus_elastic_overlap(self):
        r, fa, k1, kcrit, phi, tau = 1.5e-6, 2.19e-7, 100.0, 400.0, 0.2, 666.0
        t = np.array([20.0, 60.0])
        x = frenkel.free_pair_neck(t, tau, r=r, k1=k1, kcrit=kcrit, phi=phi, fa=fa)
        # textbook lens of two spheres of radius r at distance d = 2 r - delta
        dp = t / tau
        delta = dp * r + fa / (k1 + (kcrit - k1) * dp / phi)
        d = 2 * r - delta
        np.testing.assert_allclose(x, np.sqrt(r**2 - d**2 / 4) / r, rtol=1e-12)

    def test_frenkel_without_elastic_overlap_and_cap(self):
        t = np.array([1.0, 10.0, 60.0])
        x = frenkel.free_pair_neck(t, 666.0, fa=1e-30, phi=0.99)
        # x^2/r^2 = (t/tau) (1 - t/(4 tau)): Frenkel to O(t/tau)
        np.testing.assert_allclose(x, frenkel.frenkel(t, 666.0) * np.sqrt(1 - t / (4 * 666.0)),
                                   rtol=1e-12)

    def test_capped_at_phi(self):
        x = frenkel.free_pair_neck(np.array([150.0, 180.0]), 666.0)
        self.assertEqual(x[0], x[1])    # both past phi tau_s = 133 s


class ReducedModulusTest(unittest.TestCase):
    R = 63.5e-6    # the experiment's ruby sphere

    def hertz(self, e_red, h):
        return 4.0 / 3.0 * e_red * math.sqrt(self.R) * h**1.5

    def test_elastic_hertz_gives_back_its_modulus(self):
        for e_red, hmax in ((1.0e6, 0.5e-6), (3.0e8, 2.0e-6), (5.0e7, 1.0e-6)):
            h_load = np.linspace(0.0, hmax, 200)
            h = np.concatenate([h_load, h_load[::-1][1:]])
            r = reduced_modulus.reduced_modulus(h, self.hertz(e_red, h), self.R)
            self.assertAlmostEqual(r["m"], 1.5, delta=1e-3)
            self.assertLess(abs(r["E_red"] / e_red - 1.0), 0.01, r)
            # contact depth of Hertz: h_max / 2
            self.assertAlmostEqual(r["h_c"] / hmax, 0.5, delta=1e-3)

    def test_plastic_unloading(self):
        # unloading from a residual depth h_f: P = alpha (h - h_f)^1.5 with the
        # same stiffness law as a Hertz contact of radius R_eff
        e_red, hmax, hf = 2.0e7, 1.0e-6, 0.4e-6
        h_load = np.linspace(0.0, hmax, 100)
        p_load = self.hertz(e_red, h_load) * 1.3
        h_un = np.linspace(hmax, hf, 100)
        alpha = p_load[-1] / (hmax - hf) ** 1.5
        p_un = alpha * (h_un - hf) ** 1.5
        r = reduced_modulus.reduced_modulus(np.concatenate([h_load, h_un]),
                                            np.concatenate([p_load, p_un]), self.R)
        self.assertAlmostEqual(r["h_f"] / hf, 1.0, delta=1e-3)
        s = 1.5 * alpha * (hmax - hf) ** 0.5
        self.assertAlmostEqual(r["S"] / s, 1.0, delta=1e-3)
        hc = hmax - 0.75 * p_load[-1] / s
        e = math.sqrt(math.pi) * s / (2 * math.sqrt(math.pi * (2 * self.R * hc - hc * hc)))
        self.assertAlmostEqual(r["E_red"] / e, 1.0, delta=1e-3)

    def test_hold_at_maximum_depth(self):
        # a hold at h_max during which the force relaxes: unloading starts at
        # the end of the hold, so P_max is the relaxed force there
        e_red, hmax, hf = 2.0e7, 1.0e-6, 0.4e-6
        h_load = np.linspace(0.0, hmax, 100)
        p_load = self.hertz(e_red, h_load)
        p_end = 0.9 * p_load[-1]
        h_hold, p_hold = np.full(20, hmax), np.linspace(p_load[-1], p_end, 20)
        h_un = np.linspace(hmax, hf, 100)
        alpha = p_end / (hmax - hf) ** 1.5
        r = reduced_modulus.reduced_modulus(np.concatenate([h_load, h_hold, h_un]),
                                            np.concatenate([p_load, p_hold, alpha * (h_un - hf) ** 1.5]),
                                            self.R)
        self.assertEqual(r["P_max"], p_end)
        self.assertAlmostEqual(r["S"] / (1.5 * alpha * (hmax - hf) ** 0.5), 1.0, delta=1e-3)

    def test_command_line_last_line(self):
        import io
        import tempfile
        from contextlib import redirect_stdout
        h = np.concatenate([np.linspace(0, 1e-6, 50), np.linspace(1e-6, 0, 50)[1:]])
        with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as f:
            f.write("# depth (m) force (N)\n")
            np.savetxt(f, np.column_stack([h, self.hertz(1e7, h)]))
        out = io.StringIO()
        with redirect_stdout(out):
            reduced_modulus.main(["--radius", str(self.R), f.name])
        os.unlink(f.name)
        last = out.getvalue().strip().splitlines()[-1]
        self.assertTrue(last.endswith("Pa"))
        self.assertLess(abs(float(last.split()[-2]) / 1e7 - 1), 0.01)


class IndentationGeometryTest(unittest.TestCase):
    """Top surface under the tip (tools/indentation.py) against closed forms."""
    box = [[0.0, 10e-6], [0.0, 10e-6], [0.0, 20e-6]]

    def atoms(self, rows):
        a = np.array(rows, dtype=float)
        return dict(x=a[:, 0], y=a[:, 1], z=a[:, 2], radius=a[:, 3])

    def test_tip_touches_the_highest_sphere_first(self):
        # sphere 1 on the axis, sphere 2 higher but off-axis: for a tip of radius
        # R the first touch is at max_i z_i + sqrt((R + r_i)^2 - rho_i^2) - R
        R, r = 20e-6, 1.5e-6
        atoms = self.atoms([[5e-6, 5e-6, 4e-6, r], [8e-6, 5e-6, 4.2e-6, r]])
        z1 = 4e-6 + r
        z2 = 4.2e-6 + math.sqrt((R + r) ** 2 - 9e-12) - R
        zs = indentation.tip_contact_height(self.box, atoms, 5e-6, 5e-6, R)
        self.assertAlmostEqual(zs / max(z1, z2), 1.0, delta=1e-12)
        # through the periodic boundary: a sphere at x = 0.5 um seen from x0 = 9.5 um
        atoms = self.atoms([[0.5e-6, 5e-6, 4e-6, r]])
        zs = indentation.tip_contact_height(self.box, atoms, 9.5e-6, 5e-6, R)
        self.assertAlmostEqual(zs, 4e-6 + math.sqrt((R + r) ** 2 - 1e-12) - R, delta=1e-18)

    def test_mean_surface_of_one_sphere_cap(self):
        # rays in a disc of radius a < r over one sphere: mean height
        # z + 2/3 (r^3 - (r^2 - a^2)^(3/2)) / a^2
        r, z, a = 2e-6, 3e-6, 1.5e-6
        atoms = self.atoms([[5e-6, 5e-6, z, r]])
        zs = indentation.surface_height(self.box, atoms, 5e-6, 5e-6, disc=a, spacing=0.005e-6)
        exact = z + 2.0 / 3.0 * (r ** 3 - (r * r - a * a) ** 1.5) / (a * a)
        self.assertAlmostEqual(zs / exact, 1.0, delta=2e-4)


class WLFTest(unittest.TestCase):
    """the shift of sinter/wlf and the heating protocol of examples/heating"""

    def test_parameter_file_is_ferry_rereferenced_to_110C(self):
        # PS at T_g = 373.15 K: C1 = 13.7, C2 = 50 K (Ferry); the file's constants are
        # the same shift referred to 383.15 K, where tau_s = 666 s
        w = wlf.potentials()
        C1, C2 = wlf.rereference(13.7, 50.0, 373.15, w["ps_Tref"])
        self.assertAlmostEqual(w["ps_C1"], C1, delta=1e-4)
        self.assertAlmostEqual(w["ps_C2"], C2, places=12)
        self.assertEqual(w["ps_tau1"], 666.0)
        self.assertEqual(w["ps_Tref"], 110.0 + wlf.KELVIN)

    def test_rereferenced_shift_is_the_same_shift(self):
        T = np.linspace(330.0, 420.0, 19)
        C1, C2 = wlf.rereference(13.7, 50.0, 373.15, 383.15)
        old = wlf.inverse_shift(T, 373.15, 13.7, 50.0) / wlf.inverse_shift(383.15, 373.15, 13.7, 50.0)
        np.testing.assert_allclose(wlf.inverse_shift(T, 383.15, C1, C2), old, rtol=1e-12)

    def test_no_sintering_at_or_below_divergence(self):
        self.assertEqual(wlf.inverse_shift(323.15, 383.15, 11.4, 60.0), 0.0)
        self.assertEqual(wlf.inverse_shift(300.0, 383.15, 11.4, 60.0), 0.0)
        self.assertGreater(wlf.inverse_shift(330.0, 383.15, 11.4, 60.0), 0.0)

    def test_equivalent_time_isothermal_and_ramp(self):
        w = wlf.potentials()
        # held at T_ref with a near-instant quench: t_eq = the hold
        p = wlf.Protocol(w["ps_Tref"], w["ps_Tref"], 60.0, quench_rate=1e6)
        self.assertAlmostEqual(p.equivalent_time(), 60.0, delta=1e-3)
        # a ramp: t_eq = int dT / (rate a_T), by the temperature instead of the time
        p = wlf.Protocol(363.15, 383.15, 0.0, rate=0.25, quench_rate=1e6)
        T = np.linspace(363.15, 383.15, 400001)
        f = wlf.inverse_shift(T, w["ps_Tref"], w["ps_C1"], w["ps_C2"])
        self.assertAlmostEqual(p.equivalent_time() / (np.trapz(f, T) / 0.25), 1.0, delta=1e-6)
        # at the end: T_end, to the round-off of quench_rate t (1e6 K/s x 80 s x 2e-16)
        self.assertAlmostEqual(float(p.temperature(p.t_end)), p.T_end, delta=1e-7)

    def test_read_run_drops_repeated_output_lines(self):
        import tempfile
        with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
            f.write("t_s,T_stage_C,thickness_m\n0,90,2\n2,90.5,1.9\n2,90.5,1.9\n4,91,1.8\n")
        run = read_run(f.name)
        os.remove(f.name)
        np.testing.assert_array_equal(run["t_s"], [0, 2, 4])
        np.testing.assert_allclose(run["thickness_change_pct"], [0, -5, -10])


if __name__ == "__main__":
    unittest.main()
