#!/usr/bin/env bash
# Both sides of the tree benchmark, alternated: Pinocchio's two builds, then ours and k, RUNS times
# (default 3), each run with the C++ harness's statistic (best of 7 rounds of the median of
# 101 passes over the 256 configurations). Prints each side's best run, and the ratios.
#
#   bench/trees/alternate.sh [RUNS]
#
# On a shared machine another job's load lands on one side or the other; alternating the
# sides and keeping each side's best run compares them at the quietest moment each had.
# Environment as bench/trees/run.sh (PIN_VENV, PYTHON, OUT).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
out="${OUT:-$repo/target/trees-bench}"
runs="${1:-3}"
log="$(mktemp -d)"
trap 'rm -rf "$log"' EXIT

BUILD_ONLY=1 OUT="$out" "$here/run.sh"
(cd "$repo" && cargo bench -p jacobian-bench --bench trees --no-run 2>/dev/null)
for r in $(seq "$runs"); do
    echo "run $r of $runs" >&2
    "$out/pinocchio_bench_lib" "$repo/tests/trees" >> "$log/lib"
    "$out/pinocchio_bench_inline" "$repo/tests/trees" >> "$log/inline"
    (cd "$repo" && TREES_PASSES_ONLY=1 cargo bench -p jacobian-bench --bench trees 2>/dev/null) \
        | awk '/C\+\+ harness.s statistic/ {on = 1; getline; next} on && NF == 5 {print $1, "limbs", $2, $5; print $1, "com_jac", $3, "-"; print $1, "gravity", $4, "-"}' \
        >> "$log/ours"
done

# Each side's best: "robot quantity ns" lines.
best() { awk '{k = $1 " " $2; if (!(k in b) || $3 < b[k]) b[k] = $3} END {for (k in b) print k, b[k]}' "$@" | sort; }
grep -E ' (limbs|com_jac|gravity) ' "$log/lib" | awk '{print $1, $2, $3}' > "$log/lib.rows"
grep -E ' (limbs|com_jac|gravity) ' "$log/inline" | awk '{print $1, $2, $3}' > "$log/inline.rows"
best "$log/lib.rows" > "$log/lib.best"
best "$log/inline.rows" > "$log/inline.best"
awk '{print $1, $2, $3}' "$log/ours" > "$log/ours.rows"
awk '$4 != "-" {print $1, $2, $4}' "$log/ours" > "$log/k.rows"
best "$log/ours.rows" > "$log/ours.best"
best "$log/k.rows" > "$log/k.best"

echo "best of $runs alternated runs, ns per call; ratio Pinocchio lib / ours (inline / ours); k: the limbs' joint columns only"
echo "| robot | quantity | Pinocchio lib | Pinocchio inline | ours | k | Pinocchio / ours |"
echo "|---|---|---:|---:|---:|---:|---:|"
key() { awk '{print $1 "/" $2, $3}' "$1"; }
join <(key "$log/lib.best") <(key "$log/inline.best") | join - <(key "$log/ours.best") | join -a 1 -e - -o auto - <(key "$log/k.best") \
    | awk '{split($1, k, "/"); kt = ($5 == "-") ? "-" : sprintf("%.0f", $5); printf "| %s | %s | %.0f | %.0f | %.0f | %s | %.1fx (%.1fx) |\n", k[1], k[2], $2, $3, $4, kt, $2 / $4, $3 / $4}'
