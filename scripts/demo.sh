#!/usr/bin/env bash
# The README's first command: install what is missing, build, run the demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
# the Python package into /usr/bin/python3's site directory: import poly4 works from anywhere
cmake --install build --component python
./build/bin/poly4_demo "$@"
/usr/bin/python3 -c "import poly4; print('python: poly4 installed at', poly4.__file__)"
