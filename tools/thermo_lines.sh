#!/usr/bin/env bash
# Filter of LAMMPS's screen output for the examples' run.sh: passes on the thermo
# lines (header, data with the remaining time, "Loop time") and every ERROR and
# WARNING, each line as soon as LAMMPS has written it, to a terminal, a file or a
# pipe alike. A shell read loop, because Debian's awk (mawk) reads a pipe in
# blocks and held the thermo lines of a whole run back until it ended.
# usage: lmp ... | bash tools/thermo_lines.sh [--no-header] [--prefix TEXT]
# (--prefix: put TEXT before each line, for runs that share a terminal)
header=1 prefix=""
while [ $# -gt 0 ]; do
  case "$1" in
    --no-header) header=0; shift ;;
    --prefix) prefix=$2; shift 2 ;;
    *) echo "thermo_lines.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
show=0
while IFS= read -r line || [ -n "$line" ]; do
  if [[ $line =~ ^\ +Step\  ]]; then
    show=1
    [ "$header" = 1 ] && printf '%s%s\n' "$prefix" "$line"
  elif [[ $line == "Loop time"* ]]; then
    show=0
    printf '%s%s\n' "$prefix" "$line"
  elif [[ $line == ERROR* || $line == WARNING* ]]; then
    printf '%s%s\n' "$prefix" "$line"
  elif [ "$show" = 1 ] && [[ $line =~ ^\ +[0-9]+\  ]]; then
    printf '%s%s\n' "$prefix" "$line"
  fi
done
