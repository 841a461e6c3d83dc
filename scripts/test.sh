#!/usr/bin/env bash
# Command 2: install what is missing, build (Debug), run the whole test suite.
# UI tests run with `-platform offscreen` on their own command lines (see tests/CMakeLists.txt).
# Benchmarks are built but not run here: `cmake --build build/debug --target bench`.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh

BUILD_DIR=${SPLINECELL_BUILD_DIR:-build/debug}
JOBS=$(nproc)
echo "== configure ($BUILD_DIR, Debug)"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug
echo "== build"
cmake --build "$BUILD_DIR" -j"$JOBS"
echo "== test"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$JOBS" --timeout 900
