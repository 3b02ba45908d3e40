#!/usr/bin/env bash
# The Python package on the stacks its users have, each against Debian's as the reference:
#   1. the drop-in matrix on Debian's numpy 1.24 and cv2 4.6 with the CMake-built package: the reference;
#   2. one wheel (pip wheel ./python: scikit-build-core and PyPI's newest pybind11), repaired by auditwheel
#      so that it carries its own OpenCV 4.6, Ceres, glog and BLAS;
#   3. that wheel as built (what pip install ./python gives) in a --system-site-packages venv on Debian's stack;
#   4. for each of pip's cv2 (opencv-python-headless 4.14 and 5.1) a plain venv with NumPy 2 (and pupil-apriltags,
#      for the tag study's test): the whole pytest suite and the matrix, first with the CMake-built package
#      (pybind11 from .deps/venv), then with the repaired wheel installed (with its [headless] extra, which the
#      cv2 already there satisfies).
# The matrix must give the reference's numbers to 1e-12 everywhere (python/tests/dropin_matrix.py).
# Usage: python/ci/pip_stack.sh [BUILD_DIR]   (run by CTest as python_pip_stack; needs PyPI)
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
work=$build/pip_stack
tests=$src/python/tests
read -r -a cv2_versions <<< "${POLY4_PIP_CV2_VERSIONS:-4.14.0.94 5.1.0.95}"
rm -rf "$work"
mkdir -p "$work"
export PIP_DISABLE_PIP_VERSION_CHECK=1
unset PYTHONPATH
step() { echo; echo "== $*"; }
venv() { /usr/bin/python3 -m venv "$@"; }
# every run from / so that no source directory is importable as poly4
in_root() { (cd / && "$@"); }

step "reference: Debian's numpy and cv2, the CMake-built package"
in_root env PYTHONPATH="$build/python" /usr/bin/python3 "$tests/dropin_matrix.py" --write "$work/reference.npz"

step "wheel: pip wheel ./python, auditwheel repair"
venv "$work/tools"
"$work/tools/bin/pip" install --quiet auditwheel patchelf
"$work/tools/bin/pip" wheel --quiet --no-deps -w "$work/dist" "$src/python"
PATH="$work/tools/bin:$PATH" "$work/tools/bin/auditwheel" repair -w "$work/wheelhouse" "$work"/dist/*.whl
wheel=$(ls "$work"/wheelhouse/*.whl)

step "a plain venv without cv2: import poly4 says what is missing"
venv "$work/no-cv2"
"$work/no-cv2/bin/pip" install --quiet "$wheel"
if in_root "$work/no-cv2/bin/python" -c "import poly4" 2>"$work/no-cv2/import.txt"; then
  echo "import poly4 succeeded without cv2"; exit 1
fi
grep "needs OpenCV's Python package cv2" "$work/no-cv2/import.txt"

step "Debian's stack: the wheel as pip install ./python builds it, in a --system-site-packages venv"
venv --system-site-packages "$work/debian"
# (--ignore-installed: the package the README's commands installed into Debian's site directory is
# seen from this venv too, and would be taken as already there)
"$work/debian/bin/pip" install --quiet --ignore-installed --no-deps "$work"/dist/*.whl
in_root "$work/debian/bin/python" -c "import poly4, sys; assert poly4.__file__.startswith('$work/debian/'), poly4.__file__"
in_root "$work/debian/bin/python" "$tests/dropin_matrix.py" --compare "$work/reference.npz"
"$work/debian/bin/pip" show opencv-poly4 | grep -E "^(Name|Version|Location):"

for v in "${cv2_versions[@]}"; do
  env="$work/cv2-$v"
  step "pip's stack: opencv-python-headless $v and NumPy 2 in a plain venv"
  venv "$env"
  "$env/bin/pip" install --quiet numpy "opencv-python-headless==$v" pytest hypothesis pupil-apriltags
  in_root "$env/bin/python" -c "import numpy, cv2; print('numpy', numpy.__version__, 'cv2', cv2.__version__); \
assert numpy.__version__.startswith('2.'), 'not NumPy 2'"
  echo "-- the CMake-built package"
  in_root env PYTHONPATH="$build/python" "$env/bin/python" -m pytest -q -p no:cacheprovider "$tests"
  in_root env PYTHONPATH="$build/python" "$env/bin/python" "$tests/dropin_matrix.py" --compare "$work/reference.npz"
  echo "-- the repaired wheel"
  "$env/bin/pip" install --quiet "$wheel[headless]"  # (the extra: the cv2 installed above satisfies it)
  in_root "$env/bin/python" -c "import poly4; assert poly4.__file__.startswith('$env/'), poly4.__file__"
  in_root env POLY4_EXPECT_BUNDLED=1 "$env/bin/python" -m pytest -q -p no:cacheprovider "$tests"
  in_root "$env/bin/python" "$tests/dropin_matrix.py" --compare "$work/reference.npz"
  "$env/bin/pip" show opencv-poly4 | grep -E "^(Name|Version|Location):"
done
echo
echo "pip stack: every run passed"
