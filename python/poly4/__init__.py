"""poly4: the Lehavi-Osserman perspective-4-point solver as a drop-in for cv2.solvePnP.

Change ``flags=cv2.SOLVEPNP_AP3P`` to ``flags=poly4.SOLVEPNP_POLY4`` and call ``poly4.solvePnP``
(or ``poly4.patch_cv2()`` once, then keep calling ``cv2.solvePnP``). Every other flag goes to cv2's own
function unchanged, so results, dtypes and errors are cv2's.
"""
import threading

try:
    import cv2
except ImportError as e:  # poly4 declares no cv2 of its own: a second OpenCV distribution would replace the first
    raise ImportError("poly4 needs OpenCV's Python package cv2: pip install opencv-python-headless "
                      "(or install opencv-poly4 with its [headless] extra)") from e
import numpy as np

from . import _poly4

# the project's version, declared once: project(... VERSION) in the top CMakeLists.txt
__version__ = _poly4.__version__

# the constants are declared once, in the extension (kConstants in python/src/poly4_module.cpp)
globals().update(_poly4.CONSTANTS)

# the flags solved here; every other flag goes to cv2
_MODULE_FLAGS = (_poly4.SOLVEPNP_POLY4, _poly4.SOLVEPNP_GAO_TANG, _poly4.SOLVEPNP_P3P_E3Q3)

__all__ = sorted(_poly4.CONSTANTS) + [
    "solvePnP", "solvePnPGeneric", "solvePnPRansac", "solvePnPRansacStats", "RansacParams", "RansacStats",
    "solvePnPRefineCeres", "refineSquareTagPose", "estimateSquareTagPose", "estimateTagPose", "SquareTagPose",
    "solveP4PBatch",
    "p4pBatchPoses", "setP4PBatchPath", "getP4PBatchPath", "getRequestedP4PBatchPath",
    "isP4PBatchPathSupported", "p4pBatchPathName",
    "solveP3P", "solve3Q3", "e3q3Case", "solve3Q3Batch", "solveP3PBatch", "patch_cv2", "unpatch_cv2",
    "solveP4Pf", "solvePnPf", "solvePnPfRansac", "solveP4PfBatch", "calibrateHandEyeKnownTranslation",
]

setP4PBatchPath = _poly4.setP4PBatchPath
getP4PBatchPath = _poly4.getP4PBatchPath
getRequestedP4PBatchPath = _poly4.getRequestedP4PBatchPath
isP4PBatchPathSupported = _poly4.isP4PBatchPathSupported
p4pBatchPathName = _poly4.p4pBatchPathName

# cv2's functions as they were when poly4 was imported: what every other flag goes to, and what
# unpatch_cv2 puts back
_CV2 = {name: getattr(cv2, name) for name in ("solvePnP", "solvePnPGeneric", "solvePnPRansac", "solveP3P")}


def _error(func, what):
    e = cv2.error("OpenCV(poly4) error: (-5:Bad argument) %s: %s" % (func, what))
    e.code, e.err, e.func, e.msg = cv2.Error.StsBadArg, what, func, str(e)
    return e


def _number(value, kind, func, name):
    """value as int or float, or cv2.error naming the argument (cv2 raises its own error type, never
    ValueError, for an argument it cannot convert)."""
    if isinstance(value, (str, bytes)) or (isinstance(value, np.ndarray) and value.size != 1):
        raise _error(func, "%s must be a number (got %r)" % (name, value))
    try:
        return kind(value)
    except (TypeError, ValueError):
        raise _error(func, "%s must be a number (got %r)" % (name, value)) from None


def _flag(value, func, name):
    """a boolean argument: a Python or numpy scalar, not an array of several values"""
    if isinstance(value, np.ndarray) and value.size != 1:
        raise _error(func, "%s must be a boolean, not an array of %d values" % (name, value.size))
    return bool(value)


def _into(out, value, func, name):
    """cv2's convention for an output argument: a preallocated float array keeps its dtype and is
    written in place, anything else gets a new (3, 1) float64 array."""
    if out is None:
        return value
    if isinstance(out, np.ndarray) and out.dtype in (np.float32, np.float64) and out.size == 3:
        if not out.flags.writeable:
            raise _error(func, "%s is a read-only array: it cannot take the result" % name)
        out[...] = value.reshape(out.shape).astype(out.dtype)
        return out
    if isinstance(out, np.ndarray) and out.size == 0:
        return value
    raise _error(func, "%s must be None, empty, or a float32/float64 array of 3 elements" % name)


def solvePnP(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec=None, tvec=None,
             useExtrinsicGuess=False, flags=cv2.SOLVEPNP_ITERATIVE):
    """solvePnP(objectPoints, imagePoints, cameraMatrix, distCoeffs[, rvec[, tvec[, useExtrinsicGuess[, flags]]]]) -> retval, rvec, tvec
.   @brief Finds an object pose from 3D-2D point correspondences; cv2.solvePnP plus SOLVEPNP_POLY4.
.
.   With flags=poly4.SOLVEPNP_POLY4 the pose comes from the Lehavi-Osserman formula on 4-point seeds
.   (each correspondence in turn as the optical axis), Horn's method and Ceres Levenberg-Marquardt on
.   the reprojection error with OpenCV's distortion model. Any other flag calls cv2.solvePnP.
.
.   @param objectPoints Nx3 (or Nx1x3, 1xNx3) float32/float64 object points, N >= 4.
.   @param imagePoints Nx2 (or Nx1x2, 1xNx2) float32/float64 image points.
.   @param cameraMatrix 3x3 camera matrix.
.   @param distCoeffs None, empty, or 4, 5, 8, 12 or 14 distortion coefficients.
.   @param rvec Output rotation vector (Rodrigues), (3, 1); the initial guess with useExtrinsicGuess.
.   @param tvec Output translation vector, (3, 1).
.   @param useExtrinsicGuess Refine from the given rvec, tvec instead of solving.
.   @param flags poly4.SOLVEPNP_POLY4, poly4.SOLVEPNP_GAO_TANG (Gao and Tang's rational formula in place
.   of Lehavi-Osserman's, the same search and refinement) or any cv2.SOLVEPNP_* method.
.   @return retval False for degenerate data (collinear or coincident points, no pose in front of the camera);
.   then rvec and tvec are returned as given (None when not given), as cv2.solvePnP returns them.
    """
    if flags not in _MODULE_FLAGS:
        return _CV2["solvePnP"](objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec,
                                useExtrinsicGuess, flags)
    if rvec is None and tvec is None:  # (the common call: the C++ tuple as it is)
        return _poly4.solvePnP(objectPoints, imagePoints, cameraMatrix, distCoeffs, None, None,
                               _flag(useExtrinsicGuess, "poly4.solvePnP", "useExtrinsicGuess"), int(flags))
    ok, r, t = _poly4.solvePnP(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec,
                               _flag(useExtrinsicGuess, "poly4.solvePnP", "useExtrinsicGuess"), int(flags))
    if not ok:
        return False, rvec, tvec
    return True, _into(rvec, r, "poly4.solvePnP", "rvec"), _into(tvec, t, "poly4.solvePnP", "tvec")


def solvePnPGeneric(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvecs=None, tvecs=None,
                    useExtrinsicGuess=False, flags=cv2.SOLVEPNP_ITERATIVE, rvec=None, tvec=None,
                    reprojectionError=None):
    """solvePnPGeneric(objectPoints, imagePoints, cameraMatrix, distCoeffs[, rvecs[, tvecs[, useExtrinsicGuess[, flags[, rvec[, tvec[, reprojectionError]]]]]]]) -> retval, rvecs, tvecs, reprojectionError
.   @brief Finds all poses close to the best one; cv2.solvePnPGeneric plus SOLVEPNP_POLY4.
.
.   With flags=poly4.SOLVEPNP_POLY4: every distinct local minimum whose RMS reprojection error is at
.   most twice the best one plus 0.1% of the focal length (at most 4; the two poses of a planar
.   target seen head-on included), best first. Any other flag calls cv2.solvePnPGeneric.
.
.   @return retval the number of solutions; rvecs, tvecs tuples of (3, 1) float64 arrays;
.   reprojectionError (K, 1) float64 RMS errors in pixels.
    """
    if flags not in _MODULE_FLAGS:
        return _CV2["solvePnPGeneric"](objectPoints, imagePoints, cameraMatrix, distCoeffs, rvecs, tvecs,
                                       useExtrinsicGuess, flags, rvec, tvec, reprojectionError)
    return _poly4.solvePnPGeneric(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec,
                                  _flag(useExtrinsicGuess, "poly4.solvePnPGeneric", "useExtrinsicGuess"), int(flags))


def solveP3P(objectPoints, imagePoints, cameraMatrix, distCoeffs, flags, rvecs=None, tvecs=None):
    """solveP3P(objectPoints, imagePoints, cameraMatrix, distCoeffs, flags[, rvecs[, tvecs]]) -> retval, rvecs, tvecs
.   @brief Finds every pose of 3 points (or the one of the first three that the fourth fits); cv2.solveP3P
.   plus SOLVEPNP_P3P_E3Q3.
.
.   With flags=poly4.SOLVEPNP_P3P_E3Q3: P3P on E3Q3, the three-quadric solver (the law of cosines in
.   the three depths). Any other flag calls cv2.solveP3P.
.
.   @return retval the number of poses (0..4), in front of the camera, by ascending reprojection error;
.   rvecs, tvecs tuples of (3, 1) float64 arrays.
    """
    if flags not in _MODULE_FLAGS:
        return _CV2["solveP3P"](objectPoints, imagePoints, cameraMatrix, distCoeffs, flags, rvecs, tvecs)
    return _poly4.solveP3P(objectPoints, imagePoints, cameraMatrix, distCoeffs, int(flags))


def solve3Q3(coefficients):
    """solve3Q3(coefficients) -> solutions
.   @brief Every real solution of three quadrics (E3Q3, the complete solver).
.
.   @param coefficients 3 x 10 (30 values): row i is c_i of q_i = c_i . [x^2, y^2, z^2, xy, xz, yz, x, y, z, 1].
.   @return solutions a (K, 3) float64 array, K = 0..8, in ascending x.
    """
    return _poly4.solve3Q3(coefficients)


def solve3Q3Batch(coefficients):
    """solve3Q3Batch(coefficients) -> total, solutions, counts
.   @brief solve3Q3 for N systems at once: coefficients (N, 30); solutions (N, 24) float64, row r holding
.   (x, y, z) of its counts[r] solutions then zeros; counts (N, 1) int32. The general case's elimination
.   runs in SIMD on the batch path (setP4PBatchPath).
    """
    return _poly4.solve3Q3Batch(coefficients)


def solveP3PBatch(objectTriples, rayTriples):
    """solveP3PBatch(objectTriples, rayTriples) -> total, poses, counts
.   @brief P3P on E3Q3 for N triples: objectTriples and rayTriples (N, 9); poses (N, 48) float64, up to
.   four of (R row-major, t) per row then zeros; counts (N, 1) int32.
    """
    return _poly4.solveP3PBatch(objectTriples, rayTriples)


def e3q3Case(coefficients):
    """e3q3Case(coefficients) -> case
.   @brief The case of E3Q3, 1..8 for I..VIII, that solve3Q3 solves these quadrics by (0 for a zero quadric).
    """
    return _poly4.e3q3Case(coefficients)


def solveP4Pf(objectPoints, imagePoints, principalPoint=(0.0, 0.0)):
    """solveP4Pf(objectPoints, imagePoints[, principalPoint]) -> n, rvecs, tvecs, focals
.   @brief Every pose and focal length of a square-pixel camera that sees 4 points where they are (P4Pf
.   on E3Q3), for a photo whose focal length is not known.
.
.   objectPoints (4, 3), imagePoints (4, 2) in pixels, any layout cv2.solvePnP takes; principalPoint
.   (x, y) in pixels, the image centre for most cameras.
.   @return n (0..8, best first); rvecs, tvecs tuples of (3, 1) float64; focals (n, 1) float64, pixels.
.   Coplanar points give at most one solution (through their homography); degenerate geometry gives 0.
    """
    return _poly4.solveP4Pf(objectPoints, imagePoints, principalPoint)


def solveP4PfBatch(objectQuads, imageQuads):
    """solveP4PfBatch(objectQuads, imageQuads) -> total, poses, counts
.   @brief P4Pf for N problems at once: objectQuads (N, 12), imageQuads (N, 8) in pixels relative to the
.   principal point; poses (N, 104) float64, up to eight of (R row-major, t, f) per row, best first, then
.   zeros; counts (N, 1) int32. Row for row solveP4Pf's solutions.
    """
    return _poly4.solveP4PfBatch(objectQuads, imageQuads)


def solvePnPf(objectPoints, imagePoints, principalPoint=(0.0, 0.0)):
    """solvePnPf(objectPoints, imagePoints[, principalPoint]) -> retval, rvec, tvec, focal
.   @brief The pose and focal length that best reproject N >= 4 points (no outliers): P4Pf on up to 16
.   four-point subsets, the best refined on every point by Levenberg-Marquardt (Ceres).
.
.   @return retval; rvec, tvec (3, 1) float64; focal in pixels (zeros and 0 when nothing is found).
    """
    return _poly4.solvePnPf(objectPoints, imagePoints, principalPoint)


def solvePnPfRansac(objectPoints, imagePoints, principalPoint=(0.0, 0.0), params=None):
    """solvePnPfRansac(objectPoints, imagePoints[, principalPoint[, params]]) -> retval, rvec, tvec, focal, inliers
.   @brief solvePnPf with outliers: LO-MSAC on P4Pf's four-point samples. Of params (a
.   poly4.RansacParams, defaults if None): threshold, confidence, maxIterations, randomSeed,
.   localOptimization, finalLoss and finalLossScale.
.
.   @return retval; rvec, tvec (3, 1) float64; focal; inliers (K, 1) int32, or None when nothing is found.
    """
    if params is None:
        params = RansacParams()
    elif not isinstance(params, _poly4.RansacParams):
        raise _error("poly4.solvePnPfRansac", "params must be a poly4.RansacParams")
    return _poly4.solvePnPfRansac(objectPoints, imagePoints, principalPoint, params)


def calibrateHandEyeKnownTranslation(R_A, t_A, t_B):
    """calibrateHandEyeKnownTranslation(R_A, t_A, t_B) -> n, R_Xs, t_Xs
.   @brief Hand-eye calibration when the gripper's rotations are unknown, only its translations (E3Q3).
.
.   R_A: the camera's rotation in each motion (3x3, or a Rodrigues vector), t_A its translation, with
.   x_cam1 = R_A x_cam2 + t_A (A = T_1 T_2^-1 for camera poses T_k of a fixed target); t_B: the
.   gripper's translation in each motion, in its first station's frame, R_1^T (p_2 - p_1).
.   @return n; R_Xs tuple of (3, 3), t_Xs tuple of (3, 1) float64, x_cam = R_X x_grip + t_X. Two
.   motions: every solution (up to 8); more: one, refined on all motions. 0 for parallel rotation axes.
    """
    return _poly4.calibrateHandEyeKnownTranslation(R_A, t_A, t_B)


class RansacParams(_poly4.RansacParams):
    """Parameters of the SOLVEPNP_POLY4 RANSAC (see help(poly4.solvePnPRansac)). Every field can be given
    by keyword, RansacParams(threshold=3.0, randomSeed=7); the others keep their defaults."""

    def __init__(self, **fields):
        super().__init__()
        for name, value in fields.items():
            if name not in _RANSAC_FIELDS:
                raise TypeError("RansacParams has no field %r (its fields: %s)" % (name, ", ".join(_RANSAC_FIELDS)))
            setattr(self, name, value)

    def __repr__(self):
        return "poly4.RansacParams(%s)" % ", ".join("%s=%r" % (n, getattr(self, n)) for n in _RANSAC_FIELDS)


# the fields, in the C++ struct's order (the extension's properties)
_RANSAC_FIELDS = tuple(n for n, v in vars(_poly4.RansacParams).items() if isinstance(v, property))
RansacStats = _poly4.RansacStats


def _is_usac(args, kwargs):
    return any(isinstance(a, cv2.UsacParams) for a in args) or isinstance(kwargs.get("params"), cv2.UsacParams)


def _ransac_params(iterationsCount, reprojectionError, confidence, flags):
    func = "poly4.solvePnPRansac"
    p = RansacParams()
    p.solver = int(flags)
    p.maxIterations = _number(iterationsCount, int, func, "iterationsCount")
    p.threshold = _number(reprojectionError, float, func, "reprojectionError")
    p.confidence = _number(confidence, float, func, "confidence")
    return p


def solvePnPRansac(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec=None, tvec=None,
                   useExtrinsicGuess=False, iterationsCount=100, reprojectionError=8.0, confidence=0.99,
                   inliers=None, flags=cv2.SOLVEPNP_ITERATIVE, params=None):
    """solvePnPRansac(objectPoints, imagePoints, cameraMatrix, distCoeffs[, rvec[, tvec[, useExtrinsicGuess[, iterationsCount[, reprojectionError[, confidence[, inliers[, flags[, params]]]]]]]]]) -> retval, rvec, tvec, inliers
.   @brief Finds an object pose from 3D-2D correspondences with outliers; cv2.solvePnPRansac plus SOLVEPNP_POLY4.
.
.   With flags=poly4.SOLVEPNP_POLY4 (or params=poly4.RansacParams()) the POLY4 RANSAC runs: seeds
.   sharing a random triple are solved by the batch core, rejected by the residual of the paper's
.   equations (4) before any pose, united when their depths agree, scored with a truncated error,
.   refined on their inliers. iterationsCount bounds the hypotheses; adaptive termination stops
.   earlier. With params=cv2.UsacParams() (or any other flag) cv2.solvePnPRansac runs unchanged.
.
.   @return retval; rvec, tvec (3, 1) float64; inliers (K, 1) int32 indices of the points whose
.   reprojection error is below reprojectionError. When nothing is found: (False, rvec, tvec, None),
.   as cv2, with rvec, tvec the guess under useExtrinsicGuess, else zeros.
    """
    if isinstance(params, cv2.UsacParams):
        return _CV2["solvePnPRansac"](objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec, inliers,
                                      params)
    if isinstance(iterationsCount, cv2.UsacParams):  # cv2's overload, positionally: (..., inliers, params)
        return _CV2["solvePnPRansac"](objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec,
                                      useExtrinsicGuess, iterationsCount)
    if params is None and flags not in _MODULE_FLAGS:
        return _CV2["solvePnPRansac"](objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec,
                                      useExtrinsicGuess, iterationsCount, reprojectionError, confidence,
                                      inliers, flags)
    if params is None:
        params = _ransac_params(iterationsCount, reprojectionError, confidence, flags)
    elif not isinstance(params, _poly4.RansacParams):
        raise _error("poly4.solvePnPRansac", "params must be a poly4.RansacParams or a cv2.UsacParams")
    ok, r, t, idx, _ = _poly4.solvePnPRansac(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec,
                                             _flag(useExtrinsicGuess, "poly4.solvePnPRansac", "useExtrinsicGuess"),
                                             params)
    func = "poly4.solvePnPRansac"
    return ok, _into(rvec, r, func, "rvec"), _into(tvec, t, func, "tvec"), idx


def solvePnPRansacStats(objectPoints, imagePoints, cameraMatrix, distCoeffs, params=None):
    """solvePnPRansacStats(objectPoints, imagePoints, cameraMatrix, distCoeffs[, params]) -> retval, rvec, tvec, inliers, stats
.   @brief The POLY4 RANSAC with a poly4.RansacParams (defaults if None), and a poly4.RansacStats of
.   what it did: iterations, seedsDrawn, seedsRejected, seedsUnited, poses, posesScored, inliers.
    """
    if params is None:
        params = RansacParams()
    ok, r, t, idx, stats = _poly4.solvePnPRansac(objectPoints, imagePoints, cameraMatrix, distCoeffs, None, None,
                                                 bool(params.useExtrinsicGuess), params)
    return ok, r, t, idx, stats


def solvePnPRefineCeres(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec,
                        criteria=(cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 20, 1.1920928955078125e-07),
                        loss=REFINE_LOSS_TRIVIAL, lossScale=1.0):
    """solvePnPRefineCeres(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec[, criteria[, loss[, lossScale]]]) -> rvec, tvec
.   @brief Refines a pose with Ceres Levenberg-Marquardt on the pixel reprojection error.
.
.   Like cv2.solvePnPRefineLM, with OpenCV's full distortion model and a choice of loss:
.   REFINE_LOSS_TRIVIAL (ceres::TinySolver, analytic Jacobian), REFINE_LOSS_HUBER or
.   REFINE_LOSS_CAUCHY (ceres::Solve) with lossScale in pixels. rvec and tvec are refined in place
.   when they are float arrays of 3 elements, and returned.
    """
    func = "poly4.solvePnPRefineCeres"
    if isinstance(criteria, (str, bytes)) or not hasattr(criteria, "__len__") or len(criteria) != 3:
        raise _error(func, "criteria must be a (type, maxCount, epsilon) tuple (got %r)" % (criteria,))
    t, count, eps = criteria
    r2, t2 = _poly4.solvePnPRefineCeres(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec,
                                        _number(t, int, func, "criteria type"),
                                        _number(count, int, func, "criteria maxCount"),
                                        _number(eps, float, func, "criteria epsilon"),
                                        _number(loss, int, func, "loss"), _number(lossScale, float, func, "lossScale"))
    return _into(rvec, r2, func, "rvec"), _into(tvec, t2, func, "tvec")


def refineSquareTagPose(image, tagSize, borderCells, cameraMatrix, distCoeffs, rvec, tvec):
    """refineSquareTagPose(image, tagSize, borderCells, cameraMatrix, distCoeffs, rvec, tvec) -> retval, rvec, tvec
.   @brief Refines a square tag's pose (AprilTag, ArUco) on the image of its border's outer edge.
.
.   image: 8-bit grayscale; tagSize: side of the border's outer edge; borderCells: cells across it
.   (AprilTag's width_at_border: 8 for tag36h11). rvec, tvec: the initial pose in
.   SOLVEPNP_IPPE_SQUARE's tag frame (e.g. poly4.solvePnP on the four corners). Returns
.   (True, rvec, tvec) refined (in place for float arrays of 3 elements), or (False, rvec, tvec)
.   unchanged where the border gives too few edge points. See the C++ documentation.
    """
    func = "poly4.refineSquareTagPose"
    ok, r2, t2 = _poly4.refineSquareTagPose(image, _number(tagSize, float, func, "tagSize"),
                                            _number(borderCells, int, func, "borderCells"), cameraMatrix, distCoeffs,
                                            rvec, tvec)
    return ok, _into(rvec, r2.reshape(3, 1).astype(np.float64), func, "rvec"), \
        _into(tvec, t2.reshape(3, 1).astype(np.float64), func, "tvec")


SquareTagPose = _poly4.SquareTagPose

_TAG_DETECTORS = {"apriltag": _poly4.TAG_DETECTOR_APRILTAG, "aruco": _poly4.TAG_DETECTOR_ARUCO}


def estimateSquareTagPose(corners, tagSize, cameraMatrix, distCoeffs, image=None, detector=TAG_DETECTOR_APRILTAG,
                          family="tag36h11", previousRvec=None):
    """estimateSquareTagPose(corners, tagSize, cameraMatrix, distCoeffs[, image[, detector[, family[, previousRvec]]]]) -> retval, pose
.   @brief A square tag's pose from a detector's four corners: both planar solutions, the pick, and the
.   refinement on the tag's border when the image is given (the C++ function; see its documentation).
.
.   corners: the four corners as the detector reports them (4x2, 1x4x2, ...); detector:
.   TAG_DETECTOR_APRILTAG (AprilTag 3, pupil-apriltags, dt-apriltags) or TAG_DETECTOR_ARUCO
.   (cv2.aruco); family: AprilTag's family or ArUco's dictionary name; previousRvec: the tag's
.   rotation in the previous frame. pose: a SquareTagPose (rvec, tvec, rms, refinedOnBorder, picked,
.   solutionRvecs, solutionTvecs, solutionErrors).
    """
    func = "poly4.estimateSquareTagPose"
    if not isinstance(family, str):
        raise _error(func, "family must be a string (got %r)" % (family,))
    return _poly4.estimateSquareTagPose(corners, _number(tagSize, float, func, "tagSize"), cameraMatrix, distCoeffs,
                                        image, _number(detector, int, func, "detector"), family, previousRvec)


def estimateTagPose(corners, tagSize, cameraMatrix, distCoeffs, image=None, detector="apriltag", family="tag36h11",
                    previous=None):
    """estimateTagPose(corners, tagSize, cameraMatrix, distCoeffs[, image[, detector[, family[, previous]]]]) -> ok, rvec, tvec, rms, solutions
.   @brief estimateSquareTagPose for Python's detectors, in one tuple.
.
.   detector: "apriltag" (pupil-apriltags' and dt-apriltags' det.corners, AprilTag 3's p) or "aruco"
.   (cv2.aruco's corners[i]), or TAG_DETECTOR_APRILTAG / TAG_DETECTOR_ARUCO; family: e.g. "tag36h11" or "DICT_4X4_50"; previous: the same tag's
.   rvec in the previous frame, or an (rvec, tvec) pair. Returns ok, rvec and tvec (3, 1), rms (the
.   corner error, pixels) and solutions, both planar poses from the corners as (rvec, tvec, rms),
.   the lower error first. Without a pose: (False, None, None, None, solutions).
    """
    func = "poly4.estimateTagPose"
    if isinstance(detector, str) and detector in _TAG_DETECTORS:
        detector = _TAG_DETECTORS[detector]
    elif detector not in _TAG_DETECTORS.values() or isinstance(detector, (str, bool)):
        raise _error(func, "detector must be 'apriltag' or 'aruco' (got %r)" % (detector,))
    if isinstance(previous, (tuple, list)) and len(previous) == 2:
        previous = previous[0]
    ok, pose = estimateSquareTagPose(corners, tagSize, cameraMatrix, distCoeffs, image, detector, family, previous)
    solutions = list(zip(pose.solutionRvecs, pose.solutionTvecs, pose.solutionErrors))
    if not ok:
        return False, None, None, None, solutions
    return True, pose.rvec, pose.tvec, pose.rms, solutions


def solveP4PBatch(objectQuads, rayQuads, solutionsPerTuple=1, polishIterations=4, minCosine=1e-3):
    """solveP4PBatch(objectQuads, rayQuads[, solutionsPerTuple[, polishIterations[, minCosine]]]) -> count, cameraPoints, residuals, valid
.   @brief The batch core: N 4-tuples at once, vectorized (AVX-512, AVX2 or SSE, chosen at run time).
.
.   @param objectQuads (N, 12) or (N, 4, 3) object points P0..P3 of each tuple.
.   @param rayQuads (N, 12) or (N, 4, 3) viewing rays L0..L3 (e.g. normalized image points (x, y, 1));
.   L3 plays the optical axis.
.   @return count the number of valid solutions; cameraPoints (N, 12 S) camera-frame points;
.   residuals (N, S) the residual of equations (4), inf where invalid; valid (N, S) bool.
    """
    # (N, 4, 3) reaches C++ as N x 4 three-channel, a layout solveP4PBatch takes as it is
    return _poly4.solveP4PBatch(objectQuads, rayQuads, int(solutionsPerTuple), int(polishIterations),
                                float(minCosine))


def p4pBatchPoses(objectQuads, cameraPoints):
    """p4pBatchPoses(objectQuads, cameraPoints) -> count, poses, valid
.   @brief The poses of solveP4PBatch's solutions by Horn's absolute orientation, vectorized like it.
.
.   @param objectQuads the (N, 12) or (N, 4, 3) object points given to solveP4PBatch.
.   @param cameraPoints its (N, 12 S) output.
.   @return count the number of poses found; poses (N, 12 S): for solution s, R row-major (9 numbers)
.   then t (3) in columns 12 s .. 12 s + 11, with R P_i + t ~ X_i, zeros where there is none;
.   valid (N, S) bool, False for solveP4PBatch's invalid (all-zero) solutions and degenerate ones.
    """
    return _poly4.p4pBatchPoses(objectQuads, cameraPoints)


_patch_lock = threading.Lock()
_patched = False


def _dispatching(name, ours):
    original = _CV2[name]

    def call(*args, **kwargs):
        if name == "solvePnPRansac" and _is_usac(args, kwargs):  # cv2's USAC overload, positional too
            return original(*args, **kwargs)
        return ours(*args, **kwargs)

    call.__name__ = original.__name__
    call.__doc__ = ours.__doc__
    call.__wrapped__ = original
    return call


def patch_cv2():
    """patch_cv2() -> None
.   @brief Makes cv2.solvePnP, cv2.solvePnPGeneric and cv2.solvePnPRansac accept cv2.SOLVEPNP_POLY4,
.   cv2.SOLVEPNP_GAO_TANG and cv2.SOLVEPNP_P3P_E3Q3, and cv2.solveP3P cv2.SOLVEPNP_P3P_E3Q3.
.
.   Calls with any other flag reach the original cv2 functions untouched. Calling it twice is harmless;
.   unpatch_cv2() restores cv2 exactly.
    """
    global _patched
    with _patch_lock:
        if _patched:
            return
        cv2.SOLVEPNP_POLY4 = SOLVEPNP_POLY4
        cv2.SOLVEPNP_GAO_TANG = SOLVEPNP_GAO_TANG
        cv2.SOLVEPNP_P3P_E3Q3 = SOLVEPNP_P3P_E3Q3
        cv2.solveP3P = _dispatching("solveP3P", solveP3P)
        cv2.solvePnP = _dispatching("solvePnP", solvePnP)
        cv2.solvePnPGeneric = _dispatching("solvePnPGeneric", solvePnPGeneric)
        cv2.solvePnPRansac = _dispatching("solvePnPRansac", solvePnPRansac)
        _patched = True


def unpatch_cv2():
    """unpatch_cv2() -> None
.   @brief Restores the cv2 functions patch_cv2() replaced and removes cv2.SOLVEPNP_POLY4,
.   cv2.SOLVEPNP_GAO_TANG and cv2.SOLVEPNP_P3P_E3Q3.
    """
    global _patched
    with _patch_lock:
        if not _patched:
            return
        for name, f in _CV2.items():
            setattr(cv2, name, f)
        for name in ("SOLVEPNP_POLY4", "SOLVEPNP_GAO_TANG", "SOLVEPNP_P3P_E3Q3"):
            if hasattr(cv2, name):
                delattr(cv2, name)
        _patched = False
