"""The drop-in matrix (dropin_matrix.py) against the truth: every output array of every function, its
dtype and shape as cv2 returns them, and its values. The same run compared across stacks is
python/ci/pip_stack.sh's."""
import cv2
import numpy as np
import pytest

import dropin_matrix as dm
import poly4


@pytest.fixture(scope="module")
def matrix():
    scenes, batch = dm.make_scenes()
    return scenes, batch, dm.run(scenes, batch)


def column3(a, dtype=np.float64):
    return isinstance(a, np.ndarray) and a.dtype == dtype and a.shape == (3, 1)


def rms(s, r, t):
    img = cv2.projectPoints(s["obj"], r, t, s["K"], s["dist"])[0].reshape(-1, 2)
    return np.sqrt(np.mean(np.sum((img - s["img"]) ** 2, axis=1)))


@pytest.mark.parametrize("flag", sorted(dm.FLAGS))
@pytest.mark.parametrize("name", ["nonplanar6", "nonplanar4", "planar8", "distorted8", "square"])
def test_solvepnp_exact_data_gives_the_true_pose(matrix, flag, name):
    scenes, _, out = matrix
    key = "solvePnP/%s/%s" % (flag, name)
    assert out[key + "/ok"]
    assert column3(out[key + "/rvec"]) and column3(out[key + "/tvec"])
    rot, trans = dm.pose_error(out, key, scenes[name])
    assert rot < 1e-6 and trans < 1e-9, (rot, trans)


def test_solvepnp_layouts_guess_and_preallocated_outputs(matrix):
    scenes, _, out = matrix
    s = scenes["distorted8"]
    rot, trans = dm.pose_error(out, "solvePnP/POLY4/float32_layouts", s)
    assert rot < 1e-2 and trans < 1e-4, (rot, trans)  # the inputs rounded to float32
    rot, trans = dm.pose_error(out, "solvePnP/POLY4/guess", s)
    assert column3(out["solvePnP/POLY4/guess/rvec"]) and rot < 1e-6 and trans < 1e-9
    # cv2's convention: a preallocated float32 array is written in place and keeps its shape
    assert out["solvePnP/POLY4/preallocated/in_place"]
    assert column3(out["solvePnP/POLY4/preallocated/rvec"], np.float32)
    assert out["solvePnP/POLY4/preallocated/tvec"].shape == (1, 3)
    rot, trans = dm.pose_error(out, "solvePnP/POLY4/preallocated", s)
    assert rot < 1e-3 and trans < 1e-6


@pytest.mark.parametrize("flag", sorted(dm.FLAGS))
@pytest.mark.parametrize("name", ["nonplanar6", "nonplanar4", "planar8", "square"])
def test_generic_every_pose_and_error(matrix, flag, name):
    scenes, _, out = matrix
    s, key = scenes[name], "solvePnPGeneric/%s/%s" % (flag, name)
    n, errs = int(out[key + "/n"]), out[key + "/reprojectionError"]
    assert 1 <= n <= 4
    assert errs.dtype == np.float64 and errs.shape == (n, 1)  # cv2's (n, 1) float64
    assert np.all(np.diff(errs.ravel()) >= 0)  # best first
    rot, trans = dm.pose_error(out, key + "/0", s)
    assert rot < 1e-6 and trans < 1e-9, (rot, trans)
    for i in range(n):
        r, t = out["%s/%d/rvec" % (key, i)], out["%s/%d/tvec" % (key, i)]
        assert column3(r) and column3(t)
        R, _ = cv2.Rodrigues(r)
        assert np.all((s["obj"] @ R.T + t.ravel())[:, 2] > 0)  # every point in front of the camera
        assert errs[i, 0] == pytest.approx(rms(s, r, t), rel=1e-6, abs=1e-9)


def test_ransac_outputs(matrix):
    scenes, _, out = matrix
    s = scenes["ransac200"]
    for key in ("solvePnPRansac/POLY4", "solvePnPRansacStats"):
        inliers = out[key + "/inliers"]
        assert inliers.dtype == np.int32 and inliers.shape == (len(s["inliers"]), 1)
        np.testing.assert_array_equal(inliers.ravel(), s["inliers"])  # exactly the true inliers, in order
        assert column3(out[key + "/rvec"]) and column3(out[key + "/tvec"])
        rot, trans = dm.pose_error(out, key, s)
        assert rot < 0.1 and trans < 1e-3, (key, rot, trans)
    stats = out["solvePnPRansacStats/stats"]
    iterations, drawn, rejected, united, poses, scored, inliers = stats
    assert inliers == len(s["inliers"]) and drawn >= rejected + united and poses >= scored >= 1 and iterations >= 1


@pytest.mark.parametrize("loss", ["TRIVIAL", "HUBER"])
def test_refine_ceres_converges_to_the_truth(matrix, loss):
    scenes, _, out = matrix
    key = "solvePnPRefineCeres/" + loss
    assert column3(out[key + "/rvec"]) and column3(out[key + "/tvec"])
    rot, trans = dm.pose_error(out, key, scenes["distorted8"])
    assert rot < 1e-6 and trans < 1e-9, (rot, trans)


def test_refine_square_tag_pose_moves_towards_the_truth(matrix):
    _, _, out = matrix
    _, _, _, _, r_true, t_true, r0, t0 = dm._tag_case()
    assert out["refineSquareTagPose/ok"]
    r, t = out["refineSquareTagPose/rvec"], out["refineSquareTagPose/tvec"]
    assert column3(r) and column3(t)
    assert dm.rotation_error_deg(r, r_true) < 0.5 * dm.rotation_error_deg(r0, r_true)
    assert np.linalg.norm(t.ravel() - t_true) < 0.5 * np.linalg.norm(t0.ravel() - t_true)


def test_batch_outputs(matrix):
    _, batch, out = matrix
    n = len(batch["poses"])
    X, E, valid = out["solveP4PBatch/cameraPoints"], out["solveP4PBatch/residuals"], out["solveP4PBatch/valid"]
    assert X.shape == (n, 48) and E.shape == (n, 4) and valid.shape == (n, 4) and valid.dtype == np.bool_
    assert X.dtype == np.float64 and E.dtype == np.float64
    assert out["solveP4PBatch/count"] == valid.sum()
    for i in range(n):  # some valid solution of every tuple is its true camera points
        errors = [np.abs(X[i, 12 * s:12 * s + 12] - batch["cameraPoints"][i]).max() for s in range(4) if valid[i, s]]
        assert min(errors) < 1e-8, (i, errors)
    count, T, valid = out["p4pBatchPoses/count"], out["p4pBatchPoses/poses"], out["p4pBatchPoses/valid"]
    assert T.shape == (n, 12) and valid.shape == (n, 1) and valid.all() and count == n
    np.testing.assert_allclose(T, batch["poses"], rtol=0, atol=1e-9)


def test_compare_finds_a_changed_output(matrix):
    # the cross-stack check is only as good as compare(): it must see one element changed
    _, _, out = matrix
    changed = {k: np.array(v, copy=True) for k, v in out.items()}
    changed["solvePnPRansac/POLY4/tvec"][2, 0] += 1e-9
    changed["solveP4PBatch/valid"][0, 0] = not changed["solveP4PBatch/valid"][0, 0]
    assert dm.compare(out, out) == []
    assert len(dm.compare(out, changed)) == 2


def test_version():
    assert isinstance(poly4.__version__, str) and poly4.__version__.count(".") == 2
