"""pip install of the package into a fresh venv (--system-site-packages, for Debian's cv2 and numpy),
then import from an unrelated directory. Needs PyPI for scikit-build-core (the build backend)."""
import os
import subprocess
import sys
import tempfile

import pytest

SOURCE = os.environ.get("POLY4_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.mark.parametrize("where", ["python"])
def test_pip_install_into_venv(where, tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    py = str(venv / "bin" / "python")
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    env["CMAKE_BUILD_PARALLEL_LEVEL"] = str(os.cpu_count() or 2)
    src = os.path.join(SOURCE, where) if where != "." else SOURCE
    r = subprocess.run([py, "-m", "pip", "install", "--quiet", "--disable-pip-version-check", src],
                       env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    with tempfile.TemporaryDirectory() as elsewhere:
        code = ("import poly4, cv2, numpy as np; "
                "P = np.array([[0,0,0],[1,0,0],[1,1,0],[0,0,3]], float); "
                "L = np.array([[2,1,1],[17,9,13],[11,12,15],[8,-11,16]], float); "
                "ok, r, t = poly4.solvePnP(P, L[:, :2] / L[:, 2:], np.eye(3), None, flags=poly4.SOLVEPNP_POLY4); "
                "assert ok and abs(t.ravel() - [2, 1, 1]).max() < 1e-9, t; "
                "print(poly4.__file__)")
        r = subprocess.run([py, "-c", code], cwd=elsewhere, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert str(venv) in r.stdout
