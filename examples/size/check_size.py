#!/usr/bin/env python3
"""Checks of a (shortened) size series, examples/size/run.sh: ctest example_size.

usage: check_size.py OUTDIR [--hold S]
       check_size.py OUTDIR --dried POURED_OUTDIR

- the parameter sets follow the generator's laws across radii and temperatures
  (f_a ~ r, tau_1 ~ r, the WLF shift between temperatures);
- every heating run followed the protocol: it starts at T_hold - 10 C, holds,
  and ends quenched at 50 C;
- the run without viscous sintering keeps delta_p at its surface-force value
  from the start of the hold to its end; the run with it adds to that;
- above T_g the necks are larger: x/r_p at 110 C > at 100 C, for every radius;
- the smaller particles have the larger necks (x/r_p) at every temperature;
- at 110 C every layer carried the load and E_red is finite and positive, and
  it exceeds E_red at 100 C where that layer carried it too.

With --dried, OUTDIR is a series run with --press capillary (and any of --cool-strain,
--heal, --yield cavity; its OUTDIR/settings) beside POURED_OUTDIR, the same particles
poured, and the checks are, for every radius of OUTDIR:
- the two folders hold alike deposits (particles, hold, t_c, model), one pressed at the
  capillary pressure and one poured;
- the plate held 12.9 gamma / r (gamma = 0.072 N/m) to 1 %, and the pressed deposit is
  thinner than the poured one and at rest (mean speed < 1e-7 m/s);
- the plate no longer pushed when it was taken away, and the deposit log has no WARNING;
- every test log shows the settings: the cooling strain and the bonded necks before and
  after it (no more after), the healing time, and the contact law of the yield pressure
  (sinter/glass/cavity or sinter/glass) for the layer and the tip.
"""
import argparse
import csv
import glob
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import wlf  # noqa: E402

failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(
            line for line in f if not line.startswith("#"))]


def logged(pattern, path):
    m = re.search(pattern, open(path).read(), re.M)
    return m.groups() if m else None


def stamp(folder):
    return dict(re.findall(r"(\w+) (\S+)", open(os.path.join(folder, "settings")).read()))


def check_dried(out, poured):
    settings, base = stamp(out), stamp(poured)
    check(settings["press"] == "capillary" and base["press"] == "0",
          f"{out} was pressed at the capillary pressure, {poured} poured")
    same = ("model", "limit", "natoms", "hold", "tc")
    check(all(settings[k] == base[k] for k in same), f"the deposits are alike ({', '.join(same)})")
    folders = sorted(glob.glob(os.path.join(out, "r*")))
    logs = sorted(glob.glob(os.path.join(out, "r*", "log.T*_site*")))
    check(len(folders) > 0 and len(logs) > 0, f"{len(folders)} radii and {len(logs)} tests in {out}")
    for d in folders:
        r = float(os.path.basename(d)[1:])
        target = 12.9 * 0.072 / (r * 1e-6)
        dep = os.path.join(d, "log.deposit")
        p = logged(r"^pressed: plate at (\S+) Pa \(target (\S+) Pa\)", dep)
        off = logged(r"^plate taken away at (\S+) Pa after", dep)
        v = logged(r"^pressed deposit at rest: .* mean speed (\S+) m/s", dep)
        t1 = logged(r"^deposited: .*mean delta_p/r_p (\S+), thickness (\S+) m", dep)
        plog = os.path.join(poured, os.path.basename(d), "log.deposit")
        t0 = logged(r"^deposited: .*thickness (\S+) m", plog) if os.path.exists(plog) else None
        if not (p and off and v and t1 and t0):
            check(False, f"r = {r:g} um: the 'pressed:', 'plate taken away', 'at rest' and 'deposited:' lines "
                  f"in {dep} and {plog}")
            continue
        check(abs(float(p[1]) / target - 1) < 5e-4 and abs(float(p[0]) / target - 1) < 0.01,
              f"r = {r:g} um: the plate held {float(p[0]):.4g} Pa, 12.9 gamma / r = {target:.4g} Pa")
        check(float(off[0]) <= 1e-4 * target and not logged(r"^(WARNING: in.deposit.*)", dep),
              f"r = {r:g} um: the plate no longer pushed when taken away ({off[0]} Pa), no WARNING")
        check(float(t1[1]) < float(t0[0]) and float(v[0]) < 1e-7,
              f"r = {r:g} um: the pressed deposit is thinner ({t0[0]} -> {t1[1]} m) and at rest ({v[0]} m/s)")
        print(f"note: r = {r:g} um: the pressed deposit's mean delta_p/r_p is {t1[0]}")
    for log in logs:
        check_test_log(log, settings)


def check_test_log(log, settings):
    name = os.path.relpath(log, os.path.dirname(os.path.dirname(log)))
    cool = logged(r"^cooling on the substrate: strain (\S+), bonded necks (\d+) before, (\d+) after", log)
    if float(settings["cool"]) > 0:
        check(cool is not None and float(cool[0]) == float(settings["cool"]) and int(cool[2]) <= int(cool[1]),
              f"{name}: cooled by {settings['cool']}, necks {cool[1] if cool else '?'} -> {cool[2] if cool else '?'}")
    else:
        check(cool is None, f"{name}: not cooled")
    heal = logged(r"^healing: tau_rep (\S+) s, largest healed fraction of a bond (\S+)", log)
    check((heal is not None) == (settings["heal"] == "yes") and (heal is None or 0 < float(heal[1]) <= 1),
          f"{name}: healing {'with tau_rep ' + heal[0] + ' s' if heal else 'off'}")
    law = "sinter/glass/cavity" if settings["yield"] == "cavity" else "sinter/glass"
    layer = logged(r"^pair_coeff\s+\* \* (\S+) \d", log)
    tip = logged(r"^fix\s+tip all wall/gran/region granular (\S+) \d", log)
    check(layer == (law,) and tip == (law,), f"{name}: the layer's and the tip's contacts use {law}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--hold", type=float, default=60.0)
    ap.add_argument("--dried", metavar="POURED_OUTDIR")
    a = ap.parse_args()
    if a.dried:
        check_dried(a.out, a.dried)
        print(f"{len(failures)} check(s) failed" if failures else "all checks passed")
        return 1 if failures else 0
    table = rows(os.path.join(a.out, "size.csv"))
    radii = sorted({r["r_um"] for r in table})
    temps = sorted({r["T_C"] for r in table})
    cell = {(r["r_um"], r["T_C"]): r for r in table}

    # parameter sets
    par = {(r, T): wlf.potentials(os.path.join(a.out, "params", f"ps_{T:g}C_r{r:g}um.lmp"))
           for r in radii for T in temps}
    r0, r1 = radii[0], radii[-1]
    for T in temps:
        fa = par[(r1, T)]["ps_fa"] / par[(r0, T)]["ps_fa"]
        tau = par[(r1, T)]["ps_tau1"] / par[(r0, T)]["ps_tau1"]
        check(abs(fa / (r1 / r0) - 1) < 5e-3 and abs(tau / (r1 / r0) - 1) < 5e-4,
              f"{T:g} C: f_a and tau_1 scale with r ({fa:.4g}, {tau:.4g} for r x {r1 / r0:g})")
    T0, T1 = temps[0], temps[-1]
    p = par[(r0, T0)]
    shift = wlf.inverse_shift(T1 + wlf.KELVIN, p["ps_Tref"], p["ps_C1"], p["ps_C2"])
    got = p["ps_tau1"] / par[(r0, T1)]["ps_tau1"]
    check(abs(got / shift - 1) < 5e-4,
          f"tau_1({T0:g} C) / tau_1({T1:g} C) = {got:.5g}, the WLF shift of the {T0:g} C set {shift:.5g}")

    # protocol and the two runs at 110 C
    for r in radii:
        for T in temps:
            run = rows(os.path.join(a.out, f"r{r:g}", f"T{T:g}.csv"))
            t_ramp = 10.0 / 0.25
            hold_end = [w for w in run if abs(w["t_s"] - (t_ramp + a.hold)) < 1e-6]
            check(abs(run[0]["T_stage_C"] - (T - 10)) < 1e-9 and abs(run[-1]["T_stage_C"] - 50) < 1e-9
                  and hold_end and abs(hold_end[0]["T_stage_C"] - T) < 1e-9,
                  f"r = {r:g} um, {T:g} C: ramp from {T - 10:g} C, held at {T:g} C, quenched to 50 C")
        if 110.0 in temps:
            sf = rows(os.path.join(a.out, f"r{r:g}", "T110_nosinter.csv"))
            full = rows(os.path.join(a.out, f"r{r:g}", "T110.csv"))
            t_ramp = 10.0 / 0.25
            start = [w for w in sf if abs(w["t_s"] - t_ramp) < 1e-6][0]
            change = abs(sf[-1]["deltap_over_rp"] - start["deltap_over_rp"])
            check(change <= 0.01 * max(start["deltap_over_rp"], 1e-6),
                  f"r = {r:g} um, 110 C without viscous sintering: delta_p/r_p stays "
                  f"{start['deltap_over_rp']:.4g} through the hold (change {change:.2e})")
            check(full[-1]["deltap_over_rp"] > sf[-1]["deltap_over_rp"],
                  f"r = {r:g} um, 110 C: viscous sintering adds to delta_p/r_p "
                  f"({sf[-1]['deltap_over_rp']:.4g} -> {full[-1]['deltap_over_rp']:.4g})")

    # necks: above T_g larger, smaller particles larger
    for r in radii:
        x = [cell[(r, T)]["x_over_rp"] for T in temps]
        check(all(b > a_ for a_, b in zip(x, x[1:])),
              f"r = {r:g} um: x/r_p grows with T_hold ({', '.join(f'{v:.4f}' for v in x)})")
    for T in temps:
        x = [cell[(r, T)]["x_over_rp"] for r in radii]
        check(all(b < a_ for a_, b in zip(x, x[1:])),
              f"{T:g} C: x/r_p falls with r ({', '.join(f'{v:.4f}' for v in x)})")

    # indentation
    for r in radii:
        w = cell[(r, temps[-1])]
        check(w["sites_carried"] >= 1 and math.isfinite(w["E_red_MPa"]) and w["E_red_MPa"] > 0,
              f"r = {r:g} um, {temps[-1]:g} C: the layer carried the load, E_red = {w['E_red_MPa']:.4g} MPa")
        lo = cell[(r, temps[0])]
        if lo["sites_carried"] >= 1:
            check(w["E_red_MPa"] > lo["E_red_MPa"],
                  f"r = {r:g} um: E_red({temps[-1]:g} C) = {w['E_red_MPa']:.4g} > E_red({temps[0]:g} C) = "
                  f"{lo['E_red_MPa']:.4g} MPa")
        else:
            print(f"note: r = {r:g} um, {temps[0]:g} C: the layer gave way (P/load "
                  f"{lo['P_max_over_load']:.2f})")
    for name in ("size.csv", "figure3.png", "split.csv", "split.png"):
        check(os.path.getsize(os.path.join(a.out, name)) > 0, f"{name} written")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
