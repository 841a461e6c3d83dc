#!/usr/bin/env bash
# Command 1: install what is missing, build (Release), start SplineCell.
# With no display, runs the headless job instead and says so.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh

BUILD_DIR=${SPLINECELL_BUILD_DIR:-build/release}
echo "== configure ($BUILD_DIR, Release)"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPLINECELL_BUILD_TESTS=OFF
echo "== build"
cmake --build "$BUILD_DIR" -j"$(nproc)"

if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  echo "== starting splinecell $*"
  exec "$BUILD_DIR/app/splinecell" "$@"
fi

echo "== no display found (DISPLAY and WAYLAND_DISPLAY are empty): running the headless job instead"
echo "-- splinecell-cli db check (the default database, created on first use)"
"$BUILD_DIR/app/splinecell-cli" db check "$@"
echo "-- splinecell-cli learn: a simulated production batch of 50 splined shafts (learned strategy, seed 1)"
"$BUILD_DIR/app/splinecell-cli" learn --assemblies 50 --seed 1 --strategy learned "$@"
SHOTS="$BUILD_DIR/screenshots"
echo "-- rendering every panel offscreen to $SHOTS"
QT_QPA_PLATFORM=offscreen "$BUILD_DIR/app/splinecell" --screenshots "$SHOTS" "$@" 2>/dev/null
echo "== done. On a desktop, run $BUILD_DIR/app/splinecell for the GUI."
