#!/usr/bin/env bash
# Runs one program of tests/jason (NAME/NAME.mas2j in its folder) with teamd and compares
# its stdout with expected.txt, the output Jason 3.3.2 printed for it.
# usage: run_one.sh TEAMD_BINARY PROGRAM_DIR
set -u
teamd=$1 dir=$2
name=$(basename "$dir")
out=$(cd "$dir" && timeout --kill-after=5 60 "$teamd" --threads 1 "$name.mas2j" < /dev/null)
rc=$?
if ! diff <(printf '%s\n' "$out") "$dir/expected.txt"; then echo "FAIL $name"; exit 1; fi
[ "$rc" = 0 ] || { echo "FAIL $name: status $rc"; exit 1; }
echo "PASS $name"
