#!/usr/bin/env python3
"""ctest progress_live: the thermo lines of a run.sh reach the user while LAMMPS
runs, not all at its end, whether the output goes to a pipe, a file or a terminal.

usage: check_progress.py OUTDIR [--lines REGEX] [--clean DIR] -- COMMAND...

--lines: the progress lines to time (default: LAMMPS thermo data lines);
--clean: a folder removed before each start (a command that reuses its outputs).

The command (a shortened layer run) is started three times: stdout into a pipe
read line by line, into a file that is polled, and into a pseudo-terminal. Each
thermo data line is time-stamped when it first becomes readable. Held-back
output arrives in one burst when the run ends; live output is spread over the
run. The check: at least half of the data lines were readable more than 1 s
and more than 20 % of the run's duration before the command ended.
"""
import os
import pty
import re
import shutil
import subprocess
import sys
import time

THERMO = re.compile(rb"^ +[0-9]+ ")


def stamp_lines(fd, stamps, buf):
    """read what fd has, time-stamp each completed thermo data line"""
    try:
        data = os.read(fd, 65536)
    except OSError:    # a pty's reader gets EIO once the writer has gone
        return False
    if not data:
        return False
    buf += data
    *lines, rest = buf.split(b"\n")
    now = time.monotonic()
    for line in lines:
        if THERMO.match(line.rstrip(b"\r")):
            stamps.append(now)
    buf[:] = rest
    return True


def run_pipe(cmd):
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE)
    stamps, buf = [], bytearray()
    while stamp_lines(p.stdout.fileno(), stamps, buf):
        pass
    return stamps, p.wait()


def run_file(cmd, path):
    stamps, seen = [], 0
    with open(path, "wb") as out:
        p = subprocess.Popen(cmd, stdout=out)
        while True:
            done = p.poll() is not None
            with open(path, "rb") as f:
                lines = [l for l in f.read().split(b"\n")[:-1] if THERMO.match(l)]
            now = time.monotonic()
            stamps += [now] * (len(lines) - seen)
            seen = len(lines)
            if done:
                return stamps, p.returncode
            time.sleep(0.05)


def run_pty(cmd):
    master, slave = pty.openpty()
    p = subprocess.Popen(cmd, stdout=slave)
    os.close(slave)
    stamps, buf = [], bytearray()
    while stamp_lines(master, stamps, buf):
        pass
    os.close(master)
    return stamps, p.wait()


def main():
    global THERMO
    out = sys.argv[1]
    opts = sys.argv[2:sys.argv.index("--")]
    cmd = sys.argv[sys.argv.index("--") + 1:]
    clean = None
    while opts:
        key, value, opts = opts[0], opts[1], opts[2:]
        if key == "--lines":
            THERMO = re.compile(value.encode())
        elif key == "--clean":
            clean = value
        else:
            sys.exit(f"check_progress.py: unknown option {key}")
    os.makedirs(out, exist_ok=True)
    failed = []
    for how in ("pipe", "file", "terminal"):
        if clean:
            shutil.rmtree(clean, ignore_errors=True)
        start = time.monotonic()
        if how == "pipe":
            stamps, rc = run_pipe(cmd)
        elif how == "file":
            stamps, rc = run_file(cmd, os.path.join(out, "progress_file.txt"))
        else:
            stamps, rc = run_pty(cmd)
        end = time.monotonic()
        lead = [end - s for s in stamps]
        margin = max(1.0, 0.2 * (end - start))
        early = sum(1 for l in lead if l > margin)
        print(f"[progress] {how}: exit {rc}, {len(stamps)} thermo lines in {end - start:.1f} s; "
              f"readable before the end by {', '.join(f'{l:.1f}' for l in lead)} s; "
              f"{early} earlier than {margin:.1f} s", flush=True)
        if rc != 0:
            failed.append(f"{how}: exit code {rc}")
        elif len(stamps) < 4:
            failed.append(f"{how}: only {len(stamps)} thermo lines")
        elif early < len(stamps) / 2:
            failed.append(f"{how}: thermo lines held back until the end of the run")
    for f in failed:
        print("FAIL", f)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
