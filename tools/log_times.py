#!/usr/bin/env python3
"""Where a study's time goes: the loop time of every LAMMPS log in its output folders.

usage: log_times.py --run NAME DIR [--run NAME2 DIR2 ..] [--wall NAME=SECONDS ..] [--out CSV]

Each --run NAME DIR adds one row per LAMMPS log found under DIR (log.* files with a
"Loop time of" line): the sum of its runs' loop times, steps and ranks, and what the
run was, from its file name (the names examples/size/run.sh and examples/heating/run.sh
give their logs):

  deposit   log.deposit*                       the deposited layer
  branch    log.*_hold<h>                      a quench branch of the heating series
  test      log.T<T>_site<k>                   an indentation of the size series
  heating   log.T<T>, log.T<T>_nosinter        a heating run of the size series
            log.heating_T<T>*                  a case of the heating series (run.sh's
                                               names, e.g. heating_T100_dt5e-4)
  other     any other log

--wall NAME=SECONDS adds the wall time of the command that made run NAME (kind wall).
Core-seconds of a kind are its loop time times its ranks (one thread per rank); the
command's wall time also holds what runs outside LAMMPS's loops (setup, post-processing,
waiting jobs).
"""
import argparse
import contextlib
import csv
import math
import os
import re
import sys

KINDS = [    # the first that matches the whole name
    ("deposit", r"log\.deposit.*"),
    ("branch", r"log\..*_hold[0-9.]+"),
    ("test", r"log\.T[0-9.]+_site[0-9]+"),
    ("heating", r"log\.heating_T.*|log\.T[0-9.]+(_nosinter)?"),
]
LOOP = re.compile(r"Loop time of (\S+) on (\d+) procs for (\d+) steps")


def kind_of(name):
    for kind, pattern in KINDS:
        if re.fullmatch(pattern, name):
            return kind
    return "other"


def loop_times(log):
    """the 'Loop time of T on P procs for N steps' lines of a LAMMPS log: [(T, P, N)]"""
    out = []
    with open(log, errors="replace") as f:
        for line in f:
            m = LOOP.match(line)
            if m:
                out.append((float(m.group(1)), int(m.group(2)), int(m.group(3))))
    return out


def log_rows(run, top):
    rows = []
    for folder, _, files in sorted(os.walk(top)):
        for name in sorted(files):
            if not name.startswith("log."):
                continue
            loops = loop_times(os.path.join(folder, name))
            if not loops:
                continue
            rows.append(dict(run=run, kind=kind_of(name), log=os.path.relpath(os.path.join(folder, name), top),
                             seconds=f"{sum(t for t, _, _ in loops):.4f}", steps=sum(n for _, _, n in loops),
                             ranks=max(p for _, p, _ in loops)))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 2)[2])
    ap.add_argument("--run", nargs=2, action="append", metavar=("NAME", "DIR"), required=True,
                    help="a run of a study and its output folder (searched with its subfolders)")
    ap.add_argument("--wall", action="append", default=[], metavar="NAME=SECONDS",
                    help="the wall time of the command that made run NAME")
    ap.add_argument("--out", help="CSV file (default: standard output)")
    a = ap.parse_args(argv)
    rows = []
    for run, top in a.run:
        if not os.path.isdir(top):
            ap.error(f"--run {run}: no folder {top}")
        found = log_rows(run, top)
        if not found:
            ap.error(f"--run {run}: no LAMMPS log with a 'Loop time of' line under {top}")
        rows += found
    runs = [run for run, _ in a.run]
    for wall in a.wall:
        run, _, seconds = wall.partition("=")
        try:
            t = float(seconds)
        except ValueError:
            t = math.nan
        if run not in runs or not (t >= 0.0 and math.isfinite(t)):
            ap.error(f"--wall {wall}: not NAME=SECONDS with NAME one of the --run names and SECONDS >= 0")
        rows.append(dict(run=run, kind="wall", log="", seconds=f"{t:.2f}", steps="", ranks=""))
    with (open(a.out, "w", newline="") if a.out else contextlib.nullcontext(sys.stdout)) as f:
        w = csv.DictWriter(f, fieldnames=["run", "kind", "log", "seconds", "steps", "ranks"],
                           lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    totals = {}
    for r in rows:
        if r["kind"] != "wall":
            key = (r["run"], r["kind"])
            totals[key] = totals.get(key, 0.0) + float(r["seconds"]) * int(r["ranks"])
    for (run, kind), t in sorted(totals.items()):
        print(f"{run:>10} {kind:<8} {t / 60:8.1f} core-min", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
