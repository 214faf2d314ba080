#!/usr/bin/env python3
"""Post-processing of examples/indentation (in.indent): depth, cut picture, E_red.

Depth is measured from the layer's top surface under the tip:

    h = z_s - z_apex

z_s is the apex height at which the tip, coming down along its axis, first
touches the layer before indentation (the surface as the tip sees it, what an
instrument's contact detection finds): for a sphere of radius R above spheres
(x_i, y_i, z_i, r_i) at lateral distance rho_i < R + r_i from the axis,

    z_s = max_i [ z_i + sqrt((R + r_i)^2 - rho_i^2) - R ].

The layer's top is a layer of spheres, so this is higher than its mean top
surface. That is reported as well: the mean height seen by vertical rays (a
profilometer) on a square grid of spacing --spacing in a disc of radius --disc
around the axis; each ray stops on the highest sphere it meets, at
z + sqrt(r^2 - d^2), or on the base (z = 0). Periodic images in x and y count.

subcommands
  depth   RAW START.dump OUT     apex/force file of in.indent -> "depth force" file
  cut     DEEPEST.dump RAW OUT.png [--surface z_s] [--start START.dump]
                                                 vertical cut through the tip axis
  summary --radius R --out PREFIX TS=FILE ...       E_red table (CSV, text) and PNGs
          [--compare LABEL=CSV ...]                  with other parameter sets' E_red ratios
"""
import argparse
import csv
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reduced_modulus  # noqa: E402


def read_dump(path):
    """(box [[lo, hi] x3], dict column -> array) of a single-frame LAMMPS text dump."""
    with open(path) as f:
        lines = f.read().splitlines()
    i = lines.index("ITEM: NUMBER OF ATOMS")
    n = int(lines[i + 1])
    j = next(k for k, s in enumerate(lines) if s.startswith("ITEM: BOX BOUNDS"))
    box = [[float(v) for v in lines[j + 1 + d].split()[:2]] for d in range(3)]
    k = next(k for k, s in enumerate(lines) if s.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    data = np.array([[float(v) for v in s.split()] for s in lines[k + 1:k + 1 + n]])
    return box, {c: data[:, m] for m, c in enumerate(cols)}


def read_tip(raw):
    """x0, y0, R and (if given) z_s from the header of in.indent's apex/force file."""
    with open(raw) as f:
        for s in f:
            if s.startswith("# tip axis"):
                w = s.replace(",", " ").split()
                val = {k: float(w[w.index(k) + 1]) for k in ("x0", "y0", "radius", "z_s") if k in w}
                return val["x0"], val["y0"], val["radius"], val.get("z_s")
    raise ValueError(f"{raw}: no '# tip axis' header line")


def periodic_images(box, atoms, x0, y0, reach):
    """x, y, z, r, atom index of the spheres (with x/y periodic images) within reach of the axis."""
    lx, ly = box[0][1] - box[0][0], box[1][1] - box[1][0]
    out = []
    for sx in (-1, 0, 1):
        for sy in (-1, 0, 1):
            x = atoms["x"] + sx * lx
            y = atoms["y"] + sy * ly
            near = np.hypot(x - x0, y - y0) <= reach + atoms["radius"]
            idx = np.nonzero(near)[0]
            out.append(np.stack([x[near], y[near], atoms["z"][near], atoms["radius"][near], idx], 1))
    return np.concatenate(out)


def surface_height(box, atoms, x0, y0, disc=10e-6, spacing=0.1e-6):
    """Mean height z_s of the top surface seen by vertical rays in the disc (see module doc)."""
    n = int(math.ceil(disc / spacing))
    g = np.arange(-n, n + 1) * spacing
    gx, gy = np.meshgrid(g, g)
    inside = gx ** 2 + gy ** 2 <= disc ** 2
    rx, ry = gx[inside] + x0, gy[inside] + y0
    top = np.zeros(rx.size)
    for x, y, z, r, _ in periodic_images(box, atoms, x0, y0, disc):
        d2 = (rx - x) ** 2 + (ry - y) ** 2
        hit = d2 < r * r
        top[hit] = np.maximum(top[hit], z + np.sqrt(r * r - d2[hit]))
    return float(top.mean())


def tip_contact_height(box, atoms, x0, y0, radius):
    """Apex height z_s at which a sphere of this radius coming down the axis first touches."""
    s = periodic_images(box, atoms, x0, y0, radius)
    rho2 = (s[:, 0] - x0) ** 2 + (s[:, 1] - y0) ** 2
    reach = (radius + s[:, 3]) ** 2
    ok = rho2 < reach
    return float(np.max(s[ok, 2] + np.sqrt(reach[ok] - rho2[ok]) - radius))


def cmd_depth(a):
    box, atoms = read_dump(a.start)
    x0, y0, radius, zs_lammps = read_tip(a.raw)
    zs = tip_contact_height(box, atoms, x0, y0, radius)
    if zs_lammps is not None and abs(zs - zs_lammps) > 1e-9 * zs:
        raise SystemExit(f"ERROR: top surface from {a.start} ({zs:.9e} m) differs from in.indent's "
                         f"({zs_lammps:.9e} m)")
    zmean = surface_height(box, atoms, x0, y0, a.disc, a.spacing)
    raw = np.loadtxt(a.raw, comments="#", ndmin=2)
    depth = zs - raw[:, 0]
    with open(a.out, "w") as f:
        f.write(f"# force-depth of {os.path.basename(a.raw)}: tip radius {radius:.6g} m\n")
        f.write(f"# depth = z_s - apex height; z_s = {zs:.9e} m: apex height at which the tip first touches\n")
        f.write(f"# the layer before indentation; mean top surface (vertical rays in a disc of {a.disc:g} m) {zmean:.9e} m\n")
        f.write("# depth_m force_N\n")
        for h, p in zip(depth, raw[:, 1]):
            f.write(f"{h:.9e} {p:.9e}\n")
    print(f"z_s = {zs:.6e} m (mean top surface {zmean:.6e} m); first contact at depth {first_contact_depth(depth, raw[:, 1]):.4e} m; "
          f"P_max = {raw[:, 1].max():.4e} N at depth {depth[np.argmax(raw[:, 1])]:.4e} m -> {a.out}")
    return 0


def residual_depth(h, p, fraction=0.01):
    """depth at which the unloading force (after the deepest point) first falls
    below fraction * P_max; the last depth if it never does"""
    imax = int(np.nonzero(h >= h.max())[0][-1])
    low = np.nonzero(p[imax:] < fraction * p.max())[0]
    return float(h[imax + low[0]]) if low.size else float(h[-1])


def first_contact_depth(h, p):
    k = np.nonzero(p > 0.0)[0]
    return float(h[k[0]]) if k.size else float("nan")


def cmd_cut(a):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle

    box, atoms = read_dump(a.dump)
    x0, y0, radius, _ = read_tip(a.raw)
    raw = np.loadtxt(a.raw, comments="#", ndmin=2)
    apex = raw[:, 0].min()   # NAME_deepest.dump is written at the deepest point
    lx = box[0][1] - box[0][0]
    # spheres cut by the plane y = y0 (and their images), shown as their cross-sections
    sph = periodic_images(box, atoms, x0, y0, 0.75 * lx)
    dy = sph[:, 1] - y0
    cutm = (np.abs(dy) < sph[:, 3]) & (np.abs(sph[:, 0] - x0) <= 0.5 * lx)
    s = sph[cutm]
    rc = np.sqrt(s[:, 3] ** 2 - (s[:, 1] - y0) ** 2)
    idx = s[:, 4].astype(int)
    if a.start:
        # colour: how far each particle has been pushed down since the start
        _, start = read_dump(a.start)
        z0 = dict(zip(start["id"].astype(int), start["z"]))
        value = np.array([z0[i] for i in atoms["id"].astype(int)])[idx] - atoms["z"][idx]
        value *= 1e6
        clim, clabel = (0.0, max(value.max(), 1e-3)), "pushed down since the start (µm)"
    else:
        value, clim, clabel = atoms["c_coord"][idx], (0, 10), "contacts per particle"
    fig, ax = plt.subplots(figsize=(10, 4.2))
    pc = PatchCollection([Circle((x * 1e6, z * 1e6), r * 1e6) for x, z, r in zip(s[:, 0], s[:, 2], rc)],
                         cmap="viridis", edgecolor="k", linewidth=0.3)
    pc.set_array(value)
    pc.set_clim(*clim)
    ax.add_collection(pc)
    fig.colorbar(pc, ax=ax, label=clabel, fraction=0.03, pad=0.01)
    tip = Circle((x0 * 1e6, (apex + radius) * 1e6), radius * 1e6, facecolor="#c0392b", alpha=0.35,
                 edgecolor="#c0392b", linewidth=1.5)
    ax.add_patch(tip)
    if a.surface is not None:
        ax.axhline(a.surface * 1e6, color="0.3", linestyle="--", linewidth=1)
        ax.text(box[0][0] * 1e6 + 0.5, a.surface * 1e6 + 0.3, "top surface $z_s$", color="0.3", fontsize=9)
    ax.axhline(0.0, color="k", linewidth=2)
    ax.set_xlim((x0 - 0.5 * lx) * 1e6, (x0 + 0.5 * lx) * 1e6)
    ztop = s[:, 2].max() + s[:, 3].max()
    ax.set_ylim(-1.0, ztop * 1e6 + 6.0)
    ax.set_aspect("equal")
    ax.set_xlabel("x (µm)")
    ax.set_ylabel("z (µm)")
    ax.set_title(a.title or f"cut y = {y0 * 1e6:.1f} µm at the deepest point")
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    print(f"{len(s)} particle sections -> {a.out}")
    return 0


def cmd_summary(a):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = []
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for item in a.curves:
        ts, path = item.split("=", 1)
        d = np.loadtxt(path, comments="#", ndmin=2)
        try:
            r = reduced_modulus.reduced_modulus(d[:, 0], d[:, 1], a.radius, a.fit_fraction)
            if r["P_max"] < 0.5 * d[:, 1].max():
                raise ValueError(f"the force at the deepest point, {r['P_max']:.3g} N, is below half "
                                 f"the largest, {d[:, 1].max():.3g} N")
        except ValueError as e:
            # the layer gave way: the tip was still going down when the force fell
            print(f"t_s = {ts} s: no E_red ({e}): the layer gave way")
            nan = float("nan")
            r = dict(P_max=float(d[:, 1].max()), h_max=float(d[:, 0].max()), alpha=nan, h_f=nan, m=nan,
                     S=nan, h_c=nan, A=nan, E_red=nan, hf_at_edge=False)
        r["h_r"] = residual_depth(d[:, 0], d[:, 1])
        r["recovered"] = 1.0 - r["h_r"] / r["h_max"]
        rows.append((float(ts), r))
        ax.plot(d[:, 0] * 1e6, d[:, 1] * 1e6, label=f"$t_s$ = {float(ts):g} s")
    rows.sort(key=lambda t: t[0])
    ax.set_xlabel("depth below the top surface (µm)")
    ax.set_ylabel("force on the tip (µN)")
    ax.set_xlim(left=min(0.0, ax.get_xlim()[0]))
    ax.set_ylim(bottom=0.0)
    ax.legend()
    ax.set_title(f"indentation, sphere R = {a.radius * 1e6:g} µm")
    fig.tight_layout()
    fig.savefig(a.out + "_force_depth.png", dpi=130)

    ref = [r for ts, r in rows if a.ref is not None and ts == a.ref]
    ts0, e0 = (a.ref, ref[0]["E_red"]) if ref else (rows[0][0], rows[0][1]["E_red"])
    head = ("t_s_s,P_max_N,h_max_m,h_f_m,m,S_N_per_m,h_c_m,A_m2,E_red_Pa,E_red_over_ref,"
            "h_r_m,recovered")
    with open(a.out + ".csv", "w") as f:
        f.write(f"# E_red_over_ref: E_red / E_red(t_s = {ts0:g} s); h_r: depth where the unloading "
                f"force falls below 1 % of P_max; recovered = 1 - h_r / h_max\n")
        f.write(head + "\n")
        for ts, r in rows:
            f.write(f"{ts:g},{r['P_max']:.6e},{r['h_max']:.6e},{r['h_f']:.6e},{r['m']:.4f},{r['S']:.6e},"
                    f"{r['h_c']:.6e},{r['A']:.6e},{r['E_red']:.6e},{r['E_red'] / e0:.4f},"
                    f"{r['h_r']:.6e},{r['recovered']:.4f}\n")
    print(f"{'t_s (s)':>8} {'P_max (uN)':>10} {'h_max (um)':>10} {'h_f (um)':>9} {'m':>6} "
          f"{'S (N/m)':>9} {'h_c (um)':>9} {'E_red (MPa)':>11} {'ratio':>6} {'recovered':>9}")
    for ts, r in rows:
        print(f"{ts:8g} {r['P_max'] * 1e6:10.2f} {r['h_max'] * 1e6:10.3f} {r['h_f'] * 1e6:9.3f} "
              f"{r['m']:5.1f}{'*' if r['hf_at_edge'] else ' '} "
              f"{r['S']:9.1f} {r['h_c'] * 1e6:9.3f} {r['E_red'] * 1e-6:11.3f} {r['E_red'] / e0:6.2f} "
              f"{r['recovered']:9.3f}")

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.5))
    t = np.array([ts for ts, _ in rows])
    e = np.array([r["E_red"] for _, r in rows])
    ax.plot(t, e / e0, "o-", label=a.label)
    bx.plot(t, [r["recovered"] for _, r in rows], "o-", label=a.label)
    for item in a.compare or []:
        label, path = item.split("=", 1)
        with open(path) as f:
            cr = list(csv.DictReader(line for line in f if not line.startswith("#")))
        rr = sorted((float(r["t_s_s"]), float(r["E_red_Pa"])) for r in cr)
        rr = [(x, y) for x, y in rr if math.isfinite(y)]
        y0 = dict(rr).get(ts0, rr[0][1])    # the same reference t_s, if the series has it
        line, = ax.plot([x for x, _ in rr], [y / y0 for _, y in rr], "s--", label=label)
        if cr and "recovered" in cr[0]:
            rc = sorted((float(r["t_s_s"]), float(r["recovered"])) for r in cr)
            bx.plot([x for x, _ in rc], [y for _, y in rc], "s--", color=line.get_color(), label=label)
    ax.axhline(6.0, color="0.5", linestyle="--", label="experiment: up to x6 from 20 s to 180 s")
    ax.set_xlabel("sintering time $t_s$ (s)")
    ax.set_ylabel(f"$E_{{red}}$ / $E_{{red}}$({ts0:g} s)")
    ax.set_ylim(bottom=0.0)
    ax.legend(fontsize=8)
    ax.set_title(f"$E_{{red}}$({ts0:g} s) = {e0 * 1e-6:.3g} MPa")
    bx.set_xlabel("sintering time $t_s$ (s)")
    bx.set_ylabel("recovered fraction of the depth, $1 - h_r / h_{max}$")
    bx.axhline(0.8, color="0.5", linestyle=":", label="60 s film \"nearly fully elastic\": 0.8 and above")
    bx.set_ylim(0.0, 1.0)
    bx.legend(fontsize=8)
    bx.set_title("elastic recovery on unloading")
    fig.tight_layout()
    fig.savefig(a.out + "_ered.png", dpi=130)
    if any(r["hf_at_edge"] for _, r in rows):
        print("* h_f at the end of its search range: the fitted unloading is steeper than a power law")
    print(f"E_red({rows[-1][0]:g} s) / E_red({ts0:g} s) = {e[-1] / e0:.3f}")
    print(f"-> {a.out}.csv, {a.out}_force_depth.png, {a.out}_ered.png")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("depth", help="apex/force file -> depth/force file")
    p.add_argument("raw")
    p.add_argument("start", help="dump of the layer before indentation (NAME_start.dump)")
    p.add_argument("out")
    p.add_argument("--disc", type=float, default=10e-6, help="radius of the surface disc (m)")
    p.add_argument("--spacing", type=float, default=0.1e-6, help="ray grid spacing (m)")
    p.set_defaults(func=cmd_depth)
    p = sub.add_parser("cut", help="PNG of a vertical cut through the tip axis")
    p.add_argument("dump")
    p.add_argument("raw")
    p.add_argument("out")
    p.add_argument("--surface", type=float, default=None, help="z_s to draw (m)")
    p.add_argument("--start", default=None,
                   help="dump before indentation: colour by downward displacement (else by contacts)")
    p.add_argument("--title", default=None)
    p.set_defaults(func=cmd_cut)
    p = sub.add_parser("summary", help="E_red per sintering time, table and plots")
    p.add_argument("--radius", type=float, required=True)
    p.add_argument("--out", required=True, help="prefix of the CSV and PNG files")
    p.add_argument("--fit-fraction", type=float, default=0.5)
    p.add_argument("--ref", type=float, default=None,
                   help="t_s (s) whose E_red the ratios refer to (default: the first)")
    p.add_argument("--label", default="simulation (Oliver-Pharr)", help="legend of this series")
    p.add_argument("--compare", action="append", metavar="LABEL=CSV",
                   help="add the E_red ratios of another summary CSV to the plot (repeatable)")
    p.add_argument("curves", nargs="+", help="TS=FILE: sintering time (s) and force-depth file")
    p.set_defaults(func=cmd_summary)
    a = ap.parse_args(argv)
    return a.func(a)


if __name__ == "__main__":
    sys.exit(main())
