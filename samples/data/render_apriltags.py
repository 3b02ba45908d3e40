#!/usr/bin/python3
"""Renders synthetic AprilTag scenes at known poses, with the ground truth the samples are checked on.

The tag bitmaps come from the AprilTag library itself (libapriltag's apriltag_to_image, through
ctypes), so the detector sees exactly the codes it decodes. Each image holds one to six tags at
0.4-2.5 m (the images with one or two tags up to 1.2 m), tilted up to 60 degrees (some within 5 degrees of fronto-parallel, where the planar
two-fold ambiguity bites), under a lighting gradient, defocus blur and sensor noise, through one
camera with radial distortion. Rendering is an exact inverse map: every sub-pixel (3x3 per pixel)
is undistorted to its ray and intersected with the tag planes.

Conventions written to ground_truth.json:
  - pixel (0, 0) is the centre of the first pixel (OpenCV's convention);
  - a tag's pose (rvec, tvec) maps AprilTag's tag frame to the camera: corner p[0..3] of a
    detection (left-bottom, right-bottom, right-top, left-top) is the object point
    (-s/2, s/2, 0), (s/2, s/2, 0), (s/2, -s/2, 0), (-s/2, -s/2, 0), the order of
    cv::SOLVEPNP_IPPE_SQUARE; with R = I the tag faces the camera upright, x right and y down.

Usage: render_apriltags.py [--out DIR] [--images N] [--seed S] [--distortion k1,k2,p1,p2,k3]
The committed set under samples/data/apriltag is `render_apriltags.py` with the defaults.
"""
import argparse
import ctypes
import json
import os
import sys

import cv2
import numpy as np

WIDTH, HEIGHT = 640, 480
CAMERA_MATRIX = np.array([[600.0, 0.0, 322.5], [0.0, 600.0, 236.5], [0.0, 0.0, 1.0]])
DISTORTION = np.array([-0.12, 0.035, 0.0, 0.0, 0.0])
TAG_SIZE = 0.16  # metres: the outer edge of the black border
SUPERSAMPLE = 3


class ImageU8(ctypes.Structure):
    _fields_ = [("width", ctypes.c_int32), ("height", ctypes.c_int32), ("stride", ctypes.c_int32),
                ("buf", ctypes.POINTER(ctypes.c_uint8))]


class TagFamily(ctypes.Structure):
    # the head of apriltag_family_t (apriltag.h), up to the fields read here
    _fields_ = [("ncodes", ctypes.c_uint32), ("codes", ctypes.POINTER(ctypes.c_uint64)),
                ("width_at_border", ctypes.c_int), ("total_width", ctypes.c_int),
                ("reversed_border", ctypes.c_bool)]


def tag_bitmaps(family="tag36h11"):
    """Every code of the family as a total_width x total_width uint8 image, and width_at_border."""
    lib = ctypes.CDLL("libapriltag.so.3")
    create = getattr(lib, family + "_create")
    create.restype = ctypes.c_void_p
    lib.apriltag_to_image.restype = ctypes.POINTER(ImageU8)
    lib.apriltag_to_image.argtypes = [ctypes.c_void_p, ctypes.c_int]
    utils = ctypes.CDLL("libapriltag-utils.so.3")  # image_u8_destroy lives here in 3.3
    utils.image_u8_destroy.argtypes = [ctypes.POINTER(ImageU8)]
    fam = create()
    head = TagFamily.from_address(fam)

    def bitmap(idx):
        im = lib.apriltag_to_image(fam, idx)
        w, h, stride = im.contents.width, im.contents.height, im.contents.stride
        out = np.ctypeslib.as_array(im.contents.buf, shape=(h * stride,)).reshape(h, stride)[:, :w].copy()
        utils.image_u8_destroy(im)
        return out

    return bitmap, head.width_at_border, head.total_width, head.ncodes


def random_rotation(rng, max_tilt_deg):
    """A tag orientation: tilted by at most max_tilt_deg away from facing the camera, any spin."""
    tilt = np.radians(rng.uniform(0, max_tilt_deg))
    axis_angle = rng.uniform(0, 2 * np.pi)
    tilt_vec = tilt * np.array([np.cos(axis_angle), np.sin(axis_angle), 0.0])
    spin = rng.uniform(-np.pi, np.pi)
    R_tilt, _ = cv2.Rodrigues(tilt_vec)
    R_spin, _ = cv2.Rodrigues(np.array([0.0, 0.0, spin]))
    return R_tilt @ R_spin


def project(points, R, t):
    rvec, _ = cv2.Rodrigues(R)
    uv, _ = cv2.projectPoints(points, rvec, t, CAMERA_MATRIX, DISTORTION)
    return uv.reshape(-1, 2)


def place_tags(rng, count):
    """Poses for `count` tags in separate cells of the image, each inside its cell."""
    cols = {1: 1, 2: 2, 3: 3, 4: 2, 6: 3}[count]
    rows = count // cols
    cell_w, cell_h = WIDTH / cols, HEIGHT / rows
    s = TAG_SIZE
    outline = np.array([[-0.65, -0.65, 0], [0.65, -0.65, 0], [0.65, 0.65, 0], [-0.65, 0.65, 0]]) * s
    poses = []
    for c in range(count):
        x0, y0 = (c % cols) * cell_w, (c // cols) * cell_h
        z_min = max(0.4, 1.6 * s * CAMERA_MATRIX[0, 0] / min(cell_w, cell_h))
        z_max = 1.2 if count <= 2 else 2.5  # big tags in the images with few
        for _ in range(200):
            z = np.exp(rng.uniform(np.log(z_min), np.log(z_max)))
            max_tilt = 5.0 if rng.uniform() < 0.25 else 60.0
            R = random_rotation(rng, max_tilt)
            u = rng.uniform(x0 + 0.3 * cell_w, x0 + 0.7 * cell_w)
            v = rng.uniform(y0 + 0.3 * cell_h, y0 + 0.7 * cell_h)
            ray = np.linalg.solve(CAMERA_MATRIX, [u, v, 1.0])
            t = ray / ray[2] * z
            uv = project(outline, R, t)
            inside = (uv[:, 0] > x0 + 2) & (uv[:, 0] < x0 + cell_w - 2) & (uv[:, 1] > y0 + 2) & (uv[:, 1] < y0 + cell_h - 2)
            if inside.all():
                poses.append((R, t))
                break
    return poses


def subpixel_rays():
    """Undistorted normalized rays of the SUPERSAMPLE^2 sub-pixels of every pixel."""
    offsets = (np.arange(SUPERSAMPLE) + 0.5) / SUPERSAMPLE - 0.5
    xs = (np.arange(WIDTH)[None, :, None, None] + offsets[None, None, None, :])
    ys = (np.arange(HEIGHT)[:, None, None, None] + offsets[None, None, :, None])
    u = np.broadcast_to(xs, (HEIGHT, WIDTH, SUPERSAMPLE, SUPERSAMPLE)).reshape(-1)
    v = np.broadcast_to(ys, (HEIGHT, WIDTH, SUPERSAMPLE, SUPERSAMPLE)).reshape(-1)
    pts = np.stack([u, v], axis=1).reshape(-1, 1, 2)
    criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 50, 1e-12)
    normalized = cv2.undistortPointsIter(pts, CAMERA_MATRIX, DISTORTION, None, None, criteria)
    return normalized.reshape(-1, 2)


def render(rng, rays, tags, bitmap, width_at_border, total_width):
    """The image of `tags` [(id, R, t)], supersampled, lit, blurred and noisy, as uint8."""
    n = rays.shape[0]
    d = np.concatenate([rays, np.ones((n, 1))], axis=1)
    # background: smooth random texture between 60 and 200
    bg = cv2.resize(rng.uniform(60, 200, (6, 8)), (WIDTH, HEIGHT), interpolation=cv2.INTER_CUBIC)
    albedo = np.repeat(np.repeat(bg, SUPERSAMPLE, axis=0), SUPERSAMPLE, axis=1)
    albedo = albedo.reshape(HEIGHT, SUPERSAMPLE, WIDTH, SUPERSAMPLE).transpose(0, 2, 1, 3).reshape(-1) / 255.0
    depth = np.full(n, np.inf)
    cell = TAG_SIZE / width_at_border
    half = cell * total_width / 2
    black, white = rng.uniform(0.05, 0.15), rng.uniform(0.8, 0.95)
    for tag_id, R, t in tags:
        normal = R[:, 2]
        lam = (normal @ t) / (d @ normal)
        X = d * lam[:, None] - t
        local = X @ R  # R^T (X - t)
        hit = (lam > 0) & (lam < depth) & (np.abs(local[:, 0]) < half) & (np.abs(local[:, 1]) < half)
        col = np.clip(((local[hit, 0] + half) / cell).astype(int), 0, total_width - 1)
        row = np.clip(((local[hit, 1] + half) / cell).astype(int), 0, total_width - 1)
        bits = bitmap(tag_id)[row, col] > 127
        albedo[hit] = np.where(bits, white, black)
        depth[hit] = lam[hit]
    image = albedo.reshape(HEIGHT, WIDTH, SUPERSAMPLE * SUPERSAMPLE).mean(axis=2)
    # lighting: a linear gradient across the image and an overall exposure
    gx, gy = rng.uniform(-0.35, 0.35, 2)
    xx, yy = np.meshgrid(np.linspace(-0.5, 0.5, WIDTH), np.linspace(-0.5, 0.5, HEIGHT))
    image = image * rng.uniform(180, 250) * (1 + gx * xx + gy * yy)
    blur = rng.uniform(0.3, 1.2)
    image = cv2.GaussianBlur(image, (0, 0), blur)
    noise = rng.uniform(0.5, 3.0)
    image = image + rng.normal(0, noise, image.shape)
    return np.clip(np.round(image), 0, 255).astype(np.uint8), blur, noise


def write_camera(path):
    fs = cv2.FileStorage(path, cv2.FILE_STORAGE_WRITE)
    fs.write("image_width", WIDTH)
    fs.write("image_height", HEIGHT)
    fs.write("camera_matrix", CAMERA_MATRIX)
    fs.write("distortion_coefficients", DISTORTION.reshape(1, -1))
    fs.release()


def main():
    global DISTORTION
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--out", default=os.path.join(here, "apriltag"))
    ap.add_argument("--images", type=int, default=20)
    ap.add_argument("--seed", type=int, default=20261217)
    ap.add_argument("--distortion", help="the lens's k1,k2,p1,p2,k3 (default %s)" % ",".join(map(str, DISTORTION)))
    args = ap.parse_args()
    if args.distortion:
        DISTORTION = np.array([float(v) for v in args.distortion.split(",")])
    os.makedirs(args.out, exist_ok=True)
    bitmap, width_at_border, total_width, ncodes = tag_bitmaps()
    rays = subpixel_rays()
    rng = np.random.default_rng(args.seed)
    truth = {"family": "tag36h11", "tag_size": TAG_SIZE, "camera_file": "camera.yml",
             "pixel_convention": "OpenCV: (0, 0) is the centre of the first pixel", "images": []}
    for k in range(args.images):
        count = int(rng.choice([1, 1, 2, 2, 3, 4, 6]))
        poses = place_tags(rng, count)
        ids = rng.choice(ncodes, len(poses), replace=False)
        tags = [(int(i), R, t) for i, (R, t) in zip(ids, poses)]
        image, blur, noise = render(rng, rays, tags, bitmap, width_at_border, total_width)
        name = "scene_%03d.png" % k
        cv2.imwrite(os.path.join(args.out, name), image, [cv2.IMWRITE_PNG_COMPRESSION, 9])
        entry = {"file": name, "blur_sigma_px": round(blur, 3), "noise_sigma": round(noise, 3), "tags": []}
        for tag_id, R, t in tags:
            rvec, _ = cv2.Rodrigues(R)
            entry["tags"].append({"id": tag_id, "rvec": rvec.ravel().tolist(), "tvec": t.tolist()})
        truth["images"].append(entry)
        print("%s: %d tags, blur %.2f px, noise %.1f" % (name, len(tags), blur, noise), file=sys.stderr)
    write_camera(os.path.join(args.out, "camera.yml"))
    with open(os.path.join(args.out, "ground_truth.json"), "w") as f:
        json.dump(truth, f, indent=1)


if __name__ == "__main__":
    main()
