"""The two samples' command lines keep one contract: --help, the same options, the camera files they
read (OpenCV FileStorage and ROS camera_info), per-tag sizes, warnings about implausible sizes, and a
JSON that any parser reads."""
import json
import os
import re
import shutil

import numpy as np
import pytest

from runners import BASE_ARGS, CAMERA, DATA, HERE, run

RUNNERS = ["cpp", "py"]
IMAGE = os.path.join(DATA, "scene_000.png")

ROS_CAMERA_INFO = """image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [600.0, 0.0, 322.5, 0.0, 600.0, 236.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.12, 0.035, 0.0, 0.0, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [600.0, 0.0, 322.5, 0.0, 0.0, 600.0, 236.5, 0.0, 0.0, 0.0, 1.0, 0.0]
"""


def options_in_help(text):
    return set(re.findall(r"(?<![\w-])(--[a-z][a-z-]*)", text))


@pytest.mark.parametrize("runner", RUNNERS)
def test_help_exits_zero_and_documents_every_option(runner):
    r = run(runner, "--help")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("usage:")
    for option in ("--camera", "--tag-size", "--tag-sizes", "--family", "--json", "--out-dir", "--ground-truth",
                   "--compare", "--plot", "--intrinsics", "--distortion", "--track", "--no-track", "--no-border"):
        # each option's line carries a help text after the option (and its value)
        line = next(l for l in r.stdout.splitlines() if re.match(r"^\s+%s\b" % option, l))
        rest = re.sub(r"^\s+%s( \S+)?" % option, "", line).strip()
        following = r.stdout.splitlines()[r.stdout.splitlines().index(line) + 1].strip()
        assert rest or following, (option, line)
    # what the tag size means depends on the family: the help says so
    assert "tagStandard41h12" in r.stdout and "outer edge" in r.stdout


def test_both_samples_take_the_same_options():
    cpp, py = run("cpp", "--help"), run("py", "--help")
    assert options_in_help(cpp.stdout) == options_in_help(py.stdout)


@pytest.mark.parametrize("runner", RUNNERS)
def test_an_unknown_option_is_an_error_with_the_usage(runner):
    r = run(runner, *BASE_ARGS, "--frobnicate")
    assert r.returncode == 2
    assert "usage:" in r.stderr and "--frobnicate" in r.stderr.strip().splitlines()[-1]


def poses(runner, tmp_path, *args):
    out = tmp_path / ("%s.json" % runner)
    r = run(runner, IMAGE, *args, "--json", str(out))
    assert r.returncode == 0, r.stderr
    with open(out) as f:
        return {d["id"]: d for d in json.load(f)["images"][0]["detections"]}, r


@pytest.mark.parametrize("runner", RUNNERS)
@pytest.mark.parametrize("header", ["", "%YAML:1.0\n"])
def test_a_ros_camera_info_file_gives_the_poses_of_the_opencv_file(runner, header, tmp_path):
    ros = tmp_path / "camera_info.yaml"
    ros.write_text(header + ROS_CAMERA_INFO)
    theirs, _ = poses(runner, tmp_path, "--camera", CAMERA, "--tag-size", "0.16")
    mine, _ = poses(runner, tmp_path, "--camera", str(ros), "--tag-size", "0.16")
    assert set(mine) == set(theirs) and mine
    for tag_id in mine:
        np.testing.assert_allclose(mine[tag_id]["tvec"], theirs[tag_id]["tvec"], atol=1e-12)


@pytest.fixture()
def odd_cameras(tmp_path):
    fisheye = tmp_path / "fisheye.yaml"
    fisheye.write_text(ROS_CAMERA_INFO.replace("plumb_bob", "equidistant"))
    short = tmp_path / "short.yaml"
    short.write_text(ROS_CAMERA_INFO.replace("data: [600.0, 0.0, 322.5, 0.0, 600.0, 236.5, 0.0, 0.0, 1.0]",
                                             "data: [600.0, 0.0, 322.5]"))
    return {"an image": IMAGE, "a fisheye model": str(fisheye), "a short matrix": str(short)}


@pytest.mark.parametrize("runner", RUNNERS)
@pytest.mark.parametrize("case, needle", [("an image", "cannot parse the camera file"),
                                          ("a fisheye model", "fisheye"),
                                          ("a short matrix", "camera_matrix")])
def test_any_other_camera_file_gets_one_message(runner, case, needle, odd_cameras):
    r = run(runner, IMAGE, "--camera", odd_cameras[case], "--tag-size", "0.16")
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0], r.stderr
    assert "Traceback" not in r.stderr and "Assertion" not in r.stderr


@pytest.mark.parametrize("runner", RUNNERS)
def test_tag_sizes_by_id(runner, tmp_path):
    everything, _ = poses(runner, tmp_path, "--camera", CAMERA, "--tag-size", "0.16")
    first, second = sorted(everything)[:2]
    sized, _ = poses(runner, tmp_path, "--camera", CAMERA, "--tag-sizes", "%d=0.16,%d=0.32" % (first, second))
    assert sized[first]["tvec"] == pytest.approx(everything[first]["tvec"], abs=1e-12)
    # twice the size: twice the distance, the same rotation
    assert np.allclose(sized[second]["tvec"], 2 * np.array(everything[second]["tvec"]), rtol=1e-9)
    assert sized[second]["tag_size"] == 0.32
    others = [d for i, d in sized.items() if i not in (first, second)]
    assert others and all(not d["pose_found"] and d["tag_size"] == 0 for d in others)
    # --tag-size for the rest
    mixed, _ = poses(runner, tmp_path, "--camera", CAMERA, "--tag-size", "0.16", "--tag-sizes", "%d=0.32" % second)
    assert all(d["pose_found"] for d in mixed.values())


@pytest.mark.parametrize("runner", RUNNERS)
@pytest.mark.parametrize("value", ["3", "x=0.1", "3=", "3=-1", "3=0.1,"])
def test_a_bad_tag_sizes_value_is_an_error(runner, value):
    r = run(runner, IMAGE, "--camera", CAMERA, "--tag-sizes", value)
    assert r.returncode == 2
    assert "--tag-sizes" in r.stderr.strip().splitlines()[-1] and "ID=METRES" in r.stderr, r.stderr


@pytest.mark.parametrize("runner", RUNNERS)
def test_a_size_in_centimetres_is_warned_about(runner, tmp_path):
    _, r = poses(runner, tmp_path, "--camera", CAMERA, "--tag-size", "16")
    warnings = [l for l in r.stderr.splitlines() if "warning" in l]
    assert any("16 m" in l and "metres" in l for l in warnings), r.stderr
    assert any(" m away" in l for l in warnings), r.stderr
    assert len(warnings) == 2  # the far tags said once, not once per tag
    _, quiet = poses(runner, tmp_path, "--camera", CAMERA, "--tag-size", "0.16")
    assert "warning" not in quiet.stderr


@pytest.mark.parametrize("runner", RUNNERS)
def test_the_json_escapes_file_names(runner, tmp_path):
    images = tmp_path / "images"
    images.mkdir()
    name = "tag's \"quoted\" \\ name.png"
    shutil.copy(IMAGE, images / name)
    out = tmp_path / "out.json"
    r = run(runner, str(images), "--camera", CAMERA, "--tag-size", "0.16", "--json", str(out))
    assert r.returncode == 0, r.stderr
    with open(out) as f:
        doc = json.load(f)  # strict JSON: no NaN, no \' escapes
    assert doc["images"][0]["file"] == name


def test_samples_readme_exists_and_names_every_option():
    readme = os.path.join(HERE, "..", "README.md")
    with open(readme) as f:
        text = f.read()
    cpp = run("cpp", "--help")
    missing = sorted(o for o in options_in_help(cpp.stdout) if o not in text)
    assert not missing, missing
