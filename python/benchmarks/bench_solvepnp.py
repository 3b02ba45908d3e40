#!/usr/bin/env python3
"""Per-call time of poly4.solvePnP(SOLVEPNP_POLY4) beside cv2.solvePnP with AP3P, SQPNP, EPNP and
IPPE_SQUARE on the same data (the four corners of a square marker, 0.5 px noise), the cost the
Python binding adds to the C++ call, and solveP4PBatch and p4pBatchPoses per 4-tuple.

usage: /usr/bin/python3 python/benchmarks/bench_solvepnp.py [--repeats N]
(with PYTHONPATH=build/python to use the build tree instead of the installed package)
"""
import argparse
import time

import cv2
import numpy as np

import poly4


def best_of(f, repeats, rounds=25):
    """The least, over `rounds`, of the mean time of `repeats` calls, in microseconds (the minimum, as
    timeit advises: on a shared machine the slower rounds measure the neighbours, not the code)."""
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        for _ in range(repeats):
            f()
        times.append((time.perf_counter() - t0) / repeats * 1e6)
    return min(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=500)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    s = 0.5
    obj = np.array([[-s, s, 0], [s, s, 0], [s, -s, 0], [-s, -s, 0]])
    K = np.array([[800.0, 0, 320], [0, 800, 240], [0, 0, 1]])
    img, _ = cv2.projectPoints(obj, np.array([0.3, -0.2, 0.1]), np.array([0.1, -0.1, 3.0]), K, None)
    img = img.reshape(-1, 2) + np.random.default_rng(5).normal(0, 0.5, (4, 2))

    rows = []
    poly = best_of(lambda: poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4), args.repeats)
    rows.append(("poly4.solvePnP(SOLVEPNP_POLY4)", poly))
    for name in ("AP3P", "SQPNP", "EPNP", "IPPE_SQUARE"):
        flag = getattr(cv2, "SOLVEPNP_" + name)
        rows.append(("cv2.solvePnP(SOLVEPNP_%s)" % name, best_of(lambda: cv2.solvePnP(obj, img, K, None, flags=flag), args.repeats)))
    wrapped = best_of(lambda: poly4.solvePnP(obj, img, K, None, flags=cv2.SOLVEPNP_AP3P), args.repeats)
    rows.append(("poly4.solvePnP(SOLVEPNP_AP3P) (forwarded to cv2)", wrapped))
    cpp = min(poly4._poly4._cppSolvePnPSeconds(obj, img, K, None, poly4.SOLVEPNP_POLY4, args.repeats) * 1e6
              for _ in range(25))
    rows.append(("C++ cv::poly4::solvePnP(POLY4), same data", cpp))

    print("| call (tag corners, 0.5 px) | us per call | time / poly4.solvePnP(POLY4) |")
    print("|---|---|---|")
    for name, t in rows:
        print("| %s | %.2f | %.2f |" % (name, t, t / poly))
    print("\nPython binding cost on POLY4: %.2f us per call (Python call - C++ call)" % (poly - cpp))
    print("AP3P / POLY4: %.2fx" % (rows[1][1] / poly))

    rng = np.random.default_rng(1)
    for n in (1, 16, 1024, 65536):
        P = rng.uniform(-1, 1, (n, 4, 3))
        X = P + np.array([0, 0, 6.0])
        L = X / X[:, :, 2:]
        t = best_of(lambda: poly4.solveP4PBatch(P, L), max(1, 20000 // n), rounds=5)
        print("solveP4PBatch N = %6d: %8.1f ns per 4-tuple (path %s)" % (n, t * 1e3 / n,
              poly4.p4pBatchPathName(poly4.getP4PBatchPath())))
        Xs = poly4.solveP4PBatch(P, L)[1]
        t = best_of(lambda: poly4.p4pBatchPoses(P, Xs), max(1, 20000 // n), rounds=5)
        print("p4pBatchPoses N = %6d: %8.1f ns per pose" % (n, t * 1e3 / n))


if __name__ == "__main__":
    main()
