#!/usr/bin/env bash
# Builds the libFuzzer target for the scenario reader with clang (build-fuzz/) and runs it
# on a seed corpus made from scenarios/*.yaml.
#   FUZZ_SECONDS  how long to run (default 300)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
missing=()
for pkg in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=(); [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
BUILD_DIR="$root/build-fuzz" BUILD_TARGET=scenario_reader_fuzz CMAKE_ARGS="-DCMAKE_CXX_COMPILER=clang++ -DSHIPMOTION_FUZZ=ON -DSHIPMOTION_BENCH=OFF" \
  source "$root/scripts/setup.sh"
corpus="$root/build-fuzz/corpus"
mkdir -p "$corpus"
cp "$root"/scenarios/*.yaml "$corpus/"
cd "$root/build-fuzz"
ASAN_OPTIONS=detect_leaks=0 ./scenario_reader_fuzz -max_total_time="${FUZZ_SECONDS:-300}" -max_len=8192 \
  -timeout=10 "$corpus"
