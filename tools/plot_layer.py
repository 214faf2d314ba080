#!/usr/bin/env python3
"""Figure 5 of the paper for the layer example: mean x/r_p against time for
one or more layer runs (CSV of examples/layer/in.sinter), with Frenkel and
modified Frenkel for tau_s = 666 s, and the layer thickness against time.
Prints the ratio simulation / Frenkel at the report times.

Curves given with --reference (reference results shipped with the example) are
drawn thin and dashed, labelled "(reference)". A run whose particles grew (column
radius_over_a0 > 1: fix sinter/grow) is drawn as x / r_p0 = x/r_p a/a0, the neck
over the radius before growth, as the modified Frenkel curve is x / a0.

usage: plot_layer.py [--out layer.png] [--tau-s 666] [--times 20,60,120,180]
                     CSV... [--reference CSV]...
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import frenkel  # noqa: E402


# the runs of examples/layer/run.sh by name: the laws of Figure 5
LABELS = {"layer_n1": "n = 1 (tau_s = 666 s)", "layer_n3": "n = 3 (tau_s = 110 h)",
          "layer_combined": "combined: n = 1 and n_a = 3 at once",
          "layer_combined_growth": "combined, radii growing"}


def read_csv(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return np.atleast_1d(data)


def at(t, y, ti):
    """y at time ti by linear interpolation, None outside the run."""
    if ti < t[0] or ti > t[-1]:
        return None
    return float(np.interp(ti, t, y))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--out", default="layer.png")
    ap.add_argument("--tau-s", type=float, default=666.0, help="tau_s of the Frenkel curves")
    ap.add_argument("--times", default="20,60,120,180")
    ap.add_argument("--reference", action="append", default=[],
                    help="a reference CSV, drawn dashed (may be repeated)")
    a = ap.parse_args(argv)
    times = [float(s) for s in a.times.split(",")]

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    t_max = 0.0
    print(f"ratio of mean x/r_p to Frenkel sqrt(t/{a.tau_s:g} s):")
    print("run".ljust(40) + "".join(f"{t:>9g} s" for t in times))
    runs = [(p, False) for p in a.csv] + [(p, True) for p in a.reference if os.path.exists(p)]
    for path, ref in runs:
        d = read_csv(path)
        t = d["t_s"]
        name = os.path.splitext(os.path.basename(path))[0]
        label = LABELS.get(name, name) + (" (reference)" if ref else "")
        t_max = max(t_max, t[-1])
        style = dict(ls="--", lw=1) if ref else dict(marker="o", ms=3)
        x = d["x_over_rp"]
        names = d.dtype.names
        if "radius_over_a0" in names and np.any(d["radius_over_a0"] > 1.0):
            x = x * d["radius_over_a0"]
            label += " (x/r_p0)"
        ax1.plot(t, x, label=label, **style)
        ax2.plot(t, d["thickness_m"] * 1e6, label=label, **style)
        ratios = []
        for ti in times:
            v = at(t, x, ti)
            ratios.append(f"{v / float(frenkel.frenkel(ti, a.tau_s)):>11.3f}" if v else " " * 11)
        print(label.ljust(40) + "".join(ratios))
    tt = np.linspace(0.0, t_max, 200)
    ax1.plot(tt, frenkel.frenkel(tt, a.tau_s), "k--", label=f"Frenkel, tau_s = {a.tau_s:g} s")
    ax1.plot(tt, frenkel.modified_frenkel(tt, a.tau_s)[0], "k:",
             label="modified Frenkel (Pokluda et al.)")
    ax1.set_xlabel("sintering time t (s)")
    ax1.set_ylabel("mean neck radius x / r_p")
    ax1.legend(fontsize=8)
    ax2.set_xlabel("sintering time t (s)")
    ax2.set_ylabel("layer thickness 2<z> (um)")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"plot written to {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
