"""The AprilTag samples on the bundled renders: the C++ and Python samples agree, POLY4's poses are at
least as accurate as every compared method's, and bad input gets a clear error and a non-zero exit.

Run by CTest (apriltag_samples) with APRILTAG_POSE_BIN set to the C++ binary."""
import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from runners import BASE_ARGS, DATA, HERE, PY_SAMPLE, TRUTH, run_cpp, run_py


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    d = tmp_path_factory.mktemp("apriltag")
    cpp = run_cpp(*BASE_ARGS, "--json", str(d / "cpp.json"), "--out-dir", str(d / "cpp"),
                  "--ground-truth", TRUTH, "--compare", "--plot", str(d / "compare.png"))
    assert cpp.returncode == 0, cpp.stderr
    py = run_py(*BASE_ARGS, "--json", str(d / "py.json"), "--out-dir", str(d / "py"), "--ground-truth", TRUTH, "--compare",
                "--plot", str(d / "compare_py.png"))
    assert py.returncode == 0, py.stderr
    with open(d / "cpp.json") as f, open(d / "py.json") as g:
        return {"dir": d, "cpp": json.load(f), "py": json.load(g), "table": cpp.stdout, "py_table": py.stdout}


def assert_same_document(a, b, where="$"):
    """the same keys in the same order, the same strings, booleans and integers, numbers within 1e-9
    (the two samples compute the same poses through different bindings)"""
    assert type(a) is type(b) or (isinstance(a, (int, float)) and isinstance(b, (int, float)) and
                                  not isinstance(a, bool) and not isinstance(b, bool)), (where, a, b)
    if isinstance(a, dict):
        assert list(a) == list(b), (where, list(a), list(b))
        for k in a:
            assert_same_document(a[k], b[k], where + "." + k)
    elif isinstance(a, list):
        assert len(a) == len(b), (where, len(a), len(b))
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same_document(x, y, "%s[%d]" % (where, i))
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= 1e-9, (where, a, b)
    else:
        assert a == b, (where, a, b)


def test_cpp_and_python_samples_write_the_same_json(outputs):
    cpp, py = outputs["cpp"], outputs["py"]
    for doc in (cpp, py):  # the same order of tags in both (the detector's); sorted by id to be sure
        for image in doc["images"]:
            image["detections"].sort(key=lambda d: d["id"])
    assert_same_document(cpp, py)
    assert sum(len(i["detections"]) for i in cpp["images"]) >= 60


def test_outputs_are_written(outputs):
    d = outputs["dir"]
    images = sorted(f for f in os.listdir(DATA) if f.endswith(".png"))
    assert sorted(os.listdir(d / "cpp")) == images
    assert sorted(os.listdir(d / "py")) == images
    assert os.path.getsize(d / "compare.png") > 1000
    assert os.path.getsize(d / "compare_py.png") > 1000
    doc = outputs["cpp"]
    assert list(doc) == ["camera", "units", "images"]
    assert np.array(doc["camera"]["camera_matrix"]).shape == (3, 3)
    assert len(doc["camera"]["distortion_coefficients"]) == 5
    det = doc["images"][0]["detections"][0]
    assert list(det) == ["id", "family", "hamming", "decision_margin", "tag_size", "corners", "pose_found", "rvec",
                         "tvec", "R", "quaternion", "rms", "refined_on_border", "solutions"]
    assert det["family"] == "tag36h11" and det["tag_size"] == 0.16 and det["pose_found"] is True
    assert isinstance(det["hamming"], int) and det["decision_margin"] > 0
    assert np.array(det["corners"]).shape == (4, 2)
    # R and the quaternion are the rotation of rvec
    import cv2
    R = np.array(det["R"])
    np.testing.assert_allclose(R, cv2.Rodrigues(np.array(det["rvec"]))[0], atol=1e-12)
    w, x, y, z = det["quaternion"]
    from_q = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                       [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                       [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    np.testing.assert_allclose(from_q, R, atol=1e-12)


def comparison_rows(table):
    """{size class: {method: (rot median, rot p90, trans median, trans p90, flips, failed)}}"""
    classes, current = {}, None
    for line in table.splitlines():
        m = re.match(r"^(all tags|narrower than 60 px|60-100 px|wider than 100 px) \((\d+) tags\)$", line)
        if m:
            current = classes.setdefault(m.group(1), {})
            continue
        m = re.match(r"^\| ([A-Za-z0-9_ ]+) \| ([\d.na]+) / ([\d.na]+) \| ([\d.na]+) / ([\d.na]+) \| (\d+) \| (\d+) \|", line)
        if m and current is not None and m.group(1) != "method":
            current[m.group(1)] = tuple(float(v) for v in m.groups()[1:5]) + (int(m.group(6)), int(m.group(7)))
    return classes


def test_poly4_is_at_least_as_accurate_as_every_compared_method(outputs):
    classes = comparison_rows(outputs["table"])
    assert set(classes) == {"all tags", "narrower than 60 px", "60-100 px", "wider than 100 px"}
    for name, rows in classes.items():
        assert set(rows) == {"POLY4", "POLY4 corners", "AprilTag", "IPPE_SQUARE", "SQPNP", "ITERATIVE"}, rows
        poly4 = rows["POLY4"]
        for method, other in rows.items():
            if method == "POLY4" or np.isnan(other[0]):
                continue
            for k, what in enumerate(["rotation median", "rotation p90", "translation median", "translation p90"]):
                assert poly4[k] <= other[k], "%s: POLY4's %s %.3f > %s's %.3f" % (name, what, poly4[k], method, other[k])
            assert poly4[4] <= other[4], "%s: POLY4 flips %d > %s's %d" % (name, poly4[4], method, other[4])
        assert poly4[5] == 0


def test_python_comparison_matches_the_cpp_one(outputs):
    cpp, py = comparison_rows(outputs["table"]), comparison_rows(outputs["py_table"])
    assert set(py) == set(cpp)
    for name in cpp:
        assert set(py[name]) == set(cpp[name]) - {"AprilTag"}
        for method in py[name]:  # the same poses: the same errors, flips and failures (times aside)
            assert py[name][method] == cpp[name][method], (name, method)


def test_wide_tags_are_within_one_degree_and_one_percent(outputs):
    with open(TRUTH) as f:
        truth = {(im["file"], t["id"]): t for im in json.load(f)["images"] for t in im["tags"]}
    sys.path.insert(0, os.path.dirname(PY_SAMPLE))
    import apriltag_pose
    good = wide = 0
    for image in outputs["cpp"]["images"]:
        for d in image["detections"]:
            corners = np.array(d["corners"])
            if apriltag_pose.tag_width_px(corners) <= 100:
                continue
            wide += 1
            rot, trans, flipped = apriltag_pose.pose_error(d["rvec"], d["tvec"], truth[(image["file"], d["id"])])
            good += rot < 1.0 and trans < 1.0 and not flipped
    assert wide >= 10
    assert good >= 0.98 * wide


@pytest.fixture()
def bad_files(tmp_path):
    (tmp_path / "broken.png").write_bytes(b"not a png at all")
    (tmp_path / "camera.yml").write_text("%YAML:1.0\n---\nfocal: 3\n")
    (tmp_path / "garbled.yml").write_text("%YAML:1.0\n---\ncamera_matrix: [1, 2\n")
    return tmp_path


@pytest.mark.parametrize("runner", ["cpp", "py"])
@pytest.mark.parametrize("case", ["missing input", "unreadable image", "camera without matrix", "garbled camera",
                                  "missing camera", "negative size", "unknown family", "no camera"])
def test_bad_input_gets_a_clear_error(runner, case, bad_files):
    camera = ["--camera", os.path.join(DATA, "camera.yml")]
    args = {
        "missing input": [str(bad_files / "nothing.png"), *camera, "--tag-size", "0.16"],
        "unreadable image": [str(bad_files / "broken.png"), *camera, "--tag-size", "0.16"],
        "camera without matrix": [DATA, "--camera", str(bad_files / "camera.yml"), "--tag-size", "0.16"],
        "garbled camera": [DATA, "--camera", str(bad_files / "garbled.yml"), "--tag-size", "0.16"],
        "missing camera": [DATA, "--camera", str(bad_files / "none.yml"), "--tag-size", "0.16"],
        "negative size": [DATA, *camera, "--tag-size", "-0.16"],
        "unknown family": [DATA, *camera, "--tag-size", "0.16", "--family", "tag99h99"],
        "no camera": [DATA, "--tag-size", "0.16"],
    }[case]
    expected = {"missing input": "no such file", "unreadable image": "image", "camera without matrix": "camera_matrix",
                "garbled camera": "camera file", "missing camera": "camera file", "negative size": "tag-size",
                "unknown family": "tag36h11", "no camera": "--camera"}[case]
    r = run_cpp(*args) if runner == "cpp" else run_py(*args)
    assert r.returncode != 0
    assert expected in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
    assert expected in r.stderr.strip().splitlines()[-1], r.stderr  # the message last, after any usage line


@pytest.fixture(scope="module")
def video(tmp_path_factory):
    """A 24-frame MJPG video of one tag turning slowly near fronto-parallel, and its true poses."""
    import cv2
    sys.path.insert(0, os.path.join(HERE, "..", "data"))
    import render_apriltags as render
    rng = np.random.default_rng(5)
    bitmap, width_at_border, total_width, _ = render.tag_bitmaps()
    rays = render.subpixel_rays()
    path = str(tmp_path_factory.mktemp("video") / "turning.avi")
    writer = cv2.VideoWriter(path, cv2.VideoWriter_fourcc(*"MJPG"), 10, (render.WIDTH, render.HEIGHT), False)
    assert writer.isOpened()
    truth = []
    for k in range(24):
        angle = np.radians(4.0) * np.sin(k / 4.0)  # within 4 degrees of facing the camera
        R, _ = cv2.Rodrigues(np.array([angle, 0.5 * angle, 0.3 + 0.02 * k]))
        t = np.array([0.05, -0.03, 1.6])
        image, _, _ = render.render(rng, rays, [(7, R, t)], bitmap, width_at_border, total_width)
        writer.write(image)
        truth.append({"rvec": cv2.Rodrigues(R)[0].ravel().tolist(), "tvec": t.tolist()})
    writer.release()
    return path, truth


@pytest.mark.parametrize("runner", ["cpp", "py"])
def test_a_video_is_solved_frame_by_frame(runner, video, tmp_path):
    path, truth = video
    sys.path.insert(0, os.path.dirname(PY_SAMPLE))
    import apriltag_pose
    out = tmp_path / "video.json"
    args = [path, "--camera", os.path.join(DATA, "camera.yml"), "--tag-size", "0.16", "--json", str(out),
            "--out-dir", str(tmp_path / "frames")]
    r = run_cpp(*args) if runner == "cpp" else run_py(*args)
    assert r.returncode == 0, r.stderr
    with open(out) as f:
        frames = json.load(f)["images"]
    assert [f["file"] for f in frames] == ["turning.avi:%d" % k for k in range(24)]
    assert len(os.listdir(tmp_path / "frames")) == 24
    detected = 0
    for frame, t in zip(frames, truth):
        for d in frame["detections"]:
            detected += 1
            rot, trans, _ = apriltag_pose.pose_error(d["rvec"], d["tvec"], t)
            # a 60 px tag within 4 degrees of fronto-parallel, through MJPG: its tilt is the poorly
            # determined part (measured: at most 2.1 degrees, 0.07 %); "flipped" means nothing when
            # the two planar normals are that close, so it is not asserted here
            assert rot < 3.0 and trans < 0.2, (frame["file"], rot, trans)
    assert detected >= 22


def test_a_strongly_distorted_lens_is_handled(tmp_path):
    """Renders through a stronger barrel lens than the bundled set's (k1 = -0.32): the corners' lines
    bend, and POLY4 (refined on the border, through the distortion model) stays the most accurate."""
    out = tmp_path / "distorted"
    r = subprocess.run([sys.executable, os.path.join(HERE, "..", "data", "render_apriltags.py"), "--out", str(out),
                        "--images", "8", "--seed", "11", "--distortion=-0.32,0.1,0.001,-0.001,0"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    cpp = run_cpp(str(out), "--camera", str(out / "camera.yml"), "--tag-size", "0.16",
                  "--ground-truth", str(out / "ground_truth.json"), "--compare")
    assert cpp.returncode == 0, cpp.stderr
    rows = comparison_rows(cpp.stdout)["all tags"]
    poly4 = rows.pop("POLY4")
    for method, other in rows.items():
        for k in range(4):
            assert poly4[k] <= other[k], (method, k, poly4, other)
    assert poly4[1] < 1.0 and poly4[3] < 1.0  # p90 within 1 degree and 1 %
