#!/usr/bin/env python3
"""Frenkel and modified Frenkel neck growth of two equal viscous spheres.

Frenkel (1945):  x/r = sqrt(t/tau_s), with tau_s = 2 eta r / (3 gamma).

Modified Frenkel (Pokluda, Bellehumeur and Vlachopoulos, AIChE J. 43 (1997)
3253): the sintering angle theta (sin theta = x/a) grows as

    dtheta/dt = C 2^(-5/3) cos(theta) sin(theta) (2 - cos theta)^(1/3)
                / ((1 - cos theta) (1 + cos theta)^(1/3))

while the particle radius grows with theta at constant volume,

    a = a0 (4 / ((1 + cos theta)^2 (2 - cos theta)))^(1/3),   x = a sin(theta).

For small theta, theta^2 = C t. C is fixed here by tau_s so that both models
agree with Frenkel's x/a0 = sqrt(t/tau_s) for small necks: C = 1/tau_s.

usage: frenkel.py --tau-s 666 --t-end 180 [--dt 1] [--radius 1.5e-6]
prints t, Frenkel x/r, modified Frenkel x/a0 and a/a0 as CSV.
"""
import argparse
import math
import sys

import numpy as np


def frenkel(t, tau_s):
    """x/r = sqrt(t/tau_s)."""
    return np.sqrt(np.asarray(t, dtype=float) / tau_s)


def free_pair_neck(t, tau_s, n=1.0, r=1.5e-6, k1=100.0, kcrit=400.0, phi=0.2, fa=2.19e-7,
                   psi=1.0):
    """x/r of two free equal spheres (radius r, r_p = r) of the sinter model at rest
    (f_ep = f_a): delta_p/r_p = min((t/tau_s)^(1/n), phi), overlap delta = delta_p +
    f_a/k(delta_p), and the neck of the lens, x^2 = delta (4 r - delta) / 4. It differs
    from Frenkel by the elastic overlap f_a/k (above it early) and by the cap phi
    (below it once t > phi^n tau_s). Defaults: potentials/ps_110C_r1.5um.lmp."""
    dp = np.minimum((np.asarray(t, dtype=float) / tau_s) ** (1.0 / n), phi)
    k = np.minimum(kcrit, k1 + (kcrit - k1) * (dp / phi) ** psi)
    delta = dp * r + fa / k
    return np.sqrt(delta * (4.0 * r - delta) / 4.0) / r


def _dtheta_dt(theta, c):
    ct, st = math.cos(theta), math.sin(theta)
    return (c * 2.0 ** (-5.0 / 3.0) * ct * st * (2.0 - ct) ** (1.0 / 3.0)
            / ((1.0 - ct) * (1.0 + ct) ** (1.0 / 3.0)))


def radius_ratio(theta):
    """a/a0 at sintering angle theta (volume of the two truncated spheres kept)."""
    ct = np.cos(theta)
    return (4.0 / ((1.0 + ct) ** 2 * (2.0 - ct))) ** (1.0 / 3.0)


def modified_frenkel(t, tau_s, steps_per_sample=200):
    """x/a0 and a/a0 of the modified Frenkel model at the times t (ascending).

    Integrated in theta^2 from the small-angle solution theta^2 = t/tau_s at
    a tiny start time, with RK4 on d(theta^2)/dt = 2 theta dtheta/dt (regular
    at theta = 0), up to the coalescence angle pi/2.
    """
    t = np.asarray(t, dtype=float)
    c = 1.0 / tau_s
    f = lambda s: 2.0 * math.sqrt(s) * _dtheta_dt(math.sqrt(s), c) if s > 0 else c
    out = np.zeros_like(t)
    t0 = 1e-9 * tau_s
    s = t0 / tau_s    # theta^2
    tc = t0
    for i, ti in enumerate(t):
        if ti <= t0:
            out[i] = math.sqrt(max(ti, 0.0) / tau_s)
            continue
        h = (ti - tc) / steps_per_sample
        for _ in range(steps_per_sample):
            if s >= (math.pi / 2) ** 2:
                break
            k1 = f(s)
            k2 = f(s + 0.5 * h * k1)
            k3 = f(s + 0.5 * h * k2)
            k4 = f(s + h * k3)
            s = min(s + h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0, (math.pi / 2) ** 2)
        tc = ti
        out[i] = math.sqrt(s)
    theta = out
    a = radius_ratio(theta)
    return a * np.sin(theta), a


def main(argv=None):
    ap = argparse.ArgumentParser(description="Frenkel and modified Frenkel neck growth")
    ap.add_argument("--tau-s", type=float, default=666.0, help="sintering time scale (s)")
    ap.add_argument("--t-end", type=float, default=180.0)
    ap.add_argument("--dt", type=float, default=10.0, help="output interval (s)")
    a = ap.parse_args(argv)
    t = np.arange(0.0, a.t_end + 0.5 * a.dt, a.dt)
    xm, am = modified_frenkel(t, a.tau_s)
    print("t_s,frenkel_x_over_r,modified_frenkel_x_over_a0,modified_frenkel_a_over_a0")
    for ti, xf, x2, a2 in zip(t, frenkel(t, a.tau_s), xm, am):
        print(f"{ti:g},{xf:.6f},{x2:.6f},{a2:.6f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
