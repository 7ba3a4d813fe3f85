#!/usr/bin/env bash
# Issue 14's goal 2 measured side by side in one run: the whole `shipmotion run
# bench/loading_1h.yaml --no-report` process (start-up, the run, timeseries.csv and
# summary.json written), with the default integrator and with `integrator: auto`, against
# the SciPy solve of its linearised equations alone (bench/linearised_baseline.py), N times
# each (default 5, interleaved), with the medians of the wall times and of the process's CPU
# time (user + sys), and the Simbody run alone (simulation_bench, the same case built in
# code). Goal: the SciPy median / the process's median >= 3.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
n="${1:-5}"
if ! /usr/bin/python3 -c 'import scipy' 2>/dev/null; then
  sudo_cmd=(); [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends python3-scipy
fi
source "$root/scripts/setup.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
sed 's/^simulation:$/simulation:\n  integrator: auto/' "$root/bench/loading_1h.yaml" >"$tmp/loading_1h_auto.yaml"
grep -q 'integrator: auto' "$tmp/loading_1h_auto.yaml"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
# "wall CPU" (s) of one process, to the microsecond (/usr/bin/time rounds to 10 ms)
timed() {
  /usr/bin/python3 -c 'import resource, subprocess, sys, time
start = time.perf_counter()
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, check=True)
wall = time.perf_counter() - start
usage = resource.getrusage(resource.RUSAGE_CHILDREN)
print(f"{wall:.4f} {usage.ru_utime + usage.ru_stime:.4f}")' "$@"
}
for _ in $(seq "$n"); do
  timed "$BUILD_DIR/shipmotion" run "$root/bench/loading_1h.yaml" --out "$tmp/out" --no-report \
    >>"$tmp/process"
  timed "$BUILD_DIR/shipmotion" run "$tmp/loading_1h_auto.yaml" --out "$tmp/out_auto" --no-report \
    >>"$tmp/process_auto"
  /usr/bin/python3 "$root/bench/linearised_baseline.py" | tee -a "$tmp/scipy_lines" |
    sed -E 's/.*wall ([0-9.]+) s, cpu ([0-9.]+) s.*/\1 \2/' >>"$tmp/scipy"
done
tail -n 1 "$tmp/scipy_lines"
process_wall="$(awk '{print $1}' "$tmp/process" | median)"
process_cpu="$(awk '{print $2}' "$tmp/process" | median)"
auto_wall="$(awk '{print $1}' "$tmp/process_auto" | median)"
auto_cpu="$(awk '{print $2}' "$tmp/process_auto" | median)"
scipy_wall="$(awk '{print $1}' "$tmp/scipy" | median)"
scipy_cpu="$(awk '{print $2}' "$tmp/scipy" | median)"
awk -v n="$n" -v pw="$process_wall" -v pc="$process_cpu" -v aw="$auto_wall" -v ac="$auto_cpu" \
  -v sw="$scipy_wall" -v sc="$scipy_cpu" 'BEGIN {
  printf "shipmotion run --no-report, whole process (median of %d): wall %.4f s, CPU %.4f s\n", n, pw, pc
  printf "the same with integrator: auto (median of %d): wall %.4f s, CPU %.4f s\n", n, aw, ac
  printf "SciPy solve alone (median of %d): wall %.3f s, CPU %.3f s\n", n, sw, sc
  printf "ratio SciPy / process: %.2fx by wall time, %.2fx by CPU time (goal 3x)\n", sw / pw, sc / pc
  printf "ratio SciPy / process with auto: %.2fx by wall time, %.2fx by CPU time (goal 3x)\n", sw / aw, sc / ac
}'
"$BUILD_DIR/bench/simulation_bench" --benchmark_filter='CraneLoading.*(rk_merson|auto)' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true
