#!/usr/bin/env bash
# Command 2: install what is missing, build, run the whole test suite. Four stages:
#   1. Debug build, every test (unit, integration, fault, ui; UI tests with -platform offscreen
#      on their own command line, see tests/CMakeLists.txt)
#   2. AddressSanitizer + UndefinedBehaviorSanitizer build, unit, integration and fault tests
#      (any finding aborts the test that made it)
#   3. libFuzzer targets built with clang, each run briefly on its seed corpus
#   4. ThreadSanitizer build of the threaded tests (scripts/tsan.sh: a report in the checked set
#      fails; the event-loop set is shown, see there)
# SPLINECELL_SKIP_SANITIZERS=1, SPLINECELL_SKIP_FUZZ=1 or SPLINECELL_SKIP_TSAN=1 leave out stage
# 2, 3 or 4 (quicker local runs); SPLINECELL_FUZZ_SECONDS sets the fuzzing time per target (default 20).
# Benchmarks are built but not run here: `cmake --build build/debug --target bench`.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh

JOBS=$(nproc)
stages=0

echo "== stage 1: Debug build and every test (build/debug)"
cmake -S . -B build/debug -G Ninja -DCMAKE_BUILD_TYPE=Debug
cmake --build build/debug -j"$JOBS"
ctest --test-dir build/debug --output-on-failure -j"$JOBS" --timeout 900
stages=$((stages + 1))
# A CI machine's disk is bounded and its clone is thrown away: the Debug tree has served.
if [ "${CI:-}" = true ]; then rm -rf build/debug; fi

if [ "${SPLINECELL_SKIP_SANITIZERS:-0}" != 1 ]; then
  echo "== stage 2: AddressSanitizer + UBSan build, unit/integration/fault tests (build/asan)"
  cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSPLINECELL_SANITIZE=address,undefined \
    -DSPLINECELL_BUILD_BENCHMARKS=OFF -DSPLINECELL_BUILD_UI_TESTS=OFF
  cmake --build build/asan -j"$JOBS"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build/asan --output-on-failure -j"$JOBS" --timeout 1800 -L 'unit|integration|fault' \
    -E 'integration/packaging'
  stages=$((stages + 1))
fi

if [ "${SPLINECELL_SKIP_FUZZ:-0}" != 1 ]; then
  echo "== stage 3: libFuzzer targets (build/fuzz)"
  bash scripts/fuzz.sh "${SPLINECELL_FUZZ_SECONDS:-20}"
  stages=$((stages + 1))
fi

if [ "${SPLINECELL_SKIP_TSAN:-0}" != 1 ]; then
  echo "== stage 4: ThreadSanitizer build, the threaded tests (build/tsan)"
  # The ASan tree has served; a CI machine's disk is bounded.
  if [ "${CI:-}" = true ]; then rm -rf build/asan; fi
  bash scripts/tsan.sh
  stages=$((stages + 1))
fi

echo "stages: $stages passed, 0 failed"
