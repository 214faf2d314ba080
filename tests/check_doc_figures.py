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

To cover another doc, add its claims to CLAIMS (one block per file, the helpers
below read CSV files, LAMMPS logs and benchmark tables).
"""
import csv
import math
import os
import re
import sys

import numpy as np

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools")
sys.path.insert(0, TOOLS)
import frenkel as frenkel_tools  # noqa: E402  (Frenkel, modified Frenkel, the free pair)

TOP = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                      os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


# ---- readers ----------------------------------------------------------------------

_cache = {}


def path(rel):
    return os.path.join(TOP, rel)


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


def loop_times(rel):
    """the 'Loop time of T on P procs for N steps' lines of a LAMMPS log: [(T, P, N)]"""
    out = []
    with open(path(rel)) as f:
        for line in f:
            m = re.match(r"Loop time of (\S+) on (\d+) procs for (\d+) steps", line)
            if m:
                out.append((float(m.group(1)), int(m.group(2)), int(m.group(3))))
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
    """column NAME of a time series at time t, interpolated linearly between its
    samples as tools/plot_layer.py and tools/analyze_contacts.py do"""
    return float(np.interp(t, column(rel, tcol), column(rel, name)))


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
LOG_N1 = "examples/layer/log.15Dec26.layer_n1.g++.2"
LOG_COMB = "examples/layer/log.15Dec26.layer_combined.g++.2"
LOG_GROW = "examples/layer/log.15Dec26.layer_combined_growth.g++.2"
LOG_TWO = "examples/two-particle/log.15Dec26.two-particle.n1.g++.1"
LOG_POKLUDA = "examples/two-particle/log.15Dec26.pokluda.g++.1"
INDENT = "examples/indentation/reference/indentation.csv"
LOG_INDENT = "examples/indentation/log.15Dec26.indent_ts60.g++.2"
HEAT = "examples/heating/reference/"
SERIES = HEAT + "series.csv"
LOG_HEAT = "examples/heating/log.15Dec26.heating_T100.g++.1"
SIZE = "examples/size/reference/size.csv"
SPLIT = "examples/size/reference/split.csv"
LOG_SIZE = "examples/size/log.15Dec26.size_r1.5_T110.g++.1"
BENCH = "bench/reference/bench_15Dec26.csv"
BENCH_C = "bench/reference/bench_15Dec26_combined.csv"


def lag(rel, t):
    """how far the mean neck of a layer run lies behind Frenkel at t (%)"""
    return 100.0 * (1.0 - at(rel, t, "x_over_rp") / frenkel(t))


def over_frenkel(rel, t):
    return at(rel, t, "x_over_rp") / frenkel(t)


def thickness_change(rel, t):
    """change of the layer's thickness since t = 0 (%)"""
    return 100.0 * (at(rel, t, "thickness_m") / at(rel, 0, "thickness_m") - 1.0)


def minutes(seconds):
    return seconds / 60.0


# ---- the claims ---------------------------------------------------------------------

CLAIMS = []


def claims(doc, *items):
    for text, *figures in items:
        CLAIMS.append((doc, text, figures))


claims(
    "README.md",
    ("The 180 s of sintering ([[900 000]] steps) take [[7.5]] minutes of loop time on 2 ranks",
     lambda: steps(LOG_N1), lambda: minutes(loop_time(LOG_N1))),
    ("its mean neck radius is within [[3.5]] % of Frenkel's law at 20 s and [[4.7]] % at 60 s",
     lambda: lag(N1, 20), lambda: lag(N1, 60)),
    ("| `bash examples/two-particle/run.sh` | [[2.0]] s (n = 1) and [[2.6]] s (growth) per run",
     lambda: loop_time(LOG_TWO), lambda: loop_time(LOG_POKLUDA)),
    ("| `bash examples/layer/run.sh` | [[7.5]] min |", lambda: minutes(loop_time(LOG_N1))),
    ("| `bash examples/layer/run.sh --model combined` (`combined-growth`) | [[8.8]] min ([[12.8]] min) |",
     lambda: minutes(loop_time(LOG_COMB)), lambda: minutes(loop_time(LOG_GROW))),
    ("| `bash examples/indentation/run.sh` | [[1.5]] min per indentation",
     lambda: minutes(loop_time(LOG_INDENT))),
    ("| `bash examples/heating/run.sh`, `series.sh` | [[36]] min for the 100 °C case on one rank |",
     lambda: minutes(loop_time(LOG_HEAT))),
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
    ("``examples/layer`` uses 0.3 µm: [[86]] neighbor-list builds in its [[900 000]] steps.",
     lambda: log_count(LOG_N1, "Neighbor list builds"), lambda: steps(LOG_N1)),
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
    ("[[86]] neighbour-list builds in the [[900 000]] steps of the layer example",
     lambda: log_count(LOG_N1, "Neighbor list builds"), lambda: steps(LOG_N1)),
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

# ---- the check ----------------------------------------------------------------------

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
        s = f"{mant}e{int(e)}"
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


def main():
    docs = {}
    failures = 0
    per_doc = {}
    for doc, text, figures in CLAIMS:
        per_doc[doc] = per_doc.get(doc, 0) + 1
        if doc not in docs:
            with open(path(doc), encoding="utf-8") as f:
                docs[doc] = flat(f.read())
        stated = re.findall(r"\[\[(.*?)\]\]", text)
        plain = flat(re.sub(r"\[\[(.*?)\]\]", r"\1", text))
        problems = []
        if len(stated) != len(figures):
            problems.append(f"{len(stated)} figures marked, {len(figures)} functions")
        if plain not in docs[doc]:
            problems.append("statement not found verbatim in the doc")
        for s, fn in zip(stated, figures):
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
    for doc, n in per_doc.items():
        print(f"{doc}: {n} claims")
    print(f"{len(CLAIMS)} claims, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
