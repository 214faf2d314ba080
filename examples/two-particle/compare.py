#!/usr/bin/env python3
"""Compare the two-particle run with the closed form of the sinter model.

delta_p/r_p = (t/tau_s)^(1/n) (paper eq. 4 at f_ep = f_a), and the neck radius
of two equal spheres at overlap delta = delta_p + f_a/k(delta_p) from the exact
lens, x^2 = r delta - delta^2/4 (for n = 1 this is Frenkel's x/r = sqrt(t/tau_s)
up to the elastic overlap and the delta^2/4 term). Writes a PNG and exits
non-zero when the run departs from the closed form by more than --tol.
"""
import argparse
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("data", help="fix ave/time output of in.two-particle")
    ap.add_argument("--png", default="two-particle.png")
    ap.add_argument("--n", type=float, default=1.0)
    ap.add_argument("--tau-s", type=float, default=666.0)
    ap.add_argument("--radius", type=float, default=1.5e-6)
    ap.add_argument("--k1", type=float, default=100.0)
    ap.add_argument("--kcrit", type=float, default=1000.0)
    ap.add_argument("--phi", type=float, default=0.5)
    ap.add_argument("--fa", type=float, default=1.0e-7)
    ap.add_argument("--tol", type=float, default=0.01, help="relative tolerance")
    ap.add_argument("--t-min", type=float, default=5.0, help="compare from this time (s)")
    a = ap.parse_args()

    _, t, dp_rp, x, x_r = np.loadtxt(a.data, comments="#", unpack=True, ndmin=2)
    r = a.radius
    rp = r    # equal spheres: r_p = 2 R_eff = r
    dp_ref = (t / a.tau_s) ** (1.0 / a.n)
    k = np.minimum(a.kcrit, a.k1 + (a.kcrit - a.k1) * dp_ref / a.phi)
    delta = dp_ref * rp + a.fa / k
    x_ref = np.sqrt(r * delta - 0.25 * delta**2)
    frenkel = np.sqrt(t / a.tau_s)

    sel = t >= a.t_min
    err_dp = np.max(np.abs(dp_rp[sel] / dp_ref[sel] - 1.0))
    err_x = np.max(np.abs(x[sel] / x_ref[sel] - 1.0))
    print(f"samples compared: {sel.sum()} (t = {t[sel][0]:g} .. {t[sel][-1]:g} s)")
    print(f"max relative deviation of delta_p/r_p from (t/tau_s)^(1/n): {err_dp:.3e}")
    print(f"max relative deviation of x from the lens of that overlap:   {err_x:.3e}")
    if a.n == 1.0:
        err_f = np.max(np.abs(x_r[sel] / frenkel[sel] - 1.0))
        print(f"max relative deviation of x/r from Frenkel sqrt(t/tau_s):     {err_f:.3e}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(t, dp_rp, "o", ms=3, label="LAMMPS sinter")
    ax[0].plot(t, dp_ref, "-", label=r"$(t/\tau_s)^{1/n}$")
    ax[0].set_xlabel("t (s)")
    ax[0].set_ylabel(r"$\delta_p / r_p$")
    ax[0].legend()
    ax[1].plot(t, x_r, "o", ms=3, label="LAMMPS sinter (compute neck/radius)")
    ax[1].plot(t, x_ref / r, "-", label="lens of closed-form overlap")
    if a.n == 1.0:
        ax[1].plot(t, frenkel, "--", label=r"Frenkel $\sqrt{t/\tau_s}$")
    ax[1].set_xlabel("t (s)")
    ax[1].set_ylabel("x / r")
    ax[1].legend()
    fig.suptitle(f"two-particle sintering, n = {a.n:g}, tau_s = {a.tau_s:g} s")
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    print(f"plot written to {a.png}")

    ok = err_dp < a.tol and err_x < a.tol
    print("PASS" if ok else f"FAIL: deviation above {a.tol}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
