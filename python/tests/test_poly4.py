"""poly4 from Python: Example 3.8, every input layout cv2 takes, patch_cv2, bad inputs, threads."""
import concurrent.futures

import cv2
import numpy as np
import pytest

import poly4

K = np.array([[800.0, 0, 320], [0, 800.0, 240], [0, 0, 1]])


def make_case(n=4, seed=0, planar=False):
    rng = np.random.default_rng(seed)
    obj = rng.uniform(-1, 1, (n, 3))
    if planar:
        obj[:, 2] = 0
    rvec = rng.uniform(-1, 1, (3, 1))
    tvec = np.array([[rng.uniform(-0.5, 0.5)], [rng.uniform(-0.5, 0.5)], [rng.uniform(4, 8)]])
    img, _ = cv2.projectPoints(obj, rvec, tvec, K, None)
    return obj, img.reshape(-1, 2), rvec, tvec


def pose_error(rvec, tvec, rtrue, ttrue):
    return max(np.linalg.norm(np.asarray(rvec, float).ravel() - rtrue.ravel()),
               np.linalg.norm(np.asarray(tvec, float).ravel() - ttrue.ravel()))


def test_example_38():
    # P = (0,0,0) (1,0,0) (1,1,0) (0,0,3); the depths along L_3 are 1, 5/3, 4/3, 3 (Lehavi-Osserman)
    P = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 3]], float)
    L = np.array([[2, 1, 1], [17, 9, 13], [11, 12, 15], [8, -11, 16]], float)
    count, X, E, valid = poly4.solveP4PBatch(P.reshape(1, 12), L.reshape(1, 12))
    assert count == 1 and valid.shape == (1, 1) and valid[0, 0]
    u3 = L[3] / np.linalg.norm(L[3])
    depths = X.reshape(4, 3) @ u3
    np.testing.assert_allclose(depths, [1, 5 / 3, 4 / 3, 3], rtol=0, atol=1e-12)
    assert E[0, 0] < 1e-14
    # the same through solvePnP: the camera points are R P + t
    ok, rvec, tvec = poly4.solvePnP(P, L[:, :2] / L[:, 2:], np.eye(3), None, flags=poly4.SOLVEPNP_POLY4)
    assert ok
    R, _ = cv2.Rodrigues(rvec)
    np.testing.assert_allclose((R @ P.T + tvec).T, X.reshape(4, 3), atol=1e-9)


def layouts(a):
    """The layouts cv2.solvePnP takes for an (N, k) point array."""
    n, k = a.shape
    rev = np.ascontiguousarray(a[::-1])[::-1]  # a reversed view of a reversed copy: negative strides
    wide = np.zeros((n, 2 * k))
    wide[:, ::2] = a  # a non-contiguous view
    return {
        "Nxk": a, "Nx1xk": a.reshape(n, 1, k), "1xNxk": a.reshape(1, n, k), "list": a.tolist(),
        "reversed_view": rev, "strided_view": wide[:, ::2],
    }


@pytest.mark.parametrize("layout", ["Nxk", "Nx1xk", "1xNxk", "list", "reversed_view", "strided_view"])
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_layouts_and_dtypes_match_cv2(layout, dtype):
    obj, img, rtrue, ttrue = make_case(4, seed=3)
    o = layouts(obj.astype(dtype))[layout]
    i = layouts(img.astype(dtype))[layout]
    ours = poly4.solvePnP(o, i, K.astype(dtype), None, flags=poly4.SOLVEPNP_POLY4)
    ref = cv2.solvePnP(o if layout != "list" else np.array(o), i if layout != "list" else np.array(i),
                       K.astype(dtype), None, flags=cv2.SOLVEPNP_AP3P)
    assert type(ours[0]) is type(ref[0]) and ours[0]
    for a, b in zip(ours[1:], ref[1:]):
        assert type(a) is type(b) and a.shape == b.shape == (3, 1) and a.dtype == b.dtype
    # perfect data: float64 is exact; float32 storage rounds the image points by ~1e-5 px
    tol = 1e-6 if dtype == np.float64 else 1e-4
    assert pose_error(ours[1], ours[2], rtrue, ttrue) < tol


@pytest.mark.parametrize("ncoef", [0, 4, 5, 8, 12, 14, None])
def test_distortion_coefficient_counts(ncoef):
    obj, _, rtrue, ttrue = make_case(6, seed=5)
    if ncoef is None:
        dist = None
    else:
        dist = np.zeros(ncoef)
        dist[: min(ncoef, 5)] = [0.05, -0.02, 1e-3, -1e-3, 0.01][: min(ncoef, 5)]
    img, _ = cv2.projectPoints(obj, rtrue, ttrue, K, dist)
    ok, rvec, tvec = poly4.solvePnP(obj, img, K, dist, flags=poly4.SOLVEPNP_POLY4)
    assert ok and pose_error(rvec, tvec, rtrue, ttrue) < 1e-6


def test_preallocated_outputs_keep_their_dtype():
    obj, img, rtrue, ttrue = make_case(4, seed=1)
    rv = np.zeros((3, 1), np.float32)
    tv = np.zeros((3, 1), np.float32)
    ok, r, t = poly4.solvePnP(obj, img, K, None, rv, tv, flags=poly4.SOLVEPNP_POLY4)
    assert ok and r is rv and t is tv and r.dtype == np.float32
    assert pose_error(r, t, rtrue, ttrue) < 1e-5


def test_extrinsic_guess():
    obj, img, rtrue, ttrue = make_case(8, seed=2)
    ok, r, t = poly4.solvePnP(obj, img, K, None, rtrue + 0.05, ttrue + 0.1, True, poly4.SOLVEPNP_POLY4)
    assert ok and pose_error(r, t, rtrue, ttrue) < 1e-6


def test_generic_returns_cv2_kinds():
    obj, img, rtrue, ttrue = make_case(4, seed=4)
    n, rvecs, tvecs, err = poly4.solvePnPGeneric(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4)
    rn, rr, rt, re = cv2.solvePnPGeneric(obj, img, K, None, flags=cv2.SOLVEPNP_AP3P)
    assert isinstance(n, int) and n >= 1
    assert type(rvecs) is type(rr) is tuple and len(rvecs) == len(tvecs) == n
    assert all(r.shape == (3, 1) and r.dtype == np.float64 for r in rvecs + tvecs)
    assert err.shape == (n, 1) and err.dtype == re.dtype == np.float64
    assert np.all(np.diff(err.ravel()) >= 0)
    assert pose_error(rvecs[0], tvecs[0], rtrue, ttrue) < 1e-6


def test_refine_ceres_matches_refine_lm():
    obj, img, rtrue, ttrue = make_case(10, seed=6)
    img = img + np.random.default_rng(0).normal(0, 0.5, img.shape)
    r0, t0 = rtrue + 0.02, ttrue + 0.05
    r1, t1 = poly4.solvePnPRefineCeres(obj, img, K, None, r0.copy(), t0.copy(),
                                       (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 50, 1e-12))
    r2, t2 = cv2.solvePnPRefineLM(obj, img, K, None, r0.copy(), t0.copy(),
                                  (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 50, 1e-12))
    assert pose_error(r1, t1, r2, t2) < 1e-6


def test_batch_is_vectorized_over_many_tuples():
    rng = np.random.default_rng(7)
    P = rng.uniform(-1, 1, (1000, 4, 3))
    X = P + np.array([0, 0, 6.0])
    L = X / X[:, :, 2:]
    count, Xout, E, valid = poly4.solveP4PBatch(P, L)
    assert Xout.shape == (1000, 12) and E.shape == (1000, 1) and valid.dtype == bool
    assert count == valid.sum() > 990
    ok = valid[:, 0]
    np.testing.assert_allclose(Xout[ok].reshape(-1, 4, 3), X[ok], atol=1e-8)


def test_batch_path_is_forced_and_restored():
    saved = poly4.getRequestedP4PBatchPath()  # AUTO unless POLY4_BATCH_PATH forced one
    try:
        poly4.setP4PBatchPath(poly4.P4P_BATCH_SCALAR)
        assert poly4.getRequestedP4PBatchPath() == poly4.P4P_BATCH_SCALAR
        assert poly4.getP4PBatchPath() == poly4.P4P_BATCH_SCALAR
    finally:
        poly4.setP4PBatchPath(saved)
    assert poly4.getRequestedP4PBatchPath() == saved
    assert poly4.getP4PBatchPath() != poly4.P4P_BATCH_AUTO


def test_small_batches_take_a_4_lane_path_under_auto():
    saved = poly4.getRequestedP4PBatchPath()
    try:
        poly4.setP4PBatchPath(poly4.P4P_BATCH_AUTO)
        if poly4.isP4PBatchPathSupported(poly4.P4P_BATCH_AVX512):
            assert poly4.getP4PBatchPath(batchSize=4) == poly4.P4P_BATCH_AVX512_256
            assert poly4.getP4PBatchPath(5) == poly4.P4P_BATCH_AVX512
        assert poly4.getP4PBatchPath() == poly4.getP4PBatchPath(1 << 20)
        with pytest.raises(cv2.error, match="batchSize must be >= 0"):
            poly4.getP4PBatchPath(-1)
    finally:
        poly4.setP4PBatchPath(saved)


def test_batch_outputs_are_fresh_arrays_of_the_documented_shapes():
    rng = np.random.default_rng(9)
    P = rng.uniform(-1, 1, (5, 4, 3))
    L = (P + np.array([0, 0, 6.0]))
    L = L / L[:, :, 2:]
    for n in (0, 1, 5):
        for S in (1, 3):
            count, X, E, valid = poly4.solveP4PBatch(P[:n], L[:n], S)
            assert X.shape == (n, 12 * S) and E.shape == (n, S) and valid.shape == (n, S)
            assert X.dtype == np.float64 and E.dtype == np.float64 and valid.dtype == bool
            assert X.flags["C_CONTIGUOUS"] and X.flags["WRITEABLE"] and X.flags["OWNDATA"]
            assert count == valid.sum()
    # the C++ call writes straight into the returned arrays: each call gets its own
    _, X1, E1, V1 = poly4.solveP4PBatch(P, L, 3)
    X1_before = X1.copy()
    _, X2, E2, V2 = poly4.solveP4PBatch(P[::-1].copy(), L[::-1].copy(), 3)
    assert not np.shares_memory(X1, X2) and not np.shares_memory(E1, E2) and not np.shares_memory(V1, V2)
    np.testing.assert_array_equal(X1, X1_before)
    np.testing.assert_array_equal(X2[valid_rows := V2[:, 0]], X1[::-1][valid_rows])
    # an out-of-range solution count is the C++ error, whatever its size
    for S in (0, 17, -5, 10**9):
        with pytest.raises(cv2.error, match="solutionsPerTuple must be in 1..16"):
            poly4.solveP4PBatch(P, L, S)


def test_batch_poses_recover_the_pose_of_each_tuple():
    rng = np.random.default_rng(10)
    n = 37
    P = rng.uniform(-1, 1, (n, 4, 3))
    rvecs = rng.uniform(-2, 2, (n, 3))
    tvecs = np.column_stack([rng.uniform(-1, 1, (n, 2)), rng.uniform(4, 8, n)])
    Rs = np.array([cv2.Rodrigues(r)[0] for r in rvecs])
    X = np.einsum("nab,nib->nia", Rs, P) + tvecs[:, None, :]
    L = X / X[:, :, 2:]
    count, Xout, E, valid = poly4.solveP4PBatch(P, L, 2)
    found, poses, ok = poly4.p4pBatchPoses(P, Xout)
    assert poses.shape == (n, 24) and ok.shape == (n, 2) and ok.dtype == bool
    assert found == ok.sum() and np.array_equal(ok, valid)
    best = poses[:, :12]  # the best solution of each tuple is the exact one on noise-free data
    assert ok[:, 0].all()
    np.testing.assert_allclose(best[:, :9].reshape(n, 3, 3), Rs, atol=1e-9)
    np.testing.assert_allclose(best[:, 9:], tvecs, atol=1e-8)
    assert (poses[~ok.repeat(12, axis=1)] == 0).all()
    # the same from (N, 4, 3) camera points of the best solution, and from float32
    np.testing.assert_array_equal(poly4.p4pBatchPoses(P, Xout[:, :12].reshape(n, 4, 3))[1], best)
    np.testing.assert_allclose(poly4.p4pBatchPoses(P.astype(np.float32), Xout[:, :12])[1][:, 9:], tvecs, atol=1e-5)
    with pytest.raises(cv2.error, match="cameraPoints must be N x 12S"):
        poly4.p4pBatchPoses(P, Xout[:5])
    with pytest.raises(cv2.error, match="NaN or Inf in 4-tuple 3"):
        bad = Xout.copy()
        bad[3, 1] = np.nan
        poly4.p4pBatchPoses(P, bad)


def test_other_flags_reach_cv2_unchanged():
    obj, img, _, _ = make_case(6, seed=8)
    for flag in (cv2.SOLVEPNP_ITERATIVE, cv2.SOLVEPNP_EPNP, cv2.SOLVEPNP_SQPNP):
        a = poly4.solvePnP(obj, img, K, None, flags=flag)
        b = cv2.solvePnP(obj, img, K, None, flags=flag)
        assert a[0] == b[0] and np.array_equal(a[1], b[1]) and np.array_equal(a[2], b[2])
    with pytest.raises(cv2.error) as ours:
        poly4.solvePnP(obj[:3], img[:3], K, None, flags=cv2.SOLVEPNP_EPNP)
    with pytest.raises(cv2.error) as theirs:
        cv2.solvePnP(obj[:3], img[:3], K, None, flags=cv2.SOLVEPNP_EPNP)
    assert str(ours.value) == str(theirs.value)
    a = poly4.solvePnPRansac(obj, img, K, None, flags=cv2.SOLVEPNP_EPNP)
    b = cv2.solvePnPRansac(obj, img, K, None, flags=cv2.SOLVEPNP_EPNP)
    assert a[0] == b[0] and np.array_equal(a[3], b[3])


def test_patch_and_unpatch_cv2():
    originals = (cv2.solvePnP, cv2.solvePnPGeneric, cv2.solvePnPRansac)
    obj, img, rtrue, ttrue = make_case(4, seed=9)
    before = cv2.solvePnP(obj, img, K, None, flags=cv2.SOLVEPNP_AP3P)
    try:
        poly4.patch_cv2()
        poly4.patch_cv2()  # harmless twice
        assert cv2.SOLVEPNP_POLY4 == poly4.SOLVEPNP_POLY4
        ok, r, t = cv2.solvePnP(obj, img, K, None, flags=cv2.SOLVEPNP_POLY4)
        assert ok and pose_error(r, t, rtrue, ttrue) < 1e-6
        n, rs, ts, e = cv2.solvePnPGeneric(obj, img, K, None, flags=cv2.SOLVEPNP_POLY4)
        assert n >= 1
        after = cv2.solvePnP(obj, img, K, None, flags=cv2.SOLVEPNP_AP3P)
        assert all(np.array_equal(x, y) for x, y in zip(before[1:], after[1:]))
        ok, r, t, inl = cv2.solvePnPRansac(obj, img, K, None, reprojectionError=1.0, flags=cv2.SOLVEPNP_POLY4)
        assert ok and pose_error(r, t, rtrue, ttrue) < 1e-6 and inl.dtype == np.int32 and len(inl) == 4
        usac = cv2.solvePnPRansac(obj, img, K, None, params=cv2.UsacParams())  # cv2's own overload
        assert len(usac) == 5
    finally:
        poly4.unpatch_cv2()
    assert (cv2.solvePnP, cv2.solvePnPGeneric, cv2.solvePnPRansac) == originals
    assert not hasattr(cv2, "SOLVEPNP_POLY4")
    poly4.unpatch_cv2()  # harmless when not patched


BAD = {
    "too few points": (lambda o, i: (o[:3], i[:3], K, None), "at least 4 point correspondences"),
    "mismatched counts": (lambda o, i: (o, i[:4], K, None), "same number of points"),
    "NaN": (lambda o, i: (np.where(np.arange(o.size).reshape(o.shape) == 4, np.nan, o), i, K, None), "NaN or Inf"),
    "Inf": (lambda o, i: (o, np.where(np.arange(i.size).reshape(i.shape) == 1, np.inf, i), K, None), "NaN or Inf"),
    "int points": (lambda o, i: (o.astype(np.int32), i, K, None), "must be of type CV_32F or CV_64F"),
    "string": (lambda o, i: ("points", i, K, None), "not a string"),
    "None objectPoints": (lambda o, i: (None, i, K, None), "objectPoints is None"),
    "None cameraMatrix": (lambda o, i: (o, i, None, None), "cameraMatrix is None"),
    "wrong shape": (lambda o, i: (o[:, :2], i, K, None), "objectPoints must be an Nx3"),
    "bad camera": (lambda o, i: (o, i, np.eye(2), None), "cameraMatrix must be a 3x3"),
    "bad distortion": (lambda o, i: (o, i, K, np.zeros(3)), "distCoeffs must be empty or a vector of 4, 5, 8, 12 or 14"),
    # (cv2 casts 64-bit integers to int32, and refuses integer points)
    "int64 points": (lambda o, i: (o.astype(np.int64), i, K, None), "must be of type CV_32F or CV_64F"),
    "float16 points": (lambda o, i: (o.astype(np.float16), i, K, None), "must be of type CV_32F or CV_64F"),
}


@pytest.mark.parametrize("dtype", [np.int64, np.int32, np.uint8, np.float32])
def test_camera_matrix_of_any_numeric_dtype_as_cv2_reads_it(dtype):
    # np.array([[800, 0, 320], ...]) is int64: cv2 takes it, and so does poly4, with the float64 result
    obj, img, rtrue, ttrue = make_case(6, seed=12)
    Ki = np.array([[800, 0, 200], [0, 800, 240], [0, 0, 1]]).astype(dtype)
    img = cv2.projectPoints(obj, rtrue, ttrue, Ki.astype(float), None)[0].reshape(-1, 2)
    ok, r, t = poly4.solvePnP(obj, img, Ki, None, flags=poly4.SOLVEPNP_POLY4)
    ok64, r64, t64 = poly4.solvePnP(obj, img, Ki.astype(np.float64), None, flags=poly4.SOLVEPNP_POLY4)
    assert ok and ok64 and np.array_equal(r, r64) and np.array_equal(t, t64)
    assert pose_error(r, t, rtrue, ttrue) < 1e-6
    assert cv2.solvePnP(obj, img, Ki, None)[0]  # cv2 takes it too


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_raises_cv2_error(case):
    obj, img, _, _ = make_case(6, seed=10)
    make, needle = BAD[case]
    with pytest.raises(cv2.error) as e:
        poly4.solvePnP(*make(obj, img), flags=poly4.SOLVEPNP_POLY4)
    assert needle in str(e.value)
    assert isinstance(e.value.code, int)


def test_degenerate_input_returns_false():
    obj = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], float)  # collinear
    img = np.array([[100, 100], [200, 100], [300, 100], [400, 100]], float)
    ok, r, t = poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4)
    assert ok is False


def test_threads_get_correct_results():
    cases = [make_case(4 + k % 5, seed=100 + k) for k in range(64)]

    def solve(c):
        obj, img, rtrue, ttrue = c
        ok, r, t = poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4)
        return ok and pose_error(r, t, rtrue, ttrue) < 1e-6

    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(solve, cases * 4))
    assert all(results)


def test_docstrings_read_like_cv2():
    assert poly4.solvePnP.__doc__.startswith("solvePnP(objectPoints, imagePoints, cameraMatrix, distCoeffs[, rvec")
    assert "-> retval, rvecs, tvecs, reprojectionError" in poly4.solvePnPGeneric.__doc__


# Regressions of the hardening probe: arguments cv2 would refuse with cv2.error (or TypeError) came
# out as ValueError, and some arrays were misread.
@pytest.mark.parametrize("kwargs, needle", [
    ({"criteria": (3, 20)}, "criteria"),
    ({"criteria": "abc"}, "criteria"),
    ({"loss": "huber"}, "loss"),
    ({"lossScale": "x"}, "lossScale"),
])
def test_refine_arguments_raise_cv2_error(kwargs, needle):
    obj, img, rtrue, ttrue = make_case(8, seed=41)
    with pytest.raises(cv2.error, match=needle):
        poly4.solvePnPRefineCeres(obj, img, K, None, rtrue.reshape(3, 1).copy(), ttrue.reshape(3, 1).copy(), **kwargs)


def test_guess_flag_array_and_read_only_outputs_raise_cv2_error():
    obj, img, rtrue, ttrue = make_case(8, seed=42)
    with pytest.raises(cv2.error, match="useExtrinsicGuess"):
        poly4.solvePnP(obj, img, K, None, useExtrinsicGuess=np.array([1, 0]), flags=poly4.SOLVEPNP_POLY4)
    r = np.zeros((3, 1))
    r.setflags(write=False)
    with pytest.raises(cv2.error, match="read-only"):
        poly4.solvePnP(obj, img, K, None, rvec=r, tvec=np.zeros((3, 1)), flags=poly4.SOLVEPNP_POLY4)


def test_byte_swapped_arrays_are_read_as_numbers():
    obj, img, rtrue, ttrue = make_case(8, seed=43)
    ok, r, t = poly4.solvePnP(obj.astype(">f8"), img.astype(">f8"), K.astype(">f8"), None, flags=poly4.SOLVEPNP_POLY4)
    assert ok and pose_error(r, t, rtrue, ttrue) < 1e-6


def test_too_many_channels_is_named():
    obj, img, _, _ = make_case(8, seed=44)
    with pytest.raises(cv2.error, match="channels"):
        poly4.solvePnP(np.zeros((1, 1, 600)), img, K, None, flags=poly4.SOLVEPNP_POLY4)


# OpenCV's Python regressions of solvePnPGeneric (test_solvepnp.py of calib3d / geometry: issues 16040
# and 16049), with POLY4 beside cv2's default method: an empty reprojectionError given as input, and the
# reprojection error returned as the 1x1 CV_32F array cv2 returns
def _square_from_16040(nested):
    obj = np.array([[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]], dtype=np.float32)
    img = np.array([[700, 400], [700, 600], [900, 600], [900, 400]], dtype=np.float32)
    K = np.array([[712.0634, 0, 800], [0, 712.540, 500], [0, 0, 1]], dtype=np.float32)
    dist = np.array([[0, 0, 0, 0]], dtype=np.float32)
    return obj, img.reshape(1, 4, 2) if nested else img, K, dist


@pytest.mark.parametrize("nested", [False, True])
@pytest.mark.parametrize("flags", [cv2.SOLVEPNP_ITERATIVE, poly4.SOLVEPNP_POLY4])
def test_regression_16040_reprojection_error_given_empty(nested, flags):
    obj, img, K, dist = _square_from_16040(nested)
    x, r, t, e = poly4.solvePnPGeneric(obj, img, K, dist, reprojectionError=np.array([], dtype=np.float32),
                                       flags=flags)
    cx, cr, ct, ce = cv2.solvePnPGeneric(obj, img, K, dist, reprojectionError=np.array([], dtype=np.float32))
    assert x >= 1 and len(r) == x and len(t) == x
    assert e.dtype == ce.dtype and e.shape == (x, 1)


@pytest.mark.parametrize("flags", [cv2.SOLVEPNP_ITERATIVE, poly4.SOLVEPNP_POLY4])
def test_regression_16049_reprojection_error_output(flags):
    obj, img, K, dist = _square_from_16040(True)
    x, r, t, e = poly4.solvePnPGeneric(obj, img, K, dist, flags=flags)
    cx, cr, ct, ce = cv2.solvePnPGeneric(obj, img, K, dist)
    assert x == cx == 1
    assert cv2.utils.dumpInputArray(e) == cv2.utils.dumpInputArray(ce)
    assert cv2.utils.dumpInputArray(e) == ("InputArray: empty()=false kind=0x00010000 flags=0x01010000 total(-1)=1 "
                                           "dims(-1)=2 size(-1)=1x1 type(-1)=CV_32FC1")


def test_a_failed_solve_returns_what_cv2_returns():
    # collinear points: no pose. cv2.solvePnP writes rvec and tvec only when it finds a pose, and
    # returns them as given otherwise: None when not given (cv2 4.6's SOLVEPNP_P3P shows it on these
    # points; 5.x's P3P returns a pose for them)
    obj = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], float)
    img = np.array([[0, 0], [1, 1], [2, 2], [3, 3]], float)
    assert poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4) == (False, None, None)
    rv, tv = np.zeros((3, 1)), np.zeros((3, 1))
    ok, r, t = poly4.solvePnP(obj, img, K, None, rv, tv, flags=poly4.SOLVEPNP_POLY4)
    assert ok is False and r is rv and t is tv
