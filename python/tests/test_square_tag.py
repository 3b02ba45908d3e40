"""poly4.refineSquareTagPose: on the bundled renders, from a perturbed pose, and its errors."""
import json
import os

import cv2
import numpy as np
import pytest

import poly4

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "samples", "data", "apriltag")


def camera():
    fs = cv2.FileStorage(os.path.join(DATA, "camera.yml"), cv2.FILE_STORAGE_READ)
    return fs.getNode("camera_matrix").mat(), fs.getNode("distortion_coefficients").mat()


def angle_deg(a, b):
    Ra, _ = cv2.Rodrigues(np.asarray(a, dtype=np.float64))
    Rb, _ = cv2.Rodrigues(np.asarray(b, dtype=np.float64))
    return np.degrees(np.linalg.norm(cv2.Rodrigues(Ra.T @ Rb)[0]))


def test_refines_bundled_tags_from_a_perturbed_pose():
    with open(os.path.join(DATA, "ground_truth.json")) as f:
        truth = json.load(f)
    K, dist = camera()
    refined = 0
    for image in truth["images"][:6]:
        gray = cv2.imread(os.path.join(DATA, image["file"]), cv2.IMREAD_GRAYSCALE)
        for tag in image["tags"]:
            r_true, t_true = np.array(tag["rvec"]), np.array(tag["tvec"])
            r0 = r_true + np.array([0.006, -0.005, 0.004])  # about half a degree off, as corners give
            t0 = t_true * 1.004
            ok, r, t = poly4.refineSquareTagPose(gray, truth["tag_size"], 8, K, dist, r0.copy(), t0.copy())
            if not ok:
                continue
            refined += 1
            assert angle_deg(r, r_true) < angle_deg(r0, r_true)
            assert np.linalg.norm(t.ravel() - t_true) < np.linalg.norm(t0 - t_true)
    assert refined >= 15


def test_outputs_follow_cv2_conventions():
    K, dist = camera()
    gray = np.full((480, 640), 128, np.uint8)
    r = np.array([0.1, 0.2, 0.3], np.float32)
    t = np.array([[0.0], [0.0], [0.8]])
    ok, r2, t2 = poly4.refineSquareTagPose(gray, 0.16, 8, K, dist, r, t)
    assert not ok  # a blank image has no border step
    assert r2 is r and t2 is t  # preallocated float arrays come back as they are
    np.testing.assert_array_equal(r, np.array([0.1, 0.2, 0.3], np.float32))


@pytest.mark.parametrize("args, needle", [
    (dict(image=np.zeros((480, 640), np.float32)), "8-bit grayscale"),
    (dict(image=np.zeros((480, 640, 3), np.uint8)), "8-bit grayscale"),
    (dict(tagSize=-0.16), "tagSize"),
    (dict(tagSize="big"), "tagSize"),
    (dict(borderCells=2), "borderCells"),
    (dict(cameraMatrix=np.eye(2)), "cameraMatrix"),
    (dict(rvec=np.array([np.nan, 0, 0])), "rvec"),
])
def test_bad_input_raises_cv2_error(args, needle):
    K, dist = camera()
    call = dict(image=np.full((480, 640), 128, np.uint8), tagSize=0.16, borderCells=8, cameraMatrix=K, distCoeffs=dist,
                rvec=np.array([0.1, 0.2, 0.3]), tvec=np.array([0.0, 0.0, 0.8]))
    call.update(args)
    with pytest.raises(cv2.error, match=needle):
        poly4.refineSquareTagPose(**call)
