#!/usr/bin/env python3
"""Every figure the READMEs and doc pages state from a reference run, recomputed
from the file it comes from (ctest doc_figures).

usage: check_doc_figures.py [TOP]    (TOP: the project's top folder; default: ..)

A claim is (doc file, the statement as the doc writes it, one function per figure).
In the statement each figure is written in double brackets, [[3.5]]: the statement
without the brackets must occur in the doc verbatim (up to line breaks and
indentation, so an edited sentence fails), and each function, evaluated on the
reference file, must give the figure when rounded as the doc writes it (3.5: one
decimal; 3.4e8: two significant digits; 5133: an integer; a sign when the doc writes
one). Nothing is hard-coded but the statement: every value comes from a CSV file or
a LAMMPS log of the repository.

A table row is claimed by its first cells instead (rows(): "| (d) substrate | 20 |"
and one function per number after them, None for a number no file gives); the row
as the doc writes it is then the statement.

To cover another doc, add a block of claims() or rows() for it; the helpers below
read CSV files (at: a sampled time only, no interpolation), the thermo lines,
timing tables and loop times of LAMMPS logs, benchmark tables, and the project's
own formulas (tools/frenkel.py, tools/wlf.py).
"""
import csv
import functools
import math
import os
import re
import sys

import numpy as np

TOP = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                      os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.dont_write_bytecode = True    # ctest runs this in the source tree
sys.path.insert(0, os.path.join(TOP, "tools"))
import frenkel as frenkel_tools  # noqa: E402  (Frenkel, modified Frenkel, the free pair)
import wlf  # noqa: E402  (the WLF shift of sinter/wlf, the heating protocol's equivalent time)
import indentation_sites  # noqa: E402  (the sites summary's ratio of the means, delta method)
import log_times  # noqa: E402  (the loop times of a LAMMPS log)


# ---- readers ----------------------------------------------------------------------

_cache = {}


def path(rel):
    return os.path.join(TOP, rel)


def default_of(rel, name):
    """a variable's default (its 'variable NAME index VALUE' line) in a LAMMPS input or the
    log that echoes it"""
    with open(path(rel)) as f:
        return float(re.search(rf"^variable\s+{re.escape(name)}\s+index\s+(\S+)", f.read(), re.M).group(1))


IN_SINTER = "examples/layer/in.sinter"
IN_HEATING = "examples/heating/in.heating"


def table(rel):
    """rows of a CSV file (comment lines '#' skipped) as dicts of strings"""
    if rel not in _cache:
        with open(path(rel), newline="") as f:
            lines = [line for line in f if not line.startswith("#") and line.strip()]
        _cache[rel] = list(csv.DictReader(lines))
    return _cache[rel]


def num(s):
    return float(s) if s not in ("", "nan") else math.nan


def column(rel, name):
    return [num(r[name]) for r in table(rel)]


def row(rel, **match):
    """the one row whose columns equal the given values (compared as numbers where
    both are numbers)"""
    def same(a, b):
        try:
            return float(a) == float(b)
        except ValueError:
            return a == b
    rows = [r for r in table(rel) if all(same(r[k], str(v)) for k, v in match.items())]
    if len(rows) != 1:
        raise LookupError(f"{rel}: {len(rows)} rows match {match}")
    return rows[0]


def value(rel, name, **match):
    return num(row(rel, **match)[name])


def comment(rel, pattern):
    """a number from the comment lines of a CSV file: group 1 of the regex"""
    with open(path(rel)) as f:
        for line in f:
            if line.startswith("#"):
                m = re.search(pattern, line)
                if m:
                    return float(m.group(1))
    raise LookupError(f"{rel}: no comment matches {pattern!r}")


def thermo(rel, run=0):
    """the thermo table of the RUN-th run of a LAMMPS log: {column: [values]}"""
    tables, cols, rows = [], None, []
    with open(path(rel)) as f:
        for line in f:
            words = line.split()
            if words[:1] == ["Step"]:
                cols, rows = words, []
            elif cols and line.startswith("Loop time of"):
                tables.append({c: [r[i] for r in rows] for i, c in enumerate(cols)})
                cols = None
            elif cols and len(words) == len(cols):
                try:
                    rows.append([float(w) for w in words])
                except ValueError:
                    pass
    return tables[run]


def thermo_at(rel, t, name, run=0):
    """column NAME of a log's thermo table at simulated time t (column Time)"""
    d = thermo(rel, run)
    return d[name][d["Time"].index(float(t))]


def log_section(rel, section, run=0):
    """the average time (s) of a section (Pair, Modify, ...) in a log's timing table"""
    tables, current = [], None
    with open(path(rel)) as f:
        for line in f:
            if line.startswith("Section |"):
                current = {}
            elif current is not None:
                cells = [c.strip() for c in line.split("|")]
                if len(cells) >= 3 and cells[0] and not cells[0].startswith("-"):
                    try:
                        current[cells[0]] = float(cells[2])
                    except ValueError:
                        pass
                if not line.strip():
                    tables.append(current)
                    current = None
    return tables[run][section]


def loop_times(rel):
    """the 'Loop time of T on P procs for N steps' lines of a LAMMPS log: [(T, P, N)]"""
    out = log_times.loop_times(path(rel))
    if not out:
        raise LookupError(f"{rel}: no 'Loop time of' line")
    return out


def loop_time(rel):
    """the total loop time of a log (s)"""
    return sum(t for t, _, _ in loop_times(rel))


def steps(rel):
    """the number of steps of a log's runs"""
    return sum(n for _, _, n in loop_times(rel))


def log_count(rel, label, index=-1):
    """an integer LAMMPS prints as 'LABEL = N' (e.g. 'Neighbor list builds')"""
    vals = []
    with open(path(rel)) as f:
        for line in f:
            m = re.match(re.escape(label) + r"\s*=\s*(\d+)", line)
            if m:
                vals.append(int(m.group(1)))
    return vals[index]


def bench(rel, quantity):
    """a figure of a benchmark table (bench/reference/*.csv)"""
    return value(rel, "value", quantity=quantity)


def bench_median(rel, quantity):
    """the 'median of paired runs X' (or 'median X') of a benchmark row's note"""
    note = row(rel, quantity=quantity)["note"]
    m = re.search(r"median(?: of paired runs)? ([0-9.]+)", note)
    return float(m.group(1))


def comment_of(rel, quantity, pattern):
    """a number in the note of a benchmark row: group 1 of the regex"""
    return float(re.search(pattern, row(rel, quantity=quantity)["note"]).group(1))


def at(rel, t, name, tcol="t_s"):
    """column NAME of a time series at a sampled time t (between samples a curve of
    the layer is not known to the third digit that the docs write: no interpolation)"""
    ts = column(rel, tcol)
    if float(t) not in ts:
        raise LookupError(f"{rel}: no sample at t = {t}")
    return column(rel, name)[ts.index(float(t))]


def frenkel(t, tau=666.0):
    return math.sqrt(t / tau)


# ---- files -----------------------------------------------------------------------

LAYER = "examples/layer/reference/"
N1 = LAYER + "layer_n1.csv"
N1_SUB = LAYER + "layer_n1_substrate.csv"
N3 = LAYER + "layer_n3.csv"
COMB = LAYER + "layer_combined.csv"
GROW = LAYER + "layer_combined_growth.csv"
CONTROLS = LAYER + "controls.csv"
VISCOUS = LAYER + "viscous.csv"    # analyze_contacts.py --controls of the held films
VISC = LAYER + "layer_n1_viscous.csv"
N1_FL = LAYER + "layer_n1_frictionless.csv"
VISC35 = LAYER + "layer_n1_viscous_phi0.35.csv"
FREE35 = LAYER + "layer_n1_phi0.35.csv"
# the fully sintered limit from volume (growth; _volume.csv: the cells' fractions)
GPHI = LAYER + "layer_growth.csv"
GVOL = LAYER + "layer_growth_volume.csv"
GVOL_CELLS = LAYER + "layer_growth_volume_volume.csv"
GVIS = LAYER + "layer_growth_volume_viscous.csv"
GVIS_CELLS = LAYER + "layer_growth_volume_viscous_volume.csv"
S500F = LAYER + "layer500_tau66_free_volume.csv"
S500F_CELLS = LAYER + "layer500_tau66_free_volume_volume.csv"
S500C = LAYER + "layer500_tau66_free_caps_alone.csv"
S500K = LAYER + "layer500_tau66_from36s_"    # + free, fixed, full95, dt1, shared
S500X = LAYER + "layer500_tau66_from40s_"    # + all, relax (and _volume)
T33 = LAYER + "layer500_tau33_relax_volume.csv"    # tau_s = 33.3 s to 5 tau_s, relax 0.01 s
T33N = LAYER + "layer500_tau33_free_volume.csv"    # the same without relax
LOG_T33 = "examples/layer/log.18Dec26.layer500_tau33_relax.g++.1"


def first_above(rel, col, value):
    return next(t for t, v in zip(column(rel, "t_s"), column(rel, col)) if v > value)


def max_after(rel, col, t0):
    return max(abs(v) for t, v in zip(column(rel, "t_s"), column(rel, col)) if t >= t0)
RSTEPS = LAYER + "layer500_tau66_radius_steps.csv"
S500H = LAYER + "layer500_tau66_held_volume.csv"
S500HC = LAYER + "layer500_tau66_held_caps_alone.csv"
S500H_CELLS = LAYER + "layer500_tau66_held_volume_volume.csv"
LOG_VISC = "examples/layer/log.17Dec26.layer_n1_viscous.g++.2"
LOG_N1 = "examples/layer/log.15Dec26.layer_n1.g++.2"    # the reference, dt = 2e-4 s
LOG_DEF = "examples/layer/log.22Dec26.layer_n1.g++.2"   # the default, dt = 5e-4 s
DEF_CSV = LAYER + "layer_n1_default.csv"                 # its CSV
CONV5 = LAYER + "conv_dt5e-4.csv"                        # the same with linear_history
LOG_COMB = "examples/layer/log.15Dec26.layer_combined.g++.2"
LOG_GROW = "examples/layer/log.15Dec26.layer_combined_growth.g++.2"
LOG_TWO = "examples/two-particle/log.15Dec26.two-particle.n1.g++.1"
LOG_POKLUDA = "examples/two-particle/log.15Dec26.pokluda.g++.1"
INDENT = "examples/indentation/reference/indentation.csv"
LOG_INDENT = "examples/indentation/log.15Dec26.indent_ts60.g++.2"
HEAT = "examples/heating/reference/"
SERIES = HEAT + "series.csv"
LOG_HEAT = "examples/heating/log.22Dec26.heating_T100.g++.1"       # the default, dt = 5e-4 s
SERIES_DT = "examples/heating/reference/dt5e-4/"                    # the series at the default
SIZE = "examples/size/reference/size.csv"
SPLIT = "examples/size/reference/split.csv"
LOG_SIZE = "examples/size/log.15Dec26.size_r1.5_T110.g++.1"
BENCH = "bench/reference/bench_15Dec26.csv"
B22 = "bench/reference/bench_22Dec26.csv"              # 1.-3. on the day of SOL
SOL = "bench/reference/solution_22Dec26.csv"           # the layer example against 877c808
SOL_LOOP = "measured loop time, the example's default set-up (2 ranks)"
SOL_IR = "instructions per simulated second, layer example, 1 rank"
CAUSES = "bench/reference/solution_causes_22Dec26.csv"  # the same counts one cause at a time
BENCH_C = "bench/reference/bench_15Dec26_combined.csv"


# the layer runs with a log: its thermo lines (every 10 s) give the times the CSV
# (every 3 s) does not sample
# (these logs' v_solid is the sphere-volume fraction: whole spheres over lx ly h)
RUN_LOG = {N1: LOG_N1, DEF_CSV: LOG_DEF, COMB: LOG_COMB, GROW: LOG_GROW}
LOG_COLUMNS = {"x_over_rp": "c_neck[2]", "deltap_over_rp": "c_neck[4]",
               "coordination": "c_neck[5]", "thickness_m": "v_thick",
               "sphere_volume_fraction": "v_solid", "box_width_m": "Lx",
               "stress_inplane_pa": "v_s_inplane", "radius_over_a0": "v_a_a0"}


def layer(rel, t, name):
    """column NAME of a layer run at t: the CSV's sample, or its log's thermo line"""
    try:
        return at(rel, t, name)
    except LookupError:
        if rel not in RUN_LOG:
            raise
        return thermo_at(RUN_LOG[rel], t, LOG_COLUMNS[name])



# the layer at larger time steps (examples/layer/README.md, Convergence)
def conv_worst_all():
    """the largest change (%) of the layer's state at dt = 3e-4 to 5e-4 s against 2e-4 s"""
    return max(conv_worst(dt, c) for dt in ("3e-4", "4e-4", "5e-4")
               for c in ("x_over_rp", "deltap_over_rp", "coordination", "thickness_m", "box_width_m"))


def cluster_core_hours(t_sim):
    """10^6 particles sintering t_sim s at the layer example's step, 0.35 core-us per atom-step"""
    return 0.35e-6 * 1e6 * t_sim / default_of(IN_SINTER, "dt") / 3600


def thermo_repeats(log, csv_rel, cols=(("c_neck[2]", "x_over_rp"), ("c_neck[4]", "deltap_over_rp"),
                                         ("c_neck[5]", "coordination"), ("Lx", "box_width_m"))):
    """whether a log's thermo lines agree with a CSV at every time both have, to the
    thermo's 5 digits"""
    d = thermo(log)
    at_t = {float(r["t_s"]): r for r in table(csv_rel)}
    common = [k for k, t in enumerate(d["Time"]) if t in at_t]
    return len(common) > 5 and all(
        float(f"{num(at_t[d['Time'][k]][c]):.5g}") == d[lc][k] for k in common for lc, c in cols)


def steps_per_collision():
    """the time-step WARNING's bound, from the model's header"""
    text = open(path("src/gran_sub_mod_normal_sinter.h")).read()
    return float(re.search(r"STEPS_PER_COLLISION = ([0-9.]+);", text).group(1))


def conv_dt(dt):
    return LAYER + f"conv_dt{dt}.csv"


def conv_at(dt, t, col="x_over_rp"):
    """change (%) of a column at time t against the default run (reference/layer_n1.csv)"""
    return 100 * (at(conv_dt(dt), t, col) / at(N1, t, col) - 1)


def conv_worst(dt, col):
    """the largest change (%) of a column over the outputs both runs have (t > 0)"""
    ref = {float(r["t_s"]): num(r[col]) for r in table(N1)}
    return max(100 * abs(num(r[col]) / ref[float(r["t_s"])] - 1)
               for r in table(conv_dt(dt)) if float(r["t_s"]) > 0 and float(r["t_s"]) in ref)


def warned_tc(rel, law):
    """the collision time that the time-step WARNING of normal model LAW names in a log"""
    return logged(rel, rf"too large for {law} normal model: collision time at stiffness \S+ is (\S+)")


def conv_tc():
    """the collision time at kcrit of the lightest pair, from the time-step WARNING"""
    return warned_tc("examples/layer/log.22Dec26.layer_n1_dt5e-4.g++.2", "sinter")


def conv_lost():
    """the last thermo time before the run at dt = 1e-3 s lost atoms, and the next one"""
    with open(path("examples/layer/log.22Dec26.layer_n1_dt1e-3.g++.2")) as f:
        text = f.read()
    before = text[:text.index("ERROR: Lost atoms")]
    times = re.findall(r"^\s+\d+\s+(\d+(?:\.\d*)?)\s", before, re.M)
    every = default_of("examples/layer/log.22Dec26.layer_n1_dt1e-3.g++.2", "thermo_every")
    return float(times[-1]), float(times[-1]) + every


def conv_stop(dt, pattern):
    return logged(f"examples/layer/log.22Dec26.layer_n1_dt{dt}.g++.2", pattern)

def lag(rel, t):
    """how far the mean neck of a layer run lies behind Frenkel at t (%)"""
    return 100.0 * (1.0 - layer(rel, t, "x_over_rp") / frenkel(t))


def over_frenkel(rel, t):
    return layer(rel, t, "x_over_rp") / frenkel(t)


def thickness_change(rel, t):
    """change of the layer's thickness since t = 0 (%)"""
    return 100.0 * (layer(rel, t, "thickness_m") / layer(rel, 0, "thickness_m") - 1.0)


def minutes(seconds):
    return seconds / 60.0


# ---- the claims ---------------------------------------------------------------------

CLAIMS = []


def claims(doc, *items):
    for text, *figures in items:
        CLAIMS.append((doc, text, figures))


class TableRow:
    """a row of a table in the doc, found by its first cells (PREFIX, e.g.
    "| (d) substrate | 20 |"); the figures are the numbers of the cells after it,
    left to right (the statement is the row as the doc writes it)"""

    def __init__(self, prefix, after=None):
        self.prefix, self.after = prefix, after

    def text(self, doc_text, nfigures):
        lines = doc_text.splitlines()
        if self.after is not None:    # the first such row after the line holding AFTER
            start = next((i for i, ln in enumerate(lines) if self.after in ln), None)
            if start is None:
                raise LookupError(f"no line holds {self.after!r}")
            lines = [ln.strip() for ln in lines[start:] if ln.strip().startswith(self.prefix)][:1]
        else:
            lines = [ln.strip() for ln in lines if ln.strip().startswith(self.prefix)]
        if len(lines) != 1:
            raise LookupError(f"{len(lines)} rows begin with {self.prefix!r}")
        rest = lines[0][len(self.prefix):]
        out, n = [], 0
        for m in NUMBER_IN.finditer(rest):
            if n == nfigures:
                break
            out.append((m.start(), m.end()))
            n += 1
        for start, end in reversed(out):
            rest = rest[:start] + "[[" + rest[start:end] + "]]" + rest[end:]
        return self.prefix + rest


def rows(doc, *items):
    """claims on table rows: (prefix, figure, figure, ...), None for a number of the row
    that no reference file gives (left unchecked)"""
    for prefix, *figures in items:
        after = None
        if isinstance(prefix, tuple):    # (prefix, a text of a line above the table)
            prefix, after = prefix
        CLAIMS.append((doc, TableRow(prefix, after), figures))


claims(
    "README.md",
    ("The 180 s of sintering ([[360 000]] steps) take [[1.9]] minutes of loop time on 2 ranks",
     lambda: steps(LOG_DEF), lambda: minutes(loop_time(LOG_DEF))),
    ("its mean neck radius is within [[3.5]] % of Frenkel's law at 20 s and [[4.7]] % at 60 s",
     lambda: lag(DEF_CSV, 20), lambda: lag(DEF_CSV, 60)),
    ("| `bash examples/two-particle/run.sh` | [[2.0]] s (n = 1) and [[2.6]] s (growth) per run",
     lambda: loop_time(LOG_TWO), lambda: loop_time(LOG_POKLUDA)),
    ("| `bash examples/layer/run.sh` | [[1.9]] min |", lambda: minutes(loop_time(LOG_DEF))),
    ("| `bash examples/layer/run.sh --model combined` (`combined-growth`) | [[8.8]] min ([[12.8]] min) at dt = 2e-4 s |",
     lambda: minutes(loop_time(LOG_COMB)), lambda: minutes(loop_time(LOG_GROW))),
    ("| `bash examples/indentation/run.sh` | [[1.5]] min per indentation",
     lambda: minutes(loop_time(LOG_INDENT))),
    ("| `bash examples/heating/run.sh`, `series.sh` | [[5.5]] min for the 100 °C case on one rank, [[17.5]] min "
     "for the series |", lambda: minutes(loop_time(LOG_HEAT)), lambda: minutes(series_wall())),
    ("| `bash examples/size/run.sh` | [[2.4]] min per heating case",
     lambda: minutes(loop_time(LOG_SIZE))),
    ("The combined model is [[1.61]] times Frenkel at 10 s and [[0.98]] of it at 120 s",
     lambda: over_frenkel(COMB, 10), lambda: over_frenkel(COMB, 120)),
    ("E_red(180 s) / E_red(20 s) is [[1.69]] at the centre of the cooled layer",
     lambda: value(INDENT, "E_red_over_ref", t_s_s=180)),
    ("The layer thins by at most [[11.1]] %",
     lambda: -min(column(SERIES, "thickness_change_pct"))),
    ("at 110 °C, E_red is [[446]]–[[493]] MPa for r = 0.25–0.75 µm and [[341]] and [[250]] MPa "
     "for 1.5 and 2 µm",
     lambda: min(value(SIZE, "E_red_MPa", r_um=r, T_C=110) for r in (0.25, 0.5, 0.75)),
     lambda: max(value(SIZE, "E_red_MPa", r_um=r, T_C=110) for r in (0.25, 0.5, 0.75)),
     lambda: value(SIZE, "E_red_MPa", r_um=1.5, T_C=110),
     lambda: value(SIZE, "E_red_MPa", r_um=2, T_C=110)),
    ("`sinter` takes [[0.91]] times the Pair time of LAMMPS's `hooke` (instructions: [[1.14]])",
     lambda: bench(BENCH, "ratio sinter / hooke (pair granular)"),
     lambda: bench(BENCH, "instructions in Pair, sinter / hooke (callgrind)")),
)

claims(
    "doc/Howto_sinter.rst",
    ("``examples/layer`` uses 0.3 µm: [[87]] neighbor-list builds in its [[360 000]] steps.",
     lambda: log_count(LOG_DEF, "Neighbor list builds"), lambda: steps(LOG_DEF)),
    ("warns once when a contact has fewer than [[4]]\n  steps per collision", lambda: steps_per_collision()),
    ("example's evidence: at [[4.7]] steps per collision at *kcrit* its neck radii,\n  overlaps and coordination "
     "stay within [[0.3]] % of a run with [[2.5]] times\n  more steps, at [[2.9]] the layer runs away",
     lambda: conv_tc() / 5e-4, lambda: conv_worst_all(), lambda: 5e-4 / 2e-4, lambda: conv_tc() / 8e-4),
    ("``examples/layer`` runs at [[4.7]] steps.", lambda: conv_tc() / default_of(IN_SINTER, "dt")),
)


B = BENCH
BC = BENCH_C
SP = "speed-up 2 ranks / 1 rank, {}, frozen packing"
claims(
    "bench/README.md",
    ("| Pair time sinter / hooke (`pair_style granular`, same k, damping, tangential) | **[[0.91]]** "
     "(0.91–1.05); median of paired runs [[1.04]] (1.03–1.08) | ≤ 1.10 |",
     lambda: bench(B, "ratio sinter / hooke (pair granular)"),
     lambda: bench_median(B, "ratio sinter / hooke (pair granular)")),
    ("| instructions in Pair, sinter / hooke (callgrind) | [[1.14]] | |",
     lambda: bench(B, "instructions in Pair, sinter / hooke (callgrind)")),
    ("| Pair time sinter / `gran/hooke/history` | [[1.91]] (1.91–2.06; instructions [[1.88]]) | |",
     lambda: bench(B, "ratio sinter / gran/hooke/history"),
     lambda: bench(B, "instructions in Pair, sinter / gran/hooke/history")),
    ("| speed-up 2 ranks / 1 rank on the frozen packing: sinter / hooke / classic | "
     "[[1.48]] / [[1.76]] / [[1.48]] (",
     lambda: bench(B, SP.format("sinter")), lambda: bench(B, SP.format("hooke")),
     lambda: bench(B, SP.format("classic"))),
    ("| atom-steps/s, 2178 particles, 1 rank | [[3.56e6]] (",
     lambda: bench(B, "atom-steps/s, 2178 particles, 1 rank")),
    ("| atom-steps/s, 2178 particles, 2 ranks | [[6.67e6]] (",
     lambda: bench(B, "atom-steps/s, 2178 particles, 2 ranks")),
    ("| speed-up 2 ranks / 1 rank, 2178 particles | **[[1.87]]** (1.66–1.87); median of paired runs "
     "[[1.87]] (", lambda: bench(B, "speed-up 2 ranks / 1 rank"),
     lambda: bench_median(B, "speed-up 2 ranks / 1 rank")),
    ("| two independent 1-rank runs at once / one run (the machine's two cores) | [[1.98]] (",
     lambda: bench(B, "two 1-rank runs at once: throughput / one run")),
    ("| LAMMPS's communication per step on 2 ranks (no forces) | [[24.8]] µs (22.2–24.9), [[7.6]] % of a "
     "2-rank step |", lambda: bench(B, "LAMMPS communication per step on 2 ranks"),
     lambda: comment_of(B, "LAMMPS communication per step on 2 ranks", r"([0-9.]+)% of a 2-rank step")),
    ("| expected speed-up from the two lines above | [[1.84]] (",
     lambda: bench(B, "expected: T1 / (T1 / throughput + communication)")),
    ("| weak scaling: 2178 on 1 rank vs 4356 on 2 (time per step) | [[0.81]] (",
     lambda: bench(B, "weak scaling: time/step 2178 on 1 rank / 4356 on 2")),
    ("| cost per atom-step on 2 ranks: 2178 / 8712 / 34 848 particles | [[0.30]] / [[0.38]] / [[0.38]] "
     "core-µs (", *[(lambda n=n: bench(B, f"core-us per atom-step, {n} particles, 2 ranks"))
                    for n in (2178, 8712, 34848)]),
    ("**[[322]] s** loop time (322–500 s; estimate from 20 000 steps: [[294]] s)",
     lambda: bench(B, "measured loop time (2 ranks)"),
     lambda: bench(B, "estimated from 2. (2 ranks)")),
    ("took [[450]] s of loop time for the same 180 s on 2 ranks",
     lambda: loop_time(LOG_N1)),
    ("the same invocation gave sinter / hooke [[0.91]], sinter/wlf / sinter [[1.07]], the 2-rank speed-up "
     "[[1.95]] and [[0.27]] / [[0.33]] / [[0.39]] core-µs per atom-step",
     lambda: bench(BC, "ratio sinter / hooke (pair granular)"),
     lambda: bench(BC, "ratio sinter/wlf / sinter (uniform temperature, heat none)"),
     lambda: bench(BC, "speed-up 2 ranks / 1 rank"),
     *[(lambda n=n: bench(BC, f"core-us per atom-step, {n} particles, 2 ranks"))
       for n in (2178, 8712, 34848)]),
    ("measured separately (see the note); [[1.07]] in the table of the combined model below",
     lambda: bench(BC, "ratio sinter/wlf / sinter (uniform temperature, heat none)")),
    ("| Pair time `sinter/combined` / `sinter` | [[1.50]]; [[1.35]] |",
     lambda: bench(BC, "ratio sinter/combined / sinter (Pair)"),
     lambda: bench_median(BC, "ratio sinter/combined / sinter (Pair)")),
    ("| `fix sinter/grow`: its Modify time / the Pair time of `sinter/combined` | [[0.16]]; [[0.27]] (median) |",
     lambda: bench(BC, "fix sinter/grow: Modify time / Pair time of sinter/combined"),
     lambda: bench_median(BC, "fix sinter/grow: Modify time / Pair time of sinter/combined")),
    ("| loop time, `sinter/combined` growth 1 + `fix sinter/grow` / `sinter/combined` | [[1.34]]; [[1.41]] |",
     lambda: bench(BC, "loop time ratio sinter/combined + sinter/grow / sinter/combined"),
     lambda: bench_median(BC, "loop time ratio sinter/combined + sinter/grow / sinter/combined")),
    ("| speed-up 2 ranks / 1 rank on the frozen packing: combined / with growth / sinter | "
     "[[1.65]] / [[1.54]] / [[1.38]]; [[1.71]] / [[1.69]] / [[1.65]] |",
     *[(lambda m=m: bench(BC, SP.format(m))) for m in ("combined", "grow", "sinter")],
     *[(lambda m=m: bench_median(BC, SP.format(m))) for m in ("combined", "grow", "sinter")]),
    ("the layer example took [[768]] s against [[531]] s of loop time with and without it",
     lambda: loop_time(LOG_GROW), lambda: loop_time(LOG_COMB)),
    ("sintering ([[360 000]] steps at dt = [[0.5]] ms) cost about [[35]] core-hours:\n  - [[0.64]] h on 64 cores at 85 %"
     " efficiency, with [[15 625]] particles per core;\n  - 1000 s of sintering is about [[194]] core-hours, [[1.8]] h on "
     "128 cores.", lambda: 180 / default_of(IN_SINTER, "dt"), lambda: default_of(IN_SINTER, "dt") * 1e3,
     lambda: cluster_core_hours(180), lambda: cluster_core_hours(180) / (64 * 0.85), lambda: 1e6 / 64,
     lambda: cluster_core_hours(1000), lambda: cluster_core_hours(1000) / (128 * 0.85)),
    ("(4.7 steps per collision in the\n  layer example; the model warns below [[4]])", lambda: steps_per_collision()),
    ("[[87]] neighbour-list builds in the [[360 000]] steps of the layer example",
     lambda: log_count(LOG_DEF, "Neighbor list builds"), lambda: steps(LOG_DEF)),
)


claims(
    "examples/two-particle/README.md",
    ("At 180 s, x/r lies [[3.4]] % below the bare Frenkel curve",
     lambda: 100.0 * (1.0 - thermo_at(LOG_TWO, 180, "c_neck[2]") / frenkel(180))),
    ("The n = 1 run takes [[2.0]] s of loop time (its log).", lambda: loop_time(LOG_TWO)),
    ("`log.15Dec26.pokluda.g++.1` is its log ([[2.6]] s of loop time).",
     lambda: loop_time(LOG_POKLUDA)),
    ("([[1.004670]] against [[1.004663]] at 200 s)",
     lambda: thermo_at(LOG_POKLUDA, 200, "v_a_a0"),
     lambda: frenkel_tools.modified_frenkel(np.array([200.0]), 666.0)[1][0]),
)

# the layer (examples/layer)
RUNS = {"(d) substrate": "layer_n1_substrate", "(b) frictionless": "layer_n1_frictionless",
        "(a) stress-free": "layer_n1_stress-free", "(c) free (default)": "layer_n1"}


def ctl(run, t, col):
    """the controls' table (analyze_contacts.py --controls, from the dumps)"""
    return value(CONTROLS, col, run=run, t_s=t)


def controls_row(label, t):
    run = RUNS[label]
    pct = 100.0
    return (f"| {label} | {t} |",
            *[(lambda c=c: ctl(run, t, c)) for c in
              ("x_over_frenkel", "x_orig_over_frenkel", "dp_over_free", "fep_over_fa")],
            lambda: pct * ctl(run, t, "tension_share"), lambda: pct * ctl(run, t, "full_share"),
            *[(lambda c=c: ctl(run, t, c)) for c in
              ("stress_inplane_pa", "stress_normal_pa", "wall_ft_per_contact_fa")],
            lambda: pct * ctl(run, t, "box_width_change"), lambda: pct * ctl(run, t, "thickness_change"),
            lambda: ctl(run, t, "contacts_gained"), lambda: ctl(run, t, "contacts_lost"))


def viscous_row(label, run, t):
    """a row of the held films' table (analyze_contacts.py --controls, with the
    non-affine displacement)"""
    def v(col):
        return value(VISCOUS, col, run=run, t_s=t)
    pct = 100.0
    return (f"| {label} | {t} |",
            *[(lambda c=c: v(c)) for c in
              ("x_over_frenkel", "dp_over_free", "fep_over_fa")],
            lambda: pct * v("tension_share"), lambda: pct * v("full_share"),
            lambda: v("stress_inplane_pa"), lambda: v("wall_ft_per_contact_fa"),
            lambda: pct * v("thickness_change"), lambda: v("contacts_gained"),
            lambda: v("contacts_lost"), lambda: v("nonaffine_over_r"))


def free_pair(t):
    """the free pair of the layer's law (tools/frenkel.py) over Frenkel"""
    return float(frenkel_tools.free_pair_neck(np.array([float(t)]), 666.0)[0]) / frenkel(t)


def grown(rel, t):
    """x over the radius before growth: x/r_p times the mean a/a0"""
    return layer(rel, t, "x_over_rp") * layer(rel, t, "radius_over_a0")


def modified_frenkel(t):
    return float(frenkel_tools.modified_frenkel(np.array([float(t)]), 666.0)[0][0])


def combined_free_pair(t, tau_s=666.0, tau_a=396000.0):
    """delta_p/r_p of a free pair of sinter/combined (n = 1, n_a = 3) at t, from the
    closed form t(x) = x tau_s - sqrt(A/B^3) atan(x sqrt(B/A)), A = 1/(3 tau_a),
    B = 1/tau_s (doc/gran_sub_mod_sinter_combined.rst), solved by bisection"""
    A, B = 1.0 / (3.0 * tau_a), 1.0 / tau_s
    lo, hi = 0.0, 1.0
    for _ in range(200):
        x = 0.5 * (lo + hi)
        tx = x * tau_s - math.sqrt(A / B**3) * math.atan(x * math.sqrt(B / A))
        lo, hi = (x, hi) if tx < t else (lo, x)
    return 0.5 * (lo + hi)


def largest_change(rel, ref, name, t_min=0.0):
    """the largest |rel / ref - 1| (%) of a column over the samples both runs have"""
    a, b = table(rel), {r["t_s"]: r for r in table(ref)}
    return max(100.0 * abs(num(r[name]) / num(b[r["t_s"]][name]) - 1.0)
               for r in a if r["t_s"] in b and num(r["t_s"]) >= t_min and num(b[r["t_s"]][name]) != 0)


L = "examples/layer/README.md"
SUB = LAYER + "layer_n1_substrate.csv"
N3S = LAYER + "layer_n3_substrate.csv"
T05 = LAYER + "layer_n1_tau0.5.csv"
SF05 = LAYER + "layer_n1_stress-free_tau0.5.csv"
DT2 = LAYER + "conv_dt2.csv"
TC2 = LAYER + "conv_tc2.csv"
sub_rows = [r for r in table(CONTROLS) if r["run"] == "layer_n1_substrate"] if os.path.exists(
    path(CONTROLS)) else []
claims(
    L,
    ("the in-plane stress of the deposited packing, [[4.1]] kPa", lambda: at(N1, 0, "stress_inplane_pa") / 1e3),
    ("While the layer shrinks, the residual in-plane stress is [[74]]–[[92]] Pa, under 1 % of the "
     "[[9.6]]–[[12.7]] kPa that the held film carries.",
     lambda: min(ctl("layer_n1", t, "stress_inplane_pa") for t in (20, 60, 120)),
     lambda: max(ctl("layer_n1", t, "stress_inplane_pa") for t in (20, 60, 120)),
     lambda: min(ctl("layer_n1_substrate", t, "stress_inplane_pa") for t in (20, 60, 120, 180)) / 1e3,
     lambda: max(ctl("layer_n1_substrate", t, "stress_inplane_pa") for t in (20, 60, 120, 180)) / 1e3),
    ("- 2178 particles, layer thickness 2⟨z⟩ = [[15.3]] µm ([[5.1]] mean diameters), sphere-volume fraction [[0.564]].",
     lambda: at(N1, 0, "thickness_m") * 1e6, lambda: at(N1, 0, "thickness_m") / 3e-6,
     lambda: at(N1, 0, "sphere_volume_fraction")),
    ("- [[5133]] contacts, coordination [[4.71]].", lambda: at(N1, 0, "contacts"),
     lambda: at(N1, 0, "coordination")),
    ("The initial mean x/r_p is [[0.035]], from the elastic overlaps alone.",
     lambda: at(N1, 0, "x_over_rp")),
    ("A free pair of the same law (elastic overlap f_a/k, cap φ) is at [[1.013]], [[0.992]], [[0.978]] "
     "and [[0.839]] of Frenkel at 20, 60, 120 and 180 s.", *[(lambda t=t: free_pair(t)) for t in (20, 60, 120, 180)]),
    ("  - The in-plane tension is [[9.6]]–[[12.7]] kPa, and [[81]]–[[86]] % of the contacts are in tension.",
     lambda: min(num(r["stress_inplane_pa"]) for r in sub_rows) / 1e3,
     lambda: max(num(r["stress_inplane_pa"]) for r in sub_rows) / 1e3,
     lambda: 100 * min(num(r["tension_share"]) for r in sub_rows[:3]),
     lambda: 100 * max(num(r["tension_share"]) for r in sub_rows[:3])),
    ("The mean f_ep/f_a is [[0.67]]–[[0.70]], and δ_p grows at [[0.69]] (20 s) to [[0.54]] (180 s) of "
     "the free pair's rate.",
     lambda: min(num(r["fep_over_fa"]) for r in sub_rows),
     lambda: max(num(r["fep_over_fa"]) for r in sub_rows),
     lambda: ctl("layer_n1_substrate", 20, "dp_over_free"),
     lambda: ctl("layer_n1_substrate", 180, "dp_over_free")),
    ("The neck grows as √δ: √[[0.688]] = [[0.83]] against the [[0.818]] measured at 20 s.",
     lambda: ctl("layer_n1_substrate", 20, "dp_over_free"),
     lambda: math.sqrt(ctl("layer_n1_substrate", 20, "dp_over_free")),
     lambda: ctl("layer_n1_substrate", 20, "x_over_frenkel")),
    ("The contacts the tension breaks ([[186]] by 20 s)", lambda: ctl("layer_n1_substrate", 20, "contacts_lost")),
    ("  - the tension falls to [[103]]–[[111]] Pa and the mean f_ep/f_a to [[0.998]]–[[1.000]];",
     lambda: ctl("layer_n1_stress-free", 20, "stress_inplane_pa"),
     lambda: ctl("layer_n1_stress-free", 60, "stress_inplane_pa"),
     lambda: ctl("layer_n1_stress-free", 20, "fep_over_fa"),
     lambda: ctl("layer_n1_stress-free", 60, "fep_over_fa")),
    ("  - the original contacts sinter at [[1.003]] of Frenkel (free pair [[1.013]]) at 20 s.",
     lambda: ctl("layer_n1_stress-free", 20, "x_orig_over_frenkel"), lambda: free_pair(20)),
    ("  - The mean lags by [[2.3]] % at 20 s and [[6.5]] % at 60 s, because of the contacts formed "
     "since t = 0 ([[830]] and [[1536]]), which started sintering late.",
     lambda: 100 * (1 - ctl("layer_n1_stress-free", 20, "x_over_frenkel")),
     lambda: 100 * (1 - ctl("layer_n1_stress-free", 60, "x_over_frenkel")),
     lambda: ctl("layer_n1_stress-free", 20, "contacts_gained"),
     lambda: ctl("layer_n1_stress-free", 60, "contacts_gained")),
    ("  - Wall friction still drags on the bottom layer ([[0.22]]–[[0.31]] f_a per wall contact). The "
     "original contacts fall to [[0.974]] at 60 s (free pair [[0.992]]).",
     lambda: ctl("layer_n1_stress-free", 20, "wall_ft_per_contact_fa"),
     lambda: ctl("layer_n1_stress-free", 60, "wall_ft_per_contact_fa"),
     lambda: ctl("layer_n1_stress-free", 60, "x_orig_over_frenkel"), lambda: free_pair(60)),
    ("(−[[3.4]] % in thickness by 20 s, [[1151]] contacts gained), which relaxes the tension to "
     "[[1.75]] kPa: [[0.954]] at 20 s.",
     lambda: -100 * ctl("layer_n1_frictionless", 20, "thickness_change"),
     lambda: ctl("layer_n1_frictionless", 20, "contacts_gained"),
     lambda: ctl("layer_n1_frictionless", 20, "stress_inplane_pa") / 1e3,
     lambda: ctl("layer_n1_frictionless", 20, "x_over_frenkel")),
    ("  - The fixed box then loads it again: [[8.2]] kPa, f_ep/f_a = [[0.81]], [[0.901]] at 60 s.",
     lambda: ctl("layer_n1_frictionless", 60, "stress_inplane_pa") / 1e3,
     lambda: ctl("layer_n1_frictionless", 60, "fep_over_fa"),
     lambda: ctl("layer_n1_frictionless", 60, "x_over_frenkel")),
    ("- **Both removed** (c, the default): the original contacts follow the free pair exactly, "
     "[[1.012]] / [[0.991]] / [[0.977]] / [[0.838]] against [[1.013]] / [[0.992]] / [[0.978]] / [[0.839]].",
     *[(lambda t=t: ctl("layer_n1", t, "x_orig_over_frenkel")) for t in (20, 60, 120, 180)],
     *[(lambda t=t: free_pair(t)) for t in (20, 60, 120, 180)]),
    ("Its thickness falls about as much as the free layer's (−[[11.57]] % against −[[11.65]] % by 180 s), "
     "but its width cannot, so its sphere-volume fraction rises only to [[0.638]] (free: [[0.768]]).",
     lambda: -100 * ctl("layer_n1_substrate", 180, "thickness_change"),
     lambda: -100 * ctl("layer_n1", 180, "thickness_change"),
     lambda: at(SUB, 180, "sphere_volume_fraction"), lambda: at(N1, 180, "sphere_volume_fraction")),
    ("- **Within the target:** −[[3.5]] % at 20 s (target 5 %) and −[[4.7]] % at 60 s (target 10 %).",
     lambda: lag(N1, 20), lambda: lag(N1, 60)),
    ("  - The original contacts are at +[[1.2]] % and −[[0.9]] % of Frenkel. That is the free pair's "
     "+[[1.3]] % and −[[0.8]] %",
     lambda: 100 * (ctl("layer_n1", 20, "x_orig_over_frenkel") - 1),
     lambda: 100 * (1 - ctl("layer_n1", 60, "x_orig_over_frenkel")),
     lambda: 100 * (free_pair(20) - 1), lambda: 100 * (1 - free_pair(60))),
    ("  - The whole difference is the [[1040]] (20 s) and [[1414]] (60 s) contacts formed since t = 0",
     lambda: ctl("layer_n1", 20, "contacts_gained"), lambda: ctl("layer_n1", 60, "contacts_gained")),
    ("the coordination goes from [[4.71]] to [[5.2]] in 10 s.",
     lambda: layer(N1, 0, "coordination"), lambda: layer(N1, 10, "coordination")),
    ("- **At 120 s: −[[8.7]] %.** The original contacts are at [[0.977]] (free pair [[0.978]]). The "
     "[[2114]] late contacts make the rest.",
     lambda: lag(N1, 120), lambda: ctl("layer_n1", 120, "x_orig_over_frenkel"), lambda: free_pair(120),
     lambda: ctl("layer_n1", 120, "contacts_gained")),
    ("- **At 180 s: −[[21]] %**, from φ.", lambda: lag(N1, 180)),
    ("a free pair is then at [[0.839]] of Frenkel.", lambda: free_pair(180)),
    ("  - [[71]] % of the contacts are fully sintered at 180 s (none at 120 s).",
     lambda: 100 * ctl("layer_n1", 180, "full_share")),
    ("  - The original contacts are at [[0.838]], the capped free pair's value; the late contacts bring "
     "the mean to [[0.788]].",
     lambda: ctl("layer_n1", 180, "x_orig_over_frenkel"), lambda: over_frenkel(N1, 180)),
    ("width −[[8.8]] %, thickness −[[11.65]] % ([[15.3]] to [[13.5]] µm). The sphere-volume fraction rises from "
     "[[0.564]] to [[0.768]] and the coordination from [[4.71]] to [[6.93]].",
     lambda: -100 * ctl("layer_n1", 180, "box_width_change"), lambda: -thickness_change(N1, 180),
     lambda: at(N1, 0, "thickness_m") * 1e6, lambda: at(N1, 180, "thickness_m") * 1e6,
     lambda: at(N1, 0, "sphere_volume_fraction"), lambda: at(N1, 180, "sphere_volume_fraction"),
     lambda: at(N1, 0, "coordination"), lambda: at(N1, 180, "coordination")),
    ("- **Cost:** [[112]] s of loop time on 2 ranks at the default dt = 5e-4 s ([[360 000]] steps,\n"
     "  `log.22Dec26.layer_n1.g++.2`), against [[450]] s for the reference at 2e-4 s",
     lambda: loop_time(LOG_DEF), lambda: steps(LOG_DEF), lambda: loop_time(LOG_N1)),
    ("In one invocation, the build of 877c808 with its\n  own input at its 2e-4 s took [[358]] s: [[0.312]] of "
     "the time", lambda: bench(SOL, SOL_LOOP + " before"), lambda: bench(SOL, "the example's loop time / before (2 ranks)")),
    ("  - Pair takes [[82]] s: the free layer ends with [[6.9]] contacts per particle, the held film "
     "with [[5.6]].", lambda: log_section(LOG_DEF, "Pair"), lambda: at(DEF_CSV, 180, "coordination"),
     lambda: at(SUB, 180, "coordination")),
    ("  - Modify takes [[13.5]] s: the barostat and the virial of every step.",
     lambda: log_section(LOG_DEF, "Modify")),
    ("  - There are [[87]] neighbour-list builds.", lambda: log_count(LOG_DEF, "Neighbor list builds")),
    ("reference at dt = 2e-4 s ([[900 000]] steps, [[450]] s of loop time on 2 ranks)",
     lambda: steps(LOG_N1), lambda: loop_time(LOG_N1)),
    ("- It thins the layer less: [[15.3]] to [[14.5]] µm free (the width to [[58.3]] µm), and to "
     "[[14.6]] µm held.", lambda: at(N3, 0, "thickness_m") * 1e6, lambda: at(N3, 180, "thickness_m") * 1e6,
     lambda: at(N3, 180, "box_width_m") * 1e6, lambda: at(N3S, 180, "thickness_m") * 1e6),
    ("×[[1.61]] at 10 s, ×[[1.26]] at 30 s, [[0.98]] at 120 s. n = 1 alone is below Frenkel from the start "
     "([[0.97]] at 20 s)",
     lambda: over_frenkel(COMB, 10), lambda: over_frenkel(COMB, 30), lambda: over_frenkel(COMB, 120),
     lambda: over_frenkel(N1, 20)),
    ("The layer's mean δ_p/r_p at 30 s, [[0.0729]], is [[2.8]] % below the free pair's [[0.0750]] "
     "(closed form).", lambda: at(COMB, 30, "deltap_over_rp"),
     lambda: 100 * (1 - at(COMB, 30, "deltap_over_rp") / combined_free_pair(30)),
     lambda: combined_free_pair(30)),
    ("with the mean δ_p/r_p at [[0.186]], near the fully sintered overlap",
     lambda: at(COMB, 180, "deltap_over_rp")),
    ("- **With growth** the particles are [[1.56]] % larger at 120 s and [[1.60]] % at 180 s",
     lambda: 100 * (at(GROW, 120, "radius_over_a0") - 1), lambda: 100 * (at(GROW, 180, "radius_over_a0") - 1)),
    ("90 s, when the radii are [[1.0]] % larger", lambda: 100 * (at(GROW, 90, "radius_over_a0") - 1)),
    ("Against modified Frenkel: [[1.04]] at 120 s.", lambda: grown(GROW, 120) / modified_frenkel(120)),
    ("- **Thickness** (2⟨z⟩, [[15.32]] µm at the start): combined −[[4.5]] % after 20 s (n = 1: −[[3.0]] %), "
     "−[[7.9]] % after 60 s (−[[6.1]] %), −[[11.6]] % after 120 s (−[[10.6]] %), −[[11.7]] % at 180 s, about the "
     "n = 1 layer's final −[[11.65]] %. With growth −[[10.1]] % at 180 s: [[13.76]] µm against [[13.53]] µm, a ratio "
     "of [[1.017]], the particles' growth of [[1.6]] %.",
     lambda: at(COMB, 0, "thickness_m") * 1e6,
     lambda: -thickness_change(COMB, 20), lambda: -thickness_change(N1, 20),
     lambda: -thickness_change(COMB, 60), lambda: -thickness_change(N1, 60),
     lambda: -thickness_change(COMB, 120), lambda: -thickness_change(N1, 120),
     lambda: -thickness_change(COMB, 180), lambda: -thickness_change(N1, 180),
     lambda: -thickness_change(GROW, 180),
     lambda: at(GROW, 180, "thickness_m") * 1e6, lambda: at(COMB, 180, "thickness_m") * 1e6,
     lambda: at(GROW, 180, "thickness_m") / at(COMB, 180, "thickness_m"),
     lambda: 100 * (at(GROW, 180, "radius_over_a0") - 1)),
    ("- **Cost**: at dt = 2e-4 s the growing run took [[768]] s of loop time against [[531]] s\n  without growth",
     lambda: loop_time(LOG_GROW), lambda: loop_time(LOG_COMB)),
    ("- **Time step halved** (2e-4 to 1e-4 s): x/r_p changes by at most **[[0.11]] %**, δ_p/r_p by [[0.15]] %.",
     lambda: largest_change(DT2, N1, "x_over_rp"), lambda: largest_change(DT2, N1, "deltap_over_rp")),
    ("which gives [[4990]] contacts instead of [[5133]]", lambda: at(TC2, 0, "contacts"),
     lambda: at(N1, 0, "contacts")),
    ("  - δ_p/r_p changes by at most **[[1.0]] %**;", lambda: largest_change(TC2, N1, "deltap_over_rp")),
    ("  - x/r_p by less than **[[2.7]] % from t = 15 s on**, [[0.6]] % at 45 s;",
     lambda: largest_change(TC2, N1, "x_over_rp", t_min=15),
     lambda: 100 * abs(at(TC2, 45, "x_over_rp") / at(N1, 45, "x_over_rp") - 1)),
    ("  - early on x/r_p is lower (−[[9.9]] % at 3 s)",
     lambda: 100 * (1 - at(TC2, 3, "x_over_rp") / at(N1, 3, "x_over_rp"))),
)

# the held film with viscous necks (examples/layer/README.md, "Hot necks that flow")
VRUNS = {"(d) substrate, friction": "layer_n1_substrate",
         "(b) no tangential resistance": "layer_n1_frictionless", "(e) viscous necks": "layer_n1_viscous",
         "(e) viscous necks, φ = 0.35": "layer_n1_viscous_phi0.35"}


def vis(run, t, col):
    return value(VISCOUS, col, run=run, t_s=t)


def volume_change(rel, t):
    """the layer's volume change lx ly h since t = 0 (%)"""
    return 100 * ((at(rel, t, "thickness_m") / at(rel, 0, "thickness_m")) *
                  (at(rel, t, "box_width_m") / at(rel, 0, "box_width_m")) ** 2 - 1)


def pct_change(rel, t, col):
    return 100 * (at(rel, t, col) / at(rel, 0, col) - 1)


def neck_dashpot(t):
    """c_t = pi eta x of the viscous layer's mean neck at t, eta = f_a tau_s / (pi r_p^2)"""
    eta = 2.19e-7 * 666.0 / (math.pi * 1.5e-6 ** 2)
    return math.pi * eta * at(VISC, t, "neck_radius_m")


MASS = 2 * 100.0 * (0.005 / math.pi) ** 2    # the parameter set's mass: t_c = pi sqrt(m / (2 k1))
rows(L, *[viscous_row(label, run, t) for label, run in VRUNS.items() for t in (20, 60, 120, 180)])
claims(
    L,
    ("about [[35]] N s/m for sliding at the 180 s neck", lambda: neck_dashpot(180)),
    ("An explicit dashpot that large needs c Δt/m ≪ 1 and is [[14]] at dt = 2e-4 s ([[35]] at the\n"
     "  default 5e-4 s)", lambda: neck_dashpot(180) * 2e-4 / MASS,
     lambda: neck_dashpot(180) * default_of(IN_SINTER, "dt") / MASS),
    ("Its relaxation times are about [[1.2]] s (sliding)", lambda: neck_dashpot(180) / 28.57),
    ("and [[12]] s (rolling)", lambda: 2.35619449 * 2.19e-7 * 666.0 / (math.pi * 1.5e-6 ** 2)
     / (4 / 3 * 4.377e6 / (2 * (1 - 0.25)))),
    ("By 180 s the film has lost [[14.95]] % of its thickness, against [[11.57]] % with",
     lambda: -100 * vis("layer_n1_viscous", 180, "thickness_change"),
     lambda: -100 * vis("layer_n1_substrate", 180, "thickness_change")),
    ("friction and [[19.38]] % without resistance; its solid fraction (spheres less their lenses "
     "and wall caps, over the layer's volume) has risen from [[0.564]] to [[0.646]], against "
     "[[0.621]] and [[0.676]], and its coordination to [[5.74]], against [[5.58]] and [[6.75]].",
     lambda: -100 * vis("layer_n1_frictionless", 180, "thickness_change"),
     lambda: at(VISC, 0, "solid_fraction"), lambda: at(VISC, 180, "solid_fraction"),
     lambda: at(N1_SUB, 180, "solid_fraction"), lambda: at(N1_FL, 180, "solid_fraction"),
     lambda: at(VISC, 180, "coordination"), lambda: at(N1_SUB, 180, "coordination"),
     lambda: at(N1_FL, 180, "coordination")),
    ("Its particles rearranged least: non-affine displacement [[0.189]] mean radii, against "
     "[[0.356]] with friction and [[0.364]] without resistance. Its necks hold: [[119]] contacts",
     lambda: vis("layer_n1_viscous", 180, "nonaffine_over_r"),
     lambda: vis("layer_n1_substrate", 180, "nonaffine_over_r"),
     lambda: vis("layer_n1_frictionless", 180, "nonaffine_over_r"),
     lambda: vis("layer_n1_viscous", 180, "contacts_lost")),
    ("lost, against [[353]] that the tension", lambda: vis("layer_n1_substrate", 180, "contacts_lost")),
    ("δ_p grows at [[0.789]] of the free pair's rate at 20 s (friction: [[0.688]]), with mean "
     "f_ep/f_a [[0.762]] against [[0.700]], as many contacts in tension ([[81]] %) and a lower "
     "in-plane stress ([[8.0]] against [[9.6]] kPa).",
     lambda: vis("layer_n1_viscous", 20, "dp_over_free"), lambda: vis("layer_n1_substrate", 20, "dp_over_free"),
     lambda: vis("layer_n1_viscous", 20, "fep_over_fa"), lambda: vis("layer_n1_substrate", 20, "fep_over_fa"),
     lambda: 100 * vis("layer_n1_viscous", 20, "tension_share"),
     lambda: vis("layer_n1_viscous", 20, "stress_inplane_pa") / 1e3,
     lambda: vis("layer_n1_substrate", 20, "stress_inplane_pa") / 1e3),
    ("with φ = 0.35 instead of 0.2, the film loses [[18.73]] % instead of [[14.95]] %. The cap "
     "stops [[29]] % of the contacts by 180 s at φ = 0.2 and [[1]] % at φ = 0.35; before 120 s "
     "it hardly acts (−[[12.68]] % and −[[13.07]] %).",
     lambda: -100 * vis("layer_n1_viscous_phi0.35", 180, "thickness_change"),
     lambda: -100 * vis("layer_n1_viscous", 180, "thickness_change"),
     lambda: 100 * vis("layer_n1_viscous", 180, "full_share"),
     lambda: 100 * vis("layer_n1_viscous_phi0.35", 180, "full_share"),
     lambda: -100 * vis("layer_n1_viscous", 120, "thickness_change"),
     lambda: -100 * vis("layer_n1_viscous_phi0.35", 120, "thickness_change")),
    ("the held contacts sinter at [[0.615]] of the free pair's rate by 180 s, with [[88]] % of them "
     "in tension (mean f_ep/f_a [[0.585]], in-plane tension [[18.4]] kPa).",
     lambda: vis("layer_n1_viscous_phi0.35", 180, "dp_over_free"),
     lambda: 100 * vis("layer_n1_viscous_phi0.35", 180, "tension_share"),
     lambda: vis("layer_n1_viscous_phi0.35", 180, "fep_over_fa"),
     lambda: vis("layer_n1_viscous_phi0.35", 180, "stress_inplane_pa") / 1e3),
    ("φ = 0.35 loses [[34.37]] % of its volume by 180 s (thickness −[[15.03]] %, width −[[12.11]] %,",
     lambda: -volume_change(FREE35, 180), lambda: -pct_change(FREE35, 180, "thickness_m"),
     lambda: -pct_change(FREE35, 180, "box_width_m")),
    ("Held, it densifies by [[18.73]] %", lambda: -100 * vis("layer_n1_viscous_phi0.35", 180, "thickness_change")),
    ("same up to 120 s ([[0.914]] of Frenkel) and at [[0.875]] at 180 s",
     lambda: at(FREE35, 120, "x_over_rp") / frenkel(120), lambda: at(FREE35, 180, "x_over_rp") / frenkel(180)),
    ("lag. The layer then loses [[34.37]] % of its volume instead of [[26.54]] %, and its solid fraction "
     "(spheres less their lenses) reaches [[0.791]] (sphere-volume fraction [[0.859]]).",
     lambda: -volume_change(FREE35, 180), lambda: -volume_change(N1, 180),
     lambda: at(FREE35, 180, "solid_fraction"), lambda: at(FREE35, 180, "sphere_volume_fraction")),
    ("(d) is a rerun of the `substrate` set-up, equal to its reference file in every figure",
     ),
)

rows(
    L,
    *[controls_row(label, t) for label, t in
      [("(d) substrate", 20), ("(d) substrate", 60), ("(d) substrate", 120), ("(d) substrate", 180),
       ("(b) frictionless", 20), ("(b) frictionless", 60), ("(a) stress-free", 20), ("(a) stress-free", 60),
       ("(c) free (default)", 20), ("(c) free (default)", 60), ("(c) free (default)", 120),
       ("(c) free (default)", 180)]],
    ("| 2 s (default) |", *[(lambda t=t: over_frenkel(N1, t)) for t in (20, 60, 120, 180)],
     *[(lambda t=t: layer(N1, t, "stress_inplane_pa")) for t in (20, 60, 120, 180)]),
    ("| 0.5 s |", None, *[(lambda t=t: over_frenkel(T05, t)) for t in (60, 120, 180)],
     None, *[(lambda t=t: at(T05, t, "stress_inplane_pa")) for t in (60, 120, 180)]),
    ("| 2 s, with friction (a) |", *[(lambda t=t: ctl("layer_n1_stress-free", t, "x_over_frenkel")) for t in (20, 60)],
     *[(lambda t=t: ctl("layer_n1_stress-free", t, "stress_inplane_pa")) for t in (20, 60)]),
    ("| 0.5 s, with friction (a) |", None, lambda: over_frenkel(SF05, 60), None,
     lambda: at(SF05, 60, "stress_inplane_pa")),
    ("| (d) held film |", *[(lambda t=t: 100 * (1 - ctl("layer_n1_substrate", t, "x_over_frenkel"))) for t in (20, 60)]),
    ("| (b) friction removed |", *[(lambda t=t: 100 * (1 - ctl("layer_n1_frictionless", t, "x_over_frenkel")))
                                   for t in (20, 60)]),
    ("| (a) lateral constraint removed |", *[(lambda t=t: 100 * (1 - ctl("layer_n1_stress-free", t, "x_over_frenkel")))
                                             for t in (20, 60)]),
    ("| (c) both removed |", *[(lambda t=t: 100 * (1 - ctl("layer_n1", t, "x_over_frenkel"))) for t in (20, 60)]),
    ("| mean x/r_p |", *[(lambda t=t: layer(N1, t, "x_over_rp")) for t in (20, 60, 120, 180)]),
    ("| Frenkel sqrt(t/τ_s) |", *[(lambda t=t: frenkel(t)) for t in (20, 60, 120, 180)]),
    ("| **ratio sim / Frenkel** |", *[(lambda t=t: over_frenkel(N1, t)) for t in (20, 60, 120, 180)]),
    ("| ratio at the default dt = 5e-4 s |", *[(lambda t=t: over_frenkel(DEF_CSV, t)) for t in (20, 60, 120, 180)]),
    ("| film held by its substrate (d) |", *[(lambda t=t: ctl("layer_n1_substrate", t, "x_over_frenkel"))
                                             for t in (20, 60, 120, 180)]),
    ("| free: n = 3 / n = 1 |", None, None, None,
     *[f for t in (60, 120, 180) for f in (lambda t=t: at(N3, t, "x_over_rp"), lambda t=t: at(N1, t, "x_over_rp"),
                                            lambda t=t: 100 * (at(N3, t, "x_over_rp") / at(N1, t, "x_over_rp") - 1))]),
    ("| held film: n = 3 / n = 1 |", None, None, None,
     *[f for t in (60, 120, 180) for f in (lambda t=t: at(N3S, t, "x_over_rp"), lambda t=t: at(SUB, t, "x_over_rp"),
                                            lambda t=t: 100 * (at(N3S, t, "x_over_rp") / at(SUB, t, "x_over_rp") - 1))]),
    ("| n = 1 |", *[(lambda t=t: layer(N1, t, "x_over_rp")) for t in (10, 20, 30, 60, 90, 120, 180)]),
    ("| n = 3 |", None, None, *[(lambda t=t: at(N3, t, "x_over_rp")) for t in (30, 60, 90, 120, 180)]),
    ("| combined |", *[(lambda t=t: layer(COMB, t, "x_over_rp")) for t in (10, 20, 30, 60, 90, 120, 180)]),
    ("| combined, growing |", *[(lambda t=t: grown(GROW, t)) for t in (10, 20, 30, 60, 90, 120, 180)]),
    ("| combined ÷ Frenkel |", *[(lambda t=t: over_frenkel(COMB, t)) for t in (10, 20, 30, 60, 90, 120, 180)]),
    ("| growing ÷ Frenkel |", *[(lambda t=t: grown(GROW, t) / frenkel(t)) for t in (10, 20, 30, 60, 90, 120, 180)]),
    ("| growing ÷ modified Frenkel |", *[(lambda t=t: grown(GROW, t) / modified_frenkel(t))
                                         for t in (10, 20, 30, 60, 90, 120, 180)]),
)

# heating (examples/heating)
H = "examples/heating/README.md"
K = 273.15
SMALL = HEAT + "small/"
WLF = None


def wlf_constants():
    global WLF
    if WLF is None:
        WLF = wlf.potentials(path("potentials/ps_110C_r1.5um.lmp"))
    return WLF


def inv_shift(T_C):
    w = wlf_constants()
    return float(wlf.inverse_shift(T_C + K, w["ps_Tref"], w["ps_C1"], w["ps_C2"]))


def tau_s(T_C):
    return wlf_constants()["ps_tau1"] / inv_shift(T_C)


def t_eq(T_hold, part, hold=20.0, T_start=90.0):
    """equivalent time at 110 C of a part (ramp, hold, quench) of the protocol"""
    p = wlf.Protocol(T_start + K, T_hold + K, hold, wlf=wlf_constants())
    marks = {"ramp": (0.0, p.t_ramp), "hold": (p.t_ramp, p.t_q), "quench": (p.t_q, p.t_end),
             "to quench": (0.0, p.t_q)}
    a, b = marks[part]
    return p.equivalent_time(b) - p.equivalent_time(a)


def series(T, hold, col):
    return value(SERIES, col, T_hold_C=T, hold_s=hold)


def series_row(T, hold):
    cols = ["t_eq_110C_s", "x_over_rp", "x_over_rp_110C_at_t_eq", "deltap_over_rp",
            "thickness_change_pct", "thickness_change_pct_110C_at_t_eq", "sphere_volume_fraction",
            "coordination"]
    figs = [(lambda c=c: series(T, hold, c)) for c in cols]
    if T == 110 and hold == 180:    # no isothermal layer beyond 180 s: "(beyond its 180 s)"
        figs[2] = None
        del figs[5]
    return (f"| {T} | {hold} |", *figs)


def small(case):
    return SMALL + f"small_{case}.csv"


def small_lag(case, t, col="T_mean_C"):
    return at(small(case), t, "T_stage_C") - at(small(case), t, col)


def last(rel, col):
    return column(rel, col)[-1]


def small_row(label, case):
    rel = small(case)
    return (f"| {label} |",
            lambda: small_lag(case, 20), lambda: small_lag(case, 80),
            lambda: small_lag(case, 20, "T_top_C"), lambda: small_lag(case, 80, "T_top_C"),
            lambda: last(rel, "x_over_rp"), lambda: last(rel, "deltap_over_rp"),
            lambda: 100 * (last(rel, "thickness_m") / column(rel, "thickness_m")[0] - 1))


def shortfall(case):
    """how far delta_p of a conduction run falls short of the stage mode's (%)"""
    return 100 * (1 - last(small(case), "deltap_over_rp") / last(small("stage"), "deltap_over_rp"))


START70 = HEAT + "heating_T110_hold20_start70.csv"
HOLD20 = HEAT + "heating_T110_hold20.csv"


def series_protocol():
    """the simulated time of the series' five cases (s), from the references' CSVs"""
    return sum(last(HEAT + f"heating_T{T}.csv", "t_s") for T in (90, 95, 100, 105, 110))


def series_branches():
    """the simulated time of their ten quench branches (s): each from its hold to 50 C"""
    return sum(last(HEAT + f"heating_T{T}_hold{h}.csv", "t_s") - column(HEAT + f"heating_T{T}_hold{h}.csv", "t_s")[0]
               for T in (90, 95, 100, 105, 110) for h in (20, 60))


def heat_case(run, col):
    """the 100 C case timed against the build before, one invocation (bench/reference)"""
    return value("bench/reference/heating_case_22Dec26.csv", col, run=run)


HEAT_PROTO = "bench/reference/heating_protocol_callgrind_22Dec26.csv"


def protocol_ir(case, times):
    """instructions of a shortened heating run with in.heating's protocol times as formulas or numbers"""
    return value(HEAT_PROTO, "instructions_in_Verlet_run", case=case, times=times)


def series_wall():
    """series.sh's wall time for its cases at the default step (s)"""
    return float(logged(SERIES_DT + "series_run.txt", r"^\[series\] cases: (\d+) s wall time"))


def series_dt_change():
    """the largest change (%) of the series' table at the default step against the references'"""
    cols = ("x_over_rp", "deltap_over_rp", "coordination", "sphere_volume_fraction")
    ref = {(r["T_hold_C"], r["hold_s"]): r for r in table(SERIES)}
    worst = 0.0
    for r in table(SERIES_DT + "series.csv"):
        old = ref[(r["T_hold_C"], r["hold_s"])]
        worst = max([worst] + [100 * abs(num(r[c]) / num(old[c]) - 1) for c in cols]
                    + [100 * abs((100 + num(r["thickness_change_pct"])) / (100 + num(old["thickness_change_pct"])) - 1)])
    return worst


def on_reaching(rel, T_C, col):
    ts = column(rel, "T_stage_C")
    return column(rel, col)[ts.index(T_C)]


claims(
    H,
    ("`log.22Dec26.heating_T100.g++.1` is the log of the 100 °C case at the default step:\n[[0.46]] million steps "
     "in [[5.5]] min of loop time on one rank", lambda: steps(LOG_HEAT) / 1e6,
     lambda: minutes(loop_time(LOG_HEAT))),
    ("the 110 °C case has [[0.54]]\nmillion", lambda: last(SERIES_DT + "heating_T110_dt5e-4.csv", "t_s")
     / default_of(IN_HEATING, "dt") / 1e6),
    ("At the default step the series is [[2.5]] million steps of 2178 particles\n([[1152]] s of protocol in the "
     "five cases and [[104]] s in their quench branches)",
     lambda: (series_protocol() + series_branches()) / default_of(IN_HEATING, "dt") / 1e6,
     lambda: series_protocol(), lambda: series_branches()),
    ("`series.sh` took [[1049]] s for its cases, [[17.5]] min", lambda: series_wall(),
     lambda: minutes(series_wall())),
    ("moves by\nless than [[0.4]] % from the references' `series.csv`",
     lambda: math.ceil(10 * series_dt_change()) / 10),
    ("The 100 °C case ran at [[1386]] steps/s on its rank", lambda: steps(LOG_HEAT) / loop_time(LOG_HEAT)),
    ("with its two branches took [[351]] s of loop time on one rank, and [[916]] s with the build of\n"
     "877c808 at its default step of 2e-4 s: [[0.383]] of the time ([[0.958]] per step).",
     lambda: heat_case("after", "loop_s"), lambda: heat_case("before", "loop_s"),
     lambda: heat_case("after", "loop_s") / heat_case("before", "loop_s"),
     lambda: heat_case("after", "loop_s") / heat_case("after", "steps")
     / (heat_case("before", "loop_s") / heat_case("before", "steps"))),
    ("So the ramp adds [[8.5]] s at 110 °C, [[43]] % of a 20 s hold, and the quench [[2]] %.",
     lambda: t_eq(110, "ramp"), lambda: 100 * t_eq(110, "ramp") / 20.0,
     lambda: 100 * t_eq(110, "quench") / 20.0),
    ("a_T) from 50 to 90 °C = [[7.6e-6]] s at 110 °C, [[3e-7]] of the 110 °C case's [[28.9]] s",
     lambda: wlf.Protocol(323.15, 363.15, 0.0, wlf=wlf_constants()).equivalent_time(160.0),
     lambda: wlf.Protocol(323.15, 363.15, 0.0, wlf=wlf_constants()).equivalent_time(160.0)
     / series(110, 20, "t_eq_110C_s"),
     lambda: series(110, 20, "t_eq_110C_s")),
    ("Its δ_p/r_p on reaching 90 °C is [[1.1e-8]], [[3e-7]] of its final [[0.0426]]: no sintering is lost "
     "below 90 °C.", lambda: on_reaching(START70, 90.0, "deltap_over_rp"),
     lambda: on_reaching(START70, 90.0, "deltap_over_rp") / last(START70, "deltap_over_rp"),
     lambda: last(START70, "deltap_over_rp")),
    ("The quenched layer differs from the 90 °C start by +[[0.65]] % in x/r_p ([[0.2069]] against [[0.2056]]) "
     "and +[[1.2]] % in δ_p/r_p.",
     lambda: 100 * (last(START70, "x_over_rp") / last(HOLD20, "x_over_rp") - 1),
     lambda: last(START70, "x_over_rp"), lambda: last(HOLD20, "x_over_rp"),
     lambda: 100 * (last(START70, "deltap_over_rp") / last(HOLD20, "deltap_over_rp") - 1)),
    ("adhesion pulled [[680]] more contacts shut ([[5813]] at 90 °C against [[5133]]), and they then sintered "
     "too ([[6352]] contacts against [[6297]] at the end).",
     lambda: on_reaching(START70, 90.0, "contacts") - at(N1, 0, "contacts"),
     lambda: on_reaching(START70, 90.0, "contacts"), lambda: at(N1, 0, "contacts"),
     lambda: last(START70, "contacts"), lambda: last(HOLD20, "contacts")),
    ("δ_p/r_p grows by [[1.5]] % after the 20 s hold ([[0.04147]] → [[0.04208]]). The equivalent times "
     "predict that: [[0.43]] s of [[28.5]] s.",
     lambda: 100 * (last(HOLD20, "deltap_over_rp") / column(HOLD20, "deltap_over_rp")[0] - 1),
     lambda: column(HOLD20, "deltap_over_rp")[0], lambda: last(HOLD20, "deltap_over_rp"),
     lambda: t_eq(110, "quench"), lambda: t_eq(110, "to quench")),
    ("short against the ramp: [[0.523]] / [[0.156]] = [[3.35]] for S = 100 / 30.",
     lambda: small_lag("conduction_S100", 20), lambda: small_lag("conduction_S30", 20),
     lambda: small_lag("conduction_S100", 20) / small_lag("conduction_S30", 20)),
    ("Its δ_p falls short of the stage mode by [[0.8]] % at S = 30 and [[2.4]] % at S = 100",
     lambda: shortfall("conduction_S30"), lambda: shortfall("conduction_S100")),
    ("At 90 and 95 °C the layer does not sinter: δ_p/r_p < 1e-5 after 180 s, since τ_s is [[3.4e8]] and "
     "[[4.3e6]] s there. At 100 °C a 180 s hold sinters as much as [[1]] s at 110 °C. At 105 °C it is [[17]] s, "
     "and at 110 °C [[189]] s.", lambda: tau_s(90), lambda: tau_s(95), lambda: series(100, 180, "t_eq_110C_s"),
     lambda: series(105, 180, "t_eq_110C_s"), lambda: series(110, 180, "t_eq_110C_s")),
    ("Where the layer sinters, the two agree to within [[0.5]]–[[3.6]] %",
     lambda: min(abs(100 * (series(T, h, "x_over_rp") / series(T, h, "x_over_rp_110C_at_t_eq") - 1))
                 for T in (105, 110) for h in (20, 60, 180) if (T, h) != (110, 180)),
     lambda: max(abs(100 * (series(T, h, "x_over_rp") / series(T, h, "x_over_rp_110C_at_t_eq") - 1))
                 for T in (105, 110) for h in (20, 60, 180) if (T, h) != (110, 180))),
    ("Below 100 °C x/r_p still rises, from [[0.0348]] to [[0.038]], with no sintering.",
     lambda: series(90, 20, "x_over_rp_110C_at_t_eq"), lambda: series(90, 180, "x_over_rp")),
    ("(coordination [[4.71]] → [[5.6]] over the 180 s at 90 °C)",
     lambda: at(HEAT + "heating_T90.csv", 0, "coordination"), lambda: series(90, 180, "coordination")),
    ("The simulated layer loses at most [[11.1]] % (110 °C, 180 s), [[6.3]] % after 60 s, and nothing below "
     "100 °C.", lambda: -series(110, 180, "thickness_change_pct"), lambda: -series(110, 60, "thickness_change_pct")),
    ("the film held by its substrate is [[11.57]] % thinner and the free one [[11.65]] %.",
     lambda: -100 * ctl("layer_n1_substrate", 180, "thickness_change"),
     lambda: -100 * ctl("layer_n1", 180, "thickness_change")),
)
rows(
    H,
    ("| 1/a_T (rate / rate at 110 °C) |", *[(lambda T=T: inv_shift(T)) for T in (90, 95, 100, 105, 110)]),
    ("| τ_s (s) |", *[(lambda T=T: tau_s(T)) for T in (90, 95, 100, 105, 110)]),
    *[(f"| {T} °C |", lambda T=T: t_eq(T, "ramp"), lambda T=T: t_eq(T, "hold"),
       lambda T=T: t_eq(T, "hold", hold=180.0), lambda T=T: t_eq(T, "quench")) for T in (110, 105, 100, 95)],
    ("| stage |", lambda: small_lag("stage", 20), lambda: small_lag("stage", 20, "T_top_C"),
     *small_row("stage", "stage")[5:]),
    *[small_row(f"conduction, S = {label}", f"conduction_S{S}")
      for label, S in (("30", 30), ("100", 100), ("1000", 1000), ("10 000", 10000))],
    *[series_row(T, h) for T in (90, 95, 100, 105, 110) for h in (20, 60, 180)],
)

# radii that grow and the limit from volume at 110 C (reference/volume/)
HVOL = HEAT + "volume/"
HVOL_SERIES = HVOL + "series.csv"
HVOL_RUN = HVOL + "heating_T110_growth_volume.csv"
LOG_HVOL = "examples/heating/log.18Dec26.heating_T110_growth_volume.g++.1"


def vseries(hold, col):
    return value(HVOL_SERIES, col, T_hold_C=110, hold_s=hold)


def volume_series_row(label, rel, hold, solid):
    figs = [lambda: value(rel, "x_over_rp", T_hold_C=110, hold_s=hold)]
    if hold != 180:    # no isothermal layer beyond 180 s: an empty cell
        figs.append(lambda: value(rel, "x_over_rp_110C_at_t_eq", T_hold_C=110, hold_s=hold))
    figs += [lambda: value(rel, "deltap_over_rp", T_hold_C=110, hold_s=hold),
             lambda: value(rel, "thickness_change_pct", T_hold_C=110, hold_s=hold)]
    if solid:
        figs.append(lambda: value(rel, "solid_fraction", T_hold_C=110, hold_s=hold))
    figs.append(lambda: value(rel, "coordination", T_hold_C=110, hold_s=hold))
    return (f"| {label} | {hold} |", *figs)


def tts(rel, hold):
    """how far the heated layer's x/r_p lies above the isothermal one at t_eq (%)"""
    return 100 * (value(rel, "x_over_rp", T_hold_C=110, hold_s=hold)
                  / value(rel, "x_over_rp_110C_at_t_eq", T_hold_C=110, hold_s=hold) - 1)


def growth_over_capped(hold):
    return 100 * (vseries(hold, "x_over_rp") / series(110, hold, "x_over_rp") - 1)


rows(
    H,
    *[volume_series_row(label, rel, h, solid) for h in (20, 60, 180)
      for label, rel, solid in (("φ = 0.2 (the series)", SERIES, False),
                                ("growth, volume rule", HVOL_SERIES, True))],
)
claims(
    H,
    ("[[1.36]] million steps in [[62]] min of loop time on one rank", lambda: steps(LOG_HVOL) / 1e6,
     lambda: minutes(loop_time(LOG_HVOL))),
    ("x/r_p over the grown radius [[0.6]] and [[1.1]] % lower",
     lambda: -growth_over_capped(20), lambda: -growth_over_capped(60)),
    ("(δ_p/r_p [[0.2279]] against the capped [[0.1815]]) and the neck is [[10.6]] % larger; the fullest cell is "
     "at V0/V_cell = [[0.939]] and no particle is full",
     lambda: vseries(180, "deltap_over_rp"), lambda: series(110, 180, "deltap_over_rp"),
     lambda: growth_over_capped(180), lambda: last(HVOL + "heating_T110_growth_volume_volume.csv", "cell_fraction_max")),
    ("the heated layer's x/r_p is [[1.9]] and [[0.6]] % above the isothermal layer of the same law at t_eq (20 "
     "and 60 s holds), as for the capped series ([[2.0]] and [[0.8]] %).",
     lambda: tts(HVOL_SERIES, 20), lambda: tts(HVOL_SERIES, 60), lambda: tts(SERIES, 20), lambda: tts(SERIES, 60)),
    ("The free layer loses [[11.63]] % of its thickness ([[11.09]] % with the cap) and [[9.69]] % of its width",
     lambda: -vseries(180, "thickness_change_pct"), lambda: -series(110, 180, "thickness_change_pct"),
     lambda: -100 * (last(HVOL_RUN, "box_width_m") / column(HVOL_RUN, "box_width_m")[0] - 1)),
    ("(δ_p/r_p [[0.1815]] of 0.2 at its end)", lambda: series(110, 180, "deltap_over_rp")),
    ("Their contacts stay below δ_p/r_p = [[0.0252]] (105 °C, 180 s)", lambda: series(105, 180, "deltap_over_rp")),
    ("(the radius growth of necks of x/r_p ≤ [[0.16]])", lambda: series(105, 180, "x_over_rp")),
)

# indentation (examples/indentation)
I = "examples/indentation/README.md"
IREF = "examples/indentation/reference/"
CASES = IREF + "convergence/cases.csv"
LOAD02 = IREF + "load_0.2mN/indentation.csv"
HOT = IREF + "hot/indentation.csv"
LOG_HOT = IREF + "hot/log.15Dec26.indent_ts180.g++.2"
COMBI = IREF + "combined/"


def ind(rel, t, col, tcol="t_s_s"):
    return value(rel, col, **{tcol: t})


def z_s(t):
    """the top surface of a force-depth file's header (µm)"""
    return comment(IREF + f"ts{t}_fd.txt", r"z_s = ([0-9.e+-]+) m") * 1e6


def main_row(t):
    figs = [lambda: z_s(t), lambda: ind(INDENT, t, "P_max_N") * 1e6, lambda: ind(INDENT, t, "h_max_m") * 1e6,
            lambda: ind(INDENT, t, "h_r_m") * 1e6, lambda: ind(INDENT, t, "recovered"), None,
            lambda: ind(INDENT, t, "S_N_per_m"), lambda: ind(INDENT, t, "E_red_Pa") / 1e6,
            lambda: ind(INDENT, t, "E_red_over_ref")]
    if t == 0:    # gave way: the force held is the hold target, no fit
        figs = [figs[0], None, figs[2], figs[3], figs[4], None]
    return (f"| {t} | ", *figs)


def case(name, t, col):
    return value(CASES, col, case=name, t_s_s=t)


def case_row(label, name):
    e = lambda t: case(name, t, "E_red_Pa") / 1e6  # noqa: E731
    figs = [lambda: e(20), None, lambda: e(180), None, lambda: e(180) / e(20),
            lambda: case(name, 20, "recovered"), lambda: case(name, 180, "recovered")]
    if name != "base":    # the change against the series, in %
        figs[1] = lambda: 100 * (e(20) / case("base", 20, "E_red_Pa") * 1e6 - 1)
        figs[3] = lambda: 100 * (e(180) / case("base", 180, "E_red_Pa") * 1e6 - 1)
    else:
        figs = [figs[0], figs[2], figs[4], figs[5], figs[6]]
    return (label, *figs)


def control_row(label, name):
    return (label, lambda: case(name, 60, "h_max_m") * 1e6, lambda: case(name, 60, "recovered"),
            lambda: case(name, 60, "E_red_Pa") / 1e6)


def site(name, t):
    """E_red (MPa) of a site of the n = 1 series (the centre: the series itself)"""
    return (ind(INDENT, t, "E_red_Pa") if name == "centre" else case(name, t, "E_red_Pa")) / 1e6


def comb(name, t, col="E_red_Pa"):
    return ind(COMBI + f"indentation_{name}.csv", t, col)


def comb_e(name, t):
    return comb(name, t) / 1e6


SITES1 = ("centre", "site_x", "site_y")
SITESC = ("centre", "site_x", "site_y")


def mean(xs):
    xs = list(xs)
    return sum(xs) / len(xs)


claims(
    I,
    ("(t_s = 60 s: [[90]] s of loop time on 2 ranks, `log.15Dec26.indent_ts60.g++.2`)",
     lambda: loop_time(LOG_INDENT)),
    ("(t_s = 180 s: [[19]] s of loop time on 2 ranks,", lambda: loop_time(LOG_HOT)),
    ("The power-law exponent of the fits is m = [[1.2]]–[[1.4]] from 40 s on ([[4.9]] at 20 s).",
     lambda: min(ind(INDENT, t, "m") for t in (40, 60, 90, 120, 180)),
     lambda: max(ind(INDENT, t, "m") for t in (40, 60, 90, 120, 180)), lambda: ind(INDENT, 20, "m")),
    ("| E_red(180 s) / E_red(20 s) | **[[1.69]]** at the centre, [[1.46]]–[[2.06]] over three sites (the 110 °C "
     "law: [[1.31]]) | up to 6 |", lambda: ind(INDENT, 180, "E_red_over_ref"),
     lambda: site("site_x", 180) / site("site_x", 20), lambda: site("site_y", 180) / site("site_y", 20),
     lambda: ind(HOT, 180, "E_red_over_first")),
    ("| recovered fraction after 60 s | **[[0.32]]** |", lambda: ind(INDENT, 60, "recovered")),
    ("| E_red | [[159]]–[[273]] MPa | – |",
     lambda: min(ind(INDENT, t, "E_red_Pa") for t in (20, 40, 60, 90, 120, 180)) / 1e6,
     lambda: max(ind(INDENT, t, "E_red_Pa") for t in (20, 40, 60, 90, 120, 180)) / 1e6),
    ("(E_red [[162]] → [[273]] MPa against [[42]] → [[55]] MPa; ×[[1.69]] against ×[[1.31]])",
     lambda: ind(INDENT, 20, "E_red_Pa") / 1e6, lambda: ind(INDENT, 180, "E_red_Pa") / 1e6,
     lambda: ind(HOT, 20, "E_red_Pa") / 1e6, lambda: ind(HOT, 180, "E_red_Pa") / 1e6,
     lambda: ind(INDENT, 180, "E_red_over_ref"), lambda: ind(HOT, 180, "E_red_over_first")),
    ("the ratio is [[1.5]]–[[2.1]], not 4–8, and the 60 s film recovers [[32]] % of its depth",
     lambda: site("site_x", 180) / site("site_x", 20), lambda: site("site_y", 180) / site("site_y", 20),
     lambda: 100 * ind(INDENT, 60, "recovered")),
    ("the layer recovers [[97]] % of its depth at 20 s and at 180 s, and E_red rises from [[94.2]] to [[219.8]] "
     "MPa: a ratio of **[[2.33]]**.",
     lambda: 100 * case("elastic_20_180", 20, "recovered"),
     lambda: case("elastic_20_180", 20, "E_red_Pa") / 1e6, lambda: case("elastic_20_180", 180, "E_red_Pa") / 1e6,
     lambda: case("elastic_20_180", 180, "E_red_Pa") / case("elastic_20_180", 20, "E_red_Pa")),
    ("The ratio rises from [[1.69]] to [[2.76]] as the load falls five-fold",
     lambda: ind(INDENT, 180, "E_red_over_ref"), lambda: ind(LOAD02, 180, "E_red_over_ref")),
    ("over three sites of the same layer it is [[162]]–[[206]] MPa at 20 s and [[256]]–[[423]] MPa at 180 s, and "
     "the ratio [[1.46]]–[[2.06]] ([[1.75]] for the means of the three sites).",
     lambda: min(site(n, 20) for n in SITES1), lambda: max(site(n, 20) for n in SITES1),
     lambda: min(site(n, 180) for n in SITES1), lambda: max(site(n, 180) for n in SITES1),
     lambda: site("site_x", 180) / site("site_x", 20), lambda: site("site_y", 180) / site("site_y", 20),
     lambda: mean(site(n, 180) for n in SITES1) / mean(site(n, 20) for n in SITES1)),
    ("gives [[260]] and [[467]] MPa (ratio [[1.80]])",
     lambda: case("box_60um", 20, "E_red_Pa") / 1e6, lambda: case("box_60um", 180, "E_red_Pa") / 1e6,
     lambda: case("box_60um", 180, "E_red_Pa") / case("box_60um", 20, "E_red_Pa")),
    ("The recovered fraction is steadier: [[0.21]]–[[0.25]] at 20 s and [[0.38]]–[[0.46]] at 180 s.",
     lambda: min(case(n, 20, "recovered") for n in ("base", "site_x", "site_y")),
     lambda: max(case(n, 20, "recovered") for n in ("base", "site_x", "site_y")),
     lambda: min(case(n, 180, "recovered") for n in ("base", "site_x", "site_y")),
     lambda: max(case(n, 180, "recovered") for n in ("base", "site_x", "site_y"))),
    ("At the other t_s, m is [[3.4]]–[[7.6]].",
     lambda: min(ind(HOT, t, "m") for t in (20, 40, 90, 180)),
     lambda: max(ind(HOT, t, "m") for t in (20, 40, 90, 180))),
    ("The layer does harden: the force at 2 µm depth rises by [[2.5]] times ([[152]] to [[385]] µN)",
     lambda: ind(HOT, 180, "P_max_N") / ind(HOT, 20, "P_max_N"), lambda: ind(HOT, 20, "P_max_N") * 1e6,
     lambda: ind(HOT, 180, "P_max_N") * 1e6),
    ("- At 20 s the necks are 50 % larger, the tip goes [[19]] % less deep at 1 mN, but E_red is the same within "
     "the sites' scatter (means [[186]] against [[181]] MPa).",
     lambda: 100 * (1 - comb("centre", 20, "h_max_m") / ind(INDENT, 20, "h_max_m")),
     lambda: mean(comb_e(n, 20) for n in ("centre", "site_x", "site_y")),
     lambda: mean(site(n, 20) for n in SITES1)),
    ("- At 180 s E_red is lower at every site (means [[222]] against [[318]] MPa), and the tip goes deeper: "
     "E_red(t_s) rises by [[1.19]] (means) instead of [[1.75]].",
     lambda: mean(comb_e(n, 180) for n in ("centre", "site_x", "site_y")),
     lambda: mean(site(n, 180) for n in SITES1),
     lambda: mean(comb_e(n, 180) for n in ("centre", "site_x", "site_y"))
     / mean(comb_e(n, 20) for n in ("centre", "site_x", "site_y")),
     lambda: mean(site(n, 180) for n in SITES1) / mean(site(n, 20) for n in SITES1)),
    ("- Growth changes E_red by [[2]] %, −[[1]] % and +[[14]] % at 20, 60 and 120 s (one site)",
     lambda: 100 * (comb_e("growth_centre", 20) / comb_e("centre", 20) - 1),
     lambda: 100 * (1 - comb_e("growth_centre", 60) / comb_e("centre", 60)),
     lambda: 100 * (comb_e("growth_centre", 120) / comb_e("centre", 120) - 1)),
)
hot_row = lambda t: ((f"| {t} |", "### Results (t_s = 20–180 s, 2 µm depth"), None,  # noqa: E731
                     lambda: ind(HOT, t, "P_max_N") * 1e6, lambda: ind(HOT, t, "S_N_per_m"),
                     lambda: ind(HOT, t, "h_c_m") * 1e6, lambda: ind(HOT, t, "E_red_Pa") / 1e6,
                     lambda: ind(HOT, t, "E_red_over_first"))
load_row = lambda t: ((f"| {t} |", "At a fifth of the load"), None if t == 0 else  # noqa: E731
                      (lambda: ind(LOAD02, t, "P_max_N") * 1e6),
                      lambda: ind(LOAD02, t, "h_max_m") * 1e6, lambda: ind(LOAD02, t, "recovered"),
                      *([] if t == 0 else [lambda: ind(LOAD02, t, "E_red_Pa") / 1e6,
                                           lambda: ind(LOAD02, t, "E_red_over_ref")]))
rows(
    I,
    *[((f"| {t} |", "### Results (P_max = 1 mN"), *main_row(t)[1:]) for t in (0, 20, 40, 60, 90, 120, 180)],
    *[hot_row(t) for t in (20, 40, 60, 90, 120, 180)],
    *[load_row(t) for t in (0, 20, 60, 180)],
    case_row("| the series (200 µN/s, dt = 2e-4 s, τ = 0.05 s) |", "base"),
    case_row("| rate halved, 100 µN/s |", "rate_half"),
    case_row("| time step halved, 1e-4 s |", "dt_half"),
    case_row("| servo time halved, 0.025 s |", "servo_half"),
    case_row("| tip contacts 4 times stiffer (tip E = 12 GPa) |", "tip_E_x4"),
    case_row("| another site, 22.5 µm along x |", "site_x"),
    case_row("| another site, 22.5 µm along y |", "site_y"),
    case_row("| the paper's 60 µm layer (2178 particles, another packing) |", "box_60um"),
    control_row("| the model |", "base"),
    control_row("| no contact pressure limit (p_y → ∞) |", "no_yield_60"),
    control_row("| bonds never fail (σ_b → ∞: no breaking, shear or bending slip of a bond) |", "no_break_60"),
    control_row("| no bending stiffness (no *rolling neck*) |", "no_rolling_60"),
    control_row("| no pressure limit, and bonds never fail |", "elastic_60"),
    ("| kcrit = 16 k1 = 1600 N/m |", *[(lambda t=t: ind(IREF + "hot/indentation_kcrit1600.csv", t, "E_red_Pa") / 1e6)
                                      for t in (20, 180)],
     lambda: ind(IREF + "hot/indentation_kcrit1600.csv", 180, "E_red_over_first")),
    ("| φ = 0.1 |", *[(lambda t=t: ind(IREF + "hot/indentation_phi0.1.csv", t, "E_red_Pa") / 1e6) for t in (20, 180)],
     lambda: ind(IREF + "hot/indentation_phi0.1.csv", 180, "E_red_over_first")),
    ("| f_a × 2 = 4.38e-7 N |", *[(lambda t=t: ind(IREF + "hot/indentation_fa2.csv", t, "E_red_Pa") / 1e6)
                                        for t in (20, 180)],
     lambda: ind(IREF + "hot/indentation_fa2.csv", 180, "E_red_over_first")),
    ("| the same with the model's step (the table above) |", lambda: ind(HOT, 20, "E_red_Pa") / 1e6,
     lambda: ind(HOT, 180, "E_red_Pa") / 1e6, lambda: ind(HOT, 180, "E_red_over_first")),
    ("| n = 1, centre / x / y (the series, convergence table) |",
     *[(lambda n=n: site(n, 20)) for n in SITES1], lambda: site("centre", 60), lambda: site("centre", 120),
     *[(lambda n=n: site(n, 180)) for n in SITES1],
     *[(lambda n=n: site(n, 180) / site(n, 20)) for n in SITES1]),
    ("| combined, centre / x / y |", *[(lambda n=n: comb_e(n, 20)) for n in SITESC],
     lambda: comb_e("centre", 60), lambda: comb_e("centre", 120),
     *[(lambda n=n: comb_e(n, 180)) for n in SITESC],
     *[(lambda n=n: comb_e(n, 180) / comb_e(n, 20)) for n in SITESC]),
    ("| combined with growth, centre |", *[(lambda t=t: comb_e("growth_centre", t)) for t in (20, 60, 120)]),
    ("| depth at 1 mN (µm), n = 1 / combined, centre |",
     *[f for t in (20, 60, 120, 180) for f in (lambda t=t: ind(INDENT, t, "h_max_m") * 1e6,
                                               lambda t=t: comb("centre", t, "h_max_m") * 1e6)]),
)

# the size series (examples/size)
S = "examples/size/README.md"
SREF = "examples/size/reference/"
RADII = (0.25, 0.5, 0.75, 1.5, 2)
TEMPS = (90, 95, 100, 105, 110)


def sz(r, T, col, rel=SIZE):
    return value(rel, col, r_um=r, T_C=T)


def sp(T, r, col, rel=SPLIT):
    return value(rel, col, T_C=T, r_um=r)


def ered_row(r):
    figs = []
    for T in TEMPS:
        n = sz(r, T, "sites_carried")
        if n == 0:
            continue
        figs.append(lambda T=T: sz(r, T, "E_red_MPa"))
        if not math.isnan(sz(r, T, "E_red_sd_MPa")):
            figs.append(lambda T=T: sz(r, T, "E_red_sd_MPa"))
        figs.append(lambda T=T: sz(r, T, "sites_carried"))
    return ((f"| {r:g} µm |", "E_red after 60 s (MPa"), *figs)


def thinning(r):
    """thickness change from 90 to 110 C (%)"""
    return 100 * (sz(r, 110, "thickness_over_d") / sz(r, 90, "thickness_over_d") - 1)


def split_row(T, r):
    prefix = f"| {T} °C | {r:g} |" if r == 0.25 else f"| | {r:g} |"
    figs = [lambda: sp(T, r, "surface_area"), lambda: sp(T, r, "viscous_area"), lambda: sp(T, r, "ratio")]
    figs.append(None if T == 105 else (lambda: sp(T, r, "dp_surface_over_phi")))
    return ((prefix, f"| {T} °C | 0.25 |"), *figs)


def viscous_share(r):
    """the viscous part of the neck area at 110 C (%)"""
    return 100 * sp(110, r, "viscous_area") / sp(110, r, "x_total") ** 2


def exponent(col):
    """the power of r in a neck area at 105 C, from 0.25 to 2 um"""
    return math.log(sp(105, 2, col) / sp(105, 0.25, col)) / math.log(8.0)


# below T_g, films as the experiment's (run.sh --press capillary --cool-strain 4.5e-3 --heal
# --yield cavity) and the press alone
DRIED = SREF + "dried/"
DRIED_P = DRIED + "press_alone/"
DTEMPS = (90, 95, 100)


def dried_cells(r, rel):
    figs = []
    for T in DTEMPS:
        n = sz(r, T, "sites_carried", rel + "size.csv")
        if n == 0:
            continue
        figs.append(lambda T=T: sz(r, T, "E_red_MPa", rel + "size.csv"))
        if n > 1:
            figs.append(lambda T=T: sz(r, T, "E_red_sd_MPa", rel + "size.csv"))
        figs.append(lambda T=T: sz(r, T, "sites_carried", rel + "size.csv"))
    return figs


def carried(rel, temps=DTEMPS):
    return sum(sz(r, T, "sites_carried", rel) for r in RADII for T in temps)


def heating_start(r, rel):
    return value(rel + f"r{r:g}/T90.csv", "x_over_rp", t_s=0)


def logged(rel, pattern, group=1):
    with open(path(rel)) as f:
        return float(re.search(pattern, f.read(), re.M).group(group))


HEAL = r"^healing: tau_rep (\S+) s, largest healed fraction of a bond (\S+)"
COOL = r"^cooling on the substrate: strain \S+, bonded necks (\d+) before, (\d+) after"
rows(S, *[((f"| {r:g} µm |", "| r | 90 °C | 95 °C | 100 °C | 90 °C, pressed only"),
           *dried_cells(r, DRIED), *dried_cells(r, DRIED_P)) for r in RADII])
claims(
    S,
    ("[[43]] of the 45 sites did ([[42]] pressed only), against [[19]] of\n  45 in the poured series above",
     lambda: carried(DRIED + "size.csv"), lambda: carried(DRIED_P + "size.csv"), lambda: carried(SIZE)),
    ("At 90 °C E_red is [[104]] MPa at 0.25 µm, [[71]]–[[72]] MPa\n  at 0.5–0.75 µm and [[59]]–[[64]] MPa at 1.5–2 µm; "
     "at 100 °C [[339]], [[154]], [[68]], [[60]] and [[60]] MPa",
     lambda: sz(0.25, 90, "E_red_MPa", DRIED + "size.csv"),
     lambda: min(sz(r, 90, "E_red_MPa", DRIED + "size.csv") for r in (0.5, 0.75)),
     lambda: max(sz(r, 90, "E_red_MPa", DRIED + "size.csv") for r in (0.5, 0.75)),
     lambda: min(sz(r, 90, "E_red_MPa", DRIED + "size.csv") for r in (1.5, 2)),
     lambda: max(sz(r, 90, "E_red_MPa", DRIED + "size.csv") for r in (1.5, 2)),
     *[(lambda r=r: sz(r, 100, "E_red_MPa", DRIED + "size.csv")) for r in RADII]),
    ("12.9 γ/r with γ = 0.072 N/m ([[3.7]] MPa at 0.25 µm, [[0.46]] MPa at 2 µm;",
     lambda: logged(DRIED + "r0.25/log.deposit", r"^pressed: plate at \S+ Pa \(target (\S+) Pa\)") / 1e6,
     lambda: logged(DRIED + "r2/log.deposit", r"^pressed: plate at \S+ Pa \(target (\S+) Pa\)") / 1e6),
    ("at r ≤ 0.75 µm by a factor [[1.4]]–[[3.5]]",
     lambda: min(sz(r, T, "E_red_MPa", DRIED_P + "size.csv") / sz(r, T, "E_red_MPa", DRIED + "size.csv")
                 for r in (0.25, 0.5, 0.75) for T in DTEMPS),
     lambda: max(sz(r, T, "E_red_MPa", DRIED_P + "size.csv") / sz(r, T, "E_red_MPa", DRIED + "size.csv")
                 for r in (0.25, 0.5, 0.75) for T in DTEMPS)),
    ("x/r_p is [[0.164]] at 0.25 µm against [[0.073]] poured, [[0.040]] against [[0.037]] at 2 µm",
     lambda: heating_start(0.25, DRIED), lambda: heating_start(0.25, SREF),
     lambda: heating_start(2, DRIED), lambda: heating_start(2, SREF)),
    ("with δ_p/r_p = [[0.032]] and [[5.3e-4]] in the pressed deposits' logs",
     lambda: logged(DRIED + "r0.25/log.deposit", r"^deposited: .*mean delta_p/r_p (\S+),"),
     lambda: logged(DRIED + "r2/log.deposit", r"^deposited: .*mean delta_p/r_p (\S+),")),
    ("τ_rep is\n  [[6.4e7]] s at 90 °C and [[2.4e4]] s at 100 °C in these sets, and the strongest bond has\n  "
     "h = [[0.032]] and [[0.229]]", lambda: logged(DRIED + "r0.25/log.T90_site1", HEAL),
     lambda: logged(DRIED + "r0.25/log.T100_site1", HEAL), lambda: logged(DRIED + "r0.25/log.T90_site1", HEAL, 2),
     lambda: logged(DRIED + "r0.25/log.T100_site1", HEAL, 2)),
    ("[[2418]] → [[659]] at 0.25 µm and\n  [[2847]] → [[17]] at 2 µm, 90 °C",
     lambda: logged(DRIED + "r0.25/log.T90_site1", COOL), lambda: logged(DRIED + "r0.25/log.T90_site1", COOL, 2),
     lambda: logged(DRIED + "r2/log.T90_site1", COOL), lambda: logged(DRIED + "r2/log.T90_site1", COOL, 2)),
    ("E_red is [[56]]–[[64]] MPa with all four and [[51]]–[[64]] MPa pressed only\n  ([[111]] MPa at the one site",
     lambda: min(sz(r, T, "E_red_MPa", DRIED + "size.csv") for r in (1.5, 2) for T in DTEMPS),
     lambda: max(sz(r, T, "E_red_MPa", DRIED + "size.csv") for r in (1.5, 2) for T in DTEMPS),
     lambda: min(sz(r, T, "E_red_MPa", DRIED_P + "size.csv") for r in (1.5, 2) for T in DTEMPS if (r, T) != (1.5, 100)),
     lambda: max(sz(r, T, "E_red_MPa", DRIED_P + "size.csv") for r in (1.5, 2) for T in DTEMPS if (r, T) != (1.5, 100)),
     lambda: sz(1.5, 100, "E_red_MPa", DRIED_P + "size.csv")),
)


CONV = SREF + "convergence/"


def conv_row(label, size_rel, split_rel):
    figs = [lambda: sz(1.5, 105, "x_over_rp", size_rel), lambda: sz(1.5, 110, "x_over_rp", size_rel),
            lambda: sp(105, 1.5, "ratio", split_rel), lambda: sp(110, 1.5, "ratio", split_rel),
            lambda: sp(110, 1.5, "dp_surface_over_phi", split_rel),
            lambda: sz(1.5, 105, "E_red_MPa", size_rel), lambda: sz(1.5, 105, "E_red_sd_MPa", size_rel)]
    if size_rel != SIZE:
        figs.append(lambda: 100 * (sz(1.5, 105, "E_red_MPa", size_rel) / sz(1.5, 105, "E_red_MPa") - 1))
    figs += [lambda: sz(1.5, 110, "E_red_MPa", size_rel), lambda: sz(1.5, 110, "E_red_sd_MPa", size_rel)]
    if size_rel != SIZE:
        figs.append(lambda: 100 * (sz(1.5, 110, "E_red_MPa", size_rel) / sz(1.5, 110, "E_red_MPa") - 1))
    return (label, *figs)


claims(
    S,
    ("110 °C: [[2.4]] min of loop time on one rank", lambda: minutes(loop_time(LOG_SIZE))),
    ("At 110 °C, E_red is [[1.3]]–[[2.7]] times that at 105 °C for every radius.",
     lambda: min(sz(r, 110, "E_red_MPa") / sz(r, 105, "E_red_MPa") for r in RADII),
     lambda: max(sz(r, 110, "E_red_MPa") / sz(r, 105, "E_red_MPa") for r in RADII)),
    ("(JKR necks of [[0.04]]–[[0.11]] r_p)",
     lambda: min(sz(r, T, "x_over_rp") for r in RADII for T in (90, 95, 100)),
     lambda: max(sz(r, T, "x_over_rp") for r in RADII for T in (90, 95, 100))),
    ("at 110 °C, 0.25–0.75 µm give [[446]]–[[493]] MPa and 1.5 and 2 µm give [[341]] and [[250]] MPa, a factor "
     "[[1.3]]–[[2.0]].",
     lambda: min(sz(r, 110, "E_red_MPa") for r in (0.25, 0.5, 0.75)),
     lambda: max(sz(r, 110, "E_red_MPa") for r in (0.25, 0.5, 0.75)),
     lambda: sz(1.5, 110, "E_red_MPa"), lambda: sz(2, 110, "E_red_MPa"),
     lambda: min(sz(r, 110, "E_red_MPa") for r in (0.25, 0.5, 0.75)) / sz(1.5, 110, "E_red_MPa"),
     lambda: max(sz(r, 110, "E_red_MPa") for r in (0.25, 0.5, 0.75)) / sz(2, 110, "E_red_MPa")),
    ("those of 1.5 and 2 µm to [[0.67]] and [[0.49]] of it.",
     lambda: sp(110, 1.5, "dp_surface_over_phi"), lambda: sp(110, 2, "dp_surface_over_phi")),
    ("(x/r_p [[0.081]] against [[0.041]])", lambda: sz(0.25, 90, "x_over_rp"), lambda: sz(2, 90, "x_over_rp")),
    ("At 105 °C the site scatter (sd [[9]]–[[38]] %)",
     lambda: min(100 * sz(r, 105, "E_red_sd_MPa") / sz(r, 105, "E_red_MPa") for r in RADII),
     lambda: max(100 * sz(r, 105, "E_red_sd_MPa") / sz(r, 105, "E_red_MPa") for r in RADII)),
    ("the layer thins by [[11]]–[[16]] % from 90 to 110 °C",
     lambda: min(-thinning(r) for r in RADII), lambda: max(-thinning(r) for r in RADII)),
    ("With the modulus after the 60 s hold, 4.4 MPa, it is [[0.447]] µm.",
     lambda: comment(SPLIT, r"Mazur's r_crit at E\(110 C, 60 s\) = ([0-9.]+) um")),
    ("- **Equal parts at r = [[0.42]] µm (105 °C); none in 0.25–2 µm at 110 °C**",
     lambda: comment(SPLIT, r"105 C: surface = viscous at r = ([0-9.]+) um")),
    ("(JKR; measured exponent −[[0.66]] from 0.25 to 2 µm)", lambda: -exponent("surface_area")),
    ("(Frenkel; measured −[[0.86]], the layer's contacts carry more than f_a)", lambda: -exponent("viscous_area")),
    ("(δ_sf/r [[0.0325]] against the measured neck area [[0.0320]] at 0.25 µm)",
     lambda: sp(105, 0.25, "delta_sf_over_r"), lambda: sp(105, 0.25, "surface_area")),
    ("at 110 °C the contacts of r ≤ 0.75 µm reach [[95]] % of the fully sintered plastic overlap",
     lambda: 100 * min(sp(110, r, "dp_surface_over_phi") for r in (0.25, 0.5, 0.75))),
    ("viscous sintering adds almost nothing ([[1]]–[[1.5]] % of the neck area); those of 1.5 and 2 µm reach "
     "[[67]] and [[49]] % of it, and viscous sintering adds [[16]]–[[23]] %.",
     lambda: min(viscous_share(r) for r in (0.25, 0.5, 0.75)),
     lambda: max(viscous_share(r) for r in (0.25, 0.5, 0.75)),
     lambda: 100 * sp(110, 1.5, "dp_surface_over_phi"), lambda: 100 * sp(110, 2, "dp_surface_over_phi"),
     lambda: viscous_share(1.5), lambda: viscous_share(2)),
    ("For a free pair the generator puts it at [[0.60]] µm",
     lambda: comment(SPLIT, r"surface forces alone below ([0-9.]+) um")),
)
rows(
    S,
    *[ered_row(r) for r in RADII],
    *[((f"| {r:g} µm |", "Mean neck radius x/r_p after the quench"),
       *[(lambda T=T, r=r: sz(r, T, "x_over_rp")) for T in TEMPS], lambda r=r: thinning(r)) for r in RADII],
    *[split_row(T, r) for T in (105, 110) for r in RADII],
    conv_row("| 1000 particles, t_c = 10 ms (the series) |", SIZE, SPLIT),
    conv_row("| 2000 particles (box ×√2) |", CONV + "n2000_size.csv", CONV + "n2000_split.csv"),
    conv_row("| t_c = 5 ms (dt / 2, mass / 4) |", CONV + "tc5ms_size.csv", CONV + "tc5ms_split.csv"),
)

# the fully sintered limit from volume, 0.25 um at 110 C (reference/volume/)
SVOL = SREF + "volume/"
SVOL_SIZE, SVOL_SPLIT = SVOL + "size.csv", SVOL + "split.csv"
SVOL_RUN, SVOL_CELLS = SVOL + "r0.25/T110.csv", SVOL + "r0.25/T110_volume.csv"


def own_thinning(rel):
    """thickness change of a heating run since its start (%)"""
    h = column(rel, "thickness_m")
    return 100 * (h[-1] / h[0] - 1)


def size_volume_row(label, size_rel, run_rel, solid):
    figs = [lambda: sz(0.25, 110, "x_over_rp", size_rel), lambda: sz(0.25, 110, "deltap_over_rp", size_rel),
            lambda: sz(0.25, 110, "coordination", size_rel), lambda: own_thinning(run_rel),
            lambda: sz(0.25, 110, "sphere_volume_fraction", size_rel)]
    if solid:
        figs.append(lambda: sz(0.25, 110, "solid_fraction", size_rel))
    figs += [lambda: sz(0.25, 110, "E_red_MPa", size_rel), lambda: sz(0.25, 110, "E_red_sd_MPa", size_rel),
             lambda: sz(0.25, 110, "sites_carried", size_rel)]
    return (label, *figs)


rows(
    S,
    size_volume_row("| φ = 0.2 (the series) |", SIZE, SREF + "r0.25/T110.csv", False),
    size_volume_row("| growth, volume rule |", SVOL_SIZE, SVOL_RUN, True),
)
claims(
    S,
    ("loses [[32.74]] % at 110 °C (below", lambda: -own_thinning(SVOL_RUN)),
    ("viscous sintering adds [[0.190]] to the 0.25 µm film's neck area, against the surface forces' [[0.234]]",
     lambda: sp(110, 0.25, "viscous_area", SVOL_SPLIT), lambda: sp(110, 0.25, "surface_area", SVOL_SPLIT)),
    ("Surface forces take its contacts to [[0.959]] of φ r_p within seconds of the heating's start (the run "
     "without viscous sintering, with growth; [[0.956]] with fixed radii)",
     lambda: sp(110, 0.25, "dp_surface_over_phi", SVOL_SPLIT), lambda: sp(110, 0.25, "dp_surface_over_phi")),
    ("sintering carries them on to δ_p/r_p [[0.462]] in the 60 s hold, and the neck area (x/r_p)² that it adds "
     "is [[0.190]] against the surface forces' [[0.234]], a ratio of [[1.23]] where the capped series has [[80]].",
     lambda: sz(0.25, 110, "deltap_over_rp", SVOL_SIZE), lambda: sp(110, 0.25, "viscous_area", SVOL_SPLIT),
     lambda: sp(110, 0.25, "surface_area", SVOL_SPLIT), lambda: sp(110, 0.25, "ratio", SVOL_SPLIT),
     lambda: sp(110, 0.25, "ratio")),
    ("loses [[32.74]] % of its thickness ([[14.72]] % with the cap)",
     lambda: -own_thinning(SVOL_RUN), lambda: -own_thinning(SREF + "r0.25/T110.csv")),
    ("its E_red is [[1.68]] times the capped film's. Its radii grow by [[18.4]] % (a/a0 [[1.184]]).",
     lambda: sz(0.25, 110, "E_red_MPa", SVOL_SIZE) / sz(0.25, 110, "E_red_MPa"),
     lambda: 100 * (last(SVOL_RUN, "radius_over_a0") - 1), lambda: last(SVOL_RUN, "radius_over_a0")),
    ("[[14.0]] % of its particles are full at the end, and the fullest cell has V0/V_cell = [[1.022]]",
     lambda: 100 * last(SVOL_CELLS, "full_share"), lambda: last(SVOL_CELLS, "cell_fraction_max")),
    ("and so is the solid fraction of [[0.861]]", lambda: sz(0.25, 110, "solid_fraction", SVOL_SIZE)),
)

# doc pages
def transition(tau_s=666.0, tau_a=396000.0, n_a=3.0):
    """delta_p/r_p at which the adhesion-driven rate of a free pair falls to the viscous
    one, (x)^(n_a - 1) = tau_s / (n_a tau_a), and the time the pair takes to get there
    (the closed form of doc/gran_sub_mod_sinter_combined.rst)"""
    x = (tau_s / (n_a * tau_a)) ** (1.0 / (n_a - 1.0))
    A, B = 1.0 / (3.0 * tau_a), 1.0 / tau_s
    return x, x * tau_s - math.sqrt(A / B**3) * math.atan(x * math.sqrt(B / A))


claims(
    "doc/gran_sub_mod_sinter.rst",
    ("the timing ratio was [[0.91]]--1.05, and the instruction count ratio is [[1.14]].",
     lambda: bench(BENCH, "ratio sinter / hooke (pair granular)"),
     lambda: bench(BENCH, "instructions in Pair, sinter / hooke (callgrind)")),
    (":math:`\\Delta t > t_c / [[4]]`", lambda: steps_per_collision()),
    ("at [[4.7]] steps per collision at *kcrit* the 180 s layer stays within [[0.3]] % of\na run at [[2.5]] times "
     "smaller steps, at [[2.9]] it runs away", lambda: conv_tc() / 5e-4, lambda: conv_worst_all(),
     lambda: 5e-4 / 2e-4, lambda: conv_tc() / 8e-4),
)
claims(
    "doc/gran_sub_mod_sinter_wlf.rst",
    ("the Pair time is [[1.07]] times that of *sinter*",
     lambda: bench(BENCH_C, "ratio sinter/wlf / sinter (uniform temperature, heat none)")),
    (":math:`\\tau_s` is then [[3.4e8]] s at 90 C, [[1.3e5]] s at 100 C and [[7.3e3]] s at 105 C.",
     lambda: tau_s(90), lambda: tau_s(100), lambda: tau_s(105)),
    ("(at 90 C it is [[2e-6]] of that at 110 C)", lambda: inv_shift(90)),
)
def fits_cross(tau_1=666.0, tau_3=396000.0):
    """the time at which the paper's two fits alone give a free pair the same delta_p/r_p,
    t / tau_1 = (t / tau_3)^(1/3)"""
    return (tau_1 / tau_3 ** (1.0 / 3.0)) ** 1.5


claims(
    "doc/gran_sub_mod_sinter_combined.rst",
    (":math:`\\delta_p / r_p = [[0.024]]` (:math:`x/r_p \\approx 0.16`), which a free pair reaches after [[3.4]] s",
     lambda: transition()[0], lambda: transition()[1]),
    ("a free pair with both reaches :math:`\\delta_p/r_p` = [[0.0394]] at 10 s, [[2.62]] times the *n* = 1 "
     "fit's and [[1.34]] times the *n* = 3 fit's (necks :math:`x \\approx \\sqrt{r_p \\delta_p}`: [[1.62]] and "
     "[[1.16]] times), and the layer's mean neck is [[1.61]] times Frenkel's at 10 s",
     lambda: combined_free_pair(10), lambda: combined_free_pair(10) / (10 / 666.0),
     lambda: combined_free_pair(10) / (10 / 396000.0) ** (1 / 3),
     lambda: math.sqrt(combined_free_pair(10) / (10 / 666.0)),
     lambda: math.sqrt(combined_free_pair(10) / (10 / 396000.0) ** (1 / 3)),
     lambda: over_frenkel(COMB, 10)),
    ("combined neck stays at or below the *n* = 3 fit up to [[27.3]] s (where the *n* = 1 and *n* = 3 fits "
     "cross)", fits_cross),
)
claims(
    L,
    ("For a free pair, the adhesion-driven rate falls below the viscous one at δ_p/r_p = [[0.024]], after "
     "[[3.4]] s", lambda: transition()[0], lambda: transition()[1]),
    ("at 10 s the combined layer is above the n = 3 layer ([[0.197]] against 0.172), which already "
     "over-predicts; a free pair's combined neck is [[1.16]] times the n = 3 fit's there.",
     lambda: layer(COMB, 10, "x_over_rp"),
     lambda: math.sqrt(combined_free_pair(10) / (10 / 396000.0) ** (1 / 3))),
    ("fits cross ([[27.3]] s for a free pair) needs both times longer than 666 s and 110 h.", fits_cross),
)

# ---- the check ----------------------------------------------------------------------

NUMBER_IN = re.compile(r"(?<![\w.])[+\-−]?\d+(?:\.\d+)?(?:e[+\-−]?\d+)?(?![\w.])")
NUMBER = re.compile(r"^([+\-−]?)(\d[\d  ]*)(?:\.(\d+))?(?:e([+\-−]?\d+))?$")


def render(stated, x):
    """x written as the doc writes STATED: the same decimals (or significant digits
    of a mantissa), a sign only where STATED has one, digit groups where it has them"""
    m = NUMBER.match(stated)
    if not m:
        raise ValueError(f"not a number as docs write them: {stated!r}")
    sign, whole, frac, exp = m.groups()
    decimals = len(frac) if frac else 0
    if exp is not None:
        s = f"{x:.{decimals}e}"
        mant, e = s.split("e")
        digits = len(exp.lstrip("+-−"))
        esign = "-" if int(e) < 0 else ("+" if exp[:1] == "+" else "")
        s = f"{mant}e{esign}{abs(int(e)):0{digits}d}"
    else:
        s = f"{x:.{decimals}f}"
    if s.startswith("-") and float(s) == 0.0:
        s = s[1:]
    if sign:
        if not s.startswith("-"):
            s = "+" + s
        if sign == "−":
            s = "−" + s[1:] if s[0] == "-" else s
    grouping = next((c for c in whole if c in "  "), None)
    if grouping:
        head, _, tail = s.partition(".")
        lead = head[0] if head[0] in "+-−" else ""
        digits = head[len(lead):]
        groups = []
        while len(digits) > 3:
            groups.insert(0, digits[-3:])
            digits = digits[:-3]
        groups.insert(0, digits)
        s = lead + grouping.join(groups) + ("." + tail if tail else "")
    return s


def flat(text):
    return re.sub(r"\s+", " ", text).strip()


# the fully sintered limit from volume (examples/layer/README.md)


def over_mf(rel, t):
    return grown(rel, t) / modified_frenkel(t)


def limit_row(label, rel, growth, solid=True):
    neck = over_mf if growth else over_frenkel
    figs = [lambda t=t: neck(rel, t) for t in (60, 120, 180)]
    figs += [lambda: thickness_change(rel, 180), lambda: pct_change(rel, 180, "box_width_m"),
             lambda: volume_change(rel, 180)]
    if solid:
        figs.append(lambda: at(rel, 180, "solid_fraction"))
    return (("| " + label + " |", "### The fully sintered limit from volume"), *figs)


def first_difference(a, b):
    """the first time at which two layer runs' CSV lines differ"""
    for t, x, y in zip(column(a, "t_s"), column(a, "x_over_rp"), column(b, "x_over_rp")):
        if x != y:
            return t
    return math.nan


def peak(rel, col):
    return max(column(rel, col))


rows(L, limit_row("φ = 0.2 (the paper's)", N1, False, solid=False),
     limit_row("φ = 0.35", FREE35, False), limit_row("growth, φ = 0.2", GPHI, True),
     limit_row("growth, volume rule", GVOL, True),
     limit_row("growth, volume rule, held film, viscous necks", GVIS, True))
claims(
    L,
    ("x over\n  the radius before growth [[0.4226]] at 150 s, [[0.4556]] at 180 s (+[[7.8]] %), where the same run\n"
     "  with φ = 0.2 has stopped ([[0.4143]] and [[0.4171]], +[[0.7]] %). At 180 s it is at [[0.933]] of\n"
     "  modified Frenkel (target: within 10 %), the φ = 0.2 run at [[0.854]].",
     lambda: grown(GVOL, 150), lambda: grown(GVOL, 180), lambda: 100 * (grown(GVOL, 180) / grown(GVOL, 150) - 1),
     lambda: grown(GPHI, 150), lambda: grown(GPHI, 180), lambda: 100 * (grown(GPHI, 180) / grown(GPHI, 150) - 1),
     lambda: over_mf(GVOL, 180), lambda: over_mf(GPHI, 180)),
    ("up to [[135]] s and part from [[138]] s", lambda: first_difference(GVOL, GPHI) - 3,
     lambda: first_difference(GVOL, GPHI)),
    ("The fullest particle's V0/V_cell rises from [[0.715]] to [[0.927]]\n  at 180 s",
     lambda: at(GVOL_CELLS, 0, "cell_fraction_max"), lambda: at(GVOL_CELLS, 180, "cell_fraction_max")),
    ("the share of full particles\n  stays [[0]], so in 180 s the rule never stops a contact",
     lambda: peak(GVOL_CELLS, "full_share")),
    ("without it the layer loses [[26.80]] % of its volume (the cap at φ = 0.2: [[22.83]] %,\n"
     "  both with growth) and ends at a solid fraction of [[0.771]].",
     lambda: -volume_change(GVOL, 180), lambda: -volume_change(GPHI, 180), lambda: at(GVOL, 180, "solid_fraction")),
    ("loses [[16.25]] % of its thickness by 180 s (viscous necks without growth: [[14.95]] % at\n"
     "  φ = 0.2, [[18.73]] % at φ = 0.35; target ≥ 25 %). Cause by cause: the cap no longer limits\n"
     "  it (its fullest cell [[0.862]], none full); the law's rate bounds it, as the free layer of\n"
     "  the same law loses [[26.80]] % of its volume in 180 s",
     lambda: -thickness_change(GVIS, 180), lambda: -thickness_change(VISC, 180),
     lambda: -thickness_change(VISC35, 180), lambda: at(GVIS_CELLS, 180, "cell_fraction_max"),
     lambda: -volume_change(GVOL, 180)),
    ("its necks at\n  [[0.800]] of modified Frenkel at 180 s against the free layer's [[0.933]]",
     lambda: over_mf(GVIS, 180), lambda: over_mf(GVOL, 180)),
    ("so it loses [[16.25]] % of its volume against\n  [[26.80]] %; and its radii grow by [[1.25]] %",
     lambda: -volume_change(GVIS, 180), lambda: -volume_change(GVOL, 180),
     lambda: 100 * (at(GVIS, 180, "radius_over_a0") - 1)),
    ("In units of τ_s, 180 s is [[0.27]] τ_s: the 500-particle film\n  held at its width (frictionless, "
     "τ_s = 66.6 s) has lost [[21.01]] % there and passes 25 %\n  at [[24]] s ([[0.36]] τ_s, −[[25.30]] %).",
     lambda: 180 / 666.0, lambda: -thickness_change(S500H, 18),
     lambda: next(t for t in column(S500H, "t_s") if thickness_change(S500H, t) <= -25.0),
     lambda: 24 / 66.6, lambda: -thickness_change(S500H, 24)),
    ("free, its solid fraction\n  passes [[0.9]] at [[33]] s ([[0.50]] τ_s) and reaches [[0.992]] at [[61]] s ([[0.92]] τ_s), thickness\n"
     "  −[[20.73]] %, width −[[14.68]] %. From [[45]] s on particles are full ([[21.4]] % at [[61]] s), and the\n"
     "  fullest cell reaches V0/V_cell = [[1.0060]]",
     lambda: 0.9, lambda: next(t for t, f in zip(column(S500F, "t_s"), column(S500F, "solid_fraction")) if f > 0.9),
     lambda: next(t for t, f in zip(column(S500F, "t_s"), column(S500F, "solid_fraction")) if f > 0.9) / 66.6,
     lambda: peak(S500F, "solid_fraction"), lambda: column(S500F, "t_s")[-1], lambda: column(S500F, "t_s")[-1] / 66.6,
     lambda: -thickness_change(S500F, 61), lambda: -100 * (at(S500F, 61, "box_width_m") / at(S500F, 0, "box_width_m") - 1),
     lambda: next(t for t, f in zip(column(S500F_CELLS, "t_s"), column(S500F_CELLS, "full_share")) if f > 0),
     lambda: 100 * column(S500F_CELLS, "full_share")[-1], lambda: column(S500F_CELLS, "t_s")[-1],
     lambda: peak(S500F_CELLS, "cell_fraction_max")),
    ("From [[53]] s the stresses jump (in-plane [[8.12]] kPa, normal −[[30.9]] kPa at\n  [[53]] s, against tens of Pa before)",
     lambda: next(t for t, p in zip(column(S500F, "t_s"), column(S500F, "stress_normal_pa")) if t > 30 and abs(p) > 1000),
     lambda: at(S500F, 53, "stress_inplane_pa") / 1e3, lambda: -at(S500F, 53, "stress_normal_pa") / 1e3, lambda: 53),
    ("The same layer with the caps alone stops at [[39.4]] s with the barostat's halt, at a\n  solid fraction of [[0.914]]",
     lambda: column(S500C, "t_s")[-1], lambda: peak(S500C, "solid_fraction")),
    ("the same run: stops at [[39.4]] s (in-plane stress [[36.9]] kPa), as the whole run",
     lambda: 36 + column(S500K + "free.csv", "t_s")[-1],
     lambda: column(S500K + "free.csv", "stress_inplane_pa")[-1] / 1e3),
    ("swings up to [[791]] kPa within [[6]] s: not the barostat",
     lambda: max(abs(v) for v in column(S500K + "fixed.csv", "stress_inplane_pa")) / 1e3,
     lambda: column(S500K + "fixed.csv", "t_s")[-1]),
    ("[[9.8]] % of the particles full, their contacts\n    no longer sintering): stops at [[39.6]] s: not the sintering",
     lambda: 100 * column(S500K + "full95_volume.csv", "full_share")[-1],
     lambda: 36 + column(S500K + "full95.csv", "t_s")[-1]),
    ("the time step halved: stops at [[37.0]] s: not the time step",
     lambda: 36 + column(S500K + "dt1.csv", "t_s")[-1]),
    ("runs on calmly (in-plane\n    stress at most [[277]] Pa over the [[6]] s) to a solid fraction of [[0.949]] at [[42]] s.",
     lambda: max(abs(v) for v in column(S500K + "shared.csv", "stress_inplane_pa")),
     lambda: column(S500K + "shared.csv", "t_s")[-1], lambda: column(S500K + "shared.csv", "solid_fraction")[-1],
     lambda: 36 + column(S500K + "shared.csv", "t_s")[-1]),
    ("the layer compacts at once ([[0.907]] to [[0.921]] in [[0.2]] s)",
     lambda: column(S500K + "shared.csv", "solid_fraction")[0], lambda: column(S500K + "shared.csv", "solid_fraction")[1],
     lambda: column(S500K + "shared.csv", "t_s")[1]),
    ("the film thins\n  without a pause: −[[36.64]] % at [[50]] s, −[[41.17]] % at [[80]] s, its solid fraction [[0.903]] and\n"
     "  [[0.973]], the radii at [[1.116]] and [[1.191]] a0; particles are full from [[51]] s ([[21.8]] % at [[80]] s,\n"
     "  the fullest cell at [[1.0071]])",
     lambda: -thickness_change(S500H, 50), lambda: 50, lambda: -thickness_change(S500H, 80),
     lambda: column(S500H, "t_s")[-1], lambda: at(S500H, 50, "solid_fraction"), lambda: at(S500H, 80, "solid_fraction"),
     lambda: at(S500H, 50, "radius_over_a0"), lambda: at(S500H, 80, "radius_over_a0"),
     lambda: next(t for t, f in zip(column(S500H_CELLS, "t_s"), column(S500H_CELLS, "full_share")) if f > 0),
     lambda: 100 * column(S500H_CELLS, "full_share")[-1], lambda: column(S500H_CELLS, "t_s")[-1],
     lambda: peak(S500H_CELLS, "cell_fraction_max")),
    ("the fullest cell stays below 1 longer\n    ([[0.99983]] at [[50]] s, against [[1.00117]] with the second order), but the stresses jump\n"
     "    all the same and the halt stops the run at [[57.5]] s",
     lambda: at(S500X + "all_volume.csv", 10, "cell_fraction_max"), lambda: 40 + 10,
     lambda: at(S500F_CELLS, 50, "cell_fraction_max"), lambda: 40 + column(S500X + "all.csv", "t_s")[-1]),
    ("its in-plane stress at most [[19.6]] Pa from [[53]] s to [[65]] s ([[8.68]] kPa in\n    the run itself), its solid "
     "fraction [[0.994]] at [[65]] s.",
     lambda: max(abs(v) for t, v in zip(column(S500X + "relax.csv", "t_s"), column(S500X + "relax.csv", "stress_inplane_pa"))
                 if t >= 13), lambda: 53, lambda: 40 + column(S500X + "relax.csv", "t_s")[-1],
     lambda: max(abs(v) for t, v in zip(column(S500F, "t_s"), column(S500F, "stress_inplane_pa")) if t >= 53) / 1e3,
     lambda: column(S500X + "relax.csv", "solid_fraction")[-1], lambda: 40 + column(S500X + "relax.csv", "t_s")[-1]),
    ("by up to [[2.9e-6]] of themselves at [[40]] s and [[9.0e-4]] at\n  [[60]] s",
     lambda: value(RSTEPS, "da_over_a_max", t_s=40), lambda: 40, lambda: value(RSTEPS, "da_over_a_max", t_s=60), lambda: 60),
    ("[[832 500]] steps in [[55]] min of loop time on one rank", lambda: steps(LOG_T33), lambda: minutes(loop_time(LOG_T33))),
    ("The solid fraction passes\n  0.9 at [[17]] s ([[0.51]] τ_s) and is [[0.99732]] at [[166.5]] s ([[5]] τ_s); the thickness has fallen by\n"
     "  [[22.72]] % and the width by [[13.84]] %",
     lambda: first_above(T33, "solid_fraction", 0.9), lambda: first_above(T33, "solid_fraction", 0.9) / 33.3,
     lambda: thermo(LOG_T33, -1)["v_solid_fraction"][-1], lambda: thermo(LOG_T33, -1)["Time"][-1],
     lambda: thermo(LOG_T33, -1)["Time"][-1] / 33.3,
     lambda: -100 * (column(T33, "thickness_m")[-1] / at(T33, 0, "thickness_m") - 1),
     lambda: -100 * (column(T33, "box_width_m")[-1] / at(T33, 0, "box_width_m") - 1)),
    ("the in-plane stress stays\n  below [[25.1]] Pa from 1 τ_s on (normal: [[217]] Pa)",
     lambda: max_after(T33, "stress_inplane_pa", 33.3), lambda: max_after(T33, "stress_normal_pa", 33.3)),
    ("The fullest cell rises to\n  V0/V_cell = [[1.0165]], with [[37.2]] % of the particles full",
     lambda: peak(T33 .replace(".csv", "_volume.csv"), "cell_fraction_max"),
     lambda: 100 * column(T33.replace(".csv", "_volume.csv"), "full_share")[-1]),
    ("has the solid fraction of the\n    τ_s = 66.6 s run to 0.5 % ([[0.6845]] and [[0.6878]] at [[0.15]] τ_s, [[0.9891]] and [[0.9905]] at\n"
     "    [[0.9]] τ_s), and relax changes it by at most [[8.4e-4]] up to 0.9 τ_s.",
     lambda: at(T33N, 5, "solid_fraction"), lambda: at(S500F, 10, "solid_fraction"), lambda: 5 / 33.3,
     lambda: at(T33N, 30, "solid_fraction"), lambda: at(S500F, 60, "solid_fraction"), lambda: 30 / 33.3,
     lambda: max(abs(at(T33, t, "solid_fraction") - at(T33N, t, "solid_fraction"))
                 for t in column(T33N, "t_s") if t <= 30)),
    ("Without relax its stresses jump from [[29]] s ([[0.87]] τ_s; in-plane [[1.8]] kPa, then −[[24.8]] kPa\n    at [[31]] s, "
     "against [[19]] and [[10]] Pa with relax), as the τ_s = 66.6 s run's did at [[0.80]] τ_s;\n    it was stopped at [[39]] s.",
     lambda: next(t for t, v in zip(column(T33N, "t_s"), column(T33N, "stress_inplane_pa")) if t > 28 and abs(v) > 1000),
     lambda: 29 / 33.3, lambda: at(T33N, 29, "stress_inplane_pa") / 1e3, lambda: -at(T33N, 31, "stress_inplane_pa") / 1e3,
     lambda: 31, lambda: at(T33, 29, "stress_inplane_pa"), lambda: at(T33, 31, "stress_inplane_pa"),
     lambda: 53 / 66.6, lambda: column(T33N, "t_s")[-1]),
    ("`reference/layer500_tau66_held_caps_alone.csv`: −[[34.49]] % at [[50]] s, −[[28.63]] % at [[80]] s)",
     lambda: -thickness_change(S500HC, 50), lambda: 50, lambda: -thickness_change(S500HC, 80),
     lambda: column(S500HC, "t_s")[-1]),
)

rows(
    "examples/layer/README.md",
    *[(f"| {dt} |", lambda dt=dt: conv_tc() / float(dt), *[lambda dt=dt, t=t: conv_at(dt, t) for t in (21, 60, 120, 180)],
       *[lambda dt=dt, c=c: conv_worst(dt, c) for c in ("x_over_rp", "deltap_over_rp", "coordination")])
      for dt in ("3e-4", "4e-4", "5e-4")],
    ("| 8e-4 |", lambda: conv_tc() / 8e-4,
     lambda: int(conv_stop("8e-4", r"barostat_unstable met on step (\d+)")) * 8e-4,
     *[lambda c=c: conv_worst("8e-4", c) for c in ("x_over_rp", "deltap_over_rp", "coordination")]),
    ("| 1e-3 |", lambda: conv_tc() / 1e-3, lambda: conv_lost()[0], lambda: conv_lost()[1],
     lambda: column(conv_dt("1e-3"), "t_s")[-1],
     *[lambda c=c: conv_worst("1e-3", c) for c in ("x_over_rp", "deltap_over_rp", "coordination")]),
)
claims(
    "examples/layer/README.md",
    ("t_min = [[2.35]] ms is the collision time at kcrit of the lightest pair", lambda: conv_tc() * 1e3),
    ("the model warns below [[4]] steps per collision (between the stable [[4.7]] and the unstable\n  [[2.9]])",
     lambda: steps_per_collision(), lambda: conv_tc() / 5e-4, lambda: conv_tc() / 8e-4),
    ("The heating cases at that step stay within [[0.4]] %", lambda: math.ceil(10 * max(
        abs(heat_dt_change(T, h, c)) for T in (100, 110) for h in (20, 60, 180) for c in HEAT_DT_COLS)) / 10),
    ("Up to dt = 5e-4 s ([[2.5]] times the references' step, [[4.7]] steps per collision) the\n  layer's x/r_p, "
     "δ_p/r_p, coordination, thickness and width stay within [[0.3]] % of the\n  run at 2e-4 s",
     lambda: 5e-4 / 2e-4, lambda: conv_tc() / 5e-4,
     lambda: conv_worst_all()),
)

# the heating cases at dt = 5e-4 s (examples/heating/README.md)
def heat_dt(T, hold, col, larger=True):
    h = "" if hold == 180 else f"_hold{hold}"
    rel = (f"examples/heating/reference/dt5e-4/heating_T{T}_dt5e-4{h}.csv" if larger
           else f"examples/heating/reference/heating_T{T}{h}.csv")
    return num(table(rel)[-1][col])


def heat_dt_change(T, hold, col):
    return 100 * (heat_dt(T, hold, col) / heat_dt(T, hold, col, larger=False) - 1)


HEAT_DT_COLS = ("x_over_rp", "deltap_over_rp", "coordination", "thickness_m")
rows(
    "examples/heating/README.md",
    *[(f"| {T} °C, {hold} s |",
       lambda T=T, hold=hold: heat_dt(T, hold, "x_over_rp", larger=False),
       *[lambda T=T, hold=hold, c=c: heat_dt_change(T, hold, c) for c in HEAT_DT_COLS])
      for T in (100, 110) for hold in (20, 60, 180)],
)
claims(
    "examples/heating/README.md",
    ("Every quenched figure moves by less than [[0.4]] %",
     lambda: math.ceil(10 * max(abs(heat_dt_change(T, h, c)) for T in (100, 110) for h in (20, 60, 180)
                                for c in HEAT_DT_COLS)) / 10),
    ("The collision at kcrit has [[4.7]] steps at this",
     lambda: warned_tc("examples/heating/log.22Dec26.heating_T100_dt5e-4.g++.1", "sinter/wlf") / 5e-4),
)

# the size series at other time steps (examples/size/README.md, Convergence)
SZC = "examples/size/reference/convergence/"


def szc(case, r, col):
    """a row of a convergence case; "series": reference/size.csv itself"""
    rel = "examples/size/reference/size.csv" if case == "series" else SZC + case + "/size.csv"
    return value(rel, col, r_um=r, T_C=110)


def szc_pair(case, col, scale=1.0):
    return [lambda: szc(case, 0.25, col) * scale, lambda: szc(case, 2, col) * scale]


def szc_change(case, r, col):
    return 100 * (szc(case, r, col) / szc("steps25", r, col) - 1)


rows(
    "examples/size/README.md",
    *[(prefix, *szc_pair(case, "x_over_rp"), *szc_pair(case, "coordination"), *szc_pair(case, "thickness_over_d"),
       lambda case=case: szc(case, 0.25, "E_red_MPa"), lambda case=case: szc(case, 0.25, "E_red_sd_MPa"),
       lambda case=case: szc(case, 2, "E_red_MPa"), lambda case=case: szc(case, 2, "E_red_sd_MPa"))
      for prefix, case in (("| 25 steps per t_c (the series) |", "series"), ("| 24 steps per t_c |", "steps24"),
                           ("| 10 steps per t_c |", "steps10"))],
    *[(prefix, lambda case=case: szc(case, 0.25, "E_red_MPa"), lambda case=case: szc(case, 0.25, "E_red_sd_MPa"),
       lambda case=case: szc(case, 2, "E_red_MPa"), lambda case=case: szc(case, 2, "E_red_sd_MPa"))
      for prefix, case in (("| heated at 10, tested at 25 | | | |", "heated10_tested25"),
                           ("| heated at 25, tested at 10 | | | |", "heated25_tested10"))],
)
claims(
    "examples/size/README.md",
    ("gives `reference/size.csv`'s rows (E_red [[446.415]] and [[250.049]] MPa).",
     lambda: szc("steps25", 0.25, "E_red_MPa"), lambda: szc("steps25", 2, "E_red_MPa")),
    ("x/r_p moves by at most [[0.26]] % at 10 steps; the coordination and\n  the thickness by up to [[1.3]] %, and by "
     "up to [[1.1]] % already at 24 steps",
     lambda: max(abs(szc_change("steps10", r, "x_over_rp")) for r in (0.25, 2)),
     lambda: max(abs(szc_change("steps10", r, c)) for r in (0.25, 2) for c in ("coordination", "thickness_over_d")),
     lambda: max(abs(szc_change("steps24", r, c)) for r in (0.25, 2) for c in ("coordination", "thickness_over_d"))),
    ("(within\n  [[3.1]] %)", lambda: max(abs(100 * (szc("heated25_tested10", r, "E_red_MPa") / szc("steps25", r, "E_red_MPa")
                                                  - 1)) for r in (0.25, 2))),
    ("for a step 4 % smaller ([[−27]] % and\n  [[−14]] %) as for one 2.5 times larger ([[−9]] % and [[+32]] %)",
     lambda: szc_change("steps24", 0.25, "E_red_MPa"), lambda: szc_change("steps24", 2, "E_red_MPa"),
     lambda: szc_change("steps10", 0.25, "E_red_MPa"), lambda: szc_change("steps10", 2, "E_red_MPa")),
)

# where the size series' time goes, and what its tests reproduce (examples/size/README.md, Time)
SIZE_TIME = "examples/size/reference/time_22Dec26.csv"
SIZE_MAIN = "examples/size/reference/convergence/main_22Dec26/size.csv"    # this source, again
SIZE_SPR0 = "examples/size/reference/convergence/springs_zero/size.csv"    # pairs on linear_nohistory, times numbers
SPLIT_MAIN = SIZE_MAIN.replace("size.csv", "split.csv")
SPLIT_SPR0 = SIZE_SPR0.replace("size.csv", "split.csv")
GLASS_SET = "potentials/ps_glass_25C_r1.5um.lmp"


def size_core_min(run, kind):
    """core-minutes of LAMMPS loops of one kind of run in one run of the size series"""
    return sum(num(r["seconds"]) * int(r["ranks"]) for r in table(SIZE_TIME)
               if r["run"] == run and r["kind"] == kind) / 60


def size_wall(run):
    """the wall time of one run of the size series (s), as run.sh printed it"""
    return value(SIZE_TIME, "seconds", run=run, kind="wall")


def glass_modulus_mpa():
    """E / (1 - nu^2) of the particles' glass (MPa): no layer of them can be stiffer"""
    return default_of(GLASS_SET, "psg_E") / (1 - default_of(GLASS_SET, "psg_nu") ** 2) / 1e6


def ered_pairs(a, b, temps, admissible=True):
    """(E_red of a, E_red of b, r, T) per case at the temperatures where both have one
    (admissible: both below the glass's modulus, i.e. not a failed unloading fit)"""
    out, limit = [], glass_modulus_mpa()
    for r in table(a):
        if float(r["T_C"]) in temps:
            x, y = num(r["E_red_MPa"]), value(b, "E_red_MPa", r_um=r["r_um"], T_C=r["T_C"])
            if math.isnan(x) or math.isnan(y) or (admissible and max(x, y) >= limit):
                continue
            out.append((x, y, float(r["r_um"]), float(r["T_C"])))
    return out


def ered_change(a, b, temps):
    """the largest change of E_red (%) from a to b at the temperatures (small changes)"""
    return max(100 * abs(y / x - 1) for x, y, _, _ in ered_pairs(a, b, temps))


def ered_factor(a, b, temps):
    """(the largest factor between E_red of a and b at the temperatures, a's, b's, r, T)"""
    return max((max(x / y, y / x), x, y, rp, T) for x, y, rp, T in ered_pairs(a, b, temps))


def failed_fit(a, b, temps):
    """(a's, b's, r, T) of the first case where b's E_red exceeds the glass's modulus"""
    return next(c for c in ered_pairs(a, b, temps, admissible=False) if c[1] >= glass_modulus_mpa())


def ered_appear(a, b):
    """the cases with a mean E_red in one file and none in the other"""
    return sum(math.isnan(num(r["E_red_MPa"])) != math.isnan(value(b, "E_red_MPa", r_um=r["r_um"], T_C=r["T_C"]))
               for r in table(a))


def states_as(ref, other):
    """1 if the layers' states of other, written as ref writes them, are ref's (every case)"""
    cols = ("x_over_rp", "deltap_over_rp", "coordination", "thickness_over_d", "sphere_volume_fraction")
    return float(all(render(r[c], value(other, c, r_um=r["r_um"], T_C=r["T_C"])) == r[c]
                     for r in table(ref) for c in cols))


def same_file(a, b):
    """1 if two files are the same byte for byte"""
    with open(path(a), "rb") as f, open(path(b), "rb") as g:
        return float(f.read() == g.read())


LOW_T = (90, 95, 100)
claims(
    "examples/size/README.md",
    ("the series took [[76.8]] min, of\nwhich the heating runs' loops [[59.1]] min, the indentations' [[15.5]] min and "
     "the deposits'\n[[0.2]] min: [[79]] % of the loop time is heating.",
     lambda: minutes(size_wall("linear_history")), lambda: size_core_min("linear_history", "heating"),
     lambda: size_core_min("linear_history", "test"), lambda: size_core_min("linear_history", "deposit"),
     lambda: 100 * size_core_min("linear_history", "heating")
     / sum(size_core_min("linear_history", k) for k in ("heating", "test", "deposit"))),
    # (the 0.01 stands for the sentence before it too: split.csv byte for byte, the states to size.csv's digits)
    ("and E_red at\n110 °C within [[0.01]] %. At 105 °C E_red moves by up to [[3.2]] %, and at 90–100 °C, where the\n"
     "layers barely carry the tip, by up to a factor [[13]] ([[0.75]] µm, [[90]] °C: [[43.3]] → [[575]] MPa),\nand "
     "[[3]] cases change between a mean and none",
     lambda: math.ceil(100 * ered_change(SIZE, SIZE_MAIN, (110,))) / 100
     if same_file(SPLIT, SPLIT_MAIN) and states_as(SIZE, SIZE_MAIN) else math.nan,
     lambda: ered_change(SIZE, SIZE_MAIN, (105,)),
     *[lambda i=i: ered_factor(SIZE, SIZE_MAIN, LOW_T)[i] for i in (0, 3, 4, 1, 2)],
     lambda: ered_appear(SIZE, SIZE_MAIN)),
    ("the same series on the other core took [[66.3]] min,\n[[0.863]] of the time; its heating runs [[0.830]] of theirs. "
     "Its `split.csv` and layers' states\nare the same to all digits",
     lambda: minutes(size_wall("linear_nohistory")),
     lambda: size_wall("linear_nohistory") / size_wall("linear_history"),
     # (0.830 stands for the sentence after it too: split.csv and the states the same to all digits)
     lambda: size_core_min("linear_nohistory", "heating") / size_core_min("linear_history", "heating")
     if same_file(SPLIT_MAIN, SPLIT_SPR0) and states_as(SIZE_MAIN, SIZE_SPR0) and states_as(SIZE_SPR0, SIZE_MAIN)
     else math.nan),
    ("E_red stays within\n[[0.008]] % at 110 °C, moves by up to [[9.9]] % at 105 °C and, at 90–100 °C, by up to a factor\n"
     "[[10.6]] ([[0.75]] µm, [[90]] °C: [[575]] → [[54.1]] MPa); at [[1.5]] µm and [[90]] °C its unloading fit fails\n"
     "([[5458]] MPa, above the glass's E/(1 − ν²) = [[3367]] MPa)",
     lambda: math.ceil(1000 * ered_change(SIZE_MAIN, SIZE_SPR0, (110,))) / 1000,
     lambda: ered_change(SIZE_MAIN, SIZE_SPR0, (105,)),
     *[lambda i=i: ered_factor(SIZE_MAIN, SIZE_SPR0, LOW_T)[i] for i in (0, 3, 4, 1, 2)],
     *[lambda i=i: failed_fit(SIZE_MAIN, SIZE_SPR0, LOW_T)[i] for i in (2, 3, 1)],
     glass_modulus_mpa),
)

# the volume rule's cost (bench/README.md), callgrind counts inside the run loop
VRC = "bench/reference/volume_rule_callgrind_17Dec26.csv"


def vrc(quantity):
    return bench(VRC, quantity)


def vr_check():
    return vrc("FixSinterGrow::check_volume") / vrc("checks")


def volume_every():
    """the layer example's steps between the volume rule's checks (in.sinter's defaults)"""
    return round(default_of(IN_SINTER, "volume_every") / default_of(IN_SINTER, "dt"))


def vr_step():
    return (vrc("Verlet::run") - vrc("FixSinterGrow::check_volume")) / vrc("steps")


claims(
    "bench/README.md",
    ("A check (the\nradical Voronoi cells of voro++ for every particle) counts [[265.7]] M instructions, what\n"
     "[[14.7]] of its steps count ([[18.1]] M each); at the layer example's interval of [[0.5]] s ([[1000]] steps)\n"
     "it adds [[1.47]] % to a step",
     lambda: vr_check() / 1e6, lambda: vr_check() / vr_step(), lambda: vr_step() / 1e6,
     lambda: default_of(IN_SINTER, "volume_every"), lambda: volume_every(),
     lambda: 100 * vr_check() / (volume_every() * vr_step())),
    ("the fix's radii [[58.0]] % (the Newton solve of each radius alone [[52.3]] %), Pair [[34.6]] %.",
     lambda: 100 * vrc("FixSinterGrow::pre_force") / vrc("Verlet::run"),
     lambda: 100 * vrc("FixSinterGrow::conserved_radius") / vrc("Verlet::run"),
     lambda: 100 * vrc("PairGranular::compute") / vrc("Verlet::run")),
    ("test for them, which adds [[8.1]] % to these steps (against `shared no`).",
     lambda: 100 * (vrc("Verlet::run") / vrc("shared no Verlet::run") - 1)),
)

# the time to solution of the layer example (bench/README.md), against 877c808
def cause(case):
    """instructions per simulated second of the layer example with one cause removed"""
    return value(CAUSES, "instructions_in_Verlet_run", case=case) / (value(CAUSES, "steps", case=case)
                                                                     * value(CAUSES, "dt_s", case=case))


rows(
    "bench/README.md",
    ("| loop time on 2 ranks |", lambda: bench(SOL, SOL_LOOP + " before"), lambda: bench(SOL, SOL_LOOP),
     lambda: bench(SOL, "the example's loop time / before (2 ranks)"), lambda: 0.4),
    ("| time per step on 2 ranks |", lambda: bench(SOL, "the example's time per step / before (2 ranks)")),
    ("| instructions per simulated second, 1 rank (callgrind inside `Verlet::run`, 0.4 s of sintering) |",
     lambda: bench(SOL, SOL_IR + " before"), lambda: bench(SOL, SOL_IR),
     lambda: bench(SOL, "instructions per simulated second / before"), lambda: 0.4),
)
claims(
    "bench/README.md",
    ("- [[0.401]] of those at dt = 2e-4 s: the time step, [[2.5]] times fewer steps, each of them\n  [[1.002]] times "
     "as costly;", lambda: cause("all_three") / cause("step_2e-4"), lambda: 5e-4 / 2e-4,
     lambda: cause("all_three") / cause("step_2e-4") * 2.5),
    ("- [[0.845]] of those with `linear_history` (μ = 0) for the frictionless contacts",
     lambda: cause("all_three") / cause("tangential_history")),
    ("- [[0.921]] of those with the build of 877c808", lambda: cause("all_three") / cause("loop_before")),
    ("Their product, [[0.312]], against the [[0.313]] measured with all three removed at once (within\n"
     "[[0.4]] %).",
     lambda: cause("all_three") ** 3 / (cause("step_2e-4") * cause("tangential_history") * cause("loop_before")),
     lambda: bench(SOL, "instructions per simulated second / before"),
     lambda: math.ceil(1000 * abs(cause("all_three") ** 3 / (cause("step_2e-4") * cause("tangential_history")
                                                          * cause("loop_before"))
                                  / bench(SOL, "instructions per simulated second / before") - 1)) / 10),
    ("(`bench/reference/heating_case_22Dec26.csv`),\ntakes [[0.383]] of the time of 877c808's at 2e-4 s "
     "([[0.958]] per step", lambda: heat_case("after", "loop_s") / heat_case("before", "loop_s"),
     lambda: heat_case("after", "loop_s") / heat_case("after", "steps")
     / (heat_case("before", "loop_s") / heat_case("before", "steps"))),
    ("The whole series, one command, took [[17.5]] min", lambda: minutes(series_wall())),
    ("the same run to all digits in\n[[0.968]] of the instructions on [[1000]] particles, [[0.917]] on [[300]]",
     lambda: protocol_ir("size_r1.5_T110", "numbers") / protocol_ir("size_r1.5_T110", "formulas"),
     lambda: value(HEAT_PROTO, "particles", case="size_r1.5_T110", times="numbers"),
     lambda: protocol_ir("heating_test_packing", "numbers") / protocol_ir("heating_test_packing", "formulas"),
     lambda: value(HEAT_PROTO, "particles", case="heating_test_packing", times="numbers")),
    ("series' heating runs take [[0.830]] of the time of 0b21ba4's", lambda: size_core_min(
        "linear_nohistory", "heating") / size_core_min("linear_history", "heating")),
    ("weak layers' E_red moves\nby up to a factor [[10.6]]", lambda: ered_factor(SIZE_MAIN, SIZE_SPR0, LOW_T)[0]),
    ("spends [[79]] % of its loop time in its [[35]] heating runs, [[21]] % in its\n[[75]] indentations",
     lambda: 100 * size_core_min("linear_history", "heating")
     / sum(size_core_min("linear_history", k) for k in ("heating", "test", "deposit")),
     lambda: sum(r["run"] == "linear_history" and r["kind"] == "heating" for r in table(SIZE_TIME)),
     lambda: 100 * size_core_min("linear_history", "test")
     / sum(size_core_min("linear_history", k) for k in ("heating", "test", "deposit")),
     lambda: sum(r["run"] == "linear_history" and r["kind"] == "test" for r in table(SIZE_TIME))),
    ("same kind of machine, 22 Dec) the fix's Modify time is [[1.371]] times the Pair time of\n`sinter/combined`, "
     "and the loop time with it [[2.657]] times that without. The volume rule's\ncount below also has the fix's "
     "radii at [[58.0]] % of a growing layer's step.",
     lambda: bench(B22, "fix sinter/grow: Modify time / Pair time of sinter/combined"),
     lambda: bench(B22, "loop time ratio sinter/combined + sinter/grow / sinter/combined"),
     lambda: 100 * vrc("FixSinterGrow::pre_force") / vrc("Verlet::run")),
    ("the Pair time sinter / hooke is [[0.940]] (median of paired runs [[0.946]]).",
     lambda: bench(B22, "ratio sinter / hooke (pair granular)"),
     lambda: bench_median(B22, "ratio sinter / hooke (pair granular)")),
    ("the layer's 2-rank speed-up is [[1.675]] against [[1.98]]\nfor two independent 1-rank runs at once, "
     "[[0.846]] of what the two cores give", lambda: bench(B22, "speed-up 2 ranks / 1 rank"),
     lambda: bench(B22, "two 1-rank runs at once: throughput / one run"),
     lambda: bench(B22, "speed-up 2 ranks / the two cores' throughput")),
    ("costs\n[[33.4]] µs per step, [[12.7]] % of a 2-rank step; with it and the cores' throughput one expects\n"
     "[[1.721]], [[0.869]] of the cores. The measured [[1.675]] is [[2.7]] % below that: the communication\n"
     "accounts for [[85]] % of the gap to the cores' [[1.98]].",
     lambda: bench(B22, "LAMMPS communication per step on 2 ranks"),
     lambda: comment_of(B22, "LAMMPS communication per step on 2 ranks", r"([0-9.]+)% of a 2-rank step"),
     lambda: bench(B22, "expected: T1 / (T1 / throughput + communication)"),
     lambda: bench(B22, "expected: T1 / (T1 / throughput + communication)")
     / bench(B22, "two 1-rank runs at once: throughput / one run"),
     lambda: bench(B22, "speed-up 2 ranks / 1 rank"),
     lambda: 100 * (1 - bench(B22, "speed-up 2 ranks / 1 rank")
                    / bench(B22, "expected: T1 / (T1 / throughput + communication)")),
     lambda: 100 * (bench(B22, "two 1-rank runs at once: throughput / one run")
                    - bench(B22, "expected: T1 / (T1 / throughput + communication)"))
     / (bench(B22, "two 1-rank runs at once: throughput / one run") - bench(B22, "speed-up 2 ranks / 1 rank")),
     lambda: bench(B22, "two 1-rank runs at once: throughput / one run")),
    ("over that of 4356 on 2)\nis [[0.906]].",
     lambda: bench(B22, "weak scaling: time/step 2178 on 1 rank / 4356 on 2")),
)


# the specialised force loop of sinter (bench/README.md), callgrind counts
HPC = "bench/reference/hotpath_callgrind_22Dec26.csv"


def hpc(quantity):
    return bench(HPC, quantity)


def hpt(which):
    """the fastest of the three interleaved runs (bench/reference/hotpath_timing_22Dec26.csv)"""
    return min(bench("bench/reference/hotpath_timing_22Dec26.csv", f"{which} {i}") for i in (1, 2, 3))


def hpc_per_contact(quantity):
    return hpc(quantity) / hpc("contact evaluations")


rows(
    "bench/README.md",
    ("| instructions in Pair, sinter / hooke (`in.force`, 200 evaluations) |",
     lambda: hpc("before force sinter") / hpc("force hooke"), lambda: hpc("after force sinter") / hpc("force hooke")),
    ("| instructions in Pair, sinter / `gran/hooke/history` |",
     lambda: hpc("before force sinter") / hpc("force classic"),
     lambda: hpc("after force sinter") / hpc("force classic")),
    ("| loop time, the layer example's free set-up with `linear_history` (μ = 0), 20 000 steps at dt = 2e-4 s on 2 ranks (fastest of 3, interleaved; "
     "`bench/reference/hotpath_timing_22Dec26.csv`) |", lambda: hpt("before loop"), lambda: hpt("after loop"),
     lambda: hpt("after loop") / hpt("before loop"), lambda: hpt("after pair") / hpt("before pair")),
    ("| instructions per simulated second, the layer example's free set-up at dt = 2e-4 s with `linear_history` (μ = 0), 1 rank |",
     lambda: hpc("before layer per simulated second"), lambda: hpc("after layer per simulated second"),
     lambda: hpc("after layer per simulated second") / hpc("before layer per simulated second")),
)
claims(
    "bench/README.md",
    ("The loop costs [[149]] instructions per contact (hooke's\n  normal model [[4]])",
     lambda: hpc_per_contact("after contact_force_t<1 1 true>"),
     lambda: hpc_per_contact("hooke GranSubModNormalHooke::calculate_forces")),
    ("The Results table's [[1.14]] above is of 15 Dec", lambda: bench(B, "instructions in Pair, sinter / hooke (callgrind)")),
    ("A ratio sinter / hooke of 1.05 would leave it [[59]].",
     lambda: (1.05 * hpc("force hooke") - (hpc("after force sinter") - hpc("after contact_force_t<1 1 true>")))
     / hpc("contact evaluations")),
    ("model (the same, linear_history) counts [[103.0]] M instructions with sinter against\n  [[131.1]] M with hooke.",
     lambda: hpc("after sinter tangential linear_history") / 1e6, lambda: hpc("hooke tangential linear_history") / 1e6),
    ("`check_contact` cost [[514]] instructions per contact, whatever the sub-models;\n  `gran/hooke/history` does all "
     "of its work in [[391]].",
     lambda: (hpc_per_contact("after PairGranular::compute self") + hpc_per_contact(
         "after GranularModel::calculate_forces self") + hpc_per_contact("after GranularModel::check_contact self")),
     lambda: hpc_per_contact("force classic")),
)

# where the layer example's step goes (bench/README.md), callgrind counts
LYC = "bench/reference/layer_callgrind_22Dec26.csv"


def lyc_pct(*quantities):
    return 100 * sum(bench(LYC, q) for q in quantities) / bench(LYC, "Verlet::run")


rows(
    "bench/README.md",
    ("| `pair_style granular` (all of it) |", lambda: lyc_pct("PairGranular::compute")),
    ("| of which: the tangential model (linear_history) |",
     lambda: lyc_pct("GranSubModTangentialLinearHistory::calculate_forces")),
    ("| of which: `sinter`'s force loop |", lambda: lyc_pct("contact_force_t<1 1 true>")),
    ("| of which: `check_contact` (every pair of the neighbour list) |", lambda: lyc_pct("GranularModel::check_contact")),
    ("| the base wall (`fix wall/gran`, every atom each step) |", lambda: lyc_pct("FixWallGran::post_force")),
    ("| the barostat (`fix press/berendsen`: its pressure, temperature and remap) |",
     lambda: lyc_pct("FixPressBerendsen::end_of_step")),
    ("| the virial tallied each step for the barostat (`Pair::ev_tally_xyz`) |", lambda: lyc_pct("Pair::ev_tally_xyz")),
    ("| time integration (`fix nve/sphere`) |",
     lambda: lyc_pct("FixNVESphere::initial_integrate", "FixNVESphere::final_integrate")),
    ("| clearing the forces |", lambda: lyc_pct("Verlet::force_clear")),
    ("| communication (periodic images) |", lambda: lyc_pct("CommBrick::forward_comm", "CommBrick::reverse_comm")),
)
claims(
    "bench/README.md",
    ("So the barostat costs [[6.5]] % of the free layer's instructions",
     lambda: lyc_pct("FixPressBerendsen::end_of_step", "Pair::ev_tally_xyz")),
)

# the hot necks' tangential resistance against linear_history (bench/README.md)
NVC = "bench/reference/neck_viscous_callgrind_17Dec26.csv"


def nvc(quantity):
    return bench(NVC, quantity)


claims(
    "bench/README.md",
    ("the frozen\npacking of `in.force`, 200 evaluations, [[988.2]] M instructions against [[904.9]] M, a ratio\n"
     "of [[1.092]] (goal ≤ 1.10). Of the [[83.3]] M more, the tangential model's Maxwell step is\n"
     "[[36.9]] M ([[139.9]] M against linear_history's [[103.0]] M) and the neck radius that it asks of\n"
     "the normal model (`calculate_contact_radius()`, which linear_history does not need)\n[[42.3]] M.",
     lambda: nvc("viscous PairGranular::compute") / 1e6, lambda: nvc("sinter PairGranular::compute") / 1e6,
     lambda: nvc("viscous PairGranular::compute") / nvc("sinter PairGranular::compute"),
     lambda: (nvc("viscous PairGranular::compute") - nvc("sinter PairGranular::compute")) / 1e6,
     lambda: (nvc("viscous GranSubModTangentialNeckViscous::calculate_forces")
              - nvc("sinter GranSubModTangentialLinearHistory::calculate_forces")) / 1e6,
     lambda: nvc("viscous GranSubModTangentialNeckViscous::calculate_forces") / 1e6,
     lambda: nvc("sinter GranSubModTangentialLinearHistory::calculate_forces") / 1e6,
     lambda: nvc("viscous GranSubModNormalSinter::calculate_contact_radius") / 1e6),
)

claims(
    "doc/fix_sinter_grow.rst",
    ("radii move by up to [[9.0e-4]] of themselves per step (median [[6.9e-5]]), against at most [[2.9e-6]] at 40 s",
     lambda: value(RSTEPS, "da_over_a_max", t_s=60), lambda: value(RSTEPS, "da_over_a_median", t_s=60),
     lambda: value(RSTEPS, "da_over_a_max", t_s=40)),
)


# cooling on glass: the estimate of the thermal stretch of a bonded neck
GLASS = wlf.potentials(path("potentials/ps_glass_25C_r1.5um.lmp"))
COOL_STRAIN = 6e-5 * 75.0
ESTAR_GLASS = GLASS["psg_E"] / (2 * (1 - GLASS["psg_nu"] ** 2))


def neck_stretch_force(a0_um):
    return 2 * ESTAR_GLASS * a0_um * 1e-6 * 2 * 1.5e-6 * COOL_STRAIN


def neck_strength(a0_um):
    return GLASS["psg_sigma_b"] * math.pi * (a0_um * 1e-6) ** 2


claims(
    I,
    ("Δα ΔT = 6e-5 K⁻¹ × 75 K = [[4.5e-3]] more than the glass", lambda: COOL_STRAIN),
    ("opens by δ = 2 r Δα ΔT = [[13.5]] nm (r = 1.5 µm)", lambda: 2 * 1.5e-6 * COOL_STRAIN * 1e9),
    ("its tensile stiffness in `sinter/glass` (E* = [[1.68]] GPa)", lambda: ESTAR_GLASS / 1e9),
)
rows(
    I,
    *[(f"| {label} | {a0} |", lambda a0=a0: neck_stretch_force(a0) * 1e6, lambda a0=a0: neck_strength(a0) * 1e6,
       lambda a0=a0: neck_stretch_force(a0) / neck_strength(a0)) for label, a0 in (("20 s neck", 0.21), ("180 s neck", 0.54))],
)


# Figure 4: the confocal test (examples/indentation/figure4.sh)
F4 = IREF + "figure4/"
F4T = F4 + "figure4.csv"
F4C = F4 + "controls_110C.csv"
F4N = F4 + "control_no_contact.csv"
F4_FILMS = {"a": ("unsintered", "T90.csv"), "b": ("90 C", "T90.csv"), "c": ("100 C", "T100.csv"),
            "d": ("110 C", "T110.csv")}


def f4(film, col, rel=F4T):
    return value(rel, col, film=film)


def f4_neck(key):
    """x/r_p of a film: the deposit's (the heating CSV's first row) or after the quench"""
    rel = F4 + F4_FILMS[key][1]
    return num(table(rel)[0 if key == "a" else -1]["x_over_rp"])


# Figure 4 cooled on the substrate (figure4.sh --cool-strain 4.5e-3)
F4CT = IREF + "figure4_cooled/figure4.csv"


def f4c(key, col):
    return value(F4CT, col, film=F4_FILMS[key][0])


def f4c_broken(key):
    return 100 * (1 - f4c(key, "bonded_after") / f4c(key, "bonded_before"))


def f4c_force_drop(key):
    return 100 * (1 - f4c(key, "P_peak") / f4(F4_FILMS[key][0], "P_peak"))


rows(
    I,
    *[((f"| ({k}) {label} |", "**Cooled on the substrate**"), lambda k=k: f4c(k, "bonded_before"),
       lambda k=k: f4c_broken(k), lambda k=k: f4c(k, "h_max") * 1e6, lambda k=k: f4c(k, "P_peak") * 1e3,
       lambda k=k: f4c(k, "recovered"))
      for k, label in (("a", "unsintered"), ("b", "90 °C"), ("c", "100 °C"), ("d", "110 °C"))],
)
claims(
    I,
    ("A quarter of the necks of the films below 110 °C break as they cool (their necks are small, x/r_p = "
     "[[0.037]]–[[0.055]]), and the largest force those films reach on the way to 5 µm falls by [[28]]–[[46]] %; "
     "the 110 °C film loses [[1.8]] % of its necks and its recovery stays at [[0.357]] ([[0.360]] without).",
     lambda: f4_neck("a"), lambda: f4_neck("c"), lambda: min(f4c_force_drop(k) for k in "abc"),
     lambda: max(f4c_force_drop(k) for k in "abc"), lambda: f4c_broken("d"), lambda: f4c("d", "recovered"),
     lambda: f4("110 C", "recovered")),
)


# Figure 4 with each contact's own yield pressure (figure4.sh --yield cavity)
F4Y = IREF + "figure4_cavity/"
F4YC = F4Y + "controls_110C.csv"


def cavity_limit(a_over_r):
    """sinter/glass/cavity's limit (MPa) of two equal spheres (tan beta = a / R_eff = 2 a / r)"""
    c = 2 / 3 * (1 + math.log(ESTAR_GLASS * 2 * a_over_r / (3 * GLASS["psg_Y"])))
    return GLASS["psg_Y"] * min(3.0, max(1.1, c)) / 1e6


def cavity_radius(c):
    """a / r at which the cavity value is c Y (two equal spheres)"""
    return 3 * GLASS["psg_Y"] * math.exp(1.5 * c - 1) / (2 * ESTAR_GLASS)


def f4y(key, col, rel=F4Y + "figure4.csv"):
    return value(rel, col, film=key)


claims(
    I,
    ("For PS (E*/Y = [[16.8]]) that is [[110]] MPa up to a = [[0.17]] r, [[140]] MPa at a = [[0.27]] r, "
     "[[182]] MPa at a = 0.5 r", lambda: ESTAR_GLASS / GLASS["psg_Y"], lambda: 1.1 * GLASS["psg_Y"] / 1e6,
     lambda: cavity_radius(1.1), lambda: 1.4 * GLASS["psg_Y"] / 1e6, lambda: cavity_radius(1.4),
     lambda: cavity_limit(0.5)),
    ("with the contact's E* = E/(2(1 − ν²)) and tan β = a/R_eff the rule gives [[148]] MPa at a = 0.3 r",
     lambda: cavity_limit(0.3)),
    ("The rule reaches 3 Y only at E* a/(Y R_eff) = [[99]]; a PS contact with a ≤ R_eff has at most [[16.8]], so "
     "its limit stays at or below [[1.82]] Y", lambda: 3 * math.exp(3.5), lambda: ESTAR_GLASS / GLASS["psg_Y"],
     lambda: cavity_limit(0.5) * 1e6 / GLASS["psg_Y"]),
    ("the limit of each contact's geometry lifts (d)'s recovery from [[0.360]] to [[0.474]], most of it at the tip "
     "contacts, and the two together by more than the sum of each alone ([[0.114]] against [[0.021]] + [[0.061]]).",
     lambda: f4y("110 C, fixed p_y everywhere", "recovered", F4YC), lambda: f4y("110 C", "recovered"),
     lambda: f4y("110 C", "recovered") - f4y("110 C, fixed p_y everywhere", "recovered", F4YC),
     lambda: f4y("110 C, cavity at the necks, fixed p_y at the tip", "recovered", F4YC)
     - f4y("110 C, fixed p_y everywhere", "recovered", F4YC),
     lambda: f4y("110 C, cavity at the tip, fixed p_y at the necks", "recovered", F4YC)
     - f4y("110 C, fixed p_y everywhere", "recovered", F4YC)),
)
claims(
    "doc/gran_sub_mod_sinter_glass.rst",
    ("leaves fewer than [[4]] steps per collision time", lambda: steps_per_collision()),
    ("For PS (:math:`E^*/Y = [[16.8]]`) and two equal spheres of radius *r*, :math:`p_y = 1.1 Y` up to "
     ":math:`a = [[0.17]] r`, and :math:`[[1.48]] Y` at :math:`a = 0.3 r`, :math:`[[1.82]] Y` at :math:`a = 0.5 r`.",
     lambda: ESTAR_GLASS / GLASS["psg_Y"], lambda: cavity_radius(1.1),
     lambda: cavity_limit(0.3) * 1e6 / GLASS["psg_Y"], lambda: cavity_limit(0.5) * 1e6 / GLASS["psg_Y"]),
)
rows(
    I,
    *[(f"| ({k}) {label}, cavity |", lambda k=k: f4y(F4_FILMS[k][0], "h_max") * 1e6,
       lambda k=k: f4y(F4_FILMS[k][0], "P_peak") * 1e3, lambda k=k: f4y(F4_FILMS[k][0], "h_r") * 1e6,
       lambda k=k: f4y(F4_FILMS[k][0], "recovered"),
       *([lambda: f4y("110 C", "E_red") / 1e6] if k == "d" else []))
      for k, label in (("a", "unsintered"), ("b", "90 °C"), ("c", "100 °C"), ("d", "110 °C"))],
    *[(prefix, lambda c=c: f4y(c, "h_max", F4YC if c != "110 C" else F4Y + "figure4.csv") * 1e6,
       lambda c=c: f4y(c, "h_r", F4YC if c != "110 C" else F4Y + "figure4.csv") * 1e6,
       lambda c=c: f4y(c, "recovered", F4YC if c != "110 C" else F4Y + "figure4.csv"))
      for prefix, c in (("| p_y = 140 MPa at every contact (the first table) |", "110 C, fixed p_y everywhere"),
                        ("| the cavity limit at the necks, 140 MPa at the tip contacts |",
                         "110 C, cavity at the necks, fixed p_y at the tip"),
                        ("| the cavity limit at the tip contacts, 140 MPa at the necks |",
                         "110 C, cavity at the tip, fixed p_y at the necks"),
                        ("| the cavity limit everywhere |", "110 C"))],
)



# Figure 4 on films as the experiment's (figure4.sh --press capillary --cool-strain 4.5e-3
# --heal --yield cavity), the dried films alone (press_alone/) and a 105 C film (T105/)
F4F = IREF + "figure4_film/"
F4FT = F4F + "figure4.csv"
F4F_PRESS = F4F + "press_alone/figure4.csv"
F4F_105 = F4F + "T105/figure4.csv"
F4F_HEAL = F4F + "heal_alone/figure4.csv"


def f4f(key, col, rel=F4FT):
    return value(rel, col, film=F4_FILMS[key][0] if key in F4_FILMS else key)


def f4f_neck(key, rel=None):
    rel = rel or F4F + F4_FILMS[key][1]
    return num(table(rel)[0 if key == "a" else -1]["x_over_rp"])


def f4f_broken(key):
    return 100 * (1 - f4f(key, "bonded_after") / f4f(key, "bonded_before"))


def f4f_healing(log, group):
    """the healing line of a film's test log (healing.txt: log.FILM:LINE): group 1 tau_rep,
    group 2 the largest healed fraction"""
    return logged(F4F + "healing.txt", rf"^log\.{log}:" + HEAL[1:], group)


def f4f_healed(log):
    return f4f_healing(log, 2)


def f4f_tau_rep(log):
    return f4f_healing(log, 1)


def f4f_stage(pattern, which=0):
    with open(path(F4F + "run.txt")) as f:
        return float(re.findall(pattern, f.read())[which])


def f4f_minutes():
    """the stages of the two calls: the deposit, the 100/110 C films, the 90 C film, the
    indentations"""
    return (f4f_stage(r"deposited .* \((\d+) s\)") / 60, f4f_stage(r"heated in (\d+) s", 0) / 60,
            f4f_stage(r"heated in (\d+) s", 1) / 60, f4f_stage(r"\[figure4\] done in (\d+) s") / 60)


rows(
    I,
    *[(f"| ({k}) {label}, the four |", lambda k=k: f4f_neck(k), lambda k=k: f4f(k, "bonded_before"),
       lambda k=k: f4f_broken(k), lambda k=k: f4f(k, "h_max") * 1e6, lambda k=k: f4f(k, "P_peak") * 1e3,
       lambda k=k: f4f(k, "h_r") * 1e6, lambda k=k: f4f(k, "recovered"), lambda k=k: f4f(k, "crater") * 1e6)
      for k, label in (("a", "unsintered"), ("b", "90 °C"), ("c", "100 °C"), ("d", "110 °C"))],
    (("| the model (the first table, `figure4/`) |", "One cause at a time on (d), each on the films it needs"),
     lambda: f4("110 C", "h_max") * 1e6, lambda: f4("110 C", "h_r") * 1e6, lambda: f4("110 C", "recovered"),
     lambda: f4("110 C", "E_red") / 1e6),
    (("| cooled on the substrate (`figure4_cooled/`) |", "One cause at a time on (d), each on the films it needs"), lambda: f4c("d", "h_max") * 1e6, lambda: f4c("d", "h_r") * 1e6,
     lambda: f4c("d", "recovered"), lambda: f4c("d", "E_red") / 1e6),
    (("| each contact's yield pressure (`figure4_cavity/`) |", "One cause at a time on (d), each on the films it needs"), lambda: f4y("110 C", "h_max") * 1e6,
     lambda: f4y("110 C", "h_r") * 1e6, lambda: f4y("110 C", "recovered"), lambda: f4y("110 C", "E_red") / 1e6),
    (("| healed bonds (`--heal`, poured films made again) |", "One cause at a time on (d), each on the films it needs"),
     lambda: f4f("d", "h_max", F4F_HEAL) * 1e6, lambda: f4f("d", "h_r", F4F_HEAL) * 1e6,
     lambda: f4f("d", "recovered", F4F_HEAL), lambda: f4f("d", "E_red", F4F_HEAL) / 1e6),
    (("| dried from a dispersion (`--press capillary`) |", "One cause at a time on (d), each on the films it needs"), lambda: f4f("d", "h_max", F4F_PRESS) * 1e6,
     lambda: f4f("d", "h_r", F4F_PRESS) * 1e6, lambda: f4f("d", "recovered", F4F_PRESS),
     lambda: f4f("d", "E_red", F4F_PRESS) / 1e6),
    (("| **the four together** (`figure4_film/`) |", "One cause at a time on (d), each on the films it needs"), lambda: f4f("d", "h_max") * 1e6, lambda: f4f("d", "h_r") * 1e6,
     lambda: f4f("d", "recovered"), lambda: f4f("d", "E_red") / 1e6),
    (("| no pressure limit and no bond failure anywhere (poured; `figure4/controls_110C.csv`) |", "One cause at a time on (d), each on the films it needs"), lambda: f4("110 C, elastic", "h_max", F4C) * 1e6,
     lambda: f4("110 C, elastic", "h_r", F4C) * 1e6, lambda: f4("110 C, elastic", "recovered", F4C)),
)
claims(
    I,
    ("with τ_rep = [[6.4e7]] s at 90 °C\nand [[2.4e4]] s at 100 °C, the largest healed fraction of a bond is "
     "[[0.032]] and [[0.229]] ([[0.861]]\nat 110 °C, where τ_rep = [[125.5]] s; [[0]] in the unsintered film",
     lambda: f4f_tau_rep(90), lambda: f4f_tau_rep(100), lambda: f4f_healed(90), lambda: f4f_healed(100),
     lambda: f4f_healed(110), lambda: f4f_tau_rep(110), lambda: f4f_healed("unsintered")),
    ("With the four, the cooling breaks [[99]]–[[100]] % of (a)'s and (b)'s necks and [[57]] % of (c)'s,\n"
     "against [[23]]–[[26]] % when the poured films are cooled alone",
     lambda: min(f4f_broken(k) for k in "ab"), lambda: max(f4f_broken(k) for k in "ab"), lambda: f4f_broken("c"),
     lambda: min(f4c_broken(k) for k in "ab"), lambda: max(f4c_broken(k) for k in "ab")),
    ("Those films are loose piles ([[1784]]–[[2396]]\nparticles drift up once the tip has gone) and give way at "
     "[[0.02]]–[[0.05]] mN", lambda: min(f4f(k, "risen_after") for k in "abc"),
     lambda: max(f4f(k, "risen_after") for k in "abc"), lambda: min(f4f(k, "P_peak") for k in "abc") * 1e3,
     lambda: max(f4f(k, "P_peak") for k in "abc") * 1e3),
    ("(d) loses [[3.9]] % of its necks.", lambda: f4f_broken("d")),
    ("The four together lift (d)'s recovery from\n  [[0.360]] to [[0.502]]", lambda: f4("110 C", "recovered"),
     lambda: f4f("d", "recovered")),
    ("the dried film ([[0.414]]) and each\n  contact's yield pressure ([[0.474]])",
     lambda: f4f("d", "recovered", F4F_PRESS), lambda: f4y("110 C", "recovered")),
    ("only without the\n  contacts' flattening and the necks' failure does the film come back ([[0.967]])",
     lambda: f4("110 C, elastic", "recovered", F4C)),
    ("has x/r_p = [[0.119]] and still reaches [[5]] µm,\n  with at most [[1.83]] mN; the 110 °C film "
     "(x/r_p = [[0.422]]) stops at the limit.",
     lambda: f4f_neck("d", F4F + "T105/T105.csv"), lambda: f4f("105 C", "h_max", F4F_105) * 1e6,
     lambda: f4f("105 C", "P_peak", F4F_105) * 1e3, lambda: f4f_neck("d")),
    ("healing alone, the poured 100 °C film gives way\n  at [[0.094]] mN against [[0.57]] mN",
     lambda: f4f("c", "P_peak", F4F_HEAL) * 1e3, lambda: f4("100 C", "P_peak") * 1e3),
    ("necks of more than [[0.12]] r_p, twice the model's [[0.057]]",
     lambda: f4f_neck("d", F4F + "T105/T105.csv"), lambda: f4f_neck("c")),
    ("The four together took [[40.6]] min", lambda: sum(f4f_minutes())),
    ("the pressed deposit [[2.9]] min, the 100 and 110 °C films\n[[21.8]] min two at a time, the 90 °C film "
     "[[6.5]] min, the four indentations [[9.5]] min.", *[lambda i=i: f4f_minutes()[i] for i in range(4)]),
)

def f4_stage(name, pattern):
    with open(path(F4 + name)) as f:
        return float(re.search(pattern, f.read()).group(1))


def f4_row(key, label):
    film = F4_FILMS[key][0]
    return ((f"| ({key}) {label} |", "| film | x/r_p | depth reached"), lambda: f4_neck(key),
            lambda: f4(film, "h_max") * 1e6,
            lambda: f4(film, "P_peak") * 1e3, lambda: f4(film, "h_r") * 1e6, lambda: f4(film, "recovered"),
            lambda: f4(film, "crater") * 1e6)


F4_WEAK = ("unsintered", "90 C", "100 C")
rows(
    I,
    f4_row("a", "unsintered"), f4_row("b", "90 °C"), f4_row("c", "100 °C"), f4_row("d", "110 °C"),
    ("| the model (the table above) |", lambda: f4("110 C", "h_max") * 1e6, lambda: f4("110 C", "h_r") * 1e6,
     lambda: f4("110 C", "recovered")),
    *[(prefix, lambda c=c: f4(c, "h_max", F4C) * 1e6, lambda c=c: f4(c, "h_r", F4C) * 1e6,
       lambda c=c: f4(c, "recovered", F4C))
      for prefix, c in (("| tip contacts without the pressure limit |", "110 C, tip contacts elastic"),
                        ("| no pressure limit and no bond failure anywhere |", "110 C, elastic"))],
)
claims(
    I,
    ("deposited with the 90 °C set ([[20.25]] µm thick)", lambda: num(table(F4 + "T90.csv")[0]["thickness_m"]) * 1e6),
    ("the box is four times the contact radius at 5 µm (sqrt(2 R h) = [[25]] µm)",
     lambda: math.sqrt(2 * 63.5e-6 * f4("unsintered", "h_max")) * 1e6),
    ("reach 5 µm within the force limit: **yes**, with at most [[0.16]] and [[0.14]] mN on the way",
     lambda: f4("unsintered", "P_peak") * 1e3, lambda: f4("90 C", "P_peak") * 1e3),
    ("The 100 °C film reaches 5 µm with at most [[0.57]] mN, a seventh of the limit: after 60 s at 100 °C its "
     "necks are x/r_p = [[0.055]] against [[0.041]] at 90 °C", lambda: f4("100 C", "P_peak") * 1e3,
     lambda: f4_neck("c"), lambda: f4_neck("b")),
    ("2 s into the heating x/r_p is [[0.051]] at 100 °C and [[0.371]] at 110 °C",
     lambda: value(F4 + "T100.csv", "x_over_rp", t_s=2), lambda: value(F4 + "T110.csv", "x_over_rp", t_s=2)),
    ("(d) reaches less: **yes**, it stops at the force limit at [[1.89]] µm.", lambda: f4("110 C", "h_max") * 1e6),
    ("a crater of [[1.5]]–[[1.8]] µm with almost no recovery ([[0.1]]–[[2.5]] %)",
     lambda: min(f4(c, "crater") for c in F4_WEAK) * 1e6, lambda: max(f4(c, "crater") for c in F4_WEAK) * 1e6,
     lambda: 100 * min(f4(c, "recovered") for c in F4_WEAK), lambda: 100 * max(f4(c, "recovered") for c in F4_WEAK)),
    ("it recovers [[36]] % of its depth (the target is 80 %).", lambda: 100 * f4("110 C", "recovered")),
    ("the mean surface under it is [[0.03]] µm lower than before and no particle is more than [[0.23]] µm lower",
     lambda: f4("110 C", "crater") * 1e6, lambda: f4("110 C", "max_down") * 1e6),
    ("h_r falls from [[1.21]] to [[0.68]] µm, and without any plasticity to [[0.045]] µm",
     lambda: f4("110 C", "h_r") * 1e6, lambda: f4("110 C, tip contacts elastic", "h_r", F4C) * 1e6,
     lambda: f4("110 C, elastic", "h_r", F4C) * 1e6),
    ("so in (a)–(c) [[307]]–[[448]] particles of the film drift upwards", lambda: min(f4(c, "risen_after") for c in F4_WEAK),
     lambda: max(f4(c, "risen_after") for c in F4_WEAK)),
    ("(`-var gap 10.6e-6 -var depth 1e-8`; at most [[1.5]] µN), has no particle more than [[0.15]] µm lower as "
     "the tip leaves it", lambda: value(F4N, "P_peak", film="unsintered, tip 10.6 um above") * 1e6,
     lambda: value(F4N, "max_down", film="unsintered, tip 10.6 um above") * 1e6),
    ("The heating stage took [[21]] min (3 heating runs, two at a time), the four indentations [[7.4]] min",
     lambda: f4_stage("figure4_heat_stage.txt", r"heated in (\d+) s") / 60,
     lambda: f4_stage("figure4_indent_stage.txt", r"done in (\d+) s") / 60),
    ("Both stages make [[28.4]] min for one command", lambda: (f4_stage("figure4_heat_stage.txt", r"heated in (\d+) s")
                                                          + f4_stage("figure4_indent_stage.txt", r"done in (\d+) s")) / 60),
)


claims(
    "README.md",
    ("| `bash examples/indentation/run.sh --ts \"20 60 180\" --sites 12` | [[49]] min for the [[36]] tests, two at a "
     "time, after `run.sh` |", lambda: s12_run()[1] * len(s12_sites(20)) * 3 / s12_run()[0],
     lambda: len(s12_sites(20)) * 3),
    ("| `bash examples/indentation/figure4.sh` | [[28.4]] min (the heating [[21]] min, the 4 indentations [[7.4]] min) |",
     lambda: (f4_stage("figure4_heat_stage.txt", r"heated in (\d+) s")
              + f4_stage("figure4_indent_stage.txt", r"done in (\d+) s")) / 60,
     lambda: f4_stage("figure4_heat_stage.txt", r"heated in (\d+) s") / 60,
     lambda: f4_stage("figure4_indent_stage.txt", r"done in (\d+) s") / 60),
)


# E_red over 12 sites (examples/indentation/run.sh --sites 12)
SITES12 = IREF + "sites/"


def s12(t, col):
    return value(SITES12 + "sites_summary.csv", col, t_s_s=t)


def s12_sites(t):
    return np.array([num(r["E_red_Pa"]) for r in table(SITES12 + "sites.csv") if float(r["t_s_s"]) == t])


def s12_row(t):
    figs = [lambda: s12(t, "E_red_mean_Pa") / 1e6, lambda: s12(t, "E_red_sd_Pa") / 1e6,
            lambda: s12(t, "recovered_mean"), lambda: s12(t, "recovered_sd")]
    if t != 20:
        figs += [lambda: s12(t, "ratio_of_means"), lambda: s12(t, "ratio_se"), lambda: s12(t, "site_ratio_mean"),
                 lambda: s12(t, "site_ratio_sd")]
    return ((f"| {t} |", "### E_red over 12 sites"), *figs)


def s12_unpaired_se(t):
    e1, e0 = s12_sites(t), s12_sites(20)
    r = e1.mean() / e0.mean()
    return r * math.sqrt(e1.var(ddof=1) / e1.size / e1.mean() ** 2 + e0.var(ddof=1) / e0.size / e0.mean() ** 2)


def s12_grid(axis):
    """the grid's spacing along x (0) or y (1), µm"""
    xy = np.loadtxt(path(SITES12 + "sites_offsets.txt"), ndmin=2)[:, axis]
    return np.min(np.diff(np.unique(xy))) * 1e6


rows(I, s12_row(20), s12_row(60), s12_row(180))
claims(
    I,
    ("a 4 × 3 grid over the 90 µm box ([[22.5]] µm apart in x, [[30]] µm in y;", lambda: s12_grid(0), lambda: s12_grid(1)),
    ("depth lies up to [[16.6]] µm from the tip's axis, so sites [[22.5]] µm apart share the edges of",
     lambda: max(column(SITES12 + "sites_summary.csv", "zone_radius_max_m")) * 1e6, lambda: s12_grid(0)),
    ("Zones that do not overlap would need a box of about 4 × [[33]] µm",
     lambda: 2 * max(column(SITES12 + "sites_summary.csv", "zone_radius_max_m")) * 1e6),
    ("(the delta method with the covariance; unpaired it would be [[0.19]]).", lambda: s12_unpaired_se(180)),
    ("not met**, [[1.49]] ± [[0.17]].", lambda: s12(180, "ratio_of_means"), lambda: s12(180, "ratio_se")),
    ("The centre alone gave [[1.69]] (the series above), within the scatter of single sites (per-site ratios "
     "[[1.52]] ± [[0.66]])", lambda: ind(INDENT, 180, "E_red_over_ref"), lambda: s12(180, "site_ratio_mean"),
     lambda: s12(180, "site_ratio_sd")),
    ("The spread between sites is [[18]] % of the mean at 20 s and [[39]] % at 180 s (E_red [[169]]–[[572]] MPa over "
     "the sites at 180 s), and the centre's [[162]] MPa at 20 s lies below the mean of [[211]] MPa.",
     lambda: 100 * s12(20, "E_red_sd_Pa") / s12(20, "E_red_mean_Pa"),
     lambda: 100 * s12(180, "E_red_sd_Pa") / s12(180, "E_red_mean_Pa"),
     lambda: s12_sites(180).min() / 1e6, lambda: s12_sites(180).max() / 1e6,
     lambda: ind(INDENT, 20, "E_red_Pa") / 1e6, lambda: s12(20, "E_red_mean_Pa") / 1e6),
    ("| E_red(180 s) / E_red(20 s) over 12 sites | [[1.49]] ± [[0.17]] (ratio of the means, standard error) |",
     lambda: s12(180, "ratio_of_means"), lambda: s12(180, "ratio_se")),
    ("[[28]] of the [[36]] tests took [[38.3]] min in one call, two at a time ([[8]] were reused from an interrupted "
     "first call): the [[36]] take [[49]] min at that rate",
     lambda: s12_run()[0], lambda: len(s12_sites(20)) * 3, lambda: s12_run()[1],
     lambda: len(s12_sites(20)) * 3 - s12_run()[0], lambda: len(s12_sites(20)) * 3,
     lambda: s12_run()[1] * len(s12_sites(20)) * 3 / s12_run()[0]),
)


# cooling on the substrate and healed bonds (run.sh --cool-strain 4.5e-3 --heal): 12 sites
# with both, and each alone on 6 of them; the per-site tables keyed by the site's offset
CH = IREF + "cooling_healing/"


def ch_sites(folder):
    """{(t_s, (x, y) in nm): row of sites.csv} of a folder of run.sh --sites"""
    offsets = np.loadtxt(path(folder + "sites_offsets.txt"), ndmin=2)
    out = {}
    for r in table(folder + "sites.csv"):
        x, y = offsets[int(r["site"]) - 1]
        out[(float(r["t_s_s"]), (round(x * 1e9), round(y * 1e9)))] = r
    return out


CH_SIX = sorted({k for (_, k) in ch_sites(CH + "cool/")})


@functools.lru_cache(maxsize=None)
def ch_stat(folder, six=False):
    """per t_s: mean and sd of E_red, mean recovered, mean share of necks broken by the
    cooling; and the ratio of the means 180 s / 20 s with its paired standard error"""
    d = ch_sites(folder)
    keys = [k for (t, k) in d if t == 20 and (not six or k in CH_SIX)]
    st = {}
    for t in (20.0, 180.0):
        e = np.array([num(d[(t, k)]["E_red_Pa"]) for k in keys])
        broken = [1 - num(d[(t, k)]["bonded_after"]) / num(d[(t, k)]["bonded_before"]) for k in keys
                  if "bonded_before" in d[(t, k)] and math.isfinite(num(d[(t, k)]["bonded_before"]))]
        st[t] = dict(E=e.mean() / 1e6, sE=e.std(ddof=1) / 1e6, n=len(keys),
                     rec=np.mean([num(d[(t, k)]["recovered"]) for k in keys]),
                     broken=100 * np.mean(broken) if broken else math.nan)
    ratio, se, _ = indentation_sites.ratio_of_means([dict(E_red=num(d[(180.0, k)]["E_red_Pa"])) for k in keys],
                                                  [dict(E_red=num(d[(20.0, k)]["E_red_Pa"])) for k in keys], False)
    st["ratio"], st["se"] = ratio, se
    return st


def ch_row(label, folder, six, cooled):
    st = lambda: ch_stat(folder, six)  # noqa: E731
    figs = [lambda: st()[20.0]["n"]]
    if cooled:
        figs += [lambda: st()[20.0]["broken"], lambda: st()[180.0]["broken"]]
    figs += [lambda: st()[20.0]["E"], lambda: st()[20.0]["sE"], lambda: st()[180.0]["E"], lambda: st()[180.0]["sE"],
             lambda: st()[20.0]["rec"], lambda: st()[180.0]["rec"], lambda: st()["ratio"], lambda: st()["se"]]
    return ((f"| {label} |", "### Cooled on the substrate, healed bonds"), *figs)


rows(I, ch_row("the model (`reference/sites`)", SITES12, False, False),
     ch_row("cooled and healed", CH + "both/", False, True),
     ch_row("the model, on 6 of the sites", SITES12, True, False),
     ch_row("cooled", CH + "cool/", True, True),
     ch_row("healed", CH + "heal/", True, False),
     ch_row("cooled and healed, on the 6", CH + "both/", True, True))


# each contact's yield pressure over the 12 sites (run.sh --sites 12 --yield cavity)
CAV = IREF + "cavity_sites/"


def cav_paired(t, col, scale=1.0):
    """paired mean difference (cavity - the model) over the 12 sites, its standard error,
    and the sites where it is positive"""
    a, b = ch_sites(SITES12), ch_sites(CAV)
    d = np.array([num(b[key][col]) - num(a[key][col]) for key in b if key[0] == t]) * scale
    return d.mean(), d.std(ddof=1) / math.sqrt(d.size), int((d > 0).sum())


def tip_range(folder, t):
    n = [num(r["tip_contacts"]) for r in table(folder + "sites.csv") if num(r["t_s_s"]) == t]
    return min(n), max(n)


def sites_row(label, folder):
    st = lambda: ch_stat(folder)  # noqa: E731
    return ((f"| {label} |", "### Each contact's yield pressure (`--yield cavity`)"), lambda: st()[20.0]["n"],
            lambda: tip_range(folder, 20)[0], lambda: tip_range(folder, 20)[1], lambda: tip_range(folder, 180)[0],
            lambda: tip_range(folder, 180)[1], lambda: st()[20.0]["E"], lambda: st()[20.0]["sE"],
            lambda: st()[180.0]["E"], lambda: st()[180.0]["sE"], lambda: st()[20.0]["rec"],
            lambda: st()[180.0]["rec"], lambda: st()["ratio"], lambda: st()["se"])


rows(I, ((ch_row("the model (`reference/sites`)", SITES12, False, False)[0][0],
          "### Each contact's yield pressure (`--yield cavity`)"), *ch_row("x", SITES12, False, False)[1:]),
     sites_row("each contact's yield pressure", CAV))
# a film dried from a dispersion, with the other three (run.sh --press 6.2e5 --cool-strain
# 4.5e-3 --heal --yield cavity), and the dried film alone on 6 of the sites
FILM = IREF + "film_sites/"
FILM6 = FILM + "press_alone/"
FILM_SECTION = "### A film dried from a dispersion, and the four together"


def film_row(label, folder, tips=True, cooled=False, six=False):
    st = lambda: ch_stat(folder, six)  # noqa: E731
    figs = [lambda: st()[20.0]["n"]]
    if tips:
        figs += [lambda t=t, i=i: tip_range(folder, t)[i] for t in (20, 180) for i in (0, 1)]
    if cooled:
        figs += [lambda: st()[20.0]["broken"], lambda: st()[180.0]["broken"]]
    figs += [lambda: st()[20.0]["E"], lambda: st()[20.0]["sE"], lambda: st()[180.0]["E"], lambda: st()[180.0]["sE"],
             lambda: st()[20.0]["rec"], lambda: st()[180.0]["rec"], lambda: st()["ratio"], lambda: st()["se"]]
    return ((f"| {label} |", FILM_SECTION), *figs)


def surface(state, col, scale=1e6):
    return value(FILM + "surface.csv", col, state=state) * scale


def deposit_thickness(log):
    return logged(FILM + log, r"^deposited: .* thickness (\S+) m") * 1e6


rows(I, film_row("the model (`reference/sites`)", SITES12, tips=False),
     film_row("each contact's yield pressure (`reference/cavity_sites`)", CAV),
     film_row("cooled and healed (`reference/cooling_healing/both`)", CH + "both/", tips=False, cooled=True),
     film_row("all four: dried, cooled, healed, each contact's yield pressure", FILM, cooled=True),
     film_row("the model, on 6 of the sites", SITES12, tips=False, six=True),
     film_row("dried alone, on the 6", FILM6),
     *[(f"| {st} |", lambda st=st: surface(st, "mean_height_m"), lambda st=st: surface(st, "sd_m"),
        lambda st=st: surface(st, "highest_above_mean_m"))
       for st in ("poured deposit", "pressed deposit", "poured 20 s", "pressed 20 s", "poured 180 s",
                  "pressed 180 s")])


def deposit_coordination(log):
    return logged(FILM + log, r"^deposited: .* coordination (\S+),")


def zone(t):
    return value(FILM + "sites_summary.csv", "zone_radius_max_m", t_s_s=t) * 1e6


claims(
    I,
    ("is thinner ([[14.93]] µm against [[15.22]] µm, the logs' \"deposited\"\n  lines) with a flatter top: its sd falls "
     "by [[19]] % and its highest point above the mean\n  from [[3.68]] to [[1.79]] µm. It has fewer contacts "
     "(coordination [[4.52]] against [[4.67]]): under\n  the plate it had [[5.42]]",
     lambda: deposit_thickness("log.deposit_4900_4271_press6.2e5"), lambda: deposit_thickness("log.deposit_4900_4271"),
     lambda: 100 * (1 - surface("pressed deposit", "sd_m") / surface("poured deposit", "sd_m")),
     lambda: surface("poured deposit", "highest_above_mean_m"), lambda: surface("pressed deposit", "highest_above_mean_m"),
     lambda: deposit_coordination("log.deposit_4900_4271_press6.2e5"),
     lambda: deposit_coordination("log.deposit_4900_4271"),
     lambda: logged(FILM + "log.deposit_4900_4271_press6.2e5", r"^pressed: .* coordination (\S+),")),
    ("(at 180 s, sd [[1.47]] against [[1.70]] µm)", lambda: surface("pressed 180 s", "sd_m"),
     lambda: surface("poured 180 s", "sd_m")),
    ("[[20]]–[[32]] on the tip at 20 s and [[5]]–[[12]] at 180 s, against\n  [[9]]–[[24]] and [[2]]–[[7]] on the poured "
     "layer", lambda: tip_range(FILM, 20)[0], lambda: tip_range(FILM, 20)[1], lambda: tip_range(FILM, 180)[0],
     lambda: tip_range(FILM, 180)[1], lambda: tip_range(CAV, 20)[0], lambda: tip_range(CAV, 20)[1],
     lambda: tip_range(CAV, 180)[0], lambda: tip_range(CAV, 180)[1]),
    ("[[315]] ± [[18]] MPa at 20 s and [[572]] ± [[210]] MPa at 180 s (the\n  model: [[211]] ± [[39]] and [[314]] ± "
     "[[122]]), and the 180 s film recovers [[0.51]] of its depth. The ratio\n  is [[1.81]] ± [[0.19]]",
     lambda: ch_stat(FILM)[20.0]["E"], lambda: ch_stat(FILM)[20.0]["sE"], lambda: ch_stat(FILM)[180.0]["E"],
     lambda: ch_stat(FILM)[180.0]["sE"], lambda: ch_stat(SITES12)[20.0]["E"], lambda: ch_stat(SITES12)[20.0]["sE"],
     lambda: ch_stat(SITES12)[180.0]["E"], lambda: ch_stat(SITES12)[180.0]["sE"], lambda: ch_stat(FILM)[180.0]["rec"],
     lambda: ch_stat(FILM)["ratio"], lambda: ch_stat(FILM)["se"]),
    ("on 6 of the sites E_red is [[292]] ± [[20]] MPa at\n  20 s and [[532]] ± [[236]] MPa at 180 s (the model on the "
     "same 6: [[225]] ± [[35]] and [[316]] ± [[103]]), with\n  [[13]]–[[19]] and [[5]]–[[10]] particles on the tip, and its "
     "20 s film recovers [[0.43]] of its depth ([[0.27]]).\n  The cooling and the healing take the 20 s recovery back "
     "down ([[0.26]] with all four), as\n  they do on the poured layer ([[0.15]] against [[0.26]]).",
     lambda: ch_stat(FILM6)[20.0]["E"], lambda: ch_stat(FILM6)[20.0]["sE"], lambda: ch_stat(FILM6)[180.0]["E"],
     lambda: ch_stat(FILM6)[180.0]["sE"], lambda: ch_stat(SITES12, True)[20.0]["E"],
     lambda: ch_stat(SITES12, True)[20.0]["sE"], lambda: ch_stat(SITES12, True)[180.0]["E"],
     lambda: ch_stat(SITES12, True)[180.0]["sE"], lambda: tip_range(FILM6, 20)[0], lambda: tip_range(FILM6, 20)[1],
     lambda: tip_range(FILM6, 180)[0], lambda: tip_range(FILM6, 180)[1], lambda: ch_stat(FILM6)[20.0]["rec"],
     lambda: ch_stat(SITES12, True)[20.0]["rec"], lambda: ch_stat(FILM)[20.0]["rec"],
     lambda: ch_stat(CH + "both/")[20.0]["rec"], lambda: ch_stat(SITES12)[20.0]["rec"]),
    ("not met** with all four,\n  [[1.81]] ± [[0.19]].", lambda: ch_stat(FILM)["ratio"], lambda: ch_stat(FILM)["se"]),
    ("from x/r_p = [[0.146]] at [[21]] s to [[0.361]] at [[180]] s", lambda: value(FILM + "layer_ts.csv", "x_over_rp", t_s=21),
     lambda: 21, lambda: value(FILM + "layer_ts.csv", "x_over_rp", t_s=180), lambda: 180),
    ("The sites are [[22.5]] µm apart, less than twice the largest zone radius at 20 s\n  ([[24.4]] µm)",
     lambda: comment(FILM + "sites_summary.csv", r"the sites are (\S+) m apart at least") * 1e6, lambda: zone(20)),
)
claims(
    I,
    ("lifts the 180 s recovery by [[0.092]] ± [[0.008]] (paired mean ± standard error; at every one of the [[12]] "
     "sites) and the 20 s recovery by [[0.006]] ± [[0.007]]; E_red moves by [[+5]] ± [[2]] MPa at 20 s and [[−8]] ± "
     "[[8]] MPa at 180 s", lambda: cav_paired(180.0, "recovered")[0], lambda: cav_paired(180.0, "recovered")[1],
     lambda: cav_paired(180.0, "recovered")[2], lambda: cav_paired(20.0, "recovered")[0],
     lambda: cav_paired(20.0, "recovered")[1], lambda: cav_paired(20.0, "E_red_Pa", 1e-6)[0],
     lambda: cav_paired(20.0, "E_red_Pa", 1e-6)[1], lambda: cav_paired(180.0, "E_red_Pa", 1e-6)[0],
     lambda: cav_paired(180.0, "E_red_Pa", 1e-6)[1]),
    ("A 180 s neck of the mean size (x/r_p = [[0.36]]) flattens at [[160]] MPa instead of 140; the 20 s necks "
     "([[0.14]]) and the new contacts under the tip start at [[110]] MPa", lambda: 0.36, lambda: cavity_limit(0.36),
     lambda: 0.14, lambda: cavity_limit(0.14)),
    ("**Target, E_red(180 s) / E_red(20 s) ≥ 4 over 12 sites: not met**, [[1.42]] ± [[0.18]]. The load still goes "
     "through a few particles, [[2]]–[[7]] at 180 s", lambda: ch_stat(CAV)["ratio"], lambda: ch_stat(CAV)["se"],
     lambda: tip_range(CAV, 180)[0], lambda: tip_range(CAV, 180)[1]),
)


TAU_REP = wlf.potentials(path("potentials/ps_110C_r1.5um.lmp"))["ps_taurep"]
claims(
    I,
    ("The cooling on the substrate breaks [[16.6]] % of the bonded necks of the 20 s layer and [[5.1]] % of the "
     "180 s layer's. With healing, the strongest bond of the 20 s layer has h = (20 s / [[125.5]] s)^(1/4) = "
     "[[0.632]],", lambda: ch_stat(CH + "both/")[20.0]["broken"], lambda: ch_stat(CH + "both/")[180.0]["broken"],
     lambda: TAU_REP, lambda: (20 / TAU_REP) ** 0.25),
    ("not met** with both, [[1.48]] ± [[0.14]] (the model: [[1.49]] ± [[0.17]]).",
     lambda: ch_stat(CH + "both/")["ratio"], lambda: ch_stat(CH + "both/")["se"],
     lambda: s12(180, "ratio_of_means"), lambda: s12(180, "ratio_se")),
    ("weakens the 20 s necks (h ≤ [[0.632]]) and lowers the 20 s film's recovery from [[0.27]] to [[0.19]] on the 6 "
     "sites, while its E_red rises from [[225]] to [[240]] MPa:", lambda: (20 / TAU_REP) ** 0.25,
     lambda: ch_stat(SITES12, True)[20.0]["rec"], lambda: ch_stat(CH + "heal/", True)[20.0]["rec"],
     lambda: ch_stat(SITES12, True)[20.0]["E"], lambda: ch_stat(CH + "heal/", True)[20.0]["E"]),
    ("breaks [[13.0]] % of the 20 s necks ([[4.8]] % at 180 s) before the test; the 20 s recovery falls from "
     "[[0.27]] to [[0.23]], E_red moves by less than [[2]] %.", lambda: ch_stat(CH + "cool/", True)[20.0]["broken"],
     lambda: ch_stat(CH + "cool/", True)[180.0]["broken"], lambda: ch_stat(SITES12, True)[20.0]["rec"],
     lambda: ch_stat(CH + "cool/", True)[20.0]["rec"],
     lambda: math.ceil(max(abs(ch_stat(CH + "cool/", True)[t]["E"] / ch_stat(SITES12, True)[t]["E"] - 1)
                           for t in (20.0, 180.0)) * 100)),
    ("**Both** break [[16.6]] % of the 20 s necks (the healed strength is lower) and lower the 20 s recovery to "
     "[[0.15]],", lambda: ch_stat(CH + "both/", True)[20.0]["broken"], lambda: ch_stat(CH + "both/", True)[20.0]["rec"]),
)


def run_minutes(rel):
    """(tests at sites that finished, minutes) of a reference call's output"""
    with open(path(rel)) as f:
        text = f.read()
    m = re.search(r"real\s+(\d+)m([\d.]+)s", text)
    return len(re.findall(r"site \d+ \(.*wall time", text)), int(m.group(1)) + float(m.group(2)) / 60


def s12_run():
    return run_minutes(SITES12 + "run.txt")


def count(rel, pattern):
    """lines of a reference call's output that match"""
    with open(path(rel)) as f:
        return len(re.findall(pattern, f.read()))


claims(
    "README.md",
    ("--heal --yield cavity` | [[82]] min in one command (the pressed layer deposited and sintered, then [[24]] tests",
     lambda: run_minutes(FILM + "run.txt")[1], lambda: run_minutes(FILM + "run.txt")[0]),
    ("--heal --yield cavity` | [[53]] min in one command ([[15]] heating cases, [[45]] indentations)",
     lambda: run_minutes(DRIED + "run.txt")[1], lambda: count(DRIED + "run.txt", "heated, held"),
     lambda: count(DRIED + "run.txt", r"indented \(")),
)


claims(
    "examples/layer/README.md",
    ("gives, bit for bit (the default [[180]] s run's CSV, `reference/layer_n1_default.csv`,\n  is "
     "`reference/conv_dt5e-4.csv`, made with `linear_history`, to all its digits)",
     lambda: last(DEF_CSV, "t_s") if same_file(DEF_CSV, CONV5) else math.nan),
    ("three history values per contact: [[0.845]] of the\n  instructions",
     lambda: cause("all_three") / cause("tangential_history")),
    ("\"Restart file has [[6]] history\n  values per contact, pair style granular has [[3]]: the first [[3]] are read",
     lambda: logged(LOG_DEF, r"Restart file has (\d+) history"),
     lambda: logged(LOG_DEF, r"pair style granular has (\d+)") if thermo_repeats(LOG_DEF, DEF_CSV) else math.nan,
     lambda: logged(LOG_DEF, r"the first (\d+) are read")),
)


def main():
    docs, raw = {}, {}
    failures = 0
    per_doc = {}
    for doc, text, figures in CLAIMS:
        n, m = per_doc.get(doc, (0, 0))
        per_doc[doc] = (n + 1, m + sum(f is not None for f in figures))
        if doc not in docs:
            with open(path(doc), encoding="utf-8") as f:
                raw[doc] = f.read()
            docs[doc] = flat(raw[doc])
        problems = []
        if isinstance(text, TableRow):
            try:
                text = text.text(raw[doc], len(figures))
            except LookupError as e:
                problems.append(str(e))
                text = text.prefix
        stated = re.findall(r"\[\[(.*?)\]\]", text)
        plain = flat(re.sub(r"\[\[(.*?)\]\]", r"\1", text))
        if len(stated) != len(figures) and not problems:
            problems.append(f"{len(stated)} figures marked, {len(figures)} functions")
        if plain not in docs[doc]:
            problems.append("statement not found verbatim in the doc")
        for s, fn in zip(stated, figures):
            if fn is None:
                continue
            try:
                x = fn()
                got = render(s, x)
            except Exception as e:    # a missing file or column is a failure, not a crash
                problems.append(f"{s}: {type(e).__name__}: {e}")
                continue
            if got != s:
                problems.append(f"stated {s}, the reference gives {got} ({x:.6g})")
        if problems:
            failures += 1
            print(f"FAIL {doc}: \"{plain}\"")
            for p in problems:
                print(f"     {p}")
    for doc, (n, m) in per_doc.items():
        print(f"{doc}: {n} claims, {m} figures")
    total = sum(m for _, m in per_doc.values())
    print(f"{len(CLAIMS)} claims, {total} figures, {failures} claims failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
