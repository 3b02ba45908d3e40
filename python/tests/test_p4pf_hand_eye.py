"""P4Pf (solveP4Pf, solvePnPf, solvePnPfRansac) and hand-eye calibration with known translation from
Python: the layouts and dtypes cv2 users pass, the results on noise-free and noisy scenes, the errors."""
import cv2
import numpy as np
import pytest

import poly4


def focal_scene(rng, n=4, noise=0.0, pp=(320.5, 240.25)):
    R, _ = cv2.Rodrigues(rng.uniform(-3, 3, 3))
    t = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(4, 8)])
    f = rng.uniform(200, 3000)
    X = rng.uniform(-1, 1, (n, 3))
    c = X @ R.T + t
    x = f * c[:, :2] / c[:, 2:] + np.asarray(pp) + rng.normal(0, noise, (n, 2))
    return X, x, R, t, f, pp


def pose_error(rvec, tvec, f, R, t, f0):
    R1, _ = cv2.Rodrigues(rvec)
    return max(np.abs(R1 - R).max(), np.linalg.norm(tvec.ravel() - t) / np.linalg.norm(t), abs(f - f0) / f0)


def test_solveP4Pf_finds_the_pose_and_focal_length():
    rng = np.random.default_rng(1)
    for _ in range(50):
        X, x, R, t, f, pp = focal_scene(rng)
        n, rvecs, tvecs, focals = poly4.solveP4Pf(X.astype(np.float32) if _ % 2 else X, x, pp)
        assert n == len(rvecs) == len(tvecs) == focals.shape[0] >= 1
        assert rvecs[0].shape == (3, 1) and rvecs[0].dtype == np.float64 and focals.dtype == np.float64
        tol = 1e-3 if _ % 2 else 1e-6  # float32 object points: rounded
        assert min(pose_error(r, tv, fo, R, t, f) for r, tv, fo in zip(rvecs, tvecs, focals[:, 0])) < tol


def test_solveP4PfBatch_is_solveP4Pf_row_for_row():
    rng = np.random.default_rng(6)
    scenes = [focal_scene(rng, 4, 0.5, pp=(0.0, 0.0)) for _ in range(40)]
    X = np.array([s[0].ravel() for s in scenes])
    x = np.array([s[1].ravel() for s in scenes])
    total, poses, counts = poly4.solveP4PfBatch(X, x)
    assert poses.shape == (40, 104) and counts.dtype == np.int32 and total == counts.sum()
    for r in range(40):
        n, rvecs, tvecs, focals = poly4.solveP4Pf(X[r].reshape(4, 3), x[r].reshape(4, 2))
        assert counts[r, 0] == n
        for s in range(n):
            R, _ = cv2.Rodrigues(rvecs[s])
            assert np.allclose(poses[r, 13 * s:13 * s + 9], R.ravel(), atol=1e-9)
            assert np.allclose(poses[r, 13 * s + 12], focals[s, 0], rtol=1e-9)


def test_solvePnPf_and_its_ransac():
    rng = np.random.default_rng(2)
    X, x, R, t, f, pp = focal_scene(rng, 60, 0.5)
    ok, rvec, tvec, focal = poly4.solvePnPf(X, x, pp)
    assert ok and abs(focal - f) / f < 0.03
    bad = rng.choice(60, 20, replace=False)
    x[bad] += rng.uniform(30, 200, (20, 2))
    params = poly4.RansacParams(threshold=3.0, maxIterations=1000)
    ok, rvec, tvec, focal, inliers = poly4.solvePnPfRansac(X, x, pp, params)
    assert ok and abs(focal - f) / f < 0.05
    assert inliers.dtype == np.int32 and inliers.shape[1] == 1
    assert set(inliers.ravel()) == set(range(60)) - set(bad)


def test_no_solution_gives_empty_float64_outputs():
    square = np.array([[-1, -1, 5], [1, -1, 5], [1, 1, 5], [-1, 1, 5]], np.float64)  # a plane seen head-on
    image = np.array([[-100, -100], [100, -100], [100, 100], [-100, 100]], np.float64)
    n, rvecs, tvecs, focals = poly4.solveP4Pf(square, image)
    assert n == 0 and rvecs == () and tvecs == ()
    assert focals.shape == (0, 1) and focals.dtype == np.float64


def test_p4pf_errors_are_cv2_errors():
    rng = np.random.default_rng(3)
    X, x, _, _, _, pp = focal_scene(rng, 5)
    with pytest.raises(cv2.error, match="4 points"):
        poly4.solveP4Pf(X, x, pp)
    with pytest.raises(cv2.error, match="principalPoint"):
        poly4.solvePnPf(X, x, (1.0, 2.0, 3.0))
    x[1, 0] = np.nan
    with pytest.raises(cv2.error, match="imagePoints"):
        poly4.solvePnPf(X, x, pp)
    with pytest.raises(cv2.error, match="params"):
        poly4.solvePnPfRansac(X, x, pp, params=cv2.UsacParams())


def hand_eye_scene(rng, motions):
    def rotation(lo, hi):
        axis = rng.normal(size=3)
        R, _ = cv2.Rodrigues(axis / np.linalg.norm(axis) * rng.uniform(lo, hi))
        return R
    RX, tX = rotation(0, np.pi), rng.uniform(-0.2, 0.2, 3)
    RA, tA, tB = [], [], []
    for _ in range(motions):
        RB, b = rotation(np.radians(10), np.radians(90)), rng.uniform(-0.5, 0.5, 3)
        A = RX @ RB @ RX.T
        RA.append(A)
        tA.append((RX @ b + tX - A @ tX).reshape(3, 1))
        tB.append(b)
    return RA, tA, tB, RX, tX


def test_hand_eye_two_motions_every_layout():
    rng = np.random.default_rng(4)
    for _ in range(20):
        RA, tA, tB, RX, tX = hand_eye_scene(rng, 2)
        rodrigues = [cv2.Rodrigues(R)[0] for R in RA]
        for rotations in (RA, rodrigues, np.array(RA)):
            n, RXs, tXs = poly4.calibrateHandEyeKnownTranslation(rotations, tA, np.array(tB))
            assert n >= 1 and RXs[0].shape == (3, 3) and tXs[0].shape == (3, 1)
            assert min(max(np.abs(R - RX).max(), np.linalg.norm(t.ravel() - tX) / np.linalg.norm(tX))
                       for R, t in zip(RXs, tXs)) < 1e-6


def test_hand_eye_many_motions_and_errors():
    rng = np.random.default_rng(5)
    RA, tA, tB, RX, tX = hand_eye_scene(rng, 6)
    n, RXs, tXs = poly4.calibrateHandEyeKnownTranslation(RA, tA, tB)
    assert n == 1 and np.abs(RXs[0] - RX).max() < 1e-9
    with pytest.raises(cv2.error, match="at least 2 motions"):
        poly4.calibrateHandEyeKnownTranslation(RA[:1], tA[:1], tB[:1])
    with pytest.raises(cv2.error, match="one entry per motion"):
        poly4.calibrateHandEyeKnownTranslation(RA, tA, tB[:3])
    with pytest.raises(cv2.error, match=r"R_A\[2\] is not a rotation"):
        poly4.calibrateHandEyeKnownTranslation(RA[:2] + [2 * RA[2]], tA[:3], tB[:3])
    with pytest.raises(cv2.error, match="list of arrays"):
        poly4.calibrateHandEyeKnownTranslation("R", tA, tB)
    # parallel axes: degenerate but valid
    assert poly4.calibrateHandEyeKnownTranslation([RA[0], RA[0]], tA[:2], tB[:2])[0] == 0
