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

usage: analyze_contacts.py NAME [--tau-s 666] [--fa 2.19e-7] [--kc 50] [--phi 0.2] [--dt DT]

With --controls, a table of several runs on the same packing (the layer's
controls, examples/layer/README.md): for each run and each of --times, from
NAME.csv and the dumps,
  x/r_p / Frenkel, delta_p/r_p / (t/tau_s), mean f_ep/f_a, share of contacts in
  tension (f_ep < f_a: the net normal force pulls), the layer's in-plane and
  normal stress (tension > 0, pair virial over the layer's volume), the base
  wall's in-plane traction (sum of |tangential force| over the wall contacts,
  per wall contact, in f_a), the change in box width and in layer thickness
  since t = 0, the contacts gained and lost since t = 0, and the particles' mean
  non-affine displacement since t = 0 (the displacement less the layer's affine
  shrinkage, in mean radii: how far they rearranged). All but the
  stresses and wall forces (the CSV's, interpolated to t) come from the dumps
  of time t, so the times are dump times (in.sinter's dump_every).

usage: analyze_contacts.py --controls NAME... [--times 20,60,120,180] [--csv-out FILE]
"""
import argparse
import os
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


def dump_headers(path, dt):
    """{step: (simulated time, ((xlo, xhi), (ylo, yhi)))} of a LAMMPS text dump: the time
    its ITEM: TIME (dump_modify time yes, as examples/layer/in.sinter writes), else
    step * dt"""
    headers, t = {}, None
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: TIMESTEP"):
                step = int(f.readline())
                if t is None and dt is None:
                    sys.exit(f"analyze_contacts.py: {path} has no ITEM: TIME: give the run's --dt")
                time_of_step, t = (t if t is not None else step * dt), None
            elif line.startswith("ITEM: TIME"):
                t = float(f.readline())
            elif line.startswith("ITEM: BOX BOUNDS"):
                headers[step] = (time_of_step, tuple(tuple(float(v) for v in f.readline().split()[:2])
                                                     for _ in range(2)))
    return headers


def dump_times(path, dt):
    """{step: simulated time} of a LAMMPS text dump (dump_headers())"""
    return {step: t for step, (t, _) in dump_headers(path, dt).items()}


def pair_radii(ids, radii, i1, i2):
    """radii of the two atoms of each contact, from a dump's id and radius columns"""
    radius = dict(zip(ids.astype(int), radii))
    return np.array([radius[i] for i in i1]), np.array([radius[i] for i in i2])


def box_widths(headers):
    """{step: box width in x} of a dump's headers (dump_headers())"""
    return {step: b[0][1] - b[0][0] for step, (_, b) in headers.items()}


def nonaffine_displacements(name, dt):
    """{t: mean non-affine displacement / mean radius} of the particles since the first
    dump: the displacement less the affine one of the layer, whose box scales its
    in-plane coordinates (x - xlo) L / L0 and whose thickness 2 <z> scales the height
    above the base wall (z h / h0); in-plane by minimum image"""
    headers = dump_headers(name + ".dump", dt)
    first, out = None, {}
    for step, cols, rows in snapshots(name + ".dump"):
        order = np.argsort(rows[:, cols.index("id")])
        r = rows[order][:, [cols.index(c) for c in ("x", "y", "z")]]
        t, bounds = headers[step]
        lo = np.array([bounds[0][0], bounds[1][0]])
        width = np.array([bounds[0][1], bounds[1][1]]) - lo
        thick = 2 * r[:, 2].mean()
        radius = rows[:, cols.index("radius")].mean()
        if first is None:
            first = (r, lo, width, thick)
        r0, lo0, width0, thick0 = first
        affine = np.column_stack([lo + (r0[:, :2] - lo0) * width / width0,
                                  r0[:, 2] * thick / thick0])
        d = r - affine
        d[:, :2] -= width * np.round(d[:, :2] / width)
        out[round(t, 6)] = float(np.linalg.norm(d, axis=1).mean() / radius)
    return out


def contact_states(name, dt, fa):
    """{t: (contact keys, f_ep / f_a, x / r_p, delta_p / r_p of each pair contact,
    layer thickness 2 <z>, box width)} of every dumped time"""
    atoms = {s: (c, r) for s, c, r in snapshots(name + ".dump")}
    headers = dump_headers(name + ".dump", dt)
    widths = box_widths(headers)
    states = {}
    for step, cols, rows in snapshots(name + ".contacts"):
        c = {col: rows[:, k] for k, col in enumerate(cols)}
        i1, i2 = c["c_pid[1]"].astype(int), c["c_pid[2]"].astype(int)
        acols, arows = atoms[step]
        r1, r2 = pair_radii(arows[:, acols.index("id")], arows[:, acols.index("radius")], i1, i2)
        thickness = 2 * arows[:, acols.index("z")].mean()
        rp = 2 * r1 * r2 / (r1 + r2)
        keys = list(zip(np.minimum(i1, i2).tolist(), np.maximum(i1, i2).tolist()))
        states[round(headers[step][0], 6)] = (keys, (c["c_pl[2]"] + fa) / fa, c["c_pl[4]"] / rp,
                                       c["c_pl[3]"] / rp, thickness, widths[step])
    return states


def controls_table(names, times, tau_s, fa, dt, phi=0.2, csv_out=None):
    """the controls' table (see the module's doc); returns its rows"""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import frenkel
    head = ["run", "t_s", "x_over_frenkel", "x_orig_over_frenkel", "dp_over_free",
            "fep_over_fa", "tension_share", "full_share", "stress_inplane_pa",
            "stress_normal_pa", "wall_ft_per_contact_fa", "box_width_change",
            "thickness_change", "contacts_gained", "contacts_lost", "nonaffine_over_r"]
    rows = []
    for name in names:
        d = np.atleast_1d(np.genfromtxt(name + ".csv", delimiter=",", names=True))
        states = contact_states(name, dt, fa)
        nonaffine = nonaffine_displacements(name, dt)
        keys0 = set(states[0.0][0])
        state0 = states[0.0]
        for t in times:
            if t not in states or t > d["t_s"][-1]:
                continue
            # contacts, necks, overlaps, thickness and width from the dumps of time t;
            # stresses and wall forces from the CSV, interpolated to t
            def csv(col):
                return float(np.interp(t, d["t_s"], d[col]))
            keys, fep, x_rp, dp_rp, thick, width = states[t]
            orig = np.array([key in keys0 for key in keys])
            fr = float(frenkel.frenkel(t, tau_s))
            rows.append([os.path.basename(name), t, x_rp.mean() / fr, x_rp[orig].mean() / fr,
                         dp_rp.mean() / (t / tau_s), fep.mean(), (fep < 1.0).mean(),
                         (dp_rp >= phi * (1 - 1e-9)).mean(), csv("stress_inplane_pa"),
                         csv("stress_normal_pa"),
                         csv("wall_ft_n") / max(csv("wall_contacts"), 1) / fa,
                         width / state0[5] - 1, thick / state0[4] - 1,
                         len(set(keys) - keys0), len(keys0 - set(keys)), nonaffine[t]])
    print("free pair of the same law (elastic overlap f_a/k, cap phi) / Frenkel: " +
          ", ".join(f"{t:g} s {float(frenkel.free_pair_neck(t, tau_s, phi=phi) / frenkel.frenkel(t, tau_s)):.3f}"
                    for t in times))
    print("| run | t (s) | x/r_p ÷ Frenkel | original contacts ÷ Frenkel | δ_p/r_p ÷ (t/τ_s) "
          "| mean f_ep/f_a | in tension | fully sintered | σ in-plane (Pa) | σ normal (Pa) "
          "| wall Σ\\|F_t\\| per contact (f_a) | Δ width | Δ thickness | gained | lost "
          "| non-affine (r) |")
    print("|---" * len(head) + "|")
    for r in rows:
        print(f"| {r[0]} | {r[1]:g} | {r[2]:.3f} | {r[3]:.3f} | {r[4]:.3f} | {r[5]:.3f} "
              f"| {100 * r[6]:.0f} % | {100 * r[7]:.0f} % | {r[8]:.3g} | {r[9]:.3g} | {r[10]:.3f} "
              f"| {100 * r[11]:+.2f} % | {100 * r[12]:+.2f} % | {r[13]} | {r[14]} | {r[15]:.3f} |")
    if csv_out:
        with open(csv_out, "w") as f:
            f.write(",".join(head) + "\n")
            for r in rows:
                f.write(",".join([r[0]] + [f"{v:.6g}" for v in r[1:]]) + "\n")
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("name", nargs="+", help="run name: reads NAME.dump and NAME.contacts")
    ap.add_argument("--controls", action="store_true", help="the controls' table of the runs")
    ap.add_argument("--times", default="20,60,120,180")
    ap.add_argument("--csv-out")
    ap.add_argument("--tau-s", type=float, default=666.0)
    ap.add_argument("--fa", type=float, default=2.19e-7)
    ap.add_argument("--kc", type=float, default=50.0)
    ap.add_argument("--phi", type=float, default=0.2)
    ap.add_argument("--dt", type=float, help="the run's time step, for dumps without ITEM: TIME")
    a = ap.parse_args(argv)
    if a.controls:
        controls_table(a.name, [float(t) for t in a.times.split(",")], a.tau_s, a.fa, a.dt,
                       a.phi, a.csv_out)
        return 0
    if len(a.name) != 1:
        ap.error("one run name (or --controls)")
    a.name = a.name[0]

    atoms = {s: (c, r) for s, c, r in snapshots(a.name + ".dump")}
    times = dump_times(a.name + ".dump", a.dt)
    first = None
    print(f"{'t (s)':>6} {'group':>9} {'count':>6} {'dp/rp / (t/tau_s)':>18} {'f_ep/f_a':>9}")
    for step, cols, rows in snapshots(a.name + ".contacts"):
        t = times[step]
        c = {name: rows[:, k] for k, name in enumerate(cols)}
        i1, i2 = c["c_pid[1]"].astype(int), c["c_pid[2]"].astype(int)
        acols, arows = atoms[step]
        ai = {name: arows[:, k] for k, name in enumerate(acols)}
        r1, r2 = pair_radii(ai["id"], ai["radius"], i1, i2)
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
