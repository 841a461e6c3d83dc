#!/usr/bin/env bash
# Installs every Debian package SplineCell needs to build, test, run and package.
# Idempotent: when everything is present it only checks (dpkg-query) and returns quickly.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  clang clang-format libclang-rt-14-dev
  qt6-base-dev qt6-base-dev-tools qt6-tools-dev-tools qt6-charts-dev qt6-serialport-dev qt6-svg-dev
  qt6-qpa-plugins libqt6sql6-sqlite libqt6svg6
  libqt6opengl6-dev libgl-dev libvulkan-dev libxkbcommon-dev
  libeigen3-dev libbenchmark-dev
  socat sqlite3 libsqlite3-dev
  fonts-dejavu-core
  dpkg-dev file desktop-file-utils appstream groff-base man-db
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "setup: need root or sudo to install: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
