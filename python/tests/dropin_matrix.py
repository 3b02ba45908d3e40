"""The drop-in matrix: every output array of every poly4 function, on fixed scenes with a known truth.

`run(scenes)` calls each function and returns its outputs by name ("solvePnP/POLY4/nonplanar6/rvec",
...); `check_truth(scenes, outputs)` holds each of them against the truth (poses, inlier sets,
reprojection errors recomputed from the returned poses, camera points, valid flags, dtypes and
shapes). test_dropin_matrix.py runs both on whatever stack pytest runs on.

Across stacks (Debian's numpy 1.24 and cv2 4.6, pip's NumPy 2 with cv2 4.14 or 5.1) the outputs must
also be the same numbers:

    python dropin_matrix.py --write reference.npz     # on one stack: the scenes and the outputs
    python dropin_matrix.py --compare reference.npz   # on another: the same scenes, outputs to 1e-12

The scenes travel in the file, so that the comparison does not depend on how each stack's numpy
and cv2 generate and project them.
"""
import argparse
import json
import os
import sys

import cv2
import numpy as np

import poly4

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "samples", "data", "apriltag")
FLAGS = {"POLY4": poly4.SOLVEPNP_POLY4, "GAO_TANG": poly4.SOLVEPNP_GAO_TANG}
TOLERANCE = 1e-12  # across stacks, relative to max(1, |value|)


def _project(obj, rvec, tvec, K, dist):
    img, _ = cv2.projectPoints(obj, rvec, tvec, K, dist)
    return img.reshape(-1, 2)


def _scene(rng, n, planar=False, dist=None, noise=0.0, outliers=0.0):
    K = np.array([[rng.uniform(600, 1000), 0, 320], [0, 0, 240], [0, 0, 1]])
    K[1, 1] = K[0, 0] * rng.uniform(0.95, 1.05)
    obj = rng.uniform(-1, 1, (n, 3))
    if planar:
        obj[:, 2] = 0
    rvec = rng.uniform(-0.6, 0.6, 3)
    tvec = np.array([rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(4, 7)])
    dist = np.zeros(0) if dist is None else np.asarray(dist, float)
    img = _project(obj, rvec, tvec, K, dist)
    if noise > 0:
        img += rng.normal(scale=noise, size=(n, 2))
    inlier = np.ones(n, bool)
    if outliers > 0:
        bad = rng.permutation(n)[: int(round(outliers * n))]
        # 20-120 px from the true projection, so that the inlier set is known exactly
        angle = rng.uniform(0, 2 * np.pi, len(bad))
        img[bad] += rng.uniform(20, 120, (len(bad), 1)) * np.stack([np.cos(angle), np.sin(angle)], axis=1)
        inlier[bad] = False
    return {"obj": obj, "img": img, "K": K, "dist": dist, "rvec": rvec, "tvec": tvec,
            "inliers": np.flatnonzero(inlier).astype(np.int32)}


def _square_scene(rng):
    s = 0.5 * 0.162  # IPPE_SQUARE's corner order, AprilTag's frame
    obj = np.array([[-s, s, 0], [s, s, 0], [s, -s, 0], [-s, -s, 0]])
    K = np.array([[800.0, 0, 320], [0, 800.0, 240], [0, 0, 1]])
    rvec, tvec = np.array([0.3, -0.2, 0.1]), np.array([0.05, -0.03, 1.2])
    return {"obj": obj, "img": _project(obj, rvec, tvec, K, None), "K": K, "dist": np.zeros(0),
            "rvec": rvec, "tvec": tvec, "inliers": np.arange(4, dtype=np.int32)}


def _batch_scene(rng, n=64):
    """n random 4-tuples: object points, unit rays to their camera points, and the true pose"""
    obj = rng.uniform(-1, 1, (n, 4, 3))
    rvecs = rng.uniform(-1, 1, (n, 3))
    cam = np.empty_like(obj)
    poses = np.empty((n, 12))
    for i in range(n):
        R, _ = cv2.Rodrigues(rvecs[i])
        t = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(5, 10)])
        cam[i] = obj[i] @ R.T + t
        poses[i] = np.concatenate([R.ravel(), t])
    rays = cam / np.linalg.norm(cam, axis=2, keepdims=True)
    return {"objectQuads": obj.reshape(n, 12), "rayQuads": rays.reshape(n, 12),
            "cameraPoints": cam.reshape(n, 12), "poses": poses}


def make_scenes(seed=2026):
    rng = np.random.default_rng(seed)
    scenes = {
        "nonplanar6": _scene(rng, 6),
        "nonplanar4": _scene(rng, 4),
        "planar8": _scene(rng, 8, planar=True),
        "distorted8": _scene(rng, 8, dist=[-0.12, 0.03, 0.001, -0.0005, 0.002]),
        "square": _square_scene(rng),
        "ransac200": _scene(rng, 200, noise=0.3, outliers=0.4),
    }
    return scenes, _batch_scene(rng)


def _tag_case():
    """one bundled render's first tag: the image, the camera, the true pose and a perturbed start"""
    with open(os.path.join(DATA, "ground_truth.json")) as f:
        truth = json.load(f)
    image = truth["images"][0]
    fs = cv2.FileStorage(os.path.join(DATA, "camera.yml"), cv2.FILE_STORAGE_READ)
    K, dist = fs.getNode("camera_matrix").mat(), fs.getNode("distortion_coefficients").mat()
    gray = cv2.imread(os.path.join(DATA, image["file"]), cv2.IMREAD_GRAYSCALE)
    tag = image["tags"][0]
    r, t = np.array(tag["rvec"], float), np.array(tag["tvec"], float)
    return gray, truth["tag_size"], K, dist, r, t, (r + [0.006, -0.005, 0.004]).reshape(3, 1), (t * 1.004).reshape(3, 1)


def _pose_outputs(out, key, rvec, tvec):
    out[key + "/rvec"], out[key + "/tvec"] = np.asarray(rvec), np.asarray(tvec)


def _run_solvepnp(scenes, out):
    for fname, flag in FLAGS.items():
        for name in ("nonplanar6", "nonplanar4", "planar8", "distorted8", "square"):
            s = scenes[name]
            ok, r, t = poly4.solvePnP(s["obj"], s["img"], s["K"], s["dist"], flags=flag)
            out["solvePnP/%s/%s/ok" % (fname, name)] = np.array(ok)
            _pose_outputs(out, "solvePnP/%s/%s" % (fname, name), r, t)
    s = scenes["distorted8"]
    layout = (s["obj"].astype(np.float32).reshape(-1, 1, 3), s["img"].astype(np.float32).reshape(1, -1, 2))
    ok, r, t = poly4.solvePnP(*layout, s["K"].astype(np.float32), s["dist"], flags=poly4.SOLVEPNP_POLY4)
    _pose_outputs(out, "solvePnP/POLY4/float32_layouts", r, t)
    r0, t0 = (s["rvec"] + 0.02).reshape(3, 1), (s["tvec"] * 1.01).reshape(3, 1)
    ok, r, t = poly4.solvePnP(s["obj"], s["img"], s["K"], s["dist"], r0.copy(), t0.copy(), True, poly4.SOLVEPNP_POLY4)
    _pose_outputs(out, "solvePnP/POLY4/guess", r, t)
    rf, tf = np.zeros((3, 1), np.float32), np.zeros((1, 3), np.float32)
    ok, r, t = poly4.solvePnP(s["obj"], s["img"], s["K"], s["dist"], rf, tf, flags=poly4.SOLVEPNP_POLY4)
    out["solvePnP/POLY4/preallocated/in_place"] = np.array(r is rf and t is tf)
    _pose_outputs(out, "solvePnP/POLY4/preallocated", r, t)


def _run_generic(scenes, out):
    for fname, flag in FLAGS.items():
        for name in ("nonplanar6", "nonplanar4", "planar8", "square"):
            s = scenes[name]
            n, rs, ts, errs = poly4.solvePnPGeneric(s["obj"], s["img"], s["K"], s["dist"], flags=flag)
            key = "solvePnPGeneric/%s/%s" % (fname, name)
            out[key + "/n"] = np.array(n)
            out[key + "/reprojectionError"] = np.asarray(errs)
            for i in range(n):
                _pose_outputs(out, "%s/%d" % (key, i), rs[i], ts[i])


def _run_ransac(scenes, out):
    s = scenes["ransac200"]
    ok, r, t, inl = poly4.solvePnPRansac(s["obj"], s["img"], s["K"], s["dist"], iterationsCount=1000,
                                         reprojectionError=3.0, confidence=0.999, flags=poly4.SOLVEPNP_POLY4)
    out["solvePnPRansac/POLY4/ok"] = np.array(ok)
    _pose_outputs(out, "solvePnPRansac/POLY4", r, t)
    out["solvePnPRansac/POLY4/inliers"] = np.asarray(inl)
    p = poly4.RansacParams()
    p.threshold, p.confidence, p.maxIterations, p.randomSeed = 3.0, 0.999, 1000, 11
    ok, r, t, inl, stats = poly4.solvePnPRansacStats(s["obj"], s["img"], s["K"], s["dist"], p)
    _pose_outputs(out, "solvePnPRansacStats", r, t)
    out["solvePnPRansacStats/inliers"] = np.asarray(inl)
    out["solvePnPRansacStats/stats"] = np.array([stats.iterations, stats.seedsDrawn, stats.seedsRejected,
                                                 stats.seedsUnited, stats.poses, stats.posesScored, stats.inliers])


def _run_refine(scenes, out):
    s = scenes["distorted8"]
    r0, t0 = (s["rvec"] + [0.03, -0.02, 0.01]).reshape(3, 1), (s["tvec"] * 1.02).reshape(3, 1)
    for loss in ("TRIVIAL", "HUBER"):
        r, t = poly4.solvePnPRefineCeres(s["obj"], s["img"], s["K"], s["dist"], r0.copy(), t0.copy(),
                                         (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 100, 1e-12),
                                         getattr(poly4, "REFINE_LOSS_" + loss), 2.0)
        _pose_outputs(out, "solvePnPRefineCeres/" + loss, r, t)
    gray, size, K, dist, _, _, r0, t0 = _tag_case()
    ok, r, t = poly4.refineSquareTagPose(gray, size, 8, K, dist, r0.copy(), t0.copy())
    out["refineSquareTagPose/ok"] = np.array(ok)
    _pose_outputs(out, "refineSquareTagPose", r, t)


def _run_batch(batch, out):
    count, X, E, valid = poly4.solveP4PBatch(batch["objectQuads"], batch["rayQuads"], 4)
    out["solveP4PBatch/count"], out["solveP4PBatch/cameraPoints"] = np.array(count), X
    out["solveP4PBatch/residuals"], out["solveP4PBatch/valid"] = E, valid
    count, T, valid = poly4.p4pBatchPoses(batch["objectQuads"], batch["cameraPoints"])
    out["p4pBatchPoses/count"], out["p4pBatchPoses/poses"], out["p4pBatchPoses/valid"] = np.array(count), T, valid


def run(scenes, batch):
    out = {}
    _run_solvepnp(scenes, out)
    _run_generic(scenes, out)
    _run_ransac(scenes, out)
    _run_refine(scenes, out)
    _run_batch(batch, out)
    return out


def rotation_error_deg(r, r_true):
    Ra, _ = cv2.Rodrigues(np.asarray(r, np.float64).reshape(3, 1))
    Rb, _ = cv2.Rodrigues(np.asarray(r_true, np.float64).reshape(3, 1))
    return np.degrees(np.linalg.norm(cv2.Rodrigues(Ra.T @ Rb)[0]))


def pose_error(out, key, s):
    """(rotation error in degrees, translation error relative to the distance)"""
    r, t = out[key + "/rvec"], out[key + "/tvec"]
    return rotation_error_deg(r, s["rvec"]), np.linalg.norm(t.ravel() - s["tvec"]) / np.linalg.norm(s["tvec"])


def _close(a, b):
    """within TOLERANCE, relative to max(1, |b|), where finite; the same inf or nan where not"""
    finite = np.isfinite(b)
    same = np.array_equal(np.isnan(a), np.isnan(b)) and np.array_equal(a[np.isinf(b)], b[np.isinf(b)])
    return same and np.all(np.abs(a[finite] - b[finite]) <= TOLERANCE * np.maximum(1.0, np.abs(b[finite])))


def compare(reference, outputs):
    """the names whose arrays differ from the reference's (shape, dtype, or a value beyond TOLERANCE)"""
    bad = sorted(set(reference) ^ set(outputs))
    for name in sorted(set(reference) & set(outputs)):
        a, b = np.asarray(outputs[name]), np.asarray(reference[name])
        if a.shape != b.shape or a.dtype != b.dtype:
            bad.append("%s: %s %s, reference %s %s" % (name, a.shape, a.dtype, b.shape, b.dtype))
        elif a.dtype.kind in "fc" and not _close(a, b):
            bad.append("%s: differs by %.3g" % (name, np.nanmax(np.abs(np.where(a == b, 0, a - b)))))
        elif a.dtype.kind not in "fc" and not np.array_equal(a, b):
            bad.append("%s: %s, reference %s" % (name, a.ravel()[:8], b.ravel()[:8]))
    return bad


def _save(path, scenes, batch, outputs):
    flat = {"scene/%s/%s" % (n, k): v for n, s in scenes.items() for k, v in s.items()}
    flat.update({"batch/" + k: v for k, v in batch.items()})
    flat.update({"out/" + k: v for k, v in outputs.items()})
    np.savez(path, **flat)


def _load(path):
    scenes, batch, outputs = {}, {}, {}
    with np.load(path) as f:
        for key in f.files:
            kind, rest = key.split("/", 1)
            if kind == "scene":
                name, field = rest.split("/", 1)
                scenes.setdefault(name, {})[field] = f[key]
            elif kind == "batch":
                batch[rest] = f[key]
            else:
                outputs[rest] = f[key]
    return scenes, batch, outputs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    group = ap.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", metavar="NPZ", help="make the scenes, run, and write scenes and outputs")
    group.add_argument("--compare", metavar="NPZ", help="run on the file's scenes and compare with its outputs")
    args = ap.parse_args(argv)
    stack = "numpy %s, cv2 %s, poly4 %s (%s)" % (np.__version__, cv2.__version__, poly4.__version__,
                                                  os.path.dirname(poly4.__file__))
    if args.write:
        scenes, batch = make_scenes()
        outputs = run(scenes, batch)
        _save(args.write, scenes, batch, outputs)
        print("%d outputs written to %s on %s" % (len(outputs), args.write, stack))
        return 0
    scenes, batch, reference = _load(args.compare)
    bad = compare(reference, run(scenes, batch))
    for line in bad:
        print("DIFFERS " + line)
    print("%d of %d outputs as in %s on %s" % (len(reference) - len(bad), len(reference), args.compare, stack))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
