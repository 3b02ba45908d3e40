#!/usr/bin/env python3
"""P4Pf from Python: poly4.solveP4Pf (E3Q3) beside PoseLib's p4pf on the same scenes (four points in
[-1, 1]^3 at a random pose 4-8 units away, a focal length of 200-3000 px, image points about the
principal point): the time per call, how often the true pose and focal length are among the solutions
without noise, and the median relative focal error of the best solution with noise (a scene without
a solution counts as an error of 1).

usage: python python/benchmarks/bench_p4pf.py [--scenes N]
(with PYTHONPATH=build/python to use the build tree; PoseLib's row needs `pip install poselib`, and is
left out with a message without it)
"""
import argparse
import time

import cv2
import numpy as np

import poly4

try:
    import poselib
except ImportError:
    poselib = None


def scenes(n, noise, seed=11):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        rvec = rng.uniform(-3, 3, 3)
        tvec = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(4, 8)])
        f = rng.uniform(200, 3000)
        obj = rng.uniform(-1, 1, (4, 3))
        K = np.array([[f, 0, 0], [0, f, 0], [0, 0, 1.0]])
        img, _ = cv2.projectPoints(obj, rvec, tvec, K, None)
        img = img.reshape(-1, 2) + rng.normal(0, noise, (4, 2)) if noise > 0 else img.reshape(-1, 2)
        out.append((obj, img, cv2.Rodrigues(rvec)[0], tvec, f))
    return out


def poly4Solutions(obj, img):
    n, rvecs, tvecs, focals = poly4.solveP4Pf(obj, img)
    return [(cv2.Rodrigues(np.asarray(r, float))[0], np.ravel(t), float(f)) for r, t, f in zip(rvecs, tvecs, np.ravel(focals))]


def poselibSolutions(obj, img):
    poses, focals = poselib.p4pf(np.ascontiguousarray(img, float), np.ascontiguousarray(obj, float), True)
    return [(p.R, np.asarray(p.t), float(f)) for p, f in zip(poses, focals)]


def bestError(solutions, R, t, f):
    best = float("inf")
    for Rs, ts, fs in solutions:
        best = min(best, max(np.abs(Rs - R).max(), np.linalg.norm(ts - t) / np.linalg.norm(t), abs(fs - f) / f))
    return best


def bestFocalError(solutions, R, t, f):
    if not solutions:
        return 1.0
    Rs, ts, fs = min(solutions, key=lambda s: max(np.abs(s[0] - R).max(), abs(s[2] - f) / f))
    return min(1.0, abs(fs - f) / f)


def timed(solve, data):
    best = float("inf")
    for _ in range(5):
        t0 = time.perf_counter()
        for obj, img, _, _, _ in data:
            solve(obj, img)
        best = min(best, (time.perf_counter() - t0) / len(data) * 1e6)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=2000)
    args = ap.parse_args()
    methods = [("poly4 solveP4Pf (E3Q3)", poly4Solutions)]
    if poselib is not None:
        methods.append(("PoseLib p4pf %s" % getattr(poselib, "__version__", ""), poselibSolutions))
    else:
        print("(PoseLib's row left out: pip install poselib)")
    exact = scenes(args.scenes, 0.0)
    noisy = {s: scenes(args.scenes, s, seed=12) for s in (0.5, 1.0, 2.0)}
    print("OpenCV %s, NumPy %s, %d scenes per row\n" % (cv2.__version__, np.__version__, args.scenes))
    print("| method | us per call (best of 5 rounds) | noise-free: true pose and focal (1e-6) "
          "| median relative focal error at 0.5 / 1 / 2 px |\n|---|---|---|---|")
    for name, solve in methods:
        rate = np.mean([bestError(solve(o, i), R, t, f) <= 1e-6 for o, i, R, t, f in exact])
        medians = [np.median([bestFocalError(solve(o, i), R, t, f) for o, i, R, t, f in noisy[s]]) for s in (0.5, 1.0, 2.0)]
        print("| %s | %.2f | %.2f%% | %s |" % (name, timed(solve, exact), 100 * rate,
                                              " / ".join("%.3f" % m for m in medians)))


if __name__ == "__main__":
    main()
