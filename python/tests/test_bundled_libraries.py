"""The repaired wheel (auditwheel) next to pip's cv2: its bundled OpenCV 4.6, Ceres and BLAS are the ones
poly4 runs on, no system copy is loaded, and neither OpenCV takes the other's symbols, even when
cv2 is imported with RTLD_GLOBAL.

Runs where poly4 is installed from the repaired wheel (python/ci/pip_stack.sh sets
POLY4_EXPECT_BUNDLED=1, which turns the skip elsewhere into a failure)."""
import os
import subprocess
import sys

import pytest

import poly4

LIBS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(poly4.__file__))), "opencv_poly4.libs")
BUNDLED = os.path.isdir(LIBS)
if not BUNDLED and os.environ.get("POLY4_EXPECT_BUNDLED") != "1":
    pytest.skip("poly4 is not installed from the repaired wheel", allow_module_level=True)

# the libraries the wheel must bring itself, never the system's
OWN = ("libopencv_", "libceres", "libglog", "libgflags", "libblas", "liblapack", "libatlas", "libcholmod")

PROBE = r"""
import os, sys
if sys.argv[1] == "global":
    sys.setdlopenflags(os.RTLD_GLOBAL | os.RTLD_NOW)
import cv2, numpy as np
version = cv2.__version__
import poly4
K = np.array([[800.0, 0, 320], [0, 800.0, 240], [0, 0, 1]])
P = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 3], [0.5, -1, 1]], float)
r, t = np.array([0.2, -0.3, 0.1]), np.array([0.1, -0.2, 6.0])
p = cv2.projectPoints(P, r, t, K, None)[0].reshape(-1, 2)
ok, r4, t4 = poly4.solvePnP(P, p, K, None, flags=poly4.SOLVEPNP_POLY4)
ok2, r2, t2 = cv2.solvePnP(P, p, K, None, flags=cv2.SOLVEPNP_SQPNP)
assert ok and ok2 and cv2.__version__ == version
assert np.abs(r4.ravel() - r).max() < 1e-9 and np.abs(r2.ravel() - r).max() < 1e-6
try:
    poly4.solvePnP(P[:3], p[:3], K, None, flags=poly4.SOLVEPNP_POLY4)
    raise SystemExit("no error for 3 points")
except cv2.error as e:  # poly4's bundled OpenCV's exception, as pip's cv2.error
    assert "at least 4 point correspondences" in str(e), e
with open("/proc/self/maps") as f:
    print("\n".join(sorted({line.split()[-1] for line in f if ".so" in line})))
"""


@pytest.mark.parametrize("flags", ["local", "global"])
def test_bundled_libraries_are_the_ones_loaded(flags):
    assert BUNDLED, "poly4 at %s has no opencv_poly4.libs beside it" % poly4.__file__
    r = subprocess.run([sys.executable, "-c", PROBE, flags], capture_output=True, text=True, cwd="/")
    assert r.returncode == 0, r.stderr
    mapped = r.stdout.split()
    own = [m for m in mapped if os.path.basename(m).startswith(OWN)]
    assert any("libopencv_core" in m for m in own), mapped
    for m in own:  # ours from the wheel's directory; cv2's OpenCV is inside cv2.abi3.so itself
        assert os.path.dirname(m) == LIBS, m
