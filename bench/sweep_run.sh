#!/usr/bin/env bash
# Issue 14, goal 5: a sweep of 1,000 short runs (bench/sweep_short_runs.yaml, 10 s of box-barge
# roll decay each; 10 initial heels x 10 roll damping ratios x 10 KG) with `--jobs 1` and
# then `--jobs 2`, alternately REPEATS times, in one run, from an existing build; prints each
# pair's wall and CPU times and ratio, then the ratio of the medians, the CPU time of
# checking the sweep alone (`shipmotion validate`, one thread: the part that was serial), and
# checks that both sweep tables are identical every time.
#   bench/sweep_run.sh [BUILD_DIR] [CASES_PER_PARAMETER] [REPEATS]
#   (defaults: build, 10 -> 1,000 cases, 3)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
n="${2:-10}"
repeats="${3:-3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$root/bench/sweep_short_runs.yaml" "$work/base.yaml"
list() { awk -v n="$n" -v a="$1" -v b="$2" 'BEGIN { printf "["; for (i = 0; i < n; ++i)
  printf "%s%.6g", (i ? ", " : ""), a + (n > 1 ? (b - a) * i / (n - 1) : 0); printf "]" }'; }
cat >"$work/sweep.yaml" <<YAML
name: bench-sweep
base: base.yaml
parameters:
  simulation.initial_offset.roll_deg: $(list 1 10)
  vessel.damping.roll_damping_ratio: $(list 0.01 0.1)
  vessel.centre_of_gravity[2]: $(list 5.0 6.5)
YAML
for r in $(seq 1 "$repeats"); do
  for jobs in 1 2; do
    rm -rf "$work/out$jobs"
    /usr/bin/time -f "%e %U %S" -o "$work/time$jobs" "$build/shipmotion" sweep "$work/sweep.yaml" \
      --jobs "$jobs" --out "$work/out$jobs" >/dev/null
  done
  cmp -s "$work/out1/sweep.csv" "$work/out2/sweep.csv" || { echo "sweep tables differ" >&2; exit 1; }
  read -r w1 u1 s1 <"$work/time1"
  read -r w2 u2 s2 <"$work/time2"
  echo "$w1 $w2" >>"$work/walls"
  cases=$(($(wc -l <"$work/out1/sweep.csv") - 1))
  awk -v c="$cases" -v w1="$w1" -v w2="$w2" -v u1="$u1" -v s1="$s1" -v u2="$u2" -v s2="$s2" 'BEGIN {
    printf "sweep of %d cases: --jobs 1 wall %.2f s (cpu %.2f s), --jobs 2 wall %.2f s (cpu %.2f s): %.2fx\n",
           c, w1, u1 + s1, w2, u2 + s2, w1 / w2 }'
done
/usr/bin/time -f "%U %S" -o "$work/time_check" "$build/shipmotion" validate "$work/sweep.yaml" >/dev/null
read -r uc sc <"$work/time_check"
sort -n -k1,1 "$work/walls" | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }' >"$work/m1"
sort -n -k2,2 "$work/walls" | awk '{ a[NR] = $2 } END { print a[int((NR + 1) / 2)] }' >"$work/m2"
awk -v m1="$(cat "$work/m1")" -v m2="$(cat "$work/m2")" -v r="$repeats" -v uc="$uc" -v sc="$sc" 'BEGIN {
  printf "medians of %d: --jobs 1 %.2f s, --jobs 2 %.2f s: %.2fx; checking the sweep alone: cpu %.2f s\n",
         r, m1, m2, m1 / m2, uc + sc }'
