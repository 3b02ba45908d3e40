#!/usr/bin/env python3
"""solvePnPRansac with SOLVEPNP_POLY4 beside cv2's RANSAC (its default kernel and AP3P), USAC_DEFAULT,
USAC_MAGSAC, USAC_ACCURATE and PoseLib's estimate_absolute_pose (defaults, and min_iterations=0), on
the same scenes in the same run: random non-planar objects, 1 px noise, outliers uniform over the
image, threshold 3 px, confidence 0.999. Prints median ms, success rate (rotation < 1 deg and
translation < 1 %) and the median rotation / translation errors per method, N and outlier rate.

usage: /usr/bin/python3 python/benchmarks/bench_ransac.py [--scenes 20] [--n 100 1000 10000]
       [--outliers 0.3 0.5 0.7] [--rng-seed S] [--json out.json] [--png out.png]
(PoseLib is skipped with a message when it is not installed: pip install poselib into the venv of
the README; PYTHONPATH=build/python uses the build tree.)
"""
import argparse
import json
import time

import cv2
import numpy as np

import poly4

try:
    import poselib
except ImportError:  # the bench runs without it
    poselib = None

K = np.array([[800.0, 0, 320], [0, 800.0, 240], [0, 0, 1]])
THRESHOLD = 3.0
CONFIDENCE = 0.999
MAX_ITERATIONS = 100000


def make_scene(rng, n, outliers):
    axis = rng.normal(size=3)
    rvec = axis / np.linalg.norm(axis) * np.radians(rng.uniform(0, 60))
    tvec = np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(4, 8)])
    obj = rng.uniform(-1, 1, size=(n, 3))
    img, _ = cv2.projectPoints(obj, rvec, tvec, K, None)
    img = img.reshape(-1, 2) + rng.normal(scale=1.0, size=(n, 2))
    bad = rng.random(n) < outliers
    img[bad] = rng.uniform([0, 0], [640, 480], size=(bad.sum(), 2))
    return obj, img, rvec, tvec


def pose_errors(rvec, tvec, rtrue, ttrue):
    R, _ = cv2.Rodrigues(np.asarray(rvec, float).reshape(3, 1))
    Rt, _ = cv2.Rodrigues(rtrue.reshape(3, 1))
    d, _ = cv2.Rodrigues(R.T @ Rt)
    return np.degrees(np.linalg.norm(d)), np.linalg.norm(np.asarray(tvec).ravel() - ttrue) / np.linalg.norm(ttrue)


def usac(method):
    p = cv2.UsacParams()
    p.sampler = cv2.SAMPLING_UNIFORM
    p.score = cv2.SCORE_METHOD_MSAC
    p.loMethod = cv2.LOCAL_OPTIM_INNER_LO
    p.threshold = THRESHOLD
    p.confidence = CONFIDENCE
    p.maxIterations = MAX_ITERATIONS
    if method == "USAC_MAGSAC":
        p.score = cv2.SCORE_METHOD_MAGSAC
        p.loMethod = cv2.LOCAL_OPTIM_SIGMA
    if method == "USAC_ACCURATE":
        p.loMethod = cv2.LOCAL_OPTIM_GC
    return p


def methods():
    def poly(obj, img):
        ok, r, t, _ = poly4.solvePnPRansac(obj, img, K, None, iterationsCount=MAX_ITERATIONS,
                                           reprojectionError=THRESHOLD, confidence=CONFIDENCE,
                                           flags=poly4.SOLVEPNP_POLY4)
        return ok, r, t

    def cv_ransac(flag):
        def run(obj, img):
            ok, r, t, _ = cv2.solvePnPRansac(obj, img, K, None, iterationsCount=MAX_ITERATIONS,
                                             reprojectionError=THRESHOLD, confidence=CONFIDENCE, flags=flag)
            return ok, r, t
        return run

    def cv_usac(name):
        params = usac(name)

        def run(obj, img):
            ok, _, r, t, _ = cv2.solvePnPRansac(obj, img, K.copy(), None, params=params)
            return ok, r, t
        return run

    def pl(min_iterations):
        camera = {"model": "PINHOLE", "width": 640, "height": 480, "params": [800.0, 800.0, 320.0, 240.0]}
        opt = {"max_reproj_error": THRESHOLD, "success_prob": CONFIDENCE, "max_iterations": MAX_ITERATIONS}
        if min_iterations is not None:
            opt["min_iterations"] = min_iterations

        def run(obj, img):
            pose, info = poselib.estimate_absolute_pose(img, obj, camera, opt, {})
            return info["num_inliers"] >= 4, cv2.Rodrigues(pose.R)[0], pose.t
        return run

    out = {"POLY4": poly, "RANSAC (default)": cv_ransac(cv2.SOLVEPNP_ITERATIVE),
           "RANSAC + AP3P": cv_ransac(cv2.SOLVEPNP_AP3P)}
    for name in ("USAC_DEFAULT", "USAC_MAGSAC", "USAC_ACCURATE"):
        out[name] = cv_usac(name)
    if poselib is not None:
        out["PoseLib"] = pl(None)
        out["PoseLib min_iterations=0"] = pl(0)
    else:
        print("(PoseLib is not installed: pip install poselib to compare with it)")
    return out


def run(args):
    table = []
    all_methods = methods()
    if args.methods:
        all_methods = {k: v for k, v in all_methods.items() if k.startswith(tuple(args.methods))}
    for n in args.n:
        for outliers in args.outliers:
            rng = np.random.default_rng(int(n * 100 + outliers * 10) if args.rng_seed is None else args.rng_seed)
            scenes = [make_scene(rng, n, outliers) for _ in range(args.scenes)]
            for name, f in all_methods.items():
                times, rot, tr, ok = [], [], [], 0
                for obj, img, rtrue, ttrue in scenes:
                    t0 = time.perf_counter()
                    found, r, t = f(obj, img)
                    times.append((time.perf_counter() - t0) * 1e3)
                    if found:
                        re, te = pose_errors(r, t, rtrue, ttrue)
                        rot.append(re)
                        tr.append(te)
                        ok += re < 1 and te < 0.01
                row = {"method": name, "n": n, "outliers": outliers, "ms": float(np.median(times)),
                       "success": ok / len(scenes), "_trans": tr if len(tr) == len(scenes) else None,
                       "rot_deg": float(np.median(rot)) if rot else float("nan"),
                       "trans_pct": float(np.median(tr)) * 100 if tr else float("nan")}
                table.append(row)
                print("%-26s N=%-6d out=%.0f%%  %9.3f ms  success %5.1f%%  rot %.4f deg  trans %.4f %%" % (
                    name, n, outliers * 100, row["ms"], row["success"] * 100, row["rot_deg"], row["trans_pct"]),
                    flush=True)
    return table


def paired(table, draws=2000):
    """POLY4's translation errors against each PoseLib setting's on the same scenes (rows where both
    succeeded on every scene): the ratio of the medians with a 95% bootstrap interval over the scenes,
    how often POLY4's error is the lower one, and the ratio of the mean squared errors."""
    rng = np.random.default_rng(0)
    for ours in (r for r in table if r["method"] == "POLY4" and r["_trans"] is not None):
        for other in table:
            if not other["method"].startswith("PoseLib") or other["_trans"] is None:
                continue
            if (other["n"], other["outliers"]) != (ours["n"], ours["outliers"]):
                continue
            a, b = np.array(ours["_trans"]), np.array(other["_trans"])
            boot = [np.median(a[i]) / np.median(b[i]) for i in (rng.integers(0, len(a), len(a)) for _ in range(draws))]
            print("N=%-6d out=%.0f%%: translation median POLY4 / %s %.3f (95%% bootstrap %.3f-%.3f), POLY4 lower in "
                  "%.0f%% of %d scenes, mean squares %.3f" % (
                      ours["n"], ours["outliers"] * 100, other["method"], np.median(a) / np.median(b),
                      np.percentile(boot, 2.5), np.percentile(boot, 97.5), 100 * np.mean(a < b), len(a),
                      np.mean(a ** 2) / np.mean(b ** 2)))


def ratios(table):
    """POLY4's speed-up over the fastest OpenCV method and over PoseLib's best, per N and outlier rate,
    among the methods that succeed as often as POLY4 does."""
    for n in sorted({r["n"] for r in table}):
        for o in sorted({r["outliers"] for r in table}):
            rows = [r for r in table if r["n"] == n and r["outliers"] == o]
            ours = next((r for r in rows if r["method"] == "POLY4"), None)
            if ours is None:
                continue
            cv = [r for r in rows if not r["method"].startswith(("POLY4", "PoseLib")) and r["success"] >= ours["success"]]
            pl = [r for r in rows if r["method"].startswith("PoseLib")]
            parts = []
            if cv:
                best = min(cv, key=lambda r: r["ms"])
                parts.append("%.1fx the fastest OpenCV (%s)" % (best["ms"] / ours["ms"], best["method"]))
            if pl:
                best = min(pl, key=lambda r: r["ms"])
                parts.append("%.1fx PoseLib (%s)" % (best["ms"] / ours["ms"], best["method"]))
            print("N=%-6d out=%.0f%%: %s" % (n, o * 100, ", ".join(parts)))


def plot(table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ns = sorted({r["n"] for r in table})
    fig, axes = plt.subplots(1, len(ns), figsize=(5 * len(ns), 4), squeeze=False)
    for ax, n in zip(axes[0], ns):
        for name in dict.fromkeys(r["method"] for r in table):
            rows = sorted((r for r in table if r["n"] == n and r["method"] == name), key=lambda r: r["outliers"])
            ax.plot([r["outliers"] * 100 for r in rows], [r["ms"] for r in rows], marker="o", label=name)
        ax.set_yscale("log")
        ax.set_title("N = %d" % n)
        ax.set_xlabel("outliers, %")
        ax.set_ylabel("median ms per call")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", type=int, default=20)
    ap.add_argument("--n", type=int, nargs="+", default=[100, 1000, 10000])
    ap.add_argument("--outliers", type=float, nargs="+", default=[0.3, 0.5, 0.7])
    ap.add_argument("--methods", nargs="+", help="only the methods whose name starts with one of these")
    ap.add_argument("--rng-seed", type=int, help="the scenes' random seed for every row (default: one per N and rate)")
    ap.add_argument("--json")
    ap.add_argument("--png")
    ap.add_argument("--paired", action="store_true",
                    help="also compare POLY4's translation errors with PoseLib's scene by scene")
    args = ap.parse_args()
    table = run(args)
    ratios(table)
    if args.paired:
        paired(table)
    for row in table:
        row.pop("_trans")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(table, f, indent=1)
    if args.png:
        plot(table, args.png)


if __name__ == "__main__":
    main()
