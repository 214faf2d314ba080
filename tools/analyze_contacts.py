#!/usr/bin/env python3
"""Which contacts of a sintering layer lag behind the free-pair law?

Reads the particle dump (NAME.dump: id radius ... f_base[1] f_base[9]) and the
pair-contact dump (NAME.contacts: atom IDs, distance, force/distance, delta_p,
neck radius) written by examples/layer/in.sinter, and reports for each dumped
time t the plastic overlap of each group of contacts relative to the free
pair's delta_p / r_p = t / tau_s (n = 1), and their mean f_ep / f_a (f_ep =
normal force + f_a; the sintering rate is proportional to it):

  all       every pair contact
  original  contacts already present at the first dump (t = 0)
  new       contacts formed later (they started sintering late)
  tensile   f_ep < f_a: pulled apart by the network, they sinter slower
  pressed   f_ep >= f_a
  cohesive  on the cohesive line f_ep = -kc delta: stretched, delta_p held down
  full      delta_p at the fully sintered limit phi r_p
  wall      sphere-wall contacts (as mirror pairs: delta_p = 2 delta_p,wall, r_p = r)

usage: analyze_contacts.py NAME [--tau-s 666] [--fa 2.19e-7] [--kc 50] [--phi 0.2] [--dt 2e-4]
"""
import argparse
import sys

import numpy as np


def snapshots(path):
    """yield (step, column names, rows) of a LAMMPS text dump (atoms or local)."""
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            step = int(f.readline())
            f.readline()
            n = int(f.readline())
            for _ in range(4):
                f.readline()
            cols = f.readline().split()[2:]
            rows = np.array([[float(v) for v in f.readline().split()] for _ in range(n)])
            yield step, cols, rows.reshape(n, len(cols))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("name", help="run name: reads NAME.dump and NAME.contacts")
    ap.add_argument("--tau-s", type=float, default=666.0)
    ap.add_argument("--fa", type=float, default=2.19e-7)
    ap.add_argument("--kc", type=float, default=50.0)
    ap.add_argument("--phi", type=float, default=0.2)
    ap.add_argument("--dt", type=float, default=2e-4)
    a = ap.parse_args(argv)

    atoms = {s: (c, r) for s, c, r in snapshots(a.name + ".dump")}
    first = None
    print(f"{'t (s)':>6} {'group':>9} {'count':>6} {'dp/rp / (t/tau_s)':>18} {'f_ep/f_a':>9}")
    for step, cols, rows in snapshots(a.name + ".contacts"):
        t = step * a.dt
        c = {name: rows[:, k] for k, name in enumerate(cols)}
        i1, i2 = c["c_pid[1]"].astype(int), c["c_pid[2]"].astype(int)
        acols, arows = atoms[step]
        ai = {name: arows[:, k] for k, name in enumerate(acols)}
        radius = dict(zip(ai["id"].astype(int), ai["radius"]))
        r1 = np.array([radius[i] for i in i1])
        r2 = np.array([radius[i] for i in i2])
        rp = 2 * r1 * r2 / (r1 + r2)
        fep = c["c_pl[2]"] + a.fa    # pair/local "force" is the normal force (N)
        dp = c["c_pl[3]"] / rp
        delta = r1 + r2 - c["c_pl[1]"]
        cohesive = fep - a.fa <= -a.kc * delta * (1 - 1e-6) - a.fa
        full = dp >= a.phi * (1 - 1e-9)
        keys = set(zip(np.minimum(i1, i2), np.maximum(i1, i2)))
        if first is None:
            first = keys
        orig = np.array([(min(x, y), max(x, y)) in first for x, y in zip(i1, i2)])
        wall = ai["f_base[1]"] > 0
        dp_wall = 2 * ai["f_base[9]"][wall] / ai["radius"][wall]
        free = t / a.tau_s
        groups = [("all", np.ones_like(orig), dp, fep), ("original", orig, dp, fep),
                  ("new", ~orig, dp, fep), ("tensile", fep < a.fa, dp, fep),
                  ("pressed", fep >= a.fa, dp, fep), ("cohesive", cohesive, dp, fep),
                  ("full", full, dp, fep)]
        for label, sel, d, f in groups:
            if sel.sum() == 0 or t == 0:
                continue
            print(f"{t:6.1f} {label:>9} {sel.sum():6d} {d[sel].mean() / free:18.3f} "
                  f"{f[sel].mean() / a.fa:9.4f}")
        if t > 0 and wall.sum():
            print(f"{t:6.1f} {'wall':>9} {wall.sum():6d} {dp_wall.mean() / free:18.3f} {'':>9}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
