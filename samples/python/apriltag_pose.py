#!/usr/bin/python3
"""AprilTag poses with SOLVEPNP_POLY4, the Python twin of samples/cpp/apriltag_pose.cpp.

Detects the tags of one family (Debian's python3-apriltag, libapriltag 3.3 with the settings the C++
sample uses too), finds each tag's pose with poly4.estimateSquareTagPose (both planar solutions from
its four corners, the pick, the refinement on its border), and draws, prints and writes them. The command line, the JSON and the numbers are
the C++ sample's. --compare here covers POLY4 and cv2.solvePnP (IPPE_SQUARE, SQPNP, ITERATIVE):
python3-apriltag has no binding of AprilTag's estimate_tag_pose, which the C++ sample compares too.

  apriltag_pose.py INPUT (--camera CAMERA.yml | --intrinsics fx,fy,cx,cy) (--tag-size METRES | --tag-sizes ID=M,...)
                   [options]

--help lists the options, which are the C++ sample's; samples/README.md says more.
"""
import argparse
import glob
import json
import os
import sys
import time

import cv2
import numpy as np

try:
    import apriltag
    import poly4
except ImportError as e:  # an expected error: say what to install
    sys.exit("apriltag_pose.py: %s (install python3-apriltag, and poly4 with bash scripts/demo.sh)" % e)

# libapriltag 3.3's families (python3-apriltag knows them all; poly4.estimateSquareTagPose refines the
# first three on their border)
FAMILIES = ["tag36h11", "tag25h9", "tag16h5", "tagCircle21h7", "tagCircle49h12", "tagStandard41h12",
            "tagStandard52h13", "tagCustom48h12"]


class UsageError(Exception):
    pass


def tag_object_points(size):
    """AprilTag's corner order, which is cv2.SOLVEPNP_IPPE_SQUARE's; x right, y down, z away at R = I."""
    h = size / 2
    return np.array([[-h, h, 0], [h, h, 0], [h, -h, 0], [-h, -h, 0]], dtype=np.float64)


def apriltag_to_opencv_pixels(corners):
    """AprilTag 3.3 puts (0, 0) at the first pixel's top-left corner, OpenCV at its centre."""
    return np.asarray(corners, dtype=np.float64) - 0.5


def estimate_tag(raw_corners, size, K, dist, gray, family, previous):
    """poly4.estimateSquareTagPose on AprilTag's own corners: {"solutions": both planar poses from the
    corners, lowest error first, "picked", "pose" (None without one), "on_border"}"""
    ok, pose = poly4.estimateSquareTagPose(raw_corners, size, K, dist, gray, poly4.TAG_DETECTOR_APRILTAG, family,
                                           None if previous is None else previous["rvec"])
    solutions = [{"rvec": r.ravel(), "tvec": t.ravel(), "rms": e}
                 for r, t, e in zip(pose.solutionRvecs, pose.solutionTvecs, pose.solutionErrors)]
    return {"solutions": solutions, "picked": pose.picked if ok else -1, "on_border": bool(ok and pose.refinedOnBorder),
            "pose": {"rvec": pose.rvec.ravel(), "tvec": pose.tvec.ravel(), "rms": pose.rms} if ok else None}


def rotation_angle_deg(rvec_a, rvec_b):
    Ra, _ = cv2.Rodrigues(np.asarray(rvec_a, dtype=np.float64))
    Rb, _ = cv2.Rodrigues(np.asarray(rvec_b, dtype=np.float64))
    D = Ra.T @ Rb
    c = min(1.0, max(-1.0, (np.trace(D) - 1) / 2))
    s = 0.5 * np.linalg.norm([D[2, 1] - D[1, 2], D[0, 2] - D[2, 0], D[1, 0] - D[0, 1]])
    return float(np.degrees(np.arctan2(s, c)))


def tag_width_px(corners):
    return float(np.mean([np.linalg.norm(corners[(i + 1) % 4] - corners[i]) for i in range(4)]))


def pose_error(rvec, tvec, truth):
    """Rotation error (degrees), translation error (% of distance), and whether the pose is the wrong
    planar solution (its normal closer to the truth's mirrored about the line of sight)."""
    R, _ = cv2.Rodrigues(np.asarray(rvec, dtype=np.float64))
    Rt, _ = cv2.Rodrigues(np.asarray(truth["rvec"], dtype=np.float64))
    t_true = np.asarray(truth["tvec"], dtype=np.float64)
    sight = t_true / np.linalg.norm(t_true)
    mirrored = 2 * Rt[:, 2].dot(sight) * sight - Rt[:, 2]
    return (rotation_angle_deg(rvec, truth["rvec"]), 100 * np.linalg.norm(np.asarray(tvec) - t_true) / np.linalg.norm(t_true),
            bool(R[:, 2].dot(mirrored) > R[:, 2].dot(Rt[:, 2])))


def numbers(text, option):
    try:
        values = [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError("%s: '%s' is not a comma-separated list of numbers" % (option, text))
    if not all(np.isfinite(values)):
        raise argparse.ArgumentTypeError("%s: '%s' has a non-finite number" % (option, text))
    return values


def _camera_storage(path):
    """cv2.FileStorage of an OpenCV camera file, or of a ROS camera_info YAML (which has no %YAML line,
    without which FileStorage reads no YAML)."""
    if not os.path.isfile(path):
        raise UsageError("cannot read the camera file %s" % path)
    try:
        with open(path, "rb") as f:
            text = f.read().decode("utf-8")
    except (OSError, UnicodeDecodeError):
        text = None
    stripped = text.lstrip() if text is not None else ""
    yaml = stripped != "" and stripped[0] not in "<{"
    fs = None
    if text is not None:
        if yaml and not stripped.startswith("%YAML"):
            text = "%YAML:1.0\n---\n" + text
        flags = cv2.FILE_STORAGE_READ | cv2.FILE_STORAGE_MEMORY | (cv2.FILE_STORAGE_FORMAT_YAML if yaml else 0)
        try:
            fs = cv2.FileStorage(text, flags)
        except (cv2.error, SystemError):  # cv2 4.6 reports a parse error as a SystemError
            fs = None
    if fs is None or not fs.isOpened():
        raise UsageError("cannot parse the camera file %s (an OpenCV FileStorage or ROS camera_info file)" % path)
    return fs


def _matrix(node, what):
    """an !!opencv-matrix node, or ROS's {rows, cols, data}; None when absent"""
    if node.empty() or node.isNone():
        return None
    if node.isMap() and node.getNode("dt").empty():
        data = node.getNode("data")
        values = [data.at(i).real() for i in range(data.size())] if data.isSeq() else []
        rows, cols = int(node.getNode("rows").real()), int(node.getNode("cols").real())
        if rows <= 0 or cols <= 0 or rows * cols != len(values):
            raise UsageError("%s has rows x cols different from its data's length" % what)
        return np.array(values, dtype=np.float64).reshape(rows, cols)
    m = node.mat()
    if m is None:
        raise UsageError("%s is not a matrix" % what)
    if m.ndim != 2:
        raise UsageError("%s is not a matrix of numbers" % what)
    return m.astype(np.float64)


def read_camera(args):
    """(K, dist) from --intrinsics / --distortion or the --camera file"""
    if args.intrinsics:
        fx, fy, cx, cy = args.intrinsics
        K = np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1.0]])
        dist = np.array(args.distortion or [], dtype=np.float64)
        if dist.size not in (0, 4, 5, 8, 12, 14):
            raise UsageError("--distortion needs 4, 5, 8, 12 or 14 numbers")
        return K, dist
    fs = _camera_storage(args.camera)
    where = "the camera file %s: " % args.camera
    model = fs.getNode("distortion_model")
    if model.isString() and model.string() in ("equidistant", "fisheye"):
        raise UsageError(where + "the %s (fisheye) model is not OpenCV's camera model" % model.string())
    K = _matrix(fs.getNode("camera_matrix"), where + "camera_matrix")
    if K is None or K.shape != (3, 3):
        raise UsageError(where + "no 3x3 camera_matrix")
    if not (K[0, 0] > 0 and K[1, 1] > 0 and np.isfinite(K).all()):
        raise UsageError(where + "camera_matrix needs positive finite focal lengths")
    d = _matrix(fs.getNode("distortion_coefficients"), where + "distortion_coefficients")
    dist = np.zeros(0) if d is None else d.ravel()
    if dist.size not in (0, 4, 5, 8, 12, 14):
        raise UsageError(where + "distortion_coefficients needs 4, 5, 8, 12 or 14 numbers")
    if not np.isfinite(dist).all():
        raise UsageError(where + "distortion_coefficients has a number that is not finite")
    return K, dist


IMAGE_EXTENSIONS = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pgm", ".ppm", ".pbm", ".webp", ".jp2", ".exr", ".hdr"}


def is_image_file(path):
    """read (or refused) as an image, never handed to a video decoder"""
    return os.path.splitext(path)[1].lower() in IMAGE_EXTENSIONS or cv2.haveImageReader(path)


def frames(source):
    """(name, grayscale frame, is_video) of an image, a directory of images, a video or a camera."""
    if source.isdigit() or (os.path.isfile(source) and not is_image_file(source)):
        capture = cv2.VideoCapture(int(source) if source.isdigit() else source)
        if not capture.isOpened():
            raise UsageError("cannot open %s as an image or a video" % source)
        k = 0
        while True:
            ok, frame = capture.read()
            if not ok or frame is None:
                if k == 0:
                    raise UsageError("cannot read a frame from %s" % source)
                return
            yield "%s:%d" % (os.path.basename(source), k), cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY), True
            k += 1
    if os.path.isdir(source):
        files = [f for f in sorted(glob.glob(os.path.join(source, "*"))) if os.path.isfile(f) and is_image_file(f)]
        if not files:
            raise UsageError("no images in %s" % source)
    elif os.path.isfile(source):
        files = [source]
    else:
        raise UsageError("no such file or directory: %s" % source)
    for f in files:
        image = cv2.imread(f, cv2.IMREAD_GRAYSCALE)
        if image is None:
            raise UsageError("cannot read the image %s" % f)
        yield f, image, False


def draw(canvas, det, K, dist):
    pts = det["corners"]
    for i in range(4):
        p, q = pts[i], pts[(i + 1) % 4]
        cv2.line(canvas, (int(round(p[0])), int(round(p[1]))), (int(round(q[0])), int(round(q[1]))), (40, 200, 40), 2, cv2.LINE_AA)
    cv2.putText(canvas, str(det["id"]), (int(pts[3][0]) + 2, int(pts[3][1]) - 6), cv2.FONT_HERSHEY_SIMPLEX, 0.5,
                (40, 40, 230), 1, cv2.LINE_AA)
    if det["pose"] is not None:
        cv2.drawFrameAxes(canvas, K, dist, det["pose"]["rvec"], det["pose"]["tvec"], det["tag_size"] / 2, 2)


def compare_methods(gray, corners, size, family, K, dist):
    """(method, rvec, tvec, seconds) for POLY4 (the sample's pose: its pick refined on the border, when
    gray is given), POLY4 on the corners alone, and cv2.solvePnP's planar methods."""
    out = []
    raw = corners + 0.5  # back to AprilTag's pixel convention, which estimateSquareTagPose takes
    for name, image in (("POLY4", gray), ("POLY4 corners", None)):
        start = time.perf_counter()
        pose = estimate_tag(raw, size, K, dist, image, family, None)["pose"]
        out.append((name, pose["rvec"] if pose else None, pose["tvec"] if pose else None, time.perf_counter() - start))
    for name in ("IPPE_SQUARE", "SQPNP", "ITERATIVE"):
        start = time.perf_counter()
        ok, r, t = cv2.solvePnP(tag_object_points(size), corners, K, dist, flags=getattr(cv2, "SOLVEPNP_" + name))
        out.append((name, r.ravel() if ok else None, t.ravel() if ok else None, time.perf_counter() - start))
    return out


SIZE_CLASSES = [("all tags", 0, 1e9), ("narrower than 60 px", 0, 60), ("60-100 px", 60, 100),
                ("wider than 100 px", 100, 1e9)]


def comparison_summary(rows):
    """[(size class, tag count, [(method, rot median, rot p90, trans median, trans p90, flips, failed,
    us per tag)])] of the compared rows (width, poses, errors)"""
    methods = [m[0] for m in rows[0][1]] if rows else []
    summary = []
    for title, lo, hi in SIZE_CLASSES:
        chosen = [r for r in rows if lo <= r[0] < hi]
        lines = []
        for m, name in enumerate(methods):
            errs = [r[2][m] for r in chosen if r[2][m] is not None]
            rot = [e[0] for e in errs] or [np.nan]
            tr = [e[1] for e in errs] or [np.nan]
            us = np.median([r[1][m][3] * 1e6 for r in chosen]) if chosen else np.nan
            lines.append((name, np.median(rot), np.percentile(rot, 90), np.median(tr), np.percentile(tr, 90),
                          sum(e[2] for e in errs), len(chosen) - len(errs), us))
        summary.append((title, len(chosen), lines))
    return summary


def print_comparison(summary):
    for title, count, lines in summary:
        print("\n%s (%d tags)\n| method | rotation deg median / p90 | translation %% median / p90 | flips | failed | us per tag |"
              "\n|---|---|---|---|---|---|" % (title, count))
        for line in lines:
            print("| %s | %.3f / %.3f | %.3f / %.3f | %d | %d | %.1f |" % line)


def plot_comparison(summary, path):
    """rotation error median (filled) and p90 (outlined) of each method, one group per size class"""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise UsageError("--plot needs matplotlib (python3-matplotlib, or pip install matplotlib)") from None
    methods = [line[0] for line in summary[0][2]]
    fig, ax = plt.subplots(figsize=(10, 4))
    width = 0.8 / max(1, len(methods))
    for m, name in enumerate(methods):
        x = np.arange(len(summary)) + (m - (len(methods) - 1) / 2) * width
        color = "C%d" % m
        ax.bar(x, [g[2][m][1] for g in summary], width * 0.9, color=color, label=name)
        ax.bar(x, [g[2][m][2] for g in summary], width * 0.9, fill=False, edgecolor=color)
    ax.set_xticks(np.arange(len(summary)))
    ax.set_xticklabels(["%s (%d)" % (g[0], g[1]) for g in summary])
    ax.set_ylabel("rotation error, degrees (bar: median, outline: p90)")
    ax.legend(fontsize="small", ncol=2)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    try:
        fig.savefig(path, dpi=100)
    except OSError as e:
        raise UsageError("cannot write %s (%s)" % (path, e)) from None
    plt.close(fig)


def detections_of(detector, gray, args, K, dist, previous, track):
    """each detection's poses (estimate_tag; no pose for an id without a size)"""
    dets = []
    for d in detector.detect(gray):
        tag_id, size = int(d["id"]), size_of(args, int(d["id"]))
        raw = np.asarray(d["lb-rb-rt-lt"], dtype=np.float64)
        found = estimate_tag(raw, size, K, dist, gray if args.border else None, args.family,
                             previous.get(tag_id) if track else None) if size else \
            {"solutions": [], "picked": -1, "pose": None, "on_border": False}
        dets.append(dict(found, id=tag_id, corners=apriltag_to_opencv_pixels(raw), tag_size=size,
                         hamming=int(d["hamming"]), decision_margin=float(d["margin"])))
    return dets


def warn_if_far(dets, warned):
    """a tag farther than FARTHEST_PLAUSIBLE_DISTANCE most likely has its size in the wrong unit: said
    once (returns whether it has been said)"""
    for d in dets:
        distance = np.linalg.norm(d["pose"]["tvec"]) if d["pose"] is not None else 0
        if distance > FARTHEST_PLAUSIBLE_DISTANCE and not warned:
            print("apriltag_pose.py: warning: tag %d is %.0f m away with a size of %g m: is the size in metres? "
                  "(said once)" % (d["id"], distance, d["tag_size"]), file=sys.stderr)
            warned = True
    return warned


def print_detection(name, det):
    if det["picked"] < 0:
        print("%s id %d: no pose%s" % (os.path.basename(name), det["id"],
                                      "" if det["tag_size"] else " (no size given for this id)"))
        return
    s = det["pose"]
    line = "%s id %d: rvec [%.6f %.6f %.6f] tvec [%.6f %.6f %.6f] rms %.3f px" % (
        (os.path.basename(name), det["id"]) + tuple(s["rvec"]) + tuple(s["tvec"]) + (s["rms"],))
    if det["on_border"]:
        line += " (refined on the border)"
    if len(det["solutions"]) > 1:
        line += " (other solution: rms %.3f px)" % det["solutions"][1 - det["picked"]]["rms"]
    print(line)


def _finite(x):
    """a JSON number: a float, or None (null) when not finite"""
    x = float(x)
    return x if np.isfinite(x) else None


def _numbers(values):
    return [_finite(x) for x in np.asarray(values, dtype=np.float64).ravel()]


def _rows(matrix):
    return [_numbers(row) for row in np.asarray(matrix, dtype=np.float64).reshape(3, 3)]


def pose_json(s):
    """the reported pose: rvec, tvec, R, quaternion (w, x, y, z; from the axis and angle of rvec), rms"""
    rvec = np.asarray(s["rvec"], dtype=np.float64).ravel()
    angle = float(np.linalg.norm(rvec))
    k = np.sin(angle / 2) / angle if angle > 0 else 0.5
    quaternion = [np.cos(angle / 2), k * rvec[0], k * rvec[1], k * rvec[2]]
    return {"rvec": _numbers(rvec), "tvec": _numbers(s["tvec"]), "R": _rows(cv2.Rodrigues(rvec)[0]),
            "quaternion": _numbers(quaternion), "rms": _finite(s["rms"])}


def detection_json(det, family):
    """one detection as the C++ sample's pose_json.cpp writes it"""
    out = {"id": det["id"], "family": family, "hamming": det["hamming"],
           "decision_margin": _finite(det["decision_margin"]), "tag_size": _finite(det["tag_size"] or 0),
           "corners": [_numbers(c) for c in det["corners"]], "pose_found": det["pose"] is not None}
    if det["pose"] is not None:
        out.update(pose_json(det["pose"]))
    out["refined_on_border"] = det["on_border"]
    out["solutions"] = [{"rvec": _numbers(s["rvec"]), "tvec": _numbers(s["tvec"]), "rms": _finite(s["rms"])}
                        for s in det["solutions"]]
    return out


def write_json(path, K, dist, images):
    """{"camera", "units", "images"}: the C++ sample's file (samples/cpp/apriltag/pose_json.hpp)"""
    document = {"camera": {"camera_matrix": _rows(K), "distortion_coefficients": _numbers(dist)},
                "units": {"length": "m", "angle": "rad", "image": "px"}, "images": images}
    try:
        with open(path, "w") as f:
            json.dump(document, f, indent=1, allow_nan=False)
    except OSError as e:
        raise UsageError("cannot write %s (%s)" % (path, e.strerror)) from None


def truth_lookup(path):
    try:
        with open(path) as f:
            truth = json.load(f)
        return {(im["file"], t["id"]): t for im in truth["images"] for t in im["tags"]}, \
            sum(len(im["tags"]) for im in truth["images"])
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise UsageError("cannot read the ground truth file %s (%s)" % (path, e))


def report_against_truth(name, dets, gray, args, K, dist, truth, report, compared):
    """each detection with a ground truth: its error into `report`, and with --compare every method's"""
    base = os.path.basename(name)
    for d in dets:
        t = truth.get((base, d["id"]))
        if t is None:
            continue
        width = tag_width_px(d["corners"])
        err = pose_error(d["pose"]["rvec"], d["pose"]["tvec"], t) if d["pose"] is not None else None
        report.append((base, d["id"], width, err))
        if args.compare and d["tag_size"]:
            poses = compare_methods(gray if args.border else None, d["corners"], d["tag_size"], args.family, K, dist)
            compared.append((width, poses, [pose_error(r, tv, t) if r is not None else None for _, r, tv, _ in poses]))


def write_annotated(name, gray, dets, args, K, dist, is_video):
    """the image with every tag's outline, id and axes, into --out-dir (and each tag's line printed)"""
    canvas = cv2.cvtColor(gray, cv2.COLOR_GRAY2BGR)
    for d in dets:
        print_detection(name, d)
        draw(canvas, d, K, dist)
    base = os.path.basename(name)
    if args.out_dir and not cv2.imwrite(os.path.join(args.out_dir, base + (".png" if is_video else "")), canvas):
        raise UsageError("cannot write into %s" % args.out_dir)


def print_truth_report(report, truth_count):
    print("\nPOLY4 against the ground truth (%d tags detected of %d)" % (len(report), truth_count))
    print("| image | id | width px | rotation deg | translation % | flipped |\n|---|---|---|---|---|---|")
    for base, tag_id, width, err in report:
        print("| %s | %d | %.1f | %s |" % (base, tag_id, width, "no pose | |" if err is None else
                                         "%.3f | %.3f | %s" % (err[0], err[1], "yes" if err[2] else "no")))


def run(args):
    K, dist = read_camera(args)
    if args.family not in FAMILIES:
        raise UsageError("unknown tag family '%s' (known: %s)" % (args.family, ", ".join(FAMILIES)))
    detector = apriltag.apriltag(args.family)
    truth, truth_count = truth_lookup(args.ground_truth) if args.ground_truth else ({}, 0)
    if args.out_dir:
        os.makedirs(args.out_dir, exist_ok=True)
    images, previous, report, compared, warned = [], {}, [], [], False
    for name, gray, is_video in frames(args.input):
        track = is_video if args.track is None else args.track
        dets = detections_of(detector, gray, args, K, dist, previous, track)
        previous = {d["id"]: d["pose"] for d in dets if d["pose"] is not None}
        warned = warn_if_far(dets, warned)
        write_annotated(name, gray, dets, args, K, dist, is_video)
        report_against_truth(name, dets, gray, args, K, dist, truth, report, compared)
        images.append({"file": os.path.basename(name), "detections": [detection_json(d, args.family) for d in dets]})
    if args.json:
        write_json(args.json, K, dist, images)
    if args.ground_truth:
        print_truth_report(report, truth_count)
    if args.compare:
        print("\nComparison on the same corners")
        summary = comparison_summary(compared)
        print_comparison(summary)
        if args.plot:
            plot_comparison(summary, args.plot)


LARGEST_PLAUSIBLE_TAG_SIZE = 2.0  # metres: larger sizes are warned about (a unit mistake)
FARTHEST_PLAUSIBLE_DISTANCE = 50.0  # metres: a size in the wrong unit puts tags this far away


def tag_sizes(text):
    """--tag-sizes ID=M,ID=M -> {id: metres}"""
    sizes = {}
    for item in text.split(","):
        tag_id, eq, size = item.partition("=")
        try:
            ok = eq and tag_id.strip().isdigit() and int(tag_id) <= 1000000 and float(size) > 0 and np.isfinite(float(size))
        except ValueError:
            ok = False
        if not ok:
            raise argparse.ArgumentTypeError("--tag-sizes: '%s' is not ID=METRES with a positive size (for example 3=0.16)"
                                             % item)
        sizes[int(tag_id)] = float(size)
    return sizes


def size_of(args, tag_id):
    """the size of tag `tag_id` in metres, None when none was given"""
    return args.tag_sizes.get(tag_id, args.tag_size)


def option_parser():
    ap = argparse.ArgumentParser(
        prog="apriltag_pose.py",
        usage="%(prog)s INPUT (--camera CAMERA.yml | --intrinsics fx,fy,cx,cy) (--tag-size METRES | "
              "--tag-sizes ID=M,...) [options]",
        description="AprilTag poses with SOLVEPNP_POLY4: both planar solutions of each tag from its four corners, "
                    "the pick refined on the tag's border.")
    ap.add_argument("input", metavar="INPUT", help="an image, a directory of images, a video file or a camera index")
    ap.add_argument("--camera", metavar="CAMERA.yml",
                    help="the camera: an OpenCV FileStorage file (YAML, XML or JSON) with camera_matrix and "
                         "distortion_coefficients, as OpenCV's calibration writes it, or a ROS camera_info YAML")
    ap.add_argument("--intrinsics", metavar="fx,fy,cx,cy", type=lambda s: numbers(s, "--intrinsics"),
                    help="the camera matrix's entries, in place of --camera")
    ap.add_argument("--distortion", metavar="k1,k2,p1,p2[,k3...]", type=lambda s: numbers(s, "--distortion"),
                    help="OpenCV's distortion coefficients (4, 5, 8, 12 or 14), with --intrinsics")
    ap.add_argument("--tag-size", metavar="METRES", type=float,
                    help="the side of the square through the four detected corners: for tag36h11, tag25h9 and "
                         "tag16h5 the black border's outer edge; for the other families a square inside the printed "
                         "tag, 5 of its 9 cells (tagStandard41h12, tagCircle21h7), 6 of 10 (tagStandard52h13, "
                         "tagCustom48h12) or 5 of 11 (tagCircle49h12)")
    ap.add_argument("--tag-sizes", metavar="ID=M,ID=M", type=tag_sizes, default={},
                    help="sizes of single tags by id, in metres; other ids take --tag-size (or get no pose)")
    ap.add_argument("--family", metavar="NAME", default="tag36h11", help="the tag family (default tag36h11)")
    ap.add_argument("--json", metavar="OUT.json",
                    help="write the camera and every tag's poses, corners and detection quality")
    ap.add_argument("--out-dir", metavar="DIR", help="write each image with the tags' outlines, ids and axes")
    ap.add_argument("--ground-truth", metavar="TRUTH.json",
                    help="print each tag's error against these poses (samples/data/render_apriltags.py)")
    ap.add_argument("--compare", action="store_true",
                    help="with --ground-truth: compare POLY4 with the other solvers on the same corners")
    ap.add_argument("--plot", metavar="PLOT.png", help="with --compare: draw the comparison")
    ap.add_argument("--track", dest="track", action="store_true", default=None,
                    help="prefer the planar solution closest to the tag's pose in the previous frame (default for video)")
    ap.add_argument("--no-track", dest="track", action="store_false",
                    help="always take the planar solution of the lower error (default for images)")
    ap.add_argument("--no-border", dest="border", action="store_false",
                    help="report the pose from the corners, without the refinement on the tag's border")
    return ap


def parse_args(argv):
    ap = option_parser()
    args = ap.parse_args(argv)
    if args.tag_size is not None and not (args.tag_size > 0 and np.isfinite(args.tag_size)):
        ap.error("--tag-size must be a positive number of metres (got '%s')" % args.tag_size)
    if args.tag_size is None and not args.tag_sizes:
        ap.error("--tag-size (or --tag-sizes) must give the tags' size in metres")
    if (args.camera is None) == (args.intrinsics is None):
        ap.error("give the camera as --camera CAMERA.yml or as --intrinsics fx,fy,cx,cy (one of them)")
    if args.intrinsics is not None and (len(args.intrinsics) != 4 or not (args.intrinsics[0] > 0 and args.intrinsics[1] > 0)):
        ap.error("--intrinsics needs fx,fy,cx,cy with positive focal lengths")
    if args.compare and not args.ground_truth:
        ap.error("--compare needs --ground-truth TRUTH.json")
    if args.plot and not args.compare:
        ap.error("--plot needs --compare")
    sizes = dict(args.tag_sizes)
    sizes[-1] = args.tag_size or 0
    for tag_id, size in sorted(sizes.items()):
        if size > LARGEST_PLAUSIBLE_TAG_SIZE:
            print("apriltag_pose.py: warning: a tag size of %g m%s: are the sizes in metres?"
                  % (size, "" if tag_id < 0 else " (id %d)" % tag_id), file=sys.stderr)
    return args


def main(argv=None):
    args = parse_args(argv)
    try:
        run(args)
    except UsageError as e:
        print("apriltag_pose.py: %s" % e, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
