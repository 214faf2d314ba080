#!/usr/bin/env python3
"""Speed of the sinter model: force cost, parallel speed-up, growth, time to solution.

One invocation measures, on the machine it runs on:
1. force cost on a frozen packing (bench/in.force, 1 rank, no time integration, so
   every model sees the same contacts): LAMMPS's Pair time of pair_style granular
   with sinter, with hooke (same stiffness, damping and tangential model), and of
   pair_style gran/hooke/history, and of sinter/wlf at a uniform temperature;
   ratios sinter/hooke, sinter/classic and sinter/wlf / sinter, and of the hot
   necks' tangential (and rolling) neck/viscous over linear_history; the
   same evaluations on 2 ranks give each model's speed-up on the same contacts;
2. dynamics: the paper's 2178-particle layer sintering (examples/layer/in.sinter)
   for a fixed number of steps on 1 and 2 ranks (processor grid * * 1):
   atom-steps per second and the 2-rank speed-up; for comparison, the throughput
   of two independent 1-rank runs at once, LAMMPS's communication alone (the
   frozen packing with pair_style zero) and the speed-up these two lead one to
   expect;
3. growth: weak scaling (2178 particles on 1 rank, 4356 on 2) and the cost per
   atom-step on 2 ranks for 2178, 8712 and 34848 particles (the packing repeated
   in x and y, bench/in.replicate);
4. time to solution: the layer example's 180 s of sintering on 2 ranks,
   extrapolated from 2. (--full runs it, held and free); the example as run.sh runs
   it (free, its default time step) and, with --instructions, its instructions per
   simulated second on 1 rank; --before LMP runs the same with an earlier build at
   its time step (--before-dt) and with its own input (--before-top, a checkout of
   that version), interleaved, for the ratios. --solution runs only 4.
It prints a table and writes OUT/bench.csv. Timings on a shared machine are
noisy, and the noise only adds time: 1. and 2. are repeated, interleaved, and
the fastest run of each kind counts; the median of the ratios of runs of the
same repetition is printed as well.

usage: benchmark.py [--lmp build/lmp] [--out bench/out] [--quick] [--full] [--repeat 5] [--instructions]
                    [--solution] [--before LMP] [--before-top DIR] [--before-dt 2e-4] [--compare REF.csv]
"""
import argparse
import csv
import os
import platform
import re
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)
with open(os.path.join(TOP, "examples", "layer", "in.sinter")) as _f:    # its default time step
    DT = float(re.search(r"^variable\s+dt\s+index\s+(\S+)", _f.read(), re.M).group(1))
SINTER_STEPS = round(180.0 / DT)  # the layer example: 180 s of sintering
BENCH_DT = 2.0e-4   # the step of 2. and 3. (per-step figures, comparable with bench/reference)
EXAMPLE_T = {False: 180.0, True: 9.0}  # the example's sintering time in 4. (--quick: a smoke test)
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")


def lammps_cmd(lmp, np, inp, log, variables):
    """command line of a LAMMPS run (mpirun for np > 1) with -var settings"""
    cmd = ([] if np == 1 else ["mpirun", "-np", str(np)]) + [lmp, "-in", inp, "-log", log, "-screen", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    return cmd


def lammps(lmp, np, inp, log, variables, cwd):
    """run LAMMPS, stop with its log's tail on failure, return parse_log() of its log"""
    cmd = lammps_cmd(lmp, np, inp, log, variables)
    r = subprocess.run(cmd, cwd=cwd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        tail = open(os.path.join(cwd, log)).read()[-2000:] if os.path.exists(os.path.join(cwd, log)) else r.stdout
        sys.exit(f"ERROR: {' '.join(cmd)} failed:\n{tail}")
    return parse_log(os.path.join(cwd, log))


def parse_log(path):
    """Loop time, steps, atoms, ranks and the Pair time of the last run in a LAMMPS log."""
    text = open(path).read()
    loops = re.findall(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    pairs = re.findall(r"^Pair\s+\|\s+\S+\s+\|\s+(\S+)\s+\|", text, re.M)
    modifies = re.findall(r"^Modify\s+\|\s+\S+\s+\|\s+(\S+)\s+\|", text, re.M)
    loop, procs, steps, atoms = loops[-1]
    return dict(loop=float(loop), procs=int(procs), steps=int(steps), atoms=int(atoms),
                pair=float(pairs[-1]) if pairs else float("nan"),
                modify=float(modifies[-1]) if modifies else float("nan"))


def paired(a, b):
    """median of a[i] / b[i]: runs of one repetition ran back to back, so their
    ratio is spared the machine's slow changes of speed"""
    return statistics.median(x / y for x, y in zip(a, b))


def machine():
    cpu = "unknown CPU"
    try:
        for s in open("/proc/cpuinfo"):
            if s.startswith("model name"):
                cpu = s.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--lmp", default=os.path.join(TOP, "build", "lmp"))
    ap.add_argument("--out", default=os.path.join(HERE, "out"))
    ap.add_argument("--quick", action="store_true", help="a quarter of the steps (a smoke test)")
    ap.add_argument("--full", action="store_true", help="also run the 180 s of sintering on 2 ranks")
    ap.add_argument("--repeat", type=int, default=5,
                    help="interleaved repetitions of 1. and 2. (the fastest counts)")
    ap.add_argument("--instructions", action="store_true",
                    help="also count instructions with valgrind's callgrind (noise-free): those of 1., "
                         "and those per simulated second of the layer example on 1 rank")
    ap.add_argument("--solution", action="store_true",
                    help="only 4. as the user meets it: the layer example's default run (with --instructions "
                         "its count), not 1.-3.")
    ap.add_argument("--before", metavar="LMP",
                    help="4. also with this LAMMPS binary (an earlier build) at --before-dt, interleaved")
    ap.add_argument("--before-top", metavar="DIR",
                    help="a checkout of the earlier version: its examples/layer/in.sinter and potentials/ "
                         "for the --before runs (default: this tree's)")
    ap.add_argument("--before-dt", type=float, default=2e-4,
                    help="the time step of the --before runs (s; default 2e-4, the references' step)")
    ap.add_argument("--compare", metavar="REF",
                    help="print today's figures beside those of a reference bench.csv (and their ratio)")
    a = ap.parse_args(argv)
    if a.before and not (a.full or a.solution or a.instructions):
        ap.error("--before compares the layer example's runs: give --full, --solution or --instructions")
    lmp = os.path.abspath(a.lmp)
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    pot = os.path.join(TOP, "potentials")
    q = 4 if a.quick else 1
    rows = []

    def record(section, quantity, value, unit, note=""):
        rows.append(dict(section=section, quantity=quantity, value=value, unit=unit, note=note))
        print(f"  {quantity:<46} {value:>12.4g} {unit:<14} {note}", flush=True)

    print(f"machine: {machine()}")
    # the deposited packing (examples/layer's, or deposited here the same way)
    base = os.path.join(TOP, "examples", "layer", "out", "layer_2178_4271.restart")
    if not os.path.exists(base):
        base = os.path.join(out, "layer_2178_4271.restart")
        if not os.path.exists(base):
            print("depositing the 2178-particle layer (examples/layer/in.deposit, 2 ranks) ...", flush=True)
            lammps(lmp, 2, os.path.join(TOP, "examples", "layer", "in.deposit"), "log.deposit",
                   dict(potentials=pot, natoms=2178, L=60e-6, seed=4271, restart=base, dt=1.5e-4), out)
    if a.solution:
        print(f"4. time to solution, the layer example as run.sh runs it ({EXAMPLE_T[a.quick]:g} s of sintering, 2 ranks)")
        example_solution(a, lmp, out, dict(potentials=pot, restart=base, t_end=EXAMPLE_T[a.quick]), record)
        return write_rows(a, out, rows)

    packs = {2178: base}
    for m, (mx, my) in {4356: (2, 1), 8712: (2, 2), 34848: (4, 4)}.items():
        packs[m] = os.path.join(out, f"layer_{m}.restart")
        if not os.path.exists(packs[m]):
            lammps(lmp, 1, os.path.join(HERE, "in.replicate"), f"log.replicate_{m}",
                   dict(potentials=pot, restart=base, mx=mx, my=my, out=packs[m]), out)

    in_force = os.path.join(HERE, "in.force")
    print(f"1. force cost, frozen 2178-particle packing, 1 and 2 ranks (fastest of {a.repeat} interleaved runs)")
    nforce = 4000 // q
    times = {m: [] for m in ("sinter", "wlf", "combined", "grow", "viscous", "viscous_rolling",
                             "hooke", "classic")}
    # the same evaluations on 2 ranks, interleaved with the 1-rank ones: the
    # speed-up LAMMPS's own models reach on the same contacts
    loops = {(m, np): [] for m in times for np in (1, 2)}
    modify_times = {m: [] for m in times}
    for _ in range(a.repeat):
        for model in times:
            for np in (1, 2):
                r = lammps(lmp, np, in_force, f"log.force_{model}_{np}",
                           dict(potentials=pot, restart=base, model=model, steps=nforce), out)
                loops[(model, np)].append(r["loop"])
                if np == 1:
                    modify_times[model].append(r["modify"])
                if np == 1:
                    times[model].append(r["pair"])
    pair = {m: min(v) for m, v in times.items()}
    med = {m: statistics.median(v) for m, v in times.items()}
    for m in times:
        record("force", f"Pair time, {m}, {nforce} evaluations", pair[m], "s",
               f"median {med[m]:.4g}, max {max(times[m]):.4g}")
    record("force", "ratio sinter / hooke (pair granular)", pair["sinter"] / pair["hooke"], "",
           f"goal <= 1.10; median of paired runs {paired(times['sinter'], times['hooke']):.3f}")
    record("force", "ratio sinter / gran/hooke/history", pair["sinter"] / pair["classic"], "",
           f"median of paired runs {paired(times['sinter'], times['classic']):.3f}")
    record("force", "ratio sinter/wlf / sinter (uniform temperature, heat none)", pair["wlf"] / pair["sinter"],
           "", f"goal <= 1.15; median of paired runs {paired(times['wlf'], times['sinter']):.3f}")
    record("force", "ratio sinter/combined / sinter (Pair)", pair["combined"] / pair["sinter"], "",
           f"median of paired runs {paired(times['combined'], times['sinter']):.3f}")
    record("force", "ratio sinter + tangential neck/viscous / sinter + linear_history (Pair)",
           pair["viscous"] / pair["sinter"], "",
           f"goal <= 1.10; median of paired runs {paired(times['viscous'], times['sinter']):.3f}")
    record("force", "ratio sinter + tangential and rolling neck/viscous / sinter + linear_history",
           pair["viscous_rolling"] / pair["sinter"], "",
           f"median of paired runs {paired(times['viscous_rolling'], times['sinter']):.3f}")
    record("force", "fix sinter/grow: Modify time / Pair time of sinter/combined",
           min(modify_times["grow"]) / pair["combined"], "",
           f"median {statistics.median(modify_times['grow']) / pair['combined']:.3f}")
    record("force", "loop time ratio sinter/combined + sinter/grow / sinter/combined",
           min(loops[("grow", 1)]) / min(loops[("combined", 1)]), "",
           f"median of paired runs {paired(loops[('grow', 1)], loops[('combined', 1)]):.3f}")
    for m in times:
        record("force", f"speed-up 2 ranks / 1 rank, {m}, frozen packing",
               min(loops[(m, 1)]) / min(loops[(m, 2)]), "",
               f"median of paired runs {paired(loops[(m, 1)], loops[(m, 2)]):.3f}")
    if a.instructions:
        ir = {}
        for model in times:
            cg = os.path.join(out, f"callgrind.{model}")
            cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={cg}",
                   "--toggle-collect=LAMMPS_NS::PairGranular::compute(int, int)",
                   "--toggle-collect=LAMMPS_NS::PairGranHookeHistory::compute(int, int)"] + \
                lammps_cmd(lmp, 1, in_force, "none",
                           dict(potentials=pot, restart=base, model=model, steps=200))
            subprocess.run(cmd, cwd=out, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
            tot = subprocess.run(["callgrind_annotate", cg], stdout=subprocess.PIPE, text=True).stdout
            ir[model] = int(re.search(r"([\d,]+) \(100.0%\)\s+PROGRAM TOTALS", tot).group(1).replace(",", ""))
        record("force", "instructions in Pair, sinter / hooke (callgrind)", ir["sinter"] / ir["hooke"], "",
               "deterministic")
        record("force", "instructions in Pair, sinter / gran/hooke/history", ir["sinter"] / ir["classic"], "",
               "deterministic")
        record("force", "instructions in Pair, sinter/wlf / sinter (callgrind)", ir["wlf"] / ir["sinter"], "",
               "deterministic")
        record("force", "instructions in Pair, sinter + neck/viscous / sinter + linear_history",
               ir["viscous"] / ir["sinter"], "", "deterministic; goal <= 1.10")
        record("force", "instructions in Pair, sinter + neck/viscous (tangential, rolling) / sinter",
               ir["viscous_rolling"] / ir["sinter"], "", "deterministic")

    in_sinter = os.path.join(TOP, "examples", "layer", "in.sinter")

    def sinter_vars(natoms, steps, name, dt=BENCH_DT):
        """in.sinter for a number of steps, output only at the start and the end; the film
        held by its substrate (fixed box, friction), the set-up of bench/reference"""
        t_end = steps * dt
        return dict(potentials=pot, restart=packs[natoms], t_end=t_end, every=t_end, dump_every=t_end,
                    name=name, lateral="fixed", friction="yes", dt=dt)

    def sinter_run(natoms, np, steps, repeat=1, dt=BENCH_DT):
        """the fastest of repeat runs of examples/layer/in.sinter"""
        best = None
        for _ in range(repeat):
            r = lammps(lmp, np, in_sinter, f"log.sinter_{natoms}_{np}",
                       sinter_vars(natoms, steps, f"bench_{natoms}_{np}", dt), out)
            best = r if best is None or r["loop"] < best["loop"] else best
        return best

    print(f"2. dynamics, 2178-particle layer sintering (n = 1), fastest of {a.repeat} interleaved runs")
    nsteps = 20000 // q
    # Each repetition runs, one after the other:
    # - the layer on 1 and on 2 ranks;
    # - two independent 1-rank runs at once: what the machine's two cores give
    #   at best (their throughput over one run's);
    # - the frozen packing with pair_style zero on 1 and 2 ranks: LAMMPS's
    #   communication alone (same cutoff, ghosts and messages), as the extra
    #   time per step on 2 ranks over half the 1-rank time.
    # With those two, T2 = T1 / throughput + comm is the speed-up to expect of
    # a balanced layer (not a bound: a 2-rank run holds half the atoms per
    # core, two 1-rank runs all of them). All are sampled alike, so their
    # fastest runs compare.
    runs = {1: [], 2: []}
    pair_of_runs = []
    zero = {1: [], 2: []}
    for _ in range(a.repeat):
        for np in (1, 2):
            runs[np].append(sinter_run(2178, np, nsteps))
        procs = []
        for k in (0, 1):
            cmd = lammps_cmd(lmp, 1, in_sinter, f"log.pair_of_runs_{k}",
                             sinter_vars(2178, nsteps, f"bench_pair_{k}"))
            procs.append(subprocess.Popen(cmd, cwd=out, env=ENV, stdout=subprocess.DEVNULL))
        for p in procs:
            if p.wait() != 0:
                sys.exit(f"ERROR: {' '.join(p.args)} failed (log.pair_of_runs_* in {out})")
        pair_of_runs.append(max(parse_log(os.path.join(out, f"log.pair_of_runs_{k}"))["loop"] for k in (0, 1)))
        for np in (1, 2):
            r = lammps(lmp, np, in_force, f"log.force_zero_{np}",
                       dict(potentials=pot, restart=base, model="zero", steps=nsteps), out)
            zero[np].append(r["loop"] / r["steps"])
    r1 = min(runs[1], key=lambda r: r["loop"])
    r2 = min(runs[2], key=lambda r: r["loop"])
    rate1 = r1["atoms"] * r1["steps"] / r1["loop"]
    rate2 = r2["atoms"] * r2["steps"] / r2["loop"]
    record("dynamics", "atom-steps/s, 2178 particles, 1 rank", rate1, "1/s", f"{nsteps} steps")
    record("dynamics", "atom-steps/s, 2178 particles, 2 ranks", rate2, "1/s", f"{nsteps} steps")
    record("dynamics", "speed-up 2 ranks / 1 rank", rate2 / rate1, "",
           f"goal >= 1.8; median of paired runs "
           f"{paired([r['loop'] for r in runs[1]], [r['loop'] for r in runs[2]]):.3f}")
    throughput = 2 * r1["loop"] / min(pair_of_runs)
    record("dynamics", "two 1-rank runs at once: throughput / one run", throughput, "",
           f"the machine's two cores; median of paired runs "
           f"{paired([2 * r['loop'] for r in runs[1]], pair_of_runs):.3f}")
    record("dynamics", "speed-up 2 ranks / the two cores' throughput", rate2 / rate1 / throughput, "",
           "goal >= 0.90")
    comm = min(zero[2]) - 0.5 * min(zero[1])
    t1, t2 = r1["loop"] / r1["steps"], r2["loop"] / r2["steps"]
    record("dynamics", "LAMMPS communication per step on 2 ranks", comm * 1e6, "us",
           f"no forces; {comm / t2:.1%} of a 2-rank step")
    record("dynamics", "expected: T1 / (T1 / throughput + communication)", t1 / (t1 / throughput + comm), "",
           "from the machine's throughput and LAMMPS's communication")

    print("3. growth")
    grow_rep = max(1, a.repeat // 2)
    rw = sinter_run(4356, 2, nsteps, grow_rep)
    eff = t1 / (rw["loop"] / rw["steps"])
    record("growth", "weak scaling: time/step 2178 on 1 rank / 4356 on 2", eff, "", "1 = ideal")
    cost = {}
    for natoms, steps in ((2178, nsteps), (8712, nsteps // 4), (34848, nsteps // 16)):
        r = r2 if natoms == 2178 else sinter_run(natoms, 2, steps, grow_rep)
        cost[natoms] = 2 * r["loop"] / (r["atoms"] * r["steps"]) * 1e6
        record("growth", f"core-us per atom-step, {natoms} particles, 2 ranks", cost[natoms], "us",
               f"{r['steps']} steps")

    print("4. time to solution, layer example (180 s of sintering, 2 ranks)")
    est = SINTER_STEPS * 2178 / rate2
    record("solution", "estimated from 2. (2 ranks)", est, "s", f"{SINTER_STEPS} steps")
    if a.full:
        r = sinter_run(2178, 2, SINTER_STEPS, dt=DT)
        record("solution", "measured loop time (2 ranks)", r["loop"], "s", f"{SINTER_STEPS} steps")
    example_solution(a, lmp, out, dict(potentials=pot, restart=base, t_end=EXAMPLE_T[a.quick]), record)
    return write_rows(a, out, rows)


def example_solution(a, lmp, out, base_vars, record):
    """4. as the user meets it: the layer example's default run (in.sinter, free set-up,
    180 s) on 2 ranks (--full, --solution), its instructions per simulated second on 1
    rank (--instructions); with --before, the same with an earlier build at its time
    step, interleaved: after, before, after, ... (--solution: --repeat times, the fastest
    of each counts)"""
    def input_of(top):
        return os.path.join(top, "examples", "layer", "in.sinter")

    builds = [("", lmp, {}, input_of(TOP))]
    if a.before:
        # the earlier build with its own input and parameter files (--before-top) at its step
        top = os.path.abspath(a.before_top or TOP)
        builds.append((" before", os.path.abspath(a.before),
                       dict(dt=a.before_dt, potentials=os.path.join(top, "potentials")), input_of(top)))
    if a.full or a.solution:
        order = [b for _ in range(a.repeat if a.solution else 1) for b in builds]
        if a.before:
            order.append(builds[0])    # every run of the earlier build between two of this one
        loops = {label: [] for label, _, _, _ in builds}
        for label, binary, extra, inp in order:
            name = f"example{label.strip()}_{len(loops[label])}"
            loops[label].append(lammps(binary, 2, inp, f"log.{name}", dict(base_vars, name=name, **extra), out))
        best = {label: min(runs, key=lambda r: r["loop"]) for label, runs in loops.items()}
        for label, r in best.items():
            record("solution", f"measured loop time, the example's default set-up (2 ranks){label}",
                   r["loop"], "s", f"{r['steps']} steps, free layer, fastest of {len(loops[label])}")
        if a.before:
            after, before = best[""], best[" before"]
            record("solution", "the example's loop time / before (2 ranks)", after["loop"] / before["loop"], "",
                   "goal <= 0.4")
            record("solution", "the example's time per step / before (2 ranks)",
                   after["loop"] / after["steps"] / (before["loop"] / before["steps"]), "",
                   f"{after['steps']} and {before['steps']} steps")
    if a.instructions:
        # counted inside the run loop only (Verlet::run), per simulated second: 0.4 s of
        # sintering on 1 rank
        t_sim = 0.4
        ir = {}
        for label, binary, extra, inp in builds:
            name = f"callgrind_layer{label.strip()}"
            cg = os.path.join(out, name)
            cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={cg}",
                   "--toggle-collect=LAMMPS_NS::Verlet::run(int)"] + \
                lammps_cmd(binary, 1, inp, f"log.{name}", dict(base_vars, t_end=t_sim, name=name, **extra))
            subprocess.run(cmd, cwd=out, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
            tot = subprocess.run(["callgrind_annotate", cg], stdout=subprocess.PIPE, text=True).stdout
            ir[label] = int(re.search(r"([\d,]+) \(100.0%\)\s+PROGRAM TOTALS", tot).group(1).replace(",", ""))
            steps = parse_log(os.path.join(out, f"log.{name}"))["steps"]
            record("solution", f"instructions per simulated second, layer example, 1 rank{label}",
                   ir[label] / t_sim, "1/s", f"callgrind in Verlet::run, {steps} steps of the default set-up")
        if a.before:
            record("solution", "instructions per simulated second / before", ir[""] / ir[" before"], "",
                   "deterministic; goal <= 0.4")


def write_rows(a, out, rows):
    """check the figures, write OUT/bench.csv, compare with --compare's"""
    bad = [r["quantity"] for r in rows if not (r["value"] > 0.0 and r["value"] < float("inf"))]
    if bad:
        sys.exit(f"ERROR: benchmark figures that are not positive and finite: {bad}")
    path = os.path.join(out, "bench.csv")
    with open(path, "w", newline="") as f:
        f.write(f"# {machine()}; {time.strftime('%Y-%m-%d %H:%M')}\n")
        w = csv.DictWriter(f, fieldnames=["section", "quantity", "value", "unit", "note"])
        w.writeheader()
        w.writerows(rows)
    print(f"-> {path}")
    if a.compare:
        compare(rows, a.compare)
    return 0


def compare(rows, ref_path):
    """today's figures beside a reference CSV's, by quantity, with today / reference"""
    with open(ref_path, newline="") as f:
        ref = {r["quantity"]: float(r["value"])
               for r in csv.DictReader(line for line in f if not line.startswith("#"))}
    print(f"compared with {ref_path}:")
    print(f"  {'quantity':<58} {'today':>11} {'reference':>11} {'ratio':>7}")
    for r in rows:
        if r["quantity"] in ref:
            old = ref[r["quantity"]]
            ratio = r["value"] / old if old else float("nan")
            print(f"  {r['quantity']:<58} {r['value']:>11.4g} {old:>11.4g} {ratio:>7.3f}")
    measured = {r["quantity"] for r in rows}
    missing = [q for q in ref if q not in measured]
    if missing:
        print(f"  not measured today: {len(missing)} of the reference's figures")


if __name__ == "__main__":
    sys.exit(main())
