"""poly4.SOLVEPNP_GAO_TANG: Gao and Tang's rational P4P formula behind the same calls as
SOLVEPNP_POLY4 (solvePnP, solvePnPGeneric, solvePnPRansac, patch_cv2), with cv2's outputs and errors."""
import cv2
import numpy as np
import pytest

import poly4

K = np.array([[800.0, 0, 320], [0, 800.0, 240], [0, 0, 1]])


def scene(n, seed, planar=False, noise=0.0):
    rng = np.random.default_rng(seed)
    rvec = rng.uniform(-1.5, 1.5, 3)
    tvec = np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(4, 8)])
    obj = rng.uniform(-1, 1, size=(n, 3))
    if planar:
        obj[:, 2] = 0
    img, _ = cv2.projectPoints(obj, rvec, tvec, K, None)
    return obj, img.reshape(-1, 2) + rng.normal(scale=noise, size=(n, 2)), rvec, tvec


def rotation_error(r1, r2):
    R1, R2 = cv2.Rodrigues(np.asarray(r1, float))[0], cv2.Rodrigues(np.asarray(r2, float))[0]
    return np.linalg.norm(R1 - R2)


def test_flag_is_distinct_from_cv2s_and_poly4s():
    cv2_flags = {getattr(cv2, n) for n in dir(cv2) if n.startswith("SOLVEPNP_") or n.startswith("USAC_")}
    assert poly4.SOLVEPNP_GAO_TANG not in cv2_flags | {poly4.SOLVEPNP_POLY4}
    assert "SOLVEPNP_GAO_TANG" in poly4.__all__


@pytest.mark.parametrize("n, planar", [(4, False), (6, False), (30, False), (4, True), (10, True)])
def test_solvePnP_recovers_exact_poses(n, planar):
    for seed in range(20):
        obj, img, rvec, tvec = scene(n, seed, planar)
        ok, r, t = poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_GAO_TANG)
        assert ok and r.shape == (3, 1) and r.dtype == np.float64
        assert rotation_error(r, rvec) < 1e-8 and np.linalg.norm(t.ravel() - tvec) < 1e-8 * np.linalg.norm(tvec)


def test_noisy_pose_is_as_good_as_poly4s_after_refinement():
    # the same refinement from another seed: the same local minimum nearly always
    same = 0
    for seed in range(50):
        obj, img, _, _ = scene(8, seed, noise=1.0)
        ok1, r1, t1 = poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_GAO_TANG)
        ok2, r2, t2 = poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4)
        assert ok1 and ok2
        same += rotation_error(r1, r2) < 1e-6
    assert same >= 48


def test_generic_and_ransac_take_the_flag():
    obj, img, rvec, tvec = scene(4, 3)
    n, rs, ts, err = poly4.solvePnPGeneric(obj, img, K, None, flags=poly4.SOLVEPNP_GAO_TANG)
    assert n >= 1 and err.shape == (n, 1) and err[0, 0] < 1e-6
    assert rotation_error(rs[0], rvec) < 1e-8
    rng = np.random.default_rng(5)
    obj, img, rvec, tvec = scene(200, 5, noise=0.5)
    bad = rng.random(200) < 0.4
    img[bad] = rng.uniform([0, 0], [640, 480], size=(bad.sum(), 2))
    ok, r, t, inliers = poly4.solvePnPRansac(obj, img, K, None, reprojectionError=3.0, confidence=0.999,
                                             iterationsCount=10000, flags=poly4.SOLVEPNP_GAO_TANG)
    assert ok and inliers.dtype == np.int32
    assert rotation_error(r, rvec) < 0.01
    p = poly4.RansacParams()
    assert p.solver == poly4.SOLVEPNP_POLY4
    p.solver, p.threshold = poly4.SOLVEPNP_GAO_TANG, 3.0
    assert poly4.solvePnPRansac(obj, img, K, None, params=p)[0]
    p.solver = 7
    with pytest.raises(cv2.error, match="solver"):
        poly4.solvePnPRansac(obj, img, K, None, params=p)


def test_patch_cv2_adds_and_removes_the_flag():
    obj, img, rvec, _ = scene(4, 9)
    poly4.patch_cv2()
    try:
        ok, r, _ = cv2.solvePnP(obj, img, K, None, flags=cv2.SOLVEPNP_GAO_TANG)
        assert ok and rotation_error(r, rvec) < 1e-8
    finally:
        poly4.unpatch_cv2()
    assert not hasattr(cv2, "SOLVEPNP_GAO_TANG")


def test_bad_input_raises_cv2_error_as_for_poly4():
    obj, img, _, _ = scene(4, 1)
    with pytest.raises(cv2.error, match="imagePoints"):
        poly4.solvePnP(obj, img[:3], K, None, flags=poly4.SOLVEPNP_GAO_TANG)
    bad = obj.copy()
    bad[0, 0] = np.nan
    with pytest.raises(cv2.error):
        poly4.solvePnP(bad, img, K, None, flags=poly4.SOLVEPNP_GAO_TANG)


def test_collinear_points_return_false():
    obj = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], float)
    img = np.array([[300, 200], [350, 200], [400, 200], [450, 200]], float)
    assert poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_GAO_TANG)[0] is False
