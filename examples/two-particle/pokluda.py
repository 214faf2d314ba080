#!/usr/bin/env python3
"""Compare in.pokluda's runs with Frenkel and modified Frenkel (tools/frenkel.py).

The plastic neck of the run, x_p = lens of two spheres of the grown radius a at
the overlap delta_p (what sintering made), against Pokluda's x/a0; the radius
against his a(theta) at the same time; and the neck at the current overlap
(plastic + elastic f_a/k). Writes a PNG and exits non-zero when the run with
growth departs from the modified Frenkel curve by more than --tol while
--x-min < x/a0 < 0.5.

usage: pokluda.py GROWTH.dat [--control FRENKEL.dat] [--png pokluda.png]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import frenkel  # noqa: E402


def load(path):
    _, t, x, a, dp_rp = np.loadtxt(path, comments="#", unpack=True, ndmin=2)
    dp = dp_rp * a                                   # r_p = a for two equal spheres
    xp = np.sqrt(dp * (4.0 * a - dp)) / 2.0          # plastic neck over a0
    return t[1:], x[1:], a[1:], xp[1:]


def deviation(t, xp, tau_s, x_min):
    xm, am = frenkel.modified_frenkel(t, tau_s)
    sel = (xp > x_min) & (xp < 0.5)
    return np.max(np.abs(xp[sel] / xm[sel] - 1.0)), sel, xm, am


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("data")
    ap.add_argument("--control", help="the run without growth (Frenkel's rate)")
    ap.add_argument("--tau-s", type=float, default=666.0)
    ap.add_argument("--tol", type=float, default=0.01)
    ap.add_argument("--x-min", type=float, default=0.05)
    ap.add_argument("--png", default="pokluda.png")
    a = ap.parse_args()

    t, x, rad, xp = load(a.data)
    err, sel, xm, am = deviation(t, xp, a.tau_s, a.x_min)
    err_a = np.max(np.abs(rad[sel] / am[sel] - 1.0))
    full = sel & (x > 0.2)
    err_full = np.max(np.abs(x[full] / xm[full] - 1.0))
    print(f"with growth: {sel.sum()} samples with {a.x_min} < x/a0 < 0.5 (t = {t[sel][0]:g} .. {t[sel][-1]:g} s)")
    print(f"  max relative deviation of the plastic neck from modified Frenkel: {err:.3e}")
    print(f"  max relative deviation of a/a0 from Pokluda's a(theta):           {err_a:.3e}")
    print(f"  neck at the current overlap (elastic f_a/k included), x/a0 > 0.2:  {err_full:.3e}")
    print(f"  a/a0 at {t[-1]:g} s: {rad[-1]:.6f} (Pokluda {am[-1]:.6f})")
    ok = err < a.tol
    curves = [("sinter/combined + fix sinter/grow (plastic neck)", t, xp)]
    if a.control:
        tc, xc, _, xpc = load(a.control)
        err_c, _, _, _ = deviation(tc, xpc, a.tau_s, a.x_min)
        fr = np.sqrt(tc / a.tau_s)
        print(f"control without growth: plastic neck vs modified Frenkel {err_c:.3e}, "
              f"vs Frenkel {np.max(np.abs(xpc[xpc < 0.5] / fr[xpc < 0.5] - 1.0)):.3e}")
        curves.append(("sinter n = 1, no growth (plastic neck)", tc, xpc))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for label, tt, xx in curves:
        ax.plot(tt, xx, "o", ms=2.5, label=label)
    tt = np.linspace(0, t[-1], 300)
    ax.plot(tt, frenkel.frenkel(tt, a.tau_s), "k--", label="Frenkel")
    ax.plot(tt, frenkel.modified_frenkel(tt, a.tau_s)[0], "k:", label="modified Frenkel (Pokluda et al.)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("neck radius x / a0")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    print(f"plot written to {a.png}")
    print("PASS" if ok else f"FAIL: deviation {err:.3e} above {a.tol}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
