#!/usr/bin/env bash
# What report.html and replay.html add to a run (issue 14, goal 4: at most 0.15 s on the
# 1 h loading case): the whole `shipmotion run` process on bench/loading_1h.yaml with and
# without --no-report, at 1 s rows (3,601) and at 0.1 s rows (36,001), median of N runs
# (default 7) each, of the wall time and of the CPU time (user + sys: on a shared machine the
# wall time also counts the other processes' turns).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$root/build}"
n="${1:-7}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
sed 's/output_interval: 1.0/output_interval: 0.1/' "$root/bench/loading_1h.yaml" >"$tmp/loading_1h_rows_0.1.yaml"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
column() { awk -v c="$1" '{print $c}' | median; }
for scenario in "$root/bench/loading_1h.yaml" "$tmp/loading_1h_rows_0.1.yaml"; do
  for flag in --no-report ""; do
    for _ in $(seq "$n"); do
      # shellcheck disable=SC2086
      /usr/bin/time -f "%e %U %S" -o "$tmp/time" "$BUILD_DIR/shipmotion" run "$scenario" \
        --out "$tmp/out" $flag >/dev/null
      awk '{printf "%s %.3f\n", $1, $2 + $3}' "$tmp/time"
    done >"$tmp/times"
    printf "%-28s %-12s median wall %.3f s, CPU %.3f s\n" "$(basename "$scenario")" \
      "${flag:-report}" "$(column 1 <"$tmp/times")" "$(column 2 <"$tmp/times")"
  done
done
