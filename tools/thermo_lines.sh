#!/usr/bin/env bash
# Filter of LAMMPS's screen output for the examples' run.sh: passes on the thermo
# lines (header, data with the remaining time, "Loop time") and every ERROR and
# WARNING, each line as soon as LAMMPS has written it, to a terminal, a file or a
# pipe alike. A shell read loop, because Debian's awk (mawk) reads a pipe in
# blocks and held the thermo lines of a whole run back until it ended.
# usage: lmp ... | bash tools/thermo_lines.sh [--no-header]
header=1
[ "${1:-}" = "--no-header" ] && header=0
show=0
while IFS= read -r line || [ -n "$line" ]; do
  if [[ $line =~ ^\ +Step\  ]]; then
    show=1
    [ "$header" = 1 ] && printf '%s\n' "$line"
  elif [[ $line == "Loop time"* ]]; then
    show=0
    printf '%s\n' "$line"
  elif [[ $line == ERROR* || $line == WARNING* ]]; then
    printf '%s\n' "$line"
  elif [ "$show" = 1 ] && [[ $line =~ ^\ +[0-9]+\  ]]; then
    printf '%s\n' "$line"
  fi
done
