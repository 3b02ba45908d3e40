#!/usr/bin/env bash
# Configures and builds into ./build (Release, Ninja).
set -euo pipefail
cd "$(dirname "$0")/.."
# pybind11 from .deps/venv (scripts/install_deps.sh): Debian's 2.10 predates NumPy 2
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 \
      -Dpybind11_DIR="$(.deps/venv/bin/python -m pybind11 --cmakedir)"
cmake --build build -j "$(nproc)"
