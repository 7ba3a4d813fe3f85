#!/usr/bin/env bash
# Quick start, command 2: set up, build and run the whole test suite.
#   SHIPMOTION_SANITIZE=1  also build and run the suite under ASan + UBSan (build-asan/), and
#                          parallel sweeps under ThreadSanitizer (build-tsan/)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# each phase's end and the seconds since the start, on stderr (CI's time budget is watched)
phase() { echo "shipmotion test: $1 done at ${SECONDS} s" >&2; }
source "$here/setup.sh"
phase "build"
jobs="$(nproc 2>/dev/null || echo 2)"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$jobs"
phase "tests"
if [ "${SHIPMOTION_SANITIZE:-0}" = 1 ]; then
  # warnings are gated by the normal build: GCC 12 gives false -Wmaybe-uninitialized
  # warnings inside <regex> and <functional> under the sanitizers
  BUILD_DIR="$SHIPMOTION_ROOT/build-asan" \
    CMAKE_ARGS="${CMAKE_ARGS:-} -DSHIPMOTION_SANITIZE=ON -DSHIPMOTION_WERROR=OFF -DSHIPMOTION_BENCH=OFF -DSHIPMOTION_PCH=ON" \
    source "$here/setup.sh"
  phase "ASan + UBSan build"
  # leaks inside Simbody's own libraries are suppressed (tests/lsan.supp); ours are errors.
  # The browser test (label browser) checks the pages in Chromium, not memory: the report's
  # C++ side runs under the sanitizers in the output tests, so the pass skips its slow demo.
  LSAN_OPTIONS="suppressions=$SHIPMOTION_ROOT/tests/lsan.supp" ctest --test-dir "$SHIPMOTION_ROOT/build-asan" --output-on-failure -j "$jobs" -LE browser
  phase "ASan + UBSan tests"
  # parallel sweeps, the stepping API's worker thread, the Froude-Krylov load's helper
  # thread and timeseries.csv's writer thread under ThreadSanitizer: only the command, the
  # sweep, API, fast wave-load and CSV writer tests are built (a data race is an error:
  # halt_on_error, exit code 66)
  BUILD_DIR="$SHIPMOTION_ROOT/build-tsan" BUILD_TARGET=shipmotion_cli \
    CMAKE_ARGS="${CMAKE_ARGS:-} -DSHIPMOTION_TSAN=ON -DSHIPMOTION_WERROR=OFF -DSHIPMOTION_BENCH=OFF -DSHIPMOTION_PCH=ON" \
    source "$here/setup.sh"
  cmake --build "$SHIPMOTION_ROOT/build-tsan" -j "$jobs" --target sweep_test api_test \
    wave_load_fast_test csv_number_writer_test
  phase "TSan build"
  tsan_out="$(mktemp -d)"
  (
    cd "$SHIPMOTION_ROOT/build-tsan"
    export TSAN_OPTIONS="halt_on_error=1 exitcode=66"
    ./tests/sweep_test --gtest_filter='SweepCases.ThreadsBuildTheCasesOneThreadBuilds:SweepInput.CheckedOnSeveralThreads*:SweepRun.*'
    ./tests/api_test
    ./tests/wave_load_fast_test --gtest_filter='FroudeKrylovFast.TwoThreads*'
    ./tests/csv_number_writer_test
    # an hour at 1 s rows: timeseries.csv written by its thread while the run goes on
    ./shipmotion run "$SHIPMOTION_ROOT/bench/loading_1h.yaml" --no-report --out "$tsan_out/run" \
      >/dev/null
    ./shipmotion sweep "$SHIPMOTION_ROOT/tests/data/scenarios/parallel_sweep.yaml" --jobs 2 \
      --out "$tsan_out/sweep"
  )
  rm -rf "$tsan_out"
  phase "TSan runs"
fi
