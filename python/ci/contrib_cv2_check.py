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


FLAGS = {"POLY4": poly4.SOLVEPNP_POLY4, "GAO_TANG": poly4.SOLVEPNP_GAO_TANG, "P3P_E3Q3": poly4.SOLVEPNP_P3P_E3Q3}
RANSAC_FIELDS = ("iterations", "seedsDrawn", "seedsRejected", "seedsUnited", "poses", "posesScored", "inliers")


class Comparison:
    """every call made in both packages; `solved` counts the calls where both returned a pose, so that a
    check that compares nothing fails"""

    def __init__(self):
        self.contrib = cv2.poly4
        self.failures = []
        self.calls = 0
        self.solved = {}

    def same(self, what, ours, theirs):
        if isinstance(ours, (tuple, list)):
            ok = len(ours) == len(theirs) and all(close(o, t) for o, t in zip(ours, theirs))
        else:
            ok = close(ours, theirs)
        if not ok:
            self.failures.append("%s:\n  cv2.poly4 %r\n  poly4     %r" % (what, theirs, ours))
        return ok

    def count(self, function, solved=True):
        self.calls += 1
        self.solved[function] = self.solved.get(function, 0) + bool(solved)

    def constants(self):
        for name, flag in FLAGS.items():
            self.same("constant SOLVEPNP_" + name, getattr(self.contrib, "SOLVEPNP_" + name), flag)

    def solve_pnp(self, scene, name, flag):
        what = "solvePnP %s, %s" % (name, scene[0])
        ours = poly4.solvePnP(*scene[1:], flags=flag)
        theirs = self.contrib.solvePnP(*scene[1:], flags=flag)
        self.same(what + ": success", float(ours[0]), float(theirs[0]))
        both = bool(ours[0] and theirs[0])
        if both:
            self.same(what + ": rvec, tvec", ours[1:], theirs[1:])
        self.count("solvePnP " + name, both)

    def solve_pnp_generic(self, scene, name, flag):
        what = "solvePnPGeneric %s, %s" % (name, scene[0])
        ours = poly4.solvePnPGeneric(*scene[1:], flags=flag)
        theirs = self.contrib.solvePnPGeneric(*scene[1:], flags=flag)
        if self.same(what + ": count", ours[0], theirs[0]):
            for k in range(ours[0]):
                self.same(what + ": pose %d" % k, (ours[1][k], ours[2][k]), (theirs[1][k], theirs[2][k]))
            self.same(what + ": errors", ours[3], theirs[3])
        self.count("solvePnPGeneric " + name, ours[0] > 0 and ours[0] == theirs[0])

    def ransac(self, scene):
        what = "solvePnPRansac POLY4, " + scene[0]
        ours = poly4.solvePnPRansac(*scene[1:], flags=poly4.SOLVEPNP_POLY4)
        theirs = self.contrib.solvePnPRansac(*scene[1:], flags=poly4.SOLVEPNP_POLY4)
        self.same(what + ": success", float(ours[0]), float(theirs[0]))
        both = bool(ours[0] and theirs[0])
        if both:
            self.same(what + ": rvec, tvec, inliers", ours[1:], theirs[1:])
        self.count("solvePnPRansac", both)

    def ransac_stats(self, scene):
        """the RansacParams overload and its statistics (solvePnPRansacStats in both packages)"""
        what = "solvePnPRansacStats, " + scene[0]
        ours = poly4.solvePnPRansacStats(*scene[1:], poly4.RansacParams(threshold=3.0, seedsPerFamily=4))
        params = self.contrib.RansacParams()
        params.threshold, params.seedsPerFamily = 3.0, 4
        theirs = self.contrib.solvePnPRansacStats(*scene[1:], None, None, params)
        self.same(what + ": success", float(ours[0]), float(theirs[0]))
        both = bool(ours[0] and theirs[0])
        if both:
            self.same(what + ": rvec, tvec, inliers", ours[1:4], theirs[1:4])
            self.same(what + ": statistics", [getattr(ours[4], f) for f in RANSAC_FIELDS],
                      [getattr(theirs[4], f) for f in RANSAC_FIELDS])
        self.count("solvePnPRansacStats", both)

    def p3p(self, scene):
        name, obj, img, K, dist = scene
        ours = poly4.solveP3P(obj[:3], img[:3], K, dist, flags=poly4.SOLVEPNP_P3P_E3Q3)
        theirs = self.contrib.solveP3P(obj[:3], img[:3], K, dist, flags=poly4.SOLVEPNP_P3P_E3Q3)
        if self.same("solveP3P, %s: count" % name, ours[0], theirs[0]):
            self.same("solveP3P, %s: poses" % name, list(ours[1]) + list(ours[2]), list(theirs[1]) + list(theirs[2]))
        self.count("solveP3P", ours[0] > 0 and ours[0] == theirs[0])

    def e3q3(self):
        coefficients = np.random.default_rng(7).normal(size=(3, 10))
        ours = poly4.solve3Q3(coefficients)
        count, theirs = self.contrib.solve3Q3(coefficients)
        if self.same("solve3Q3: count", len(ours), count):
            self.same("solve3Q3: solutions", ours, np.asarray(theirs).reshape(-1, 3))
        self.same("e3q3Case", poly4.e3q3Case(coefficients), self.contrib.e3q3Case(coefficients))
        self.count("solve3Q3", len(ours) > 0)

    def focal(self, scene):
        """solveP4Pf on the first four points, solvePnPf and solvePnPfRansac on all of them (the principal
        point of K)"""
        name, obj, img, K, _ = scene
        pp = (K[0, 2], K[1, 2])
        ours = poly4.solveP4Pf(obj[:4], img[:4], pp)
        theirs = self.contrib.solveP4Pf(obj[:4], img[:4], principalPoint=pp)
        if self.same("solveP4Pf, %s: count" % name, ours[0], theirs[0]) and ours[0] > 0:  # (4.6: None when empty)
            self.same("solveP4Pf, %s: solutions" % name, list(ours[1]) + list(ours[2]) + [ours[3].ravel()],
                      list(theirs[1]) + list(theirs[2]) + [np.ravel(theirs[3])])
        self.count("solveP4Pf", ours[0] > 0 and ours[0] == theirs[0])
        ours = poly4.solvePnPf(obj, img, pp)
        theirs = self.contrib.solvePnPf(obj, img, pp)
        if self.same("solvePnPf, %s: retval" % name, ours[0], theirs[0]):
            self.same("solvePnPf, %s: pose" % name, [ours[1], ours[2], ours[3]], [theirs[1], theirs[2], theirs[3]])
        self.count("solvePnPf", ours[0] and theirs[0])
        params = poly4.RansacParams(threshold=3.0, maxIterations=300)
        ours = poly4.solvePnPfRansac(obj, img, pp, params)
        theirs = self.contrib.solvePnPfRansac(obj, img, pp, params=self.contrib_params(params))
        if self.same("solvePnPfRansac, %s: retval" % name, ours[0], theirs[0]) and ours[0]:
            self.same("solvePnPfRansac, %s: pose" % name, [ours[1], ours[2], ours[3], ours[4]],
                      [theirs[1], theirs[2], theirs[3], np.asarray(theirs[4]).reshape(-1, 1)])
        self.count("solvePnPfRansac", ours[0] and theirs[0])

    def contrib_params(self, params):
        p = self.contrib.RansacParams()
        for field in ("threshold", "confidence", "maxIterations", "randomSeed", "localOptimization", "finalLoss",
                      "finalLossScale"):
            setattr(p, field, getattr(params, field))
        return p

    def hand_eye(self):
        """two and five motions of a random X"""
        rng = np.random.default_rng(8)
        RX, _ = cv2.Rodrigues(rng.uniform(-2, 2, 3))
        tX = rng.uniform(-0.2, 0.2, 3)
        RA, tA, tB = [], [], []
        for _ in range(5):
            RB, _ = cv2.Rodrigues(rng.uniform(-1, 1, 3))
            b = rng.uniform(-0.5, 0.5, 3)
            A = RX @ RB @ RX.T
            RA.append(A)
            tA.append((RX @ b + tX - A @ tX).reshape(3, 1))
            tB.append(b.reshape(3, 1))
        for m in (2, 5):
            ours = poly4.calibrateHandEyeKnownTranslation(RA[:m], tA[:m], tB[:m])
            theirs = self.contrib.calibrateHandEyeKnownTranslation(RA[:m], tA[:m], tB[:m])
            what = "calibrateHandEyeKnownTranslation, %d motions" % m
            if self.same(what + ": count", ours[0], theirs[0]):
                self.same(what + ": solutions", list(ours[1]) + list(ours[2]),
                          [np.asarray(r).reshape(3, 3) for r in theirs[1]] + [np.asarray(t).reshape(3, 1) for t in theirs[2]])
            self.count("calibrateHandEyeKnownTranslation", ours[0] > 0 and ours[0] == theirs[0])

    def square_tag(self):
        """estimateSquareTagPose on a tag of the bundled renders, with and without the image (the C++
        SquareTagPose struct through the generator against the package's)"""
        import os
        data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "samples", "data", "apriltag")
        gray = cv2.imread(os.path.join(data, "scene_000.png"), cv2.IMREAD_GRAYSCALE)
        K = np.array([[600.0, 0, 322.5], [0, 600, 236.5], [0, 0, 1]])
        dist = np.array([-0.12, 0.035, 0.0, 0.0, 0.0])
        corners = np.array([[318.35037231, 138.47409058], [320.65814209, 185.99919128],
                            [361.40805054, 191.81616211], [358.44442749, 146.38111877]])  # tag 59, AprilTag's corners
        for image in (None, gray):
            ok, ours = poly4.estimateSquareTagPose(corners, 0.16, K, dist, image)
            args = (corners, 0.16, K, dist) + (() if image is None else (image,))
            theirs_ok, theirs = self.contrib.estimateSquareTagPose(*args)
            what = "estimateSquareTagPose, %s" % ("corners" if image is None else "image")
            if self.same(what + ": retval", ok, theirs_ok):
                self.same(what + ": pose", [ours.rvec.ravel(), ours.tvec.ravel(), ours.rms],
                          [np.ravel(theirs.rvec), np.ravel(theirs.tvec), theirs.rms])
                self.same(what + ": refinedOnBorder", ours.refinedOnBorder, theirs.refinedOnBorder)
            self.count("estimateSquareTagPose", ok and theirs_ok and (image is None or ours.refinedOnBorder))

    def report(self):
        for function, n in self.solved.items():
            if n == 0:
                self.failures.append("%s: no call returned a pose in both packages" % function)
        print("poses compared: " + ", ".join("%s %d" % item for item in self.solved.items()))
        for f in self.failures:
            print("DIFFERENT " + f)
        print("%d calls compared, %d differences (tolerance %g)" % (self.calls, len(self.failures), TOLERANCE))
        return 1 if self.failures else 0


def main():
    print("cv2 %s from %s" % (cv2.__version__, cv2.__file__))
    print("poly4 from %s" % poly4.__file__)
    c = Comparison()
    c.constants()
    for scene in scenes():
        for name, flag in FLAGS.items():
            if flag != poly4.SOLVEPNP_P3P_E3Q3 or len(scene[1]) == 4:
                c.solve_pnp(scene, name, flag)
                c.solve_pnp_generic(scene, name, flag)
        if len(scene[1]) >= 6:
            c.ransac(scene)
            c.ransac_stats(scene)
        if len(scene[1]) == 4:
            c.p3p(scene)
        if not scene[4].any():
            c.focal(scene)
    c.e3q3()
    c.hand_eye()
    c.square_tag()
    return c.report()


if __name__ == "__main__":
    sys.exit(main())
