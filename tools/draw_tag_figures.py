#!/usr/bin/python3
"""Draws the README's tag figures from the bundled renders (samples/data/apriltag):

  doc/tag_both_solutions.png  the tag whose two planar solutions fit its corners most nearly alike:
                              both solutions' normals and the truth's
  doc/tag_comparison.png      the samples' comparison (samples/python/apriltag_pose.py --plot)

Needs Debian's python3-apriltag, matplotlib and poly4 (bash scripts/demo.sh installs them).

    /usr/bin/python3 tools/draw_tag_figures.py [--out doc]
"""
import argparse
import json
import os
import subprocess
import sys

import cv2
import numpy as np

import apriltag
import poly4

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
DATA = os.path.join(ROOT, "samples", "data", "apriltag")
SIZE = 0.16


def camera():
    fs = cv2.FileStorage(os.path.join(DATA, "camera.yml"), cv2.FILE_STORAGE_READ)
    return fs.getNode("camera_matrix").mat(), fs.getNode("distortion_coefficients").mat()


def hardest_tag(K, dist):
    """(file, detection, pose) of the tag whose second solution's error is nearest its first's"""
    detector = apriltag.apriltag("tag36h11")
    best = None
    for name in sorted(f for f in os.listdir(DATA) if f.endswith(".png")):
        gray = cv2.imread(os.path.join(DATA, name), cv2.IMREAD_GRAYSCALE)
        for d in detector.detect(gray):
            ok, pose = poly4.estimateSquareTagPose(d["lb-rb-rt-lt"], SIZE, K, dist, gray)
            if ok and len(pose.solutionErrors) == 2:
                ratio = pose.solutionErrors[1] / max(pose.solutionErrors[0], 1e-12)
                if best is None or ratio < best[0]:
                    best = (ratio, name, d, pose)
    return best[1:]


def draw_both_solutions(out, K, dist):
    name, det, pose = hardest_tag(K, dist)
    gray = cv2.imread(os.path.join(DATA, name), cv2.IMREAD_GRAYSCALE)
    with open(os.path.join(DATA, "ground_truth.json")) as f:
        truth = next(t for im in json.load(f)["images"] if im["file"] == name for t in im["tags"]
                     if t["id"] == int(det["id"]))
    scale = 4
    corners = np.asarray(det["lb-rb-rt-lt"]) - 0.5
    lo = np.floor(corners.min(axis=0) - 40).astype(int).clip(0)
    hi = np.ceil(corners.max(axis=0) + 40).astype(int)
    crop = cv2.cvtColor(gray[lo[1]:hi[1], lo[0]:hi[0]], cv2.COLOR_GRAY2BGR)
    canvas = cv2.resize(crop, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
    # the camera of the enlarged crop: pixel centres map as x' = scale (x - lo) + (scale - 1) / 2
    Kc = K.copy()
    Kc[0, :] *= scale
    Kc[1, :] *= scale
    Kc[0, 2] += -scale * lo[0] + (scale - 1) / 2
    Kc[1, 2] += -scale * lo[1] + (scale - 1) / 2
    # each pose's normal out of the tag (its -z, towards the camera), from the tag's centre
    def normal(rvec, tvec, color, thickness):
        ends = np.array([[0, 0, 0], [0, 0, -3 * SIZE]])
        p = cv2.projectPoints(ends, np.asarray(rvec, float), np.asarray(tvec, float), Kc, dist)[0].reshape(2, 2)
        cv2.arrowedLine(canvas, tuple(int(v) for v in p[0]), tuple(int(v) for v in p[1]), color, thickness,
                        cv2.LINE_AA, tipLength=0.08)
    other = 1 - pose.picked
    normal(truth["rvec"], truth["tvec"], (0, 200, 255), 5)
    normal(pose.solutionRvecs[other], pose.solutionTvecs[other], (200, 0, 200), 2)
    normal(pose.rvec, pose.tvec, (0, 160, 0), 2)
    width = np.mean(np.linalg.norm(np.roll(corners, -1, 0) - corners, axis=1))
    lines = [("%s, tag %d, %.0f px wide: its two planar poses" % (name, det["id"], width), (40, 40, 40)),
             ("green: the pick, corner error %.3f px" % pose.solutionErrors[pose.picked], (0, 130, 0)),
             ("magenta: the other, corner error %.3f px" % pose.solutionErrors[other], (170, 0, 170)),
             ("orange: the truth", (0, 140, 230))]
    for i, (text, color) in enumerate(lines):
        cv2.putText(canvas, text, (8, 22 + 20 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.5, color, 1, cv2.LINE_AA)
    path = os.path.join(out, "tag_both_solutions.png")
    cv2.imwrite(path, canvas, [cv2.IMWRITE_PNG_COMPRESSION, 9])
    return path


def draw_comparison(out):
    path = os.path.join(out, "tag_comparison.png")
    subprocess.run([sys.executable, os.path.join(ROOT, "samples", "python", "apriltag_pose.py"), DATA,
                    "--camera", os.path.join(DATA, "camera.yml"), "--tag-size", str(SIZE),
                    "--ground-truth", os.path.join(DATA, "ground_truth.json"), "--compare", "--plot", path],
                   check=True, stdout=subprocess.DEVNULL)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "doc"))
    args = ap.parse_args()
    K, dist = camera()
    for path in (draw_both_solutions(args.out, K, dist), draw_comparison(args.out)):
        print("wrote %s (%d bytes)" % (path, os.path.getsize(path)))


if __name__ == "__main__":
    main()
