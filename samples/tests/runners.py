"""How the sample tests run the two samples, and where the bundled renders are."""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data", "apriltag")
CAMERA = os.path.join(DATA, "camera.yml")
TRUTH = os.path.join(DATA, "ground_truth.json")
PY_SAMPLE = os.path.join(HERE, "..", "python", "apriltag_pose.py")
CPP_SAMPLE = os.environ.get("APRILTAG_POSE_BIN", os.path.join(HERE, "..", "..", "build", "bin", "apriltag_pose"))
BASE_ARGS = [DATA, "--camera", CAMERA, "--tag-size", "0.16"]


def run_cpp(*args):
    return subprocess.run([CPP_SAMPLE, *args], capture_output=True, text=True, timeout=600)


def run_py(*args):
    return subprocess.run([sys.executable, PY_SAMPLE, *args], capture_output=True, text=True, timeout=600)


def run(runner, *args):
    """runner: "cpp" or "py" """
    return run_cpp(*args) if runner == "cpp" else run_py(*args)
