"""Generated inputs (hypothesis): whatever arrays, dtypes, shapes and values come in, poly4's pose
functions either raise cv2.error or return finite results with the documented shapes, and
solvePnP and solvePnPGeneric agree on whether a pose exists."""
import cv2
import numpy as np
import pytest

import poly4

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402
from hypothesis.extra import numpy as hnp  # noqa: E402

values = st.one_of(st.floats(-10, 10), st.sampled_from([0.0, -0.0, np.nan, np.inf, -np.inf, 5e-324, 1e308, 1e-308]))
dtypes = st.sampled_from([np.float64, np.float32, np.int32, np.uint8, np.float16])


@st.composite
def points(draw, dims):
    n = draw(st.integers(0, 12))
    shape = draw(st.sampled_from([(n, dims), (n, 1, dims), (1, n, dims), (n * dims,), (dims, n)]))
    array = draw(hnp.arrays(np.float64, shape, elements=values))
    with np.errstate(all="ignore"):  # NaN and 1e308 into int32 or float16: whatever the cast makes
        return array.astype(draw(dtypes))


@st.composite
def scenes(draw):
    """mostly well-formed scenes with some noise, sometimes anything at all"""
    if draw(st.booleans()):
        return draw(points(3)), draw(points(2)), np.eye(3) * 500 + np.diag([0, 0, -499])
    n = draw(st.integers(4, 12))
    obj = draw(hnp.arrays(np.float64, (n, 3), elements=st.floats(-1, 1)))
    rvec = np.array(draw(st.lists(st.floats(-3, 3), min_size=3, max_size=3)))
    tvec = np.array([0.0, 0.0, draw(st.floats(3, 10))])
    K = np.array([[500.0, 0, 320], [0, 500, 240], [0, 0, 1]])
    img, _ = cv2.projectPoints(obj, rvec, tvec, K, None)
    img = img.reshape(-1, 2) + draw(hnp.arrays(np.float64, (n, 2), elements=st.floats(-1, 1)))
    return obj, img, K


common = settings(max_examples=300, deadline=None, suppress_health_check=list(HealthCheck))


@common
@given(scenes())
def test_solvepnp_and_generic_raise_cv2_error_or_agree(scene):
    obj, img, K = scene
    try:
        ok, rvec, tvec = poly4.solvePnP(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4)
    except cv2.error:
        with pytest.raises(cv2.error):
            poly4.solvePnPGeneric(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4)
        return
    n, rvecs, tvecs, errors = poly4.solvePnPGeneric(obj, img, K, None, flags=poly4.SOLVEPNP_POLY4)
    assert ok == (n > 0)
    if ok:
        assert rvec.shape == (3, 1) and tvec.shape == (3, 1)
        assert np.isfinite(rvec).all() and np.isfinite(tvec).all()
    assert len(rvecs) == len(tvecs) == n
    assert np.isfinite(errors).all() and np.all(np.diff(errors.ravel()) >= 0)


@common
@given(scenes(), st.integers(-3, 3), st.sampled_from([1, 2, 3]), st.integers(-2, 50), values)
def test_refine_raises_cv2_error_or_returns_a_finite_pose(scene, loss, kind, count, eps):
    obj, img, K = scene
    rvec, tvec = np.array([0.1, -0.2, 0.3]), np.array([0.0, 0.0, 5.0])
    try:
        r, t = poly4.solvePnPRefineCeres(obj, img, K, None, rvec, tvec, (kind, count, eps), loss)
    except cv2.error:
        return
    assert np.isfinite(r).all() and np.isfinite(t).all()


@common
@given(scenes(), st.integers(-5, 400), values, values)
def test_ransac_raises_cv2_error_or_returns_valid_inliers(scene, iterations, threshold, confidence):
    obj, img, K = scene
    try:
        ok, rvec, tvec, inliers = poly4.solvePnPRansac(obj, img, K, None, iterationsCount=iterations,
                                                       reprojectionError=threshold, confidence=confidence,
                                                       flags=poly4.SOLVEPNP_POLY4)
    except cv2.error:
        return
    if ok:
        assert np.isfinite(rvec).all() and np.isfinite(tvec).all()
        idx = inliers.ravel()
        assert inliers.dtype == np.int32 and len(idx) >= 4 and np.all(np.diff(idx) > 0) and idx.max() < len(obj)
