#!/usr/bin/env bash
# Issue 4's speed goal measured side by side: the Simbody run of the crane-loading case and
# its linearised SciPy baseline (bench/linearised_baseline.py), in one run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if ! /usr/bin/python3 -c 'import scipy' 2>/dev/null; then
  sudo_cmd=(); [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends python3-scipy
fi
source "$root/scripts/setup.sh"
"$BUILD_DIR/bench/simulation_bench" --benchmark_filter='CraneLoading.*rk_merson' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true
/usr/bin/python3 "$root/bench/linearised_baseline.py"
