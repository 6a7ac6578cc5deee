#!/usr/bin/env bash
# Installs the Debian 12 packages Leme needs, only those that are missing.
# Sourced by run.sh and test.sh; safe to run again (idempotent).
set -euo pipefail

LEME_PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  qt6-base-dev qt6-3d-dev qt6-charts-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libqt6opengl6-dev libqt6svg6-dev qt6-qpa-plugins libgl1-mesa-dri libxcb-cursor0 libxkbcommon-x11-0
  xplanet-images
  libgl-dev libeigen3-dev libsundials-dev libsuitesparse-dev libassimp-dev libserialport-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
  xvfb xauth
  python3 python3-matplotlib
  python3-dev pybind11-dev python3-numpy python3-pytest
  qt6-websockets-dev libqrencode-dev chromium chromium-driver python3-selenium
  libopenmpi-dev openmpi-bin libhdf5-dev python3-h5py
  clang libclang-rt-14-dev
)

missing=()
for pkg in "${LEME_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]})); then
  echo "leme: installing missing packages: ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    echo "leme: need root to install packages (run as root or install them yourself)" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
