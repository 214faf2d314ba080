#!/usr/bin/env python3
"""Checks of a short layer run (ctest example_layer):

1. the mean neck radius grows monotonically;
2. compute neck/radius equals the exact lens geometry of the dumped
   configuration (all pair contacts, minimum image in x and y, each once);
3. surface sintering (n = 3, tau_s = 110 h) is ahead of viscous sintering
   (n = 1, tau_s = 666 s) early on, as in the paper;
4. on the same packing, each stress-free set-up (--stress-free CSV...) sinters
   faster than the film held by its substrate (--constrained CSV): larger mean
   x/r_p and delta_p/r_p at the end, a lower in-plane stress (tension), and a
   box that shrank while the constrained one kept its width.

usage: check_layer.py N1.csv N1.dump N3.csv [--constrained CSV --stress-free CSV...]
"""
import argparse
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


def check_stress_free(constrained, stress_free):
    """check 4: the stress-free set-ups sinter faster than the constrained film"""
    ok = True
    c = np.atleast_1d(np.genfromtxt(constrained, delimiter=",", names=True))
    for path in stress_free:
        f = np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True))
        t = min(c["t_s"][-1], f["t_s"][-1])
        val = {k: (np.interp(t, f["t_s"], f[k]), np.interp(t, c["t_s"], c[k]))
               for k in ("x_over_rp", "deltap_over_rp", "stress_inplane_pa", "box_width_m")}
        print(f"4. {path.split('/')[-1]} vs {constrained.split('/')[-1]} at {t:g} s: "
              f"x/r_p {val['x_over_rp'][0]:.4f} vs {val['x_over_rp'][1]:.4f}, "
              f"delta_p/r_p {val['deltap_over_rp'][0]:.4e} vs {val['deltap_over_rp'][1]:.4e}, "
              f"in-plane stress {val['stress_inplane_pa'][0]:.3g} vs "
              f"{val['stress_inplane_pa'][1]:.3g} Pa, box width change "
              f"{val['box_width_m'][0] / f['box_width_m'][0] - 1:+.2e} vs "
              f"{val['box_width_m'][1] / c['box_width_m'][0] - 1:+.2e}")
        if not (val["x_over_rp"][0] > val["x_over_rp"][1] and
                val["deltap_over_rp"][0] > val["deltap_over_rp"][1]):
            print("   FAIL: the stress-free layer does not sinter faster than the constrained one")
            ok = False
        if not val["stress_inplane_pa"][0] < val["stress_inplane_pa"][1]:
            print("   FAIL: the stress-free layer holds more in-plane tension")
            ok = False
        if not (val["box_width_m"][0] < f["box_width_m"][0] and
                val["box_width_m"][1] == c["box_width_m"][0]):
            print("   FAIL: the stress-free box did not shrink, or the constrained one changed")
            ok = False
    return ok


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("n1_csv")
    ap.add_argument("n1_dump")
    ap.add_argument("n3_csv")
    ap.add_argument("--constrained")
    ap.add_argument("--stress-free", nargs="+", default=[])
    a = ap.parse_args()
    n1_csv, n1_dump, n3_csv = a.n1_csv, a.n1_dump, a.n3_csv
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

    if a.constrained:
        ok = check_stress_free(a.constrained, a.stress_free) and ok

    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
