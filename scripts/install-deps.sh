#!/usr/bin/env bash
# Install, from Debian's packages only, whatever the build, the tests and the GUI need and is missing.
# Safe to run again: packages already present are skipped. Needs root (or sudo) when something is missing.
set -euo pipefail

PKGS=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libgsl-dev
  libhdf5-dev
  qt6-base-dev qt6-charts-dev qt6-svg-dev libqt6opengl6-dev libgl1-mesa-dev
  libvtk9-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  xvfb xauth libgl1-mesa-dri mesa-utils
  python3 python3-numpy python3-h5py
  lammps
)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
