"""Tag poses on rendered tags, against the peers on the same detections.

Tags of cv2.aruco's DICT_APRILTAG_36h11 (AprilTag's tag36h11 bits) are rendered at known poses
(supersampled, blurred, with sensor noise), detected by pupil-apriltags (AprilTag 3, the detector
most Python users have) and by cv2.aruco, and each detection's pose is found by:
  - poly4.estimateTagPose with the image (the border refinement) and on the corners alone;
  - pupil-apriltags' own estimate_tag_pose (its detections only);
  - cv2.solvePnP(SOLVEPNP_IPPE_SQUARE) on the same corners (pupil's shifted to OpenCV's pixel
    convention, as poly4 shifts them).
Errors per size class (tag width < 60, 60-100, > 100 px): rotation (degrees) and translation (% of
the distance), median and p90; and the time per tag.

    python3 python/benchmarks/tag_study.py [--scenes N] [--seed S]     (needs pupil-apriltags)
"""
import argparse
import os
import sys
import time

import cv2
import numpy as np

import poly4

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "samples", "python"))
import pupil_apriltags_pose  # noqa: E402  (samples/python: pupil-apriltags' detector, as users make it)

WIDTH, HEIGHT = 640, 480
K = np.array([[600.0, 0, 319.5], [0, 600, 239.5], [0, 0, 1]])
TAG_SIZE = 0.16  # the black border's outer edge: 8 of the 10 cells with the white margin
CELL_PX = 24     # the bitmap's cell in pixels
SIZE_CLASSES = [("< 60 px", 0, 60), ("60-100 px", 60, 100), ("> 100 px", 100, 1e9)]
SQUARE = np.array([[-1, 1, 0], [1, 1, 0], [1, -1, 0], [-1, -1, 0]], dtype=np.float64) * TAG_SIZE / 2


def tag_bitmap(tag_id):
    """the 10 x 10 cell tag: the dictionary's 8 x 8 marker (black border included) in a white margin"""
    dictionary = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_APRILTAG_36h11)
    marker = cv2.aruco.generateImageMarker(dictionary, tag_id, 8 * CELL_PX, borderBits=1)
    return cv2.copyMakeBorder(marker, CELL_PX, CELL_PX, CELL_PX, CELL_PX, cv2.BORDER_CONSTANT, value=255)


def render(bitmap, R, t, rng):
    """the bitmap on the tag plane (x right, y down, z into the tag; its centre at the origin) under
    (R, t), 4x supersampled, area-averaged, blurred and noisy"""
    s = TAG_SIZE / 8 / CELL_PX
    o = -5 * TAG_SIZE / 8 + 0.5 * s
    A = np.array([[s, 0, o], [0, s, o], [0, 0, 1]])
    H = K @ np.column_stack([R[:, 0], R[:, 1], t]) @ A
    ss = 4
    S = np.array([[ss, 0, (ss - 1) / 2], [0, ss, (ss - 1) / 2], [0, 0, 1]])
    big = cv2.warpPerspective(bitmap, S @ H, (WIDTH * ss, HEIGHT * ss), flags=cv2.INTER_LINEAR,
                              borderMode=cv2.BORDER_CONSTANT, borderValue=int(rng.uniform(90, 200)))
    image = cv2.resize(big, (WIDTH, HEIGHT), interpolation=cv2.INTER_AREA).astype(np.float32)
    image = cv2.GaussianBlur(image, (0, 0), rng.uniform(0.4, 1.0))
    image += rng.normal(0, rng.uniform(1.0, 4.0), image.shape).astype(np.float32)
    return np.clip(image, 0, 255).astype(np.uint8)


def random_pose(rng):
    """a tag 25-220 px wide, tilted up to 60 degrees, anywhere in the view"""
    width_px = np.exp(rng.uniform(np.log(25), np.log(220)))
    z = 600 * TAG_SIZE / width_px
    tilt, axis = np.radians(rng.uniform(0, 60)), rng.uniform(0, 2 * np.pi)
    R = cv2.Rodrigues(np.array([tilt * np.cos(axis), tilt * np.sin(axis), 0]))[0] @ \
        cv2.Rodrigues(np.array([0, 0, rng.uniform(-np.pi, np.pi)]))[0]
    margin = 0.3 * z
    t = np.array([rng.uniform(-margin, margin), rng.uniform(-0.6 * margin, 0.6 * margin), z])
    return R, t


# the frame conventions a method may report a square tag in: its z turned by a multiple of 90 degrees
# (which corner comes first), and y, z flipped (ArUco's y up against AprilTag's y down). Every other
# frame is at least 90 degrees away, so the nearest one is the method's and the rest is its error.
FRAMES = [cv2.Rodrigues(np.array([0, 0, k * np.pi / 2]))[0] @ flip
          for k in range(4) for flip in (np.eye(3), np.diag([1.0, -1, -1]))]


def pose_error(R_est, t_est, R, t):
    """rotation error (degrees, in the nearest frame convention) and translation error (% of distance)"""
    angles = [np.degrees(np.linalg.norm(cv2.Rodrigues(R.T @ R_est @ F)[0])) for F in FRAMES]
    return min(angles), 100 * np.linalg.norm(np.ravel(t_est) - t) / np.linalg.norm(t)


def timed(f):
    start = time.perf_counter()
    out = f()
    return out, time.perf_counter() - start


def rotation_of(rvec):
    return cv2.Rodrigues(np.asarray(rvec, dtype=np.float64))[0]


def tag_width(corners):
    """the mean of the detected quad's four sides, pixels"""
    return float(np.mean(np.linalg.norm(np.roll(corners, -1, axis=0) - corners, axis=1)))


def pupil_rows(gray, R, t, detector):
    """every method on pupil-apriltags' detections of one image (detected once, with its own pose)"""
    rows = []
    for det in detector.detect(gray, estimate_tag_pose=True, camera_params=(600, 600, 319.5, 239.5),
                               tag_size=TAG_SIZE):
        methods = {}
        (ok, r, tv, _, _), dt = timed(lambda: poly4.estimateTagPose(det.corners, TAG_SIZE, K, None, gray))
        methods["POLY4 + border"] = (rotation_of(r), tv, dt) if ok else None
        (ok, r, tv, _, _), dt = timed(lambda: poly4.estimateTagPose(det.corners, TAG_SIZE, K, None))
        methods["POLY4 corners"] = (rotation_of(r), tv, dt) if ok else None
        methods["pupil estimate_tag_pose"] = (det.pose_R, det.pose_t, None) if det.pose_R is not None else None
        (ok, r, tv), dt = timed(lambda: cv2.solvePnP(SQUARE, det.corners - 0.5, K, None, flags=cv2.SOLVEPNP_IPPE_SQUARE))
        methods["IPPE_SQUARE"] = (rotation_of(r), tv, dt) if ok else None
        rows.append((tag_width(det.corners), {m: (pose_error(v[0], v[1], R, t) + (v[2],) if v else None)
                                            for m, v in methods.items()}))
    return rows


def aruco_rows(gray, R, t, detector):
    """poly4 and IPPE_SQUARE on cv2.aruco's detections of one image"""
    rows = []
    corners, ids, _ = detector.detectMarkers(gray)
    for c in corners if ids is not None else []:
        c = c.reshape(4, 2).astype(np.float64)
        methods = {}
        args = dict(detector="aruco", family="DICT_APRILTAG_36h11")
        (ok, r, tv, _, _), dt = timed(lambda: poly4.estimateTagPose(c, TAG_SIZE, K, None, gray, **args))
        methods["POLY4 + border"] = (rotation_of(r), tv, dt) if ok else None
        (ok, r, tv, _, _), dt = timed(lambda: poly4.estimateTagPose(c, TAG_SIZE, K, None, **args))
        methods["POLY4 corners"] = (rotation_of(r), tv, dt) if ok else None
        (ok, r, tv), dt = timed(lambda: cv2.solvePnP(SQUARE, c, K, None, flags=cv2.SOLVEPNP_IPPE_SQUARE))
        methods["IPPE_SQUARE"] = (rotation_of(r), tv, dt) if ok else None
        rows.append((tag_width(c), {m: (pose_error(v[0], v[1], R, t) + (v[2],) if v else None)
                                    for m, v in methods.items()}))
    return rows


def run_study(scenes=150, seed=1):
    """{"pupil-apriltags": rows, "cv2.aruco": rows}; a row: (tag width px, {method: (rot deg, trans %,
    seconds or None) or None})"""
    rng = np.random.default_rng(seed)
    pupil = pupil_apriltags_pose.pupil_detector("tag36h11")  # the sample's, made once (a pupil-apriltags bug)
    aruco = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_APRILTAG_36h11),
                                    cv2.aruco.DetectorParameters())
    out = {"pupil-apriltags": [], "cv2.aruco": []}
    for _ in range(scenes):
        R, t = random_pose(rng)
        gray = render(tag_bitmap(int(rng.integers(0, 587))), R, t, rng)
        out["pupil-apriltags"] += pupil_rows(gray, R, t, pupil)
        out["cv2.aruco"] += aruco_rows(gray, R, t, aruco)
    return out


def summarize(rows):
    """{size class: {method: (count, rot median, rot p90, trans median, trans p90, failed, us median)}}"""
    table = {}
    for name, lo, hi in SIZE_CLASSES:
        chosen = [m for w, m in rows if lo <= w < hi]
        table[name] = {}
        for method in (chosen[0] if chosen else {}):
            errors = [m[method] for m in chosen if m[method] is not None]
            rot = [e[0] for e in errors] or [np.nan]
            tr = [e[1] for e in errors] or [np.nan]
            times = [e[2] * 1e6 for e in errors if e[2] is not None]
            table[name][method] = (len(chosen), np.median(rot), np.percentile(rot, 90), np.median(tr),
                                   np.percentile(tr, 90), len(chosen) - len(errors),
                                   np.median(times) if times else np.nan)
    return table


def print_table(title, table):
    print("\n%s\n| size | method | tags | rotation deg median / p90 | translation %% median / p90 | failed | us per tag |"
          "\n|---|---|---|---|---|---|---|" % title)
    for size, methods in table.items():
        for method, (n, rm, rp, tm, tp, failed, us) in methods.items():
            print("| %s | %s | %d | %.3f / %.3f | %.3f / %.3f | %d | %s |" % (
                size, method, n, rm, rp, tm, tp, failed, "-" if np.isnan(us) else "%.0f" % us))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    for detector, rows in run_study(args.scenes, args.seed).items():
        print_table("detections by %s (%d tags)" % (detector, len(rows)), summarize(rows))
    print("\n(pupil estimate_tag_pose's time is inside its detect call, not measured apart)")


if __name__ == "__main__":
    main()
