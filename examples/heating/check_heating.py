#!/usr/bin/env python3
"""Checks of examples/heating/test.sh's runs (OUT/s110*.csv, s105.csv, c110.csv):
- stage mode: every particle at the stage temperature, which follows the protocol
  (ramp, hold, quench; tools/wlf.py's independent formula);
- the quench branch starts from the state of the main run at its restart time;
- both runs end quenched, at T_ref - C2 = 50 C;
- the hotter hold sinters more; a hold sinters further;
- conduction: the layer lags behind the base wall while heating, its top more
  than its mean, the lag decays while holding, and the cooler layer sinters less;
- radii that grow (g110, volume rule): the conserved volume at the start is the
  spheres' volume of the run with fixed radii (fix sinter/grow keeps 4/3 pi a0^3),
  the radii grow through the hold and stay once quenched, and no particle fills its
  cell at these small overlaps.
usage: check_heating.py OUT
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import wlf  # noqa: E402
from plot_heating import read_run  # noqa: E402

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def at(run, t, col):
    i = np.flatnonzero(np.isclose(run["t_s"], t, rtol=0, atol=1e-9))
    return run[col][i[0]] if len(i) else np.nan


out = sys.argv[1]
s110, b110 = read_run(f"{out}/s110.csv"), read_run(f"{out}/s110_hold2.csv")
s105, c110 = read_run(f"{out}/s105.csv"), read_run(f"{out}/c110.csv")
K = wlf.KELVIN
p110 = wlf.Protocol(105 + K, 110 + K, 6.0)
p105 = wlf.Protocol(100 + K, 105 + K, 6.0)

for name, run, p in (("s110", s110, p110), ("s105", s105, p105)):
    dev = np.max(np.abs(run["T_stage_C"] + K - p.temperature(run["t_s"])))
    check(dev < 1e-9, f"{name}: stage temperature follows the protocol (max deviation {dev:.2g} K)")
    lag = max(np.max(np.abs(run["T_mean_C"] - run["T_stage_C"])),
              np.max(np.abs(run["T_top_C"] - run["T_stage_C"])))
    check(lag < 1e-6, f"{name}: stage mode, particles at the stage temperature (max {lag:.2g} K)")
    check(run["T_stage_C"][-1] <= 50.0 + 1e-9, f"{name}: ends quenched, at {run['T_stage_C'][-1]:.4f} C")

t_branch = p110.t_ramp + 2.0
for col in ("x_over_rp", "deltap_over_rp", "thickness_m", "coordination"):
    a, b = at(s110, t_branch, col), b110[col][0]
    check(abs(a - b) <= 1e-9 * abs(a) and b110["t_s"][0] == t_branch,
          f"quench branch starts from the main run at t = {t_branch} s: {col} {b:.9g} vs {a:.9g}")
check(b110["T_stage_C"][-1] <= 50.0 + 1e-9, "quench branch ends at 50 C")

t_hold_end = p110.t_q
x0 = s110["x_over_rp"][0]
xh = at(s110, t_hold_end, "x_over_rp")
check(at(s110, t_branch, "x_over_rp") < xh, "the longer hold sinters further")
x105 = at(s105, p105.t_q, "x_over_rp")
check(x0 < x105 < xh, f"x/r_p after the 6 s hold: 105 C {x105:.4f} < 110 C {xh:.4f} (start {x0:.4f})")

ramp = c110["t_s"] <= p110.t_ramp
lag_mean = c110["T_stage_C"] - c110["T_mean_C"]
lag_top = c110["T_stage_C"] - c110["T_top_C"]
check(np.all(lag_mean[ramp] >= -1e-9) and np.max(lag_mean) > 0.0,
      f"conduction: the layer lags behind the wall while heating (largest mean lag {np.max(lag_mean):.3g} K)")
check(np.max(lag_top) > np.max(lag_mean), f"conduction: the top lags more ({np.max(lag_top):.3g} K)")
end_lag = at(c110, p110.t_q, "T_stage_C") - at(c110, p110.t_q, "T_mean_C")
check(end_lag < 0.5 * np.max(lag_mean), f"conduction: the lag decays while holding ({end_lag:.3g} K at the end)")
xc = at(c110, p110.t_q, "x_over_rp")
check(x0 < xc < xh, f"conduction: the cooler layer sinters less ({xc:.4f} < {xh:.4f})")

g110, gv = read_run(f"{out}/g110.csv"), np.genfromtxt(f"{out}/g110_volume.csv", delimiter=",", names=True)
f_g, f_s = g110["solid_fraction"][0], s110["sphere_volume_fraction"][0]
check(abs(f_g - f_s) <= 2e-7 * f_s,
      f"growth: the conserved volume (fix sinter/grow) is the spheres' at the start (fraction {f_g:.7f} vs {f_s:.7f})")
a = g110["radius_over_a0"]
hold = (g110["t_s"] >= p110.t_ramp) & (g110["t_s"] <= p110.t_q)
quenched = g110["T_stage_C"] <= 50.0 + 1e-9
check(np.all(np.diff(a[hold]) > 0.0) and a[-1] > 1.0,
      f"growth: the radii grow while the layer sinters (a/a0 {a[0]:.8f} -> {a[-1]:.8f}, rising through the hold)")
check(np.ptp(a[quenched]) <= 1e-8, f"growth: quenched radii stay (a/a0 range {np.ptp(a[quenched]):.2g})")
check(np.max(gv["cell_fraction_max"]) < 1.0 and np.max(gv["full_share"]) == 0.0,
      f"growth: no particle fills its cell (largest V0/V_cell {np.max(gv['cell_fraction_max']):.4f})")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
