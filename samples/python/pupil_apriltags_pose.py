#!/usr/bin/env python3
"""AprilTag poses from pupil-apriltags' detections with poly4.estimateTagPose.

pupil-apriltags (pip install pupil-apriltags) detects; poly4 solves both planar poses from the four
corners (in AprilTag's corner order and pixel convention, which detector="apriltag" names), picks
one, and refines it on the tag's border in the image.

    pupil_apriltags_pose.py IMAGE --camera CAMERA.yml --tag-size METRES [--family tag36h11]
    pupil_apriltags_pose.py IMAGE --intrinsics fx,fy,cx,cy --tag-size METRES
"""
import argparse
import atexit
import sys

import cv2
import numpy as np

import poly4


_DETECTORS = {}


def _detach_families():
    # pupil-apriltags 1.0.4's Detector.__del__ destroys the tag families before the detector, whose
    # destruction then reads them: a use after free that crashes at random. Detached first, they are not.
    for detector in _DETECTORS.values():
        detector.libc.apriltag_detector_clear_families(detector.tag_detector_ptr)
    _DETECTORS.clear()


def pupil_detector(family="tag36h11"):
    """one pupil_apriltags.Detector per family, made once and kept for the process (see _detach_families)"""
    if family not in _DETECTORS:
        import pupil_apriltags
        if not _DETECTORS:
            atexit.register(_detach_families)
        _DETECTORS[family] = pupil_apriltags.Detector(families=family, nthreads=1, quad_decimate=1.0, refine_edges=1)
    return _DETECTORS[family]


def tag_poses(gray, K, dist, tag_size, family="tag36h11"):
    """[(id, rvec, tvec, rms)] of every tag pupil-apriltags finds in the 8-bit image"""
    poses = []
    for det in pupil_detector(family).detect(gray):
        ok, rvec, tvec, rms, _ = poly4.estimateTagPose(det.corners, tag_size, K, dist, image=gray,
                                                       detector="apriltag", family=family)
        if ok:
            poses.append((det.tag_id, rvec, tvec, rms))
    return poses


def read_camera(args):
    if args.intrinsics:
        fx, fy, cx, cy = (float(v) for v in args.intrinsics.split(","))
        return np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1]]), None
    fs = cv2.FileStorage(args.camera, cv2.FILE_STORAGE_READ)
    K, dist = fs.getNode("camera_matrix").mat(), fs.getNode("distortion_coefficients").mat()
    if K is None:
        sys.exit("%s: no camera_matrix in %s" % (sys.argv[0], args.camera))
    return K, dist


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("image")
    ap.add_argument("--camera", help="OpenCV FileStorage file with camera_matrix and distortion_coefficients")
    ap.add_argument("--intrinsics", help="fx,fy,cx,cy in place of --camera")
    ap.add_argument("--tag-size", type=float, required=True, help="the black border's outer edge, metres (tag36h11)")
    ap.add_argument("--family", default="tag36h11")
    args = ap.parse_args()
    if (args.camera is None) == (args.intrinsics is None):
        ap.error("give --camera or --intrinsics")
    gray = cv2.imread(args.image, cv2.IMREAD_GRAYSCALE)
    if gray is None:
        ap.error("cannot read the image %s" % args.image)
    K, dist = read_camera(args)
    for tag_id, rvec, tvec, rms in tag_poses(gray, K, dist, args.tag_size, args.family):
        print("id %d: rvec %s tvec %s rms %.3f px" % (tag_id, np.round(rvec.ravel(), 6), np.round(tvec.ravel(), 6), rms))


if __name__ == "__main__":
    main()
