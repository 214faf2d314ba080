#!/usr/bin/env python3
"""ctest howto_input: the first input of doc/Howto_sinter.rst runs as printed and
does what the page says of it.

The first LAMMPS code block of the page is written out verbatim and run with
build/lmp. Checked against the closed form of the free pair at rest
(f_ep = f_a: delta_p / r_p = t / tau_s, capped at phi; the damping of the approach
lowers the rate by eta r_p / (tau_s f_a) at most), and the page's statements
about the script recomputed from the script's own numbers: the steps per collision
at kcrit, the fraction of critical damping, the time to the fully sintered overlap.
The run must print no WARNING.

usage: check_howto.py LMP PROJECT_DIR OUTDIR
"""
import math
import os
import re
import subprocess
import sys


def first_block(page):
    text = open(page).read()
    m = re.search(r"\.\. code-block:: LAMMPS\n\n((?:   .*\n|\n)+)", text)
    return text, "\n".join(line[3:] for line in m.group(1).split("\n"))


def variables(script):
    """the script's equal-style numbers: name -> value"""
    return {m.group(1): float(m.group(2))
            for m in re.finditer(r"^variable\s+(\w+)\s+equal\s+([-+0-9.eE]+)\s", script, re.M)}


def thermo(log):
    rows, cols = [], None
    for line in open(log):
        f = line.split()
        if f and f[0] == "Step":
            cols = f
        elif cols and len(f) == len(cols) and re.match(r"^\d+$", f[0]):
            rows.append(dict(zip(cols, map(float, f))))
        elif f and f[0] == "Loop":
            cols = None
    return rows


def main(lmp, top, out):
    lmp = os.path.abspath(lmp)
    os.makedirs(out, exist_ok=True)
    page, script = first_block(os.path.join(top, "doc", "Howto_sinter.rst"))
    with open(os.path.join(out, "in.howto"), "w") as fh:
        fh.write(script)
    subprocess.run([lmp, "-in", "in.howto", "-log", "log.howto", "-screen", "none"], cwd=out,
                   check=True)
    log = os.path.join(out, "log.howto")
    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    v = variables(script)
    law = re.search(r"sinter \$\{k1\} (\S+) \$\{kcrit\} (\S+) (\S+) (\S+) \$\{fa\} (\S+) (\S+)", script)
    eta, phi, tau_s = float(law.group(1)), float(law.group(3)), float(law.group(5))
    dt = float(re.search(r"^timestep\s+(\S+)", script, re.M).group(1))
    rows = thermo(log)
    check(len(rows) > 10, f"{len(rows)} thermo rows")
    worst = 0.0
    for r in rows:
        t, x = r["Time"], r["c_neck[4]"]
        if 0 < t <= 0.98 * phi * tau_s:
            worst = max(worst, abs(x / (t / tau_s) - 1))
        elif t >= 1.02 * phi * tau_s:
            check(x == phi, f"t = {t:g} s: delta_p/r_p = {x:g} is phi = {phi:g} (fully sintered)")
        check(r["c_neck[3]"] == 1, f"t = {t:g} s: one contact")
    # the pair approaches at d delta/dt = d delta_p/dt = r_p / tau_s, and the damping force
    # eta r_p / tau_s of that motion is missing from f_ep = f_a: the rate is low by at most
    # that fraction of f_a
    bound = eta * v["r"] / (tau_s * v["fa"])
    check(worst < bound, f"delta_p/r_p = t/tau_s before phi tau_s: max relative deviation "
          f"{worst:.2e} < eta r_p / (tau_s f_a) = {bound:.2e}")
    check("WARNING" not in open(log).read(), "no WARNING in the log")

    # the page's statements about this script, from the script's numbers
    tc_kcrit = v["tc"] * math.sqrt(v["k1"] / v["kcrit"])
    steps = tc_kcrit / dt
    check(f"t_c at kcrit is {tc_kcrit * 1e3:.2g} ms: {steps:.3g} steps" in page,
          f"the page's 't_c at kcrit is {tc_kcrit * 1e3:.2g} ms: {steps:.3g} steps'")
    critical = 2.0 * v["k1"] * v["tc"] / math.pi    # 2 sqrt(m_eff k1), m_eff = k1 (t_c/pi)^2
    check(f"{eta:g} is {eta / critical:.2f}\nof critical damping" in page or
          f"{eta:g} is {eta / critical:.2f} of critical damping" in " ".join(page.split()),
          f"the page's '{eta:g} is {eta / critical:.2f} of critical damping'")
    check(f"= {phi * tau_s:.0f} s" in page, f"the page's 'phi tau_s = {phi * tau_s:.0f} s'")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
