"""poly4.estimateTagPose and estimateSquareTagPose: the detectors' conventions, the pick, the border on
the bundled renders (with python3-apriltag where it is installed), cv2's outputs and errors."""
import json
import os

import cv2
import numpy as np
import pytest

import poly4

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "samples", "data", "apriltag")
K = np.array([[600.0, 0, 322.5], [0, 600, 236.5], [0, 0, 1]])
DIST = np.array([-0.12, 0.035, 0.001, -0.0005, 0.0])
SQUARE = np.array([[-0.08, 0.08, 0], [0.08, 0.08, 0], [0.08, -0.08, 0], [-0.08, -0.08, 0]])


def angle_deg(a, b):
    Ra, _ = cv2.Rodrigues(np.asarray(a, dtype=np.float64))
    Rb, _ = cv2.Rodrigues(np.asarray(b, dtype=np.float64))
    return np.degrees(np.linalg.norm(cv2.Rodrigues(Ra.T @ Rb)[0]))


def corners_of(rvec, tvec, shift):
    img, _ = cv2.projectPoints(SQUARE, np.asarray(rvec, float), np.asarray(tvec, float), K, DIST)
    return img.reshape(4, 2) + shift


@pytest.mark.parametrize("detector, shift, layout", [("apriltag", 0.5, (4, 2)), ("aruco", 0.0, (1, 4, 2))])
def test_exact_corners_of_either_detector_give_the_true_pose(detector, shift, layout):
    rng = np.random.default_rng(4)
    for _ in range(20):
        rvec, tvec = rng.uniform(-1, 1, 3), np.array([*rng.uniform(-0.2, 0.2, 2), rng.uniform(0.5, 2.0)])
        corners = corners_of(rvec, tvec, shift).reshape(layout)  # pupil-apriltags' (4, 2), cv2.aruco's (1, 4, 2)
        family = "DICT_4X4_50" if detector == "aruco" else "tag36h11"
        ok, r, t, rms, solutions = poly4.estimateTagPose(corners, 0.16, K, DIST, detector=detector, family=family)
        assert ok and r.shape == t.shape == (3, 1) and r.dtype == np.float64
        assert angle_deg(r, rvec) < 1e-6 and np.linalg.norm(t.ravel() - tvec) < 1e-9 and rms < 1e-9
        assert 1 <= len(solutions) <= 2 and np.allclose(solutions[0][0], r)


def test_the_struct_form_and_a_previous_pose():
    rng = np.random.default_rng(8)
    picked_second = 0
    for _ in range(100):
        rvec = np.array([*rng.uniform(-0.15, 0.15, 2), rng.uniform(-3, 3)])
        corners = corners_of(rvec, [0, 0, 2.5], 0.0) + rng.normal(0, 0.3, (4, 2))
        ok, pose = poly4.estimateSquareTagPose(corners, 0.16, K, DIST, None, poly4.TAG_DETECTOR_ARUCO, "DICT_5X5_100")
        assert ok and pose.picked == 0 and not pose.refinedOnBorder
        same = poly4.estimateTagPose(corners, 0.16, K, DIST, detector=poly4.TAG_DETECTOR_ARUCO, family="DICT_5X5_100")
        assert np.array_equal(same[1], pose.rvec)
        if len(pose.solutionRvecs) < 2 or pose.solutionErrors[1] > 2 * pose.solutionErrors[0]:
            continue
        # the previous frame's rotation (or its whole pose) picks the closer plausible solution
        for previous in (pose.solutionRvecs[1], (pose.solutionRvecs[1], pose.solutionTvecs[1])):
            ok, r, _, rms, _ = poly4.estimateTagPose(corners, 0.16, K, DIST, detector="aruco", family="DICT_5X5_100",
                                                     previous=previous)
            assert ok and np.array_equal(r, pose.solutionRvecs[1]) and rms == pose.solutionErrors[1]
        picked_second += 1
    assert picked_second >= 3


def test_no_pose_gives_cv2s_shape_of_a_failure():
    coincident = np.full((4, 2), 100.0)  # no square's image
    ok, r, t, rms, solutions = poly4.estimateTagPose(coincident, 0.16, K, DIST)
    assert (ok, r, t, rms, solutions) == (False, None, None, None, [])


@pytest.mark.parametrize("kwargs, needle", [
    ({"detector": "pupil"}, "detector must be 'apriltag' or 'aruco'"),
    ({"detector": 7}, "detector must be 'apriltag' or 'aruco'"),
    ({"family": "tag99h99"}, "unknown AprilTag family"),
    ({"detector": "aruco", "family": "tag36h11"}, "unknown ArUco family"),
    ({"family": 11}, "family must be a string"),
    ({"image": np.zeros((480, 640, 3), np.uint8)}, "image must be"),
    ({"previous": np.zeros(2)}, "previousRvec"),
])
def test_bad_arguments_raise_cv2_error(kwargs, needle):
    corners = corners_of([0.1, 0.2, 0.3], [0, 0, 1], 0.5)
    with pytest.raises(cv2.error, match=needle):
        poly4.estimateTagPose(corners, 0.16, K, DIST, **kwargs)
    with pytest.raises(cv2.error, match="4 corners"):
        poly4.estimateTagPose(corners[:3], 0.16, K, DIST)
    with pytest.raises(cv2.error, match="tagSize"):
        poly4.estimateTagPose(corners, -1, K, DIST)


def test_the_border_beats_the_corners_on_the_bundled_renders():
    apriltag = pytest.importorskip("apriltag")  # Debian's python3-apriltag (libapriltag 3.3)
    with open(os.path.join(DATA, "ground_truth.json")) as f:
        truth = {(im["file"], t["id"]): t for im in json.load(f)["images"] for t in im["tags"]}
    fs = cv2.FileStorage(os.path.join(DATA, "camera.yml"), cv2.FILE_STORAGE_READ)
    Kc, dc = fs.getNode("camera_matrix").mat(), fs.getNode("distortion_coefficients").mat()
    detector = apriltag.apriltag("tag36h11")
    border, corners = [], []
    for name in sorted(f for f in os.listdir(DATA) if f.endswith(".png")):
        gray = cv2.imread(os.path.join(DATA, name), cv2.IMREAD_GRAYSCALE)
        for d in detector.detect(gray):
            t = truth[(name, int(d["id"]))]
            ok, r, _, _, _ = poly4.estimateTagPose(d["lb-rb-rt-lt"], 0.16, Kc, dc, gray)
            ok2, r2, _, _, _ = poly4.estimateTagPose(d["lb-rb-rt-lt"], 0.16, Kc, dc)
            assert ok and ok2
            border.append(angle_deg(r, t["rvec"]))
            corners.append(angle_deg(r2, t["rvec"]))
    assert len(border) >= 60
    # the sample's figures (README): 0.048 / 0.164 degrees against 0.119 / 0.387 from the corners
    assert np.median(border) < 0.6 * np.median(corners) and np.percentile(border, 90) < 0.6 * np.percentile(corners, 90)
