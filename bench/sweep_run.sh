#!/usr/bin/env bash
# Issue 14, goal 5: a sweep of 1,000 short runs (bench/sweep_short_runs.yaml, 10 s of box-barge
# roll decay each; 10 initial heels x 10 roll damping ratios x 10 KG) with `--jobs 1` and
# then `--jobs 2`, in one run, from an existing build; prints both wall times and the ratio,
# and checks that both sweep tables are identical.
#   bench/sweep_run.sh [BUILD_DIR] [CASES_PER_PARAMETER]   (defaults: build, 10 -> 1,000 cases)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
n="${2:-10}"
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
for jobs in 1 2; do
  /usr/bin/time -f "%e %U %S" -o "$work/time$jobs" "$build/shipmotion" sweep "$work/sweep.yaml" \
    --jobs "$jobs" --out "$work/out$jobs" >/dev/null
done
cmp -s "$work/out1/sweep.csv" "$work/out2/sweep.csv" || { echo "sweep tables differ" >&2; exit 1; }
read -r w1 u1 s1 <"$work/time1"
read -r w2 u2 s2 <"$work/time2"
cases=$(($(wc -l <"$work/out1/sweep.csv") - 1))
awk -v c="$cases" -v w1="$w1" -v w2="$w2" -v u1="$u1" -v s1="$s1" -v u2="$u2" -v s2="$s2" 'BEGIN {
  printf "sweep of %d cases: --jobs 1 wall %.2f s (cpu %.2f s), --jobs 2 wall %.2f s (cpu %.2f s): %.2fx\n",
         c, w1, u1 + s1, w2, u2 + s2, w1 / w2 }'
