#!/usr/bin/env python3
"""Reduced modulus from a load-unload indentation curve (Oliver and Pharr,
J. Mater. Res. 7 (1992) 1564) with the spherical area function.

The input is a two-column text file: depth h (m) and force P (N), one line per
sample, '#' for comments: loading, an optional hold at the maximum depth, then
unloading. Unloading starts at the last sample at the maximum depth (the end of
the hold); P_max and h_max are taken there.

1. The upper part of the unloading curve (P >= --fit-fraction P_max) is fitted
   by P = alpha (h - h_f)^m: for each trial h_f a straight-line fit in log-log,
   h_f chosen to minimise the squared residuals of P.
2. The contact stiffness at the maximum is S = dP/dh = m alpha (h_max - h_f)^(m-1).
3. The contact depth is h_c = h_max - 0.75 P_max / S (epsilon = 0.75, paraboloid).
4. The projected area of a sphere of radius R is A = pi (2 R h_c - h_c^2).
5. E_red = sqrt(pi) S / (2 sqrt(A)).

usage: reduced_modulus.py --radius R [--fit-fraction 0.5] FILE
The last line printed ends with E_red in Pa.
"""
import argparse
import math
import sys

import numpy as np

EPSILON = 0.75


def power_law_fit(h, p):
    """alpha, h_f, m of P = alpha (h - h_f)^m, least squares in P over h_f."""
    def fit(hf):
        x = np.log(h - hf)
        y = np.log(p)
        m, la = np.polyfit(x, y, 1)
        res = np.sum((np.exp(la) * (h - hf) ** m - p) ** 2)
        return res, math.exp(la), m

    hmin = h.min()
    span = h.max() - hmin
    lo, hi = hmin - 20.0 * span - 1e-30, hmin - 1e-9 * span
    # coarse scan then golden-section refinement of h_f
    grid = np.linspace(lo, hi, 400)
    vals = [fit(g)[0] for g in grid]
    k = int(np.argmin(vals))
    a, b = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    g = (math.sqrt(5) - 1) / 2
    c, d = b - g * (b - a), a + g * (b - a)
    for _ in range(200):
        if fit(c)[0] < fit(d)[0]:
            b = d
        else:
            a = c
        c, d = b - g * (b - a), a + g * (b - a)
    hf = 0.5 * (a + b)
    _, alpha, m = fit(hf)
    at_edge = hf - lo < 2.0 * (grid[1] - grid[0])
    return alpha, hf, m, at_edge


def reduced_modulus(h, p, radius, fit_fraction=0.5):
    """dict with P_max, h_max, fit parameters, S, h_c, A and E_red."""
    h = np.asarray(h, dtype=float)
    p = np.asarray(p, dtype=float)
    imax = int(np.nonzero(h >= h.max())[0][-1])
    pmax, hmax = p[imax], h[imax]
    unload_h, unload_p = h[imax:], p[imax:]
    sel = unload_p >= fit_fraction * pmax
    if sel.sum() < 3:
        raise ValueError("fewer than 3 unloading points in the fitted range")
    alpha, hf, m, at_edge = power_law_fit(unload_h[sel], unload_p[sel])
    s = m * alpha * (hmax - hf) ** (m - 1.0)
    hc = hmax - EPSILON * pmax / s
    area = math.pi * (2.0 * radius * hc - hc * hc)
    if area <= 0.0:
        raise ValueError("non-positive contact area")
    e_red = math.sqrt(math.pi) * s / (2.0 * math.sqrt(area))
    return dict(P_max=pmax, h_max=hmax, alpha=alpha, h_f=hf, m=m, S=s, h_c=hc, A=area, E_red=e_red,
                hf_at_edge=at_edge)


def main(argv=None):
    ap = argparse.ArgumentParser(description="Oliver-Pharr reduced modulus, spherical indenter")
    ap.add_argument("file")
    ap.add_argument("--radius", type=float, required=True, help="indenter radius (m)")
    ap.add_argument("--fit-fraction", type=float, default=0.5,
                    help="fit the unloading curve above this fraction of P_max")
    a = ap.parse_args(argv)
    data = np.loadtxt(a.file, comments="#", ndmin=2)
    r = reduced_modulus(data[:, 0], data[:, 1], a.radius, a.fit_fraction)
    print(f"P_max = {r['P_max']:.6g} N at h_max = {r['h_max']:.6g} m")
    print(f"unloading fit: P = {r['alpha']:.6g} (h - {r['h_f']:.6g})^{r['m']:.4f}")
    if r["hf_at_edge"]:
        print("note: h_f is at the lower end of its search range (20 fitted spans below the data):")
        print("      the fitted part of the unloading curve is steeper than any power law; S is its slope")
    print(f"S = {r['S']:.6g} N/m, h_c = {r['h_c']:.6g} m, A = {r['A']:.6g} m^2")
    print(f"E_red = {r['E_red']:.6g} Pa")
    return 0


if __name__ == "__main__":
    sys.exit(main())
