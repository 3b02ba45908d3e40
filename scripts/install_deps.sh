#!/usr/bin/env bash
# Installs the Debian 12 packages opencv_poly4 builds and tests with (as root; only what is missing).
# Extra package names on the command line are installed too.
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config libopencv-dev libeigen3-dev libceres-dev
          libgtest-dev libgmock-dev libbenchmark-dev libapriltag-dev python3-apriltag python3-hypothesis
          python3-dev python3-matplotlib python3-numpy python3-opencv python3-pytest python3-venv python3-pip "$@")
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
# pybind11 from PyPI (>= 2.12, the first that supports NumPy 2; Debian 12's is 2.10) in a venv of the
# checkout's own, .deps/venv: scripts/build.sh builds the Python package against it
cd "$(dirname "$0")/.."
if ! .deps/venv/bin/python -c "import pybind11, sys; sys.exit(pybind11.version_info < (2, 12))" 2>/dev/null; then
  rm -rf .deps/venv
  /usr/bin/python3 -m venv .deps/venv
  .deps/venv/bin/pip install --quiet --disable-pip-version-check "pybind11==${POLY4_PYBIND11_VERSION:-2.13.6}"
fi
