"""The tag study (python/benchmarks/tag_study.py) on 60 rendered scenes: poly4.estimateTagPose with the
image beats pupil-apriltags' own estimate_tag_pose and cv2's IPPE_SQUARE on the same detections, at the
median and p90 of rotation and translation error, in every size class, on pupil-apriltags' and on
cv2.aruco's detections. Runs where pupil-apriltags is installed (the pip stack's venvs)."""
import os
import sys

import numpy as np
import pytest

pytest.importorskip("pupil_apriltags")
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "benchmarks"))
import tag_study  # noqa: E402


@pytest.fixture(scope="module")
def study():
    return {detector: tag_study.summarize(rows) for detector, rows in tag_study.run_study(scenes=60, seed=3).items()}


@pytest.mark.parametrize("detector", ["pupil-apriltags", "cv2.aruco"])
def test_poly4_with_the_image_beats_every_peer_in_every_size_class(study, detector):
    for size, methods in study[detector].items():
        ours = methods["POLY4 + border"]
        assert ours[0] >= 8, (size, ours[0])  # enough tags in the class to mean something
        assert ours[5] == 0  # no detection without a pose
        for peer in ("pupil estimate_tag_pose", "IPPE_SQUARE"):
            if peer not in methods:
                continue
            theirs = methods[peer]
            for k, what in enumerate(("rotation median", "rotation p90", "translation median", "translation p90"), 1):
                assert ours[k] < theirs[k], "%s, %s: POLY4's %s %.3f, %s's %.3f" % (
                    detector, size, what, ours[k], peer, theirs[k])


def test_the_pupil_apriltags_sample_finds_the_bundled_poses():
    import json
    import cv2
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path.insert(0, os.path.join(here, "..", "..", "samples", "python"))
    import pupil_apriltags_pose
    data = os.path.join(here, "..", "..", "samples", "data", "apriltag")
    fs = cv2.FileStorage(os.path.join(data, "camera.yml"), cv2.FILE_STORAGE_READ)
    K, dist = fs.getNode("camera_matrix").mat(), fs.getNode("distortion_coefficients").mat()
    with open(os.path.join(data, "ground_truth.json")) as f:
        truth = {(im["file"], t["id"]): t for im in json.load(f)["images"] for t in im["tags"]}
    found = 0
    for name in ("scene_000.png", "scene_001.png", "scene_002.png"):
        gray = cv2.imread(os.path.join(data, name), cv2.IMREAD_GRAYSCALE)
        for tag_id, rvec, tvec, rms in pupil_apriltags_pose.tag_poses(gray, K, dist, 0.16):
            t = truth[(name, tag_id)]
            assert np.linalg.norm(tvec.ravel() - t["tvec"]) < 0.01 * np.linalg.norm(t["tvec"]), (name, tag_id)
            found += 1
    assert found >= 8
