#!/usr/bin/env bash
# The whole-run real-time factor of the Froude-Krylov load on a mesh hull: `shipmotion run
# --no-report` of bench/wigley_jonswap_60s.yaml (Wigley hull, 2,638 triangles, 100-component
# JONSWAP sea, 60 s simulated), from an existing build. Real-time factor = simulated time /
# CPU time of the process (user + sys; the machine is shared, so wall time is also printed).
#   bench/wigley_run.sh [BUILD_DIR] [DURATION_S]   (defaults: build, 60)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
duration="${2:-60}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
sed "s/^  duration: .*/  duration: ${duration}/" "$root/bench/wigley_jonswap_60s.yaml" >"$work/case.yaml"
/usr/bin/time -f "%e %U %S" -o "$work/time" "$build/shipmotion" run "$work/case.yaml" \
  --out "$work/out" --no-report >/dev/null
read -r wall user sys <"$work/time"
awk -v d="$duration" -v w="$wall" -v u="$user" -v s="$sys" 'BEGIN {
  printf "wigley jonswap %g s simulated: cpu %.2f s (%.1fx real time), wall %.2f s (%.1fx)\n",
         d, u + s, d / (u + s), w, d / w }'
