#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages, only when missing) and builds shipmotion.
# Sourced or run by scripts/demo.sh, scripts/test.sh and .ci/run.
#   BUILD_DIR     build directory (default: build)
#   CMAKE_ARGS    extra arguments for the configure step
#   BUILD_TARGET  build only this target (default: all)
set -euo pipefail

SHIPMOTION_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$SHIPMOTION_ROOT/build}"

packages=(build-essential cmake ninja-build libsimbody-dev libeigen3-dev libyaml-cpp-dev libgtest-dev
          libbenchmark-dev chromium libnetcdf-dev pkg-config
          nlohmann-json3-dev libcli11-dev libboost-dev pybind11-dev python3-dev python3-numpy
          python3-pytest python3-matplotlib)
missing=()
for pkg in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$pkg")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "shipmotion setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs="$(nproc 2>/dev/null || echo 2)"
# a new build directory uses Ninja: it compiles a layer's files while the layers below it
# are still compiling (the Makefile generator waits for each library), so both cores stay
# busy; an existing build directory keeps the generator it was made with
generator=()
[ -f "$BUILD_DIR/CMakeCache.txt" ] || generator=(-G Ninja)
# shellcheck disable=SC2086
cmake -S "$SHIPMOTION_ROOT" -B "$BUILD_DIR" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j "$jobs" ${BUILD_TARGET:+--target "$BUILD_TARGET"}
