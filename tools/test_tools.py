#!/usr/bin/env python3
"""Unit tests of the post-processing tools (run by ctest as tools_python)."""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import frenkel  # noqa: E402
import make_potentials as mp  # noqa: E402
import size_series  # noqa: E402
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

    def test_surface_profile_of_one_sphere_over_the_box(self):
        # one sphere of radius r at height z (a periodic image across x = 0) over an L x L
        # base: mean height (pi r^2 z + 2/3 pi r^3) / L^2; mean square (pi r^2 z^2 +
        # 4/3 pi r^3 z + pi r^4 / 2) / L^2; highest point z + r
        r, z, L = 2e-6, 3e-6, 10e-6
        atoms = self.atoms([[0.5e-6, 5e-6, z, r]])
        mean, sd, peak = indentation.surface_profile(self.box, atoms, spacing=0.01e-6)
        m1 = (math.pi * r * r * z + 2.0 / 3.0 * math.pi * r ** 3) / L ** 2
        m2 = (math.pi * r * r * z * z + 4.0 / 3.0 * math.pi * r ** 3 * z + math.pi * r ** 4 / 2) / L ** 2
        self.assertAlmostEqual(mean / m1, 1.0, delta=2e-3)
        self.assertAlmostEqual(sd / math.sqrt(m2 - m1 * m1), 1.0, delta=2e-3)
        self.assertAlmostEqual((peak + mean) / (z + r), 1.0, delta=1e-4)


class TipContactsTest(unittest.TestCase):
    """Particles on the tip at the end of the hold, from an in.indent log."""

    def write_log(self, d, rows):
        with open(os.path.join(d, "log.t"), "w") as f:
            for block in rows:
                f.write("   Step          Time         v_apex           c_F           v_Pt         c_F[4]   CPULeft\n")
                for step, pt, n in block:
                    f.write(f"{step} {step * 2e-4:g} 1e-5 {pt:g} {pt:g} {n} 0\n")
                f.write("Loop time of 1 on 1 procs for 10 steps with 100 atoms\n")

    def test_end_of_the_hold_and_none_under_depth_control(self):
        import tempfile
        import indentation_sites
        with tempfile.TemporaryDirectory() as d:
            # loading to 1e-3 N, a hold at the force reached (0.996e-3), unloading
            self.write_log(d, [[(0, 0, 0), (2500, 5e-4, 8), (5000, 1e-3, 20)],
                               [(5000, 0.996e-3, 20), (6000, 0.996e-3, 24)],
                               [(6000, 0.996e-3, 24), (8500, 0.936e-3, 20), (11000, 0.3e-3, 9)]])
            self.assertEqual(indentation_sites.tip_contacts(os.path.join(d, "t")), 24)
            self.write_log(d, [[(0, 0, 0), (2500, 0, 8), (5000, 0, 20)]])    # depth control
            self.assertTrue(math.isnan(indentation_sites.tip_contacts(os.path.join(d, "t"))))
            self.assertTrue(math.isnan(indentation_sites.tip_contacts(os.path.join(d, "none"))))


class DumpTimesTest(unittest.TestCase):
    """analyze_contacts.py takes a dump's times from its ITEM: TIME, else from --dt."""

    def write_dump(self, path, with_time):
        with open(path, "w") as f:
            for step, t in ((0, 0.0), (40000, 20.0)):
                if with_time:
                    f.write(f"ITEM: TIME\n{t:.17g}\n")
                f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n1\n"
                        "ITEM: BOX BOUNDS pp pp fm\n0 1\n0 1\n0 1\nITEM: ATOMS id x\n1 0.5\n")

    def test_time_of_the_dump_else_of_the_step(self):
        import tempfile
        import analyze_contacts
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "a.dump")
            self.write_dump(p, True)
            self.assertEqual(analyze_contacts.dump_times(p, 1.0), {0: 0.0, 40000: 20.0})
            self.assertEqual(analyze_contacts.box_widths(analyze_contacts.dump_headers(p, None)),
                             {0: 1.0, 40000: 1.0})
            self.write_dump(p, False)
            self.assertEqual(analyze_contacts.dump_times(p, 2e-4), {0: 0.0, 40000: 8.0})
            with self.assertRaises(SystemExit):
                analyze_contacts.dump_times(p, None)


class LogTimesTest(unittest.TestCase):
    """log_times.py: each LAMMPS log's loop time, steps and ranks, and the kind of run its
    name gives (the names of examples/size and examples/heating)"""

    def test_rows_and_kinds(self):
        import csv
        import io
        import tempfile
        import contextlib
        import log_times
        logs = {"log.deposit": [(2.5, 1, 1000)], "log.T110": [(40.0, 1, 100000), (60.0, 1, 150000)],
                "log.T110_nosinter": [(90.0, 1, 250000)], "log.T110_site2": [(15.0, 1, 30000)],
                "log.heating_T100": [(300.0, 2, 460000)], "log.heating_T100_hold20": [(20.0, 2, 30000)],
                "log.other": [(1.0, 1, 10)], "log.empty": []}
        self.assertEqual([log_times.kind_of(n) for n in logs],
                         ["deposit", "heating", "heating", "test", "heating", "branch", "other", "other"])
        # the heating example's names with --name suffixes
        self.assertEqual([log_times.kind_of(n) for n in ("log.heating_T110_growth_volume",
                          "log.heating_T110_growth_volume_hold20", "log.heating_T100_conduction_hold60",
                          "log.heating_T100_dt5e-4", "log.T110_site")],
                         ["heating", "branch", "branch", "heating", "other"])
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "r2"))
            for name, loops in logs.items():
                with open(os.path.join(d, "r2", name), "w") as f:
                    for t, p, n in loops:
                        f.write(f"Loop time of {t} on {p} procs for {n} steps with 1000 atoms\n")
            out = os.path.join(d, "t.csv")
            with contextlib.redirect_stderr(io.StringIO()) as err:
                log_times.main(["--run", "a", d, "--wall", "a=123.4", "--out", out])
            with open(out) as f:
                rows = {r["log"]: r for r in csv.DictReader(f)}
            self.assertNotIn("r2/log.empty", rows)    # no loop: not a row
            self.assertEqual(float(rows["r2/log.T110"]["seconds"]), 100.0)
            self.assertEqual(int(rows["r2/log.T110"]["steps"]), 250000)
            self.assertEqual(int(rows["r2/log.heating_T100"]["ranks"]), 2)
            self.assertEqual((rows[""]["kind"], float(rows[""]["seconds"])), ("wall", 123.4))
            # the core-minutes per kind: loop time x ranks, (100 + 90 + 2 x 300) s
            self.assertRegex(err.getvalue(), r"a heating\s+13\.2 core-min")
            for bad in (["--run", "a", os.path.join(d, "none")],     # no folder
                        ["--run", "a", os.path.join(d, "r2"), "--wall", "b=1"],    # no run b
                        ["--run", "a", os.path.join(d, "r2"), "--wall", "a=nan"]):
                with self.assertRaises(SystemExit), contextlib.redirect_stderr(io.StringIO()):
                    log_times.main(bad)
            os.makedirs(os.path.join(d, "empty"))
            with open(os.path.join(d, "empty", "log.deposit"), "w") as f:
                f.write("no loop here\n")
            with self.assertRaises(SystemExit), contextlib.redirect_stderr(io.StringIO()):
                log_times.main(["--run", "a", os.path.join(d, "empty")])    # no log with a loop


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

    def test_read_run_gives_both_fractions(self):
        """a new CSV has both fractions; a reference CSV the sphere-volume fraction
        alone, an older one the same values as solid_fraction: NaN solid fraction"""
        import tempfile
        for header, rows, solid in (
                ("sphere_volume_fraction,solid_fraction", "0,2,0.6,0.59\n2,1.9,0.7,0.68\n", [0.59, 0.68]),
                ("sphere_volume_fraction", "0,2,0.6\n2,1.9,0.7\n", [np.nan, np.nan]),
                ("solid_fraction", "0,2,0.6\n2,1.9,0.7\n", [np.nan, np.nan])):
            with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
                f.write(f"t_s,thickness_m,{header}\n{rows}")
            run = read_run(f.name)
            os.remove(f.name)
            np.testing.assert_array_equal(run["sphere_volume_fraction"], [0.6, 0.7], err_msg=header)
            np.testing.assert_array_equal(run["solid_fraction"], solid, err_msg=header)


class MakePotentialsTest(unittest.TestCase):
    """tools/make_potentials.py: parameter sets from material data"""

    REPO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "potentials")

    def generate(self, *args):
        import contextlib
        import io
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            self.assertEqual(mp.main(list(args)), 0)
        return buf.getvalue()

    def test_repository_files_are_its_output(self):
        # the paper's calibration at 1.5 um and 110 C: the two files of potentials/
        for part, name in (("sinter", "ps_110C_r1.5um.lmp"), ("glass", "ps_glass_25C_r1.5um.lmp")):
            text = self.generate("--radius", "1.5um", "--temperature", "383.15", "--stiffness",
                                 "paper", "--part", part)
            with open(os.path.join(self.REPO, name)) as f:
                self.assertEqual(text, f.read(), name)

    def test_reproduces_the_papers_calibration(self):
        m = mp.Material()
        p = mp.parameters(m, 1.5e-6, 383.15, stiffness="paper")
        self.assertAlmostEqual(p["tau1"], 666.0, places=9)
        self.assertAlmostEqual(p["tau3"], 396000.0, places=6)
        self.assertAlmostEqual(p["fa"] / (3 * math.pi * 0.031 * 0.75e-6), 1.0, places=12)
        self.assertEqual((p["k1"], p["kcrit"], p["kc"]), (100.0, 400.0, 50.0))
        self.assertAlmostEqual(p["eta"], 0.1, places=12)
        # the collision time of the mass scaling: pi sqrt(m_eff / k1), m_eff = m / 2
        mass = p["rho"] * 4 / 3 * math.pi * 1.5e-6 ** 3
        self.assertAlmostEqual(math.pi * math.sqrt(0.5 * mass / p["k1"]), 5e-3, places=15)
        # WLF referred to 110 C: Ferry's constants at T_g, as the heating example's
        self.assertAlmostEqual(p["C2"], 60.0, places=12)
        self.assertAlmostEqual(p["C1"], 13.7 * 50 / 60, places=12)
        # Johnson's cavity pressure for E/Y = 30, tan(beta) = 0.3: 1.40 Y
        self.assertAlmostEqual(p["p_y"] / 1.3991e8, 1.0, places=4)
        # the reptation time of the melt of tau_1 (Doi-Edwards, eta = pi^2 G_N tau_rep / 12):
        # eta = 3 gamma tau_1 / (2 r) = 2.07e7 Pa s, G_N = 0.2 MPa -> 125.5 s
        eta = 3 * 0.031 * 666.0 / (2 * 1.5e-6)
        self.assertAlmostEqual(p["tau_rep"] / (12 * eta / (math.pi ** 2 * 0.2e6)), 1.0, places=12)
        self.assertAlmostEqual(p["tau_rep"], 125.5, places=1)

    def test_scaling_laws(self):
        m = mp.Material()
        a = mp.parameters(m, 0.5e-6, 378.15)
        b = mp.parameters(m, 2.0e-6, 378.15)
        # f_a ~ R_eff, tau_s ~ r (Frenkel, eta r / gamma), at one temperature; tau_3 ~ r^2
        # (the adhesion-driven law, tau ~ r^(2 n / 3))
        self.assertAlmostEqual(b["fa"] / a["fa"], 4.0, places=12)
        self.assertAlmostEqual(b["tau1"] / a["tau1"], 4.0, places=12)
        self.assertAlmostEqual(b["tau3"] / a["tau3"], 16.0, places=11)
        # the modulus does not depend on r; the JKR neck a/r ~ r^(-1/3)
        self.assertEqual(a["E"], b["E"])
        self.assertAlmostEqual((b["a_jkr"] / 2e-6) / (a["a_jkr"] / 0.5e-6), 4 ** (-1 / 3), places=12)
        # JKR: a^3 E* / R_eff^2 = 9 pi gamma; k1 delta_sf = f_a; the lens of delta_sf is a
        for p in (a, b):
            reff = 0.5 * p["r"]
            self.assertAlmostEqual(p["a_jkr"] ** 3 * p["Estar"] / reff ** 2 / (9 * math.pi * m.gamma),
                                   1.0, places=12)
            self.assertAlmostEqual(p["k1"] * p["delta_sf"] / p["fa"], 1.0, places=12)
            d = 2 * p["r"] - p["delta_sf"]
            lens = math.sqrt(p["r"] ** 2 - (0.5 * d) ** 2)
            self.assertAlmostEqual(lens / p["a_jkr"], 1.0, places=9)

    def test_temperature_shift_is_that_of_sinter_wlf(self):
        # a set made at T1, shifted to T2 with its own T_ref C1 C2 (as sinter/wlf does),
        # gives the tau_1 of the set made at T2
        m = mp.Material()
        for T1, T2 in ((383.15, 363.15), (373.15, 388.15), (368.15, 378.15)):
            p1, p2 = mp.parameters(m, 1e-6, T1), mp.parameters(m, 1e-6, T2)
            shifted = p1["tau1"] / wlf.inverse_shift(T2, T1, p1["C1"], p1["C2"])
            self.assertAlmostEqual(shifted / p2["tau1"], 1.0, places=10)
            shifted = p1["tau3"] / wlf.inverse_shift(T2, T1, p1["C1"], p1["C2"])
            self.assertAlmostEqual(shifted / p2["tau3"], 1.0, places=10)
            shifted = p1["tau_rep"] / wlf.inverse_shift(T2, T1, p1["C1"], p1["C2"])
            self.assertAlmostEqual(shifted / p2["tau_rep"], 1.0, places=10)
        # tau_rep does not depend on the particle size
        self.assertEqual(mp.parameters(m, 0.5e-6, 383.15)["tau_rep"], mp.parameters(m, 2e-6, 383.15)["tau_rep"])

    def test_modulus_from_glass_to_rubber(self):
        m = mp.Material()
        E = [mp.modulus(m, T, 60.0)[0] for T in (330.0, 363.15, 373.15, 378.15, 383.15, 400.0)]
        self.assertTrue(all(x > y for x, y in zip(E, E[1:])))
        self.assertAlmostEqual(E[0] / m.E_glass, 1.0, places=6)
        self.assertAlmostEqual(E[-1] / (3 * m.G_plateau), 1.0, places=6)
        # at T_g the alpha relaxation time is tau_alpha_g: E - E_r falls by 1/e there
        Eg = mp.modulus(m, m.T_g, m.tau_alpha_g)[0]
        self.assertAlmostEqual((Eg - 3 * m.G_plateau) / (m.E_glass - 3 * m.G_plateau), math.exp(-1),
                               places=12)
        # surface forces cannot deform a contact beyond the fully sintered one
        p = mp.parameters(m, 0.25e-6, 383.15)
        self.assertEqual(p["delta_sf"], p["delta_cap"])

    def test_mazur_critical_radius(self):
        m = mp.Material()
        # at r_crit the JKR neck is that of the densified packing, (a/r)_c
        Es = 1.236e6
        rc = mp.critical_radius(m, Es, 0.58)
        self.assertAlmostEqual(mp.jkr_radius(m, Es, 0.5 * rc) / rc, mp.neck_fraction(0.58), places=12)
        # the paper's 1.055 um at phi_0 = 0.58 and gamma = 0.031 N/m: E* = 1.236 MPa
        self.assertAlmostEqual(rc / 1.055e-6, 1.0, delta=1e-3)
        # the model's counterpart: below rfull the JKR overlap reaches the cap 4/3 phi r_p
        p = mp.parameters(m, 1.5e-6, 383.15)
        for f, capped in ((0.99, True), (1.01, False)):
            q = mp.parameters(m, f * p["rfull"], 383.15)
            self.assertEqual(q["delta_sf"] == q["delta_cap"], capped)
        # the densified packing: centre distance 2 r phi_0^(1/3) gives solid fraction 1
        ac = mp.neck_fraction(0.58)
        self.assertAlmostEqual(0.58 / (math.sqrt(1 - ac * ac)) ** 3, 1.0, places=12)

    def test_command_line(self):
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "ps.lmp")
            mp.main(["--radius", "0.25um", "--temperature", "378.15", "--out", path])
            values = wlf.potentials(path)
        self.assertAlmostEqual(values["ps_r"], 0.25e-6, places=18)
        for name in ("ps_k1", "ps_fa", "ps_tau1", "ps_kcrit", "ps_kc", "ps_kt", "ps_eta", "ps_tc",
                     "ps_rmin", "ps_rmax", "ps_Tref", "ps_C1", "ps_C2", "psg_E", "psg_py", "psg_Y"):
            self.assertIn(name, values)
            self.assertGreater(values[name], 0.0)
        # Celsius instead of kelvin, a bad radius: errors that say so
        import contextlib
        import io
        for args, word in ((["--radius", "1um", "--temperature", "110"], "kelvin"),
                           (["--radius", "-1", "--temperature", "383"], "radius")):
            err = io.StringIO()
            with contextlib.redirect_stderr(err), self.assertRaises(SystemExit):
                mp.main(args)
            self.assertIn(word, err.getvalue())


class SizeSeriesTest(unittest.TestCase):
    def test_geometric_similarity(self):
        a, b = size_series.geometry(1.5e-6, 2178), size_series.geometry(0.5e-6, 2178)
        self.assertAlmostEqual(a["L"], 60e-6, places=15)        # the paper's layer
        self.assertAlmostEqual(a["R_tip"], 63.5e-6, places=15)
        self.assertAlmostEqual(b["L"] / a["L"], 1 / 3, places=12)
        self.assertAlmostEqual(b["load"] / a["load"], 1 / 9, places=12)
        self.assertAlmostEqual(b["rate"] / b["load"], a["rate"] / a["load"], places=12)

    def test_crossing(self):
        self.assertAlmostEqual(size_series.crossing([1.0, 4.0], [2.0, 0.5]), 2.0, places=12)
        self.assertIsNone(size_series.crossing([1.0, 2.0], [2.0, 3.0]))


if __name__ == "__main__":
    unittest.main()
