#!/usr/bin/env python3
"""P3P from Python: poly4.solveP3P(SOLVEPNP_P3P_E3Q3) beside cv2.solveP3P's P3P and AP3P on the same
noise-free scenes (three points in [-1, 1]^3 at a random pose 4-8 units away, an 800 px camera): the
time per call and how often the true pose is among the solutions. Under OpenCV 5.x, cv2's SOLVEPNP_P3P
is Ding et al. 2023 (PoseLib's p3p); under 4.x, Gao et al. 2003.

usage: python python/benchmarks/bench_p3p.py [--scenes N]
(with PYTHONPATH=build/python to use the build tree; run it in the pip venv for OpenCV 5.1)
"""
import argparse
import time

import cv2
import numpy as np

import poly4

K = np.array([[800.0, 0, 320], [0, 800, 240], [0, 0, 1]])


def scenes(n, seed=7):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        rvec = rng.uniform(-3, 3, 3)
        tvec = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(4, 8)])
        obj = rng.uniform(-1, 1, (3, 3))
        img, _ = cv2.projectPoints(obj, rvec, tvec, K, None)
        out.append((obj, img.reshape(-1, 2), cv2.Rodrigues(rvec)[0], tvec))
    return out


def found(rvecs, tvecs, R, t):
    for r, tt in zip(rvecs, tvecs):
        Ri = cv2.Rodrigues(np.asarray(r, float))[0]
        if max(np.abs(Ri - R).max(), np.linalg.norm(np.ravel(tt) - t) / np.linalg.norm(t)) <= 1e-6:
            return True
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=2000)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    data = scenes(args.scenes)
    methods = [("poly4 E3Q3", lambda o, i: poly4.solveP3P(o, i, K, None, poly4.SOLVEPNP_P3P_E3Q3)),
               ("cv2 P3P", lambda o, i: cv2.solveP3P(o, i, K, None, cv2.SOLVEPNP_P3P)),
               ("cv2 AP3P", lambda o, i: cv2.solveP3P(o, i, K, None, cv2.SOLVEPNP_AP3P))]
    print("OpenCV %s, NumPy %s, %d scenes\n" % (cv2.__version__, np.__version__, args.scenes))
    print("| method | us per call (best of 5 rounds) | true pose found |\n|---|---|---|")
    for name, f in methods:
        rate = sum(found(*f(o, i)[1:3], R, t) for o, i, R, t in data) / len(data)
        best = float("inf")
        for _ in range(5):
            t0 = time.perf_counter()
            for o, i, _, _ in data:
                f(o, i)
            best = min(best, (time.perf_counter() - t0) / len(data) * 1e6)
        print("| %s | %.2f | %.2f%% |" % (name, best, 100 * rate))


if __name__ == "__main__":
    main()
