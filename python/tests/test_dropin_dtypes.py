"""The drop-in for every argument type: each pose function's points, camera matrix and distortion in
every numpy dtype and layout, passed to cv2 and to poly4 side by side. Where cv2 takes an argument
poly4 takes it and finds the same pose; where cv2 raises cv2.error so does poly4. Except where cv2
is not consistent with itself (expected_outcome): cv2.solvePnPRansac refuses an integer camera matrix
or distortion that cv2.solvePnP takes (its scoring calls projectPoints, which wants floats), cv2 4.6
refuses float16 ones that 4.14 and 5.1 take, and cv2 5 takes bool ones that cv2 4 refuses: poly4
takes the first two everywhere and refuses bool."""
import cv2
import numpy as np
import pytest

import poly4

DTYPES = [np.float64, np.float32, np.float16, np.int64, np.int32, np.int16, np.uint16, np.int8, np.uint8, np.bool_]
K = np.array([[100.0, 0, 60], [0, 100, 50], [0, 0, 1]])  # small enough for int8
DIST = np.array([0.01, -0.02, 0.0, 0.0, 0.0])


def scene():
    """integer-valued object points (so that every dtype holds them), their exact images"""
    obj = np.array([[0, 0, 0], [4, 0, 0], [4, 3, 0], [0, 3, 1], [2, 1, 2], [1, 2, 1]], dtype=np.float64)
    rvec, tvec = np.array([0.1, -0.2, 0.05]), np.array([-1.5, -1.0, 10.0])
    img, _ = cv2.projectPoints(obj, rvec, tvec, K, DIST)
    return obj, img.reshape(-1, 2), rvec, tvec


def outcome(call):
    """("error", None) or ("ok", (retval, rvec, tvec))"""
    try:
        return "ok", call()
    except cv2.error:
        return "error", None


CALLS = {
    "solvePnP": (lambda m, o, i, k, d: m.solvePnP(o, i, k, d, flags=FLAG[m]),
                 lambda r: (r[0], r[1], r[2])),
    "solvePnPGeneric": (lambda m, o, i, k, d: m.solvePnPGeneric(o, i, k, d, flags=FLAG[m]),
                        lambda r: (r[0] > 0, r[1][0] if r[0] else None, r[2][0] if r[0] else None)),
    "solvePnPRansac": (lambda m, o, i, k, d: m.solvePnPRansac(o, i, k, d, flags=FLAG[m]),
                       lambda r: (r[0], r[1], r[2])),
}
FLAG = {cv2: cv2.SOLVEPNP_ITERATIVE, poly4: poly4.SOLVEPNP_POLY4}


def arguments(argument, dtype, layout):
    obj, img, _, _ = scene()
    args = {"objectPoints": obj, "imagePoints": np.round(img * 8) / 8 if dtype != np.float64 else img,
            "cameraMatrix": K, "distCoeffs": DIST}
    a = args[argument]
    if argument in ("objectPoints", "imagePoints"):
        a = {"Nxd": a, "Nx1xd": a[:, None, :], "1xNxd": a[None]}[layout]
    elif argument == "distCoeffs":
        a = {"Nxd": a, "Nx1xd": a[:, None], "1xNxd": a[None]}[layout]
    with np.errstate(all="ignore"):
        args[argument] = a.astype(dtype)
    # whether the dtype holds the values (bool does not): only then are the two poses compared
    return args, np.array_equal(args[argument].astype(np.float64), a.astype(np.float64))


def expected_outcome(call, argument, dtype, cv2s):
    """cv2's outcome, but for the camera's types where cv2 is not consistent with itself"""
    if argument not in ("cameraMatrix", "distCoeffs"):
        return cv2s
    if dtype == np.bool_:  # no camera's number type: cv2 4 refuses it (cv2 5 reads it as 0 and 1)
        return "error"
    if dtype == np.float16:  # cv2 4.14 and 5.1 take it (cv2 4.6 refuses it)
        return "ok"
    if call == "solvePnPRansac" and np.issubdtype(dtype, np.integer):  # as cv2.solvePnP takes it
        return "ok"
    return cv2s


@pytest.mark.parametrize("call", sorted(CALLS))
@pytest.mark.parametrize("argument", ["objectPoints", "imagePoints", "cameraMatrix", "distCoeffs"])
@pytest.mark.parametrize("dtype", DTYPES, ids=lambda d: np.dtype(d).name)
@pytest.mark.parametrize("layout", ["Nxd", "Nx1xd", "1xNxd"])
def test_every_argument_type_as_cv2_takes_it(call, argument, dtype, layout):
    if argument == "cameraMatrix" and layout != "Nxd":
        pytest.skip("a camera matrix has one layout")
    run, result = CALLS[call]
    a, exact = arguments(argument, dtype, layout)
    theirs = outcome(lambda: result(run(cv2, a["objectPoints"], a["imagePoints"], a["cameraMatrix"], a["distCoeffs"])))
    mine = outcome(lambda: result(run(poly4, a["objectPoints"], a["imagePoints"], a["cameraMatrix"], a["distCoeffs"])))
    assert mine[0] == expected_outcome(call, argument, dtype, theirs[0]), "cv2: %s, poly4: %s" % (theirs[0], mine[0])
    if theirs[0] == "error" or not theirs[1][0] or not exact:
        return
    ok, rvec, tvec = mine[1]
    assert ok
    # the same data for both: the same pose (the two solvers' own accuracy on the dtype's rounding)
    _, cr, ct = theirs[1]
    assert rvec.dtype == cr.dtype and rvec.shape == cr.shape
    assert np.abs(rvec - cr).max() < 1e-3 and np.abs(tvec - ct).max() < 1e-2 * np.abs(ct).max()
