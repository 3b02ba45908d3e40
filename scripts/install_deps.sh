#!/usr/bin/env bash
# Installs the Debian 12 packages opencv_poly4 builds and tests with (as root; only what is missing).
# Extra package names on the command line are installed too (scripts/perf.sh adds matplotlib).
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config libopencv-dev libeigen3-dev libceres-dev
          libgtest-dev libgmock-dev libbenchmark-dev libapriltag-dev python3-apriltag python3-hypothesis pybind11-dev
          python3-dev python3-numpy python3-opencv python3-pytest python3-venv python3-pip "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
