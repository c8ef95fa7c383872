#!/usr/bin/env bash
# Runs one program of tests/jason through teamd and compares its stdout and exit status with
# what Jason 3.3.2 printed for it (expected.txt, expected.rc; recorded by scripts/jason-expect).
#
# usage: run_program.sh TEAMD PROGRAM_DIR
# The comparison is NAME/compare's first line (default exact), as in ../shared/conformance:
#   exact | sorted | filter:REGEX | filter-sorted:REGEX | count:REGEX=N (one per line)
#   | unnamed-vars (exact, with Jason's fresh variable names _23 and teamd's _0 read as _)
#   | fresh-vars (exact, with the fresh variables of each line renamed _V1, _V2 ... in order of
#     appearance, as scripts/jason-compare does: which of them are the same variable counts)
# Several expected*.txt files mean Jason prints one of them (it is not deterministic there).
set -u
case $1 in */*) teamd=$(cd "$(dirname "$1")" && pwd)/$(basename "$1");; *) teamd=$1;; esac
dir=$(cd "$2" && pwd)
mas2j=$(basename "$(ls "$dir"/*.mas2j | head -1)")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
limit=$(cat "$dir/time-limit" 2>/dev/null || echo 20)
(cd "$dir" && timeout --kill-after=5 $((limit + 10)) "$teamd" --threads 1 --max-time "$limit" "$mas2j" \
   > "$tmp/out" 2> "$tmp/err" < /dev/null)
rc=$?
want_rc=$(cat "$dir/expected.rc" 2>/dev/null || echo 0)
mode=exact; [ -f "$dir/compare" ] && mode=$(head -1 "$dir/compare")
ok=0
fresh_vars() { perl -pe 'my %n; my $i = 0; s/(?<![A-Za-z0-9_])_[0-9]+\b/$n{$&} \/\/= "_V" . ++$i/ge' "$1"; }
for e in "$dir"/expected*.txt; do
  case "$mode" in
    exact)  cmp -s "$tmp/out" "$e" && ok=1;;
    sorted) cmp -s <(sort "$tmp/out") <(sort "$e") && ok=1;;
    unnamed-vars) cmp -s <(sed -E 's/(^|[^A-Za-z0-9_])_[0-9]+/\1_/g' "$tmp/out") \
                         <(sed -E 's/(^|[^A-Za-z0-9_])_[0-9]+/\1_/g' "$e") && ok=1;;
    fresh-vars) cmp -s <(fresh_vars "$tmp/out") <(fresh_vars "$e") && ok=1;;
    filter:*) re="${mode#filter:}"; cmp -s <(grep -E "$re" "$tmp/out") <(grep -E "$re" "$e") && ok=1;;
    filter-sorted:*) re="${mode#filter-sorted:}"
      cmp -s <(grep -E "$re" "$tmp/out" | sort) <(grep -E "$re" "$e" | sort) && ok=1;;
    count:*) ok=1
      while IFS= read -r c; do c="${c#count:}"; re="${c%=*}"; want="${c##*=}"
        [ "$(grep -cE "$re" "$tmp/out")" = "$want" ] || ok=0; done < "$dir/compare";;
    *) echo "unknown comparison '$mode' in $dir/compare"; exit 2;;
  esac
done
[ "$rc" = "$want_rc" ] || ok=0
if [ $ok = 1 ]; then echo "PASS $(basename "$dir")"; exit 0; fi
echo "FAIL $(basename "$dir") (comparison $mode, status $rc, Jason's $want_rc)"
diff "$dir/expected.txt" "$tmp/out" | head -40
sed 's/^/stderr: /' "$tmp/err" | head -20
exit 1
