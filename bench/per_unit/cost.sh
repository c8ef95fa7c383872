#!/usr/bin/env bash
# Per-unit cost of a benchmark program, independent of the machine's load (issue 18):
# allocations (an LD_PRELOAD malloc counter) and, with --callgrind, instructions
# (valgrind --tool=callgrind), each as the slope between two sizes, so start-up and
# shutdown cancel out. --threads 1.
#   bench/per_unit/cost.sh [--callgrind] TEAMD PROGRAM_DIR MAS2J 'SED' N1 N2
# SED rewrites the program's .asl files for a size, %N% standing for it, e.g.
#   bench/per_unit/cost.sh --callgrind build/cli/teamd bench/programs/ring ring.mas2j \
#     's/hops(500000)/hops(%N%)/' 2000 12000      # allocations and instructions per hop
set -euo pipefail
callgrind=0
[ "${1:-}" = --callgrind ] && { callgrind=1; shift; }
[ $# = 6 ] || { sed -n 2,10p "$0"; exit 2; }
teamd=$(realpath "$1"); program=$(realpath "$2"); mas=$3; pattern=$4; n1=$5; n2=$6
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc -O2 -shared -fPIC -o "$work/count_malloc.so" "$(dirname "$0")/count_malloc.c"
measure() {  # prints "allocations instructions" for size $1
  rm -rf "$work/p" && cp -r "$program" "$work/p"
  for f in "$work"/p/*.asl; do sed -i "${pattern//%N%/$1}" "$f"; done
  local allocs instr=0
  allocs=$(cd "$work/p" && LD_PRELOAD="$work/count_malloc.so" "$teamd" --threads 1 "$mas" 2>&1 >/dev/null |
           awk '/^ALLOCS/ {print $2}')
  if [ $callgrind = 1 ]; then
    instr=$(cd "$work/p" && valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" \
            "$teamd" --threads 1 "$mas" 2>&1 >/dev/null | awk '/Collected/ {print $4}')
  fi
  echo "$allocs $instr"
}
read -r a1 i1 < <(measure "$n1")
read -r a2 i2 < <(measure "$n2")
echo "allocations: $a1 at $n1, $a2 at $n2: $(( (a2 - a1) / (n2 - n1) )) per unit"
[ $callgrind = 1 ] && echo "instructions: $i1 at $n1, $i2 at $n2: $(( (i2 - i1) / (n2 - n1) )) per unit"
exit 0
