#!/usr/bin/env bash
# The whole-run real-time factor of the Froude-Krylov load on a mesh hull: `shipmotion run
# --no-report` of bench/wigley_jonswap_60s.yaml (Wigley hull, 2,638 triangles, 100-component
# JONSWAP sea) for each duration given, in one run of this script. Real-time factor =
# simulated time / CPU time of the process (user + sys; the machine is shared, so wall time is
# also printed), with the integrator's steps and force evaluations from summary.json.
#   bench/wigley_run.sh [BUILD_DIR] [DURATIONS_S]   (defaults: build, "60 3600")
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
durations="${2:-60 3600}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for duration in $durations; do
  sed "s/^  duration: .*/  duration: ${duration}/" "$root/bench/wigley_jonswap_60s.yaml" \
    >"$work/case.yaml"
  rm -rf "$work/out"
  /usr/bin/time -f "%e %U %S" -o "$work/time" "$build/shipmotion" run "$work/case.yaml" \
    --out "$work/out" --no-report >/dev/null
  read -r wall user sys <"$work/time"
  steps="$(grep -o '"steps": *[0-9]*' "$work/out/summary.json" | head -1 | grep -o '[0-9]*$')"
  evaluations="$(grep -o '"force_evaluations": *[0-9]*' "$work/out/summary.json" | head -1 |
    grep -o '[0-9]*$')"
  awk -v d="$duration" -v w="$wall" -v u="$user" -v s="$sys" -v n="$steps" -v e="$evaluations" \
    'BEGIN { printf "wigley jonswap %g s simulated: cpu %.2f s (%.1fx real time), wall %.2f s (%.1fx); %d steps, %d evaluations, %.2f ms cpu per evaluation\n",
                    d, u + s, d / (u + s), w, d / w, n, e, 1e3 * (u + s) / e }'
done
