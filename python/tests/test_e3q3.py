"""E3Q3 from Python: poly4.solve3Q3 and poly4.e3q3Case, and P3P on E3Q3 (poly4.solveP3P,
SOLVEPNP_P3P_E3Q3 in solvePnP / solvePnPGeneric / solvePnPRansac and through patch_cv2), with cv2's
outputs and errors."""
import cv2
import numpy as np
import pytest

import poly4

K = np.array([[800.0, 0, 320], [0, 800.0, 240], [0, 0, 1]])


def scene(n, seed, noise=0.0):
    rng = np.random.default_rng(seed)
    rvec = rng.uniform(-1.5, 1.5, 3)
    tvec = np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(4, 8)])
    obj = rng.uniform(-1, 1, size=(n, 3))
    img, _ = cv2.projectPoints(obj, rvec, tvec, K, None)
    return obj, img.reshape(-1, 2) + rng.normal(scale=noise, size=(n, 2)), rvec, tvec


def pose_error(r, t, rvec, tvec):
    R1, R2 = cv2.Rodrigues(np.asarray(r, float))[0], cv2.Rodrigues(np.asarray(rvec, float))[0]
    return max(np.abs(R1 - R2).max(), np.linalg.norm(np.ravel(t) - tvec) / np.linalg.norm(tvec))


def quadric(c, s):
    x, y, z = s
    return c @ np.array([x * x, y * y, z * z, x * y, x * z, y * z, x, y, z, 1.0])


def test_solve3Q3_finds_the_eight_solutions_of_mixed_axis_quadrics():
    base = np.array([[1, 0, 0, 0, 0, 0, 0, 0, 0, -1], [0, 1, 0, 0, 0, 0, 0, 0, 0, -4],
                     [0, 0, 1, 0, 0, 0, 0, 0, 0, -9]], float)
    rng = np.random.default_rng(1)
    for _ in range(20):
        c = rng.uniform(-1, 1, (3, 3)) @ base
        s = poly4.solve3Q3(c)
        assert s.shape == (8, 3) and s.dtype == np.float64
        expected = {(a, b, d) for a in (-1, 1) for b in (-2, 2) for d in (-3, 3)}
        assert {tuple(np.round(v).astype(int)) for v in s} == expected
        assert np.abs(np.abs(s) - [1, 2, 3]).max() < 1e-10
        assert poly4.e3q3Case(c) == 8 or np.linalg.matrix_rank(c[:, [1, 2, 5]]) < 3


@pytest.mark.parametrize("layout", ["rows", "flat", "list", "float32", "int64"])
def test_solve3Q3_takes_what_numpy_users_have(layout):
    c = np.array([[1, 0, 0, 0, 0, 0, 0, 0, 0, -1], [0, 1, 0, 0, 0, 0, 0, 0, 0, -4],
                  [0, 0, 1, 0, 0, 0, 0, 0, 0, -9]])
    given = {"rows": c.astype(float), "flat": c.astype(float).ravel(), "list": c.tolist(),
             "float32": c.astype(np.float32), "int64": c.astype(np.int64)}[layout]
    s = poly4.solve3Q3(given)
    assert s.shape == (8, 3)
    assert poly4.e3q3Case(given) == 7  # A = [0 0 0; 1 0 0; 0 1 0]: pivots y^2 and z^2


def test_no_solution_is_an_empty_array_and_bad_input_is_cv2_error():
    none = np.array([[1, 1, 1, 0, 0, 0, 0, 0, 0, 1], [1, 0, 0, 0, 0, 0, 0, 0, 0, -1], [0, 1, 0, 0, 0, 0, 0, 0, 0, -1]], float)
    s = poly4.solve3Q3(none)
    assert s.shape == (0, 3) and s.dtype == np.float64
    with pytest.raises(cv2.error, match="coefficients must hold 30"):
        poly4.solve3Q3(np.zeros((3, 9)))
    bad = none.copy()
    bad[2, 4] = np.nan
    with pytest.raises(cv2.error, match=r"coefficients\[2\]\[4\] is not finite"):
        poly4.solve3Q3(bad)


def test_solveP3P_finds_the_true_pose_and_every_exact_AP3P_pose():
    for seed in range(200):
        obj, img, rvec, tvec = scene(3, seed)
        n, rs, ts = poly4.solveP3P(obj, img, K, None, poly4.SOLVEPNP_P3P_E3Q3)
        assert n == len(rs) == len(ts) and 1 <= n <= 4
        assert all(r.shape == (3, 1) and r.dtype == np.float64 for r in rs)
        assert min(pose_error(r, t, rvec, tvec) for r, t in zip(rs, ts)) < 1e-8
        m, rc, tc = cv2.solveP3P(obj, img, K, None, cv2.SOLVEPNP_AP3P)
        for r, t in zip(rc, tc):
            proj, _ = cv2.projectPoints(obj, r, t, K, None)
            depth = (cv2.Rodrigues(r)[0] @ obj.T + t).T[:, 2]
            if np.abs(proj.reshape(-1, 2) - img).max() < 1e-6 and (depth > 0).all():
                assert min(pose_error(r2, t2, r.ravel(), t.ravel()) for r2, t2 in zip(rs, ts)) < 1e-6


def test_the_flag_through_solvePnP_generic_ransac_and_patch_cv2():
    obj, img, rvec, tvec = scene(4, 3)
    ok, r, t = poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_P3P_E3Q3)
    assert ok and pose_error(r, t, rvec, tvec) < 1e-8
    n, rs, ts, err = poly4.solvePnPGeneric(obj[:3], img[:3], K, None, flags=poly4.SOLVEPNP_P3P_E3Q3)
    assert n >= 1 and err.shape == (n, 1)
    obj, img, rvec, tvec = scene(30, 4, noise=0.5)
    img[:6] = np.random.default_rng(0).uniform(0, 640, (6, 2))
    ok, r, t, inliers = poly4.solvePnPRansac(obj, img, K, None, flags=poly4.SOLVEPNP_P3P_E3Q3)
    assert ok and len(inliers) >= 22 and pose_error(r, t, rvec, tvec) < 0.02
    poly4.patch_cv2()
    try:
        obj, img, rvec, tvec = scene(3, 5)
        n, rs, ts = cv2.solveP3P(obj, img, K, None, cv2.SOLVEPNP_P3P_E3Q3)
        assert n >= 1 and min(pose_error(r, t, rvec, tvec) for r, t in zip(rs, ts)) < 1e-8
        assert cv2.solveP3P(obj, img, K, None, cv2.SOLVEPNP_AP3P)[0] >= 1  # other flags: cv2's own
    finally:
        poly4.unpatch_cv2()
    assert not hasattr(cv2, "SOLVEPNP_P3P_E3Q3")


def test_solveP3P_errors_and_degenerate_input_as_cv2():
    obj, img, _, _ = scene(3, 6)
    with pytest.raises(cv2.error, match="must hold 3 or 4 points"):
        poly4.solveP3P(np.vstack([obj, obj]), np.vstack([img, img]), K, None, poly4.SOLVEPNP_P3P_E3Q3)
    collinear = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], float)
    assert poly4.solveP3P(collinear, img, K, None, poly4.SOLVEPNP_P3P_E3Q3) == (0, (), ())
    bad = obj.copy()
    bad[1, 1] = np.inf
    with pytest.raises(cv2.error, match="objectPoints"):
        poly4.solveP3P(bad, img, K, None, poly4.SOLVEPNP_P3P_E3Q3)


def test_the_batches_agree_with_the_single_calls():
    rng = np.random.default_rng(3)
    c = rng.uniform(-1, 1, (50, 30))
    total, solutions, counts = poly4.solve3Q3Batch(c)
    assert solutions.shape == (50, 24) and counts.shape == (50, 1) and counts.dtype == np.int32
    assert total == counts.sum()
    for r in range(50):
        single = poly4.solve3Q3(c[r].reshape(3, 10))
        assert counts[r, 0] == len(single)
        assert np.allclose(solutions[r, :3 * len(single)].reshape(-1, 3), single, rtol=1e-9, atol=1e-12)
    objects, rays = [], []
    for seed in range(20):
        obj, img, _, _ = scene(3, seed)
        objects.append(obj.ravel())
        rays.append(np.hstack([np.linalg.solve(K, np.append(p, 1)) for p in img]))
    total, poses, counts = poly4.solveP3PBatch(np.array(objects), np.array(rays))
    assert poses.shape == (20, 48) and total == counts.sum() and (counts >= 1).all()
    with pytest.raises(cv2.error, match="30 numbers per row"):
        poly4.solve3Q3Batch(np.zeros((2, 29)))
