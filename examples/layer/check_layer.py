#!/usr/bin/env python3
"""Checks of a short layer run (ctest example_layer):

1. the mean neck radius grows monotonically;
2. compute neck/radius equals the exact lens geometry of the dumped
   configuration (all pair contacts, minimum image in x and y, each once);
3. surface sintering (n = 3, tau_s = 110 h) is ahead of viscous sintering
   (n = 1, tau_s = 666 s) early on, as in the paper.

usage: check_layer.py N1.csv N1.dump N3.csv
"""
import sys

import numpy as np


def read_last_dump(path):
    """box (lo, hi per dim) and per-atom columns of the last snapshot."""
    with open(path) as f:
        lines = f.readlines()
    starts = [i for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")]
    s = starts[-1]
    step = int(lines[s + 1])
    n = int(lines[s + 3])
    box = np.array([[float(v) for v in lines[s + 5 + k].split()[:2]] for k in range(3)])
    cols = lines[s + 8].split()[2:]
    data = np.array([[float(v) for v in l.split()] for l in lines[s + 9:s + 9 + n]])
    return step, box, {c: data[:, i] for i, c in enumerate(cols)}


def lens_contacts(box, atoms):
    """neck radii and r_p of all contacts (textbook lens formula)."""
    x = np.stack([atoms["x"], atoms["y"], atoms["z"]], axis=1)
    r = atoms["radius"]
    L = box[:, 1] - box[:, 0]
    necks, rps = [], []
    for i in range(len(r)):
        d = x[i + 1:] - x[i]
        d[:, :2] -= L[:2] * np.round(d[:, :2] / L[:2])    # periodic in x and y
        dist = np.sqrt((d**2).sum(axis=1))
        rj = r[i + 1:]
        touch = dist < r[i] + rj
        for dd, r2 in zip(dist[touch], rj[touch]):
            t = dd * dd - r2 * r2 + r[i] ** 2
            necks.append(np.sqrt(4 * dd * dd * r[i] ** 2 - t * t) / (2 * dd))
            rps.append(2 * r[i] * r2 / (r[i] + r2))
    return np.array(necks), np.array(rps)


def main():
    n1_csv, n1_dump, n3_csv = sys.argv[1:4]
    n1 = np.atleast_1d(np.genfromtxt(n1_csv, delimiter=",", names=True))
    n3 = np.atleast_1d(np.genfromtxt(n3_csv, delimiter=",", names=True))
    ok = True

    growth = np.diff(n1["neck_radius_m"])
    print(f"1. neck radius over {len(n1)} samples: {n1['neck_radius_m'][0]:.4e} -> "
          f"{n1['neck_radius_m'][-1]:.4e} m, smallest step {growth.min():.3e} m")
    if not np.all(growth > 0):
        print("   FAIL: mean neck radius not monotone")
        ok = False

    step, box, atoms = read_last_dump(n1_dump)
    necks, rps = lens_contacts(box, atoms)
    last = n1[-1]
    dev_neck = abs(necks.mean() / last["neck_radius_m"] - 1)
    dev_xr = abs((necks / rps).mean() / last["x_over_rp"] - 1)
    print(f"2. dump step {step}: {len(necks)} contacts (compute: {last['contacts']:.0f}), "
          f"lens mean neck {necks.mean():.6e} vs compute {last['neck_radius_m']:.6e} "
          f"(rel. {dev_neck:.1e}), x/r_p rel. {dev_xr:.1e}")
    if len(necks) != int(last["contacts"]) or dev_neck > 1e-6 or dev_xr > 1e-6:
        print("   FAIL: compute neck/radius differs from the lens geometry of the dump")
        ok = False

    t_cmp = min(20.0, n1["t_s"][-1], n3["t_s"][-1])
    x1 = np.interp(t_cmp, n1["t_s"], n1["x_over_rp"])
    x3 = np.interp(t_cmp, n3["t_s"], n3["x_over_rp"])
    print(f"3. x/r_p at {t_cmp:g} s: n = 3 {x3:.4f}, n = 1 {x1:.4f} (ratio {x3 / x1:.3f})")
    if not x3 > x1:
        print("   FAIL: n = 3 not ahead of n = 1 early on")
        ok = False

    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
