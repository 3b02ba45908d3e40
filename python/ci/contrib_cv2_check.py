"""cv2.poly4 (OpenCV's binding generator, the in-tree contrib build) against the standalone poly4
package (pybind11): the same poses, to 1e-12, on the same scenes.

Run by scripts/contrib_build.sh with PYTHONPATH on the cv2 it built and the standalone package
installed. Exits 1 on the first difference, naming the function, flag and scene.
"""
import sys

import numpy as np

import cv2
import poly4

TOLERANCE = 1e-12


def scenes():
    """(name, objectPoints, imagePoints, cameraMatrix, distCoeffs): non-planar and planar, 4 to 50
    points, 0.5 px of noise, with and without distortion"""
    rng = np.random.default_rng(20261223)
    K = np.array([[800.0, 0, 320], [0, 780, 240], [0, 0, 1]])
    for n in (4, 6, 10, 50):
        for planar in (False, True):
            for distorted in (False, True):
                obj = rng.uniform(-1, 1, (n, 3))
                if planar:
                    obj[:, 2] = 0
                rvec = rng.uniform(-0.5, 0.5, 3)
                tvec = np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(4, 8)])
                dist = np.array([-0.2, 0.05, 0.001, -0.001, 0.0]) if distorted else np.zeros(5)
                img, _ = cv2.projectPoints(obj, rvec, tvec, K, dist)
                img = img.reshape(-1, 2) + rng.normal(0, 0.5, (n, 2))
                name = "n=%d %s%s" % (n, "planar" if planar else "non-planar", " distorted" if distorted else "")
                yield name, obj, img, K, dist


def close(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= TOLERANCE * np.maximum(1.0, np.abs(b))))


def compare(what, ours, theirs, failures):
    if isinstance(ours, (tuple, list)):
        same = len(ours) == len(theirs) and all(close(o, t) for o, t in zip(ours, theirs))
    else:
        same = close(ours, theirs)
    if not same:
        failures.append("%s:\n  cv2.poly4 %r\n  poly4     %r" % (what, theirs, ours))
    return same


def main():
    contrib = cv2.poly4
    print("cv2 %s from %s" % (cv2.__version__, cv2.__file__))
    print("poly4 from %s" % poly4.__file__)
    failures = []
    checked = 0
    solved = {}  # calls per function where both returned a pose: a check that compares nothing fails
    flags = {"POLY4": poly4.SOLVEPNP_POLY4, "GAO_TANG": poly4.SOLVEPNP_GAO_TANG, "P3P_E3Q3": poly4.SOLVEPNP_P3P_E3Q3}
    for flag_name, flag in flags.items():
        compare("constant SOLVEPNP_%s" % flag_name, getattr(contrib, "SOLVEPNP_" + flag_name), flag, failures)
    for name, obj, img, K, dist in scenes():
        for flag_name, flag in flags.items():
            if flag == poly4.SOLVEPNP_P3P_E3Q3 and len(obj) != 4:
                continue
            ours = poly4.solvePnP(obj, img, K, dist, flags=flag)
            theirs = contrib.solvePnP(obj, img, K, dist, flags=flag)
            compare("solvePnP %s, %s: success" % (flag_name, name), float(ours[0]), float(theirs[0]), failures)
            if ours[0] and theirs[0]:
                compare("solvePnP %s, %s: rvec, tvec" % (flag_name, name), ours[1:], theirs[1:], failures)
                solved["solvePnP " + flag_name] = solved.get("solvePnP " + flag_name, 0) + 1
            ours = poly4.solvePnPGeneric(obj, img, K, dist, flags=flag)
            theirs = contrib.solvePnPGeneric(obj, img, K, dist, flags=flag)
            compare("solvePnPGeneric %s, %s: count" % (flag_name, name), ours[0], theirs[0], failures)
            if ours[0] == theirs[0]:
                solved["solvePnPGeneric " + flag_name] = solved.get("solvePnPGeneric " + flag_name, 0) + (ours[0] > 0)
                for k in range(ours[0]):
                    compare("solvePnPGeneric %s, %s: pose %d" % (flag_name, name, k),
                            (ours[1][k], ours[2][k]), (theirs[1][k], theirs[2][k]), failures)
                compare("solvePnPGeneric %s, %s: errors" % (flag_name, name), ours[3], theirs[3], failures)
            checked += 2
        if len(obj) >= 6:
            ours = poly4.solvePnPRansac(obj, img, K, dist, flags=poly4.SOLVEPNP_POLY4)
            theirs = contrib.solvePnPRansac(obj, img, K, dist, flags=poly4.SOLVEPNP_POLY4)
            compare("solvePnPRansac POLY4, %s: success" % name, float(ours[0]), float(theirs[0]), failures)
            if ours[0] and theirs[0]:
                compare("solvePnPRansac POLY4, %s: rvec, tvec, inliers" % name, ours[1:], theirs[1:], failures)
                solved["solvePnPRansac"] = solved.get("solvePnPRansac", 0) + 1
            # the RansacParams overload and the statistics (solvePnPRansacStats in both packages)
            params = poly4.RansacParams(threshold=3.0, seedsPerFamily=4)
            contrib_params = contrib.RansacParams()
            contrib_params.threshold, contrib_params.seedsPerFamily = 3.0, 4
            ours = poly4.solvePnPRansacStats(obj, img, K, dist, params)
            theirs = contrib.solvePnPRansacStats(obj, img, K, dist, None, None, contrib_params)
            compare("solvePnPRansacStats, %s: success" % name, float(ours[0]), float(theirs[0]), failures)
            if ours[0] and theirs[0]:
                compare("solvePnPRansacStats, %s: rvec, tvec, inliers" % name, ours[1:4], theirs[1:4], failures)
                fields = ("iterations", "seedsDrawn", "seedsRejected", "seedsUnited", "poses", "posesScored", "inliers")
                compare("solvePnPRansacStats, %s: statistics" % name, [getattr(ours[4], f) for f in fields],
                        [getattr(theirs[4], f) for f in fields], failures)
                solved["solvePnPRansacStats"] = solved.get("solvePnPRansacStats", 0) + 1
            checked += 2
        if len(obj) == 4:
            ours = poly4.solveP3P(obj[:3], img[:3], K, dist, flags=poly4.SOLVEPNP_P3P_E3Q3)
            theirs = contrib.solveP3P(obj[:3], img[:3], K, dist, flags=poly4.SOLVEPNP_P3P_E3Q3)
            compare("solveP3P, %s: count" % name, ours[0], theirs[0], failures)
            if ours[0] == theirs[0]:
                compare("solveP3P, %s: poses" % name, list(ours[1]) + list(ours[2]), list(theirs[1]) + list(theirs[2]),
                        failures)
            checked += 1
    coefficients = np.random.default_rng(7).normal(size=(3, 10))
    ours = poly4.solve3Q3(coefficients)
    count, theirs = contrib.solve3Q3(coefficients)
    compare("solve3Q3: count", len(ours), count, failures)
    if len(ours) == count:
        compare("solve3Q3: solutions", ours, np.asarray(theirs).reshape(-1, 3), failures)
    compare("e3q3Case", poly4.e3q3Case(coefficients), contrib.e3q3Case(coefficients), failures)
    checked += 2
    wanted = ["solvePnP " + f for f in flags] + ["solvePnPGeneric " + f for f in flags] + [
        "solvePnPRansac", "solvePnPRansacStats"]
    for w in wanted:
        if not solved.get(w):
            failures.append("%s: no call returned a pose in both packages" % w)
    print("poses compared: " + ", ".join("%s %d" % (w, solved.get(w, 0)) for w in wanted))
    for f in failures:
        print("DIFFERENT " + f)
    print("%d calls compared, %d differences (tolerance %g)" % (checked, len(failures), TOLERANCE))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
