#!/usr/bin/env bash
# The README's second command: install what is missing, build, run every test (CTest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
# the Python package into /usr/bin/python3's site directory: import poly4 works from anywhere
cmake --install build --component python
# the generated headers must match their generators (needs sympy, a development-time tool)
if python3 -c "import sympy" 2>/dev/null; then
  python3 tools/gen_quadric_coeffs.py --check
  python3 tools/gen_gao_tang_subresultant.py --check
else
  echo "(sympy not installed: skipped the check that the generated coefficients are up to date)"
fi
ctest --test-dir build --output-on-failure -j "$(nproc)"
# the GoogleTest suite (every batch path this CPU runs) and the fuzz target under ASan and UBSan
bash scripts/sanitize.sh
# poly4 as an opencv_contrib module inside OpenCV 5.1's own build: opencv_test_poly4 on ts, and
# cv2.poly4 against the package installed above (about 20 minutes, most of them OpenCV's own build)
bash scripts/contrib_build.sh 5.1
