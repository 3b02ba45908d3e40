"""poly4.solvePnPRansac: cv2's signature and return tuple, the POLY4 RANSAC on outliers, its
parameters and statistics, errors as cv2.error, and the routing of other flags and UsacParams."""
import cv2
import numpy as np
import pytest

import poly4

K = np.array([[800.0, 0, 320], [0, 800.0, 240], [0, 0, 1]])


def scene(n=300, outliers=0.5, seed=1):
    rng = np.random.default_rng(seed)
    rvec, tvec = np.array([0.2, -0.3, 0.1]), np.array([0.1, -0.2, 5.0])
    obj = rng.uniform(-1, 1, size=(n, 3))
    img, _ = cv2.projectPoints(obj, rvec, tvec, K, None)
    img = img.reshape(-1, 2) + rng.normal(scale=0.5, size=(n, 2))
    bad = rng.random(n) < outliers
    img[bad] = rng.uniform([0, 0], [640, 480], size=(bad.sum(), 2))
    return obj, img, rvec, tvec, np.flatnonzero(~bad)


def test_finds_the_pose_among_outliers_with_cv2s_outputs():
    obj, img, rvec, tvec, good = scene()
    ok, r, t, inliers = poly4.solvePnPRansac(obj, img, K, None, reprojectionError=3.0, confidence=0.999,
                                             iterationsCount=10000, flags=poly4.SOLVEPNP_POLY4)
    assert ok
    assert r.shape == (3, 1) and t.shape == (3, 1) and r.dtype == np.float64
    assert inliers.dtype == np.int32 and inliers.shape[1] == 1
    assert np.linalg.norm(r.ravel() - rvec) < 0.02 and np.linalg.norm(t.ravel() - tvec) < 0.05
    assert len(np.intersect1d(inliers.ravel(), good)) >= 0.95 * len(good)


def test_params_and_stats():
    obj, img, rvec, tvec, _ = scene(seed=2)
    p = poly4.RansacParams()
    p.threshold, p.confidence, p.maxIterations, p.randomSeed = 3.0, 0.999, 10000, 7
    ok, r, t, inliers, stats = poly4.solvePnPRansacStats(obj, img, K, None, p)
    assert ok and stats.inliers == len(inliers)
    assert stats.seedsDrawn >= stats.seedsRejected and stats.poses >= stats.posesScored >= 1
    again = poly4.solvePnPRansac(obj, img, K, None, params=p)  # the same seed, the same result
    assert np.array_equal(again[1], r) and np.array_equal(again[3], inliers)


def test_all_outliers_return_false_with_cv2s_outputs():
    rng = np.random.default_rng(3)
    obj = rng.uniform(-1, 1, size=(100, 3)) + [0, 0, 5]
    img = rng.uniform([0, 0], [640, 480], size=(100, 2))
    theirs = cv2.solvePnPRansac(obj, img, K, None, reprojectionError=0.05, flags=cv2.SOLVEPNP_EPNP)
    ok, r, t, inliers = poly4.solvePnPRansac(obj, img, K, None, reprojectionError=0.05, flags=poly4.SOLVEPNP_POLY4)
    # cv2's shape of a failure: False, (3, 1) float64 rvec and tvec (here zeros), no inliers
    assert theirs[0] is False and ok is False and inliers is None and theirs[3] is None
    for mine, cv2s in ((r, theirs[1]), (t, theirs[2])):
        assert mine.shape == cv2s.shape == (3, 1) and mine.dtype == cv2s.dtype == np.float64
        assert np.array_equal(mine, np.zeros((3, 1)))
    # with a guess, the guess comes back
    rg, tg = np.array([[0.1], [0.2], [0.3]]), np.array([[0.0], [0.0], [5.0]])
    ok, r, t, _ = poly4.solvePnPRansac(obj, img, K, None, rg.copy(), tg.copy(), True, reprojectionError=0.05,
                                       flags=poly4.SOLVEPNP_POLY4)
    assert ok is False and np.array_equal(r, rg) and np.array_equal(t, tg)


@pytest.mark.parametrize("kwargs, needle", [
    ({"iterationsCount": 0}, "iterationsCount"),
    ({"reprojectionError": -1.0}, "reprojectionError"),
    ({"reprojectionError": float("nan")}, "reprojectionError"),
    ({"confidence": 1.0}, "confidence"),
    ({"confidence": 0.0}, "confidence"),
])
def test_bad_parameters_raise_cv2_error(kwargs, needle):
    obj, img, *_ = scene(50)
    with pytest.raises(cv2.error, match=needle):
        poly4.solvePnPRansac(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4, **kwargs)


def test_other_flags_and_usac_reach_cv2():
    obj, img, *_ = scene(200, 0.3, seed=4)
    cv2.setRNGSeed(5)
    ours = poly4.solvePnPRansac(obj, img, K, None, reprojectionError=3.0, flags=cv2.SOLVEPNP_AP3P)
    cv2.setRNGSeed(5)
    theirs = cv2.solvePnPRansac(obj, img, K, None, reprojectionError=3.0, flags=cv2.SOLVEPNP_AP3P)
    assert ours[0] == theirs[0] and np.array_equal(ours[1], theirs[1])
    usac = poly4.solvePnPRansac(obj, img, K, None, params=cv2.UsacParams())
    assert len(usac) == 5 and usac[0]  # cv2's overload returns the camera matrix too


def test_ransac_params_by_keyword_with_a_repr_and_field_docs():
    p = poly4.RansacParams(threshold=2.5, randomSeed=7, localOptimization=False)
    assert (p.threshold, p.randomSeed, p.localOptimization) == (2.5, 7, False)
    assert p.confidence == poly4.RansacParams().confidence  # the others keep their defaults
    assert repr(p).startswith("poly4.RansacParams(threshold=2.5, confidence=0.99, maxIterations=100, randomSeed=7,")
    again = eval(repr(p), {"poly4": poly4})
    assert repr(again) == repr(p)
    with pytest.raises(TypeError, match="no field 'treshold'"):
        poly4.RansacParams(treshold=2.0)
    assert "inlier threshold, pixels" in type(p).threshold.__doc__
    obj, img, rvec, tvec, _ = scene(seed=6)
    ok, r, t, inliers = poly4.solvePnPRansac(obj, img, K, None, params=poly4.RansacParams(threshold=3.0))
    assert ok and np.linalg.norm(r.ravel() - rvec) < 0.02
