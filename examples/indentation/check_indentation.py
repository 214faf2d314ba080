#!/usr/bin/env python3
"""Checks of a (shortened) indentation run, for ctest example_indentation.

usage: check_indentation.py OUTDIR TS_SHORT TS_LONG [TS_UNSINTERED]
       check_indentation.py --sites OUTDIR NSITES TS_REF    (run.sh --sites: main_sites below)
       check_indentation.py --cooled COOLED PLAIN TS STRAIN  (run.sh --cool-strain --heal: main_cooled)

For each sintering time, OUTDIR/tsT.txt (apex height, force, force from the
atoms' force balance, target force) and OUTDIR/tsT_fd.txt (depth, force):
1. compute indenter/force equals the force balance of the atoms (the net z force
   on them less the base wall's), to round-off;
depth control (the header of tsT.txt says "control depth"):
2. the force is exactly zero before the tip reaches the top surface z_s (depth
   < 0) and becomes positive within one output interval of depth 0;
3. the force rises while loading: the mean force in each third of the loading
   depth is larger than in the third before (thirds, because the curve of a
   granular layer is serrated by rearrangements on the scale of 0.1-0.2 um);
load control:
2. the force follows its target: over the second half of the loading of the
   longer-sintered layer it rises at the target's rate (within 10 %; a less
   sintered layer can give way faster than the tip's top speed), and over the
   hold of both its median deviation is below 2 %;
3. the unloading ends at zero force, and the depth there is the residual depth;
and 4. E_red (Oliver-Pharr, OUTDIR/indentation.csv) is larger after TS_LONG s
of sintering than after TS_SHORT s; with TS_UNSINTERED, the unsintered layer
keeps more of its depth than the sintered ones.
"""
import csv
import os
import re
import sys

import numpy as np


class Checks:
    """check(ok, text) prints and records each check; result() is the exit status"""

    def __init__(self):
        self.failures = []

    def __call__(self, ok, text):
        print(("ok   " if ok else "FAIL ") + text)
        if not ok:
            self.failures.append(text)

    def result(self):
        if self.failures:
            print(f"{len(self.failures)} check(s) failed")
            return 1
        print("all checks passed")
        return 0


def main(out, ts_short, ts_long, ts_zero=None):
    check = Checks()

    for ts in (ts_short, ts_long) + ((ts_zero,) if ts_zero is not None else ()):
        path = os.path.join(out, f"ts{ts}.txt")
        with open(path) as f:
            load_control = "control load" in f.readline()
        raw = np.loadtxt(path, comments="#", ndmin=2)
        fd = np.loadtxt(os.path.join(out, f"ts{ts}_fd.txt"), comments="#", ndmin=2)
        h, p = fd[:, 0], fd[:, 1]
        pmax = p.max()
        dev = np.max(np.abs(raw[:, 1] - raw[:, 2])) / pmax
        check(dev < 1e-9, f"t_s = {ts} s: [ measured ] |indenter/force - force balance| / P_max = {dev:.2e} (< 1e-9)")
        if load_control:
            # the servo follows a ramp with a constant lag (about rate servo_tau): over the
            # second half of the loading the force rises at the target's rate (slope of
            # force against target 1 within 10 %); over the hold (target constant) the
            # median |force - target| is below 2 % (rearrangements make the force drop at
            # once, faster than the servo follows)
            target = raw[:, 3]
            itop = int(np.argmax(np.diff(target) <= 0.0))
            sel = np.nonzero(target[: itop + 1] >= 0.5 * target[itop])[0]
            slope = np.polyfit(target[sel], raw[sel, 1], 1)[0]
            flat = np.nonzero((np.diff(target) == 0.0) & (target[1:] > 0.0))[0] + 1
            err_hold = np.median(np.abs(raw[flat, 1] - target[flat])) / target[flat].max()
            if ts == ts_long:
                check(abs(slope - 1.0) < 0.1,
                      f"t_s = {ts} s: [ measured ] loading rate / target rate {slope:.3f} (1 +- 0.1)")
            if ts != ts_zero:
                check(err_hold < 0.02, f"t_s = {ts} s: [ measured ] median |force - target| over the "
                      f"hold {err_hold:.4f} of it (< 0.02)")
            check(p[-1] <= 0.01 * pmax and target[-1] <= 1e-12,
                  f"t_s = {ts} s: [ measured ] unloading ends at force {p[-1] / pmax:.2e} P_max, target 0")
            continue
        step = np.max(np.abs(np.diff(h[: np.argmax(h)])))
        before = p[h < 0.0]
        first = h[np.nonzero(p > 0.0)[0][0]]
        check(before.size > 10 and np.all(before == 0.0),
              f"t_s = {ts} s: force exactly 0 at all {before.size} samples above the top surface")
        check(-1e-12 <= first <= 1.01 * step,
              f"t_s = {ts} s: [ measured ] first force at depth {first:.3e} m, within one output interval "
              f"({step:.3e} m) of z_s")
        iturn = int(np.argmax(p >= pmax))  # loading ends where the force first reaches its maximum
        hl, pl = h[: iturn + 1], p[: iturn + 1]
        edges = np.linspace(0.0, hl.max(), 4)
        means = [pl[(hl >= a) & (hl < b)].mean() for a, b in zip(edges[:-1], edges[1:])]
        check(bool(np.all(np.diff(means) > 0.0)),
              f"t_s = {ts} s: [ measured ] mean force in the thirds of the loading depth (uN): "
              + " ".join(f"{m * 1e6:.2f}" for m in means))

    with open(os.path.join(out, "indentation.csv")) as f:
        rows = {float(r["t_s_s"]): r for r in csv.DictReader(l for l in f if not l.startswith("#"))}
    e_short, e_long = float(rows[float(ts_short)]["E_red_Pa"]), float(rows[float(ts_long)]["E_red_Pa"])
    check(e_long > e_short, f"[ measured ] E_red({ts_long} s) / E_red({ts_short} s) = {e_long / e_short:.3f} (> 1); "
          f"E_red = {e_short:.4g} Pa, {e_long:.4g} Pa")
    if ts_zero is not None:
        rec = {ts: float(rows[float(ts)]["recovered"]) for ts in (ts_zero, ts_short, ts_long)}
        check(rec[ts_zero] < rec[ts_short] and rec[ts_zero] < rec[ts_long],
              f"[ measured ] recovered fraction of the depth: unsintered {rec[ts_zero]:.3f}, "
              f"{ts_short} s {rec[ts_short]:.3f}, {ts_long} s {rec[ts_long]:.3f}")
    return check.result()


def main_sites(out, nsites, ref):
    """run.sh --sites: every site's curve balances its forces, each site's test ran at its
    offset (the header of tsT_siteK.txt against sites_offsets.txt), the sites differ, and
    sites_summary.csv's mean, standard deviation and ratio of the means (delta method with
    the paired sites' covariance) are those of the per-site table sites.csv, recomputed here"""
    nsites, ref = int(nsites), float(ref)
    check = Checks()

    def rows(name):
        with open(os.path.join(out, name)) as f:
            return list(csv.DictReader(l for l in f if not l.startswith("#")))

    per_site, summary = rows("sites.csv"), rows("sites_summary.csv")
    offsets = np.loadtxt(os.path.join(out, "sites_offsets.txt"), ndmin=2)

    def e_of(t):
        return {int(r["site"]): float(r["E_red_Pa"]) for r in per_site if float(r["t_s_s"]) == t}

    e_ref = e_of(ref)
    for row in summary:
        t = float(row["t_s_s"])
        here = [r for r in per_site if float(r["t_s_s"]) == t]
        check(len(here) == nsites and int(row["sites"]) == nsites, f"t_s = {t:g} s: {len(here)} sites")
        worst, placed = 0.0, True
        for r in here:
            path = os.path.join(out, f"ts{t:g}_site{r['site']}.txt")
            raw = np.loadtxt(path, comments="#", ndmin=2)
            worst = max(worst, np.max(np.abs(raw[:, 1] - raw[:, 2])) / raw[:, 1].max())
            with open(path) as f:
                w = f.readline().replace(",", " ").split()
            x, y = float(w[w.index("x_off") + 1]), float(w[w.index("y_off") + 1])
            placed &= bool(np.allclose((x, y), offsets[int(r["site"]) - 1], rtol=0, atol=1e-12))
        check(worst < 1e-9, f"t_s = {t:g} s: [ measured ] |indenter/force - force balance| / P_max <= {worst:.2e}")
        check(placed, f"t_s = {t:g} s: every site tested at its offset")
        e = e_of(t)
        ks = sorted(k for k in e if np.isfinite(e[k]))
        v1 = np.array([e[k] for k in ks])
        v0 = np.array([e_ref[k] for k in sorted(e_ref) if np.isfinite(e_ref[k])])
        check(v1.size >= 2 and np.ptp(v1) > 0.0, f"t_s = {t:g} s: [ measured ] E_red differs between the sites "
              f"({v1.min() * 1e-6:.1f}-{v1.max() * 1e-6:.1f} MPa)")
        ratio = v1.mean() / v0.mean()
        se = 0.0
        if t != ref:
            both = [k for k in ks if np.isfinite(e_ref.get(k, np.nan))]
            var = v1.var(ddof=1) / (v1.size * v1.mean() ** 2) + v0.var(ddof=1) / (v0.size * v0.mean() ** 2)
            if len(both) >= 2:
                a1, a0 = np.array([e[k] for k in both]), np.array([e_ref[k] for k in both])
                var -= 2.0 * np.cov(a1, a0)[0, 1] / (len(both) * v1.mean() * v0.mean())
            se = ratio * np.sqrt(max(var, 0.0))
        rec = np.array([float(r["recovered"]) for r in here])
        ok = (int(row["sites_with_E_red"]) == v1.size
              and np.isclose(float(row["E_red_mean_Pa"]), v1.mean(), rtol=1e-6)
              and np.isclose(float(row["E_red_sd_Pa"]), v1.std(ddof=1), rtol=1e-6)
              and np.isclose(float(row["recovered_mean"]), rec.mean(), atol=1e-4)
              and np.isclose(float(row["ratio_of_means"]), ratio, atol=1e-4)
              and np.isclose(float(row["ratio_se"]), se, atol=1e-4))
        check(ok, f"t_s = {t:g} s: [ measured ] E_red {v1.mean() * 1e-6:.2f} +- {v1.std(ddof=1) * 1e-6:.2f} MPa "
              f"over {v1.size} sites, ratio {ratio:.3f} +- {se:.3f}: the summary's, recomputed")
    return check.result()


def read_dump(path):
    """a dump of in.indent (id x y z radius coord), sorted by id, and its box bounds"""
    with open(path) as f:
        lines = f.read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    atoms = np.loadtxt(lines[i + 1:], ndmin=2)
    box = np.loadtxt(lines[i - 3:i], ndmin=2)
    return atoms[atoms[:, 0].argsort()], box


def main_cooled(cooled, plain, ts, strain):
    """run.sh --cool-strain against the same state tested without it: the test starts from
    zero force after the cooling, the particles shrank
    by exactly the strain (to the dump's 10 digits), the box kept its width, the film
    contracted vertically at least as a free film would (its mean height by the strain;
    the in-plane tension adds its Poisson contraction), and the log counts the bonded
    necks before and after, some of them broken by the substrate's constraint; and, with
    healing (in.indent -var heal yes), that the largest healed fraction of a bond is that of
    the contacts present since the start, (t_s / tau_rep)^(1/4)"""
    ts, strain = float(ts), float(strain)
    check = Checks()

    a, box_a = read_dump(os.path.join(cooled, f"ts{ts:g}_start.dump"))
    b, box_b = read_dump(os.path.join(plain, f"ts{ts:g}_start.dump"))
    ratio = a[:, 4] / b[:, 4]
    worst = np.max(np.abs(ratio - (1.0 - strain)))
    check(np.array_equal(a[:, 0], b[:, 0]) and worst < 1e-8,
          f"every radius x (1 - {strain:g}) [ measured ] to {worst:.1e}")
    check(np.array_equal(box_a[:2], box_b[:2]), "the box kept its width")
    dz, free = np.mean(a[:, 3] - b[:, 3]), -strain * np.mean(b[:, 3])
    check(dz <= free, f"[ measured ] mean height change {dz * 1e9:.1f} nm <= free contraction {free * 1e9:.1f} nm")
    # the test starts after the cooling as without it: the target force from zero, the tip
    # at the top surface
    raw = np.loadtxt(os.path.join(cooled, f"ts{ts:g}.txt"), comments="#", ndmin=2)
    check(raw[0, 3] == 0.0 and abs(raw[0, 1]) <= 1e-3 * raw[:, 1].max(),
          f"[ measured ] the test starts from zero: target {raw[0, 3]:.2e} N, force {raw[0, 1]:.2e} N")
    with open(os.path.join(cooled, f"log.ts{ts:g}")) as f:
        log = f.readlines()
    line = [l for l in log if l.startswith("cooling on the substrate")]
    m = re.match(r"cooling on the substrate: strain (\S+), bonded necks (\d+) before, (\d+) after",
                 line[-1] if line else "")
    ok = bool(m) and float(m.group(1)) == strain
    before, after = (int(m.group(2)), int(m.group(3))) if ok else (0, 0)
    check(ok and 0 < after < before, f"[ measured ] bonded necks {before} before the cooling, {after} after")
    # healing: the contacts present since the start of sintering have t_h = t_s
    line = [l for l in log if l.startswith("healing:")]
    m = re.match(r"healing: tau_rep (\S+) s, largest healed fraction of a bond (\S+)", line[-1] if line else "")
    h, expected = (float(m.group(2)), min(1.0, (ts / float(m.group(1))) ** 0.25)) if m else (0.0, 1.0)
    check(bool(m) and abs(h - expected) < 1e-9,
          f"[ measured ] largest healed fraction {h:.12f} = (t_s / tau_rep)^(1/4) = {expected:.12f}")
    return check.result()


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[1] == "--cooled":
        sys.exit(main_cooled(*sys.argv[2:]))
    if len(sys.argv) == 5 and sys.argv[1] == "--sites":
        sys.exit(main_sites(*sys.argv[2:]))
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
